#include "explorer_instruments.h"

#include "common/data_dir.h"
#include "edit_checks.h"
#include "probe_overlay.h"
#include "slider_mappings.h"
#include "term_views.h"

#include "shadelab/materials.h"
#include "shadelab/mesh.h"
#include "shadelab/probe.h"

#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>

namespace shadelab::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr float kPaneGap = 3.0f;                // window units between panes
constexpr int kDifferenceMaxWidth = 360;        // |A - B| render width, pixels
constexpr auto kDifferenceDragInterval = std::chrono::milliseconds(120);  // while a slider is held
constexpr std::size_t kMaxOverlaySegments = 40000;  // ImDrawList lines per overlay and pane

ImVec4 errorColour() { return {1.0f, 0.4f, 0.35f, 1.0f}; }
ImVec4 okColour() { return {0.55f, 0.85f, 0.55f, 1.0f}; }

std::string materialName(const Material& m) {
    for (const NamedMaterial& entry : materialLibrary()) {
        if (entry.material == m) return std::string(entry.name);
    }
    return "custom material";
}

std::string describe(const Scene& s) {
    return std::string(s.model == LightingModel::Phong ? "Phong" : "Blinn-Phong") + ", " + toString(s.shading) +
           " shading, " + materialName(s.objects[0].material);
}

const char* shadingTitle(ShadingModel s) {
    switch (s) {
    case ShadingModel::Flat: return "Flat: one colour per polygon";
    case ShadingModel::Gouraud: return "Gouraud: lit per vertex";
    case ShadingModel::Phong: return "Phong: lit per pixel";
    }
    return "";
}

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "(cannot read " + path.string() + ")";
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string formatScale(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

void drawSegments(ImDrawList* list, const std::vector<ScreenSegment>& segments, ImU32 colour, float thickness) {
    for (const ScreenSegment& s : segments) {
        list->AddLine(ImVec2(static_cast<float>(s.from.x), static_cast<float>(s.from.y)),
                      ImVec2(static_cast<float>(s.to.x), static_cast<float>(s.to.y)), colour, thickness);
    }
}

}  // namespace

const std::vector<std::string>& instrumentNames() {
    static const std::vector<std::string> names{"probe",  "compare", "shading", "difference", "plots",    "export",
                                                "shaders", "lecture", "challenge", "wireframe", "normals"};
    return names;
}

ExplorerInstruments::ExplorerInstruments(const InstrumentOptions& options) : startup_probe_(options.probe_fraction) {
    shaders_.folder_input = options.shader_dir.empty() ? shaderSourceDir().string() : options.shader_dir.string();
    plots_.select_tab = options.plots_tab;
    for (const std::string& name : options.open) {
        if (name == "probe") {
            probe_tool_ = true;
            probe_window_open_ = true;
        } else if (name == "compare") {
            setLayout(ViewLayout::CompareAB);
        } else if (name == "shading") {
            setLayout(ViewLayout::ShadingTriptych);
        } else if (name == "difference") {
            difference_.open = true;
        } else if (name == "plots") {
            plots_open_ = true;
        } else if (name == "export") {
            export_open_ = true;
        } else if (name == "shaders") {
            shaders_.window_open = true;
        } else if (name == "lecture") {
            lecture_open_ = true;
            if (instruments::openLecture(lecture_, instruments::defaultLectureIndex()) && options.lecture_step > 1) {
                const std::size_t step = static_cast<std::size_t>(options.lecture_step) - 1;
                lecture_.lecture->goTo(std::min(step, lecture_.lecture->size() - 1));
            }
        } else if (name == "challenge") {
            challenge_open_ = true;
        } else if (name == "wireframe") {
            overlays_.wireframe = true;
        } else if (name == "normals") {
            overlays_.normals_per_face = true;
        }
    }
    if (startup_probe_) probe_window_open_ = true;
    if (options.false_color_view) {
        false_color_.view = options.false_color_view;
        false_color_.light = options.false_color_light.value_or(0);
        false_color_.choose_light = !options.false_color_light.has_value();
    }
}

// ---- layout --------------------------------------------------------------------------------------

void ExplorerInstruments::setLayout(ViewLayout layout) {
    if (layout == layout_) return;
    layout_ = layout;
    // A probed pixel belongs to a pane that just changed size: the point would no longer be under it.
    probe_.clear();
    probe_pane_ = 0;
    if (layout != ViewLayout::Single) compare_window_open_ = true;
}

void ExplorerInstruments::layout(const PaneRect& viewport, int, int framebuffer_height, float scale_x, float scale_y) {
    viewport_ = viewport;
    // A | B gets a third pane for |A - B| when the heat map is on; the triptych has three.
    const int count = layout_ == ViewLayout::Single ? 1 : layout_ == ViewLayout::CompareAB ? (difference_.open ? 3 : 2) : 3;
    if (count != static_cast<int>(panes_.size()) && !panes_.empty()) {
        // The probed pixel's pane changed size: the point would no longer be under it.
        probe_.clear();
    }
    panes_ = splitPanes(viewport, count, count == 1 ? 0.0f : kPaneGap);
    pane_pixels_.clear();
    for (std::size_t i = 0; i < panes_.size(); ++i) {
        pane_pixels_.push_back(app::panePixels(panes_[i], scale_x, scale_y, framebuffer_height));
        const std::string name = "pane." + std::to_string(i);
        rects_[name] = WidgetRect{panes_[i].x, panes_[i].y, panes_[i].w, panes_[i].h};
    }
    for (std::size_t i = panes_.size(); i < 3; ++i) rects_.erase("pane." + std::to_string(i));
}

Scene ExplorerInstruments::sceneB(const Scene& a) const {
    return deriveSceneB(a, compare_.overrides_set ? compare_.overrides : contrastingOverrides(a));
}

std::vector<Scene> ExplorerInstruments::paneScenes(const Scene& a) const {
    std::vector<Scene> scenes;
    switch (layout_) {
    case ViewLayout::Single: return {a};
    case ViewLayout::CompareAB: scenes = {a, sceneB(a)}; break;
    case ViewLayout::ShadingTriptych: {
        const auto three = shadingTriptych(a);
        scenes.assign(three.begin(), three.end());
        break;
    }
    }
    // Side-by-side panes are narrow: widen their view so each shows the whole object.
    for (std::size_t i = 0; i < scenes.size() && i < panes_.size(); ++i) {
        if (panes_[i].w > 0.0f && panes_[i].h > 0.0f)
            scenes[i].camera = fitCameraToPane(scenes[i].camera, static_cast<double>(panes_[i].w) / panes_[i].h);
    }
    return scenes;
}

Renderer& ExplorerInstruments::paneRenderer(int pane, Renderer& main) {
    if (pane <= 0 || pane >= static_cast<int>(pane_renderers_.size())) return main;
    std::optional<Renderer>& slot = pane_renderers_[static_cast<std::size_t>(pane)];
    if (!slot) {
        slot.emplace(shaders_.folder_in_use);
        slot->options() = main.options();
    }
    return *slot;
}

// ---- input ---------------------------------------------------------------------------------------

