// The false-colour term views (false_color.h) on synthetic surfaces: every value against the
// reference's own numbers (shadeReference's LightTerms, attenuationAt, spotFactor) and against values
// worked out by hand, the no-data pixels, the colour maps' ends and the legends.
#include "shadelab/false_color.h"

#include "shadelab/reference.h"
#include "test_lights.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {
namespace {

using testing::directionalLight;
using testing::pointLight;
using testing::spotLight;

// One pixel of a synthetic DebugImages pair.
struct Sample {
    Vec3 world{0.0};   // world-space position of the surface
    Vec3 normal{0.0};  // as the normal image holds it (need not be unit)
    bool covered = true;
};

struct Surface {
    Image relative_position;
    Image normal;
    Vec3 eye{0.0};
};

// The images renderDebug would return for these pixels (one row), seen from `eye`.
Surface surfaceOf(const std::vector<Sample>& samples, const Vec3& eye) {
    Surface s;
    s.eye = eye;
    for (Image* image : {&s.relative_position, &s.normal}) {
        image->width = static_cast<int>(samples.size());
        image->height = 1;
    }
    for (const Sample& p : samples) {
        const Vec3 rel = p.world - eye;
        const float alpha = p.covered ? 1.0f : 0.0f;
        s.relative_position.pixels.emplace_back(static_cast<float>(rel.x), static_cast<float>(rel.y),
                                                static_cast<float>(rel.z), alpha);
        s.normal.pixels.emplace_back(static_cast<float>(p.normal.x), static_cast<float>(p.normal.y),
                                     static_cast<float>(p.normal.z), alpha);
    }
    return s;
}

// The world position and normal the view sees at pixel i: exactly what the images hold.
Vec3 worldAt(const Surface& s, std::size_t i) {
    const glm::vec4& r = s.relative_position.pixels[i];
    return s.eye + Vec3(r.x, r.y, r.z);
}
Vec3 normalAt(const Surface& s, std::size_t i) {
    const glm::vec4& n = s.normal.pixels[i];
    return Vec3(n.x, n.y, n.z);
}

FalseColorField viewOf(const Scene& scene, FalseColorView view, int light, const Surface& s) {
    return computeFalseColor(scene, view, light, s.relative_position, s.normal, s.eye);
}


Scene sceneWith(std::vector<Light> lights) {
    Scene scene = defaultScene();
    scene.lights = std::move(lights);
    return scene;
}

// A spread of points on the unit sphere with their outward normals, plus the awkward pixels.
std::vector<Sample> spherePoints() {
    std::vector<Sample> samples;
    for (int i = 0; i < 24; ++i) {
        const double theta = 0.3 + 2.4 * i / 23.0;  // from near the top to near the bottom
        const double phi = 0.7 * i;
        const Vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
        samples.push_back({n, n, true});
    }
    return samples;
}

const Vec3 kEye(0.0, 0.0, 4.0);

TEST(FalseColorNames, RoundTripAndRefuseUnknownNames) {
    for (FalseColorView view : kFalseColorViews) {
        FalseColorView parsed = FalseColorView::Normal;
        if (view == FalseColorView::Normal) parsed = FalseColorView::NDotL;
        ASSERT_TRUE(parse(toString(view), parsed)) << toString(view);
        EXPECT_EQ(parsed, view);
        EXPECT_NE(std::string(label(view)), "");
    }
    FalseColorView untouched = FalseColorView::Spot;
    EXPECT_FALSE(parse("ndotl", untouched));
    EXPECT_EQ(untouched, FalseColorView::Spot);
    EXPECT_EQ(std::string(toString(FalseColorView::NDotL)), "n-dot-l");
    EXPECT_FALSE(usesLight(FalseColorView::Normal));
    EXPECT_TRUE(usesLight(FalseColorView::Attenuation));
}

TEST(FalseColorNDotL, EqualsTheReferencePerPixelForPointAndDirectionalLights) {
    const Scene scene = sceneWith({pointLight({1.5, 2.0, 2.5}), directionalLight({0.3, -1.0, -0.4})});
    const Surface s = surfaceOf(spherePoints(), kEye);
    for (int light = 0; light < 2; ++light) {
        const FalseColorField field = viewOf(scene, FalseColorView::NDotL, light, s);
        ASSERT_EQ(field.values.size(), s.normal.pixels.size());
        int lit = 0, unlit = 0;
        for (std::size_t i = 0; i < field.values.size(); ++i) {
            ASSERT_EQ(field.states[i], PixelState::Value) << i;
            const ShadeResult ref = shadeReference(scene, worldAt(s, i), normalAt(s, i), s.eye);
            // The reference's own n·l (it fills n_dot_l for every enabled light with a direction).
            EXPECT_EQ(field.values[i], ref.lights[static_cast<std::size_t>(light)].n_dot_l) << "light " << light << " pixel " << i;
            (field.values[i] > 0.0 ? lit : unlit)++;
        }
        EXPECT_GT(lit, 0);
        EXPECT_GT(unlit, 0) << "the points go round the sphere: some face away from the light";
        EXPECT_GE(field.min, -1.0);
        EXPECT_LE(field.max, 1.0);
        EXPECT_LT(field.min, 0.0);
        EXPECT_GT(field.max, 0.0);
    }
}

TEST(FalseColorNDotL, MatchesValuesWorkedOutByHand) {
    // The point (0,0,1) lit from (0,0,3): l = +z. Normals +z, +x, -z and (1,0,1)/√2 (not unit in the image).
    const Scene scene = sceneWith({pointLight({0.0, 0.0, 3.0})});
    const Surface s = surfaceOf({{{0, 0, 1}, {0, 0, 1}}, {{0, 0, 1}, {1, 0, 0}}, {{0, 0, 1}, {0, 0, -2}}, {{0, 0, 1}, {3, 0, 3}}},
                                kEye);
    const FalseColorField field = viewOf(scene, FalseColorView::NDotL, 0, s);
    EXPECT_DOUBLE_EQ(field.values[0], 1.0);
    EXPECT_DOUBLE_EQ(field.values[1], 0.0);
    EXPECT_DOUBLE_EQ(field.values[2], -1.0);
    EXPECT_NEAR(field.values[3], std::numbers::sqrt2 / 2.0, 1e-15);
    EXPECT_DOUBLE_EQ(field.min, -1.0);
    EXPECT_DOUBLE_EQ(field.max, 1.0);
}

TEST(FalseColorNDotL, ZeroNormalAndLightAtThePointHaveNoValueAndNoNaN) {
    const Vec3 light_at(0.0, 0.0, 1.0);
    const Scene scene = sceneWith({pointLight(light_at)});
    const Surface s = surfaceOf({{{0, 0, 1}, {0, 0, 0}},                       // zero normal
                                 {light_at, {0, 0, 1}},                        // the light on the point
                                 {{0.6, 0, 0.8}, {0.6, 0, 0.8}},               // an ordinary point
                                 {{1e30, -1e30, 1e30}, {0, 0, 0}, false}},     // background, garbage inside
                                kEye);
    const FalseColorField field = viewOf(scene, FalseColorView::NDotL, 0, s);
    EXPECT_EQ(field.states[0], PixelState::Undefined);
    EXPECT_EQ(field.states[1], PixelState::Undefined);
    EXPECT_EQ(field.states[2], PixelState::Value);
    EXPECT_EQ(field.states[3], PixelState::Background);
    EXPECT_EQ(field.covered, 3);
    EXPECT_EQ(field.undefined, 2);
    for (double v : field.values) EXPECT_TRUE(std::isfinite(v));
    // Only the ordinary point is in the range.
    EXPECT_EQ(field.min, field.values[2]);
    EXPECT_EQ(field.max, field.values[2]);
    for (std::size_t i : {0u, 1u, 3u}) EXPECT_EQ(pixelColour(field, i), kNoDataColour) << i;
}

TEST(FalseColorAttenuation, ShowsOneOverAOfDAndTheRangesOfAAndD) {
    const Attenuation abc{1.0, 0.5, 0.25};
    const Scene scene = sceneWith({directionalLight({0, -1, 0}), pointLight({0.0, 3.0, 0.0}, abc)});
    std::vector<Sample> samples = spherePoints();
    samples.push_back({{0.0, 1.0, 0.0}, {0, 1, 0}});  // d = 2: A = 1 + 1 + 1 = 3
    samples.push_back({{5, 5, 5}, {0, 1, 0}, false});  // background: never part of the ranges
    const Surface s = surfaceOf(samples, kEye);
    const FalseColorField field = viewOf(scene, FalseColorView::Attenuation, 1, s);
    ASSERT_TRUE(field.applies);
    double lo = 1e300, hi = -1e300, a_lo = 1e300, a_hi = -1e300, d_lo = 1e300, d_hi = -1e300;
    for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
        ASSERT_EQ(field.states[i], PixelState::Value) << i;
        const LightTerms ref = shadeReference(scene, worldAt(s, i), normalAt(s, i), s.eye).lights[1];
        EXPECT_EQ(field.values[i], 1.0 / ref.attenuation) << i;
        EXPECT_EQ(field.values[i], 1.0 / attenuationAt(abc, ref.distance)) << i;
        lo = std::min(lo, field.values[i]);
        hi = std::max(hi, field.values[i]);
        a_lo = std::min(a_lo, ref.attenuation);
        a_hi = std::max(a_hi, ref.attenuation);
        d_lo = std::min(d_lo, ref.distance);
        d_hi = std::max(d_hi, ref.distance);
    }
    EXPECT_NEAR(field.values[samples.size() - 2], 1.0 / 3.0, 1e-7) << "d = 2 (float positions)";
    EXPECT_EQ(field.states.back(), PixelState::Background);
    EXPECT_EQ(field.min, lo);
    EXPECT_EQ(field.max, hi);
    EXPECT_EQ(field.attenuation_min, a_lo);
    EXPECT_EQ(field.attenuation_max, a_hi);
    EXPECT_EQ(field.distance_min, d_lo);
    EXPECT_EQ(field.distance_max, d_hi);
    EXPECT_DOUBLE_EQ(field.min * field.attenuation_max, 1.0) << "the smallest factor is 1 over the largest A(d)";
    EXPECT_EQ(scaleTop(field), field.max) << "the scale runs from 0 to the largest value in the picture";
}

