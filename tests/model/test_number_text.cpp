// The helpers with one home each: round-trip number text and the WxH size parser.
#include "shadelab/image_size.h"
#include "shadelab/number_format.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>

namespace shadelab {
namespace {

TEST(NumberFormat, ShortestTextThatReadsBackExactly) {
    EXPECT_EQ(formatRoundTrip(0.1), "0.1");
    EXPECT_EQ(formatRoundTrip(51.2), "51.2");
    EXPECT_EQ(formatRoundTrip(2.0), "2");
    EXPECT_EQ(formatRoundTrip(1e-300), "1e-300");
    EXPECT_EQ(formatRoundTrip(-0.0), "-0");
    EXPECT_EQ(formatRoundTrip(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(formatRoundTrip(glm::dvec3(1, 0.5, -3)), "[1, 0.5, -3]");
    for (const double v : {1.0 / 3.0, 0.1 + 0.2, 6.02214076e23, 5e-324, 0.7353569830524495}) {
        const std::string text = formatRoundTrip(v);
        double back = 0.0;
        std::from_chars(text.data(), text.data() + text.size(), back);
        EXPECT_EQ(back, v) << text;
    }
}

TEST(ImageSize, ParsesWidthByHeight) {
    EXPECT_EQ(parseImageSize("1280x720"), (ImageSize{1280, 720}));
    EXPECT_EQ(parseImageSize("64X48"), (ImageSize{64, 48}));
    EXPECT_EQ(parseImageSize("1x1"), (ImageSize{1, 1}));
    EXPECT_EQ(parseImageSize("16384x16384"), (ImageSize{kMaxImageSide, kMaxImageSide}));
}

TEST(ImageSize, RefusesWithTheReason) {
    struct Case {
        const char* text;
        const char* reason;
    };
    for (const Case& c : {Case{"", "expected WxH"}, Case{"800", "expected WxH"}, Case{"800x", "expected WxH"},
                          Case{"x600", "expected WxH"}, Case{"-5x600", "expected WxH"}, Case{"800x600px", "expected WxH"},
                          Case{" 800x600", "expected WxH"}, Case{"8.5x600", "expected WxH"},
                          Case{"99999999999x1", "expected WxH"}, Case{"0x600", "must be in [1, 16384], got 0 x 600"},
                          Case{"800x16385", "must be in [1, 16384], got 800 x 16385"}}) {
        std::string error;
        EXPECT_FALSE(parseImageSize(c.text, &error).has_value()) << c.text;
        EXPECT_NE(error.find(c.reason), std::string::npos) << c.text << ": " << error;
    }
    std::string error;
    parseImageSize("800x", &error);
    EXPECT_NE(error.find("\"800x\""), std::string::npos) << "the message quotes the text: " << error;
    EXPECT_EQ(checkImageSize(800, 600), "");
}

}  // namespace
}  // namespace shadelab
