#include "bench/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace shadelab {
namespace {

bool covered(const glm::vec4& p) { return p.a > 0.5f; }

int to8bit(float v) {
    // Same quantisation as writePng: clamp to [0,1], round to nearest.
    const float c = std::clamp(std::isfinite(v) ? v : 0.0f, 0.0f, 1.0f);
    return static_cast<int>(std::lround(c * 255.0f));
}

}  // namespace

ImageMetrics compareImages(const Image& test, const Image& truth) {
    if (test.width != truth.width || test.height != truth.height)
        throw std::invalid_argument("compareImages: sizes differ (" + std::to_string(test.width) + "x" +
                                    std::to_string(test.height) + " vs " + std::to_string(truth.width) + "x" +
                                    std::to_string(truth.height) + ")");
    ImageMetrics m;
    double sum_sq = 0.0;
    std::vector<double> per_pixel_max;
    per_pixel_max.reserve(test.pixels.size());
    for (std::size_t i = 0; i < test.pixels.size(); ++i) {
        const glm::vec4& a = test.pixels[i];
        const glm::vec4& b = truth.pixels[i];
        if (!std::isfinite(a.r) || !std::isfinite(a.g) || !std::isfinite(a.b) || !std::isfinite(a.a)) ++m.non_finite;
        for (int c = 0; c < 3; ++c)
            if (to8bit(a[c]) != to8bit(b[c])) {
                ++m.differ_8bit;
                break;
            }
        if (covered(a) != covered(b)) {
            ++m.coverage_mismatch;
            continue;
        }
        if (!covered(a)) continue;
        ++m.covered;
        double pixel_max = 0.0;
        for (int c = 0; c < 3; ++c) {
            // A non-finite channel counts as the largest possible error rather than poisoning the sums.
            const double e = std::isfinite(a[c]) ? std::abs(double(a[c]) - double(b[c])) : 1.0;
            sum_sq += e * e;
            pixel_max = std::max(pixel_max, e);
        }
        m.max_abs = std::max(m.max_abs, pixel_max);
        per_pixel_max.push_back(pixel_max);
    }
    if (m.covered > 0) {
        const double mse = sum_sq / (3.0 * double(m.covered));
        m.rmse = std::sqrt(mse);
        m.psnr_db = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : 999.0;
        const std::size_t k = std::min(per_pixel_max.size() - 1,
                                       static_cast<std::size_t>(std::ceil(0.999 * double(per_pixel_max.size()))) - 1);
        std::nth_element(per_pixel_max.begin(), per_pixel_max.begin() + static_cast<std::ptrdiff_t>(k),
                         per_pixel_max.end());
        m.p999_abs = per_pixel_max[k];
    }
    return m;
}

}  // namespace shadelab
