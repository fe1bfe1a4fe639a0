// The panel's edit checks: valid values pass, invalid ones are refused with a message naming the
// value, and the rules agree with the preset loader (a value the panel accepts loads back).
#include "shadelab/validity.h"

#include "shadelab/preset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace shadelab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void expectRefused(const std::string& message, const std::string& mentions) {
    EXPECT_FALSE(message.empty()) << "expected a refusal mentioning " << mentions;
    EXPECT_NE(message.find(mentions), std::string::npos) << message;
}

TEST(EditChecks, Colours) {
    EXPECT_EQ(checkColor({0.0, 0.5, 20.0}), "");
    expectRefused(checkColor({-0.1, 0.5, 0.5}), "-0.1");
    expectRefused(checkColor({kNaN, 0.5, 0.5}), "nan");
    expectRefused(checkColor({2e9, 0.5, 0.5}), "2e+09");
}

TEST(EditChecks, Shininess) {
    EXPECT_EQ(checkShininess(0.0), "");
    EXPECT_EQ(checkShininess(1e4), "");
    expectRefused(checkShininess(-1.0), "-1");
    expectRefused(checkShininess(kInf), "inf");
}

TEST(EditChecks, SpotLightAngles) {
    EXPECT_EQ(checkSpotCutoff(25.0, 5.0), "");
    EXPECT_EQ(checkSpotCutoff(90.0, 0.0), "");
    expectRefused(checkSpotCutoff(0.0, 0.0), "(0, 90]");
    expectRefused(checkSpotCutoff(91.0, 0.0), "91");
    expectRefused(checkSpotCutoff(10.0, 12.0), "must be ≥ soft_edge_deg = 12, got 10");
    EXPECT_EQ(checkSoftEdge(0.0, 25.0), "");
    EXPECT_EQ(checkSoftEdge(25.0, 25.0), "");
    expectRefused(checkSoftEdge(26.0, 25.0), "26");
    expectRefused(checkSoftEdge(-1.0, 25.0), "-1");
    EXPECT_EQ(checkSpotExponent(0.0), "");
    expectRefused(checkSpotExponent(-0.5), "-0.5");
}

TEST(EditChecks, DirectionsAndScale) {
    EXPECT_EQ(checkDirection({0.0, -1.0, 0.0}), "");
    expectRefused(checkDirection({0.0, 0.0, 0.0}), "non-zero");
    EXPECT_EQ(checkScale({1.0, 0.2, -3.0}), "") << "a negative scale mirrors; it is valid";
    expectRefused(checkScale({1.0, 0.0, 1.0}), "non-zero");
    EXPECT_EQ(checkPosition({1e8, -1e8, 0.0}), "");
    expectRefused(checkPosition({kInf, 0.0, 0.0}), "inf");
    expectRefused(checkAngles({0.0, kNaN, 0.0}), "components must be finite");
}

TEST(EditChecks, Camera) {
    EXPECT_EQ(checkFieldOfView(45.0), "");
    expectRefused(checkFieldOfView(0.0), "(0, 180)");
    expectRefused(checkFieldOfView(180.0), "180");
    EXPECT_EQ(checkClipPlanes(0.1, 100.0), "");
    const char* field = "";
    expectRefused(checkClipPlanes(0.0, 100.0, &field), "must be > 0, got 0");
    EXPECT_STREQ(field, "near");
    expectRefused(checkClipPlanes(5.0, 5.0, &field), "far = 5 must be > near = 5");
    EXPECT_STREQ(field, "far");
    EXPECT_EQ(checkCameraFrame({0, 0, 4}, {0, 0, 0}, {0, 1, 0}), "");
    expectRefused(checkCameraFrame({1, 2, 3}, {1, 2, 3}, {0, 1, 0}, &field), "must differ");
    EXPECT_STREQ(field, "target");
    expectRefused(checkCameraFrame({0, 4, 0}, {0, 0, 0}, {0, 1, 0}, &field), "parallel");
    EXPECT_STREQ(field, "up");
    expectRefused(checkCameraFrame({0, 0, 4}, {0, 0, 0}, {0, 0, 0}, &field), "must be a non-zero vector");
    EXPECT_STREQ(field, "up");
}

