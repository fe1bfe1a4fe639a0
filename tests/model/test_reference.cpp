// Tests of the double-precision reference (reference.h) against the lecture's formulas.
//
// The "by hand" tests use simple geometry so every expected value can be checked on paper: the
// surface point is the origin with normal n = (0,0,1), the light arrives at 45 degrees
// (l = (1,0,1)/sqrt2, so n.l = 1/sqrt2), and the arithmetic is written out in the test.
#include "shadelab/reference.h"
#include "test_lights.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace shadelab {
namespace {

using testing::directionalLight;
using testing::pointLight;
using testing::spotLight;

constexpr double kTight = 1e-12;  // double arithmetic on O(1) values
const double kInvSqrt2 = 1.0 / std::sqrt(2.0);
const double kSqrt2 = std::sqrt(2.0);

void expectVecNear(const Vec3& actual, const Vec3& expected, double tolerance, const char* what = "") {
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(actual[c], expected[c], tolerance) << what << " channel " << c;
}

// k_a = (0.1,0.2,0.3), k_d = (0.8,0.6,0.4), k_s = (0.5,0.5,0.5), shininess 2; I_a = (0.5,0.5,0.5),
// so I_a k_a = (0.05, 0.1, 0.15).
Scene handScene(LightingModel model, const Light& light) {
    Scene s;
    s.model = model;
    s.objects[0].material = Material{{0.1, 0.2, 0.3}, {0.8, 0.6, 0.4}, {0.5, 0.5, 0.5}, 2.0, 0.5, {}, {}};
    s.ambient_light = {0.5, 0.5, 0.5};
    s.lights = {light};
    return s;
}
const Vec3 kHandAmbient{0.05, 0.1, 0.15};
const Vec3 kKd{0.8, 0.6, 0.4};
const Vec3 kKs{0.5, 0.5, 0.5};
const Vec3 kOrigin{0.0};
const Vec3 kUp{0.0, 0.0, 1.0};


// ---------------------------------------------------------------- by hand, every light kind

// Directional light travelling along (-1,0,-1): l = (1,0,1)/sqrt2, n.l = 1/sqrt2. Eye straight
// above: v = (0,0,1).
TEST(ReferenceByHand, DirectionalPhong) {
    const Scene s = handScene(LightingModel::Phong, directionalLight({-1.0, 0.0, -1.0}));
    // r = 2(l.n)n - l = 2(1/sqrt2)(0,0,1) - (1,0,1)/sqrt2 = (-1,0,1)/sqrt2;  r.v = 1/sqrt2
    // spec = (1/sqrt2)^2 = 0.5
    const ShadeResult r = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 5.0});
    const Vec3 expected = kHandAmbient + kKd * kInvSqrt2 + kKs * 0.5;
    expectVecNear(r.color, expected, kTight);
    ASSERT_EQ(r.lights.size(), 1u);
    EXPECT_TRUE(r.lights[0].contributes);
    EXPECT_NEAR(r.lights[0].n_dot_l, kInvSqrt2, kTight);
    EXPECT_NEAR(r.lights[0].r_dot_v, kInvSqrt2, kTight);
    expectVecNear(r.lights[0].r, Vec3{-kInvSqrt2, 0.0, kInvSqrt2}, kTight, "r");
    EXPECT_NEAR(r.lights[0].specular_factor, 0.5, kTight);
    EXPECT_DOUBLE_EQ(r.lights[0].attenuation, 1.0);
    EXPECT_DOUBLE_EQ(r.lights[0].distance, 0.0);
}

TEST(ReferenceByHand, DirectionalBlinnPhong) {
    const Scene s = handScene(LightingModel::BlinnPhong, directionalLight({-1.0, 0.0, -1.0}));
    // l + v = (1/sqrt2, 0, 1 + 1/sqrt2): h bisects the 45 degrees between l and v, so n.h = cos 22.5deg
    // and spec = cos^2(22.5deg) = (1 + cos 45deg) / 2 = (1 + 1/sqrt2) / 2 = 0.853553...
    const double spec = (1.0 + kInvSqrt2) / 2.0;
    const ShadeResult r = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 5.0});
    expectVecNear(r.color, kHandAmbient + kKd * kInvSqrt2 + kKs * spec, kTight);
    EXPECT_NEAR(r.lights[0].n_dot_h, std::cos(std::numbers::pi / 8.0), kTight);
    EXPECT_NEAR(r.lights[0].specular_factor, spec, kTight);
}

// Point light at (sqrt2, 0, sqrt2): d = 2 and l = (1,0,1)/sqrt2 again.
// A(d) = a + b d + c d^2 = 1 + 0.5*2 + 0.25*4 = 1 + 1 + 1 = 3.
TEST(ReferenceByHand, PointWithAttenuationPhong) {
    const Scene s = handScene(LightingModel::Phong, pointLight({kSqrt2, 0.0, kSqrt2}, {1.0, 0.5, 0.25}));
    const ShadeResult r = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 5.0});
    // I/A (k_d n.l + k_s (r.v)^2) = (1/3)(k_d/sqrt2 + k_s*0.5)
    expectVecNear(r.color, kHandAmbient + (kKd * kInvSqrt2 + kKs * 0.5) / 3.0, kTight);
    EXPECT_NEAR(r.lights[0].distance, 2.0, kTight);
    EXPECT_NEAR(r.lights[0].attenuation, 3.0, kTight);
    expectVecNear(r.lights[0].diffuse, kKd * kInvSqrt2 / 3.0, kTight, "diffuse");
    expectVecNear(r.lights[0].specular, kKs * 0.5 / 3.0, kTight, "specular");
}

TEST(ReferenceByHand, PointWithAttenuationBlinnPhong) {
    // Coloured light I = (1, 0.5, 0.25) multiplies channel by channel.
    const Vec3 intensity{1.0, 0.5, 0.25};
    const Scene s = handScene(LightingModel::BlinnPhong, pointLight({kSqrt2, 0.0, kSqrt2}, {1.0, 0.5, 0.25}, intensity));
    const ShadeResult r = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 5.0});
    const double spec = (1.0 + kInvSqrt2) / 2.0;  // as in DirectionalBlinnPhong
    expectVecNear(r.color, kHandAmbient + intensity / 3.0 * (kKd * kInvSqrt2 + kKs * spec), kTight);
}

// Spot light at (0,0,2) pointing straight down; the point is (2,0,0), so the light-to-point vector
// (2,0,-2) is 45 degrees off the axis: cos = 1/sqrt2. Exponent 2 gives spot = (1/sqrt2)^2 = 0.5.
// d = 2 sqrt2 but A = 1 (default attenuation). l = (-1,0,1)/sqrt2, n.l = 1/sqrt2. The eye at (4,0,2)
// sits on the mirror direction v = (1,0,1)/sqrt2, so r.v = 1 and n.h = 1: spec = 1 for both models.
const Vec3 kSpotPoint{2.0, 0.0, 0.0};
const Vec3 kSpotEye{4.0, 0.0, 2.0};
const Vec3 kSpotPosition{0.0, 0.0, 2.0};
const Vec3 kSpotAxis{0.0, 0.0, -1.0};

TEST(ReferenceByHand, SpotInsideConeBothModels) {
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        const Scene s = handScene(model, spotLight(kSpotPosition, kSpotAxis, 60.0, 2.0, 0.0));
        const ShadeResult r = shadeReference(s, kSpotPoint, kUp, kSpotEye);
        // I/A * spot * (k_d n.l + k_s * 1) = 0.5 (k_d/sqrt2 + k_s)
        expectVecNear(r.color, kHandAmbient + 0.5 * (kKd * kInvSqrt2 + kKs), kTight, toString(model));
        EXPECT_NEAR(r.lights[0].spot, 0.5, kTight);
        EXPECT_NEAR(r.lights[0].specular_factor, 1.0, kTight);
        EXPECT_NEAR(r.lights[0].distance, 2.0 * kSqrt2, kTight);
    }
}

TEST(ReferenceByHand, SpotOutsideConeGivesAmbientOnly) {
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        // 45 degrees off the axis, cutoff 40: outside, the light adds nothing.
        const Scene s = handScene(model, spotLight(kSpotPosition, kSpotAxis, 40.0, 2.0, 0.0));
        const ShadeResult r = shadeReference(s, kSpotPoint, kUp, kSpotEye);
        EXPECT_EQ(r.color, kHandAmbient);
        EXPECT_FALSE(r.lights[0].contributes);
        EXPECT_EQ(r.lights[0].spot, 0.0);
    }
}