bool ExplorerInstruments::probesOnClick(int mods) const { return probe_tool_ || (mods & kModControl) != 0; }

bool ExplorerInstruments::probeAt(double x, double y, const Scene& a, Renderer& main, const fs::path& obj) {
    const std::optional<int> pane = paneAt(panes_, x, y);
    if (!pane) return false;
    const std::size_t i = static_cast<std::size_t>(*pane);
    const std::optional<PanePixel> pixel = pixelInPane(panes_[i], pane_pixels_[i], x, y);
    if (!pixel) return false;
    const std::vector<Scene> scenes = paneScenes(a);
    if (i >= scenes.size()) return false;  // the |A - B| pane shows no scene
    probe_pane_ = *pane;
    probe_window_open_ = true;
    return probe_.pick(paneRenderer(*pane, main), scenes[i], obj, pixel->x, pixel->y, pane_pixels_[i].width,
                       pane_pixels_[i].height);
}

void ExplorerInstruments::afterFirstFrame(const Scene& a, Renderer& main, const fs::path& obj) {
    if (!startup_probe_ || panes_.empty()) return;
    const PaneRect& pane = panes_.front();
    const double x = pane.x + std::clamp((*startup_probe_)[0], 0.0, 1.0) * (pane.w - 1.0f);
    const double y = pane.y + std::clamp((*startup_probe_)[1], 0.0, 1.0) * (pane.h - 1.0f);
    startup_probe_.reset();
    probeAt(x, y, a, main, obj);
}

std::string ExplorerInstruments::probeSummary(const Scene& a) const {
    if (!probe_.hasPoint()) return {};
    const std::vector<Scene> scenes = paneScenes(a);
    const Scene& s = scenes[static_cast<std::size_t>(std::clamp(probe_pane_, 0, static_cast<int>(scenes.size()) - 1))];
    const instruments::ProbePoint& p = *probe_.point();
    const ProbeReport report = shadelab::probeAt(s, p.position, p.normal, p.gpu_color, instruments::probedObject(s, p));
    char line[320];
    std::snprintf(line, sizeof line,
                  "probe pane=%d pixel=%d,%d reference=%.6f,%.6f,%.6f gpu=%.6f,%.6f,%.6f max_difference=%.3g", probe_pane_,
                  p.pixel_x, p.pixel_y, report.reference.x, report.reference.y, report.reference.z, report.gpu.x,
                  report.gpu.y, report.gpu.z, report.max_difference);
    return line;
}

bool ExplorerInstruments::runCommand(Command command) {
    switch (command) {
    case Command::ToggleProbeTool:
        probe_tool_ = !probe_tool_;
        if (probe_tool_) probe_window_open_ = true;
        return true;
    case Command::ToggleCompare:
        setLayout(layout_ == ViewLayout::CompareAB ? ViewLayout::Single : ViewLayout::CompareAB);
        return true;
    case Command::ToggleShadingTriptych:
        setLayout(layout_ == ViewLayout::ShadingTriptych ? ViewLayout::Single : ViewLayout::ShadingTriptych);
        return true;
    case Command::ToggleDifference: difference_.open = !difference_.open; return true;
    case Command::ToggleWireframe: overlays_.wireframe = !overlays_.wireframe; return true;
    case Command::TogglePlots: plots_open_ = !plots_open_; return true;
    case Command::FalseColorNDotL:
    case Command::FalseColorAttenuation:
    case Command::FalseColorSpot:
    case Command::FalseColorNormal: {
        // The key of the view on screen goes back to the shaded picture.
        const std::optional<FalseColorView> view = falseColorViewFor(command);
        setFalseColorView(false_color_.view == view ? std::nullopt : view);
        return true;
    }
    default: return false;
    }
}

// ---- menu ----------------------------------------------------------------------------------------

void ExplorerInstruments::drawMenu(Scene& scene) {
    if (!ImGui::BeginMenu("Instruments")) return;
    ImGui::MenuItem("Vector probe tool (click the object)", "V", &probe_tool_);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Ctrl+click probes a point at any time; left drag still orbits then.");
    ImGui::MenuItem("Probe window", nullptr, &probe_window_open_);
    ImGui::Separator();
    if (ImGui::MenuItem("Compare A | B side by side", "C", layout_ == ViewLayout::CompareAB)) runCommand(Command::ToggleCompare);
    if (ImGui::MenuItem("Flat, Gouraud and Phong side by side", "T", layout_ == ViewLayout::ShadingTriptych))
        runCommand(Command::ToggleShadingTriptych);
    ImGui::MenuItem("Difference |A - B| heat map", "D", &difference_.open);
    ImGui::MenuItem("Compare settings", nullptr, &compare_window_open_);
    ImGui::Separator();
    ImGui::MenuItem("Wireframe overlay", "W", &overlays_.wireframe);
    ImGui::MenuItem("Normals per vertex (glyphs)", nullptr, &overlays_.normals_per_vertex);
    ImGui::MenuItem("Normals per face (glyphs)", nullptr, &overlays_.normals_per_face);
    ImGui::Separator();
    const std::optional<TermView> current = termViewOf(scene.options.terms);
    const std::array<const char*, 4> keys{"4", "5", "6", "7"};
    for (std::size_t i = 0; i < kTermViews.size(); ++i) {
        const std::string text = std::string("Terms: ") + label(kTermViews[i]);
        if (ImGui::MenuItem(text.c_str(), keys[i], current == kTermViews[i])) scene.options.terms = termsFor(kTermViews[i]);
    }
    ImGui::Separator();
    // The false-colour views: a display mode of the panes, not a scene setting (not saved).
    for (FalseColorView view : kFalseColorViews) {
        const std::string text = std::string("False colour: ") + label(view);
        if (ImGui::MenuItem(text.c_str(), falseColorKey(view), false_color_.view == view))
            setFalseColorView(false_color_.view == view ? std::nullopt : std::optional(view));
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", falseColorDescription(view));
    }
    if (scene.lights.size() > 1 && ImGui::BeginMenu("False-colour light")) {
        for (int i = 0; i < static_cast<int>(scene.lights.size()); ++i) {
            if (ImGui::MenuItem(lightChoiceLabel(scene, i).c_str(), nullptr, false_color_.light == i)) {
                false_color_.light = i;
                false_color_.choose_light = false;
            }
        }
        ImGui::EndMenu();
    }
    ImGui::Separator();
    ImGui::MenuItem("Plots: lobes, polar, alpha <-> beta, attenuation", "G", &plots_open_);
    ImGui::MenuItem("Export: GLSL, C++, JSON", nullptr, &export_open_);
    ImGui::MenuItem("Live shaders", nullptr, &shaders_.window_open);
    ImGui::MenuItem("Lecture mode", nullptr, &lecture_open_);
    ImGui::MenuItem("Challenge mode", nullptr, &challenge_open_);
    ImGui::EndMenu();
}

// ---- windows -------------------------------------------------------------------------------------

void ExplorerInstruments::recordItem(const char* name) {
    const ImVec2 min = ImGui::GetItemRectMin();
    const ImVec2 size = ImGui::GetItemRectSize();
    rects_[name] = WidgetRect{min.x, min.y, size.x, size.y};
}

