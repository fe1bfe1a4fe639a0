#include "compare_scenes.h"

#include "shadelab/camera.h"
#include "shadelab/materials.h"
#include "shadelab/lighting_models.h"
#include "shadelab/validity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shadelab::app {

std::size_t overriddenObject(const Scene& a, OverrideTarget target) {
    if (a.objects.empty() || target.all) return 0;
    return std::min(target.object, a.objects.size() - 1);
}

Scene deriveSceneB(const Scene& a, const SceneOverrides& overrides, OverrideTarget target) {
    Scene b = a;
    if (overrides.model) b.model = *overrides.model;
    if (overrides.shading) b.shading = *overrides.shading;
    if (overrides.material && !b.objects.empty()) {
        if (target.all) {
            for (Object& object : b.objects) object.material = *overrides.material;
        } else {
            b.objects[overriddenObject(a, target)].material = *overrides.material;
        }
    }
    return b;
}

SceneOverrides contrastingOverrides(const Scene& a) {
    SceneOverrides overrides;
    overrides.model = nextModel(a.model);
    // From a Phong model to a microfacet one, B's first material gets the roughness of A's highlight
    // (Walter et al.'s alpha = sqrt(2 / (beta + 2))), so the heat map shows the two models' shapes
    // rather than an arbitrary roughness.
    if (info(*overrides.model).microfacet && !info(a.model).microfacet && !a.objects.empty()) {
        Material matched = a.objects.front().material;
        const double r = std::sqrt(beckmannAlphaForBlinnPhong(matched.shininess));
        if (checkRoughness(r).empty()) {
            matched.roughness = r;
            overrides.material = matched;
        }
    }
    return overrides;
}

std::array<Scene, 3> shadingTriptych(const Scene& a) {
    std::array<Scene, 3> scenes{a, a, a};
    scenes[0].shading = ShadingModel::Flat;
    scenes[1].shading = ShadingModel::Gouraud;
    scenes[2].shading = ShadingModel::Phong;
    return scenes;
}

Camera fitCameraToPane(const Camera& camera, double aspect) {
    if (!std::isfinite(aspect) || !(aspect > 0.0)) {
        throw std::invalid_argument("fitCameraToPane: aspect must be a positive finite number, got " + std::to_string(aspect));
    }
    // A camera with its own composed aspect already frames every pane by it (viewFovDeg, camera.h).
    if (camera.aspect || aspect >= 1.0) return camera;
    constexpr double kMaxFovDeg = 150.0;
    // The same rule as a scene composed for a square view.
    Camera square = camera;
    square.aspect = 1.0;
    Camera fitted = camera;
    fitted.fov_deg = std::min(viewFovDeg(square, aspect), std::max(camera.fov_deg, kMaxFovDeg));
    return fitted;
}

std::vector<PaneRect> splitPanes(const PaneRect& area, int count, float gap) {
    if (count < 1) throw std::invalid_argument("splitPanes: count must be >= 1, got " + std::to_string(count));
    std::vector<PaneRect> panes;
    panes.reserve(static_cast<std::size_t>(count));
    const float total_gap = gap * static_cast<float>(count - 1);
    const float width = std::max(0.0f, (area.w - total_gap) / static_cast<float>(count));
    const float right = area.x + area.w;
    float left = area.x;
    for (int i = 0; i < count; ++i) {
        // Whole units so that the framebuffer rectangles of two neighbours cannot share a pixel; each
        // edge is placed from the area's origin, so rounding does not accumulate along the row.
        const float ideal_end = area.x + static_cast<float>(i + 1) * width + static_cast<float>(i) * gap;
        const float end = i + 1 == count ? right : std::clamp(std::round(ideal_end), left, right);
        panes.push_back(PaneRect{left, area.y, std::max(0.0f, end - left), area.h});
        left = std::min(right, end + gap);
    }
    return panes;
}

std::optional<int> paneAt(const std::vector<PaneRect>& panes, double x, double y) {
    for (std::size_t i = 0; i < panes.size(); ++i) {
        if (panes[i].contains(x, y)) return static_cast<int>(i);
    }
    return std::nullopt;
}

