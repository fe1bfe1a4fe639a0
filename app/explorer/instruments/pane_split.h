// pane_split.h — how the explorer's viewport is divided into panes and what each pane shows: scene A
// alone, A | B (B = A with the Compare window's overrides, compare_scenes.h), A | B | |A - B|, or A
// in flat, Gouraud and Phong shading side by side.
//
// The instruments share one PaneSplit (the host owns it): the explorer draws the panes' scenes with
// the panes' renderers, the compare instrument chooses the layout and B, the probe and the
// false-colour views read the panes' pixels. Pane 0 draws with the explorer's own renderer; the
// others have their own, so each keeps its program and uniforms instead of re-uploading them for
// every pane of every frame.
#pragma once

#include "compare_scenes.h"
#include "widget_rects.h"

#include "shadelab/renderer.h"
#include "shadelab/scene.h"

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

namespace shadelab::app {

enum class ViewLayout {
    Single,           // scene A fills the viewport
    CompareAB,        // A left, B right (B = A with overrides)
    ShadingTriptych,  // flat | Gouraud | Phong of A
};

class PaneSplit {
public:
    ViewLayout viewLayout() const { return layout_; }
    // Returns whether the layout changed.
    bool setLayout(ViewLayout layout);

    // The panes of this frame for the viewport rectangle (window units) and the framebuffer's height
    // and scale (pixels per window unit). `heat_map_pane`: A | B gets a third pane for |A - B|.
    // Records each pane's rectangle as "pane.N" in `rects`.
    void layout(const PaneRect& viewport, int framebuffer_height, float scale_x, float scale_y, bool heat_map_pane,
                WidgetRects& rects);
    const PaneRect& viewport() const { return viewport_; }
    const std::vector<PaneRect>& panes() const { return panes_; }
    const std::vector<PanePixels>& pixels() const { return pixels_; }
    const PanePixels& panePixels(int pane) const { return pixels_.at(static_cast<std::size_t>(pane)); }

    // The scene each pane shows (A, B, or the three shadings of A), their cameras widened for narrow
    // panes. With the heat map pane, A | B has three panes and two scenes.
    std::vector<Scene> paneScenes(const Scene& a) const;
    // B for the scene A (the overrides, or contrasting ones before the Compare window set any).
    Scene sceneB(const Scene& a) const;
    SceneOverrides& overrides() { return overrides_; }
    // The object B's material goes to (the explorer's selection, or all of them), set every frame.
    void setOverrideTarget(OverrideTarget target) { target_ = target; }
    OverrideTarget overrideTarget() const { return target_; }
    // Takes contrastingOverrides(a) the first time the split shows B.
    void chooseOverridesFor(const Scene& a);

    // The renderer of pane `pane`: `main` for pane 0, a renderer of the pane's own otherwise (built
    // on first use with `main`'s options, from the shader folder in use).
    Renderer& paneRenderer(int pane, Renderer& main);
    // The panes' own renderers that exist now (index 0 is always empty).
    const std::array<std::optional<Renderer>, 3>& ownRenderers() const { return renderers_; }
    std::array<std::optional<Renderer>, 3>& ownRenderers() { return renderers_; }
    // The panes' renderers are rebuilt on their next use, from `folder` (empty: the embedded shaders).
    void useShaderFolder(const std::filesystem::path& folder);

private:
    ViewLayout layout_ = ViewLayout::Single;
    PaneRect viewport_{};
    std::vector<PaneRect> panes_;
    std::vector<PanePixels> pixels_;
    std::array<std::optional<Renderer>, 3> renderers_;  // [0] unused: pane 0 is the explorer's
    std::filesystem::path shader_folder_;               // empty: embedded
    SceneOverrides overrides_;
    OverrideTarget target_;
    bool overrides_set_ = false;  // taken from contrastingOverrides() the first time the split opens
};

}  // namespace shadelab::app