InstrumentRequests ExplorerInstruments::drawWindows(Scene& scene, Renderer& main, const fs::path& obj, int selected_light,
                                                    float ui_scale) {
    InstrumentRequests requests;
    for (const char* transient : {"probe.legend", "difference.image", "difference.legend", "shaders.error", "probe.window",
                                  "falsecolor.window", "falsecolor.light"})
        rects_.erase(transient);
    for (std::size_t i = 0; i < false_color_.panes.size(); ++i) {
        rects_.erase("falsecolor.image." + std::to_string(i));
        rects_.erase("falsecolor.legend." + std::to_string(i));
    }
    if (!compare_.overrides_set && layout_ == ViewLayout::CompareAB) {
        compare_.overrides = contrastingOverrides(scene);
        compare_.overrides_set = true;
    }
    const ImVec2 corner(viewport_.x, viewport_.y);

    if (compare_window_open_) compareWindow(scene, ui_scale);

    if (probe_window_open_) {
        const std::vector<Scene> scenes = paneScenes(scene);
        probe_pane_ = std::clamp(probe_pane_, 0, static_cast<int>(scenes.size()) - 1);
        // The probe window keeps to the viewport's lower left, narrow enough to leave the object in view.
        ImGui::SetNextWindowPos(ImVec2(corner.x + 8.0f * ui_scale, corner.y + viewport_.h - 8.0f * ui_scale),
                                ImGuiCond_FirstUseEver, ImVec2(0.0f, 1.0f));
        ImGui::SetNextWindowSizeConstraints(ImVec2(260.0f * ui_scale, 160.0f * ui_scale),
                                            ImVec2(std::max(300.0f, viewport_.w * 0.55f), std::max(200.0f, viewport_.h * 0.6f)));
        probe_.drawWindow(scenes[static_cast<std::size_t>(probe_pane_)], paneRenderer(probe_pane_, main), obj,
                          &probe_window_open_);
        if (!probe_window_open_) probe_tool_ = false;
    }

    updateDifference(scene, main, obj);
    differenceWindow(scene, ui_scale);
    updateFalseColor(scene, main, obj);
    falseColorWindow(scene, ui_scale);

    if (plots_open_) {
        ImGui::SetNextWindowPos(ImVec2(corner.x + 8.0f * ui_scale, corner.y + 8.0f * ui_scale), ImGuiCond_FirstUseEver);
        instruments::drawPlotsWindow(scene, selected_light, plots_, &plots_open_);
    }
    if (export_open_) {
        ImGui::SetNextWindowPos(ImVec2(corner.x + 40.0f * ui_scale, corner.y + 40.0f * ui_scale), ImGuiCond_FirstUseEver);
        instruments::drawExportWindow(scene, export_, &export_open_);
    }
    if (lecture_open_) {
        ImGui::SetNextWindowPos(ImVec2(corner.x + 8.0f * ui_scale, corner.y + viewport_.h - 8.0f * ui_scale),
                                ImGuiCond_FirstUseEver, ImVec2(0.0f, 1.0f));
        if (auto step = instruments::drawLectureWindow(lecture_, &lecture_open_)) {
            requests.open_preset = *step;
            requests.lecture_step = true;
        }
    }
    if (challenge_open_) {
        ImGui::SetNextWindowPos(ImVec2(corner.x + 8.0f * ui_scale, corner.y + 8.0f * ui_scale), ImGuiCond_FirstUseEver);
        if (instruments::drawChallengeWindow(challenge_, scene, main, &challenge_open_)) requests.scene_replaced = true;
    }
    if (shaders_.window_open) shadersWindow(main, requests, ui_scale);
    return requests;
}