TEST(FalseColorAttenuation, TheLightOnThePointHasAOfZeroDistance) {
    const Attenuation abc{2.0, 1.0, 1.0};
    const Vec3 at(0.0, 1.0, 0.0);
    const Scene scene = sceneWith({pointLight(at, abc)});
    const Surface s = surfaceOf({{at, {0, 1, 0}}, {{0, 0, 1}, {0, 0, 0}}}, kEye);
    const FalseColorField field = viewOf(scene, FalseColorView::Attenuation, 0, s);
    EXPECT_EQ(field.states[0], PixelState::Value);
    EXPECT_DOUBLE_EQ(field.values[0], 0.5) << "A(0) = a = 2";
    EXPECT_EQ(field.states[1], PixelState::Value) << "attenuation needs no normal";
    EXPECT_EQ(field.distance_min, 0.0);
}

TEST(FalseColorAttenuation, DirectionalLightsHaveNone) {
    const Scene scene = sceneWith({directionalLight({0, -1, 0})});
    const Surface s = surfaceOf(spherePoints(), kEye);
    const FalseColorField field = viewOf(scene, FalseColorView::Attenuation, 0, s);
    EXPECT_FALSE(field.applies);
    EXPECT_NE(field.message.find("no attenuation (directional)"), std::string::npos) << field.message;
    EXPECT_EQ(field.undefined, field.covered);
    EXPECT_EQ(field.covered, static_cast<int>(spherePoints().size()));
    const FalseColorLegend legend = falseColorLegend(scene, field);
    ASSERT_FALSE(legend.lines.empty());
    EXPECT_EQ(legend.lines.front(), field.message);
    EXPECT_TRUE(legend.bar.empty()) << "nothing is mapped: no scale to show";
    EXPECT_TRUE(legend.ticks.empty());
    for (std::size_t i = 0; i < field.states.size(); ++i) EXPECT_EQ(pixelColour(field, i), kNoDataColour);
}

