// image.h — linear float RGBA images and their writers.
//
// Row order: Image rows are stored TOP row first (row 0 is the top of the picture), as PNG stores them.
// PFM files are written BOTTOM row first, as the PFM format specifies (Debevec's "PF" colour format,
// little-endian, scale -1.0); readPfm flips back, so readPfm(writePfm(img)) == img.
#pragma once

#include <glm/vec4.hpp>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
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

// Every function throws ImageError naming the path and the reason (malformed file, an Image whose
// pixel count does not match width x height, an unsupported extension, ...). Writers go through the
// one file writer (file_writer.h), which throws WriteError naming the path and the OS's reason: a
// regular file is replaced atomically, a FIFO or device is written in place, "-" is standard output.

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

// The file formats an image can be written as. The 8-bit ones (PNG, JPEG, BMP, TGA) clamp and round
// as writePng does and honour `srgb`; the float ones (PFM, Radiance HDR) hold the linear values
// unclamped (alpha dropped) and ignore `srgb` and `alpha`.
enum class ImageFormat { Png, Jpeg, Bmp, Tga, Pfm, Hdr };

struct ImageWriteOptions {
    bool srgb = false;                 // 8-bit formats: the sRGB curve on RGB
    PngAlpha alpha = PngAlpha::Opaque;  // PNG, TGA: keep alpha or write it opaque (JPEG, BMP: no alpha)
    int jpeg_quality = 90;             // 1..100
};

// The 8-bit levels the 8-bit formats store: 3 (RGB) or 4 (RGBA, alpha opaque unless kept) bytes per
// pixel, top row first, clamped and rounded as writePng describes, the sRGB curve on RGB when asked.
std::vector<unsigned char> imageToBytes(const Image& image, const ImageWriteOptions& options, int channels);

// "png, jpg, jpeg, bmp, tga, pfm, hdr": for messages and --help.
std::string_view supportedImageExtensions();
const char* toString(ImageFormat format);  // "png", "jpeg", "bmp", "tga", "pfm", "hdr"
// A format name as --format takes it ("png", "jpg" or "jpeg", ...), case-insensitive.
std::optional<ImageFormat> parseImageFormat(std::string_view name);
// The format a path's extension names (case-insensitive). Throws ImageError listing the supported
// extensions for any other extension, or none.
ImageFormat imageFormatForPath(const std::filesystem::path& path);
bool isFloatFormat(ImageFormat format);

// The file's bytes. Throws ImageError for a malformed image or a JPEG quality outside 1..100.
std::string encodeImage(const Image& image, ImageFormat format, const ImageWriteOptions& options = {});
// Writes `image` to `path` in `format`, or in the format its extension names when none is given
// (required for "-", standard output, which has no extension).
void writeImage(const Image& image, const std::filesystem::path& path, const ImageWriteOptions& options = {},
                std::optional<ImageFormat> format = std::nullopt);
// Reads "PF" (RGB) or "Pf" (grey) in either byte order; alpha is set to 1.
Image readPfm(const std::filesystem::path& path);
Image readPng(const std::filesystem::path& path);  // 8-bit PNG to float [0,1] (no curve applied)

}  // namespace shadelab
