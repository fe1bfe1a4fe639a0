// The lighting-model table: one entry per model, in enum order, each with its own key and name.
#include "shadelab/lighting_models.h"

#include "shadelab/reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

using namespace shadelab;

namespace {
Material shiny(double shininess) {
    Material m;
    m.shininess = shininess;
    return m;
}
}  // namespace

TEST(LightingModels, EveryEntryHasAUniqueKeyNameAndTheIdOfItsPlace) {
    std::set<std::string> keys, names;
    std::size_t index = 0;
    for (const LightingModelInfo& m : lightingModels()) {
        EXPECT_EQ(m.id, static_cast<LightingModel>(index));
        EXPECT_EQ(&info(m.id), &m);
        EXPECT_EQ(lightingModelIds()[index], m.id);
        EXPECT_TRUE(keys.insert(m.key).second) << m.key;
        EXPECT_TRUE(names.insert(m.name).second) << m.name;
        for (const char* text : {m.shininess_symbol, m.shininess_ascii, m.base_symbol, m.formula, m.formula_ascii, m.vectors, m.lobe_vector, m.glsl_file})
            EXPECT_STRNE(text, "") << m.key;
        if (m.energy_factor) {
            EXPECT_STRNE(m.energy_formula, "") << m.key;
            EXPECT_STRNE(m.energy_formula_ascii, "") << m.key;
        }
        ++index;
    }
    EXPECT_EQ(lightingModelIds().size(), lightingModels().size());
    EXPECT_GE(lightingModels().size(), 2u);
}

TEST(LightingModels, KeysAreThePresetSpellingAndParseBack) {
    EXPECT_STREQ(info(LightingModel::Phong).key, "phong");
    EXPECT_STREQ(info(LightingModel::BlinnPhong).key, "blinn-phong");
    EXPECT_STREQ(info(LightingModel::Phong).name, "Phong");
    EXPECT_STREQ(info(LightingModel::BlinnPhong).name, "Blinn-Phong");
    for (const LightingModelInfo& m : lightingModels()) {
        EXPECT_STREQ(toString(m.id), m.key);
        LightingModel parsed = lightingModels().back().id == m.id ? lightingModels().front().id : lightingModels().back().id;
        ASSERT_TRUE(parse(m.key, parsed)) << m.key;
        EXPECT_EQ(parsed, m.id);
    }
}

TEST(LightingModels, NextModelVisitsEveryModelOnceAndWraps) {
    for (const LightingModelInfo& start : lightingModels()) {
        std::set<LightingModel> seen;
        LightingModel m = start.id;
        for (std::size_t i = 0; i < lightingModels().size(); ++i) {
            EXPECT_TRUE(seen.insert(m).second) << toString(m);
            m = nextModel(m);
        }
        EXPECT_EQ(m, start.id);
        EXPECT_EQ(seen.size(), lightingModels().size());
    }
    EXPECT_EQ(nextModel(LightingModel::Phong), LightingModel::BlinnPhong);
    EXPECT_EQ(nextModel(LightingModel::BlinnPhong), LightingModel::CookTorrance);
    EXPECT_EQ(nextModel(lightingModels().back().id), LightingModel::Phong);
}

TEST(LightingModels, AValueOutsideTheEnumHasNoEntry) {
    const auto outside = static_cast<LightingModel>(lightingModels().size());
    EXPECT_THROW(info(outside), std::invalid_argument);
    EXPECT_STREQ(toString(outside), "?");
}

TEST(LightingModels, EnergyNormalizationIsEachModelsOwnFactor) {
    constexpr double pi = std::numbers::pi;
    for (double s : {0.0, 1.0, 8.0, 51.2, 1000.0}) {
        EXPECT_DOUBLE_EQ(energyNormalization(LightingModel::Phong, s), (s + 2.0) / (2.0 * pi));
        EXPECT_DOUBLE_EQ(energyNormalization(LightingModel::BlinnPhong, s), (s + 8.0) / (8.0 * pi));
        for (const LightingModelInfo& m : lightingModels())
            EXPECT_EQ(energyNormalization(m.id, s), m.energy_factor ? m.energy_factor(s) : 1.0) << m.key;
    }
    for (const LightingModelInfo& m : lightingModels()) {
        EXPECT_EQ(energyNormalization(m.id, -1.0), 0.0);
        EXPECT_EQ(energyNormalization(m.id, std::nan("")), 0.0);
    }
}

TEST(LightingModels, TheReferenceLobeRaisesEachModelsOwnBase) {
    const LobeGeometry g{.n_dot_l = 0.6, .r_dot_v = 0.8, .n_dot_h = 0.95, .half_defined = true};
    for (SpecularApprox approx : {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian})
        for (double s : {0.0, 1.0, 10.0, 100.0}) {
            EXPECT_EQ(info(LightingModel::Phong).reference_lobe(g, approx, shiny(s)), specularPower(approx, 0.8, s));
            EXPECT_EQ(info(LightingModel::BlinnPhong).reference_lobe(g, approx, shiny(s)), specularPower(approx, 0.95, s));
        }
    EXPECT_EQ(info(LightingModel::Phong).lobe_base(g), 0.8);
    EXPECT_EQ(info(LightingModel::BlinnPhong).lobe_base(g), 0.95);
    EXPECT_EQ(std::pow(0.8, 10.0), info(LightingModel::Phong).reference_lobe(g, SpecularApprox::Pow, shiny(10.0)));
}

TEST(LightingModels, AnUndefinedHalfVectorLeavesBlinnPhongWithoutALobeAndPhongWithIts) {
    // l = -v: no half vector. Blinn-Phong's lobe is 0 there, at shininess 0 too; Phong's r.v is defined.
    const LobeGeometry g{.n_dot_l = 0.5, .r_dot_v = 0.25, .n_dot_h = 0.0, .half_defined = false};
    for (double s : {0.0, 4.0}) {
        EXPECT_EQ(info(LightingModel::BlinnPhong).reference_lobe(g, SpecularApprox::Pow, shiny(s)), 0.0);
        EXPECT_EQ(info(LightingModel::Phong).reference_lobe(g, SpecularApprox::Pow, shiny(s)), std::pow(0.25, s));
    }
}
