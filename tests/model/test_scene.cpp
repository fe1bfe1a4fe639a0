#include "shadelab/scene.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

TEST(SceneNames, EveryEnumRoundTripsThroughItsName) {
    for (auto v : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
        ShadingModel out{};
        ASSERT_TRUE(parse(toString(v), out)) << toString(v);
        EXPECT_EQ(out, v);
    }
    for (auto v : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        LightingModel out{};
        ASSERT_TRUE(parse(toString(v), out));
        EXPECT_EQ(out, v);
    }
    for (auto v : {LightType::Directional, LightType::Point, LightType::Spot}) {
        LightType out{};
        ASSERT_TRUE(parse(toString(v), out));
        EXPECT_EQ(out, v);
    }
    for (auto v : {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian}) {
        SpecularApprox out{};
        ASSERT_TRUE(parse(toString(v), out));
        EXPECT_EQ(out, v);
    }
}

TEST(SceneNames, UnknownNameIsRejectedAndLeavesValue) {
    ShadingModel out = ShadingModel::Gouraud;
    EXPECT_FALSE(parse("smooth", out));
    EXPECT_EQ(out, ShadingModel::Gouraud);
    EXPECT_STREQ(toString(LightingModel::BlinnPhong), "blinn-phong");
}

TEST(DefaultScene, HasLightsAndAValidMaterial) {
    const Scene s = defaultScene();
    EXPECT_FALSE(s.lights.empty());
    EXPECT_GT(s.objects[0].material.shininess, 0.0);
    EXPECT_EQ(s, defaultScene());
}

}  // namespace
}  // namespace shadelab
