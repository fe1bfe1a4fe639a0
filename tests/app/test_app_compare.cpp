// The comparison views' logic: scene B is scene A with overrides, the triptych's three shadings, and
// how panes divide the viewport and map window points to pixels.
#include "compare_scenes.h"

#include "shadelab/lighting_models.h"
#include "shadelab/materials.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace shadelab::app {
namespace {

Material namedMaterial(std::string_view name) {
    for (const NamedMaterial& m : materialLibrary()) {
        if (m.name == name) return m.material;
    }
    ADD_FAILURE() << "no material " << name;
    return {};
}

TEST(CompareScenes, NoOverridesGivesSceneA) {
    const Scene a = defaultScene();
    EXPECT_EQ(deriveSceneB(a, SceneOverrides{}), a);
}

TEST(CompareScenes, EachOverrideChangesOnlyItsField) {
    Scene a = defaultScene();
    a.model = LightingModel::Phong;
    a.shading = ShadingModel::Phong;

    SceneOverrides model_only;
    model_only.model = LightingModel::BlinnPhong;
    Scene b = deriveSceneB(a, model_only);
    EXPECT_EQ(b.model, LightingModel::BlinnPhong);
    b.model = a.model;
    EXPECT_EQ(b, a) << "nothing but the model may differ";

    SceneOverrides shading_only;
    shading_only.shading = ShadingModel::Gouraud;
    b = deriveSceneB(a, shading_only);
    EXPECT_EQ(b.shading, ShadingModel::Gouraud);
    b.shading = a.shading;
    EXPECT_EQ(b, a);

    SceneOverrides material_only;
    material_only.material = namedMaterial("chrome");
    b = deriveSceneB(a, material_only);
    EXPECT_EQ(b.objects[0].material, namedMaterial("chrome"));
    b.objects[0].material = a.objects[0].material;
    EXPECT_EQ(b, a);
}

TEST(CompareScenes, EditsToAShowOnBothSides) {
    Scene a = defaultScene();
    SceneOverrides overrides;
    overrides.shading = ShadingModel::Flat;
    a.lights.at(0).color = Vec3(0.3, 0.6, 0.9);
    a.camera.eye = Vec3(1.0, 2.0, 5.0);
    const Scene b = deriveSceneB(a, overrides);
    EXPECT_EQ(b.lights, a.lights);
    EXPECT_EQ(b.camera, a.camera);
    EXPECT_EQ(b.shading, ShadingModel::Flat);
}

TEST(CompareScenes, AFreshComparisonContrastsTheLightingModel) {
    Scene a = defaultScene();
    a.model = LightingModel::Phong;
    EXPECT_EQ(deriveSceneB(a, contrastingOverrides(a)).model, LightingModel::BlinnPhong);
    EXPECT_FALSE(contrastingOverrides(a).material.has_value());
    // Blinn-Phong beta = 64 against Cook-Torrance at the matching alpha = sqrt(2 / 66).
    a.model = LightingModel::BlinnPhong;
    a.objects[0].material.shininess = 64.0;
    const SceneOverrides o = contrastingOverrides(a);
    EXPECT_EQ(o.model, LightingModel::CookTorrance);
    EXPECT_FALSE(o.shading.has_value());
    ASSERT_TRUE(o.material.has_value());
    EXPECT_DOUBLE_EQ(o.material->roughness * o.material->roughness, std::sqrt(2.0 / 66.0));
    EXPECT_EQ(o.material->shininess, 64.0);
    // From the last model the comparison wraps to the first and keeps A's material.
    a.model = lightingModels().back().id;
    EXPECT_EQ(contrastingOverrides(a).model, lightingModels().front().id);
    EXPECT_FALSE(contrastingOverrides(a).material.has_value());
}

TEST(CompareScenes, TriptychIsFlatGouraudPhongOfTheSameScene) {
    Scene a = defaultScene();
    a.shading = ShadingModel::Gouraud;
    a.objects[0].material.shininess = 77.0;
    const auto three = shadingTriptych(a);
    EXPECT_EQ(three[0].shading, ShadingModel::Flat);
    EXPECT_EQ(three[1].shading, ShadingModel::Gouraud);
    EXPECT_EQ(three[2].shading, ShadingModel::Phong);
    for (Scene s : three) {
        s.shading = a.shading;
        EXPECT_EQ(s, a);
    }
}

TEST(CompareScenes, APortraitPaneWidensTheViewToKeepTheObjectWhole) {
    Camera c;
    c.fov_deg = 45.0;
    EXPECT_EQ(fitCameraToPane(c, 1.5), c) << "a landscape pane keeps the camera";
    EXPECT_EQ(fitCameraToPane(c, 1.0), c);
    Camera fitted = fitCameraToPane(c, 0.5);
    // The horizontal half-angle of the fitted camera is the original vertical half-angle.
    const double pi = 3.14159265358979323846;
    const double horizontal_half = std::atan(std::tan(fitted.fov_deg * pi / 360.0) * 0.5);
    EXPECT_NEAR(horizontal_half, 22.5 * pi / 180.0, 1e-12);
    fitted.fov_deg = c.fov_deg;
    EXPECT_EQ(fitted, c) << "only the field of view changes";
    EXPECT_LE(fitCameraToPane(c, 0.01).fov_deg, 150.0) << "a sliver of a pane does not get a fish-eye";
    EXPECT_THROW(fitCameraToPane(c, 0.0), std::invalid_argument);
    EXPECT_THROW(fitCameraToPane(c, std::nan("")), std::invalid_argument);
}

TEST(Panes, OnePaneIsTheWholeArea) {
    const PaneRect area{10.0f, 20.0f, 640.0f, 480.0f};
    const auto panes = splitPanes(area, 1, 4.0f);
    ASSERT_EQ(panes.size(), 1u);
    EXPECT_FLOAT_EQ(panes[0].x, 10.0f);
    EXPECT_FLOAT_EQ(panes[0].w, 640.0f);
    EXPECT_FLOAT_EQ(panes[0].h, 480.0f);
}

TEST(Panes, PanesTileTheAreaWithGapsAndNeverOverlap) {
    const PaneRect area{0.0f, 19.0f, 1001.0f, 600.0f};
    for (int count : {2, 3}) {
        const auto panes = splitPanes(area, count, 3.0f);
        ASSERT_EQ(panes.size(), static_cast<std::size_t>(count));
        EXPECT_FLOAT_EQ(panes.front().x, area.x);
        EXPECT_FLOAT_EQ(panes.back().x + panes.back().w, area.x + area.w) << "the last pane reaches the right edge";
        for (std::size_t i = 0; i + 1 < panes.size(); ++i) {
            EXPECT_FLOAT_EQ(panes[i + 1].x - (panes[i].x + panes[i].w), 3.0f) << "gap between " << i << " and " << i + 1;
            EXPECT_NEAR(panes[i].w, panes[i + 1].w, 1.5f) << "panes are (nearly) equal";
        }
        for (const PaneRect& p : panes) {
            EXPECT_FLOAT_EQ(p.y, area.y);
            EXPECT_FLOAT_EQ(p.h, area.h);
        }
    }
}

TEST(Panes, AGapWiderThanTheAreaGivesEmptyPanesNotNegativeOnes) {
    const auto panes = splitPanes(PaneRect{0.0f, 0.0f, 4.0f, 10.0f}, 3, 10.0f);
    for (const PaneRect& p : panes) EXPECT_GE(p.w, 0.0f);
    EXPECT_THROW(splitPanes(PaneRect{}, 0, 1.0f), std::invalid_argument);
}

TEST(Panes, PaneAtFindsTheRightPane) {
    const auto panes = splitPanes(PaneRect{0.0f, 0.0f, 300.0f, 100.0f}, 2, 0.0f);
    EXPECT_EQ(paneAt(panes, 10.0, 50.0), 0);
    EXPECT_EQ(paneAt(panes, 290.0, 50.0), 1);
    EXPECT_FALSE(paneAt(panes, 10.0, 150.0).has_value());
    EXPECT_FALSE(paneAt(panes, -1.0, 50.0).has_value());
}

TEST(Panes, PixelsFollowTheFramebufferScaleAndGlOrigin) {
    // A HiDPI framebuffer (2 pixels per window unit), 800 pixels tall.
    const PaneRect pane{100.0f, 20.0f, 200.0f, 150.0f};
    const PanePixels p = panePixels(pane, 2.0f, 2.0f, 800);
    EXPECT_EQ(p.x, 200);
    EXPECT_EQ(p.width, 400);
    EXPECT_EQ(p.y_top, 40);
    EXPECT_EQ(p.height, 300);
    EXPECT_EQ(p.y_bottom, 800 - 340) << "glViewport's y counts from the bottom";
}

TEST(Panes, WindowPointsMapToPanePixelsTopLeftOrigin) {
    const PaneRect pane{100.0f, 20.0f, 200.0f, 150.0f};
    const PanePixels p = panePixels(pane, 2.0f, 2.0f, 800);
    const auto corner = pixelInPane(pane, p, 100.0, 20.0);
    ASSERT_TRUE(corner.has_value());
    EXPECT_EQ(corner->x, 0);
    EXPECT_EQ(corner->y, 0);
    const auto centre = pixelInPane(pane, p, 200.0, 95.0);
    ASSERT_TRUE(centre.has_value());
    EXPECT_EQ(centre->x, 200);
    EXPECT_EQ(centre->y, 150);
    const auto last = pixelInPane(pane, p, 299.99, 169.99);
    ASSERT_TRUE(last.has_value());
    EXPECT_EQ(last->x, 399);
    EXPECT_EQ(last->y, 299);
    EXPECT_FALSE(pixelInPane(pane, p, 300.0, 100.0).has_value()) << "the right edge belongs to the next pane";
    EXPECT_FALSE(pixelInPane(pane, p, 50.0, 100.0).has_value());
}

// A | B | |A-B| at the window's own size: the tiles are the panes, moved to the viewport's origin.
TEST(SplitScreenshot, TilesAtTheViewportSizeAreThePanesRelativeToTheViewport) {
    const PanePixels viewport{0, 21, 21, 850, 678};
    const std::vector<PanePixels> panes{{0, 21, 21, 283, 678}, {283, 21, 21, 283, 678}, {566, 21, 21, 284, 678}};
    const std::vector<ScreenshotTile> tiles = screenshotTiles(panes, viewport, 850, 678);
    ASSERT_EQ(tiles.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(tiles[i].x, panes[i].x) << i;
        EXPECT_EQ(tiles[i].y, 0) << i;
        EXPECT_EQ(tiles[i].width, panes[i].width) << i;
        EXPECT_EQ(tiles[i].height, 678) << i;
    }
}

// A custom size scales the layout; neighbours stay adjacent and the tiles cover the image exactly.
TEST(SplitScreenshot, CustomSizeKeepsTheLayoutWithoutGapsOrOverlaps) {
    const PanePixels viewport{10, 30, 0, 850, 678};
    const std::vector<PanePixels> panes{{10, 30, 0, 283, 678}, {293, 30, 0, 283, 678}, {576, 30, 0, 284, 678}};
    for (const auto& [w, h] : {std::pair{1920, 1080}, std::pair{101, 37}, std::pair{3, 1}}) {
        const std::vector<ScreenshotTile> tiles = screenshotTiles(panes, viewport, w, h);
        ASSERT_EQ(tiles.size(), 3u);
        EXPECT_EQ(tiles[0].x, 0);
        for (std::size_t i = 0; i + 1 < tiles.size(); ++i) EXPECT_EQ(tiles[i].x + tiles[i].width, tiles[i + 1].x) << w;
        EXPECT_EQ(tiles.back().x + tiles.back().width, w);
        for (const ScreenshotTile& t : tiles) {
            EXPECT_EQ(t.y, 0);
            EXPECT_EQ(t.height, h);
        }
        // Proportions follow the panes: the middle tile is a third of the width, to a pixel.
        EXPECT_NEAR(tiles[1].width, w * 283.0 / 850.0, 1.0) << w;
    }
    EXPECT_THROW(screenshotTiles(panes, viewport, 0, 10), std::invalid_argument);
    EXPECT_THROW(screenshotTiles(panes, PanePixels{}, 10, 10), std::invalid_argument);
}

TEST(SplitScreenshot, PasteTileCopiesRowsIntoPlaceAndRefusesMismatches) {
    Image target;
    target.width = 5;
    target.height = 4;
    target.pixels.assign(20, glm::vec4(0.0f));
    Image tile;
    tile.width = 2;
    tile.height = 3;
    for (int i = 0; i < 6; ++i) tile.pixels.emplace_back(static_cast<float>(i + 1), 0.0f, 0.0f, 1.0f);
    pasteTile(target, tile, ScreenshotTile{3, 1, 2, 3});
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 5; ++x) {
            const bool inside = x >= 3 && y >= 1;
            const float expected = inside ? static_cast<float>((y - 1) * 2 + (x - 3) + 1) : 0.0f;
            EXPECT_EQ(target.at(x, y).x, expected) << x << "," << y;
        }
    EXPECT_THROW(pasteTile(target, tile, ScreenshotTile{4, 1, 2, 3}), std::invalid_argument);  // sticks out
    EXPECT_THROW(pasteTile(target, tile, ScreenshotTile{0, 0, 3, 2}), std::invalid_argument);  // wrong size
}

