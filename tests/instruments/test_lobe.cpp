// Tests of the plot functions (lobe.h): lobes by hand and against the reference in the plane of
// incidence, the polar reflectance, the α ↔ β conversion and fit, and the attenuation range table.
#include "shadelab/lobe.h"

#include "shadelab/preset.h"
#include "shadelab/reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace shadelab {
namespace {

constexpr double kTight = 1e-12;
double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

template <typename F>
std::string thrownMessage(F&& f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(nothing thrown)";
}

// ---------------------------------------------------------------- lobes

TEST(Lobe, PhongByHand) {
    EXPECT_NEAR(phongLobe(0.0, 32.0), 1.0, kTight);
    EXPECT_NEAR(phongLobe(60.0, 2.0), 0.25, kTight);         // cos 60 = 0.5, squared
    EXPECT_NEAR(phongLobe(45.0, 4.0), 0.25, kTight);         // (1/sqrt2)^4
    EXPECT_EQ(phongLobe(120.0, 2.0), 0.0);                   // r.v < 0: no highlight
}

TEST(Lobe, BlinnUsesHalfTheAngle) {
    EXPECT_NEAR(blinnLobe(0.0, 32.0), 1.0, kTight);
    EXPECT_NEAR(blinnLobe(120.0, 2.0), 0.25, kTight);  // theta_h = 60
    EXPECT_NEAR(blinnLobe(90.0, 4.0), 0.25, kTight);   // theta_h = 45: (1/sqrt2)^4
    // With the same exponent the Blinn-Phong lobe is wider than Phong's.
    for (double angle : {5.0, 20.0, 45.0, 80.0}) EXPECT_GT(blinnLobe(angle, 16.0), phongLobe(angle, 16.0)) << angle;
}

TEST(Lobe, FourTimesTheExponentMatchesNearTheMirror) {
    for (double alpha : {8.0, 32.0, 128.0}) {
        // 1 - alpha theta^2/2 against 1 - 4 alpha theta^2/8: equal to second order, so the
        // relative difference shrinks with the angle.
        const double angle = 10.0 / std::sqrt(alpha);
        const double phong = phongLobe(angle, alpha);
        const double blinn = blinnLobe(angle, blinnExponentFromPhong(alpha));
        EXPECT_NEAR(blinn / phong, 1.0, 0.01) << "alpha " << alpha;
    }
}

TEST(Lobe, HonoursTheScenesApproximationAndNormalisation) {
    Options options;
    options.energy_normalized = true;
    EXPECT_NEAR(phongLobe(0.0, 30.0, options), 32.0 / (2.0 * std::numbers::pi), kTight);
    EXPECT_NEAR(blinnLobe(0.0, 24.0, options), 32.0 / (8.0 * std::numbers::pi), kTight);
    options = {};
    options.specular_approx = SpecularApprox::Schlick;
    const double x = std::cos(radians(30.0));
    EXPECT_NEAR(phongLobe(30.0, 16.0, options), specularPower(SpecularApprox::Schlick, x, 16.0), kTight);
}

// The reference, lighting a point in the plane of incidence with the view turned theta away from
// the mirror direction, gives exactly the plotted lobes.
TEST(Lobe, AgreesWithTheReferenceInThePlaneOfIncidence) {
    const double incident = 30.0;
    const Vec3 normal{0.0, 0.0, 1.0};
    const Vec3 to_light{-std::sin(radians(incident)), 0.0, std::cos(radians(incident))};
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        Scene s;
        s.model = model;
        s.objects[0].material.shininess = 20.0;
        Light light;
        light.type = LightType::Directional;
        light.direction = -to_light;
        s.lights = {light};
        for (double theta : {0.0, 10.0, 25.0, 50.0}) {
            // The mirror direction is at +incident; turn back towards the normal by theta.
            const double outgoing = radians(incident - theta);
            const Vec3 eye{std::sin(outgoing), 0.0, std::cos(outgoing)};
            const double factor = shadeReference(s, Vec3{0.0}, normal, eye).lights[0].specular_factor;
            const double expected = model == LightingModel::Phong ? phongLobe(theta, 20.0) : blinnLobe(theta, 20.0);
            EXPECT_NEAR(factor, expected, 1e-12) << toString(model) << " theta " << theta;
        }
    }
}

TEST(Lobe, SamplesCoverTheRangeAndFall) {
    const auto samples = sampleLobes(16.0, 64.0, 91, 90.0);
    ASSERT_EQ(samples.size(), 91u);
    EXPECT_EQ(samples.front().angle_deg, 0.0);
    EXPECT_EQ(samples.back().angle_deg, 90.0);
    EXPECT_NEAR(samples[30].angle_deg, 30.0, kTight);
    for (std::size_t i = 1; i < samples.size(); ++i) {
        EXPECT_LE(samples[i].phong, samples[i - 1].phong);
        EXPECT_LE(samples[i].blinn, samples[i - 1].blinn);
        EXPECT_EQ(samples[i].phong, phongLobe(samples[i].angle_deg, 16.0));
        EXPECT_EQ(samples[i].blinn, blinnLobe(samples[i].angle_deg, 64.0));
    }
}

