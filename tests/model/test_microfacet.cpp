// The microfacet models' math in double (lighting_models.h's Cook-Torrance and GGX entries): each
// distribution integrates to 1 against n.h over the hemisphere, the shadowing G = 4 V (n.l)(n.v) lies
// in [0, 1], Schlick's F between F0 and 1, and the BRDF spec / (n.l) = D V F is symmetric in l and v.
#include "shadelab/lighting_models.h"
#include "shadelab/preset.h"
#include "shadelab/reference.h"
#include "shadelab/texture_reference.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <random>
#include <vector>

using namespace shadelab;

namespace {

std::vector<const LightingModelInfo*> microfacetModels() {
    std::vector<const LightingModelInfo*> models;
    for (const LightingModelInfo& m : lightingModels())
        if (m.microfacet) models.push_back(&m);
    return models;
}

Material rough(double r) {
    Material m;
    m.roughness = r;
    return m;
}

// The geometry the reference makes of unit n, l, v (reference.cpp, evaluateLight).
LobeGeometry geometryOf(const Vec3& n, const Vec3& l, const Vec3& v) {
    LobeGeometry g;
    g.n_dot_l = glm::dot(n, l);
    g.r_dot_v = glm::dot(2.0 * g.n_dot_l * n - l, v);
    g.n_dot_v = glm::dot(n, v);
    const Direction half = directionOf(l + v);
    g.half_defined = half.defined;
    if (half.defined) {
        g.n_dot_h = glm::dot(n, half.unit);
        g.v_dot_h = glm::dot(v, half.unit);
    }
    return g;
}

// A unit vector in the upper hemisphere around +z, its polar angle's cosine above `min_cos`.
Vec3 upperUnit(std::mt19937& rng, double min_cos) {
    std::uniform_real_distribution<double> cos_theta(min_cos, 1.0), phi(0.0, 2.0 * std::numbers::pi);
    const double c = cos_theta(rng), s = std::sqrt(1.0 - c * c), p = phi(rng);
    return {s * std::cos(p), s * std::sin(p), c};
}

// 2 pi * integral over mu = cos(theta) in [0, 1] of D(mu) mu, with mu = 1 - e^t: Simpson's rule in t
// over [-60, 0] puts its points where a narrow lobe (alpha^2 ~ 1e-4 wide in mu) lives.
double projectedIntegral(double (*distribution)(double, double), double alpha) {
    constexpr int kSteps = 200000;  // even
    constexpr double kLow = -60.0;
    const double h = -kLow / kSteps;
    auto f = [&](double t) {
        const double one_minus_mu = std::exp(t);
        const double mu = 1.0 - one_minus_mu;
        return distribution(mu, alpha) * mu * one_minus_mu;  // d mu = -e^t dt
    };
    double sum = f(kLow) + f(0.0);
    for (int i = 1; i < kSteps; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * f(kLow + i * h);
    return 2.0 * std::numbers::pi * sum * h / 3.0;
}

}  // namespace

TEST(Microfacet, EveryMicrofacetModelNamesItsTermsAndHasNoEnergyFactor) {
    ASSERT_FALSE(microfacetModels().empty());
    for (const LightingModelInfo* m : microfacetModels()) {
        EXPECT_EQ(m->energy_factor, nullptr) << m->key;
        EXPECT_STRNE(m->microfacet->distribution_name, "") << m->key;
        EXPECT_STRNE(m->microfacet->visibility_name, "") << m->key;
    }
}

TEST(Microfacet, EachDistributionIntegratesToOneAgainstNDotH) {
    for (const LightingModelInfo* m : microfacetModels())
        for (double r : {0.1, 0.3, 0.6, 1.0}) {
            const double integral = projectedIntegral(m->microfacet->distribution, r * r);
            std::cout << "[ integral ] " << m->key << " (" << m->microfacet->distribution_name << ") r = " << r
                      << ": " << std::setprecision(12) << integral << " (off by "
                      << std::scientific << std::setprecision(2) << integral - 1.0 << std::defaultfloat << ")\n";
            EXPECT_NEAR(integral, 1.0, 1e-3) << m->key << " r = " << r;
        }
}

TEST(Microfacet, ShadowingLiesInZeroToOne) {
    std::mt19937 rng(23);
    for (const LightingModelInfo* m : microfacetModels())
        for (double r : {0.01, 0.05, 0.3, 1.0})
            for (int i = 0; i < 20000; ++i) {
                const Vec3 n{0.0, 0.0, 1.0};
                const Vec3 l = upperUnit(rng, 1e-6), v = upperUnit(rng, 1e-6);
                const LobeGeometry g = geometryOf(n, l, v);
                const double shadowing = m->microfacet->visibility(g, r * r) * 4.0 * g.n_dot_l * g.n_dot_v;
                EXPECT_GE(shadowing, 0.0) << m->key;
                EXPECT_LE(shadowing, 1.0 + 1e-12) << m->key << " r " << r << " n.l " << g.n_dot_l << " n.v " << g.n_dot_v;
            }
}

TEST(Microfacet, SchlickFresnelLiesBetweenF0AndOne) {
    for (const Vec3 f0 : {Vec3{0.04}, Vec3{1.0, 0.71, 0.29}, Vec3{0.0}, Vec3{1.0}})
        for (double v_dot_h = -0.5; v_dot_h <= 1.5; v_dot_h += 0.01) {
            const Vec3 f = schlickFresnel(f0, v_dot_h);
            for (int c = 0; c < 3; ++c) {
                EXPECT_GE(f[c], f0[c]);
                EXPECT_LE(f[c], 1.0);
            }
        }
    EXPECT_EQ(schlickFresnel(Vec3{0.04}, 1.0), Vec3{0.04});  // at normal incidence: F0
    EXPECT_EQ(schlickFresnel(Vec3{0.04}, 0.0), Vec3{1.0});   // at grazing: 1
}

// The specular map's texel S scales F0 (docs/textures.md): materialAt makes k_s' = S k_s and the
// reference's F starts from it. At S = 0.5 that F differs from 0.5 F(k_s): Schlick's (1 - v.h)^5 part
// stays whole, so F(0.5 k_s) - 0.5 F(k_s) = 0.5 (1 - v.h)^5.
TEST(Microfacet, TheSpecularMapScalesF0NotF) {
    Scene scene;
    scene.model = LightingModel::Ggx;
    scene.lights.resize(1);
    scene.lights[0].type = LightType::Directional;
    scene.lights[0].direction = {-0.9, 0.0, -0.3};  // l = (0.949, 0, 0.316)
    Material material;
    material.specular = {0.8, 0.4, 0.04};
    material.roughness = 0.6;
    material.specular_map = TextureMap{"half.png"};
    MaterialMaps maps;
    maps.specular = MipChain{};
    TextureImage half;
    half.width = half.height = 1;
    half.texels.assign(1, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    maps.specular->levels.push_back(half);
    const Material at = materialAt(material, maps, {0.5, 0.5});
    ASSERT_EQ(at.specular, 0.5 * material.specular);
    const Vec3 eye{-4.9, 0.0, 1.0};  // v and l about 150 degrees apart: v.h near 0.26
    const ShadeResult r = shadeReference(scene, at, Vec3{0.0}, Vec3{0.0, 0.0, 1.0}, eye);
    const LightTerms& t = r.lights[0];
    ASSERT_TRUE(t.contributes);
    const double grazing = std::pow(1.0 - t.v_dot_h, 5.0);
    ASSERT_GT(grazing, 1e-3) << "a view where Schlick's grazing part shows";
    for (int c = 0; c < 3; ++c) {
        const double f0 = 0.5 * material.specular[c];
        EXPECT_NEAR(t.specular_weight[c], f0 + (1.0 - f0) * grazing, 1e-12) << c;  // F from F0' = S k_s
        const double scaled_after = 0.5 * (material.specular[c] + (1.0 - material.specular[c]) * grazing);
        EXPECT_NEAR(t.specular_weight[c] - scaled_after, 0.5 * grazing, 1e-12) << c;
    }
}

TEST(Microfacet, TheBrdfIsSymmetricInLAndV) {
    std::mt19937 rng(5);
    for (const LightingModelInfo* m : microfacetModels())
        for (double r : {0.05, 0.3, 1.0})
            for (int i = 0; i < 5000; ++i) {
                const Vec3 n{0.0, 0.0, 1.0};
                const Vec3 l = upperUnit(rng, 0.01), v = upperUnit(rng, 0.01);
                const LobeGeometry lv = geometryOf(n, l, v), vl = geometryOf(n, v, l);
                // spec = D V F (n.l): the BRDF D V F is spec / (n.l); F depends on v.h = l.h alone.
                const double forward = m->reference_lobe(lv, SpecularApprox::Pow, rough(r)) / lv.n_dot_l;
                const double backward = m->reference_lobe(vl, SpecularApprox::Pow, rough(r)) / vl.n_dot_l;
                EXPECT_NEAR(forward, backward, 1e-12 * std::max(1.0, std::abs(forward))) << m->key;
                EXPECT_NEAR(lv.v_dot_h, vl.v_dot_h, 1e-14);
            }
}

TEST(Microfacet, TheLobeIsZeroOutsideTheGatesAndFiniteAtTheirEdges) {
    for (const LightingModelInfo* m : microfacetModels()) {
        const Vec3 n{0.0, 0.0, 1.0};
        const Vec3 below = glm::normalize(Vec3{0.3, 0.0, -0.2});
        const Vec3 above = glm::normalize(Vec3{-0.3, 0.1, 0.8});
        EXPECT_EQ(m->reference_lobe(geometryOf(n, below, above), SpecularApprox::Pow, rough(0.5)), 0.0);
        EXPECT_EQ(m->reference_lobe(geometryOf(n, above, below), SpecularApprox::Pow, rough(0.5)), 0.0);
        for (double r : {0.01, 1.0})
            for (double grazing : {1e-3, 1e-9, 1e-15, 1e-300}) {
                const Vec3 l = glm::normalize(Vec3{1.0, 0.0, grazing});
                const Vec3 v = glm::normalize(Vec3{-1.0, 1e-3, grazing});
                for (const LobeGeometry& g : {geometryOf(n, l, v), geometryOf(n, l, above), geometryOf(n, above, v)}) {
                    const double lobe = m->reference_lobe(g, SpecularApprox::Pow, rough(r));
                    EXPECT_TRUE(std::isfinite(lobe)) << m->key << " r " << r << " grazing " << grazing;
                    EXPECT_GE(lobe, 0.0);
                }
            }
    }
}

TEST(Microfacet, CookTorranceIsBeckmannWithCookAndTorrancesG) {
    const MicrofacetTerms& ct = *info(LightingModel::CookTorrance).microfacet;
    for (double alpha : {0.01, 0.25, 1.0}) {
        EXPECT_DOUBLE_EQ(ct.distribution(1.0, alpha), 1.0 / (std::numbers::pi * alpha * alpha));
        const double c = 0.8;
        EXPECT_DOUBLE_EQ(ct.distribution(c, alpha),
                         std::exp(-(1.0 - c * c) / (c * c * alpha * alpha)) / (std::numbers::pi * alpha * alpha * std::pow(c, 4)));
    }
    // Unshadowed (G = 1) at normal incidence: V = 1 / (4 (n.l)(n.v)).
    const LobeGeometry normal{.n_dot_l = 1.0, .r_dot_v = 1.0, .n_dot_h = 1.0, .half_defined = true, .n_dot_v = 1.0, .v_dot_h = 1.0};
    EXPECT_DOUBLE_EQ(ct.visibility(normal, 0.25), 0.25);
}

TEST(Microfacet, GgxIsTrowbridgeReitzWithTheHeightCorrelatedSmithTerm) {
    const MicrofacetTerms& ggx = *info(LightingModel::Ggx).microfacet;
    for (double alpha : {0.01, 0.25, 1.0}) {
        // At n.h = 1 the denominator's (alpha^2 - 1) + 1 rounds: equal to 1e-12 of itself.
        EXPECT_NEAR(ggx.distribution(1.0, alpha), 1.0 / (std::numbers::pi * alpha * alpha), 1e-12 / (alpha * alpha));
        const double c = 0.8, k = c * c * (alpha * alpha - 1.0) + 1.0;
        EXPECT_DOUBLE_EQ(ggx.distribution(c, alpha), alpha * alpha / (std::numbers::pi * k * k));
    }
    // alpha = 1: both square roots are 1, so V = 0.5 / (n.l + n.v).
    const LobeGeometry g{.n_dot_l = 0.6, .r_dot_v = 0.0, .n_dot_h = 0.9, .half_defined = true, .n_dot_v = 0.3, .v_dot_h = 0.7};
    EXPECT_DOUBLE_EQ(ggx.visibility(g, 1.0), 0.5 / 0.9);
}

TEST(Microfacet, BlinnPhongAndBeckmannHighlightsMatchBothWays) {
    EXPECT_DOUBLE_EQ(beckmannAlphaForBlinnPhong(64.0), std::sqrt(2.0 / 66.0));
    EXPECT_DOUBLE_EQ(beckmannAlphaForBlinnPhong(0.0), 1.0);
    for (double beta : {0.0, 8.0, 64.0, 1000.0, 1e6})
        EXPECT_NEAR(blinnPhongExponentForBeckmann(beckmannAlphaForBlinnPhong(beta)), beta, 1e-9 * std::max(1.0, beta));
    // Near the peak both lobes fall off alike: (n.h)^beta against Beckmann's exp(-tan^2 / alpha^2)
    // (without its 1/(n.h)^4), within 2 % of the peak at n.h = 0.99 for beta = 64.
    const double alpha = beckmannAlphaForBlinnPhong(64.0), c = 0.99;
    const double blinn = std::pow(c, 64.0);
    const double beckmann = std::exp((c * c - 1.0) / (alpha * alpha * c * c));
    EXPECT_NEAR(blinn, beckmann, 0.02);
}

TEST(Microfacet, RoughnessIsAnOptionalPresetFieldInItsRange) {
    for (const char* bad : {"0", "0.005", "1.5", "-1"}) {
        const std::string json = std::string(R"({"shadelab": 1, "material": {"roughness": )") + bad + "}}";
        try {
            parsePreset(json);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const PresetError& e) {
            EXPECT_NE(std::string(e.what()).find("material.roughness: must be in [0.01, 1], got"), std::string::npos) << e.what();
        }
    }
    // A file without it loads the default and saves without it; one with it keeps it exactly.
    const Scene plain = parsePreset(R"({"shadelab": 1, "model": "ggx"})").scene;
    EXPECT_EQ(plain.objects[0].material.roughness, 0.5);
    EXPECT_EQ(presetToJson(plain).find("roughness"), std::string::npos);
    const Scene rough = parsePreset(R"({"shadelab": 1, "model": "cook-torrance", "material": {"roughness": 0.3}})").scene;
    EXPECT_EQ(rough.objects[0].material.roughness, 0.3);
    EXPECT_EQ(parsePreset(presetToJson(rough)).scene, rough);
    EXPECT_NE(presetToJson(rough).find("\"roughness\": 0.3"), std::string::npos);
}