TEST(ReferenceByHand, SpotInsideTheSoftEdge) {
    // cutoff 50, soft edge 10: the ramp runs from cos 50deg (0) to cos 40deg (1). At 45 degrees:
    // t = (cos45 - cos50) / (cos40 - cos50) = (0.707107 - 0.642788) / (0.766044 - 0.642788) = 0.521831
    // ramp = t^2 (3 - 2t) = 0.532725, and the classic factor is still (cos45)^2 = 0.5.
    const double deg = std::numbers::pi / 180.0;
    const double t = (kInvSqrt2 - std::cos(50 * deg)) / (std::cos(40 * deg) - std::cos(50 * deg));
    EXPECT_NEAR(t, 0.521831, 1e-6);
    const double ramp = t * t * (3.0 - 2.0 * t);
    EXPECT_NEAR(ramp, 0.532725, 1e-6);
    const Scene s = handScene(LightingModel::BlinnPhong, spotLight(kSpotPosition, kSpotAxis, 50.0, 2.0, 10.0));
    const ShadeResult r = shadeReference(s, kSpotPoint, kUp, kSpotEye);
    EXPECT_NEAR(r.lights[0].spot, 0.5 * ramp, kTight);
    expectVecNear(r.color, kHandAmbient + 0.5 * ramp * (kKd * kInvSqrt2 + kKs), kTight);
}

TEST(ReferenceByHand, SpotAtTheEdgesOfTheRamp) {
    // The point is 45 degrees off the axis. With cutoff 55 and soft edge 10 the ramp ends exactly at
    // 45 degrees: full classic factor 0.5. With cutoff 45 + soft edge 10 the point is on the cutoff
    // itself, where the ramp is 0 (and the hard cone test is at its boundary): spot within 1e-12 of 0.
    const Scene inner = handScene(LightingModel::Phong, spotLight(kSpotPosition, kSpotAxis, 55.0, 2.0, 10.0));
    EXPECT_NEAR(shadeReference(inner, kSpotPoint, kUp, kSpotEye).lights[0].spot, 0.5, kTight);
    const Scene outer = handScene(LightingModel::Phong, spotLight(kSpotPosition, kSpotAxis, 45.0, 2.0, 10.0));
    const ShadeResult r = shadeReference(outer, kSpotPoint, kUp, kSpotEye);
    EXPECT_NEAR(r.lights[0].spot, 0.0, kTight);
    expectVecNear(r.color, kHandAmbient, kTight);
}

TEST(ReferenceByHand, SpotFactorDirectly) {
    // spotFactor takes the unit vector from the light to the point. On the axis the classic factor
    // is 1^exponent = 1; at 60 degrees with exponent 3 it is 0.5^3 = 0.125.
    const Light l = spotLight({0.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, 70.0, 3.0, 0.0);
    EXPECT_NEAR(spotFactor(l, {0.0, 0.0, -1.0}), 1.0, kTight);
    const double deg = std::numbers::pi / 180.0;
    EXPECT_NEAR(spotFactor(l, {std::sin(60 * deg), 0.0, -std::cos(60 * deg)}), 0.125, kTight);
    EXPECT_EQ(spotFactor(l, {1.0, 0.0, 0.0}), 0.0);  // 90 degrees: outside a 70 degree cone
    EXPECT_EQ(spotFactor(pointLight({0, 0, 0}), {1.0, 0.0, 0.0}), 1.0);  // not a spot light
    // Exponent 0: a flat 1 everywhere inside the cone, including the cone's widest legal angle.
    const Light flat = spotLight({0.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, 90.0, 0.0, 0.0);
    EXPECT_EQ(spotFactor(flat, {std::sin(80 * deg), 0.0, -std::cos(80 * deg)}), 1.0);
}

// The cone form (the light's part computed once, for many points) is the same function: equal bit for
// bit to the three-argument form for random directions, every convention, soft edges, the invalid
// parameters that switch a light off, and non-spot lights.
TEST(ReferenceByHand, SpotConeFormIsTheSameFunction) {
    std::mt19937_64 random(20261213);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), cutoff(0.5, 90.0), fraction(0.0, 1.0), exponent(0.0, 64.0);
    std::vector<Light> lights;
    for (int i = 0; i < 40; ++i) {
        const double c = cutoff(random);
        lights.push_back(spotLight({0.0, 0.0, 0.0}, {unit(random), unit(random), unit(random)}, c, exponent(random),
                              i % 3 == 0 ? 0.0 : fraction(random) * c));
    }
    lights.push_back(spotLight({0, 0, 0}, {0.0, 0.0, 0.0}, 30.0, 2.0, 0.0));   // no axis
    lights.push_back(spotLight({0, 0, 0}, {0.0, 0.0, -1.0}, 95.0, 2.0, 0.0));  // cutoff out of range
    lights.push_back(spotLight({0, 0, 0}, {0.0, 0.0, -1.0}, 30.0, -1.0, 0.0)); // negative exponent
    lights.push_back(spotLight({0, 0, 0}, {0.0, 0.0, -1.0}, 30.0, 2.0, 40.0)); // soft edge wider than the cone
    lights.push_back(pointLight({0, 0, 0}));
    int compared = 0, lit = 0;
    for (const Convention convention : {Convention::Lecture, Convention::OpenGL, Convention::LearnOpenGL})
        for (const Light& light : lights) {
            const SpotCone cone = spotConeOf(light, convention);
            for (int k = 0; k < 200; ++k) {
                // Half the directions near the axis, so the inside of narrow cones is reached too.
                Vec3 d{unit(random), unit(random), unit(random)};
                if (k % 2 == 0) d = light.direction + 0.3 * d;
                const double expected = spotFactor(light, glm::normalize(d), convention);
                ASSERT_EQ(spotFactor(cone, glm::normalize(d)), expected) << "light " << compared;
                lit += expected > 0.0 && expected < 1.0;
                ++compared;
            }
            EXPECT_EQ(spotFactor(cone, Vec3{0.0}), spotFactor(light, Vec3{0.0}, convention));  // no direction
        }
    EXPECT_GT(lit, 1000) << "too few points inside the cones' ramps";
}

TEST(ReferenceByHand, TwoLightsAdd) {
    // Directional (from DirectionalPhong) + point (from PointWithAttenuationPhong): the sum of both.
    Scene s = handScene(LightingModel::Phong, directionalLight({-1.0, 0.0, -1.0}));
    s.lights.push_back(pointLight({kSqrt2, 0.0, kSqrt2}, {1.0, 0.5, 0.25}));
    const ShadeResult r = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 5.0});
    const Vec3 one = kKd * kInvSqrt2 + kKs * 0.5;
    expectVecNear(r.color, kHandAmbient + one + one / 3.0, kTight);
    ASSERT_EQ(r.lights.size(), 2u);
    expectVecNear(r.diffuse, r.lights[0].diffuse + r.lights[1].diffuse, 0.0, "diffuse sum");
    expectVecNear(r.specular, r.lights[0].specular + r.lights[1].specular, 0.0, "specular sum");
    expectVecNear(r.ambient, kHandAmbient, kTight, "ambient");
}

// ---------------------------------------------------------------- properties

struct RandomConfig {
    Vec3 position, normal, eye, light_position;
};

class ReferenceProperties : public ::testing::Test {
protected:
    std::mt19937_64 rng{20251018};
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
    Vec3 unitVector() {
        std::normal_distribution<double> g;
        Vec3 v{g(rng), g(rng), g(rng)};
        return v / std::hypot(v.x, v.y, v.z);
    }
    // A point on the upper side of a random surface, lit and seen from its front.
    RandomConfig frontConfig() {
        RandomConfig c;
        c.position = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
        c.normal = unitVector();
        auto above = [&] {
            Vec3 d = unitVector();
            if (glm::dot(d, c.normal) < 0.0) d = -d;
            return c.position + uniform(0.5, 5.0) * d;
        };
        c.eye = above();
        c.light_position = above();
        return c;
    }
};