TEST(Lobe, BadArgumentsAreNamed) {
    EXPECT_EQ(thrownMessage([] { sampleLobes(16.0, 64.0, 1); }), "count: the number of samples must be in [2, 100000], got 1");
    EXPECT_EQ(thrownMessage([] { phongLobe(10.0, -1.0); }), "alpha: must be ≥ 0, got -1");
    EXPECT_EQ(thrownMessage([] { blinnLobe(10.0, NAN); }), "beta: must be finite, got nan");
    EXPECT_EQ(thrownMessage([] { sampleLobes(1.0, 1.0, 10, 0.0); }), "max_angle_deg: must be in (0, 180] degrees, got 0");
    EXPECT_EQ(thrownMessage([] { samplePlaneOfIncidence(Scene{}, 95.0, 10); }),
              "incident_deg: must be in [0, 90] degrees, got 95");
    EXPECT_EQ(thrownMessage([] { fitBlinnExponent(0.0); }),
              "alpha: the Phong exponent to fit must be a finite number > 0, got 0");
}

// ---------------------------------------------------------------- polar plot

Scene polarScene(LightingModel model) {
    Scene s;
    s.model = model;
    s.objects[0].material = Material{{0.1, 0.1, 0.1}, {0.6, 0.4, 0.2}, {0.5, 0.5, 0.5}, 10.0, 0.5, {}, {}};
    return s;
}

TEST(PolarPlot, DiffuseIsAHalfCircleOfRadiusKdCosIncident) {
    const Scene s = polarScene(LightingModel::Phong);
    const auto samples = samplePlaneOfIncidence(s, 60.0, 37);
    ASSERT_EQ(samples.size(), 37u);
    EXPECT_EQ(samples.front().outgoing_deg, -90.0);
    EXPECT_EQ(samples.back().outgoing_deg, 90.0);
    for (const PolarSample& p : samples) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.diffuse[c], s.objects[0].material.diffuse[c] * 0.5, kTight);  // cos 60
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.total[c], p.diffuse[c] + p.specular[c], kTight);
    }
}

TEST(PolarPlot, PhongLobeByHandPeaksAtTheMirror) {
    const Scene s = polarScene(LightingModel::Phong);
    const auto samples = samplePlaneOfIncidence(s, 40.0, 181);  // one sample per degree
    std::size_t peak = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        if (samples[i].specular.x > samples[peak].specular.x) peak = i;
        // In the plane, the angle between v and r is |outgoing - incident|.
        const double theta = std::abs(samples[i].outgoing_deg - 40.0);
        const bool seen = std::abs(samples[i].outgoing_deg) < 90.0;  // the ends are grazing: n.v = 0
        const double expected = seen && theta < 90.0 ? 0.5 * std::pow(std::cos(radians(theta)), 10.0) : 0.0;
        EXPECT_NEAR(samples[i].specular.x, expected, 1e-12) << samples[i].outgoing_deg;
    }
    EXPECT_NEAR(samples[peak].outgoing_deg, 40.0, kTight);
}

TEST(PolarPlot, FollowsTheTermToggles) {
    Scene s = polarScene(LightingModel::BlinnPhong);
    s.options.terms.diffuse = false;
    for (const PolarSample& p : samplePlaneOfIncidence(s, 20.0, 19)) EXPECT_EQ(p.diffuse, Vec3{0.0});
}

// ---------------------------------------------------------------- alpha <-> beta

TEST(ExponentConversion, FourTimes) {
    EXPECT_EQ(blinnExponentFromPhong(10.0), 40.0);
    EXPECT_EQ(phongExponentFromBlinn(40.0), 10.0);
    EXPECT_EQ(phongExponentFromBlinn(blinnExponentFromPhong(51.2)), 51.2);
}

// The least-squares ratios measured independently in shared/notes (numerics-and-llvmpipe.md §2):
// 4.34 at alpha = 4, 4.08 at 16, 4.02 at 64.
TEST(ExponentConversion, FitMatchesThePublishedRatios) {
    EXPECT_NEAR(fitBlinnExponent(4.0) / 4.0, 4.34, 0.005);
    EXPECT_NEAR(fitBlinnExponent(16.0) / 16.0, 4.08, 0.005);
    EXPECT_NEAR(fitBlinnExponent(64.0) / 64.0, 4.02, 0.005);
}

TEST(ExponentConversion, FitIsTheMinimumOfTheMismatch) {
    for (double alpha : {2.0, 10.0, 100.0}) {
        const double beta = fitBlinnExponent(alpha);
        const double best = lobeMismatch(alpha, beta);
        EXPECT_LT(best, lobeMismatch(alpha, beta * 1.01)) << alpha;
        EXPECT_LT(best, lobeMismatch(alpha, beta * 0.99)) << alpha;
        EXPECT_LE(best, lobeMismatch(alpha, 4.0 * alpha)) << alpha;
    }
    EXPECT_GT(lobeMismatch(8.0, 0.0), 0.0);  // beta = 0 is a flat lobe, far from Phong's
}

