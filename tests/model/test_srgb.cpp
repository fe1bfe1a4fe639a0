// The sRGB curve's one home: known values of IEC 61966-2-1, the two pieces meeting, the round trip,
// and the 8-bit level that every 8-bit writer and display path uses.
#include "shadelab/srgb.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace shadelab {
namespace {

TEST(Srgb, KnownValuesOfTheStandard) {
    EXPECT_DOUBLE_EQ(srgbEncode(0.0), 0.0);
    EXPECT_NEAR(srgbEncode(1.0), 1.0, 1e-15);
    EXPECT_NEAR(srgbEncode(0.5), 0.735356983052449, 1e-12);  // 188/255 after rounding
    EXPECT_NEAR(srgbDecode(0.5), 0.214041140482232, 1e-12);
    EXPECT_DOUBLE_EQ(srgbEncode(0.001), 0.01292);            // the linear piece
    EXPECT_DOUBLE_EQ(srgbDecode(0.02), 0.02 / 12.92);
}

TEST(Srgb, ThePiecesMeetAtTheBreakpoint) {
    // The standard's constants make the two pieces agree to about 1e-7 at the breakpoint.
    const double below = 12.92 * 0.0031308;
    const double above = 1.055 * std::pow(0.0031308, 1.0 / 2.4) - 0.055;
    EXPECT_NEAR(below, above, 1e-6);
    EXPECT_NEAR(srgbEncode(std::nextafter(0.0031308, 1.0)), srgbEncode(0.0031308), 1e-6);
}

TEST(Srgb, DecodeUndoesEncodeInBothPrecisions) {
    for (int i = 0; i <= 1000; ++i) {
        const double x = i / 1000.0;
        EXPECT_NEAR(srgbDecode(srgbEncode(x)), x, 1e-12) << x;
        const float xf = static_cast<float>(x);
        EXPECT_NEAR(srgbDecode(srgbEncode(xf)), xf, 2e-6f) << x;
    }
}

TEST(Srgb, ByteLevelsClampRoundAndEncode) {
    EXPECT_EQ(byteFromLinear(0.5, false), 128);
    EXPECT_EQ(byteFromLinear(0.5, true), 188);
    EXPECT_EQ(byteFromLinear(-1.0, true), 0);
    EXPECT_EQ(byteFromLinear(7.0, false), 255);
    EXPECT_EQ(byteFromLinear(std::numeric_limits<double>::quiet_NaN(), true), 0);
    EXPECT_EQ(byteFromLinear(0.05, false), 13);  // the default background, shown linear
    EXPECT_EQ(byteFromLinear(0.05, true), 63);
    for (int level = 0; level < 256; ++level) {
        // Every 8-bit sRGB level decodes to a linear value that encodes back to the same level.
        EXPECT_EQ(byteFromLinear(srgbDecode(level / 255.0), true), level) << level;
    }
}

}  // namespace
}  // namespace shadelab