TEST_F(ReferenceProperties, BrighterWithMoreIntensity) {
    for (int i = 0; i < 500; ++i) {
        const RandomConfig c = frontConfig();
        for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
            Scene s = handScene(model, pointLight(c.light_position, {1.0, 0.2, 0.1}, Vec3{0.5}));
            const ShadeResult dim = shadeReference(s, c.position, c.normal, c.eye);
            s.lights[0].color = Vec3{0.8};
            const ShadeResult bright = shadeReference(s, c.position, c.normal, c.eye);
            for (int ch = 0; ch < 3; ++ch) {
                EXPECT_GE(bright.color[ch], dim.color[ch]);
                // Strictly brighter wherever the light reaches the point (n.l > 0 and k_d > 0).
                if (dim.lights[0].n_dot_l > 0.0) {
                    EXPECT_GT(bright.color[ch], dim.color[ch]);
                }
            }
        }
    }
}

TEST_F(ReferenceProperties, ExactlyInverseAttenuationFalloff) {
    // Everything the light adds scales by exactly 1/A(d): compare with the same light unattenuated.
    const Attenuation kinds[] = {{1.0, 0.5, 0.25}, {0.5, 0.0, 0.0}, {0.0, 0.0, 1.0}, {2.0, 0.3, 0.01}};
    for (int i = 0; i < 200; ++i) {
        const RandomConfig c = frontConfig();
        for (const Attenuation& a : kinds) {
            Scene s = handScene(LightingModel::BlinnPhong, pointLight(c.light_position));
            s.options.terms.ambient = false;
            const Vec3 unattenuated = shadeColor(s, c.position, c.normal, c.eye);
            s.lights[0].attenuation = a;
            const Vec3 attenuated = shadeColor(s, c.position, c.normal, c.eye);
            const double d = glm::length(c.light_position - c.position);
            const double A = a.constant + a.linear * d + a.quadratic * d * d;
            expectVecNear(attenuated, unattenuated / A, 1e-14 * (1.0 + glm::length(unattenuated) / A));
        }
    }
}

TEST_F(ReferenceProperties, BlinnPhongWithFourTimesShininessMatchesPhongNearTheMirror) {
    // In the plane of n, l and v the half vector's angle to n is half the angle between r and v, so
    // (n.h)^(4 alpha) = cos^(4 alpha)(theta/2) ~ exp(-alpha theta^2/2) ~ cos^alpha(theta) = (r.v)^alpha.
    // The two agree to second order in theta; the fourth-order terms differ by alpha theta^4 / 16 in
    // the exponent, i.e. at most 16 * 0.3^4 / 16 = 0.0081 relative, times a lobe value <= 1, for
    // |theta| <= 0.3 rad with alpha = 16. Tolerance: 0.005 absolute (measured maximum 0.0040).
    const double alpha = 16.0;
    const double deg = std::numbers::pi / 180.0;
    const Vec3 l{std::sin(30 * deg), 0.0, std::cos(30 * deg)};  // 30 degrees from n in the xz-plane
    double worst = 0.0;
    for (double theta = -0.3; theta <= 0.3 + 1e-9; theta += 0.01) {
        const double view_angle = 30 * deg + theta;  // r is at -30 degrees; v is theta away from it
        const Vec3 eye{-5.0 * std::sin(view_angle), 0.0, 5.0 * std::cos(view_angle)};
        Scene phong = handScene(LightingModel::Phong, directionalLight(-l));
        phong.objects[0].material.shininess = alpha;
        Scene blinn = phong;
        blinn.model = LightingModel::BlinnPhong;
        blinn.objects[0].material.shininess = 4.0 * alpha;
        const double p = shadeReference(phong, kOrigin, kUp, eye).lights[0].specular_factor;
        const double b = shadeReference(blinn, kOrigin, kUp, eye).lights[0].specular_factor;
        EXPECT_NEAR(p, std::pow(std::cos(theta), alpha), 1e-12);
        EXPECT_NEAR(b, p, 0.005) << "theta " << theta;
        worst = std::max(worst, std::abs(b - p));
    }
    EXPECT_GT(worst, 0.003);  // the approximation really is only approximate (0.0040 at theta = 0.3)
}

TEST_F(ReferenceProperties, BlinnPhongSymmetricInLightAndEye) {
    // Swapping the point light's position and the eye swaps l and v; h = (l+v)/|l+v| and both gates
    // (n.l > 0, n.v > 0) are unchanged, so the specular factor is the same.
    for (int i = 0; i < 500; ++i) {
        const RandomConfig c = frontConfig();
        Scene s = handScene(LightingModel::BlinnPhong, pointLight(c.light_position));
        s.objects[0].material.shininess = uniform(1.0, 200.0);
        const LightTerms forward = shadeReference(s, c.position, c.normal, c.eye).lights[0];
        s.lights[0].position = c.eye;
        const LightTerms swapped = shadeReference(s, c.position, c.normal, c.light_position).lights[0];
        EXPECT_NEAR(forward.specular_factor, swapped.specular_factor, 1e-12);
        EXPECT_NEAR(forward.n_dot_h, swapped.n_dot_h, 1e-14);
    }
}

TEST_F(ReferenceProperties, SpecularIsZeroWhenTheLightIsBehindTheSurface) {
    // Light below the horizon (n.l < 0) or exactly in the plane (n.l = 0): no diffuse and no specular,
    // even though n.h (Blinn) or r.v (Phong) can be positive there.
    const Vec3 below{1.0, 0.0, -0.2};
    const Vec3 grazing{1.0, 0.0, 0.0};
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        for (const Vec3& to_light : {below, grazing}) {
            Scene s = handScene(model, directionalLight(-to_light));
            s.objects[0].material.shininess = 0.5;  // a wide lobe, to make any leak visible
            const ShadeResult r = shadeReference(s, kOrigin, kUp, {-1.0, 0.0, 0.3});
            EXPECT_LE(r.lights[0].n_dot_l, 0.0);
            EXPECT_EQ(r.lights[0].specular_factor, 0.0);
            EXPECT_EQ(r.specular, Vec3{0.0});
            EXPECT_EQ(r.diffuse, Vec3{0.0});
            EXPECT_EQ(r.color, kHandAmbient);
        }
    }
    // The Blinn half vector really is above the surface in the "below" case.
    Scene s = handScene(LightingModel::BlinnPhong, directionalLight(-below));
    EXPECT_GT(shadeReference(s, kOrigin, kUp, {-1.0, 0.0, 0.3}).lights[0].n_dot_h, 0.0);
}

TEST_F(ReferenceProperties, EnergyNormalizationFactors) {
    const double pi = std::numbers::pi;
    // Phong: (alpha + 2) / (2 pi); Blinn-Phong: (beta + 8) / (8 pi).
    EXPECT_NEAR(energyNormalization(LightingModel::Phong, 0.0), 1.0 / pi, kTight);       // 2 / 2pi
    EXPECT_NEAR(energyNormalization(LightingModel::Phong, 8.0), 5.0 / pi, kTight);       // 10 / 2pi
    EXPECT_NEAR(energyNormalization(LightingModel::BlinnPhong, 8.0), 2.0 / pi, kTight);  // 16 / 8pi
    EXPECT_NEAR(energyNormalization(LightingModel::BlinnPhong, 32.0), 5.0 / pi, kTight); // 40 / 8pi
    // In the shade: the specular term with the option on is the plain one times the factor; diffuse
    // and ambient are untouched.
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        Scene s = handScene(model, directionalLight({-1.0, 0.0, -1.0}));
        s.objects[0].material.shininess = 24.0;
        const ShadeResult plain = shadeReference(s, kOrigin, kUp, {0.3, 0.0, 5.0});
        s.options.energy_normalized = true;
        const ShadeResult normalised = shadeReference(s, kOrigin, kUp, {0.3, 0.0, 5.0});
        const double factor = energyNormalization(model, 24.0);
        expectVecNear(normalised.specular, plain.specular * factor, 1e-14);
        expectVecNear(normalised.diffuse, plain.diffuse, 0.0);
        expectVecNear(normalised.ambient, plain.ambient, 0.0);
        EXPECT_GT(glm::length(plain.specular), 0.0);
    }
}

double maxApproxError(SpecularApprox approx, double s) {
    double worst = 0.0;
    for (int i = 0; i <= 100000; ++i) {
        const double x = i / 100000.0;
        worst = std::max(worst, std::abs(specularPower(approx, x, s) - std::pow(x, s)));
    }
    return worst;
}

