// compare_scenes.h — the explorer's comparison views without a UI (no ImGui, no GL): the second
// scene B of an A/B split, the three scenes of "flat, Gouraud and Phong side by side", and how the
// viewport is divided into panes.
//
// Scene B is not a copy the user edits separately: it is scene A with a few overrides (lighting
// model, shading model, material), so every other edit — lights, camera, mesh, transform — shows on
// both sides at once and the two sides differ only where the user asked them to.
#pragma once

#include "shadelab/image.h"
#include "shadelab/scene.h"

#include <array>
#include <cstddef>
#include <string>
#include <optional>
#include <vector>

namespace shadelab::app {

// What side B changes in scene A. An empty optional keeps A's value.
struct SceneOverrides {
    std::optional<LightingModel> model;
    std::optional<ShadingModel> shading;
    std::optional<Material> material;
    bool operator==(const SceneOverrides&) const = default;
};

// Which of A's objects B's material replaces: the explorer's selection (scene.objects[object], an
// index past the end meaning the last object), or every object with `all` ("same material for all").
// The other objects keep A's materials, so B shows the whole scene with one object changed.
struct OverrideTarget {
    std::size_t object = 0;
    bool all = false;
    bool operator==(const OverrideTarget&) const = default;
};

// A with the overrides applied (everything else is A's).
Scene deriveSceneB(const Scene& a, const SceneOverrides& overrides, OverrideTarget target = {});
// The index deriveSceneB gives B's material to (the first, with `all`); 0 for an empty scene.
std::size_t overriddenObject(const Scene& a, OverrideTarget target);

// The overrides a fresh comparison starts with: the next lighting model (nextModel), so the two halves
// differ the moment the split opens; shading follows A, and so does the material, except that from
// Phong or Blinn-Phong to a microfacet model B's first material gets the roughness matching A's
// shininess (beckmannAlphaForBlinnPhong: Blinn-Phong beta = 64 against Cook-Torrance at its alpha).
SceneOverrides contrastingOverrides(const Scene& a);

// A in flat, Gouraud and Phong shading, in that order (left to right).
std::array<Scene, 3> shadingTriptych(const Scene& a);

// The name of `material` in the material library (shadelab/materials.h), or "custom material".
std::string materialDisplayName(const Material& material);
// One line on what a pane shows: "Phong, Gouraud shading, gold" (the panes' captions, the heat map),
// naming the material of scene.objects[object] (past the end: the last); where the objects do not all
// share one material, the object's name follows: "..., gold on sphere 2" (unless it is the material's
// name, as on the material chart).
std::string describeScene(const Scene& scene, std::size_t object = 0);

// The camera a pane narrower than it is tall shows a scene with: the vertical field of view widened so
// that the pane's horizontal view spans what the vertical one spans in a landscape viewport, so a
// side-by-side pane shows the whole object, smaller, instead of cutting it off at the sides. A pane
// at least as wide as tall (aspect >= 1) keeps the camera as it is, and so does a camera with its own
// composed aspect (Camera::aspect), which viewFovDeg (camera.h) applies in every pane. The widened
// angle stays below 150 degrees. Throws std::invalid_argument for an aspect that is not a positive
// finite number.
Camera fitCameraToPane(const Camera& camera, double aspect);

// A rectangle in window coordinates (x right, y down), as ImGui measures them.
struct PaneRect {
    float x = 0.0f, y = 0.0f, w = 0.0f, h = 0.0f;
    bool contains(double px, double py) const { return px >= x && py >= y && px < x + w && py < y + h; }
};

// `count` side-by-side panes filling `area` left to right, separated by `gap` (window units). Each
// pane's edges are rounded to whole units so neighbouring panes never overlap; the last pane takes
// what rounding leaves. count >= 1; a gap that leaves no room gives zero-width panes (never negative).
std::vector<PaneRect> splitPanes(const PaneRect& area, int count, float gap);

// The index of the pane containing (x, y), if any.
std::optional<int> paneAt(const std::vector<PaneRect>& panes, double x, double y);

// A pane in framebuffer pixels: GL's viewport (origin bottom-left) and the same rectangle measured
// from the top (for DebugImages and window screenshots, whose row 0 is the top).
struct PanePixels {
    int x = 0;          // left edge, pixels
    int y_top = 0;      // top edge measured from the framebuffer's top
    int y_bottom = 0;   // bottom edge measured from the framebuffer's bottom (glViewport's y)
    int width = 0, height = 0;
};
// Converts `pane` (window units) with `scale_x`, `scale_y` framebuffer pixels per unit for a
// framebuffer `framebuffer_height` pixels tall. Edges are truncated, as the single viewport always was.
PanePixels panePixels(const PaneRect& pane, float scale_x, float scale_y, int framebuffer_height);

// The framebuffer pixel (top-left origin) of the pane under window point (x, y); nullopt outside.
struct PanePixel {
    int x = 0, y = 0;
};
std::optional<PanePixel> pixelInPane(const PaneRect& pane, const PanePixels& pixels, double x, double y);

// A viewport screenshot of a split layout (A | B, A | B | |A-B|, flat | Gouraud | Phong) is one image
// of `width` x `height` pixels holding every pane where the window shows it. screenshotTiles maps each
// pane (framebuffer pixels, inside `viewport`, also framebuffer pixels) to its rectangle in that
// image (top-left origin), scaled by width / viewport.width and height / viewport.height so a custom
// screenshot size keeps the layout. Tiles are clipped to the image and never empty (at least 1x1);
// adjacent panes stay adjacent (edges are rounded, not sizes). Throws std::invalid_argument for a
// non-positive size or an empty viewport.
struct ScreenshotTile {
    int x = 0, y = 0;  // top-left, pixels of the screenshot
    int width = 1, height = 1;
};
std::vector<ScreenshotTile> screenshotTiles(const std::vector<PanePixels>& panes, const PanePixels& viewport, int width,
                                            int height);
// Copies `tile_image` (exactly tile.width x tile.height) into `target` at the tile's position. Throws
// std::invalid_argument if the sizes do not match or the tile does not lie inside `target`.
void pasteTile(Image& target, const Image& tile_image, const ScreenshotTile& tile);

}  // namespace shadelab::app