// A spot light at (0, 3, 0) pointing straight down onto the plane y = 0; a pixel at radius r on the
// plane sees the axis at angle atan(r / 3).
std::vector<Sample> planeRing(const std::vector<double>& angles_deg) {
    std::vector<Sample> samples;
    for (double a : angles_deg) samples.push_back({{3.0 * std::tan(a * std::numbers::pi / 180.0), 0.0, 0.0}, {0, 1, 0}});
    return samples;
}

TEST(FalseColorSpot, IsTheReferencesSpotFactorUnderEachConvention) {
    const std::vector<double> angles{0.0, 5.0, 12.0, 18.0, 21.0, 23.0, 24.5, 26.0, 40.0};
    const Surface s = surfaceOf(planeRing(angles), kEye);
    for (Convention convention : {Convention::Lecture, Convention::OpenGL, Convention::LearnOpenGL}) {
        Scene scene = sceneWith({spotLight({0, 3, 0}, {0, -1, 0}, 25.0, 4.0, 6.0)});
        scene.options.convention = convention;
        const FalseColorField field = viewOf(scene, FalseColorView::Spot, 0, s);
        ASSERT_TRUE(field.applies);
        for (std::size_t i = 0; i < angles.size(); ++i) {
            ASSERT_EQ(field.states[i], PixelState::Value);
            const Vec3 to_point = glm::normalize(worldAt(s, i) - scene.lights[0].position);
            EXPECT_NEAR(field.values[i], spotFactor(scene.lights[0], to_point, convention), 1e-12) << angles[i];
            const LightTerms ref = shadeReference(scene, worldAt(s, i), normalAt(s, i), s.eye).lights[0];
            EXPECT_EQ(field.values[i], ref.spot) << toString(convention) << " at " << angles[i] << " degrees";
        }
        EXPECT_EQ(field.values.back(), 0.0) << "40 degrees is outside the 25 degree cone";
        EXPECT_GT(field.values.front(), 0.99) << "on the axis";
    }
}

