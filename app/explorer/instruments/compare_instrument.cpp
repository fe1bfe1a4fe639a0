#include "compare_instrument.h"

#include "shadelab/validity.h"
#include "term_views.h"
#include "widgets.h"

#include "shadelab/materials.h"
#include "shadelab/lighting_models.h"
#include "shadelab/mesh.h"
#include "shadelab/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

namespace shadelab::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kDifferenceMaxWidth = 360;        // |A - B| render width, pixels
constexpr auto kDifferenceDragInterval = std::chrono::milliseconds(120);  // while a slider is held

const char* shadingTitle(ShadingModel s) {
    switch (s) {
    case ShadingModel::Flat: return "Flat: one colour per polygon";
    case ShadingModel::Gouraud: return "Gouraud: lit per vertex";
    case ShadingModel::Phong: return "Phong: lit per pixel";
    }
    return "";
}

std::string formatScale(double v) { return formatShort(v, 3); }

}  // namespace

CompareInstrument::CompareInstrument(PaneSplit& split, MeshOverlays& overlays, WidgetRects& rects)
    : Instrument("compare", 1), split_(split), overlays_(overlays), rects_(rects) {}

void CompareInstrument::setLayout(ViewLayout layout) {
    if (split_.setLayout(layout) && layout != ViewLayout::Single) window_open_ = true;
}

void CompareInstrument::start(const InstrumentOptions& options) {
    for (const std::string& name : options.open) {
        if (name == "compare") setLayout(ViewLayout::CompareAB);
        else if (name == "shading") setLayout(ViewLayout::ShadingTriptych);
        else if (name == "difference") heat_map_open_ = true;
    }
}

void CompareInstrument::appendOpenNames(std::vector<std::string>& names) const {
    if (split_.viewLayout() == ViewLayout::CompareAB) names.emplace_back("compare");
    if (split_.viewLayout() == ViewLayout::ShadingTriptych) names.emplace_back("shading");
    if (heat_map_open_) names.emplace_back("difference");
}

std::optional<Image> CompareInstrument::screenshotPane(std::size_t pane, int width, int height, const InstrumentContext& context) {
    const std::vector<Scene> scenes = split_.paneScenes(context.scene);
    if (!heatMapInPane() || pane < scenes.size() || scenes.size() < 2) return std::nullopt;
    const DifferenceMap map = differenceOf(context.main.renderImage({scenes[0], context.obj}, width, height),
                                           split_.paneRenderer(1, context.main).renderImage({scenes[1], context.obj}, width, height));
    return heatMapImage(map, scaleFor(map), context.scene.srgb_output);
}

void CompareInstrument::drawMenuItems(Scene&) {
    const ViewLayout layout = split_.viewLayout();
    if (ImGui::MenuItem("Compare A | B side by side", "C", layout == ViewLayout::CompareAB)) runCommand(Command::ToggleCompare);
    if (ImGui::MenuItem("Flat, Gouraud and Phong side by side", "T", layout == ViewLayout::ShadingTriptych))
        runCommand(Command::ToggleShadingTriptych);
    ImGui::MenuItem("Difference |A - B| heat map", "D", &heat_map_open_);
    ImGui::MenuItem("Compare settings", nullptr, &window_open_);
}

bool CompareInstrument::runCommand(Command command) {
    const ViewLayout layout = split_.viewLayout();
    switch (command) {
    case Command::ToggleCompare:
        setLayout(layout == ViewLayout::CompareAB ? ViewLayout::Single : ViewLayout::CompareAB);
        return true;
    case Command::ToggleShadingTriptych:
        setLayout(layout == ViewLayout::ShadingTriptych ? ViewLayout::Single : ViewLayout::ShadingTriptych);
        return true;
    case Command::ToggleDifference: heat_map_open_ = !heat_map_open_; return true;
    default: return false;
    }
}

void CompareInstrument::drawWindow(InstrumentFrame& frame) {
    for (const char* transient : {"difference.image", "difference.legend"}) rects_.erase(transient);
    if (split_.viewLayout() == ViewLayout::CompareAB) split_.chooseOverridesFor(frame.scene);
    if (window_open_ && !frame.windows_hidden) compareWindow(frame.scene, frame.ui_scale);
    updateHeatMap(frame.scene, frame.main, frame.obj);
    if (!frame.windows_hidden) heatMapWindow(frame.scene, frame.ui_scale);
}