void ExplorerInstruments::compareWindow(Scene& scene, float ui_scale) {
    // In the lower left corner, where a centred object leaves the pane empty, and clear of the panes'
    // captions at the top.
    ImGui::SetNextWindowPos(ImVec2(viewport_.x + 8.0f * ui_scale, viewport_.y + viewport_.h - 8.0f * ui_scale),
                            ImGuiCond_FirstUseEver, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(390.0f * ui_scale, 0.0f), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Compare", &compare_window_open_)) {
        ImGui::End();
        return;
    }
    recordRect("compare.window", PaneRect{ImGui::GetWindowPos().x, ImGui::GetWindowPos().y, ImGui::GetWindowSize().x,
                                          ImGui::GetWindowSize().y});
    int choice = static_cast<int>(layout_);
    ImGui::RadioButton("One view", &choice, static_cast<int>(ViewLayout::Single));
    ImGui::SameLine();
    ImGui::RadioButton("A | B", &choice, static_cast<int>(ViewLayout::CompareAB));
    recordItem("compare.split");
    ImGui::SameLine();
    ImGui::RadioButton("Flat | Gouraud | Phong", &choice, static_cast<int>(ViewLayout::ShadingTriptych));
    recordItem("compare.triptych");
    setLayout(static_cast<ViewLayout>(choice));

    if (layout_ == ViewLayout::CompareAB) {
        if (!compare_.overrides_set) {
            compare_.overrides = contrastingOverrides(scene);
            compare_.overrides_set = true;
        }
        SceneOverrides& o = compare_.overrides;
        ImGui::TextDisabled("Left: A, the scene the panel edits. Right: B = A, except:");
        bool own_model = o.model.has_value();
        if (ImGui::Checkbox("its own lighting model", &own_model)) {
            const LightingModel other = scene.model == LightingModel::Phong ? LightingModel::BlinnPhong : LightingModel::Phong;
            o.model = own_model ? std::optional(other) : std::nullopt;
        }
        if (o.model) {
            ImGui::Indent();
            if (ImGui::RadioButton("Phong##B", *o.model == LightingModel::Phong)) o.model = LightingModel::Phong;
            ImGui::SameLine();
            if (ImGui::RadioButton("Blinn-Phong##B", *o.model == LightingModel::BlinnPhong)) o.model = LightingModel::BlinnPhong;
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
            o.material = own_material ? std::optional(scene.objects[0].material) : std::nullopt;
        if (o.material) {
            ImGui::Indent();
            const std::string current = materialName(*o.material);
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
            if (ImGui::BeginCombo("Material##B", current.c_str())) {
                for (const NamedMaterial& entry : materialLibrary()) {
                    const std::string name(entry.name);
                    if (ImGui::Selectable(name.c_str(), entry.material == *o.material)) o.material = entry.material;
                }
                ImGui::EndCombo();
            }
            // The panel's logarithmic shininess mapping (slider_mappings.h), 1 to 1000.
            double t = std::clamp(shininessToSlider(o.material->shininess), 0.0, 1.0);
            const double t_min = 0.0, t_max = 1.0;
            char text[48];
            std::snprintf(text, sizeof text, "shininess %.1f", o.material->shininess);
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
            if (ImGui::SliderScalar("##shininessB", ImGuiDataType_Double, &t, &t_min, &t_max, text,
                                    ImGuiSliderFlags_NoInput | ImGuiSliderFlags_NoRoundToFormat)) {
                o.material->shininess = sliderToShininess(t);
            }
            ImGui::Unindent();
        }
        if (ImGui::Button("Swap A and B")) {
            // Exchanges exactly the overridden fields, so B becomes what A was and vice versa.
            const Scene b = sceneB(scene);
            SceneOverrides swapped = o;
            if (o.model) swapped.model = scene.model;
            if (o.shading) swapped.shading = scene.shading;
            if (o.material) swapped.material = scene.objects[0].material;
            scene = b;
            o = swapped;
        }
        ImGui::SameLine();
        ImGui::Checkbox("|A - B| heat map (D)", &difference_.open);
        if (difference_.open) differenceScaleControls();
    } else if (layout_ == ViewLayout::ShadingTriptych) {
        ImGui::TextWrapped("Gouraud lights the vertices only and interpolates the colours: on a coarse mesh a highlight "
                           "that falls between vertices is blurred or missed. Phong lights every pixel and finds it.");
        MeshDesc& mesh = scene.objects[0].mesh;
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
            recordItem("compare.tessellation");
            if (mesh.detail > shown_max) ImGui::TextDisabled("(the mesh has detail %d, past the slider's end)", mesh.detail);
        }
    } else {
        ImGui::TextDisabled("Split the viewport to compare two lighting setups.");
    }
    ImGui::Separator();
    ImGui::Checkbox("Wireframe (W)", &overlays_.wireframe);
    ImGui::SameLine();
    ImGui::Checkbox("Normals: vertex", &overlays_.normals_per_vertex);
    ImGui::SameLine();
    ImGui::Checkbox("face", &overlays_.normals_per_face);
    if (!overlays_.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, errorColour());
        ImGui::TextWrapped("%s", overlays_.error.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::End();
}

bool ExplorerInstruments::differenceInPane() const { return layout_ == ViewLayout::CompareAB && difference_.open; }

void ExplorerInstruments::updateDifference(const Scene& a, Renderer& main, const fs::path& obj) {
    DifferenceState& d = difference_;
    if (!d.open || panes_.empty()) return;
    // The size of the pane the map is shown in (the third pane of A | B | |A - B|, else A's), at most
    // kDifferenceMaxWidth wide: the map then frames the scene exactly as A and B do.
    const std::size_t shown_in = differenceInPane() && panes_.size() > 2 ? 2 : 0;
    const PaneRect& pane = panes_[shown_in];
    const int width = std::clamp(pane_pixels_[shown_in].width, 16, kDifferenceMaxWidth);
    const int height = std::max(16, static_cast<int>(std::lround(width * static_cast<double>(pane.h) / std::max(1.0f, pane.w))));
    // A and B as the panes show them (a split view widens narrow panes' cameras).
    Scene shown_a = a;
    Scene b = sceneB(a);
    if (layout_ != ViewLayout::Single) {
        const double aspect = static_cast<double>(width) / height;
        shown_a.camera = fitCameraToPane(a.camera, aspect);
        b.camera = fitCameraToPane(b.camera, aspect);
    }
    const bool stale = !d.rendered_a || !(*d.rendered_a == shown_a) || !d.rendered_b || !(*d.rendered_b == b) ||
                       d.width != width || d.height != height;
    // While a slider is held, re-render a few times a second rather than every frame.
    const bool may_render = !ImGui::IsAnyItemActive() || Clock::now() - d.last_render > kDifferenceDragInterval;
    bool repaint = false;
    if (stale && may_render) {
        d.last_render = Clock::now();
        d.rendered_a = shown_a;
        d.rendered_b = b;
        d.width = width;
        d.height = height;
        try {
            const Image image_a = main.renderImage(shown_a, width, height, obj);
            const Image image_b = paneRenderer(1, main).renderImage(b, width, height, obj);
            d.map = differenceOf(image_a, image_b);
            d.error.clear();
        } catch (const std::exception& e) {
            d.error = e.what();
            d.map = DifferenceMap{};
        }
        repaint = true;
    }
    const double scale = d.auto_scale ? d.map.max : d.fixed_scale;
    if ((repaint || scale != d.shown_scale) && d.map.width > 0) {
        d.texture.upload(heatMapRgba(d.map, scale), d.map.width, d.map.height);
        d.shown_scale = scale;
    }
}

float ExplorerInstruments::drawHeatLegend(ImDrawList* list, ImVec2 at, float width) {
    const DifferenceState& d = difference_;
    const float bar_h = ImGui::GetFontSize() * 0.9f;
    constexpr int kSegments = 48;
    const std::vector<glm::vec3> colours = heatLegend(kSegments + 1);
    const auto col = [](const glm::vec3& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)); };
    for (int i = 0; i < kSegments; ++i) {
        const float x0 = at.x + width * static_cast<float>(i) / kSegments;
        const float x1 = at.x + width * static_cast<float>(i + 1) / kSegments;
        const ImU32 left = col(colours[static_cast<std::size_t>(i)]);
        const ImU32 right = col(colours[static_cast<std::size_t>(i) + 1]);
        list->AddRectFilledMultiColor(ImVec2(x0, at.y), ImVec2(x1, at.y + bar_h), left, right, right, left);
    }
    rects_["difference.legend"] = WidgetRect{at.x, at.y, width, bar_h};
    // The scale's numbers under the bar: 0, the middle and the top (the largest difference, or the
    // fixed top the user chose).
    const std::string mid = formatScale(0.5 * d.shown_scale);
    const std::string hi = formatScale(d.shown_scale);
    const float text_y = at.y + bar_h + 2.0f;
    const ImU32 text_colour = ImGui::GetColorU32(ImGuiCol_Text);
    list->AddText(ImVec2(at.x, text_y), text_colour, "0");
    list->AddText(ImVec2(at.x + 0.5f * (width - ImGui::CalcTextSize(mid.c_str()).x), text_y), text_colour, mid.c_str());
    list->AddText(ImVec2(at.x + width - ImGui::CalcTextSize(hi.c_str()).x, text_y), text_colour, hi.c_str());
    return bar_h + 2.0f + ImGui::GetTextLineHeight();
}

std::string ExplorerInstruments::differenceStats() const {
    const DifferenceMap& m = difference_.map;
    char text[200];
    std::snprintf(text, sizeof text, "max %s  mean %s\n%.1f%% of the pixels differ by > 1/255", formatScale(m.max).c_str(),
                  formatScale(m.mean).c_str(), 100.0 * m.differing_fraction);
    std::string out = text;
    if (m.nonfinite > 0) out += "  (" + std::to_string(m.nonfinite) + " NaN/inf pixels shown as 0)";
    return out;
}

void ExplorerInstruments::differenceScaleControls() {
    DifferenceState& d = difference_;
    ImGui::Checkbox("Scale to the largest difference", &d.auto_scale);
    if (!d.auto_scale) {
        double typed = d.fixed_scale;
        const double lo = 1e-4, hi = 10.0;
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
        if (ImGui::DragScalar("top of the scale", ImGuiDataType_Double, &typed, 0.001f, &lo, &hi, "%.4g",
                              ImGuiSliderFlags_Logarithmic) &&
            std::isfinite(typed) && typed > 0.0) {
            d.fixed_scale = typed;
        }
    }
}