TEST(FalseColorSpot, ShowsTheHardConeTheSoftEdgeAndTheLearnOpenGLRampByHand) {
    const Surface s = surfaceOf(planeRing({10.0, 24.9, 25.1, 22.0}), kEye);
    // Hard cone, exponent 0: 1 inside, 0 outside.
    Scene hard = sceneWith({spotLight({0, 3, 0}, {0, -1, 0}, 25.0, 0.0, 0.0)});
    FalseColorField field = viewOf(hard, FalseColorView::Spot, 0, s);
    EXPECT_EQ(field.values[0], 1.0);
    EXPECT_EQ(field.values[1], 1.0);
    EXPECT_EQ(field.values[2], 0.0);
    // Soft edge of 6 degrees: smoothstep between cos 25 and cos 19.
    Scene soft = sceneWith({spotLight({0, 3, 0}, {0, -1, 0}, 25.0, 0.0, 6.0)});
    field = viewOf(soft, FalseColorView::Spot, 0, s);
    const double deg = std::numbers::pi / 180.0;
    const double t = (std::cos(22.0 * deg) - std::cos(25.0 * deg)) / (std::cos(19.0 * deg) - std::cos(25.0 * deg));
    EXPECT_NEAR(field.values[3], t * t * (3.0 - 2.0 * t), 1e-6);
    EXPECT_EQ(field.values[0], 1.0) << "inside the inner cone";
    // LearnOpenGL: the linear ramp, no exponent.
    soft.options.convention = Convention::LearnOpenGL;
    soft.lights[0].exponent = 50.0;
    field = viewOf(soft, FalseColorView::Spot, 0, s);
    EXPECT_NEAR(field.values[3], t, 1e-6);
}

TEST(FalseColorSpot, NonSpotLightsGetAMessageAndTheLightOnThePointNoValue) {
    const Scene scene = sceneWith({pointLight({0, 3, 0}), spotLight({0, 1, 0}, {0, -1, 0}, 30.0, 0.0, 0.0)});
    const Surface s = surfaceOf({{{0, 1, 0}, {0, 1, 0}}, {{0, 0, 0}, {0, 1, 0}}}, kEye);
    const FalseColorField point = viewOf(scene, FalseColorView::Spot, 0, s);
    EXPECT_FALSE(point.applies);
    EXPECT_NE(point.message.find("no spot factor"), std::string::npos) << point.message;
    const FalseColorField spot = viewOf(scene, FalseColorView::Spot, 1, s);
    EXPECT_EQ(spot.states[0], PixelState::Undefined) << "the light sits on the point: no direction to the axis";
    EXPECT_EQ(spot.states[1], PixelState::Value);
    EXPECT_EQ(spot.values[1], 1.0);
    for (double v : spot.values) EXPECT_TRUE(std::isfinite(v));
}

TEST(FalseColorNormal, MapsTheUnitNormalToRgb) {
    const Scene scene = sceneWith({});
    const Surface s = surfaceOf({{{1, 0, 0}, {2, 0, 0}}, {{0, 1, 0}, {0, 1, 0}}, {{0, 0, 1}, {0, 0, -1}}, {{0, 0, 1}, {0, 0, 0}},
                                 {{0.6, 0.0, 0.8}, {0.6, 0.0, 0.8}}},
                                kEye);
    const FalseColorField field = viewOf(scene, FalseColorView::Normal, -1, s);
    EXPECT_EQ(field.light, -1);
    EXPECT_TRUE(field.values.empty());
    EXPECT_EQ(field.normals[0], Vec3(1, 0, 0)) << "normalised";
    EXPECT_EQ(pixelColour(field, 0), glm::vec3(1.0f, 0.5f, 0.5f));
    EXPECT_EQ(pixelColour(field, 1), glm::vec3(0.5f, 1.0f, 0.5f));
    EXPECT_EQ(pixelColour(field, 2), glm::vec3(0.5f, 0.5f, 0.0f));
    EXPECT_EQ(field.states[3], PixelState::Undefined);
    EXPECT_EQ(pixelColour(field, 3), kNoDataColour);
    const glm::vec3 c = pixelColour(field, 4);
    EXPECT_NEAR(c.r, 0.8f, 1e-6f);
    EXPECT_NEAR(c.g, 0.5f, 1e-6f);
    EXPECT_NEAR(c.b, 0.9f, 1e-6f);
}

