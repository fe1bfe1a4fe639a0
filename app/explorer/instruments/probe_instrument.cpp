#include "probe_instrument.h"

#include "probe_overlay.h"
#include "widgets.h"

#include "shadelab/probe.h"

#include <algorithm>
#include <cstdio>

namespace shadelab::app {

namespace fs = std::filesystem;

ProbeInstrument::ProbeInstrument(PaneSplit& split, WidgetRects& rects, std::optional<std::array<double, 2>> startup_fraction)
    : Instrument("probe", 0), split_(split), rects_(rects), startup_(startup_fraction) {
    if (startup_) window_open_ = true;
}

void ProbeInstrument::start(const InstrumentOptions& options) {
    if (!options.opens(name())) return;
    tool_ = true;
    window_open_ = true;
}

void ProbeInstrument::appendOpenNames(std::vector<std::string>& names) const {
    if (window_open_) names.emplace_back(name());
}

void ProbeInstrument::followLayout() {
    const std::size_t panes = split_.panes().size();
    if (split_.viewLayout() != seen_layout_) {
        seen_layout_ = split_.viewLayout();
        probe_.clear();
        pane_ = 0;
    } else if (panes != seen_panes_ && seen_panes_ != 0) {
        probe_.clear();
    }
    seen_panes_ = panes;
}

void ProbeInstrument::drawMenuItems(Scene&) {
    ImGui::MenuItem("Vector probe tool (click the object)", "V", &tool_);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Ctrl+click probes a point at any time; left drag still orbits then.");
    ImGui::MenuItem("Probe window", nullptr, &window_open_);
}

bool ProbeInstrument::runCommand(Command command) {
    if (command != Command::ToggleProbeTool) return false;
    tool_ = !tool_;
    if (tool_) window_open_ = true;
    return true;
}

bool ProbeInstrument::claimsPress(int mods) const { return tool_ || (mods & kModControl) != 0; }

ClickPick ProbeInstrument::press(double x, double y, const InstrumentContext& context) {
    ClickPick pick;
    // The probe renders the pane's debug images once and reads the pixel under the cursor.
    if (!probeAt(x, y, context)) {
        pick.error = "Probe: that pixel shows the background; click the object";
        return pick;
    }
    pick.on_scene_pane = true;
    if (probe_.hasPoint()) pick.object = probe_.point()->object;
    return pick;
}

bool ProbeInstrument::probeAt(double x, double y, const InstrumentContext& context) {
    followLayout();
    const std::vector<PaneRect>& panes = split_.panes();
    const std::optional<int> pane = paneAt(panes, x, y);
    if (!pane) return false;
    const std::size_t i = static_cast<std::size_t>(*pane);
    const PanePixels& pixels = split_.pixels()[i];
    const std::optional<PanePixel> pixel = pixelInPane(panes[i], pixels, x, y);
    if (!pixel) return false;
    const std::vector<Scene> scenes = split_.paneScenes(context.scene);
    if (i >= scenes.size()) return false;  // the |A - B| pane shows no scene
    pane_ = *pane;
    window_open_ = true;
    return probe_.pick(split_.paneRenderer(*pane, context.main), scenes[i], context.obj, pixel->x, pixel->y, pixels.width,
                       pixels.height);
}

void ProbeInstrument::afterFirstFrame(const InstrumentContext& context) {
    if (!startup_ || split_.panes().empty()) return;
    const PaneRect& pane = split_.panes().front();
    const double x = pane.x + std::clamp((*startup_)[0], 0.0, 1.0) * (pane.w - 1.0f);
    const double y = pane.y + std::clamp((*startup_)[1], 0.0, 1.0) * (pane.h - 1.0f);
    startup_.reset();
    probeAt(x, y, context);
}

std::string ProbeInstrument::report(const Scene& a) const {
    if (!probe_.hasPoint()) return {};
    const std::vector<Scene> scenes = split_.paneScenes(a);
    const Scene& s = scenes[static_cast<std::size_t>(std::clamp(pane_, 0, static_cast<int>(scenes.size()) - 1))];
    const instruments::ProbePoint& p = *probe_.point();
    const ProbeReport report = probe_.report(s);
    char line[320];
    std::snprintf(line, sizeof line,
                  "probe pane=%d pixel=%d,%d reference=%.6f,%.6f,%.6f gpu=%.6f,%.6f,%.6f max_difference=%.3g", pane_,
                  p.pixel_x, p.pixel_y, report.reference.x, report.reference.y, report.reference.z, report.gpu.x,
                  report.gpu.y, report.gpu.z, report.max_difference);
    std::string text = line;
    // A textured point: its uv and the diffuse texel (linear), after the fields above.
    if (report.uv) {
        std::snprintf(line, sizeof line, " uv=%.6f,%.6f", report.uv->x, report.uv->y);
        text += line;
        if (report.diffuse_map) {
            const Vec3& d = report.diffuse_map->texel;
            std::snprintf(line, sizeof line, " diffuse_texel=%.6f,%.6f,%.6f", d.x, d.y, d.z);
            text += line;
        }
    }
    return text;
}

void ProbeInstrument::drawWindow(InstrumentFrame& frame) {
    for (const char* transient : {"probe.legend", "probe.window"}) rects_.erase(transient);
    followLayout();
    if (!window_open_ || frame.windows_hidden) return;
    const std::vector<Scene> scenes = split_.paneScenes(frame.scene);
    const PaneRect& viewport = split_.viewport();
    const float ui_scale = frame.ui_scale;
    pane_ = std::clamp(pane_, 0, static_cast<int>(scenes.size()) - 1);
    // The probe window keeps to the viewport's lower left, narrow enough to leave the object in view.
    ImGui::SetNextWindowPos(ImVec2(viewport.x + 8.0f * ui_scale, viewport.y + viewport.h - 8.0f * ui_scale),
                            ImGuiCond_FirstUseEver, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(260.0f * ui_scale, 160.0f * ui_scale),
                                        ImVec2(std::max(300.0f, viewport.w * 0.55f), std::max(200.0f, viewport.h * 0.6f)));
    probe_.drawWindow(scenes[static_cast<std::size_t>(pane_)], split_.paneRenderer(pane_, frame.main), frame.obj,
                      &window_open_);
    if (!window_open_) tool_ = false;
}

void ProbeInstrument::drawPane(const PaneView& pane, PaneLayer layer) {
    if (layer != PaneLayer::Markers || pane.scene == nullptr) return;
    if (static_cast<int>(pane.index) != pane_ || !probe_.hasPoint()) return;
    const ProbeReport report = probe_.report(*pane.scene);
    drawProbeVectors(pane.list, report, *pane.projector, probeArrowLength(report, pane.scene->camera), pane.ui_scale);
    const PaneRect legend = drawProbeLegend(pane.list, report, pane.rect, pane.ui_scale);
    rects_["probe.legend"] = WidgetRect{legend.x, legend.y, legend.w, legend.h};
}

}  // namespace shadelab::app