// ---------------------------------------------------------------- attenuation range table

TEST(AttenuationTable, HasTheTwelveRowsInOrder) {
    const auto table = attenuationRangeTable();
    ASSERT_EQ(table.size(), 12u);
    EXPECT_EQ(table.front().range, 7.0);
    EXPECT_EQ(table.front().attenuation, (Attenuation{1.0, 0.7, 1.8}));
    EXPECT_EQ(table[4].range, 50.0);
    EXPECT_EQ(table[4].attenuation, (Attenuation{1.0, 0.09, 0.032}));
    EXPECT_EQ(table.back().range, 3250.0);
    EXPECT_EQ(table.back().attenuation, (Attenuation{1.0, 0.0014, 0.000007}));
    for (std::size_t i = 0; i < table.size(); ++i) {
        EXPECT_EQ(table[i].attenuation.constant, 1.0);
        EXPECT_EQ(validateAttenuation(table[i].attenuation), "") << i;
        if (i == 0) continue;
        EXPECT_GT(table[i].range, table[i - 1].range);
        EXPECT_LT(table[i].attenuation.linear, table[i - 1].attenuation.linear);
        EXPECT_LT(table[i].attenuation.quadratic, table[i - 1].attenuation.quadratic);
    }
}

// What "range" means: at d = range about 1% of the light is left, for every row.
TEST(AttenuationTable, RangeIsWhereAboutOnePercentIsLeft) {
    for (const AttenuationRange& row : attenuationRangeTable()) {
        const double left = 1.0 / attenuationAt(row.attenuation, row.range);
        EXPECT_GT(left, 0.01) << row.range;
        EXPECT_LT(left, 0.015) << row.range;
        const double reach = distanceForFraction(row.attenuation, 0.01);
        EXPECT_GT(reach, row.range) << row.range;
        EXPECT_LT(reach, 1.2 * row.range) << row.range;
    }
}

TEST(AttenuationTable, FindsEachRowExactly) {
    const auto table = attenuationRangeTable();
    for (std::size_t i = 0; i < table.size(); ++i) EXPECT_EQ(findAttenuationRange(table[i].attenuation), i);
    EXPECT_FALSE(findAttenuationRange(Attenuation{1.0, 0.0, 0.0}).has_value());
    EXPECT_FALSE(findAttenuationRange(Attenuation{1.0, 0.09, 0.0320001}).has_value());
}

TEST(AttenuationTable, DistanceForFractionByHand) {
    // A(d) = 1 + d^2 reaches 5 (a fifth of the light) at d = 2.
    EXPECT_NEAR(distanceForFraction({1.0, 0.0, 1.0}, 0.2), 2.0, kTight);
    // A(d) = 1 + 0.5 d reaches 4 at d = 6.
    EXPECT_NEAR(distanceForFraction({1.0, 0.5, 0.0}, 0.25), 6.0, kTight);
    // Every result solves A(d) = 1/fraction.
    const Attenuation a{1.0, 0.09, 0.032};
    EXPECT_NEAR(attenuationAt(a, distanceForFraction(a, 0.01)), 100.0, 1e-9);
    EXPECT_EQ(distanceForFraction({2.0, 1.0, 1.0}, 0.75), 0.0);  // A(0) = 2 > 1/0.75 already
    EXPECT_TRUE(std::isinf(distanceForFraction({1.0, 0.0, 0.0}, 0.5)));
    EXPECT_EQ(thrownMessage([] { distanceForFraction({1.0, 0.0, 0.0}, 0.0); }), "fraction: must be in (0, 1], got 0");
    EXPECT_NE(thrownMessage([] { distanceForFraction({0.0, 0.0, 0.0}, 0.5); }).find("attenuation: "), std::string::npos);
}

}  // namespace
}  // namespace shadelab

namespace shadelab {

TEST(Lobe, BeckmannAtTheMatchingAlphaHugsTheBlinnPhongLobe) {
    for (double beta : {16.0, 64.0, 256.0}) {
        EXPECT_DOUBLE_EQ(beckmannLobe(0.0, beta), 1.0);
        // Near the peak the two fall off alike (Walter et al. 2007): within 3 % of the peak out to
        // where the Blinn-Phong lobe has fallen to a half.
        for (double angle = 0.0; blinnLobe(angle, beta) > 0.5; angle += 0.25)
            EXPECT_NEAR(beckmannLobe(angle, beta), blinnLobe(angle, beta), 0.03) << "beta " << beta << " at " << angle;
    }
    EXPECT_EQ(beckmannLobe(180.0, 64.0), 0.0);
    EXPECT_THROW(beckmannLobe(10.0, -1.0), std::invalid_argument);
}

}  // namespace shadelab
