// The false-colour term views on real renders (gl tier): Renderer::renderDebug of a sphere lit by a
// point and a spot light, then computeFalseColor. Each view's value at a pixel must be the reference's
// at that pixel's position and normal; background pixels are no-data; nothing is NaN for a light on
// the surface or a zero normal; a light or material edit gives the same images (so the explorer may
// reuse them); and shadelab-render --view writes the same picture.
#include "shadelab/false_color.h"
#include "shadelab/image.h"
#include "gl_test.h"
#include "render_command.h"
#include "shadelab/preset.h"
#include "shadelab/reference.h"
#include "shadelab/renderer.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace shadelab {

using testing::CommandResult;
using testing::runRenderer;

namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 96;
constexpr int kHeight = 72;

// A unit sphere at the origin seen from +z, a point light up and to the right that attenuates, and a
// spot light from the upper left aimed at the sphere with a soft edge narrower than the sphere.
Scene sphereScene() {
    Scene scene = defaultScene();
    scene.objects[0].mesh = MeshDesc{MeshShape::Sphere, 48, {}};
    scene.shading = ShadingModel::Phong;
    scene.lights.clear();
    Light point;
    point.type = LightType::Point;
    point.position = {2.5, 1.5, 1.0};
    point.attenuation = {1.0, 0.35, 0.44};
    scene.lights.push_back(point);
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {-2.0, 2.0, 3.0};
    spot.direction = glm::normalize(Vec3(0.0, 0.0, 0.0) - spot.position);
    spot.cutoff_deg = 12.0;
    spot.soft_edge_deg = 4.0;
    spot.exponent = 2.0;
    spot.attenuation = {1.0, 0.1, 0.0};
    scene.lights.push_back(spot);
    return scene;
}

struct Pixel {
    Vec3 position;  // world: eye + the float camera-relative position, in double
    Vec3 normal;
};

Pixel pixelOf(const DebugImages& images, const Vec3& eye, std::size_t i) {
    const glm::vec4& r = images.relative_position.pixels[i];
    const glm::vec4& n = images.normal.pixels[i];
    return {eye + Vec3(r.x, r.y, r.z), Vec3(n.x, n.y, n.z)};
}

class GlFalseColor : public GlTest {
protected:
    static FalseColorField viewOf(const Scene& scene, FalseColorView view, int light, const DebugImages& images) {
        return computeFalseColor(scene, view, light, images.relative_position, images.normal, scene.camera.eye);
    }
};

// The pixels the tests look at: a spread over the whole picture, some on the sphere, some not.
std::vector<std::size_t> samplePixels() {
    std::vector<std::size_t> pixels;
    for (int y = 2; y < kHeight; y += 7)
        for (int x = 1; x < kWidth; x += 5) pixels.push_back(static_cast<std::size_t>(y) * kWidth + x);
    return pixels;
}

TEST_F(GlFalseColor, NDotLIsTheReferencesAtEachPixelAndBackgroundIsNoData) {
    const Scene scene = sphereScene();
    Renderer renderer;
    const DebugImages images = renderer.renderDebug(scene, kWidth, kHeight);
    for (int light : {0, 1}) {
        const FalseColorField field = viewOf(scene, FalseColorView::NDotL, light, images);
        int compared = 0, lit = 0, unlit = 0, background = 0;
        for (std::size_t i : samplePixels()) {
            if (images.relative_position.pixels[i].a == 0.0f) {
                EXPECT_EQ(field.states[i], PixelState::Background) << i;
                EXPECT_EQ(pixelColour(field, i), kNoDataColour);
                ++background;
                continue;
            }
            ASSERT_EQ(field.states[i], PixelState::Value) << i;
            const Pixel p = pixelOf(images, scene.camera.eye, i);
            // Independently, from the formula: n·l with l toward the light.
            const double by_hand = glm::dot(glm::normalize(p.normal), glm::normalize(scene.lights[light].position - p.position));
            EXPECT_NEAR(field.values[i], by_hand, 1e-12) << "pixel " << i;
            // And the reference's own number wherever it computes one (inside the spot's cone).
            const LightTerms ref = shadeReference(scene, p.position, p.normal, scene.camera.eye).lights[light];
            if (ref.contributes || light == 0) {
                EXPECT_EQ(field.values[i], ref.n_dot_l) << "pixel " << i;
            }
            ++compared;
            (field.values[i] > 0.0 ? lit : unlit)++;
        }
        EXPECT_GT(compared, 40);
        EXPECT_GT(background, 40);
        EXPECT_GT(lit, 5) << "light " << light + 1;
        EXPECT_GT(unlit, 5) << "light " << light + 1 << ": part of the visible sphere faces away";
        EXPECT_GE(field.min, -1.0);
        EXPECT_LE(field.max, 1.0);
        int background_pixels = 0;
        for (const glm::vec4& p : images.relative_position.pixels) background_pixels += p.a == 0.0f;
        EXPECT_EQ(field.covered + background_pixels, kWidth * kHeight);
    }
}