TEST(SpecularApproximations, FormulasAtSamplePoints) {
    // Schlick: x / (s - s x + x). At s = 8, x = 0.5: 0.5 / (8 - 4 + 0.5) = 0.5 / 4.5 = 1/9.
    EXPECT_NEAR(specularPower(SpecularApprox::Schlick, 0.5, 8.0), 1.0 / 9.0, kTight);
    // Spherical Gaussian: exp2(s log2(e) (x - 1)) = exp(s (x - 1)). At s = 8, x = 0.75: exp(-2).
    EXPECT_NEAR(specularPower(SpecularApprox::SphericalGaussian, 0.75, 8.0), std::exp(-2.0), kTight);
    // Pow: 0.5^3 = 0.125.
    EXPECT_NEAR(specularPower(SpecularApprox::Pow, 0.5, 3.0), 0.125, kTight);
    // All three are exact at the peak.
    for (SpecularApprox a : {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian})
        EXPECT_NEAR(specularPower(a, 1.0, 50.0), 1.0, kTight) << toString(a);
}

TEST(SpecularApproximations, SchlickMaximumErrorIsAbout0_17To0_20) {
    // Schlick's rational form decays like 1/(s(1-x)) instead of exponentially, so its worst error
    // against x^s does not shrink with s: measured 0.173 (s=8), 0.188 (16), 0.200 (64), tending to
    // 0.204 as s grows.
    for (double s : {8.0, 16.0, 64.0, 256.0, 1024.0, 10000.0}) {
        const double e = maxApproxError(SpecularApprox::Schlick, s);
        EXPECT_GE(e, 0.17) << "s = " << s;
        EXPECT_LE(e, 0.205) << "s = " << s;
    }
}

TEST(SpecularApproximations, SphericalGaussianErrorAtMost0_035AtShininess8) {
    // exp(s(x-1)) matches x^s to second order at x = 1; measured max error 0.0353 at s = 8, falling
    // roughly as 0.28/s (0.0173 at s=16, 0.0043 at s=64).
    EXPECT_LE(maxApproxError(SpecularApprox::SphericalGaussian, 8.0), 0.0354);
    EXPECT_GE(maxApproxError(SpecularApprox::SphericalGaussian, 8.0), 0.035);
    EXPECT_LE(maxApproxError(SpecularApprox::SphericalGaussian, 64.0), 0.0045);
}

TEST(SpecularApproximations, UsedByTheShade) {
    Scene s = handScene(LightingModel::BlinnPhong, directionalLight({-1.0, 0.0, -1.0}));
    s.objects[0].material.shininess = 8.0;
    s.options.specular_approx = SpecularApprox::Schlick;
    const LightTerms t = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 5.0}).lights[0];
    EXPECT_NEAR(t.specular_factor, specularPower(SpecularApprox::Schlick, t.n_dot_h, 8.0), kTight);
    EXPECT_GT(std::abs(t.specular_factor - std::pow(t.n_dot_h, 8.0)), 1e-3);  // really a different curve
}

TEST(SpecularApproximations, BaseOutsideTheUnitInterval) {
    // A negative base is "no highlight" for pow and Schlick; the Gaussian is never exactly 0 and
    // gives exp(-s) there. A base a rounding step above 1 counts as 1.
    EXPECT_EQ(specularPower(SpecularApprox::Pow, -0.5, 3.0), 0.0);
    EXPECT_EQ(specularPower(SpecularApprox::Schlick, -0.5, 3.0), 0.0);
    EXPECT_NEAR(specularPower(SpecularApprox::SphericalGaussian, -0.5, 3.0), std::exp(-3.0), kTight);
    EXPECT_EQ(specularPower(SpecularApprox::Pow, 1.0 + 1e-15, 1e4), 1.0);
    EXPECT_EQ(specularPower(SpecularApprox::Pow, std::nan(""), 3.0), 0.0);
}

// ---------------------------------------------------------------- term toggles and bookkeeping

TEST(ReferenceTerms, TogglesZeroTheirTerm) {
    const Scene base = handScene(LightingModel::Phong, directionalLight({-1.0, 0.0, -1.0}));
    const Vec3 eye{0.0, 0.0, 5.0};
    const ShadeResult all = shadeReference(base, kOrigin, kUp, eye);
    Scene s = base;
    s.options.terms = {false, true, true};
    expectVecNear(shadeReference(s, kOrigin, kUp, eye).color, all.diffuse + all.specular, 0.0, "no ambient");
    s.options.terms = {true, false, true};
    const ShadeResult no_diffuse = shadeReference(s, kOrigin, kUp, eye);
    expectVecNear(no_diffuse.color, all.ambient + all.specular, 0.0, "no diffuse");
    EXPECT_EQ(no_diffuse.lights[0].diffuse, Vec3{0.0});
    EXPECT_NEAR(no_diffuse.lights[0].n_dot_l, kInvSqrt2, kTight);  // intermediates still filled in
    s.options.terms = {true, true, false};
    const ShadeResult no_specular = shadeReference(s, kOrigin, kUp, eye);
    expectVecNear(no_specular.color, all.ambient + all.diffuse, 0.0, "no specular");
    EXPECT_NEAR(no_specular.lights[0].specular_factor, 0.5, kTight);
    s.options.terms = {false, false, false};
    EXPECT_EQ(shadeReference(s, kOrigin, kUp, eye).color, Vec3{0.0});
}

TEST(ReferenceTerms, OneEntryPerLightDisabledOnesIncluded) {
    Scene s = handScene(LightingModel::BlinnPhong, directionalLight({-1.0, 0.0, -1.0}));
    s.lights.push_back(pointLight({0.0, 0.0, 3.0}));
    s.lights.back().enabled = false;
    s.lights.push_back(spotLight({0.0, 0.0, 3.0}, {0.0, 0.0, -1.0}, 30.0, 1.0, 5.0));
    const ShadeResult r = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 5.0});
    ASSERT_EQ(r.lights.size(), 3u);
    EXPECT_TRUE(r.lights[0].contributes);
    EXPECT_FALSE(r.lights[1].contributes);
    EXPECT_EQ(r.lights[1].diffuse, Vec3{0.0});
    EXPECT_TRUE(r.lights[2].contributes);
    EXPECT_NEAR(r.lights[2].spot, 1.0, kTight);  // on the axis, inside the soft edge's plateau
    expectVecNear(r.lights[2].l, kUp, kTight, "spot l");
    expectVecNear(r.n, kUp, 0.0, "n");
    expectVecNear(r.v, kUp, 0.0, "v");
}

TEST_F(ReferenceProperties, ShadeColorEqualsShadeReferenceBitForBit) {
    for (int i = 0; i < 300; ++i) {
        const RandomConfig c = frontConfig();
        Scene s = handScene(i % 2 ? LightingModel::Phong : LightingModel::BlinnPhong, pointLight(c.light_position));
        s.lights.push_back(directionalLight(unitVector(), {0.3, 0.4, 0.5}));
        s.lights.push_back(spotLight(c.light_position, c.position - c.light_position + 0.2 * unitVector(), 30.0, 4.0, 5.0));
        s.options.energy_normalized = i % 3 == 0;
        s.options.specular_approx = static_cast<SpecularApprox>(i % 3);
        s.objects[0].material.shininess = uniform(0.0, 300.0);
        const Vec3 n = c.normal * uniform(0.1, 10.0);  // not unit: the reference normalises
        EXPECT_EQ(shadeColor(s, c.position, n, c.eye), shadeReference(s, c.position, n, c.eye).color);
    }
}

// ---------------------------------------------------------------- degenerate inputs (docs/accuracy.md)

class ReferenceDegenerate : public ::testing::Test {
protected:
    Scene scene = [] {
        Scene s = handScene(LightingModel::BlinnPhong, directionalLight({-1.0, 0.0, -1.0}));
        s.lights.push_back(pointLight({kSqrt2, 0.0, kSqrt2}, {1.0, 0.5, 0.25}));
        return s;
    }();
    static void expectFinite(const Vec3& c) {
        for (int ch = 0; ch < 3; ++ch) EXPECT_TRUE(std::isfinite(c[ch])) << "channel " << ch;
    }
};