void ExplorerInstruments::differenceWindow(const Scene& a, float ui_scale) {
    DifferenceState& d = difference_;
    if (!d.open || panes_.empty() || differenceInPane()) return;
    const Scene b = sceneB(a);
    // First shown in the lower right corner, the map about 30% of the viewport's height.
    const float map_ratio = d.width > 0 ? static_cast<float>(d.height) / static_cast<float>(d.width) : 0.75f;
    const float first_width = std::clamp(0.3f * viewport_.h / map_ratio, 180.0f * ui_scale, 320.0f * ui_scale);
    ImGui::SetNextWindowPos(ImVec2(viewport_.x + viewport_.w - 8.0f * ui_scale, viewport_.y + viewport_.h - 8.0f * ui_scale),
                            ImGuiCond_FirstUseEver, ImVec2(1.0f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(first_width + 2.0f * ImGui::GetStyle().WindowPadding.x, 0.0f), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Difference |A - B|", &d.open)) {
        ImGui::End();
        return;
    }
    ImGui::TextDisabled("A: %s", describe(a).c_str());
    ImGui::TextDisabled("B: %s", describe(b).c_str());
    if (!d.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, errorColour());
        ImGui::TextWrapped("Cannot render: %s", d.error.c_str());
        ImGui::PopStyleColor();
    }
    if (d.texture.valid()) {
        // As wide as the window, but never taller than about half the viewport.
        const float ratio = static_cast<float>(d.texture.height()) / static_cast<float>(d.texture.width());
        const float shown_w = std::max(64.0f, std::min(ImGui::GetContentRegionAvail().x, 0.5f * viewport_.h / ratio));
        ImGui::Image(d.texture.imguiId(), ImVec2(shown_w, shown_w * ratio));
        recordItem("difference.image");
        const float used = drawHeatLegend(ImGui::GetWindowDrawList(), ImGui::GetCursorScreenPos(), shown_w);
        ImGui::Dummy(ImVec2(shown_w, used));
        ImGui::TextWrapped("%s", differenceStats().c_str());
        ImGui::TextDisabled("Per pixel: the largest channel of |A - B|, linear (1 = full white).");
    }
    differenceScaleControls();
    ImGui::End();
}

void ExplorerInstruments::drawDifferencePane(ImDrawList* list, const PaneRect& pane, float ui_scale) {
    const DifferenceState& d = difference_;
    const float pad = 8.0f * ui_scale;
    const float line = ImGui::GetTextLineHeightWithSpacing();
    list->PushClipRect(ImVec2(pane.x, pane.y), ImVec2(pane.x + pane.w, pane.y + pane.h), true);
    const ImU32 text_colour = IM_COL32(235, 235, 235, 255);
    if (!d.error.empty()) {
        list->AddText(nullptr, 0.0f, ImVec2(pane.x + pad, pane.y + pad), IM_COL32(255, 110, 90, 255),
                      ("Cannot render: " + d.error).c_str(), nullptr, pane.w - 2.0f * pad);
    } else if (d.texture.valid()) {
        // The map fills the pane above its scale, framed like A and B (same aspect, same camera).
        const float legend_h = 4.0f * line + pad;  // the bar, its numbers and two lines of statistics
        const float room_h = std::max(16.0f, pane.h - legend_h);
        const float ratio = static_cast<float>(d.texture.height()) / static_cast<float>(d.texture.width());
        const float w = std::min(pane.w, room_h / ratio), h = w * ratio;
        const ImVec2 min(pane.x + 0.5f * (pane.w - w), pane.y);
        list->AddImage(d.texture.imguiId(), min, ImVec2(min.x + w, min.y + h));
        rects_["difference.image"] = WidgetRect{min.x, min.y, w, h};
        const float legend_w = pane.w - 2.0f * pad;
        const float below = drawHeatLegend(list, ImVec2(pane.x + pad, pane.y + h + 0.5f * pad), legend_w);
        list->AddText(ImVec2(pane.x + pad, pane.y + h + 0.5f * pad + below), text_colour, differenceStats().c_str());
    }
    const char* caption = "|A - B|: largest channel, linear";
    const ImVec2 at(pane.x + pad, pane.y + 6.0f * ui_scale);
    const ImVec2 size = ImGui::CalcTextSize(caption);
    list->AddRectFilled(ImVec2(at.x - 4.0f, at.y - 2.0f), ImVec2(at.x + size.x + 4.0f, at.y + size.y + 2.0f),
                        IM_COL32(0, 0, 0, 150), 3.0f);
    list->AddText(at, text_colour, caption);
    list->PopClipRect();
}