void CompareInstrument::drawPane(const PaneView& pane, PaneLayer layer) {
    if (layer == PaneLayer::Picture && pane.scene == nullptr && heatMapInPane()) drawHeatMapPane(pane);
    if (layer == PaneLayer::Labels && pane.scene != nullptr) drawCaption(pane);
}

void CompareInstrument::drawCaption(const PaneView& pane) {
    // What the pane shows, top-left (only when there is more than one, or a term is switched off).
    const Scene& s = *pane.scene;
    std::string caption;
    if (split_.viewLayout() == ViewLayout::CompareAB)
        caption = std::string(pane.index == 0 ? "A: " : "B: ") + describeScene(s, overriddenObject(s, split_.overrideTarget()));
    else if (split_.viewLayout() == ViewLayout::ShadingTriptych) caption = shadingTitle(s.shading);
    // A false-colour view does not depend on the term toggles, so they are not named over it.
    if (const auto view = termViewOf(s.options.terms); !pane.picture_replaced && (!view || *view != TermView::Sum)) {
        const std::string terms = view ? std::string(label(*view)) + " = " + formula(*view) : "some terms switched off";
        caption += (caption.empty() ? "" : "\n") + terms;
    }
    const std::string key = "pane." + std::to_string(pane.index) + ".caption";
    if (caption.empty()) {
        rects_.erase(key);
        return;
    }
    // Where the caption covers the picture (the layout file's readers, such as the web tests, leave it out).
    rects_[key] = drawCaptionBox(pane.list, ImVec2(pane.rect.x + 8.0f * pane.ui_scale, pane.rect.y + 6.0f * pane.ui_scale),
                                 caption.c_str());
}