TEST(FalseColorField, UsesTheEyeInDoubleFarFromTheOrigin) {
    // Float spacing at 1e4 is 1e-3; the view adds the small float offset to the eye in double.
    const Vec3 eye(1e4, 0.0, 0.0);
    const Vec3 point(1e4 + 0.123456789, 0.0, -2.0);
    const Scene scene = sceneWith({pointLight({1e4 + 0.123456789, 0.0, 0.0})});
    const Surface s = surfaceOf({{point, {0, 0, 1}}}, eye);
    const FalseColorField field = viewOf(scene, FalseColorView::NDotL, 0, s);
    EXPECT_NEAR(field.values[0], 1.0, 1e-12) << "the light straight above the point";
}

TEST(FalseColorField, DisabledLightsAreShownWithANote) {
    Scene scene = sceneWith({pointLight({0, 0, 3})});
    scene.lights[0].enabled = false;
    const Surface s = surfaceOf({{{0, 0, 1}, {0, 0, 1}}}, kEye);
    const FalseColorField field = viewOf(scene, FalseColorView::NDotL, 0, s);
    EXPECT_TRUE(field.applies);
    EXPECT_DOUBLE_EQ(field.values[0], 1.0);
    EXPECT_NE(field.message.find("switched off"), std::string::npos) << field.message;
}