void ExplorerInstruments::shadersWindow(Renderer& main, InstrumentRequests& requests, float ui_scale) {
    ShaderState& s = shaders_;
    ImGui::SetNextWindowPos(ImVec2(viewport_.x + 8.0f * ui_scale, viewport_.y + 8.0f * ui_scale), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(std::min(560.0f * ui_scale, std::max(320.0f, viewport_.w - 16.0f)), 0.0f),
                             ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Live shaders", &s.window_open)) {
        ImGui::End();
        return;
    }
    ImGui::TextUnformatted("Active variant:");
    ImGui::SameLine();
    ImGui::TextColored(okColour(), "%s", main.stats().variant.empty() ? "(nothing drawn yet)" : main.stats().variant.c_str());
    for (std::size_t i = 1; i < panes_.size(); ++i) {
        if (pane_renderers_[i]) {
            ImGui::TextDisabled("pane %zu:", i + 1);
            ImGui::SameLine();
            ImGui::TextDisabled("%s", pane_renderers_[i]->stats().variant.c_str());
        }
    }
    ImGui::TextDisabled("%llu program(s) compiled, the last in %.1f ms",
                        static_cast<unsigned long long>(main.stats().programs_compiled), main.stats().last_compile_ms);
    ImGui::TextUnformatted("Shaders from:");
    ImGui::SameLine();
    ImGui::TextUnformatted(s.folder_in_use.empty() ? "the copies built into shadelab" : s.folder_in_use.string().c_str());

    ImGui::BeginDisabled(s.watch.has_value());
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::InputText("##shader_folder", &s.folder_input);
    ImGui::EndDisabled();
    bool watching = s.watch.has_value();
    if (ImGui::Checkbox("Watch this folder: reload when a file changes", &watching)) {
        requests.use_shader_folder = watching ? fs::path(s.folder_input) : fs::path();
    }
    if (s.watch) {
        ImGui::SameLine();
        if (ImGui::SmallButton("Reload now")) {
            s.last_poll = Clock::time_point{};
            s.watch.emplace(s.watch->folder());  // forget the stamps; the next poll reloads
            const bool ok = main.reloadShadersFromDisk();
            for (std::size_t i = 1; i < pane_renderers_.size(); ++i)
                if (pane_renderers_[i]) pane_renderers_[i]->reloadShadersFromDisk();
            s.last_reload_ok = ok;
            s.error = ok ? std::string() : main.lastShaderError();
            ++s.reloads;
        }
    }
    if (!s.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, errorColour());
        ImGui::TextWrapped("%s", s.error.c_str());
        ImGui::PopStyleColor();
        recordItem("shaders.error");
        ImGui::TextDisabled("The last program that compiled keeps drawing until the error is fixed.");
    } else if (s.watch) {
        ImGui::TextColored(okColour(), "Watching %zu file(s); %d reload(s)%s", s.watch->fileCount(), s.reloads,
                           s.reloads > 0 ? ", the last one compiled" : "");
        if (!s.watch->problem().empty()) ImGui::TextColored(errorColour(), "%s", s.watch->problem().c_str());
    }
    if (!s.last_changed.empty()) {
        std::string changed;
        for (const std::string& name : s.last_changed) changed += (changed.empty() ? "" : ", ") + name;
        ImGui::TextDisabled("Last change: %s", changed.c_str());
    }

    if (!ImGui::BeginTabBar("shader_views")) {
        ImGui::End();
        return;
    }
    if (ImGui::BeginTabItem("Active program, as compiled")) {
        // What the driver compiled for the variant above: "#version 410 core", the variant's #define
        // block and the files joined with #line directives (so an error's "file:line" is findable).
        const ShaderSources active = main.activeShaderSources();
        ImGui::RadioButton("vertex stage", &s.compiled_stage, 0);
        ImGui::SameLine();
        ImGui::RadioButton("fragment stage", &s.compiled_stage, 1);
        const std::string& text = s.compiled_stage == 0 ? active.vertex : active.fragment;
        if (active.variant + std::to_string(s.compiled_stage) != s.compiled_variant || text.size() != s.compiled_text.size()) {
            s.compiled_variant = active.variant + std::to_string(s.compiled_stage);
            s.compiled_text = text.empty() ? std::string("(nothing drawn yet)") : text;
        }
        ImGui::InputTextMultiline("##compiled", &s.compiled_text, ImVec2(-1.0f, ImGui::GetTextLineHeight() * 16.0f),
                                  ImGuiInputTextFlags_ReadOnly);
        recordItem("shaders.compiled");
        ImGui::EndTabItem();
    }
    if (!ImGui::BeginTabItem("Files")) {
        ImGui::EndTabBar();
        ImGui::End();
        return;
    }
    // The sources: the files of the folder (the renderer prepends "#version 410 core" and the
    // variant's #defines, which the key above names).
    const fs::path folder = s.folder_in_use.empty() ? fs::path(s.folder_input) : s.folder_in_use;
    std::vector<std::string> files;
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && isShaderFileName(it->path().filename())) files.push_back(it->path().filename().string());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        ImGui::TextDisabled("No shader files in %s", folder.string().c_str());
    } else {
        if (s.viewed_file.empty() || std::find(files.begin(), files.end(), s.viewed_file) == files.end()) {
            s.viewed_file = std::find(files.begin(), files.end(), "surface.frag") != files.end() ? "surface.frag" : files.front();
            s.viewed_text = readText(folder / s.viewed_file);
        }
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
        if (ImGui::BeginCombo("Source file", s.viewed_file.c_str())) {
            for (const std::string& f : files) {
                if (ImGui::Selectable(f.c_str(), f == s.viewed_file)) {
                    s.viewed_file = f;
                    s.viewed_text = readText(folder / f);
                }
            }
            ImGui::EndCombo();
        }
        ImGui::InputTextMultiline("##source", &s.viewed_text, ImVec2(-1.0f, ImGui::GetTextLineHeight() * 14.0f),
                                  ImGuiInputTextFlags_ReadOnly);
    }
    ImGui::EndTabItem();
    ImGui::EndTabBar();
    ImGui::End();
}

void ExplorerInstruments::shaderFolderInUse(const fs::path& folder) {
    ShaderState& s = shaders_;
    s.folder_in_use = folder;
    s.error.clear();
    s.last_reload_ok = true;
    s.reloads = 0;
    s.last_changed.clear();
    s.viewed_file.clear();
    if (folder.empty()) {
        s.watch.reset();
    } else {
        s.watch.emplace(folder);
        s.folder_input = folder.string();
    }
    // The other panes' renderers are rebuilt on their next use, from the same source.
    for (auto& r : pane_renderers_) r.reset();
}

void ExplorerInstruments::shaderFolderRefused(const std::string& message) {
    shaders_.error = "Not switched: " + message;
    shaders_.window_open = true;
}

bool ExplorerInstruments::pollShaders(Renderer& main) {
    ShaderState& s = shaders_;
    if (!s.watch) return false;
    const Clock::time_point now = Clock::now();
    if (now - s.last_poll < kShaderPollInterval) return false;
    s.last_poll = now;
    std::vector<std::string> changed = s.watch->poll();
    if (changed.empty()) return false;
    const bool ok = main.reloadShadersFromDisk();
    for (std::size_t i = 1; i < pane_renderers_.size(); ++i)
        if (pane_renderers_[i]) pane_renderers_[i]->reloadShadersFromDisk();
    s.last_reload_ok = ok;
    s.error = ok ? std::string() : main.lastShaderError();
    ++s.reloads;
    s.last_changed = std::move(changed);
    if (!s.viewed_file.empty()) s.viewed_text = readText(s.watch->folder() / s.viewed_file);
    return true;
}

// ---- false-colour views --------------------------------------------------------------------------

void ExplorerInstruments::setFalseColorView(std::optional<FalseColorView> view) {
    false_color_.view = view;
    false_color_.choose_light = view.has_value();
}

void ExplorerInstruments::updateFalseColor(const Scene& a, Renderer& main, const fs::path& obj) {
    FalseColorState& f = false_color_;
    if (!f.view) {
        // Off: give the images and textures back (a pane's images are five float pictures).
        for (FalseColorPane& p : f.panes)
            if (p.images_of) p = FalseColorPane{};
        return;
    }
    if (f.choose_light || f.light < 0 || static_cast<std::size_t>(f.light) >= a.lights.size()) {
        f.light = preferredLight(a, *f.view, f.light);
        f.choose_light = false;
    }
    const std::vector<Scene> scenes = paneScenes(a);
    for (std::size_t i = 0; i < f.panes.size(); ++i) {
        FalseColorPane& p = f.panes[i];
        if (i >= scenes.size() || i >= pane_pixels_.size()) {
            if (p.images_of) p = FalseColorPane{};  // the pane is gone (or shows |A - B|)
            continue;
        }
        const PanePixels& pixels = pane_pixels_[i];
        if (pixels.width <= 0 || pixels.height <= 0) continue;
        const Scene& s = scenes[i];
        // The GPU part: only when the surface the pane shows changed.
        const bool new_images = !p.images_of || !sameSurfaceGeometry(*p.images_of, s) || p.width != pixels.width ||
                                p.height != pixels.height || p.images_obj != obj;
        if (new_images) {
            p.images_of = s;
            p.images_obj = obj;
            p.width = pixels.width;
            p.height = pixels.height;
            try {
                p.images = paneRenderer(static_cast<int>(i), main).renderDebug(s, pixels.width, pixels.height, obj);
                p.error.clear();
                ++p.gpu_renders;
            } catch (const std::exception& e) {
                p.images = DebugImages{};
                p.error = e.what();
            }
        }
        // The CPU part: whenever anything of the scene, the view or its light changed.
        const int light = usesLight(*f.view) ? f.light : -1;
        if (!new_images && p.field_of && *p.field_of == s && p.field_view == *f.view && p.field_light == light) continue;
        p.field_of = s;
        p.field_view = *f.view;
        p.field_light = light;
        if (new_images && !p.error.empty()) continue;  // renderDebug refused: its message stays
        if (usesLight(*f.view) && s.lights.empty()) {
            p.error = std::string("The ") + label(*f.view) + " view needs a light, and the scene has none.";
            continue;
        }
        try {
            const Clock::time_point start = Clock::now();
            p.field = computeFalseColor(s, *f.view, light, p.images.relative_position, p.images.normal, s.camera.eye);
            p.legend = falseColorLegend(s, p.field);
            p.texture.upload(falseColorRgba(p.field), p.field.width, p.field.height);
            p.last_cpu_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
            p.error.clear();
            if (!new_images) ++p.cpu_updates;
        } catch (const std::exception& e) {
            p.error = e.what();
        }
    }
}