TEST(EditChecks, MeshDetailFollowsTheCoresRanges) {
    EXPECT_EQ(checkMeshDetail(MeshShape::Icosphere, 0), "");
    EXPECT_EQ(checkMeshDetail(MeshShape::Icosphere, 7), "");
    expectRefused(checkMeshDetail(MeshShape::Icosphere, 8), "icosphere detail must be in [0, 7], got 8");
    expectRefused(checkMeshDetail(MeshShape::Sphere, 2), "got 2");
    EXPECT_EQ(checkMeshDetail(MeshShape::Sphere, 32), "");
    EXPECT_EQ(checkMeshDetail(MeshShape::Obj, -5), "") << "an OBJ file has no detail level";
}

// The panel and the preset loader must agree: what the panel lets through saves and loads back, and
// what the loader refuses the panel refuses too.
Scene sceneWithEveryPanelValueAtItsEdge() {
    Scene scene = defaultScene();
    Light spot;
    spot.type = LightType::Spot;
    spot.cutoff_deg = 90.0;
    spot.soft_edge_deg = 90.0;
    spot.exponent = 0.0;
    spot.direction = {0.0, 1e-9 * 2.0, 0.0};
    spot.color = {0.0, 0.0, 1e9};
    scene.lights.push_back(spot);
    scene.objects[0].material.shininess = 0.0;
    scene.objects[0].transform.scale = {2e-9, -1e9, 1.0};
    scene.camera.fov_deg = 179.9;
    return scene;
}

TEST(EditChecks, ValuesThePanelAcceptsLoadBack) {
    const Scene scene = sceneWithEveryPanelValueAtItsEdge();
    const Light& spot = scene.lights.back();
    ASSERT_EQ(checkSpotCutoff(spot.cutoff_deg, spot.soft_edge_deg), "");
    ASSERT_EQ(checkSoftEdge(spot.soft_edge_deg, spot.cutoff_deg), "");
    ASSERT_EQ(checkDirection(spot.direction), "");
    ASSERT_EQ(checkColor(spot.color), "");
    ASSERT_EQ(checkShininess(scene.objects[0].material.shininess), "");
    ASSERT_EQ(checkScale(scene.objects[0].transform.scale), "");
    ASSERT_EQ(checkFieldOfView(scene.camera.fov_deg), "");
    const LoadedPreset loaded = parsePreset(presetToJson(scene));
    EXPECT_EQ(loaded.scene, scene);
}

TEST(EditChecks, ValuesTheLoaderRefusesThePanelRefuses) {
    const auto refusedByLoader = [](const Scene& scene) {
        try {
            parsePreset(presetToJson(scene));
            return false;
        } catch (const PresetError&) {
            return true;
        }
    };
    Scene zero_scale = defaultScene();
    zero_scale.objects[0].transform.scale = {1.0, 0.0, 1.0};
    EXPECT_TRUE(refusedByLoader(zero_scale));
    EXPECT_NE(checkScale(zero_scale.objects[0].transform.scale), "");

    Scene wide_cutoff = defaultScene();
    wide_cutoff.lights[0].type = LightType::Spot;
    wide_cutoff.lights[0].cutoff_deg = 120.0;
    EXPECT_TRUE(refusedByLoader(wide_cutoff));
    EXPECT_NE(checkSpotCutoff(120.0, 0.0), "");

    Scene huge_position = defaultScene();
    huge_position.lights[0].position = {2e9, 0.0, 0.0};
    EXPECT_TRUE(refusedByLoader(huge_position));
    EXPECT_NE(checkPosition(huge_position.lights[0].position), "");

    Scene parallel_up = defaultScene();
    parallel_up.camera.up = parallel_up.camera.target - parallel_up.camera.eye;
    EXPECT_TRUE(refusedByLoader(parallel_up));
    EXPECT_NE(checkCameraFrame(parallel_up.camera.eye, parallel_up.camera.target, parallel_up.camera.up), "");

    Scene negative_colour = defaultScene();
    negative_colour.objects[0].material.diffuse.y = -0.25;
    EXPECT_TRUE(refusedByLoader(negative_colour));
    EXPECT_NE(checkColor(negative_colour.objects[0].material.diffuse), "");
}

}  // namespace
}  // namespace shadelab