TEST_F(ReferenceDegenerate, ZeroOrNonFiniteNormalGivesAmbientOnly) {
    const double inf = std::numeric_limits<double>::infinity();
    for (const Vec3& n : {Vec3{0.0}, Vec3{std::nan(""), 0.0, 1.0}, Vec3{inf, 0.0, 0.0}}) {
        const ShadeResult r = shadeReference(scene, kOrigin, n, {0.0, 0.0, 5.0});
        EXPECT_EQ(r.color, kHandAmbient);
        EXPECT_EQ(r.n, Vec3{0.0});
        for (const LightTerms& t : r.lights) EXPECT_FALSE(t.contributes);
        EXPECT_EQ(shadeColor(scene, kOrigin, n, {0.0, 0.0, 5.0}), kHandAmbient);
    }
    // A tiny but non-zero normal still has a direction (no squares underflow in double).
    const ShadeResult tiny = shadeReference(scene, kOrigin, kUp * 1e-200, {0.0, 0.0, 5.0});
    expectVecNear(tiny.color, shadeReference(scene, kOrigin, kUp, {0.0, 0.0, 5.0}).color, 0.0);
}

TEST_F(ReferenceDegenerate, LightOppositeTheViewHasNoHalfVector) {
    // l = (0,0,1) (a light straight above), v = (0,0,-1) (eye straight below): l + v = 0. Whatever
    // the normal, n.v = -n.l, so one gate fails and spec = 0; the diffuse term is kept where n.l > 0.
    Scene s = handScene(LightingModel::BlinnPhong, directionalLight({0.0, 0.0, -1.0}));
    s.objects[0].material.shininess = 0.0;  // even x^0 = 1 must not leak through
    for (const Vec3& n : {kUp, -kUp, Vec3{1.0, 0.0, 1.0}, Vec3{1.0, 0.0, 0.0}}) {
        const ShadeResult r = shadeReference(s, kOrigin, n, {0.0, 0.0, -5.0});
        expectFinite(r.color);
        EXPECT_EQ(r.lights[0].h, Vec3{0.0});
        EXPECT_EQ(r.lights[0].specular_factor, 0.0);
        EXPECT_EQ(r.specular, Vec3{0.0});
    }
    const ShadeResult lit = shadeReference(s, kOrigin, kUp, {0.0, 0.0, -5.0});
    expectVecNear(lit.color, kHandAmbient + kKd, kTight);  // n.l = 1
}

TEST_F(ReferenceDegenerate, LightAtTheSurfacePointContributesNothing) {
    scene.lights[1].position = kOrigin;  // d = 0
    scene.lights[1].attenuation = {0.0, 0.0, 1.0};  // and A(0) = 0 as well
    const ShadeResult r = shadeReference(scene, kOrigin, kUp, {0.0, 0.0, 5.0});
    expectFinite(r.color);
    EXPECT_FALSE(r.lights[1].contributes);
    EXPECT_EQ(r.lights[1].l, Vec3{0.0});
    EXPECT_EQ(r.lights[1].diffuse, Vec3{0.0});
    // What is left is the ambient term plus the directional light alone.
    Scene only_directional = scene;
    only_directional.lights.pop_back();
    EXPECT_EQ(r.color, shadeColor(only_directional, kOrigin, kUp, {0.0, 0.0, 5.0}));
}

TEST_F(ReferenceDegenerate, PowZeroZeroIsOne) {
    // Shininess 0: x^0 = 1 for every base x >= 0, pow(0,0) included, so spec = 1 wherever both gates
    // pass. Phong with the eye well away from r (r.v < 0) shows the 0^0 case.
    EXPECT_EQ(specularPower(SpecularApprox::Pow, 0.0, 0.0), 1.0);
    EXPECT_EQ(specularPower(SpecularApprox::Schlick, 0.0, 0.0), 1.0);
    EXPECT_EQ(specularPower(SpecularApprox::SphericalGaussian, 0.0, 0.0), 1.0);
    Scene s = handScene(LightingModel::Phong, directionalLight({-1.0, 0.0, -1.0}));  // r = (-1,0,1)/sqrt2
    s.objects[0].material.shininess = 0.0;
    const ShadeResult r = shadeReference(s, kOrigin, kUp, {5.0, 0.0, 0.5});
    EXPECT_LT(r.lights[0].r_dot_v, 0.0);
    EXPECT_EQ(r.lights[0].specular_factor, 1.0);
    expectVecNear(r.color, kHandAmbient + kKd * kInvSqrt2 + kKs, kTight);
}

TEST_F(ReferenceDegenerate, HugeShininessStaysFiniteAndExact) {
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        Scene s = handScene(model, directionalLight({-1.0, 0.0, -1.0}));
        s.objects[0].material.shininess = 1e4;
        s.options.energy_normalized = true;
        // On the mirror direction the lobe is 1 (times the normalisation factor).
        const ShadeResult peak = shadeReference(s, kOrigin, kUp, {-5.0, 0.0, 5.0});
        expectFinite(peak.color);
        EXPECT_NEAR(peak.lights[0].specular_factor, energyNormalization(model, 1e4), 1e-8);
        // 0.01 rad off the mirror: (cos 0.01)^1e4 = exp(1e4 ln cos 0.01) ~ exp(-0.5) for Phong.
        const double a = std::numbers::pi / 4.0 + 0.01;
        const ShadeResult off = shadeReference(s, kOrigin, kUp, {-5.0 * std::sin(a), 0.0, 5.0 * std::cos(a)});
        expectFinite(off.color);
        const double base = model == LightingModel::Phong ? off.lights[0].r_dot_v : off.lights[0].n_dot_h;
        EXPECT_NEAR(off.lights[0].specular_factor, std::pow(base, 1e4) * energyNormalization(model, 1e4), 1e-9);
        if (model == LightingModel::Phong) {
            EXPECT_NEAR(std::pow(base, 1e4), std::exp(-0.5), 1e-3);
        }
    }
}

TEST_F(ReferenceDegenerate, DistancesUpToAMillion) {
    // A point light 1e6 away with A = 1 + d^2 = 1 + 1e12: the diffuse term is k_d * 1/(1 + 1e12).
    Scene s = handScene(LightingModel::BlinnPhong, pointLight({0.0, 0.0, 1e6}, {1.0, 0.0, 1.0}));
    const ShadeResult r = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 1e6});
    expectFinite(r.color);
    EXPECT_NEAR(r.lights[0].attenuation, 1.0 + 1e12, 1.0);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(r.lights[0].diffuse[ch] / (kKd[ch] / (1.0 + 1e12)), 1.0, 1e-12);
    // The same far away in every coordinate, with the eye far too: still finite and positive.
    const Vec3 far{1e6, -1e6, 1e6};
    const ShadeResult r2 = shadeReference(s, far, kUp, far + Vec3{3e5, 2e5, 1e6});
    expectFinite(r2.color);
    // An unattenuated light a million units away is as bright as a near one in the same direction.
    Scene unattenuated = handScene(LightingModel::Phong, pointLight({kSqrt2 * 1e6, 0.0, kSqrt2 * 1e6}));
    const Vec3 c = shadeColor(unattenuated, kOrigin, kUp, {0.0, 0.0, 5.0});
    expectVecNear(c, kHandAmbient + kKd * kInvSqrt2 + kKs * 0.5, 1e-9);
}