void ExplorerInstruments::falseColorWindow(const Scene& a, float ui_scale) {
    FalseColorState& f = false_color_;
    if (!f.view) return;
    // Small, in the viewport's top right corner, clear of a centred object.
    ImGui::SetNextWindowPos(ImVec2(viewport_.x + viewport_.w - 8.0f * ui_scale, viewport_.y + 8.0f * ui_scale),
                            ImGuiCond_FirstUseEver, ImVec2(1.0f, 0.0f));
    bool open = true;
    if (!ImGui::Begin("False colour", &open, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        if (!open) setFalseColorView(std::nullopt);
        return;
    }
    recordRect("falsecolor.window",
               PaneRect{ImGui::GetWindowPos().x, ImGui::GetWindowPos().y, ImGui::GetWindowSize().x, ImGui::GetWindowSize().y});
    static constexpr std::array<const char*, 4> kShortNames{"n·l", "1/A(d)", "spot", "normal"};
    for (std::size_t k = 0; k < kFalseColorViews.size(); ++k) {
        const FalseColorView view = kFalseColorViews[k];
        if (k > 0) ImGui::SameLine();
        if (ImGui::RadioButton(kShortNames[k], f.view == view) && f.view != view) setFalseColorView(view);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (key %s)", falseColorDescription(view), falseColorKey(view));
    }
    if (!usesLight(*f.view)) {
        ImGui::TextDisabled("(belongs to no light)");
    } else if (a.lights.empty()) {
        ImGui::TextDisabled("The scene has no lights.");
    } else if (a.lights.size() == 1) {
        ImGui::TextDisabled("%s", lightChoiceLabel(a, 0).c_str());
    } else {
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
        if (ImGui::BeginCombo("Light", lightChoiceLabel(a, f.light).c_str())) {
            for (int i = 0; i < static_cast<int>(a.lights.size()); ++i) {
                if (ImGui::Selectable(lightChoiceLabel(a, i).c_str(), f.light == i)) {
                    f.light = i;
                    f.choose_light = false;
                }
            }
            ImGui::EndCombo();
        }
        recordItem("falsecolor.light");
    }
    const FalseColorPane& first = f.panes[0];
    ImGui::TextDisabled("GPU renders %d, CPU-only updates %d (%.0f ms)", first.gpu_renders, first.cpu_updates,
                        first.last_cpu_ms);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("The GPU renders each pixel's position and normal; the values come from the CPU reference.\n"
                          "A light or material edit reuses the images and only recomputes the values.\n"
                          "A display mode: not saved in presets. The probe still reads the scene.");
    }
    if (ImGui::SmallButton("Shaded picture")) setFalseColorView(std::nullopt);
    ImGui::End();
    if (!open) setFalseColorView(std::nullopt);
}

void ExplorerInstruments::drawFalseColorPane(ImDrawList* list, std::size_t pane, float ui_scale) {
    if (pane >= false_color_.panes.size() || pane >= panes_.size()) return;
    const FalseColorPane& p = false_color_.panes[pane];
    const PaneRect& rect = panes_[pane];
    if (!p.error.empty()) {
        const float pad = 8.0f * ui_scale;
        const std::string text = "False colour: " + p.error;
        const ImVec2 at(rect.x + pad, rect.y + rect.h - pad - 2.0f * ImGui::GetTextLineHeightWithSpacing());
        list->AddText(nullptr, 0.0f, at, IM_COL32(255, 110, 90, 255), text.c_str(), nullptr, rect.w - 2.0f * pad);
        return;
    }
    if (!p.texture.valid() || p.texture.width() != p.width || p.texture.height() != p.height) return;
    // The texture has the pane's own pixel size, so each false-colour pixel covers the pixel it was
    // computed for.
    list->AddImage(p.texture.imguiId(), ImVec2(rect.x, rect.y), ImVec2(rect.x + rect.w, rect.y + rect.h));
    recordRect(("falsecolor.image." + std::to_string(pane)).c_str(), rect);
}

float ExplorerInstruments::drawFalseColorLegend(ImDrawList* list, const FalseColorLegend& legend, ImVec2 bottom_left,
                                                float width, float ui_scale, const std::string& bar_rect_name) {
    const float pad = 6.0f * ui_scale;
    const float line = ImGui::GetTextLineHeight();
    const float bar_h = ImGui::GetFontSize() * 0.9f;
    const bool has_bar = legend.bar.size() >= 2;
    const bool has_swatches = !legend.swatches.empty();
    float height = pad + line + 2.0f;
    if (has_bar) height += bar_h + 2.0f + line;
    if (has_swatches) height += std::max(bar_h, line) + 2.0f;
    height += static_cast<float>(legend.lines.size()) * line + pad;
    const ImVec2 min(bottom_left.x, bottom_left.y - height);
    const ImVec2 max(bottom_left.x + width, bottom_left.y);
    list->AddRectFilled(min, max, IM_COL32(0, 0, 0, 185), 3.0f);
    list->PushClipRect(min, max, true);
    const ImU32 text = IM_COL32(235, 235, 235, 255);
    const float inner_w = width - 2.0f * pad;
    float y = min.y + pad;
    list->AddText(ImVec2(min.x + pad, y), text, legend.title.c_str());
    y += line + 2.0f;
    const auto col = [](const glm::vec3& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)); };
    if (has_bar) {
        const std::size_t segments = legend.bar.size() - 1;
        for (std::size_t k = 0; k < segments; ++k) {
            const float x0 = min.x + pad + inner_w * static_cast<float>(k) / static_cast<float>(segments);
            const float x1 = min.x + pad + inner_w * static_cast<float>(k + 1) / static_cast<float>(segments);
            const ImU32 left = col(legend.bar[k]), right = col(legend.bar[k + 1]);
            list->AddRectFilledMultiColor(ImVec2(x0, y), ImVec2(x1, y + bar_h), left, right, right, left);
        }
        rects_[bar_rect_name] = WidgetRect{min.x + pad, y, inner_w, bar_h};
        y += bar_h + 2.0f;
        for (const LegendTick& tick : legend.ticks) {
            const float w = ImGui::CalcTextSize(tick.text.c_str()).x;
            const float at = static_cast<float>(tick.at);
            list->AddText(ImVec2(min.x + pad + at * inner_w - at * w, y), text, tick.text.c_str());
        }
        y += line;
    }
    if (has_swatches) {
        float x = min.x + pad;
        for (const LegendSwatch& swatch : legend.swatches) {
            list->AddRectFilled(ImVec2(x, y), ImVec2(x + bar_h, y + bar_h), col(swatch.colour));
            x += bar_h + 3.0f * ui_scale;
            list->AddText(ImVec2(x, y + 0.5f * (bar_h - line)), text, swatch.text.c_str());
            x += ImGui::CalcTextSize(swatch.text.c_str()).x + 8.0f * ui_scale;
        }
        y += std::max(bar_h, line) + 2.0f;
    }
    for (const std::string& l : legend.lines) {
        list->AddText(ImVec2(min.x + pad, y), IM_COL32(210, 210, 210, 255), l.c_str());
        y += line;
    }
    list->PopClipRect();
    return height;
}

