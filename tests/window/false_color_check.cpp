// shadelab_false_color_check — measures the false-colour views in the explorer's screenshots, for the
// window test window.explorer-false-color (tests/window/run_window_tests.sh false-color).
//
//   mean FILE@X,Y,W,H   prints "R G B": the mean of each 8-bit channel over that rectangle of the PNG
//                       (PNG pixels, top-left origin), so the script can compare regions by hue
//
// Exit status 0 on success, 2 for bad arguments, an unreadable file or a rectangle outside the picture.
#include "shadelab/image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
    if (argc != 3 || std::string(argv[1]) != "mean") {
        std::fprintf(stderr, "usage: shadelab_false_color_check mean FILE@X,Y,W,H\n");
        return 2;
    }
    const std::string spec = argv[2];
    const auto at = spec.rfind('@');
    int x = 0, y = 0, w = 0, h = 0;
    if (at == std::string::npos || std::sscanf(spec.c_str() + at + 1, "%d,%d,%d,%d", &x, &y, &w, &h) != 4 || w <= 0 || h <= 0) {
        std::fprintf(stderr, "shadelab_false_color_check: expected FILE@X,Y,W,H with W, H > 0, got \"%s\"\n", spec.c_str());
        return 2;
    }
    try {
        const shadelab::Image image = shadelab::readPng(spec.substr(0, at));
        if (x < 0 || y < 0 || x + w > image.width || y + h > image.height) {
            std::fprintf(stderr, "shadelab_false_color_check: %dx%d at %d,%d leaves the %dx%d picture\n", w, h, x, y,
                         image.width, image.height);
            return 2;
        }
        double sum[3] = {0.0, 0.0, 0.0};
        for (int row = y; row < y + h; ++row)
            for (int col = x; col < x + w; ++col)
                for (int k = 0; k < 3; ++k) sum[k] += std::lround(std::clamp(image.at(col, row)[k], 0.0f, 1.0f) * 255.0f);
        const double n = static_cast<double>(w) * h;
        std::printf("%.1f %.1f %.1f\n", sum[0] / n, sum[1] / n, sum[2] / n);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadelab_false_color_check: %s\n", e.what());
        return 2;
    }
}