TEST_F(ReferenceDegenerate, InvalidAttenuationContributesNothing) {
    const Attenuation invalid[] = {{0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, {std::nan(""), 0.0, 0.0},
                                   {1.0, -1.0, 0.0} /* A(2) = -1 at this point's d = 2 */,
                                   {std::numeric_limits<double>::infinity(), 0.0, 0.0}};
    Scene only_directional = scene;
    only_directional.lights.pop_back();
    const Vec3 expected = shadeColor(only_directional, kOrigin, kUp, {0.0, 0.0, 5.0});
    for (const Attenuation& a : invalid) {
        scene.lights[1].attenuation = a;
        const ShadeResult r = shadeReference(scene, kOrigin, kUp, {0.0, 0.0, 5.0});
        EXPECT_FALSE(r.lights[1].contributes);
        EXPECT_EQ(r.color, expected);
        EXPECT_TRUE(std::isfinite(r.lights[1].attenuation));
    }
    // 1/A(d) overflowing (A = c d^2 with d = 1e-160 underflows to a denormal) is dropped too.
    scene.lights[1].attenuation = {0.0, 0.0, 1.0};
    scene.lights[1].position = {0.0, 0.0, 1e-160};
    const ShadeResult r = shadeReference(scene, kOrigin, kUp, {0.0, 0.0, 5.0});
    EXPECT_FALSE(r.lights[1].contributes);
    expectFinite(r.color);
}

TEST_F(ReferenceDegenerate, EyeAtThePointKeepsDiffuseOnly) {
    const ShadeResult r = shadeReference(scene, kOrigin, kUp, kOrigin);
    expectFinite(r.color);
    EXPECT_EQ(r.v, Vec3{0.0});
    EXPECT_EQ(r.specular, Vec3{0.0});
    expectVecNear(r.color, kHandAmbient + kKd * kInvSqrt2 + kKd * kInvSqrt2 / 3.0, kTight);
    EXPECT_TRUE(r.lights[0].contributes);
}

TEST_F(ReferenceDegenerate, InvalidLightParametersSwitchTheLightOff) {
    const double nan = std::nan("");
    const Light spots[] = {
        spotLight(kSpotPosition, kSpotAxis, 0.0, 2.0, 0.0),    // cutoff 0
        spotLight(kSpotPosition, kSpotAxis, 95.0, 2.0, 0.0),   // cutoff > 90
        spotLight(kSpotPosition, kSpotAxis, nan, 2.0, 0.0),    // cutoff NaN
        spotLight(kSpotPosition, kSpotAxis, 60.0, -1.0, 0.0),  // negative exponent
        spotLight(kSpotPosition, kSpotAxis, 60.0, 2.0, 61.0),  // soft edge wider than the cone
        spotLight(kSpotPosition, kSpotAxis, 60.0, 2.0, -1.0),  // negative soft edge
        spotLight(kSpotPosition, Vec3{0.0}, 60.0, 2.0, 0.0),   // no axis
    };
    for (const Light& l : spots) {
        const Scene s = handScene(LightingModel::Phong, l);
        const ShadeResult r = shadeReference(s, kSpotPoint, kUp, kSpotEye);
        EXPECT_EQ(r.color, kHandAmbient);
        EXPECT_FALSE(r.lights[0].contributes);
    }
    // A directional light without a direction, a NaN intensity, and a negative or NaN shininess.
    EXPECT_EQ(shadeColor(handScene(LightingModel::Phong, directionalLight(Vec3{0.0})), kOrigin, kUp, kSpotEye),
              kHandAmbient);
    EXPECT_EQ(shadeColor(handScene(LightingModel::Phong, directionalLight({-1, 0, -1}, Vec3{nan})), kOrigin, kUp,
                         kSpotEye),
              kHandAmbient);
    for (double shininess : {-1.0, nan, std::numeric_limits<double>::infinity()}) {
        Scene s = handScene(LightingModel::BlinnPhong, directionalLight({-1.0, 0.0, -1.0}));
        s.objects[0].material.shininess = shininess;
        s.options.energy_normalized = true;
        const ShadeResult r = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 5.0});
        EXPECT_EQ(r.specular, Vec3{0.0});
        expectVecNear(r.color, kHandAmbient + kKd * kInvSqrt2, kTight);
    }
}

// ---------------------------------------------------------------- conventions (docs/conventions.md)

constexpr Convention kConventions[] = {Convention::Lecture, Convention::OpenGL, Convention::LearnOpenGL};

Scene underConvention(Scene s, Convention convention) {
    s.options.convention = convention;
    return s;
}

// The light is 45 degrees BELOW the horizon: directional, travelling (-1,0,1), so l = (1,0,-1)/sqrt2 and
// n.l = -1/sqrt2 (the point is unlit, diffuse 0). The eye is straight above, v = (0,0,1): h bisects
// l (135 degrees from n) and v (0 degrees), so n.h = cos 67.5deg and, with shininess 2,
// spec = cos^2(67.5deg) = (1 + cos 135deg) / 2 = (1 - 1/sqrt2) / 2 = 0.146447.
TEST(ReferenceConventions, BlinnPhongHighlightOnTheUnlitSideOnlyUnderLearnOpenGL) {
    const double spec = (1.0 - kInvSqrt2) / 2.0;
    EXPECT_NEAR(spec, 0.146447, 1e-6);
    const Scene base = handScene(LightingModel::BlinnPhong, directionalLight({-1.0, 0.0, 1.0}));
    for (Convention convention : kConventions) {
        const ShadeResult r = shadeReference(underConvention(base, convention), kOrigin, kUp, {0.0, 0.0, 5.0});
        EXPECT_NEAR(r.lights[0].n_dot_l, -kInvSqrt2, kTight);
        EXPECT_NEAR(r.lights[0].n_dot_h, std::cos(3.0 * std::numbers::pi / 8.0), kTight);
        EXPECT_EQ(r.diffuse, Vec3{0.0}) << toString(convention);
        if (convention == Convention::LearnOpenGL) {
            EXPECT_NEAR(r.lights[0].specular_factor, spec, kTight);
            expectVecNear(r.color, kHandAmbient + kKs * spec, kTight, "learnopengl");
        } else {
            // Lecture and OpenGL gate specular on n.l > 0.
            EXPECT_EQ(r.lights[0].specular_factor, 0.0) << toString(convention);
            expectVecNear(r.color, kHandAmbient, kTight, toString(convention));
        }
    }
}

// Same light below the horizon, seen edge-on from -x: v = (-1,0,0). r = 2(n.l)n - l = (-1,0,-1)/sqrt2,
// r.v = 1/sqrt2, so the Phong lobe with shininess 2 is 0.5 -- under LearnOpenGL only.
TEST(ReferenceConventions, PhongHighlightOnTheUnlitSideOnlyUnderLearnOpenGL) {
    const Scene base = handScene(LightingModel::Phong, directionalLight({-1.0, 0.0, 1.0}));
    for (Convention convention : kConventions) {
        const ShadeResult r = shadeReference(underConvention(base, convention), kOrigin, kUp, {-5.0, 0.0, 0.0});
        EXPECT_NEAR(r.lights[0].r_dot_v, kInvSqrt2, kTight);
        const double expected = convention == Convention::LearnOpenGL ? 0.5 : 0.0;
        EXPECT_NEAR(r.lights[0].specular_factor, expected, kTight) << toString(convention);
        expectVecNear(r.color, kHandAmbient + kKs * expected, kTight, toString(convention));
    }
}

// A lit point (l = (1,0,1)/sqrt2, n.l = 1/sqrt2) seen edge-on from -x (n.v = 0). The lecture gates on
// n.v > 0 as well; OpenGL (f_i gates on n.l only) and LearnOpenGL do not. Phong: r = (-1,0,1)/sqrt2,
// r.v = 1/sqrt2, spec = 0.5. Blinn-Phong: h bisects l (45deg on +x) and v (90deg on -x), so it lies
// 22.5deg toward -x: n.h = cos 22.5deg, spec = cos^2 22.5deg = (1 + 1/sqrt2)/2.
TEST(ReferenceConventions, OnlyTheLectureGatesSpecularOnNDotV) {
    const Vec3 eye{-5.0, 0.0, 0.0};
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        const double spec = model == LightingModel::Phong ? 0.5 : (1.0 + kInvSqrt2) / 2.0;
        const Scene base = handScene(model, directionalLight({-1.0, 0.0, -1.0}));
        for (Convention convention : kConventions) {
            const ShadeResult r = shadeReference(underConvention(base, convention), kOrigin, kUp, eye);
            const double expected = convention == Convention::Lecture ? 0.0 : spec;
            const std::string label = std::string(toString(model)) + " " + toString(convention);
            EXPECT_NEAR(r.lights[0].specular_factor, expected, kTight) << label;
            expectVecNear(r.color, kHandAmbient + kKd * kInvSqrt2 + kKs * expected, kTight, label.c_str());
        }
    }
}

// l = -v with the light in front (n.l > 0, so n.v < 0): the conventions without an n.v gate reach the
// undefined half vector. Blinn-Phong is defined as 0 there (even at shininess 0, where x^0 = 1
// elsewhere); Phong's r.v stays defined: r = (-1,0,1)/sqrt2, v = -(1,0,1)/sqrt2, r.v = 0, 0^0 = 1.
TEST(ReferenceConventions, UndefinedHalfVectorWithoutTheNDotVGate) {
    const Vec3 eye = -5.0 * Vec3{kInvSqrt2, 0.0, kInvSqrt2};
    for (Convention convention : {Convention::OpenGL, Convention::LearnOpenGL}) {
        Scene blinn = underConvention(handScene(LightingModel::BlinnPhong, directionalLight({-1.0, 0.0, -1.0})), convention);
        blinn.objects[0].material.shininess = 0.0;
        const ShadeResult b = shadeReference(blinn, kOrigin, kUp, eye);
        EXPECT_EQ(b.lights[0].h, Vec3{0.0});
        EXPECT_EQ(b.specular, Vec3{0.0}) << toString(convention);
        expectVecNear(b.color, kHandAmbient + kKd * kInvSqrt2, kTight, toString(convention));

        Scene phong = blinn;
        phong.model = LightingModel::Phong;
        const ShadeResult p = shadeReference(phong, kOrigin, kUp, eye);
        EXPECT_NEAR(p.lights[0].r_dot_v, 0.0, kTight);
        EXPECT_EQ(p.lights[0].specular_factor, 1.0) << toString(convention);
    }
}