TEST(CompareScenes, BsMaterialGoesToTheSelectedObjectOfAWholeScene) {
    Scene a = defaultScene();
    a.objects.push_back(a.objects[0]);
    a.objects.push_back(a.objects[0]);
    a.objects[0].name = "left";
    a.objects[1].name = "middle";
    a.objects[2].name = "right";
    a.objects[2].material = namedMaterial("gold");
    SceneOverrides o;
    o.material = namedMaterial("chrome");
    const Scene b = deriveSceneB(a, o, OverrideTarget{1, false});
    ASSERT_EQ(b.objects.size(), 3u) << "B is the whole scene";
    EXPECT_EQ(b.objects[1].material, namedMaterial("chrome"));
    EXPECT_EQ(b.objects[0].material, a.objects[0].material);
    EXPECT_EQ(b.objects[2].material, namedMaterial("gold"));
    // Past the end: the last object.
    EXPECT_EQ(deriveSceneB(a, o, OverrideTarget{9, false}).objects[2].material, namedMaterial("chrome"));
    EXPECT_EQ(overriddenObject(a, OverrideTarget{9, false}), 2u);
    // "Same material for all": every object.
    const Scene all = deriveSceneB(a, o, OverrideTarget{1, true});
    for (const Object& object : all.objects) EXPECT_EQ(object.material, namedMaterial("chrome"));
    // The caption names the object when the materials differ.
    EXPECT_EQ(describeScene(b, 1).find("chrome on middle") != std::string::npos, true) << describeScene(b, 1);
    EXPECT_EQ(describeScene(all, 0).find(" on "), std::string::npos) << describeScene(all, 0);
    Scene chart = b;
    chart.objects[1].name = "chrome";
    EXPECT_EQ(describeScene(chart, 1).find(" on "), std::string::npos) << "named once: " << describeScene(chart, 1);
}

}  // namespace
}  // namespace shadelab::app