TEST_F(GlFalseColor, AttenuationIsOneOverTheReferencesAOfDWithItsRanges) {
    const Scene scene = sphereScene();
    Renderer renderer;
    const DebugImages images = renderer.renderDebug(scene, kWidth, kHeight);
    const FalseColorField field = viewOf(scene, FalseColorView::Attenuation, 0, images);
    ASSERT_TRUE(field.applies);
    for (std::size_t i : samplePixels()) {
        if (field.states[i] == PixelState::Background) continue;
        const Pixel p = pixelOf(images, scene.camera.eye, i);
        const LightTerms ref = shadeReference(scene, p.position, p.normal, scene.camera.eye).lights[0];
        EXPECT_EQ(field.values[i], 1.0 / ref.attenuation) << i;
        const double d = glm::length(scene.lights[0].position - p.position);
        EXPECT_NEAR(field.values[i], 1.0 / (1.0 + 0.35 * d + 0.44 * d * d), 1e-12) << i;
    }
    // The ranges over every covered pixel, recomputed here.
    double a_lo = 1e300, a_hi = 0.0, d_lo = 1e300, d_hi = 0.0;
    for (std::size_t i = 0; i < field.states.size(); ++i) {
        if (images.relative_position.pixels[i].a == 0.0f) continue;
        const double d = glm::length(scene.lights[0].position - pixelOf(images, scene.camera.eye, i).position);
        const double a = attenuationAt(scene.lights[0].attenuation, d);
        a_lo = std::min(a_lo, a);
        a_hi = std::max(a_hi, a);
        d_lo = std::min(d_lo, d);
        d_hi = std::max(d_hi, d);
    }
    EXPECT_NEAR(field.attenuation_min, a_lo, 1e-12);
    EXPECT_NEAR(field.attenuation_max, a_hi, 1e-12);
    EXPECT_NEAR(field.distance_min, d_lo, 1e-12);
    EXPECT_NEAR(field.distance_max, d_hi, 1e-12);
    EXPECT_NEAR(field.max, 1.0 / a_lo, 1e-12);
    EXPECT_GT(d_hi - d_lo, 1.0) << "the sphere spans a range of distances";
    // The directional fill light of the default scene has none.
    Scene with_sun = scene;
    with_sun.lights.push_back(defaultScene().lights.back());
    ASSERT_EQ(with_sun.lights.back().type, LightType::Directional);
    const FalseColorField sun = viewOf(with_sun, FalseColorView::Attenuation, 2, images);
    EXPECT_FALSE(sun.applies);
    EXPECT_NE(sun.message.find("no attenuation (directional)"), std::string::npos);
}

TEST_F(GlFalseColor, SpotFactorIsTheReferencesUnderEachConvention) {
    Renderer renderer;
    for (Convention convention : {Convention::Lecture, Convention::OpenGL, Convention::LearnOpenGL}) {
        Scene scene = sphereScene();
        scene.options.convention = convention;
        const DebugImages images = renderer.renderDebug(scene, kWidth, kHeight);
        const FalseColorField field = viewOf(scene, FalseColorView::Spot, 1, images);
        int inside = 0, outside = 0, edge = 0;
        for (std::size_t i = 0; i < field.states.size(); ++i) {
            if (field.states[i] == PixelState::Background) continue;
            ASSERT_EQ(field.states[i], PixelState::Value);
            const Pixel p = pixelOf(images, scene.camera.eye, i);
            const Vec3 to_point = glm::normalize(p.position - scene.lights[1].position);
            EXPECT_NEAR(field.values[i], spotFactor(scene.lights[1], to_point, convention), 1e-12) << i;
            const LightTerms ref = shadeReference(scene, p.position, p.normal, scene.camera.eye).lights[1];
            EXPECT_EQ(field.values[i], ref.spot) << i;
            inside += field.values[i] > 0.999;
            outside += field.values[i] == 0.0;
            edge += field.values[i] > 0.0 && field.values[i] < 0.999;
        }
        EXPECT_GT(outside, 50) << toString(convention) << ": the cone is narrower than the sphere";
        EXPECT_GT(edge, 10) << toString(convention) << ": the soft edge (or the exponent) grades the cone";
        if (convention == Convention::LearnOpenGL) {
            EXPECT_GT(inside, 10) << "the inner cone is 1";
        }
    }
    Scene scene = sphereScene();
    const DebugImages images = renderer.renderDebug(scene, kWidth, kHeight);
    const FalseColorField point = viewOf(scene, FalseColorView::Spot, 0, images);
    EXPECT_FALSE(point.applies) << "light 1 is a point light";
}