TEST(FalseColorField, RefusesBadInputWithMessagesNamingIt) {
    const Scene scene = sceneWith({pointLight({0, 0, 3})});
    const Surface s = surfaceOf(spherePoints(), kEye);
    const auto message = [&](auto call) {
        try {
            call();
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    EXPECT_NE(message([&] { viewOf(scene, FalseColorView::NDotL, 1, s); }).find("light index 1"), std::string::npos);
    EXPECT_NE(message([&] { viewOf(scene, FalseColorView::Spot, -1, s); }).find("light index -1"), std::string::npos);
    EXPECT_NO_THROW(viewOf(scene, FalseColorView::Normal, 7, s)) << "the normal view needs no light";
    Image small = s.normal;
    small.width = 2;
    small.pixels.resize(2);
    EXPECT_NE(message([&] { computeFalseColor(scene, FalseColorView::NDotL, 0, s.relative_position, small, kEye); })
                  .find("differ in size"),
              std::string::npos);
    Image broken = s.normal;
    broken.pixels.pop_back();
    EXPECT_NE(message([&] { computeFalseColor(scene, FalseColorView::NDotL, 0, s.relative_position, broken, kEye); })
                  .find("normal image"),
              std::string::npos);
    EXPECT_THROW(falseColorLegend(scene, viewOf(scene, FalseColorView::NDotL, 0, s), 1), std::invalid_argument);
}

TEST(FalseColorGeometry, OnlyMeshTransformCameraAndShadingNeedANewRender) {
    const Scene base = defaultScene();
    Scene lights = base;
    lights.lights[0].attenuation.quadratic = 0.5;
    lights.lights[0].position.x += 1.0;
    lights.objects[0].material.shininess = 3.0;
    lights.options.convention = Convention::LearnOpenGL;
    lights.background = Vec3(1.0);
    EXPECT_TRUE(sameSurfaceGeometry(base, lights));
    Scene camera = base;
    camera.camera.eye.z += 1.0;
    EXPECT_FALSE(sameSurfaceGeometry(base, camera));
    Scene mesh = base;
    mesh.objects[0].mesh.detail = 7;
    EXPECT_FALSE(sameSurfaceGeometry(base, mesh));
    Scene transform = base;
    transform.objects[0].transform.scale.y = 2.0;
    EXPECT_FALSE(sameSurfaceGeometry(base, transform));
    Scene shading = base;
    shading.shading = ShadingModel::Flat;
    EXPECT_FALSE(sameSurfaceGeometry(base, shading));
}

double brightness(const glm::vec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }
double distance(const glm::vec3& a, const glm::vec3& b) { return glm::length(glm::dvec3(a) - glm::dvec3(b)); }

TEST(FalseColorMaps, NDotLIsDivergingWithAVisibleGateAtZero) {
    EXPECT_EQ(nDotLColour(0.0), glm::vec3(0.0f)) << "no diffuse light: black";
    const glm::vec3 one = nDotLColour(1.0), minus_one = nDotLColour(-1.0);
    EXPECT_GT(brightness(one), 0.9) << "the lit end is bright";
    EXPECT_GT(one.r, one.b);
    EXPECT_GT(minus_one.b, minus_one.r) << "the unlit end is blue";
    EXPECT_GT(distance(nDotLColour(-1e-6), nDotLColour(1e-6)), 0.5) << "just below 0 is clearly not just above 0";
    for (double v = -1.0; v < 0.0; v += 0.05) EXPECT_GT(nDotLColour(v).b, nDotLColour(v).r) << v;
    for (double v = 0.05; v <= 1.0; v += 0.05) {
        EXPECT_GE(nDotLColour(v).r, nDotLColour(v).b) << v;
        EXPECT_GT(brightness(nDotLColour(v)), brightness(nDotLColour(v - 0.05))) << "brighter with more light at " << v;
    }
    EXPECT_EQ(nDotLColour(3.0), one) << "outside the range: the nearest end";
    EXPECT_EQ(nDotLColour(-3.0), minus_one);
    EXPECT_EQ(nDotLColour(std::nan("")), kNoDataColour);
}

TEST(FalseColorMaps, SequentialRisesInBrightnessAndNoMapMakesTheNoDataGrey) {
    for (double t = 0.02; t <= 1.0; t += 0.02)
        EXPECT_GT(brightness(sequentialColour(t)), brightness(sequentialColour(t - 0.02))) << t;
    EXPECT_NEAR(sequentialColour(0.0).b, 0.329f, 1e-6f);
    EXPECT_NEAR(sequentialColour(1.0).r, 0.993f, 1e-6f);
    EXPECT_EQ(sequentialColour(-1.0), sequentialColour(0.0));
    EXPECT_EQ(sequentialColour(2.0), sequentialColour(1.0));
    EXPECT_EQ(sequentialColour(std::nan("")), kNoDataColour);
    for (double t = -1.0; t <= 1.0; t += 0.01) {
        EXPECT_GT(distance(nDotLColour(t), kNoDataColour), 0.05) << t;
        EXPECT_GT(distance(sequentialColour(0.5 * (t + 1.0)), kNoDataColour), 0.05) << t;
    }
}

TEST(FalseColorLegends, BarsAndTicksShowEachViewsScale) {
    const Scene scene = sceneWith({pointLight({0.0, 3.0, 0.0}, {1.0, 0.2, 0.1}), spotLight({0, 3, 0}, {0, -1, 0}, 30, 2, 5)});
    const Surface s = surfaceOf(spherePoints(), kEye);

    const FalseColorField n_dot_l = viewOf(scene, FalseColorView::NDotL, 0, s);
    FalseColorLegend legend = falseColorLegend(scene, n_dot_l, 21);
    EXPECT_EQ(legend.title, "n·l, light 1 (point)");
    ASSERT_EQ(legend.bar.size(), 21u);
    EXPECT_EQ(legend.bar.front(), nDotLColour(-1.0));
    EXPECT_EQ(legend.bar[10], nDotLColour(0.0));
    EXPECT_EQ(legend.bar.back(), nDotLColour(1.0));
    ASSERT_EQ(legend.ticks.size(), 3u);
    EXPECT_EQ(legend.ticks[0].text, "-1");
    EXPECT_EQ(legend.ticks[1].text, "0");
    EXPECT_EQ(legend.ticks[2].text, "1");
    EXPECT_EQ(legend.ticks[1].at, 0.5);

    const FalseColorField att = viewOf(scene, FalseColorView::Attenuation, 0, s);
    legend = falseColorLegend(scene, att);
    EXPECT_EQ(legend.bar.front(), sequentialColour(0.0));
    EXPECT_EQ(legend.bar.back(), sequentialColour(1.0));
    char top[32];
    std::snprintf(top, sizeof top, "%.3g", att.max);
    EXPECT_EQ(legend.ticks.back().text, top) << "the scale's top is the picture's largest 1/A(d)";
    EXPECT_EQ(legend.ticks.front().text, "0");
    bool has_ranges = false;
    for (const std::string& line : legend.lines) has_ranges |= line.rfind("A(d) ", 0) == 0 && line.find("   d ") != std::string::npos;
    EXPECT_TRUE(has_ranges) << "the pane's min/max of A(d) and d are printed";
    // The brightest pixel is the top of the map, the dimmest its own fraction of the top.
    for (std::size_t i = 0; i < att.values.size(); ++i) {
        if (att.values[i] == att.max) {
            EXPECT_EQ(pixelColour(att, i), sequentialColour(1.0));
        }
        if (att.values[i] == att.min) {
            EXPECT_EQ(pixelColour(att, i), sequentialColour(att.min / att.max));
        }
    }

    legend = falseColorLegend(scene, viewOf(scene, FalseColorView::Spot, 1, s));
    EXPECT_EQ(legend.title, "spot factor, light 2 (spot)");
    EXPECT_EQ(legend.ticks.back().text, "1");

    legend = falseColorLegend(scene, viewOf(scene, FalseColorView::Normal, -1, s));
    EXPECT_TRUE(legend.bar.empty());
    ASSERT_EQ(legend.swatches.size(), 6u);
    EXPECT_EQ(legend.swatches[0].text, "+x");
    EXPECT_EQ(legend.swatches[0].colour, glm::vec3(1.0f, 0.5f, 0.5f));
    ASSERT_FALSE(legend.lines.empty());
    EXPECT_NE(legend.lines.front().find("x→R y→G z→B"), std::string::npos);
}

TEST(FalseColorPictures, RgbaAndImageCarryTheMapAndThePictureHasItsLegendBelow) {
    const Scene scene = sceneWith({pointLight({1.5, 2.0, 2.5})});
    std::vector<Sample> samples = spherePoints();
    samples.push_back({{0, 0, 0}, {0, 0, 0}, false});
    const Surface s = surfaceOf(samples, kEye);
    const FalseColorField field = viewOf(scene, FalseColorView::NDotL, 0, s);
    const std::vector<std::uint8_t> rgba = falseColorRgba(field);
    const Image image = falseColorImage(field);
    ASSERT_EQ(rgba.size(), samples.size() * 4);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const glm::vec3 c = pixelColour(field, i);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(rgba[4 * i + k], static_cast<std::uint8_t>(std::lround(c[k] * 255.0f)));
        EXPECT_EQ(rgba[4 * i + 3], 255);
        EXPECT_EQ(glm::vec3(image.pixels[i]), c);
        EXPECT_EQ(image.pixels[i].a, field.states[i] == PixelState::Value ? 1.0f : 0.0f);
    }

    const Font font = Font::loadDefault();
    const FalseColorLegend legend = falseColorLegend(scene, field);
    const Image picture = falseColorPicture(field, legend, font);
    EXPECT_EQ(picture.width, field.width);
    EXPECT_GT(picture.height, field.height + 40) << "a strip for the title, the bar, its numbers and the lines";
    for (int x = 0; x < field.width; ++x) EXPECT_EQ(glm::vec3(picture.at(x, 0)), glm::vec3(image.at(x, 0)));
    for (const glm::vec4& p : picture.pixels) EXPECT_EQ(p.a, 1.0f);
}

TEST(FalseColorPictures, TheLegendStripShowsTheBarEndsOnAWidePicture) {
    // A 200-pixel-wide, 4-row picture of n·l; the bar's left end is the map's -1, its right end +1.
    const Scene scene = sceneWith({directionalLight({0, 0, -1})});
    std::vector<Sample> samples(200 * 4, Sample{{0, 0, 1}, {0, 0, 1}, true});
    Surface s = surfaceOf(samples, kEye);
    for (Image* image : {&s.relative_position, &s.normal}) {
        image->width = 200;
        image->height = 4;
    }
    const FalseColorField field = viewOf(scene, FalseColorView::NDotL, 0, s);
    const Image picture = falseColorPicture(field, falseColorLegend(scene, field), Font::loadDefault());
    // Where in the strip the map's two ends appear: both do, the -1 end left of the +1 end.
    int low_x = -1, high_x = -1;
    for (int y = field.height; y < picture.height; ++y) {
        for (int x = 0; x < picture.width; ++x) {
            const glm::vec3 c(picture.at(x, y));
            if (low_x < 0 && distance(c, nDotLColour(-1.0)) < 0.01) low_x = x;
            if (distance(c, nDotLColour(1.0)) < 0.01) high_x = std::max(high_x, x);
        }
    }
    EXPECT_GE(low_x, 0) << "the bar's -1 end";
    EXPECT_GT(high_x, low_x) << "the bar's +1 end, right of its -1 end";
    EXPECT_GT(high_x - low_x, picture.width / 2) << "the bar spans the picture's width";
}

// D and F by hand at a point of the plane z = 0 (normal +z) seen from (-3, 0, 1): v = (-3, 0, 1)/√10,
// n·v = 1/√10. Light 1 is v's mirror image, so h = n: n·h = 1 and D is its peak 1/(π α²) for both
// distributions; v·h = 1/√10. Light 2 shines straight down, l = n: h bisects n and v, so
// n·h = v·h = cos(θ/2) = √((1 + 1/√10)/2). F = F0 + (1 - F0)(1 - v·h)^5, its mean over R, G, B.
TEST(FalseColorMicrofacet, DistributionAndFresnelEqualTheirFormulasByHand) {
    Scene scene = sceneWith({directionalLight({-3.0, 0.0, -1.0}), directionalLight({0.0, 0.0, -1.0})});
    Material& m = scene.objects.front().material;
    m.roughness = 0.5;  // alpha = 0.25
    m.specular = {0.8, 0.4, 0.03};
    const double a2 = 0.25 * 0.25, mean_f0 = (0.8 + 0.4 + 0.03) / 3.0;
    const double c_mirror = 1.0, c_between = std::sqrt((1.0 + 1.0 / std::sqrt(10.0)) / 2.0);
    const double vh_mirror = 1.0 / std::sqrt(10.0), vh_between = c_between;
    const auto ggx = [&](double c) { return a2 / (std::numbers::pi * std::pow(c * c * (a2 - 1.0) + 1.0, 2.0)); };
    const auto beckmann = [&](double c) {
        return std::exp((c * c - 1.0) / (a2 * c * c)) / (std::numbers::pi * a2 * std::pow(c, 4.0));
    };
    const auto fresnel = [&](double vh) { return mean_f0 + (1.0 - mean_f0) * std::pow(1.0 - vh, 5.0); };
    const Surface s = surfaceOf({{Vec3{0.0}, Vec3{0.0, 0.0, 1.0}, true}}, Vec3{-3.0, 0.0, 1.0});
    for (LightingModel model : {LightingModel::Ggx, LightingModel::CookTorrance}) {
        scene.model = model;
        const auto d = [&](double c) { return model == LightingModel::Ggx ? ggx(c) : beckmann(c); };
        for (int light : {0, 1}) {
            const FalseColorField dv = viewOf(scene, FalseColorView::Distribution, light, s);
            const FalseColorField fv = viewOf(scene, FalseColorView::Fresnel, light, s);
            ASSERT_EQ(dv.states[0], PixelState::Value);
            ASSERT_EQ(fv.states[0], PixelState::Value);
            EXPECT_NEAR(dv.values[0], d(light == 0 ? c_mirror : c_between), 1e-6) << toString(model) << " light " << light;
            EXPECT_NEAR(fv.values[0], fresnel(light == 0 ? vh_mirror : vh_between), 1e-7) << "light " << light;
        }
        EXPECT_NEAR(viewOf(scene, FalseColorView::Distribution, 0, s).values[0], 1.0 / (std::numbers::pi * a2), 1e-6);
        EXPECT_EQ(scaleTop(viewOf(scene, FalseColorView::Fresnel, 0, s)), 1.0);
    }
}

// The polygon image names each pixel's object, whose k_s is F0: two pixels at the same point, one per
// object, get F = F0 at normal incidence (h = n = v: the light and the eye straight above).
TEST(FalseColorMicrofacet, FresnelTakesF0FromThePixelsObject) {
    Scene scene = sceneWith({directionalLight({0.0, 0.0, -1.0})});
    scene.model = LightingModel::Ggx;
    scene.objects.resize(2, scene.objects.front());
    scene.objects[0].material.specular = Vec3{0.9};
    scene.objects[1].material.specular = Vec3{0.04};
    const Surface s = surfaceOf({{Vec3{0.0}, Vec3{0.0, 0.0, 1.0}, true}, {Vec3{0.0}, Vec3{0.0, 0.0, 1.0}, true}}, kEye);
    Image polygon = s.normal;
    polygon.pixels[0].y = 1.0f;  // object id + 1
    polygon.pixels[1].y = 2.0f;
    const FalseColorField f = computeFalseColor(scene, FalseColorView::Fresnel, 0, s.relative_position, s.normal, s.eye, &polygon);
    EXPECT_NEAR(f.values[0], 0.9, 1e-12);
    EXPECT_NEAR(f.values[1], 0.04, 1e-12);
}

TEST(FalseColorMicrofacet, PhongAndBlinnPhongSayTheyHaveNoDOrF) {
    Scene scene = sceneWith({pointLight({1.5, 2.0, 2.5})});
    const Surface s = surfaceOf(spherePoints(), kEye);
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        scene.model = model;
        for (FalseColorView view : {FalseColorView::Distribution, FalseColorView::Fresnel}) {
            const FalseColorField field = viewOf(scene, view, 0, s);
            EXPECT_FALSE(field.applies);
            EXPECT_EQ(field.undefined, field.covered);
            const FalseColorLegend legend = falseColorLegend(scene, field);
            EXPECT_TRUE(legend.bar.empty()) << "no scale for a quantity the model lacks";
            ASSERT_FALSE(legend.lines.empty());
            EXPECT_NE(legend.lines[0].find("is not a microfacet model: it has no"), std::string::npos) << legend.lines[0];
        }
    }
}

}  // namespace
}  // namespace shadelab