void CompareInstrument::compareWindow(Scene& scene, float ui_scale) {
    const PaneRect& viewport_ = split_.viewport();
    // In the lower left corner, where a centred object leaves the pane empty, and clear of the panes'
    // captions at the top.
    ImGui::SetNextWindowPos(ImVec2(viewport_.x + 8.0f * ui_scale, viewport_.y + viewport_.h - 8.0f * ui_scale),
                            ImGuiCond_FirstUseEver, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(390.0f * ui_scale, 0.0f), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Compare", &window_open_)) {
        ImGui::End();
        return;
    }
    recordWindow(rects_, "compare.window");
    int choice = static_cast<int>(split_.viewLayout());
    ImGui::RadioButton("One view", &choice, static_cast<int>(ViewLayout::Single));
    ImGui::SameLine();
    ImGui::RadioButton("A | B", &choice, static_cast<int>(ViewLayout::CompareAB));
    recordItem(rects_, "compare.split");
    ImGui::SameLine();
    ImGui::RadioButton("Flat | Gouraud | Phong", &choice, static_cast<int>(ViewLayout::ShadingTriptych));
    recordItem(rects_, "compare.triptych");
    setLayout(static_cast<ViewLayout>(choice));

    if (split_.viewLayout() == ViewLayout::CompareAB) {
        split_.chooseOverridesFor(scene);
        SceneOverrides& o = split_.overrides();
        ImGui::TextDisabled("Left: A, the scene the panel edits. Right: B = A, except:");
        bool own_model = o.model.has_value();
        if (ImGui::Checkbox("its own lighting model", &own_model)) {
            o.model = own_model ? std::optional(nextModel(scene.model)) : std::nullopt;
        }
        if (o.model) {
            ImGui::Indent();
            for (const LightingModelInfo& m : lightingModels()) {
                if (m.id != lightingModels().front().id) ImGui::SameLine();
                const std::string label = std::string(m.name) + "##B";
                if (ImGui::RadioButton(label.c_str(), *o.model == m.id)) o.model = m.id;
            }
            ImGui::Unindent();
        }
        bool own_shading = o.shading.has_value();
        if (ImGui::Checkbox("its own shading", &own_shading))
            o.shading = own_shading ? std::optional(scene.shading) : std::nullopt;
        if (o.shading) {
            ImGui::Indent();
            for (ShadingModel s : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
                if (s != ShadingModel::Flat) ImGui::SameLine();
                const std::string text = std::string(toString(s)) + "##B";
                if (ImGui::RadioButton(text.c_str(), *o.shading == s)) o.shading = s;
            }
            ImGui::Unindent();
        }
        bool own_material = o.material.has_value();
        if (ImGui::Checkbox("its own material", &own_material))
            o.material = own_material ? std::optional(scene.objects[overriddenObject(scene, split_.overrideTarget())].material)
                                      : std::nullopt;
        if (o.material) {
            ImGui::Indent();
            const std::string current = materialDisplayName(*o.material);
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
            if (ImGui::BeginCombo("Material##B", current.c_str())) {
                for (const NamedMaterial& entry : materialLibrary()) {
                    const std::string name(entry.name);
                    if (ImGui::Selectable(name.c_str(), entry.material == *o.material)) o.material = entry.material;
                }
                ImGui::EndCombo();
            }
            // The panel's logarithmic shininess slider (widgets.h), 1 to 1000.
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
            shininessSlider("##shininessB", o.material->shininess);
            // A scene of several objects: B changes the selected one (or all, with the shared material).
            if (scene.objects.size() > 1) {
                if (split_.overrideTarget().all)
                    ImGui::TextDisabled("on every object (same material for all)");
                else
                    ImGui::TextDisabled("on %s (the selection)", scene.objects[overriddenObject(scene, split_.overrideTarget())].name.c_str());
            }
            ImGui::Unindent();
        }
        if (ImGui::Button("Swap A and B")) {
            // Exchanges exactly the overridden fields, so B becomes what A was and vice versa.
            const Scene b = split_.sceneB(scene);
            SceneOverrides swapped = o;
            if (o.model) swapped.model = scene.model;
            if (o.shading) swapped.shading = scene.shading;
            if (o.material) swapped.material = scene.objects[overriddenObject(scene, split_.overrideTarget())].material;
            scene = b;
            o = swapped;
        }
        ImGui::SameLine();
        ImGui::Checkbox("|A - B| heat map (D)", &heat_map_open_);
        if (heat_map_open_) scaleControls();
    } else if (split_.viewLayout() == ViewLayout::ShadingTriptych) {
        ImGui::TextWrapped("Gouraud lights the vertices only and interpolates the colours: on a coarse mesh a highlight "
                           "that falls between vertices is blurred or missed. Phong lights every pixel and finds it.");
        MeshDesc& mesh = scene.objects[overriddenObject(scene, OverrideTarget{split_.overrideTarget().object, false})].mesh;
        if (mesh.shape == MeshShape::Obj) {
            ImGui::TextDisabled("Tessellation: an OBJ model has a fixed mesh.");
        } else {
            const DetailRange range = detailRange(mesh.shape);
            // A useful teaching range: coarse enough to see the facets, fine enough to converge.
            const int shown_max = mesh.shape == MeshShape::Icosphere ? range.max : std::min(range.max, 96);
            int detail = std::clamp(mesh.detail, range.min, std::max(range.min, shown_max));
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
            if (ImGui::SliderInt("Tessellation", &detail, range.min, shown_max) && checkMeshDetail(mesh.shape, detail).empty())
                mesh.detail = detail;
            recordItem(rects_, "compare.tessellation");
            if (mesh.detail > shown_max) ImGui::TextDisabled("(the mesh has detail %d, past the slider's end)", mesh.detail);
        }
    } else {
        ImGui::TextDisabled("Split the viewport to compare two lighting setups.");
    }
    ImGui::Separator();
    overlays_.drawSwitches();
    ImGui::End();
}

bool CompareInstrument::heatMapInPane() const { return split_.viewLayout() == ViewLayout::CompareAB && heat_map_open_; }

