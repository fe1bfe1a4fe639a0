// image_compare.h — how far apart two renders are, for tests that compare pictures.
#pragma once

#include "shadelab/image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace shadelab::testing {

// The largest |a - b| over the first `channels` channels of every pixel (4: RGBA, 3: RGB), in
// double. Images of different sizes fail the test and give infinity.
inline double largestDifference(const Image& a, const Image& b, int channels = 4) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    if (a.pixels.size() != b.pixels.size()) return std::numeric_limits<double>::infinity();
    double largest = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        for (int c = 0; c < channels; ++c)
            largest = std::max(largest, std::abs(double(a.pixels[i][c]) - double(b.pixels[i][c])));
    return largest;
}

}  // namespace shadelab::testing