TEST_F(GlFalseColor, NormalsAsColoursShowTheSpheresSides) {
    const Scene scene = sphereScene();
    Renderer renderer;
    const DebugImages images = renderer.renderDebug(scene, kWidth, kHeight);
    const FalseColorField field = viewOf(scene, FalseColorView::Normal, -1, images);
    // Left, right, top and bottom of the sphere along the middle row and column, and the centre.
    const auto colourAt = [&](int x, int y) {
        const std::size_t i = static_cast<std::size_t>(y) * kWidth + x;
        EXPECT_EQ(field.states[i], PixelState::Value) << x << "," << y;
        return pixelColour(field, i);
    };
    int left = kWidth, right = -1, top = kHeight;
    for (int x = 0; x < kWidth; ++x)
        if (images.normal.at(x, kHeight / 2).a > 0.0f) {
            left = std::min(left, x);
            right = std::max(right, x);
        }
    for (int y = 0; y < kHeight; ++y)
        if (images.normal.at(kWidth / 2, y).a > 0.0f) top = std::min(top, y);
    ASSERT_LT(left, kWidth / 2);
    ASSERT_GT(right, kWidth / 2);
    const glm::vec3 l = colourAt(left + 1, kHeight / 2), r = colourAt(right - 1, kHeight / 2), t = colourAt(kWidth / 2, top + 1);
    const glm::vec3 c = colourAt(kWidth / 2, kHeight / 2);
    EXPECT_LT(l.r, 0.2f) << "the left edge faces -x";
    EXPECT_GT(r.r, 0.8f) << "the right edge faces +x";
    EXPECT_GT(t.g, 0.8f) << "the top faces +y (the picture's top row is row 0)";
    EXPECT_GT(c.b, 0.95f) << "the centre faces the eye, +z";
    EXPECT_NEAR(c.r, 0.5f, 0.05f);
    // Each unit normal is the sphere's (position / radius) to the tessellation's accuracy.
    for (std::size_t i = 0; i < field.states.size(); ++i) {
        if (field.states[i] != PixelState::Value) continue;
        const Vec3 analytic = glm::normalize(pixelOf(images, scene.camera.eye, i).position);
        EXPECT_LT(glm::length(field.normals[i] - analytic), 0.02) << i;
        EXPECT_NEAR(glm::length(field.normals[i]), 1.0, 1e-12);
    }
}

TEST_F(GlFalseColor, NoNaNForALightOnTheSurfaceOrAZeroNormal) {
    Scene scene = sphereScene();
    scene.lights[0].position = {0.0, 0.0, 1.0};  // on the sphere, in front of the eye
    scene.lights[0].attenuation = {0.5, 0.0, 1.0};
    scene.lights[1].position = {0.0, 0.0, 1.0};
    scene.lights[1].direction = {0.0, 0.0, -1.0};
    Renderer renderer;
    DebugImages images = renderer.renderDebug(scene, kWidth, kHeight);
    // A zero normal where the sphere's centre pixel is (renderDebug never writes one for a sphere, so
    // it is put into the read-back image, as a degenerate OBJ triangle would give it).
    const std::size_t centre = static_cast<std::size_t>(kHeight / 2) * kWidth + kWidth / 2;
    images.normal.pixels[centre] = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    for (FalseColorView view : kFalseColorViews) {
        if (usesMaps(view)) continue;  // no light and no normal in them (test_false_color_maps.cpp)
        for (int light : {0, 1}) {
            const FalseColorField field = viewOf(scene, view, light, images);
            for (double v : field.values) ASSERT_TRUE(std::isfinite(v)) << toString(view);
            for (const Vec3& n : field.normals) ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
            ASSERT_TRUE(std::isfinite(field.min) && std::isfinite(field.max));
            if (view == FalseColorView::NDotL || view == FalseColorView::Normal) {
                EXPECT_EQ(field.states[centre], PixelState::Undefined) << toString(view) << ": the zero normal";
            }
            if (view == FalseColorView::Attenuation && light == 0) {
                EXPECT_LE(field.max, 2.0) << "1/A(d) <= 1/a";
                EXPECT_GT(field.max, 1.5) << "pixels next to the light are near 1/a";
            }
            const std::vector<std::uint8_t> rgba = falseColorRgba(field);
            EXPECT_EQ(rgba.size(), static_cast<std::size_t>(kWidth) * kHeight * 4);
        }
    }
}