void CompareInstrument::updateHeatMap(const Scene& a, Renderer& main, const ResolvedObjs& obj) {
    const std::vector<PaneRect>& panes = split_.panes();
    if (!heat_map_open_ || panes.empty()) return;
    // The size of the pane the map is shown in (the third pane of A | B | |A - B|, else A's), at most
    // kDifferenceMaxWidth wide: the map then frames the scene exactly as A and B do.
    const std::size_t shown_in = heatMapInPane() && panes.size() > 2 ? 2 : 0;
    const PaneRect& pane = panes[shown_in];
    const int width = std::clamp(split_.pixels()[shown_in].width, 16, kDifferenceMaxWidth);
    const int height = std::max(16, static_cast<int>(std::lround(width * static_cast<double>(pane.h) / std::max(1.0f, pane.w))));
    // A and B as the panes show them (a split view widens narrow panes' cameras).
    Scene shown_a = a;
    Scene b = split_.sceneB(a);
    if (split_.viewLayout() != ViewLayout::Single) {
        const double aspect = static_cast<double>(width) / height;
        shown_a.camera = fitCameraToPane(a.camera, aspect);
        b.camera = fitCameraToPane(b.camera, aspect);
    }
    Rendered& r = rendered_;
    const bool stale = !r.a || !(*r.a == shown_a) || !r.b || !(*r.b == b) || r.width != width || r.height != height;
    // While a slider is held, re-render a few times a second rather than every frame.
    const bool may_render = !ImGui::IsAnyItemActive() || Clock::now() - r.when > kDifferenceDragInterval;
    bool repaint = false;
    if (stale && may_render) {
        r.when = Clock::now();
        r.a = shown_a;
        r.b = b;
        r.width = width;
        r.height = height;
        try {
            const Image image_a = main.renderImage({shown_a, obj}, width, height);
            const Image image_b = split_.paneRenderer(1, main).renderImage({b, obj}, width, height);
            map_ = differenceOf(image_a, image_b);
            error_.clear();
        } catch (const std::exception& e) {
            error_ = e.what();
            map_ = DifferenceMap{};
        }
        repaint = true;
    }
    const double scale = scaleFor(map_);
    if ((repaint || scale != shown_scale_) && map_.width > 0) {
        texture_.upload(heatMapRgba(map_, scale), map_.width, map_.height);
        shown_scale_ = scale;
    }
}

float CompareInstrument::drawHeatLegend(ImDrawList* list, ImVec2 at, float width) {
    const float bar_h = ImGui::GetFontSize() * 0.9f;
    constexpr int kSegments = 48;
    drawColourBar(list, at, width, bar_h, heatLegend(kSegments + 1));
    rects_["difference.legend"] = WidgetRect{at.x, at.y, width, bar_h};
    // The scale's numbers under the bar: 0, the middle and the top (the largest difference, or the
    // fixed top the user chose).
    const std::string mid = formatScale(0.5 * shown_scale_);
    const std::string hi = formatScale(shown_scale_);
    const float text_y = at.y + bar_h + 2.0f;
    const ImU32 text_colour = ImGui::GetColorU32(ImGuiCol_Text);
    list->AddText(ImVec2(at.x, text_y), text_colour, "0");
    list->AddText(ImVec2(at.x + 0.5f * (width - ImGui::CalcTextSize(mid.c_str()).x), text_y), text_colour, mid.c_str());
    list->AddText(ImVec2(at.x + width - ImGui::CalcTextSize(hi.c_str()).x, text_y), text_colour, hi.c_str());
    return bar_h + 2.0f + ImGui::GetTextLineHeight();
}

std::string CompareInstrument::heatMapStats() const {
    const DifferenceMap& m = map_;
    char text[200];
    std::snprintf(text, sizeof text, "max %s  mean %s\n%.1f%% of the pixels differ by > 1/255", formatScale(m.max).c_str(),
                  formatScale(m.mean).c_str(), 100.0 * m.differing_fraction);
    std::string out = text;
    if (m.nonfinite > 0) out += "  (" + std::to_string(m.nonfinite) + " NaN/inf pixels shown as 0)";
    return out;
}

void CompareInstrument::scaleControls() {
    ImGui::Checkbox("Scale to the largest difference", &auto_scale_);
    if (!auto_scale_) {
        double typed = fixed_scale_;
        const double lo = 1e-4, hi = 10.0;
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
        if (ImGui::DragScalar("top of the scale", ImGuiDataType_Double, &typed, 0.001f, &lo, &hi, "%.4g",
                              ImGuiSliderFlags_Logarithmic) &&
            std::isfinite(typed) && typed > 0.0) {
            fixed_scale_ = typed;
        }
    }
}