PanePixels panePixels(const PaneRect& pane, float scale_x, float scale_y, int framebuffer_height) {
    PanePixels p;
    p.x = static_cast<int>(pane.x * scale_x);
    p.width = static_cast<int>(pane.w * scale_x);
    p.y_top = static_cast<int>(pane.y * scale_y);
    p.height = static_cast<int>(pane.h * scale_y);
    // GL's viewport origin is the bottom-left corner; the rectangle is measured from the top.
    p.y_bottom = framebuffer_height - static_cast<int>((pane.y + pane.h) * scale_y);
    return p;
}

std::optional<PanePixel> pixelInPane(const PaneRect& pane, const PanePixels& pixels, double x, double y) {
    if (!pane.contains(x, y) || pixels.width <= 0 || pixels.height <= 0 || pane.w <= 0.0f || pane.h <= 0.0f)
        return std::nullopt;
    // Window units to the pane's pixels; a point on the last unit maps to the last pixel.
    const int px = static_cast<int>((x - pane.x) * pixels.width / pane.w);
    const int py = static_cast<int>((y - pane.y) * pixels.height / pane.h);
    return PanePixel{std::clamp(px, 0, pixels.width - 1), std::clamp(py, 0, pixels.height - 1)};
}

std::vector<ScreenshotTile> screenshotTiles(const std::vector<PanePixels>& panes, const PanePixels& viewport, int width,
                                            int height) {
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("screenshotTiles: the screenshot must be at least 1x1 pixels, got " +
                                    std::to_string(width) + "x" + std::to_string(height));
    if (viewport.width <= 0 || viewport.height <= 0) throw std::invalid_argument("screenshotTiles: the viewport is empty");
    const double sx = static_cast<double>(width) / viewport.width;
    const double sy = static_cast<double>(height) / viewport.height;
    // Each edge is mapped on its own, so two panes that share an edge in the window share it here.
    const auto edgeX = [&](int x) { return std::clamp(static_cast<int>(std::lround((x - viewport.x) * sx)), 0, width); };
    const auto edgeY = [&](int y) { return std::clamp(static_cast<int>(std::lround((y - viewport.y_top) * sy)), 0, height); };
    std::vector<ScreenshotTile> tiles;
    tiles.reserve(panes.size());
    for (const PanePixels& p : panes) {
        ScreenshotTile t;
        t.x = std::min(edgeX(p.x), width - 1);
        t.y = std::min(edgeY(p.y_top), height - 1);
        t.width = std::max(1, edgeX(p.x + p.width) - t.x);
        t.height = std::max(1, edgeY(p.y_top + p.height) - t.y);
        tiles.push_back(t);
    }
    return tiles;
}

void pasteTile(Image& target, const Image& tile_image, const ScreenshotTile& tile) {
    if (tile_image.width != tile.width || tile_image.height != tile.height ||
        tile_image.pixels.size() != static_cast<std::size_t>(tile.width) * static_cast<std::size_t>(tile.height))
        throw std::invalid_argument("pasteTile: the image is " + std::to_string(tile_image.width) + "x" +
                                    std::to_string(tile_image.height) + ", the tile " + std::to_string(tile.width) + "x" +
                                    std::to_string(tile.height));
    if (tile.x < 0 || tile.y < 0 || tile.x + tile.width > target.width || tile.y + tile.height > target.height)
        throw std::invalid_argument("pasteTile: the tile does not lie inside the " + std::to_string(target.width) + "x" +
                                    std::to_string(target.height) + " screenshot");
    for (int y = 0; y < tile.height; ++y)
        std::copy_n(tile_image.pixels.begin() + static_cast<std::ptrdiff_t>(y) * tile.width, tile.width,
                    target.pixels.begin() + static_cast<std::ptrdiff_t>(tile.y + y) * target.width + tile.x);
}

std::string materialDisplayName(const Material& material) {
    for (const NamedMaterial& entry : materialLibrary()) {
        if (entry.material == material) return std::string(entry.name);
    }
    return "custom material";
}

std::string describeScene(const Scene& s, std::size_t object) {
    std::string text = std::string(info(s.model).name) + ", " + toString(s.shading) + " shading";
    if (s.objects.empty()) return text;
    const Object& shown = s.objects[std::min(object, s.objects.size() - 1)];
    const std::string material = materialDisplayName(shown.material);
    text += ", " + material;
    const bool one_material = std::all_of(s.objects.begin(), s.objects.end(),
                                          [&](const Object& o) { return o.material == shown.material; });
    // An object named after its material (the material chart's spheres) is named once.
    if (!one_material && shown.name != material) text += " on " + shown.name;
    return text;
}

}  // namespace shadelab::app
