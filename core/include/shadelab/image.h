// image.h — linear float RGBA images and their writers.
//
// Row order: Image rows are stored TOP row first (row 0 is the top of the picture), as PNG stores them.
// PFM files are written BOTTOM row first, as the PFM format specifies (Debevec's "PF" colour format,
// little-endian, scale -1.0); readPfm flips back, so readPfm(writePfm(img)) == img.
#pragma once

#include <glm/vec4.hpp>

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace shadelab {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> pixels;  // width*height, top row first, linear RGBA
    glm::vec4& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
    const glm::vec4& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

class ImageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Every function throws ImageError naming the path and the reason (missing or unwritable folder,
// malformed file, an Image whose pixel count does not match width x height, ...). Writers are atomic:
// the bytes go to a temporary file in the same folder, which is then renamed over `path`, so a failed
// write leaves an existing file untouched.

// What writePng does with the alpha channel. Renders carry coverage in alpha (0 for background
// pixels, see Renderer::renderImage), which would make a picture's background transparent, so PNGs are
// opaque unless the caller asks to keep alpha.
enum class PngAlpha {
    Opaque,  // every pixel gets alpha 255; RGB as below (a background keeps its colour)
    Keep,    // alpha is written like a colour channel (clamped, rounded, never sRGB-encoded)
};

// 8-bit RGBA PNG; values are clamped to [0,1] (NaN is written as 0) and rounded to the nearest of
// the 256 levels. `srgb` applies the exact piecewise sRGB curve to RGB first (alpha stays linear);
// otherwise the linear value is written as is (0.5 -> 128; with srgb 0.5 -> 188).
void writePng(const Image& image, const std::filesystem::path& path, bool srgb = false,
              PngAlpha alpha = PngAlpha::Opaque);
// RGB float PFM (alpha dropped), bottom row first as the format requires.
void writePfm(const Image& image, const std::filesystem::path& path);
// Reads "PF" (RGB) or "Pf" (grey) in either byte order; alpha is set to 1.
Image readPfm(const std::filesystem::path& path);
Image readPng(const std::filesystem::path& path);  // 8-bit PNG to float [0,1] (no curve applied)

}  // namespace shadelab
