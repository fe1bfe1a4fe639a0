// The explorer's widget mappings: log shininess slider, slider pixel positions, colour + strength,
// attenuation plot samples.
#include "slider_mappings.h"

#include "shadelab/reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace shadelab::app {
namespace {

TEST(ShininessSlider, EndsMapToTheAdvertisedRange) {
    EXPECT_EQ(sliderToShininess(0.0), 1.0);
    EXPECT_EQ(sliderToShininess(1.0), 1000.0);
    EXPECT_EQ(shininessToSlider(1.0), 0.0);
    EXPECT_DOUBLE_EQ(shininessToSlider(1000.0), 1.0);
}

TEST(ShininessSlider, IsLogarithmicDecadesAreEvenlySpaced) {
    // 1, 10, 100, 1000 sit at 0, 1/3, 2/3, 1: each decade takes the same slider length.
    EXPECT_NEAR(shininessToSlider(10.0), 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(shininessToSlider(100.0), 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(sliderToShininess(0.5), std::sqrt(1000.0), 1e-9);
    // Equal ratios give equal slider steps.
    EXPECT_NEAR(shininessToSlider(10.0) - shininessToSlider(5.0), shininessToSlider(200.0) - shininessToSlider(100.0), 1e-12);
}

TEST(ShininessSlider, RoundTripsEveryValueInRange) {
    for (double s = 1.0; s <= 1000.0; s *= 1.0173) {
        EXPECT_NEAR(sliderToShininess(shininessToSlider(s)), s, 1e-12 * s) << "shininess " << s;
    }
    for (int i = 0; i <= 1000; ++i) {
        const double t = i / 1000.0;
        EXPECT_NEAR(shininessToSlider(sliderToShininess(t)), t, 1e-12) << "t " << t;
    }
}

TEST(ShininessSlider, IsStrictlyIncreasing) {
    double previous = sliderToShininess(0.0);
    for (int i = 1; i <= 200; ++i) {
        const double s = sliderToShininess(i / 200.0);
        EXPECT_GT(s, previous);
        previous = s;
    }
}

TEST(ShininessSlider, ValuesOffTheSliderAreReportedNotClamped) {
    EXPECT_FALSE(shininessOnSlider(0.5));
    EXPECT_FALSE(shininessOnSlider(5000.0));
    EXPECT_TRUE(shininessOnSlider(1.0));
    EXPECT_TRUE(shininessOnSlider(1000.0));
    EXPECT_LT(shininessToSlider(0.5), 0.0);
    EXPECT_GT(shininessToSlider(5000.0), 1.0);
    // Shininess 0 is valid in a scene but has no logarithm: it is "left of the track", not NaN.
    EXPECT_LT(shininessToSlider(0.0), 0.0);
    EXPECT_FALSE(std::isnan(shininessToSlider(0.0)));
}

TEST(SliderPixels, FollowImGuisGrabPadding) {
    // A 200 px frame at x = 10 with a 10 px grab: the track runs from 10+2+5 = 17 to 210-2-5 = 203.
    EXPECT_FLOAT_EQ(sliderPixelX(0.0, 10.0f, 200.0f, 10.0f), 17.0f);
    EXPECT_FLOAT_EQ(sliderPixelX(1.0, 10.0f, 200.0f, 10.0f), 203.0f);
    EXPECT_FLOAT_EQ(sliderPixelX(0.5, 10.0f, 200.0f, 10.0f), 110.0f);
    // The plastic band lies left of the metal band, both inside the frame.
    const float plastic = sliderPixelX(shininessToSlider(7.0), 0.0f, 300.0f, 10.0f);
    const float metal = sliderPixelX(shininessToSlider(150.0), 0.0f, 300.0f, 10.0f);
    EXPECT_GT(plastic, 0.0f);
    EXPECT_LT(plastic, metal);
    EXPECT_LT(metal, 300.0f);
}

TEST(ColorStrength, SplitsIntoUnitBaseAndStrength) {
    const ColorStrength split = splitColor({0.2, 0.8, 0.4});
    EXPECT_DOUBLE_EQ(split.strength, 0.8);
    EXPECT_DOUBLE_EQ(split.base.y, 1.0);
    EXPECT_DOUBLE_EQ(split.base.x, 0.25);
    EXPECT_DOUBLE_EQ(split.base.z, 0.5);
    const Vec3 joined = joinColor(split.base, split.strength);
    EXPECT_DOUBLE_EQ(joined.x, 0.2);
    EXPECT_DOUBLE_EQ(joined.y, 0.8);
    EXPECT_DOUBLE_EQ(joined.z, 0.4);
}

TEST(ColorStrength, IntensitiesAboveOneKeepTheirHue) {
    const Vec3 light{3.0, 1.5, 0.0};
    const Vec3 brighter = withStrength(light, 6.0);
    EXPECT_DOUBLE_EQ(brighter.x, 6.0);
    EXPECT_DOUBLE_EQ(brighter.y, 3.0);
    EXPECT_DOUBLE_EQ(brighter.z, 0.0);
    const Vec3 recoloured = withBase(light, {0.0, 0.0, 1.0});
    EXPECT_DOUBLE_EQ(recoloured.z, 3.0);
    EXPECT_DOUBLE_EQ(recoloured.x, 0.0);
}

TEST(ColorStrength, BlackHasNoHueOrStrengthToKeep) {
    EXPECT_EQ(splitColor(Vec3{0.0}).strength, 0.0);
    // Raising a black colour's strength gives grey; picking a colour on black uses the pick itself.
    const Vec3 grey = withStrength(Vec3{0.0}, 0.5);
    EXPECT_EQ(grey, Vec3(0.5));
    const Vec3 picked = withBase(Vec3{0.0}, {0.1, 0.2, 0.3});
    EXPECT_EQ(picked, Vec3(0.1, 0.2, 0.3));
}

TEST(AttenuationPlot, SamplesInverseAttenuationFromTheCore) {
    const Attenuation a{1.0, 0.09, 0.032};
    const AttenuationPlot plot = sampleAttenuation(a, 20.0, 41);
    ASSERT_EQ(plot.inverse_attenuation.size(), 41u);
    EXPECT_EQ(plot.max_distance, 20.0);
    for (int i = 0; i < 41; ++i) {
        const double d = 20.0 * i / 40.0;
        EXPECT_FLOAT_EQ(plot.inverse_attenuation[static_cast<std::size_t>(i)], static_cast<float>(1.0 / attenuationAt(a, d)));
    }
    EXPECT_FLOAT_EQ(plot.inverse_attenuation.front(), 1.0f);  // A(0) = a = 1
    EXPECT_FLOAT_EQ(plot.max_value, 1.0f);
    for (std::size_t i = 1; i < plot.inverse_attenuation.size(); ++i) {
        EXPECT_LT(plot.inverse_attenuation[i], plot.inverse_attenuation[i - 1]);  // falls off with distance
    }
}

TEST(AttenuationPlot, ConstantAttenuationIsFlat) {
    const AttenuationPlot plot = sampleAttenuation(Attenuation{2.0, 0.0, 0.0}, 10.0, 8);
    for (float v : plot.inverse_attenuation) EXPECT_FLOAT_EQ(v, 0.5f);
}

TEST(AttenuationPlot, RefusesBadArguments) {
    EXPECT_THROW(sampleAttenuation(Attenuation{}, 10.0, 1), std::invalid_argument);
    EXPECT_THROW(sampleAttenuation(Attenuation{}, 0.0, 16), std::invalid_argument);
    EXPECT_THROW(sampleAttenuation(Attenuation{}, std::nan(""), 16), std::invalid_argument);
}

TEST(AttenuationPlot, RangeKeepsTheObjectMarkerInside) {
    EXPECT_EQ(attenuationPlotRange(1.0), 10.0);
    EXPECT_EQ(attenuationPlotRange(30.0), 60.0);
    for (double d : {0.0, 4.9, 5.0, 12.0, 1e4}) EXPECT_GE(attenuationPlotRange(d), d);
}

}  // namespace
}  // namespace shadelab::app
