// screenshot_probe.cpp — small checks of an instrument screenshot (PNG, read with shadelab::readPng),
// for instruments_window_test.sh. Coordinates are pixels, (0, 0) top-left, rectangles inclusive of
// x0,y0 and exclusive of x1,y1; colours are 8-bit.
//
//   screenshot_probe count PNG X0 Y0 X1 Y1 R G B TOL MIN       pixels within TOL (per channel) of RGB >= MIN
//   screenshot_probe uniform PNG X0 Y0 X1 Y1 TOL               max - min <= TOL in every channel
//   screenshot_probe differ PNG_A PNG_B X0 Y0 X1 Y1 MIN_MEAN   mean |A - B| (8-bit, all channels) >= MIN_MEAN
//   screenshot_probe same PNG_A PNG_B X0 Y0 X1 Y1 MAX_MEAN     mean |A - B| <= MAX_MEAN
// Exit 0 when the check holds, 1 when it does not (with the measured value printed), 2 for bad use.
#include "shadelab/image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

using shadelab::Image;

namespace {

int level(float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

struct Rect {
    int x0, y0, x1, y1;
};

bool clip(Rect& r, const Image& image) {
    r.x0 = std::max(r.x0, 0);
    r.y0 = std::max(r.y0, 0);
    r.x1 = std::min(r.x1, image.width);
    r.y1 = std::min(r.y1, image.height);
    return r.x0 < r.x1 && r.y0 < r.y1;
}

Rect rectFrom(char** args) { return {std::atoi(args[0]), std::atoi(args[1]), std::atoi(args[2]), std::atoi(args[3])}; }

double meanDifference(const Image& a, const Image& b, Rect r) {
    double sum = 0.0;
    long long n = 0;
    for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x)
            for (int c = 0; c < 3; ++c) {
                sum += std::abs(level(a.at(x, y)[c]) - level(b.at(x, y)[c]));
                ++n;
            }
    return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const std::string command = argc > 1 ? argv[1] : "";
        if (command == "count" && argc == 12) {
            const Image image = shadelab::readPng(argv[2]);
            Rect r = rectFrom(argv + 3);
            const int rgb[3] = {std::atoi(argv[7]), std::atoi(argv[8]), std::atoi(argv[9])};
            const int tolerance = std::atoi(argv[10]);
            const long long minimum = std::atoll(argv[11]);
            long long count = 0;
            if (clip(r, image))
                for (int y = r.y0; y < r.y1; ++y)
                    for (int x = r.x0; x < r.x1; ++x) {
                        bool match = true;
                        for (int c = 0; c < 3; ++c) match &= std::abs(level(image.at(x, y)[c]) - rgb[c]) <= tolerance;
                        count += match;
                    }
            std::cout << "count " << count << " (need " << minimum << ")\n";
            return count >= minimum ? 0 : 1;
        }
        if (command == "uniform" && argc == 8) {
            const Image image = shadelab::readPng(argv[2]);
            Rect r = rectFrom(argv + 3);
            const int tolerance = std::atoi(argv[7]);
            int spread = 0;
            if (clip(r, image))
                for (int c = 0; c < 3; ++c) {
                    int lo = 255, hi = 0;
                    for (int y = r.y0; y < r.y1; ++y)
                        for (int x = r.x0; x < r.x1; ++x) {
                            lo = std::min(lo, level(image.at(x, y)[c]));
                            hi = std::max(hi, level(image.at(x, y)[c]));
                        }
                    spread = std::max(spread, hi - lo);
                }
            std::cout << "spread " << spread << " (allowed " << tolerance << ")\n";
            return spread <= tolerance ? 0 : 1;
        }
        if ((command == "differ" || command == "same") && argc == 9) {
            const Image a = shadelab::readPng(argv[2]);
            const Image b = shadelab::readPng(argv[3]);
            if (a.width != b.width || a.height != b.height) {
                std::cout << "sizes differ\n";
                return 1;
            }
            Rect r = rectFrom(argv + 4);
            clip(r, a);
            const double mean = meanDifference(a, b, r);
            const double bound = std::atof(argv[8]);
            std::cout << "mean difference " << mean << (command == "differ" ? " (need >= " : " (allowed <= ") << bound
                      << ")\n";
            return command == "differ" ? (mean >= bound ? 0 : 1) : (mean <= bound ? 0 : 1);
        }
    } catch (const std::exception& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
    std::cerr << "usage: see the comment at the top of screenshot_probe.cpp\n";
    return 2;
}