void CompareInstrument::heatMapWindow(const Scene& a, float ui_scale) {
    if (!heat_map_open_ || split_.panes().empty() || heatMapInPane()) return;
    const PaneRect& viewport_ = split_.viewport();
    const Scene b = split_.sceneB(a);
    // First shown in the lower right corner, the map about 30% of the viewport's height.
    const float map_ratio = rendered_.width > 0 ? static_cast<float>(rendered_.height) / static_cast<float>(rendered_.width) : 0.75f;
    const float first_width = std::clamp(0.3f * viewport_.h / map_ratio, 180.0f * ui_scale, 320.0f * ui_scale);
    ImGui::SetNextWindowPos(ImVec2(viewport_.x + viewport_.w - 8.0f * ui_scale, viewport_.y + viewport_.h - 8.0f * ui_scale),
                            ImGuiCond_FirstUseEver, ImVec2(1.0f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(first_width + 2.0f * ImGui::GetStyle().WindowPadding.x, 0.0f), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Difference |A - B|", &heat_map_open_)) {
        ImGui::End();
        return;
    }
    const std::size_t shown = overriddenObject(a, split_.overrideTarget());
    ImGui::TextDisabled("A: %s", describeScene(a, shown).c_str());
    ImGui::TextDisabled("B: %s", describeScene(b, shown).c_str());
    if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, errorTextColour());
        ImGui::TextWrapped("Cannot render: %s", error_.c_str());
        ImGui::PopStyleColor();
    }
    if (texture_.valid()) {
        // As wide as the window, but never taller than about half the viewport.
        const float ratio = static_cast<float>(texture_.height()) / static_cast<float>(texture_.width());
        const float shown_w = std::max(64.0f, std::min(ImGui::GetContentRegionAvail().x, 0.5f * viewport_.h / ratio));
        ImGui::Image(texture_.imguiId(), ImVec2(shown_w, shown_w * ratio));
        recordItem(rects_, "difference.image");
        const float used = drawHeatLegend(ImGui::GetWindowDrawList(), ImGui::GetCursorScreenPos(), shown_w);
        ImGui::Dummy(ImVec2(shown_w, used));
        ImGui::TextWrapped("%s", heatMapStats().c_str());
        ImGui::TextDisabled("Per pixel: the largest channel of |A - B|, linear (1 = full white).");
    }
    scaleControls();
    ImGui::End();
}

void CompareInstrument::drawHeatMapPane(const PaneView& view) {
    ImDrawList* list = view.list;
    const PaneRect& pane = view.rect;
    const float pad = 8.0f * view.ui_scale;
    const float line = ImGui::GetTextLineHeightWithSpacing();
    const ImU32 text_colour = IM_COL32(235, 235, 235, 255);
    if (!error_.empty()) {
        list->AddText(nullptr, 0.0f, ImVec2(pane.x + pad, pane.y + pad), IM_COL32(255, 110, 90, 255),
                      ("Cannot render: " + error_).c_str(), nullptr, pane.w - 2.0f * pad);
    } else if (texture_.valid()) {
        // The map fills the pane above its scale, framed like A and B (same aspect, same camera).
        const float legend_h = 4.0f * line + pad;  // the bar, its numbers and two lines of statistics
        const float room_h = std::max(16.0f, pane.h - legend_h);
        const float ratio = static_cast<float>(texture_.height()) / static_cast<float>(texture_.width());
        const float w = std::min(pane.w, room_h / ratio), h = w * ratio;
        const ImVec2 min(pane.x + 0.5f * (pane.w - w), pane.y);
        list->AddImage(texture_.imguiId(), min, ImVec2(min.x + w, min.y + h));
        rects_["difference.image"] = WidgetRect{min.x, min.y, w, h};
        const float legend_w = pane.w - 2.0f * pad;
        const float below = drawHeatLegend(list, ImVec2(pane.x + pad, pane.y + h + 0.5f * pad), legend_w);
        list->AddText(ImVec2(pane.x + pad, pane.y + h + 0.5f * pad + below), text_colour, heatMapStats().c_str());
    }
    drawCaptionBox(list, ImVec2(pane.x + pad, pane.y + 6.0f * view.ui_scale), "|A - B|: largest channel, linear");
}

}  // namespace shadelab::app
