// Tests of the vector probe (probe.h): its numbers against shadeReference and against values worked
// out by hand, its explanations of zeros, and the formula text it prints.
//
// The hand geometry: the point is the origin with n = (0,0,1); a point light sits at distance 3 in
// the direction (1,0,1)/sqrt2, so n.l = 1/sqrt2; the eye is straight above at (0,0,5), so v = (0,0,1)
// and r = (-1,0,1)/sqrt2 gives r.v = 1/sqrt2. With attenuation (1, 0.09, 0.032):
// A(3) = 1 + 0.09*3 + 0.032*9 = 1 + 0.27 + 0.288 = 1.558.
#include "shadelab/probe.h"

#include "shadelab/reference.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace shadelab {
namespace {

constexpr double kTight = 1e-12;
const double kInvSqrt2 = 1.0 / std::sqrt(2.0);
const Vec3 kOrigin{0.0};
const Vec3 kUp{0.0, 0.0, 1.0};

void expectVecNear(const Vec3& actual, const Vec3& expected, double tolerance, const std::string& what = "") {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << what << " channel " << c;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Scene handScene(LightingModel model) {
    Scene s;
    s.model = model;
    s.shading = ShadingModel::Phong;
    s.objects[0].material = Material{{0.1, 0.2, 0.3}, {0.8, 0.6, 0.4}, {0.5, 0.5, 0.5}, 2.0, 0.5, {}, {}};
    s.ambient_light = {0.5, 0.5, 0.5};
    Light light;
    light.type = LightType::Point;
    light.position = Vec3{1.0, 0.0, 1.0} * (3.0 * kInvSqrt2);
    light.attenuation = {1.0, 0.09, 0.032};
    s.lights = {light};
    s.camera.eye = {0.0, 0.0, 5.0};
    return s;
}

TEST(Probe, HandValuesPhong) {
    const Scene s = handScene(LightingModel::Phong);
    const ProbeReport p = probeAt(s, kOrigin, kUp, Vec3{0.0});
    ASSERT_EQ(p.lights.size(), 1u);
    const ProbeLight& light = p.lights[0];
    EXPECT_TRUE(light.contributes);
    EXPECT_NEAR(light.n_dot_l, kInvSqrt2, kTight);
    EXPECT_NEAR(light.r_dot_v, kInvSqrt2, kTight);
    EXPECT_NEAR(light.n_dot_h, std::cos(std::numbers::pi / 8.0), kTight);  // h halfway between 45 deg and 0
    EXPECT_NEAR(light.distance, 3.0, kTight);
    EXPECT_NEAR(light.attenuation, 1.558, kTight);
    EXPECT_DOUBLE_EQ(light.spot, 1.0);
    EXPECT_NEAR(light.specular_base, kInvSqrt2, kTight);       // Phong's base is r.v
    EXPECT_NEAR(light.specular_factor, 0.5, kTight);           // (1/sqrt2)^2
    expectVecNear(light.arriving, Vec3{1.0 / 1.558}, kTight, "I/A");
    expectVecNear(light.diffuse, Vec3{0.8, 0.6, 0.4} * kInvSqrt2 / 1.558, kTight, "diffuse");
    expectVecNear(light.specular, Vec3{0.5} * 0.5 / 1.558, kTight, "specular");
    expectVecNear(light.sum, light.diffuse + light.specular, kTight, "sum");
    expectVecNear(p.ambient, Vec3{0.05, 0.1, 0.15}, kTight, "ambient");
    expectVecNear(p.reference, p.ambient + light.diffuse + light.specular, kTight, "reference");
    // The vectors for drawing.
    expectVecNear(p.n, kUp, kTight, "n");
    expectVecNear(p.v, kUp, kTight, "v");
    expectVecNear(light.l, Vec3{kInvSqrt2, 0.0, kInvSqrt2}, kTight, "l");
    expectVecNear(light.r, Vec3{-kInvSqrt2, 0.0, kInvSqrt2}, kTight, "r");
    expectVecNear(light.h, glm::normalize(light.l + p.v), kTight, "h");
    EXPECT_TRUE(light.note.empty()) << light.note;
}

TEST(Probe, HandValuesBlinnPhongUseTheHalfVector) {
    const Scene s = handScene(LightingModel::BlinnPhong);
    const ProbeReport p = probeAt(s, kOrigin, kUp, Vec3{0.0});
    const double n_dot_h = std::cos(std::numbers::pi / 8.0);
    EXPECT_NEAR(p.lights[0].specular_base, n_dot_h, kTight);
    EXPECT_NEAR(p.lights[0].specular_factor, n_dot_h * n_dot_h, kTight);  // beta = 2
}

// Random points, normals, eyes and lights: every number the probe reports is the reference's own.
TEST(Probe, EveryNumberIsTheReferences) {
    std::mt19937 rng(20251018);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    auto randomVec = [&] { return Vec3{u(rng), u(rng), u(rng)}; };
    for (int trial = 0; trial < 200; ++trial) {
        Scene s = defaultScene();
        s.model = trial % 2 ? LightingModel::Phong : LightingModel::BlinnPhong;
        s.options.energy_normalized = trial % 3 == 0;
        Light spot;
        spot.type = LightType::Spot;
        spot.position = randomVec() * 2.0;
        spot.direction = -spot.position;
        spot.cutoff_deg = 40.0;
        spot.exponent = 4.0;
        spot.soft_edge_deg = 5.0;
        spot.attenuation = {1.0, 0.1, 0.05};
        s.lights.push_back(spot);
        s.camera.eye = randomVec() * 3.0;
        const Vec3 position = randomVec() * 0.5;
        const Vec3 normal = randomVec();
        const ShadeResult r = shadeReference(s, position, normal, s.camera.eye);
        const ProbeReport p = probeAt(s, position, normal, Vec3{0.25});
        EXPECT_EQ(p.reference, r.color);
        EXPECT_EQ(p.ambient, r.ambient);
        EXPECT_EQ(p.diffuse, r.diffuse);
        EXPECT_EQ(p.specular, r.specular);
        EXPECT_EQ(p.n, r.n);
        EXPECT_EQ(p.v, r.v);
        ASSERT_EQ(p.lights.size(), r.lights.size());
        for (std::size_t i = 0; i < p.lights.size(); ++i) {
            const ProbeLight& a = p.lights[i];
            const LightTerms& b = r.lights[i];
            EXPECT_EQ(a.contributes, b.contributes);
            EXPECT_EQ(a.n_dot_l, b.n_dot_l);
            EXPECT_EQ(a.r_dot_v, b.r_dot_v);
            EXPECT_EQ(a.n_dot_h, b.n_dot_h);
            EXPECT_EQ(a.attenuation, b.attenuation);
            EXPECT_EQ(a.spot, b.spot);
            EXPECT_EQ(a.specular_factor, b.specular_factor);
            EXPECT_EQ(a.diffuse, b.diffuse);
            EXPECT_EQ(a.specular, b.specular);
            EXPECT_EQ(a.l, b.l);
            EXPECT_EQ(a.r, b.r);
            EXPECT_EQ(a.h, b.h);
        }
    }
}

TEST(Probe, GpuDifferenceIsPerChannelAbsolute) {
    const Scene s = handScene(LightingModel::Phong);
    const Vec3 reference = probeAt(s, kOrigin, kUp, Vec3{0.0}).reference;
    const Vec3 gpu = reference + Vec3{1e-3, -2e-3, 0.0};
    const ProbeReport p = probeAt(s, kOrigin, kUp, gpu);
    EXPECT_EQ(p.gpu, gpu);
    expectVecNear(p.difference, Vec3{1e-3, 2e-3, 0.0}, 1e-15, "difference");
    EXPECT_NEAR(p.max_difference, 2e-3, 1e-15);
}

// Spot light at (0,0,2) pointing down at the point (2,0,0): 45 degrees off the axis, cos = 1/sqrt2;
// exponent 2 gives (1/sqrt2)^2 = 0.5 inside a 60-degree cone.
TEST(Probe, SpotFactorAndItsCone) {
    Scene s = handScene(LightingModel::Phong);
    Light& light = s.lights[0];
    light.type = LightType::Spot;
    light.position = {0.0, 0.0, 2.0};
    light.direction = {0.0, 0.0, -1.0};
    light.attenuation = {};
    light.cutoff_deg = 60.0;
    light.exponent = 2.0;
    s.camera.eye = {4.0, 0.0, 2.0};
    const ProbeReport inside = probeAt(s, {2.0, 0.0, 0.0}, kUp, Vec3{0.0});
    EXPECT_NEAR(inside.lights[0].spot, 0.5, kTight);
    EXPECT_NEAR(inside.lights[0].spot_cos_angle, kInvSqrt2, kTight);
    EXPECT_NEAR(inside.lights[0].spot_cos_cutoff, 0.5, kTight);
    EXPECT_TRUE(contains(formatProbe(inside), "(cos γ)^e = 0.707^2 = 0.500")) << formatProbe(inside);

    light.cutoff_deg = 30.0;  // now 45 degrees is outside
    const ProbeReport outside = probeAt(s, {2.0, 0.0, 0.0}, kUp, Vec3{0.0});
    EXPECT_FALSE(outside.lights[0].contributes);
    EXPECT_EQ(outside.lights[0].spot, 0.0);
    EXPECT_LT(outside.lights[0].spot_cos_angle, outside.lights[0].spot_cos_cutoff);
    EXPECT_TRUE(contains(outside.lights[0].note, "outside the spot cone")) << outside.lights[0].note;
    EXPECT_EQ(outside.reference, outside.ambient);
}

TEST(Probe, ExplainsEveryZero) {
    Scene s = handScene(LightingModel::Phong);
    Light off = s.lights[0];
    off.enabled = false;
    Light below = s.lights[0];
    below.position = {0.0, 0.0, -2.0};  // under the surface: n.l = -1
    s.lights = {off, below};
    ProbeReport p = probeAt(s, kOrigin, kUp, Vec3{0.0});
    EXPECT_EQ(p.lights[0].note, "disabled");
    EXPECT_TRUE(contains(p.lights[1].note, "faces away")) << p.lights[1].note;
    EXPECT_EQ(p.lights[1].specular, Vec3{0.0});

    // The eye below the surface: the light still lights it (diffuse) but there is no highlight.
    s = handScene(LightingModel::Phong);
    s.camera.eye = {0.0, 0.0, -5.0};
    p = probeAt(s, kOrigin, kUp, Vec3{0.0});
    EXPECT_TRUE(contains(p.lights[0].note, "n·v ≤ 0")) << p.lights[0].note;
    EXPECT_GT(p.lights[0].diffuse.x, 0.0);
    EXPECT_EQ(p.lights[0].specular, Vec3{0.0});

    // A zero normal: ambient only, said once for the point and once per light.
    s = handScene(LightingModel::Phong);
    p = probeAt(s, kOrigin, Vec3{0.0}, Vec3{0.0});
    EXPECT_TRUE(contains(p.note, "ambient term only")) << p.note;
    EXPECT_TRUE(contains(p.lights[0].note, "ambient only")) << p.lights[0].note;
    EXPECT_EQ(p.reference, p.ambient);

    // A point light on the point.
    s = handScene(LightingModel::Phong);
    s.lights[0].position = kOrigin;
    p = probeAt(s, kOrigin, kUp, Vec3{0.0});
    EXPECT_TRUE(contains(p.lights[0].note, "d = 0")) << p.lights[0].note;
}

TEST(Probe, FormulaTextHoldsTheNumbers) {
    const Scene s = handScene(LightingModel::Phong);
    const ProbeReport p = probeAt(s, kOrigin, kUp, Vec3{0.0});
    const std::string text = formatProbe(p);
    EXPECT_TRUE(contains(text, "n·l = 0.707  r·v = 0.707  n·h = 0.924")) << text;
    EXPECT_TRUE(contains(text, "A(d) = 1 + 0.09·3.000 + 0.032·9.000 = 1.558")) << text;
    EXPECT_TRUE(contains(text, "spec = (r·v)^α = 0.707^2.000 = 0.500")) << text;
    EXPECT_TRUE(contains(text, "ambient = I_a∘k_a = (0.500, 0.500, 0.500)∘(0.100, 0.200, 0.300) = (0.050, 0.100, 0.150)"))
        << text;
    // The sum line ends with the reference colour, the GPU line with the largest difference.
    const Vec3& c = p.reference;
    EXPECT_TRUE(contains(text, "= (" + formatProbeNumber(c.x) + ", " + formatProbeNumber(c.y) + ", " +
                                   formatProbeNumber(c.z) + ")\n"))
        << text;
    EXPECT_TRUE(contains(text, "max " + formatProbeNumber(p.max_difference))) << text;
}

// Under the classic OpenGL convention each light adds k_a∘a_i/A·spot: the probe reports it per light,
// splits the ambient total into I_a∘k_a and the per-light part, and the formula text shows both.
TEST(Probe, OpenGlPerLightAmbientIsReportedPerLightAndInTheTotal) {
    Scene s = handScene(LightingModel::BlinnPhong);
    s.options.convention = Convention::OpenGL;
    s.lights[0].ambient = {0.4, 0.2, 0.0};
    const ProbeReport p = probeAt(s, kOrigin, kUp, Vec3{0.0});
    ASSERT_EQ(p.lights.size(), 1u);
    const ProbeLight& light = p.lights[0];
    // By hand: k_a = (0.1, 0.2, 0.3), a_1 = (0.4, 0.2, 0), A(3) = 1 + 0.27 + 0.288 = 1.558, no spot.
    expectVecNear(light.ambient, Vec3{0.04, 0.04, 0.0} / 1.558, kTight, "per-light ambient");
    expectVecNear(p.global_ambient, Vec3{0.05, 0.1, 0.15}, kTight, "I_a k_a");
    expectVecNear(p.ambient, p.global_ambient + light.ambient, kTight, "ambient total");
    expectVecNear(p.reference, p.ambient + light.diffuse + light.specular, kTight, "reference");
    EXPECT_EQ(p.convention, Convention::OpenGL);
    const std::string text = formatProbe(p);
    EXPECT_TRUE(contains(text, "convention: classic OpenGL")) << text;
    EXPECT_TRUE(contains(text, "ambient = I_a∘k_a + Σ k_a∘a_i/A·spot = ")) << text;
    EXPECT_TRUE(contains(text, "  ambient  = k_a∘a_i/A·spot = (0.100, 0.200, 0.300)∘(0.400, 0.200, 0.000) / 1.558 · 1.000 = "
                               "(0.026, 0.026, 0.000)")) << text;
    // Lecture: no per-light ambient even when the light has one; the total is I_a k_a alone.
    s.options.convention = Convention::Lecture;
    const ProbeReport lecture = probeAt(s, kOrigin, kUp, Vec3{0.0});
    EXPECT_EQ(lecture.lights[0].ambient, Vec3{0.0});
    EXPECT_EQ(lecture.ambient, lecture.global_ambient);
    EXPECT_FALSE(contains(formatProbe(lecture), "a_i")) << formatProbe(lecture);
}

// Lights are numbered from 1 in the text, as in the lights panel and the viewport's labels.
TEST(Probe, FormulaTextNumbersLightsFromOne) {
    Scene s = handScene(LightingModel::Phong);
    s.lights.push_back(s.lights[0]);
    const std::string text = formatProbe(probeAt(s, kOrigin, kUp, Vec3{0.0}));
    EXPECT_TRUE(contains(text, "\nlight 1 (point)")) << text;
    EXPECT_TRUE(contains(text, "\nlight 2 (point)")) << text;
    EXPECT_FALSE(contains(text, "light 0")) << text;
}

TEST(Probe, FormulaTextNamesTheModelOptionsAndToggles) {
    Scene s = handScene(LightingModel::BlinnPhong);
    s.options.energy_normalized = true;
    s.options.terms.diffuse = false;
    s.shading = ShadingModel::Gouraud;
    const std::string text = formatProbe(probeAt(s, kOrigin, kUp, Vec3{0.0}));
    EXPECT_TRUE(contains(text, "Blinn-Phong: k_s (n·h)^β")) << text;
    EXPECT_TRUE(contains(text, "(β+8)/8π [" + formatProbeNumber(energyNormalization(LightingModel::BlinnPhong, 2.0)) + "]"))
        << text;
    EXPECT_TRUE(contains(text, "diffuse  = off")) << text;
    EXPECT_TRUE(contains(text, "gouraud shading: the GPU lit the vertices")) << text;
}

TEST(Probe, NumberFormat) {
    EXPECT_EQ(formatProbeNumber(kInvSqrt2), "0.707");
    EXPECT_EQ(formatProbeNumber(0.0), "0.000");
    EXPECT_EQ(formatProbeNumber(-1.5), "-1.500");
    EXPECT_EQ(formatProbeNumber(2.4e-5), "2.40e-05");
    EXPECT_EQ(formatProbeNumber(std::nan("")), "nan");
    EXPECT_EQ(formatProbeNumber(-INFINITY), "-inf");
}

}  // namespace
}  // namespace shadelab