TEST_F(GlFalseColor, LightAndMaterialEditsLeaveTheImagesAsTheyWere) {
    // What lets the explorer skip the GPU while an attenuation slider moves.
    const Scene scene = sphereScene();
    Scene edited = scene;
    edited.lights[0].attenuation = {1.0, 0.0, 2.0};
    edited.lights[0].position = {-3.0, 0.0, 2.0};
    edited.lights[1].cutoff_deg = 30.0;
    edited.objects[0].material.shininess = 5.0;
    edited.options.convention = Convention::LearnOpenGL;
    ASSERT_TRUE(sameSurfaceGeometry(scene, edited));
    Renderer renderer;
    const DebugImages before = renderer.renderDebug(scene, kWidth, kHeight);
    const DebugImages after = renderer.renderDebug(edited, kWidth, kHeight);
    ASSERT_EQ(before.relative_position.pixels.size(), after.relative_position.pixels.size());
    for (std::size_t i = 0; i < before.relative_position.pixels.size(); ++i) {
        ASSERT_EQ(before.relative_position.pixels[i], after.relative_position.pixels[i]) << i;
        ASSERT_EQ(before.normal.pixels[i], after.normal.pixels[i]) << i;
    }
    const FalseColorField reused = viewOf(edited, FalseColorView::Attenuation, 0, before);
    const FalseColorField fresh = viewOf(edited, FalseColorView::Attenuation, 0, after);
    EXPECT_EQ(reused.values, fresh.values);
}

// ---- shadelab-render --view ----------------------------------------------------------------------

class GlFalseColorRender : public GlFalseColor {
protected:
    void SetUp() override {
        GlFalseColor::SetUp();
        work_ = fs::temp_directory_path() / ("shadelab-false-color-" + std::to_string(::getpid()) + "-" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(work_);
        fs::create_directories(work_);
        savePreset(sphereScene(), work_ / "sphere.json");
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(work_);
        GlFalseColor::TearDown();
    }
    fs::path work_;
};

TEST_F(GlFalseColorRender, WritesTheViewAboveItsLegend) {
    const fs::path out = work_ / "n-dot-l.png";
    const CommandResult run =
        runRenderer({(work_ / "sphere.json").string(), "--view", "n-dot-l", "--view-light", "2", "--size", "96x72", "-o",
                     out.string()},
                    work_ / "log.txt");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const Image png = readPng(out);
    ASSERT_EQ(png.width, kWidth);
    ASSERT_GT(png.height, kHeight) << "the legend strip is below the picture";
    // The same view computed in-process, 8-bit, pixel for pixel.
    const Scene scene = loadPreset(work_ / "sphere.json").scene;
    Renderer renderer;
    const DebugImages images = renderer.renderDebug(scene, kWidth, kHeight);
    const std::vector<std::uint8_t> rgba = falseColorRgba(viewOf(scene, FalseColorView::NDotL, 1, images));
    int differing = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            for (int k = 0; k < 3; ++k) {
                const int expected = rgba[(static_cast<std::size_t>(y) * kWidth + x) * 4 + k];
                differing += std::lround(png.at(x, y)[k] * 255.0f) != expected;
            }
    EXPECT_EQ(differing, 0);
    EXPECT_NE(run.output.find("n·l, light 2 (spot)"), std::string::npos) << run.output;
}

TEST_F(GlFalseColorRender, RefusesABadViewOrLightWithAClearMessage) {
    // The preset, then the arguments, then -o.
    const auto render = [&](std::vector<std::string> arguments, const char* log) {
        arguments.insert(arguments.begin(), (work_ / "sphere.json").string());
        arguments.insert(arguments.end(), {"-o", (work_ / "x.png").string()});
        return runRenderer(arguments, work_ / log);
    };
    CommandResult run = render({"--view", "ndotl"}, "a.txt");
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.output.find("--view: expected n-dot-l, attenuation, spot, normal, uv, texture, distribution or fresnel"), std::string::npos) << run.output;
    run = render({"--view", "spot", "--view-light", "3"}, "b.txt");
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.output.find("--view-light 3: the scene has 2 light(s)"), std::string::npos) << run.output;
    run = render({"--view-light", "1"}, "c.txt");
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.output.find("--view-light needs --view"), std::string::npos) << run.output;
    run = render({"--view", "normal", "--sweep", "model=phong,blinn-phong"}, "d.txt");
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.output.find("--view"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(work_ / "x.png")) << "nothing is written for a refused command";
    // A view that does not apply to the light is not an error: the picture says why.
    run = render({"--view", "spot", "--view-light", "1"}, "e.txt");
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("no spot factor"), std::string::npos) << run.output;
    EXPECT_TRUE(fs::exists(work_ / "x.png"));
}

}  // namespace
}  // namespace shadelab
