#include "pane_split.h"

#include <string>

namespace shadelab::app {

namespace {
constexpr float kPaneGap = 3.0f;  // window units between panes
}  // namespace

bool PaneSplit::setLayout(ViewLayout layout) {
    if (layout == layout_) return false;
    layout_ = layout;
    return true;
}

void PaneSplit::layout(const PaneRect& viewport, int framebuffer_height, float scale_x, float scale_y, bool heat_map_pane,
                       WidgetRects& rects) {
    viewport_ = viewport;
    // A | B gets a third pane for |A - B| when the heat map is on; the triptych has three.
    const int count = layout_ == ViewLayout::Single ? 1 : layout_ == ViewLayout::CompareAB ? (heat_map_pane ? 3 : 2) : 3;
    panes_ = splitPanes(viewport, count, count == 1 ? 0.0f : kPaneGap);
    pixels_.clear();
    for (std::size_t i = 0; i < panes_.size(); ++i) {
        pixels_.push_back(app::panePixels(panes_[i], scale_x, scale_y, framebuffer_height));
        const std::string name = "pane." + std::to_string(i);
        rects[name] = WidgetRect{panes_[i].x, panes_[i].y, panes_[i].w, panes_[i].h};
    }
    for (std::size_t i = panes_.size(); i < 3; ++i) rects.erase("pane." + std::to_string(i));
}

Scene PaneSplit::sceneB(const Scene& a) const {
    return deriveSceneB(a, overrides_set_ ? overrides_ : contrastingOverrides(a), target_);
}

void PaneSplit::chooseOverridesFor(const Scene& a) {
    if (overrides_set_) return;
    overrides_ = contrastingOverrides(a);
    overrides_set_ = true;
}

std::vector<Scene> PaneSplit::paneScenes(const Scene& a) const {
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

Renderer& PaneSplit::paneRenderer(int pane, Renderer& main) {
    if (pane <= 0 || pane >= static_cast<int>(renderers_.size())) return main;
    std::optional<Renderer>& slot = renderers_[static_cast<std::size_t>(pane)];
    if (!slot) {
        slot.emplace(shader_folder_);
        slot->options() = main.options();
    }
    return *slot;
}

void PaneSplit::useShaderFolder(const std::filesystem::path& folder) {
    shader_folder_ = folder;
    for (auto& r : renderers_) r.reset();
}

}  // namespace shadelab::app