// LearnOpenGL's cone: outer = cutoff 60deg (cos 0.5), inner = 60 - 60 = 0deg (cos 1), so the ramp is
// (cos g - 0.5) / 0.5 = 2 cos g - 1 and the exponent (8 here) plays no part. At 45deg: sqrt2 - 1.
TEST(ReferenceConventions, LearnOpenGLSpotIsALinearInnerOuterRamp) {
    const double deg = std::numbers::pi / 180.0;
    const Light l = spotLight({0.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, 60.0, 8.0, 60.0);
    auto at = [&](double angle_deg) {
        return Vec3{std::sin(angle_deg * deg), 0.0, -std::cos(angle_deg * deg)};
    };
    EXPECT_NEAR(spotFactor(l, at(0.0), Convention::LearnOpenGL), 1.0, kTight);
    EXPECT_NEAR(spotFactor(l, at(45.0), Convention::LearnOpenGL), kSqrt2 - 1.0, kTight);
    EXPECT_NEAR(spotFactor(l, at(60.0), Convention::LearnOpenGL), 0.0, kTight);
    EXPECT_EQ(spotFactor(l, at(70.0), Convention::LearnOpenGL), 0.0);
    // The same light under the others: lecture (cos 45)^8 = 1/16 times smoothstep(t = sqrt2 - 1)
    // = t^2 (3 - 2t) = 0.372583; OpenGL ignores the soft edge: 1/16.
    const double t = kSqrt2 - 1.0;
    EXPECT_NEAR(spotFactor(l, at(45.0), Convention::Lecture), t * t * (3.0 - 2.0 * t) / 16.0, kTight);
    EXPECT_NEAR(t * t * (3.0 - 2.0 * t), 0.372583, 1e-6);
    EXPECT_NEAR(spotFactor(l, at(45.0), Convention::OpenGL), 1.0 / 16.0, kTight);
    EXPECT_NEAR(spotFactor(l, at(45.0)), spotFactor(l, at(45.0), Convention::Lecture), 0.0);  // the default

    // Inner 20deg, outer 30deg: at 25deg the ramp is (cos25 - cos30) / (cos20 - cos30)
    // = (0.9063078 - 0.8660254) / (0.9396926 - 0.8660254) = 0.0402824 / 0.0736672 = 0.546816, between
    // the two edges, linear in cos.
    const Light narrow = spotLight({0.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, 30.0, 0.0, 10.0);
    EXPECT_NEAR(spotFactor(narrow, at(25.0), Convention::LearnOpenGL), 0.546816, 1e-6);
    EXPECT_EQ(spotFactor(narrow, at(15.0), Convention::LearnOpenGL), 1.0);
    EXPECT_EQ(spotFactor(narrow, at(31.0), Convention::LearnOpenGL), 0.0);
}

TEST(ReferenceConventions, LearnOpenGLSpotWithoutSoftEdgeIsHard) {
    const double deg = std::numbers::pi / 180.0;
    auto at = [&](double angle_deg) {
        return Vec3{std::sin(angle_deg * deg), 0.0, -std::cos(angle_deg * deg)};
    };
    // soft_edge 0, and a soft edge so narrow that cos_inner - cos_outer is below kMinSpotConeWidth:
    // 1 anywhere inside (no exponent), 0 outside.
    for (double soft_edge : {0.0, 1e-7}) {
        const Light l = spotLight({0.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, 40.0, 5.0, soft_edge);
        EXPECT_LT(std::cos((40.0 - soft_edge) * deg) - std::cos(40.0 * deg), kMinSpotConeWidth);
        EXPECT_EQ(spotFactor(l, at(0.0), Convention::LearnOpenGL), 1.0) << soft_edge;
        EXPECT_EQ(spotFactor(l, at(39.9), Convention::LearnOpenGL), 1.0) << soft_edge;
        EXPECT_EQ(spotFactor(l, at(40.1), Convention::LearnOpenGL), 0.0) << soft_edge;
    }
    // Invalid parameters switch the light off under every convention.
    const Light invalid = spotLight({0.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, 40.0, 5.0, 41.0);
    for (Convention convention : kConventions) EXPECT_EQ(spotFactor(invalid, at(0.0), convention), 0.0);
}

// The spot scene of SpotInsideConeBothModels (45deg off the axis, cutoff 60, exponent 2): the classic
// factor 0.5 under the lecture and OpenGL; LearnOpenGL's hard cone (soft_edge 0) gives 1.
TEST(ReferenceConventions, SpotLightShadedUnderEachConvention) {
    const Scene base = handScene(LightingModel::BlinnPhong, spotLight(kSpotPosition, kSpotAxis, 60.0, 2.0, 0.0));
    for (Convention convention : kConventions) {
        const ShadeResult r = shadeReference(underConvention(base, convention), kSpotPoint, kUp, kSpotEye);
        const double factor = convention == Convention::LearnOpenGL ? 1.0 : 0.5;
        EXPECT_NEAR(r.lights[0].spot, factor, kTight) << toString(convention);
        expectVecNear(r.color, kHandAmbient + factor * (kKd * kInvSqrt2 + kKs), kTight, toString(convention));
    }
}

// OpenGL's per-light ambient a_cm * a_cli, attenuated and spotted. Spot at (0,0,1) pointing down,
// cutoff 60, exponent 2; the point (1,0,0) is 45deg off the axis (spot = 0.5) at d = sqrt2; with
// A = 1 + 0.5 d^2 = 2 the light reaches with 0.5 / 2 = 0.25. Its ambient 0.4 adds 0.25 * 0.4 k_a = 0.1 k_a.
// l = (-1,0,1)/sqrt2 and the eye straight above the point, v = (0,0,1): Blinn-Phong spec with
// shininess 2 = cos^2 22.5deg = (1 + 1/sqrt2)/2.
TEST(ReferenceConventions, OpenGLPerLightAmbientIsAttenuatedAndSpotted) {
    Light l = spotLight({0.0, 0.0, 1.0}, {0.0, 0.0, -1.0}, 60.0, 2.0, 0.0);
    l.attenuation = {1.0, 0.0, 0.5};
    l.ambient = {0.4, 0.4, 0.4};
    const Vec3 ka{0.1, 0.2, 0.3};
    const Vec3 point_at{1.0, 0.0, 0.0};
    const Vec3 eye{1.0, 0.0, 5.0};
    const Scene base = handScene(LightingModel::BlinnPhong, l);
    const double spec = (1.0 + kInvSqrt2) / 2.0;

    const ShadeResult gl = shadeReference(underConvention(base, Convention::OpenGL), point_at, kUp, eye);
    EXPECT_NEAR(gl.lights[0].attenuation, 2.0, kTight);
    EXPECT_NEAR(gl.lights[0].spot, 0.5, kTight);
    expectVecNear(gl.lights[0].ambient, 0.1 * ka, kTight, "per-light ambient");
    expectVecNear(gl.global_ambient, kHandAmbient, kTight, "global ambient");
    expectVecNear(gl.ambient, kHandAmbient + 0.1 * ka, kTight, "all ambient");
    expectVecNear(gl.color, kHandAmbient + 0.25 * (0.4 * ka + kKd * kInvSqrt2 + kKs * spec), kTight, "opengl");

    // The lecture and LearnOpenGL have no per-light ambient; the rest is the same here (LearnOpenGL's
    // hard cone gives spot 1 instead of 0.5).
    const ShadeResult lecture = shadeReference(base, point_at, kUp, eye);
    EXPECT_EQ(lecture.lights[0].ambient, Vec3{0.0});
    expectVecNear(lecture.color, kHandAmbient + 0.25 * (kKd * kInvSqrt2 + kKs * spec), kTight, "lecture");
    const ShadeResult learn = shadeReference(underConvention(base, Convention::LearnOpenGL), point_at, kUp, eye);
    EXPECT_EQ(learn.lights[0].ambient, Vec3{0.0});
    expectVecNear(learn.color, kHandAmbient + 0.5 * (kKd * kInvSqrt2 + kKs * spec), kTight, "learnopengl");

    // Outside the cone (71.6deg off the axis at (3,0,0)) the per-light ambient is spotted away too.
    const ShadeResult outside = shadeReference(underConvention(base, Convention::OpenGL), {3.0, 0.0, 0.0}, kUp, eye);
    EXPECT_EQ(outside.lights[0].ambient, Vec3{0.0});
    EXPECT_EQ(outside.color, kHandAmbient);
}

TEST(ReferenceConventions, OpenGLPerLightAmbientNeedsNoNormalAndFollowsTheAmbientToggle) {
    // A directional light is not attenuated: its ambient 0.2 adds 0.2 k_a.
    Light d = directionalLight({-1.0, 0.0, -1.0});
    d.ambient = {0.2, 0.2, 0.2};
    Scene s = underConvention(handScene(LightingModel::Phong, d), Convention::OpenGL);
    const Vec3 ka{0.1, 0.2, 0.3};
    const ShadeResult r = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 5.0});
    expectVecNear(r.lights[0].ambient, 0.2 * ka, kTight, "directional");
    expectVecNear(r.color, kHandAmbient + 0.2 * ka + kKd * kInvSqrt2 + kKs * 0.5, kTight, "directional");

    // A zero normal: no diffuse or specular, but ambient light needs no direction.
    const ShadeResult no_normal = shadeReference(s, kOrigin, Vec3{0.0}, {0.0, 0.0, 5.0});
    EXPECT_FALSE(no_normal.lights[0].contributes);
    expectVecNear(no_normal.color, kHandAmbient + 0.2 * ka, kTight, "no normal");

    // The ambient toggle switches the per-light terms off with the global one.
    s.options.terms.ambient = false;
    const ShadeResult toggled = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 5.0});
    EXPECT_EQ(toggled.ambient, Vec3{0.0});
    EXPECT_EQ(toggled.lights[0].ambient, Vec3{0.0});
    expectVecNear(toggled.color, kKd * kInvSqrt2 + kKs * 0.5, kTight, "ambient off");

    // A disabled light adds no ambient either.
    s.options.terms.ambient = true;
    s.lights[0].enabled = false;
    EXPECT_EQ(shadeColor(s, kOrigin, kUp, {0.0, 0.0, 5.0}), kHandAmbient);
}

