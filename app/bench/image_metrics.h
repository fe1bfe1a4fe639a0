// image_metrics.h — error of a rendered image against a truth image, as the benchmark reports it.
//
// All metrics compare the RGB channels in linear float. Pixels are split by coverage (alpha > 0.5 means
// "the object covers this pixel"): colour errors are measured where BOTH images cover the pixel, and
// pixels covered by only one of them are counted separately (silhouette error of a tessellated mesh).
#pragma once

#include "shadelab/image.h"

#include <cstddef>

namespace shadelab {

struct ImageMetrics {
    double max_abs = 0.0;        // largest |a - b| over covered pixels and RGB channels
    double rmse = 0.0;           // root mean square error over covered pixels and RGB channels
    double psnr_db = 0.0;        // 10 log10(1 / mse), peak 1; +inf reported as 999 when mse == 0
    double p999_abs = 0.0;       // 99.9th percentile of the per-pixel max-channel error
    std::size_t covered = 0;            // pixels covered in both images
    std::size_t coverage_mismatch = 0;  // pixels covered in exactly one image
    std::size_t differ_8bit = 0;        // pixels whose 8-bit RGB (clamped, rounded) differs, all pixels
    std::size_t non_finite = 0;         // pixels of `test` with a NaN or Inf channel
};

// Throws std::invalid_argument if the sizes differ.
ImageMetrics compareImages(const Image& test, const Image& truth);

}  // namespace shadelab
