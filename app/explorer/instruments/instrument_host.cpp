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

const std::chrono::milliseconds InstrumentHost::kShaderPollInterval = LiveShaders::kPollInterval;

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
    auto lecture = std::make_unique<LectureInstrument>(split_);
    auto challenge = std::make_unique<ChallengeInstrument>(split_);
    auto outline = std::make_unique<SelectionOutline>(split_, rects_);
    probe_ = probe.get();
    outline_ = outline.get();
    compare_ = compare.get();
    false_color_ = false_color.get();
    overlays_ = overlays.get();
    shaders_ = shaders.get();
    plots_ = plots.get();
    exporter_ = exporter.get();

    for (const std::string& name : options.open) {
        if (name == "probe") probe->open();
        else if (name == "compare") compare->setLayout(ViewLayout::CompareAB);
        else if (name == "shading") compare->setLayout(ViewLayout::ShadingTriptych);
        else if (name == "difference") compare->openHeatMap();
        else if (name == "plots") plots->openWindow();
        else if (name == "export") exporter->openWindow();
        else if (name == "shaders") shaders->openWindow();
        else if (name == "lecture") lecture->openAt(options.lecture_step);
        else if (name == "challenge") challenge->openWindow();
        else if (name == "wireframe") overlays->showWireframe();
        else if (name == "normals") overlays->showFaceNormals();
    }
    if (options.false_color_view) false_color->setView(options.false_color_view, options.false_color_light);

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
}

InstrumentHost::~InstrumentHost() = default;

std::vector<std::string> InstrumentHost::openNames() const {
    std::vector<std::string> names;
    if (probe_->windowOpen()) names.emplace_back("probe");
    if (split_.viewLayout() == ViewLayout::CompareAB) names.emplace_back("compare");
    if (split_.viewLayout() == ViewLayout::ShadingTriptych) names.emplace_back("shading");
    if (compare_->heatMapOpen()) names.emplace_back("difference");
    if (plots_->windowOpen()) names.emplace_back("plots");
    if (exporter_->windowOpen()) names.emplace_back("export");
    if (shaders_->windowOpen()) names.emplace_back("shaders");
    if (overlays_->wireframeShown()) names.emplace_back("wireframe");
    if (overlays_->faceNormalsShown()) names.emplace_back("normals");
    return names;
}

void InstrumentHost::layout(const PaneRect& viewport, int framebuffer_height, float scale_x, float scale_y) {
    split_.layout(viewport, framebuffer_height, scale_x, scale_y, compare_->heatMapOpen(), rects_);
}

bool InstrumentHost::probesOnClick(int mods) const { return probe_->probesOnClick(mods); }
std::optional<std::size_t> InstrumentHost::probedObject() const { return probe_->probedObject(); }

bool InstrumentHost::probeAt(double x, double y, const Scene& a, Renderer& main, const ResolvedObjs& obj) {
    return probe_->probeAt(x, y, a, main, obj);
}

ClickPick InstrumentHost::pickAt(double x, double y, const Scene& a, Renderer& main, const ResolvedObjs& obj) {
    return outline_->pick(x, y, a, main, obj);
}

void InstrumentHost::setSelection(std::size_t object, bool same_material_for_all, bool settled) {
    split_.setOverrideTarget(OverrideTarget{object, same_material_for_all});
    outline_->setSelection(object, settled);
}

bool InstrumentHost::outlinePending(const Scene& a, const ResolvedObjs& obj) const { return outline_->pending(a, obj); }
bool InstrumentHost::refreshOutline(const Scene& a, Renderer& main, const ResolvedObjs& obj) { return outline_->refresh(a, main, obj); }

bool InstrumentHost::runCommand(Command command) {
    for (const std::unique_ptr<Instrument>& instrument : instruments_) {
        if (instrument->runCommand(command)) return true;
    }
    return false;
}

bool InstrumentHost::rendererWireframe() const { return overlays_->rendererWireframe(false_color_->view().has_value()); }
bool InstrumentHost::falseColorCovers(std::size_t pane) const { return false_color_->covers(pane); }
double InstrumentHost::differenceScaleFor(const DifferenceMap& map) const { return compare_->scaleFor(map); }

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
    view.picture_replaced = false_color_->view().has_value();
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

void InstrumentHost::afterFirstFrame(const Scene& a, Renderer& main, const ResolvedObjs& obj) { probe_->afterFirstFrame(a, main, obj); }
std::string InstrumentHost::probeSummary(const Scene& a) const { return probe_->summary(a); }

bool InstrumentHost::watchingShaders() const { return shaders_->watching(); }
void InstrumentHost::shaderFolderInUse(const fs::path& folder) { shaders_->folderInUse(folder); }
void InstrumentHost::shaderFolderRefused(const std::string& message) { shaders_->folderRefused(message); }
bool InstrumentHost::pollShaders(Renderer& main) { return shaders_->poll(main); }

}  // namespace shadelab::app