// Local viewer off: v is normalize(camera.eye - camera.target) = (0,0,1) at every point, whatever eye
// is passed. At (3,0,0) with l = (1,0,1)/sqrt2 that is the hand case of DirectionalPhong and
// DirectionalBlinnPhong: Phong spec 0.5, Blinn-Phong spec (1 + 1/sqrt2)/2. With the local viewer the
// eye (0,0,10) is seen along v = (-3,0,10)/sqrt109 from (3,0,0) instead.
TEST(ReferenceConventions, OpenGLWithoutLocalViewerUsesTheConstantViewDirection) {
    const Vec3 far_point{3.0, 0.0, 0.0};
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        const double spec = model == LightingModel::Phong ? 0.5 : (1.0 + kInvSqrt2) / 2.0;
        Scene s = underConvention(handScene(model, directionalLight({-1.0, 0.0, -1.0})), Convention::OpenGL);
        s.camera.eye = {0.0, 0.0, 10.0};
        s.camera.target = {0.0, 0.0, 0.0};
        s.options.local_viewer = false;
        for (const Vec3& eye : {s.camera.eye, Vec3{100.0, -50.0, 3.0}}) {
            const ShadeResult r = shadeReference(s, far_point, kUp, eye);
            expectVecNear(r.v, kUp, kTight, "v");
            EXPECT_NEAR(r.lights[0].specular_factor, spec, kTight) << toString(model);
            expectVecNear(r.color, kHandAmbient + kKd * kInvSqrt2 + kKs * spec, kTight, toString(model));
        }
        expectVecNear(viewVector(s, far_point, s.camera.eye), kUp, kTight, "viewVector");

        // With the local viewer on, v points at the eye from the point.
        s.options.local_viewer = true;
        const ShadeResult local = shadeReference(s, far_point, kUp, s.camera.eye);
        const Vec3 expected_v = Vec3{-3.0, 0.0, 10.0} / std::sqrt(109.0);
        expectVecNear(local.v, expected_v, kTight, "local v");
        const Vec3 r_vec{-kInvSqrt2, 0.0, kInvSqrt2};
        EXPECT_NEAR(local.lights[0].r_dot_v, glm::dot(r_vec, expected_v), kTight);

        // The other conventions ignore local_viewer: the lecture still sees the eye from the point.
        Scene lecture = s;
        lecture.options.convention = Convention::Lecture;
        lecture.options.local_viewer = false;
        expectVecNear(shadeReference(lecture, far_point, kUp, s.camera.eye).v, expected_v, kTight, "lecture v");
        lecture.options.convention = Convention::LearnOpenGL;
        expectVecNear(shadeReference(lecture, far_point, kUp, s.camera.eye).v, expected_v, kTight, "learnopengl v");
    }
}

TEST(ReferenceConventions, OpenGLNonLocalViewerWithEyeAtTheTargetHasNoSpecular) {
    Scene s = underConvention(handScene(LightingModel::BlinnPhong, directionalLight({-1.0, 0.0, -1.0})), Convention::OpenGL);
    s.options.local_viewer = false;
    s.camera.target = s.camera.eye;  // an invalid camera (presets refuse it): v has no direction
    const ShadeResult r = shadeReference(s, kOrigin, kUp, {0.0, 0.0, 5.0});
    EXPECT_EQ(r.v, Vec3{0.0});
    EXPECT_EQ(r.specular, Vec3{0.0});
    expectVecNear(r.color, kHandAmbient + kKd * kInvSqrt2, kTight);
}

TEST(ReferenceConventions, TheDefaultIsTheLecture) {
    const Options defaults;
    EXPECT_EQ(defaults.convention, Convention::Lecture);
    EXPECT_TRUE(defaults.local_viewer);
    EXPECT_EQ(Light{}.ambient, Vec3{0.0});
    // A per-light ambient value changes nothing under the lecture.
    Light d = directionalLight({-1.0, 0.0, -1.0});
    const Scene plain = handScene(LightingModel::Phong, d);
    d.ambient = {5.0, 5.0, 5.0};
    const Scene with_ambient = handScene(LightingModel::Phong, d);
    EXPECT_EQ(shadeColor(with_ambient, kOrigin, kUp, {0.0, 0.0, 5.0}), shadeColor(plain, kOrigin, kUp, {0.0, 0.0, 5.0}));
}

TEST_F(ReferenceProperties, ShadeColorEqualsShadeReferenceBitForBitUnderEveryConvention) {
    for (int i = 0; i < 300; ++i) {
        const RandomConfig c = frontConfig();
        Scene s = handScene(i % 2 ? LightingModel::Phong : LightingModel::BlinnPhong, pointLight(c.light_position));
        s.lights.push_back(directionalLight(unitVector(), {0.3, 0.4, 0.5}));
        s.lights.push_back(spotLight(c.light_position, c.position - c.light_position + 0.2 * unitVector(), 30.0, 4.0, 5.0));
        for (Light& l : s.lights) l.ambient = {uniform(0.0, 1.0), uniform(0.0, 1.0), uniform(0.0, 1.0)};
        s.options.convention = kConventions[i % 3];
        s.options.local_viewer = (i / 3) % 2 == 0;
        s.camera.eye = c.eye;
        s.options.energy_normalized = i % 5 == 0;
        s.objects[0].material.shininess = uniform(0.0, 300.0);
        // Unit normals from either side: the conventions without gates light the back too.
        const Vec3 n = (i % 7 == 0 ? -c.normal : c.normal) * uniform(0.1, 10.0);
        const ShadeResult r = shadeReference(s, c.position, n, c.eye);
        EXPECT_EQ(shadeColor(s, c.position, n, c.eye), r.color);
        Vec3 ambient = r.global_ambient;
        for (const LightTerms& t : r.lights) ambient += t.ambient;
        EXPECT_EQ(r.ambient, ambient);
    }
}

}  // namespace
}  // namespace shadelab
