#include "instrument_host.h"

#include "challenge_window.h"
#include "common/data_dir.h"
#include "compare_instrument.h"
#include "export_window.h"
#include "false_color_instrument.h"
#include "lecture_window.h"
#include "live_shaders.h"
#include "mesh_overlays.h"
#include "plots_window.h"
#include "probe_instrument.h"
#include "selection_outline.h"

#include <exception>

namespace shadelab::app {

namespace fs = std::filesystem;

const std::vector<std::string>& instrumentNames() {
    static const std::vector<std::string> names{"probe",  "compare", "shading", "difference", "plots",    "export",
                                                "shaders", "lecture", "challenge", "wireframe", "normals"};
    return names;
}

InstrumentHost::InstrumentHost(const InstrumentOptions& options) {
    auto probe = std::make_unique<ProbeInstrument>(split_, rects_, options.probe_fraction);
    auto overlays = std::make_unique<MeshOverlays>();
    auto compare = std::make_unique<CompareInstrument>(split_, *overlays, rects_);
    auto false_color = std::make_unique<FalseColorInstrument>(split_, rects_);
    auto shaders = std::make_unique<LiveShaders>(split_, rects_, options.shader_dir.empty() ? shaderSourceDir() : options.shader_dir);
    auto plots = std::make_unique<PlotsInstrument>(split_, options.plots_tab);
    auto exporter = std::make_unique<ExportInstrument>(split_);
    auto lecture = std::make_unique<LectureInstrument>(split_, rects_);
    auto challenge = std::make_unique<ChallengeInstrument>(split_, rects_);
    auto outline = std::make_unique<SelectionOutline>(split_, rects_);

    menu_ = {probe.get(), compare.get(), overlays.get(), outline.get(), false_color.get(), plots.get(),
             exporter.get(), shaders.get(), lecture.get(), challenge.get()};
    // The windows' order: a window drawn later lies on top of one drawn earlier where they first open
    // at the same corner (the probe over Compare, the live shaders over the plots).
    instruments_.push_back(std::move(compare));
    instruments_.push_back(std::move(probe));
    instruments_.push_back(std::move(false_color));
    instruments_.push_back(std::move(overlays));
    instruments_.push_back(std::move(outline));
    instruments_.push_back(std::move(plots));
    instruments_.push_back(std::move(exporter));
    instruments_.push_back(std::move(lecture));
    instruments_.push_back(std::move(challenge));
    instruments_.push_back(std::move(shaders));
    for (const std::unique_ptr<Instrument>& instrument : instruments_) instrument->start(options);
}

InstrumentHost::~InstrumentHost() = default;

std::vector<std::string> InstrumentHost::openNames() const {
    std::vector<std::string> names;
    for (const Instrument* instrument : menu_) instrument->appendOpenNames(names);
    return names;
}

void InstrumentHost::layout(const PaneRect& viewport, int framebuffer_height, float scale_x, float scale_y) {
    split_.layout(viewport, framebuffer_height, scale_x, scale_y, paneRequests().heat_map_pane, rects_);
}

bool InstrumentHost::claimsPress(int mods) const {
    for (const std::unique_ptr<Instrument>& instrument : instruments_)
        if (instrument->claimsPress(mods)) return true;
    return false;
}

ClickPick InstrumentHost::press(double x, double y, int mods, const InstrumentContext& context) {
    for (const std::unique_ptr<Instrument>& instrument : instruments_)
        if (instrument->claimsPress(mods)) return instrument->press(x, y, context);
    return {};
}

ClickPick InstrumentHost::click(double x, double y, const InstrumentContext& context) {
    for (const std::unique_ptr<Instrument>& instrument : instruments_)
        if (std::optional<ClickPick> pick = instrument->click(x, y, context)) return std::move(*pick);
    return {};
}

void InstrumentHost::setSelection(const Selection& selection) {
    split_.setOverrideTarget(OverrideTarget{selection.object, selection.same_material_for_all});
    for (const std::unique_ptr<Instrument>& instrument : instruments_) instrument->setSelection(selection);
}

bool InstrumentHost::idlePending(const InstrumentContext& context) const {
    for (const std::unique_ptr<Instrument>& instrument : instruments_)
        if (instrument->idlePending(context)) return true;
    return false;
}

bool InstrumentHost::idleWork(const InstrumentContext& context) {
    bool frame_needed = false;
    for (const std::unique_ptr<Instrument>& instrument : instruments_) frame_needed |= instrument->idleWork(context);
    return frame_needed;
}

bool InstrumentHost::runCommand(Command command) {
    for (const std::unique_ptr<Instrument>& instrument : instruments_) {
        if (instrument->runCommand(command)) return true;
    }
    return false;
}

PaneRequests InstrumentHost::paneRequests() const {
    PaneRequests requests;
    for (const std::unique_ptr<Instrument>& instrument : instruments_) instrument->shapePanes(requests);
    return requests;
}

bool InstrumentHost::coversPane(std::size_t pane) const {
    for (const std::unique_ptr<Instrument>& instrument : instruments_)
        if (instrument->coversPane(pane)) return true;
    return false;
}

std::optional<Image> InstrumentHost::screenshotPane(std::size_t pane, int width, int height, const InstrumentContext& context) {
    for (const std::unique_ptr<Instrument>& instrument : instruments_)
        if (std::optional<Image> image = instrument->screenshotPane(pane, width, height, context)) return image;
    return std::nullopt;
}

void InstrumentHost::drawMenu(Scene& scene) {
    if (!ImGui::BeginMenu("Instruments")) return;
    for (std::size_t i = 0; i < menu_.size(); ++i) {
        if (i > 0 && menu_[i]->menuGroup() != menu_[i - 1]->menuGroup()) ImGui::Separator();
        menu_[i]->drawMenuItems(scene);
    }
    ImGui::EndMenu();
}

InstrumentRequests InstrumentHost::drawWindows(Scene& scene, Renderer& main, const ResolvedObjs& obj, int selected_light,
                                               float ui_scale, bool windows_hidden) {
    InstrumentRequests requests;
    InstrumentFrame frame{scene, main, obj, selected_light, ui_scale, requests, windows_hidden};
    for (const std::unique_ptr<Instrument>& instrument : instruments_) instrument->drawWindow(frame);
    return requests;
}

void InstrumentHost::drawOverlays(const Scene& scene, float ui_scale) {
    const std::vector<PaneRect>& panes = split_.panes();
    if (panes.empty()) return;
    const std::vector<Scene> scenes = split_.paneScenes(scene);
    PaneView view;
    view.list = ImGui::GetBackgroundDrawList();
    view.ui_scale = ui_scale;
    view.picture_replaced = paneRequests().picture_replaced;
    const auto draw = [&](std::initializer_list<PaneLayer> layers) {
        for (PaneLayer layer : layers)
            for (const std::unique_ptr<Instrument>& instrument : instruments_) instrument->drawPane(view, layer);
    };
    const auto clip = [&](const PaneRect& r) { view.list->PushClipRect(ImVec2(r.x, r.y), ImVec2(r.x + r.w, r.y + r.h), true); };
    // Panes without a scene first (the |A - B| heat map's).
    for (std::size_t i = scenes.size(); i < panes.size(); ++i) {
        view.index = i;
        view.rect = panes[i];
        view.scene = nullptr;
        view.projector = nullptr;
        clip(panes[i]);
        draw({PaneLayer::Picture, PaneLayer::Lines, PaneLayer::Labels});
        view.list->PopClipRect();
    }
    for (std::size_t i = 0; i < panes.size() && i < scenes.size(); ++i) {
        const PaneRect& pane = panes[i];
        if (pane.w < 8.0f || pane.h < 8.0f) continue;
        std::optional<ScreenProjector> projector;
        try {
            projector.emplace(scenes[i].camera, pane);
        } catch (const std::exception&) {
            continue;  // a degenerate camera: the panel reports it, nothing to project
        }
        view.index = i;
        view.rect = pane;
        view.scene = &scenes[i];
        view.projector = &*projector;
        clip(pane);
        draw({PaneLayer::Picture, PaneLayer::Lines, PaneLayer::Labels});
        view.list->PopClipRect();
        draw({PaneLayer::Markers});
    }
}

void InstrumentHost::sceneChanged(const Scene& scene) {
    for (const std::unique_ptr<Instrument>& instrument : instruments_) instrument->sceneChanged(scene);
}

void InstrumentHost::afterFirstFrame(const InstrumentContext& context) {
    for (const std::unique_ptr<Instrument>& instrument : instruments_) instrument->afterFirstFrame(context);
}

std::vector<std::string> InstrumentHost::reports(const Scene& a) const {
    std::vector<std::string> lines;
    for (const std::unique_ptr<Instrument>& instrument : instruments_)
        if (std::string line = instrument->report(a); !line.empty()) lines.push_back(std::move(line));
    return lines;
}

std::optional<std::chrono::milliseconds> InstrumentHost::pollInterval() const {
    std::optional<std::chrono::milliseconds> shortest;
    for (const std::unique_ptr<Instrument>& instrument : instruments_)
        if (const auto interval = instrument->pollInterval(); interval && (!shortest || *interval < *shortest)) shortest = interval;
    return shortest;
}

bool InstrumentHost::poll(Renderer& main) {
    bool frame_needed = false;
    for (const std::unique_ptr<Instrument>& instrument : instruments_) frame_needed |= instrument->poll(main);
    return frame_needed;
}

void InstrumentHost::shaderFolderChanged(const fs::path& folder, const std::string& refusal) {
    for (const std::unique_ptr<Instrument>& instrument : instruments_) instrument->shaderFolderChanged(folder, refusal);
}

}  // namespace shadelab::app