// ---- overlays ------------------------------------------------------------------------------------

void ExplorerInstruments::ensureOverlayMesh(const Scene& scene, const fs::path& obj) {
    OverlayState& o = overlays_;
    if (o.built_for && *o.built_for == scene.objects[0].mesh && o.built_obj == obj) return;
    o.built_for = scene.objects[0].mesh;
    o.built_obj = obj;
    try {
        o.mesh = buildMesh(scene.objects[0].mesh, obj);
        o.edges = wireframeEdges(*o.mesh);
        o.error.clear();
    } catch (const std::exception& e) {
        o.mesh.reset();
        o.edges = {};
        o.error = std::string("No wireframe: ") + e.what();
    }
}

void ExplorerInstruments::drawOverlays(const Scene& scene, const fs::path& obj, float ui_scale) {
    if (panes_.empty()) return;
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    const std::vector<Scene> scenes = paneScenes(scene);
    const bool any_mesh_overlay = overlays_.wireframe || overlays_.normals_per_vertex || overlays_.normals_per_face;
    if (any_mesh_overlay) ensureOverlayMesh(scene, obj);

    if (differenceInPane() && panes_.size() > scenes.size()) drawDifferencePane(list, panes_.back(), ui_scale);
    for (std::size_t i = 0; i < panes_.size() && i < scenes.size(); ++i) {
        const PaneRect& pane = panes_[i];
        if (pane.w < 8.0f || pane.h < 8.0f) continue;
        const Scene& s = scenes[i];
        std::optional<ScreenProjector> projector;
        try {
            projector.emplace(s.camera, pane);
        } catch (const std::exception&) {
            continue;  // a degenerate camera: the panel reports it, nothing to project
        }
        list->PushClipRect(ImVec2(pane.x, pane.y), ImVec2(pane.x + pane.w, pane.y + pane.h), true);
        // The false-colour picture replaces the shaded one under every overlay.
        if (false_color_.view) drawFalseColorPane(list, i, ui_scale);
        if (any_mesh_overlay && overlays_.mesh) {
            // The renderer draws the wireframe itself, depth-tested (rendererWireframe()); only over a
            // false-colour picture is it drawn here, from the front-facing edges.
            if (overlays_.wireframe && false_color_.view) {
                const auto segments = visibleWireframe(*overlays_.mesh, overlays_.edges, s.objects[0].transform, s.camera.eye, *projector);
                if (segments.size() <= kMaxOverlaySegments) drawSegments(list, segments, IM_COL32(235, 235, 235, 150), 1.0f);
            }
            const double glyph = 0.08 * std::max({std::abs(s.objects[0].transform.scale.x), std::abs(s.objects[0].transform.scale.y),
                                                  std::abs(s.objects[0].transform.scale.z)});
            const auto glyphs = [&](GlyphKind kind, double length, ImU32 colour, float thickness) {
                const auto segments = normalGlyphs(*overlays_.mesh, kind, s.objects[0].transform, s.camera.eye, length, *projector);
                if (segments.size() <= kMaxOverlaySegments) drawSegments(list, segments, colour, thickness * ui_scale);
            };
            if (overlays_.normals_per_vertex) glyphs(GlyphKind::PerVertex, glyph, IM_COL32(120, 220, 255, 220), 1.2f);
            if (overlays_.normals_per_face) glyphs(GlyphKind::PerFace, glyph * 1.5, IM_COL32(255, 170, 80, 230), 1.5f);
        }
        // What the pane shows, top-left (only when there is more than one, or a term is switched off).
        std::string caption;
        if (layout_ == ViewLayout::CompareAB) caption = std::string(i == 0 ? "A: " : "B: ") + describe(s);
        else if (layout_ == ViewLayout::ShadingTriptych) caption = shadingTitle(s.shading);
        // A false-colour view does not depend on the term toggles, so they are not named over it.
        if (const auto view = termViewOf(s.options.terms); !false_color_.view && (!view || *view != TermView::Sum)) {
            const std::string terms = view ? std::string(label(*view)) + " = " + formula(*view) : "some terms switched off";
            caption += (caption.empty() ? "" : "\n") + terms;
        }
        if (!caption.empty()) {
            const ImVec2 at(pane.x + 8.0f * ui_scale, pane.y + 6.0f * ui_scale);
            const ImVec2 size = ImGui::CalcTextSize(caption.c_str());
            list->AddRectFilled(ImVec2(at.x - 4.0f, at.y - 2.0f), ImVec2(at.x + size.x + 4.0f, at.y + size.y + 2.0f),
                                IM_COL32(0, 0, 0, 150), 3.0f);
            list->AddText(at, IM_COL32(235, 235, 235, 255), caption.c_str());
        }
        if (false_color_.view && i < false_color_.panes.size() && false_color_.panes[i].error.empty()) {
            // The scale in the pane's lower right corner (the probe and compare windows keep to the left).
            const float pad = 8.0f * ui_scale;
            const float width = std::min(pane.w - 2.0f * pad, 360.0f * ui_scale);
            if (width > 40.0f) {
                drawFalseColorLegend(list, false_color_.panes[i].legend, ImVec2(pane.x + pane.w - pad - width, pane.y + pane.h - pad),
                                     width, ui_scale, "falsecolor.legend." + std::to_string(i));
            }
        }
        list->PopClipRect();

        if (static_cast<int>(i) == probe_pane_ && probe_.hasPoint()) {
            const instruments::ProbePoint& point = *probe_.point();
            const ProbeReport report = shadelab::probeAt(s, point.position, point.normal, point.gpu_color, instruments::probedObject(s, point));
            drawProbeVectors(list, report, *projector, probeArrowLength(report, s.camera), ui_scale);
            recordRect("probe.legend", drawProbeLegend(list, report, pane, ui_scale));
        }
    }
}

}  // namespace shadelab::app
