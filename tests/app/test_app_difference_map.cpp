// |A − B| between two renders: the values, the statistics the legend prints, the heat colour map.
#include "difference_map.h"

#include "shadelab/srgb.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace shadelab::app {
namespace {

Image filled(int w, int h, glm::vec4 colour) {
    Image image;
    image.width = w;
    image.height = h;
    image.pixels.assign(static_cast<std::size_t>(w) * h, colour);
    return image;
}

double luminance(const glm::vec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

TEST(DifferenceMap, IdenticalImagesDifferNowhere) {
    const Image a = filled(8, 4, {0.3f, 0.5f, 0.7f, 1.0f});
    const DifferenceMap map = differenceOf(a, a);
    EXPECT_EQ(map.width, 8);
    EXPECT_EQ(map.height, 4);
    ASSERT_EQ(map.values.size(), 32u);
    EXPECT_EQ(map.min, 0.0);
    EXPECT_EQ(map.max, 0.0);
    EXPECT_EQ(map.mean, 0.0);
    EXPECT_EQ(map.differing_fraction, 0.0);
}

TEST(DifferenceMap, EachPixelIsItsLargestChannelDifference) {
    Image a = filled(2, 1, {0.0f, 0.0f, 0.0f, 1.0f});
    Image b = a;
    b.at(0, 0) = {0.1f, -0.25f, 0.05f, 0.0f};  // alpha differs too, and is ignored
    b.at(1, 0) = {2.0f, 0.0f, 0.0f, 1.0f};     // unclamped values count in full
    const DifferenceMap map = differenceOf(a, b);
    EXPECT_FLOAT_EQ(map.values[0], 0.25f);
    EXPECT_FLOAT_EQ(map.values[1], 2.0f);
    EXPECT_NEAR(map.min, 0.25, 1e-7);
    EXPECT_NEAR(map.max, 2.0, 1e-7);
    EXPECT_NEAR(map.mean, 1.125, 1e-7);
    EXPECT_EQ(map.differing_fraction, 1.0);
    EXPECT_EQ(differenceOf(b, a).values, map.values) << "|A - B| is symmetric";
}

TEST(DifferenceMap, TheDifferingShareCountsOnlyVisibleDifferences) {
    Image a = filled(4, 1, {0.5f, 0.5f, 0.5f, 1.0f});
    Image b = a;
    b.at(0, 0).r += 0.5f / 255.0f;  // below one 8-bit step
    b.at(1, 0).g += 3.0f / 255.0f;
    const DifferenceMap map = differenceOf(a, b);
    EXPECT_DOUBLE_EQ(map.differing_fraction, 0.25);
}

TEST(DifferenceMap, NonFiniteValuesAreCountedNotPropagated) {
    Image a = filled(2, 1, {0.0f, 0.0f, 0.0f, 1.0f});
    Image b = a;
    b.at(0, 0).r = std::numeric_limits<float>::quiet_NaN();
    b.at(1, 0).g = 0.5f;
    const DifferenceMap map = differenceOf(a, b);
    EXPECT_EQ(map.nonfinite, 1);
    EXPECT_EQ(map.values[0], 0.0f);
    EXPECT_NEAR(map.max, 0.5, 1e-7);
    EXPECT_TRUE(std::isfinite(map.mean));
}

TEST(DifferenceMap, MismatchedImagesAreRefusedWithTheirSizes) {
    const Image a = filled(4, 4, {0, 0, 0, 1});
    const Image b = filled(4, 3, {0, 0, 0, 1});
    try {
        differenceOf(a, b);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("4x4"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("4x3"), std::string::npos) << e.what();
    }
    Image broken = a;
    broken.pixels.pop_back();
    EXPECT_THROW(differenceOf(broken, a), std::invalid_argument);
}

TEST(HeatColour, RunsFromBlackToWhiteWithRisingBrightness) {
    EXPECT_EQ(heatColour(0.0), glm::vec3(0.0f));
    EXPECT_EQ(heatColour(1.0), glm::vec3(1.0f));
    double previous = -1.0;
    for (int i = 0; i <= 100; ++i) {
        const double l = luminance(heatColour(i / 100.0));
        EXPECT_GT(l, previous) << "at t = " << i / 100.0;
        previous = l;
    }
}

TEST(HeatColour, OutOfRangeShowsAsTheNearestEnd) {
    EXPECT_EQ(heatColour(-3.0), heatColour(0.0));
    EXPECT_EQ(heatColour(7.0), heatColour(1.0));
    EXPECT_EQ(heatColour(std::numeric_limits<double>::quiet_NaN()), heatColour(0.0));
}

TEST(HeatColour, TheRgbaMapUsesTheScale) {
    Image a = filled(3, 1, {0, 0, 0, 1});
    Image b = a;
    b.at(1, 0).r = 0.5f;
    b.at(2, 0).r = 1.0f;
    const DifferenceMap map = differenceOf(a, b);
    const auto rgba = heatMapRgba(map, map.max);
    ASSERT_EQ(rgba.size(), 12u);
    EXPECT_EQ(rgba[0], 0);
    EXPECT_EQ(rgba[3], 255) << "opaque";
    EXPECT_EQ(rgba[8], 255);
    EXPECT_EQ(rgba[9], 255);
    EXPECT_EQ(rgba[10], 255) << "the largest difference is white";
    const glm::vec3 mid = heatColour(0.5);
    EXPECT_EQ(rgba[4], static_cast<int>(std::lround(mid.r * 255.0f)));
    const auto doubled = heatMapRgba(map, 2.0 * map.max);
    EXPECT_LT(doubled[8] + doubled[9] + doubled[10], rgba[8] + rgba[9] + rgba[10]) << "a larger scale darkens";
    const auto none = heatMapRgba(differenceOf(a, a), 0.0);
    for (std::size_t i = 0; i < none.size(); i += 4) EXPECT_EQ(none[i] + none[i + 1] + none[i + 2], 0);
}

TEST(HeatColour, TheScreenshotPictureEncodesToTheMapsColours) {
    Image a = filled(3, 1, {0, 0, 0, 1});
    Image b = a;
    b.at(1, 0).g = 0.25f;
    b.at(2, 0).g = 1.0f;
    const DifferenceMap map = differenceOf(a, b);
    const Image linear = heatMapImage(map, map.max, /*srgb_output=*/false);
    ASSERT_EQ(linear.width, 3);
    ASSERT_EQ(linear.height, 1);
    ASSERT_EQ(linear.pixels.size(), 3u);
    for (int x = 0; x < 3; ++x) {
        const glm::vec3 expected = heatColour(map.values[static_cast<std::size_t>(x)] / map.max);
        EXPECT_EQ(glm::vec3(linear.at(x, 0)), expected) << "pixel " << x;
        EXPECT_EQ(linear.at(x, 0).a, 1.0f);
    }
    // Written with sRGB encoding, the file shows the display colours the pane shows.
    const Image srgb = heatMapImage(map, map.max, /*srgb_output=*/true);
    for (int x = 0; x < 3; ++x) {
        const glm::vec3 expected = heatColour(map.values[static_cast<std::size_t>(x)] / map.max);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(srgbEncode(srgb.at(x, 0)[c]), expected[c], 1e-5f) << x << "," << c;
    }
    // No difference: black everywhere (the scale is 0).
    const Image none = heatMapImage(differenceOf(a, a), 0.0, false);
    for (const glm::vec4& p : none.pixels) EXPECT_EQ(p, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

TEST(HeatColour, TheLegendSpansTheMap) {
    const auto legend = heatLegend(5);
    ASSERT_EQ(legend.size(), 5u);
    EXPECT_EQ(legend.front(), heatColour(0.0));
    EXPECT_EQ(legend[2], heatColour(0.5));
    EXPECT_EQ(legend.back(), heatColour(1.0));
    EXPECT_THROW(heatLegend(1), std::invalid_argument);
}

}  // namespace
}  // namespace shadelab::app
