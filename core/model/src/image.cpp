// image.cpp — PNG (stb_image / stb_image_write) and PFM files for linear float images.
//
// libstb-dev ships the compiled stb implementations in libstb.so (stbi_load, stbi_write_png_to_func
// are exported), so this file only includes the declarations: defining STB_IMAGE_IMPLEMENTATION here
// would duplicate those symbols.
#include "shadelab/image.h"

#include "shadelab/file_writer.h"
#include "shadelab/srgb.h"
#include "shadelab/std_compat.h"

#include "file_reader.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <cctype>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace shadelab {
namespace {

// Large enough for any render shadelab makes, small enough that width*height*16 cannot overflow.
constexpr int kMaxImageDimension = 1 << 15;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& problem) {
    throw ImageError(path.string() + ": " + problem);
}

void requireWellFormed(const Image& image, const std::filesystem::path& path) {
    if (image.width <= 0 || image.height <= 0 || image.width > kMaxImageDimension ||
        image.height > kMaxImageDimension) {
        fail(path, "cannot write an image of " + std::to_string(image.width) + "x" +
                       std::to_string(image.height) + " pixels (each side must be in [1, " +
                       std::to_string(kMaxImageDimension) + "])");
    }
    const std::size_t expected = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (image.pixels.size() != expected) {
        fail(path, "image holds " + std::to_string(image.pixels.size()) + " pixels, but " +
                       std::to_string(image.width) + "x" + std::to_string(image.height) + " needs " +
                       std::to_string(expected));
    }
}

// The file's bytes, or the reader's reason in an ImageError naming the file.
std::string readFile(const std::filesystem::path& path) {
    detail::FileBytes file = detail::readWholeFile(path);
    if (!file.problem.empty()) fail(path, file.problem);
    return std::move(file.text);
}

unsigned char toByte(float value, bool srgb) { return byteFromLinear(static_cast<double>(value), srgb); }

// PFM floats are little-endian here (scale < 0); convert on a big-endian host.
std::uint32_t toLittleEndian(std::uint32_t bits) {
    if constexpr (std::endian::native == std::endian::big) {
        return (bits >> 24) | ((bits >> 8) & 0xff00u) | ((bits << 8) & 0xff0000u) | (bits << 24);
    }
    return bits;
}

std::uint32_t byteSwap(std::uint32_t bits) {
    return (bits >> 24) | ((bits >> 8) & 0xff00u) | ((bits << 8) & 0xff0000u) | (bits << 24);
}

void appendStbBytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

std::string encodePfm(const Image& image) {
    std::string bytes = "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
    bytes.reserve(bytes.size() + image.pixels.size() * 12);
    for (int row = image.height - 1; row >= 0; --row) {  // PFM stores the bottom row first
        for (int x = 0; x < image.width; ++x) {
            const glm::vec4& p = image.at(x, row);
            for (const float channel : {p.r, p.g, p.b}) {
                const std::uint32_t bits = toLittleEndian(std_compat::bitCast<std::uint32_t>(channel));
                char raw[4];
                std::memcpy(raw, &bits, 4);
                bytes.append(raw, 4);
            }
        }
    }
    return bytes;
}

std::string lowercase(std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

struct FormatName {
    const char* name;
    ImageFormat format;
};
// Every accepted extension and --format name; the first spelling of a format is its name.
constexpr FormatName kFormatNames[] = {{"png", ImageFormat::Png},  {"jpeg", ImageFormat::Jpeg}, {"jpg", ImageFormat::Jpeg},
                                       {"bmp", ImageFormat::Bmp},  {"tga", ImageFormat::Tga},   {"pfm", ImageFormat::Pfm},
                                       {"hdr", ImageFormat::Hdr}};

bool isPfmSpace(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

std::vector<unsigned char> imageToBytes(const Image& image, const ImageWriteOptions& options, int channels) {
    std::vector<unsigned char> out(image.pixels.size() * static_cast<std::size_t>(channels));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const glm::vec4& p = image.pixels[i];
        unsigned char* px = out.data() + i * static_cast<std::size_t>(channels);
        px[0] = toByte(p.r, options.srgb);
        px[1] = toByte(p.g, options.srgb);
        px[2] = toByte(p.b, options.srgb);
        // Alpha is coverage, never sRGB-encoded.
        if (channels == 4) px[3] = options.alpha == PngAlpha::Keep ? toByte(p.a, false) : static_cast<unsigned char>(255);
    }
    return out;
}

std::string_view supportedImageExtensions() { return "png, jpg, jpeg, bmp, tga, pfm, hdr"; }

const char* toString(ImageFormat format) {
    for (const FormatName& entry : kFormatNames) {
        if (entry.format == format) return entry.name;
    }
    return "?";
}

std::optional<ImageFormat> parseImageFormat(std::string_view name) {
    const std::string wanted = lowercase(name);
    for (const FormatName& entry : kFormatNames) {
        if (wanted == entry.name) return entry.format;
    }
    return std::nullopt;
}

ImageFormat imageFormatForPath(const std::filesystem::path& path) {
    const std::string extension = path.extension().string();
    if (const auto format = extension.size() > 1 ? parseImageFormat(extension.substr(1)) : std::nullopt) return *format;
    fail(path, (extension.empty() ? std::string("the file name has no extension") : "unsupported extension \"" + extension + "\"") +
                   "; supported: " + std::string(supportedImageExtensions()));
}

bool isFloatFormat(ImageFormat format) { return format == ImageFormat::Pfm || format == ImageFormat::Hdr; }

std::string encodeImage(const Image& image, ImageFormat format, const ImageWriteOptions& options) {
    const std::string what = std::string(toString(format)) + " image";
    requireWellFormed(image, what);
    if (format == ImageFormat::Pfm) return encodePfm(image);
    std::string out;
    int ok = 0;
    // Row 0 is the top in Image and in every stb writer, so no flip is needed.
    switch (format) {
        case ImageFormat::Png: {
            const std::vector<unsigned char> rgba = imageToBytes(image, options, 4);
            ok = stbi_write_png_to_func(appendStbBytes, &out, image.width, image.height, 4, rgba.data(), image.width * 4);
            break;
        }
        case ImageFormat::Tga: {
            const std::vector<unsigned char> rgba = imageToBytes(image, options, 4);
            ok = stbi_write_tga_to_func(appendStbBytes, &out, image.width, image.height, 4, rgba.data());
            break;
        }
        case ImageFormat::Bmp: {
            const std::vector<unsigned char> rgb = imageToBytes(image, options, 3);
            ok = stbi_write_bmp_to_func(appendStbBytes, &out, image.width, image.height, 3, rgb.data());
            break;
        }
        case ImageFormat::Jpeg: {
            if (options.jpeg_quality < 1 || options.jpeg_quality > 100) {
                fail(what, "JPEG quality must be in 1..100, got " + std::to_string(options.jpeg_quality));
            }
            const std::vector<unsigned char> rgb = imageToBytes(image, options, 3);
            ok = stbi_write_jpg_to_func(appendStbBytes, &out, image.width, image.height, 3, rgb.data(), options.jpeg_quality);
            break;
        }
        case ImageFormat::Hdr: {
            std::vector<float> rgb(image.pixels.size() * 3);
            for (std::size_t i = 0; i < image.pixels.size(); ++i) {
                for (int c = 0; c < 3; ++c) {
                    // RGBE cannot hold a negative or non-finite value; 0 is what stb would make of them anyway.
                    const float v = image.pixels[i][c];
                    rgb[3 * i + static_cast<std::size_t>(c)] = std::isfinite(v) && v > 0.0f ? v : 0.0f;
                }
            }
            ok = stbi_write_hdr_to_func(appendStbBytes, &out, image.width, image.height, 3, rgb.data());
            break;
        }
        case ImageFormat::Pfm:
            break;
    }
    if (ok == 0) fail(what, "encoding failed");
    return out;
}

void writeImage(const Image& image, const std::filesystem::path& path, const ImageWriteOptions& options,
                std::optional<ImageFormat> format) {
    if (!format && isStdoutPath(path)) {
        fail(describePath(path), "standard output has no extension: name the format (" +
                                     std::string(supportedImageExtensions()) + ")");
    }
    const ImageFormat chosen = format ? *format : imageFormatForPath(path);
    std::string bytes;
    try {
        bytes = encodeImage(image, chosen, options);
    } catch (const ImageError& error) {
        fail(describePath(path), error.what());
    }
    writeFile(path, bytes);
}

void writePng(const Image& image, const std::filesystem::path& path, bool srgb, PngAlpha alpha) {
    writeImage(image, path, ImageWriteOptions{.srgb = srgb, .alpha = alpha}, ImageFormat::Png);
}

void writePfm(const Image& image, const std::filesystem::path& path) {
    writeImage(image, path, {}, ImageFormat::Pfm);
}

Image readPfm(const std::filesystem::path& path) {
    const std::string bytes = readFile(path);
    // Header: "PF" (RGB) or "Pf" (grey), width, height, scale; separated by whitespace, with exactly
    // one whitespace byte between the scale and the raster.
    std::size_t pos = 0;
    const auto nextToken = [&](const char* what) {
        while (pos < bytes.size() && isPfmSpace(bytes[pos])) ++pos;
        const std::size_t start = pos;
        while (pos < bytes.size() && !isPfmSpace(bytes[pos]) && pos - start < 32) ++pos;
        if (pos == start) fail(path, std::string("PFM header ends before the ") + what);
        return std::string(bytes.begin() + static_cast<std::ptrdiff_t>(start), bytes.begin() + static_cast<std::ptrdiff_t>(pos));
    };
    const std::string magic = nextToken("magic");
    if (magic != "PF" && magic != "Pf") fail(path, "not a PFM file (magic '" + magic + "', expected PF or Pf)");
    const int channels = magic == "PF" ? 3 : 1;
    const auto parseDimension = [&](const std::string& token, const char* what) {
        std::size_t used = 0;
        long value = 0;
        try {
            value = std::stol(token, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != token.size() || value <= 0 || value > kMaxImageDimension) {
            fail(path, std::string("PFM ") + what + " '" + token + "' must be an integer in [1, " +
                           std::to_string(kMaxImageDimension) + "]");
        }
        return static_cast<int>(value);
    };
    Image image;
    image.width = parseDimension(nextToken("width"), "width");
    image.height = parseDimension(nextToken("height"), "height");
    const std::string scale_token = nextToken("scale");
    double scale = 0.0;
    try {
        std::size_t used = 0;
        scale = std::stod(scale_token, &used);
        if (used != scale_token.size()) scale = 0.0;
    } catch (const std::exception&) {
        scale = 0.0;
    }
    if (!(scale != 0.0) || !std::isfinite(scale)) {
        fail(path, "PFM scale '" + scale_token + "' must be a non-zero number (its sign gives the byte order)");
    }
    if (pos >= bytes.size() || !isPfmSpace(bytes[pos])) {
        fail(path, "PFM header must end with one whitespace byte after the scale");
    }
    ++pos;  // the single whitespace byte after the scale
    const bool big_endian_file = scale > 0.0;
    const std::size_t count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    const std::size_t raster_bytes = count * static_cast<std::size_t>(channels) * 4;
    if (bytes.size() - pos != raster_bytes) {
        fail(path, "PFM raster has " + std::to_string(bytes.size() - pos) + " bytes, but " +
                       std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
                       std::to_string(channels) + " floats need " + std::to_string(raster_bytes));
    }
    const bool swap = big_endian_file != (std::endian::native == std::endian::big);
    image.pixels.assign(count, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (int row = image.height - 1; row >= 0; --row) {  // the file's first row is the bottom
        for (int x = 0; x < image.width; ++x) {
            glm::vec4& p = image.at(x, row);
            for (int c = 0; c < channels; ++c) {
                std::uint32_t bits = 0;
                std::memcpy(&bits, bytes.data() + pos, 4);
                pos += 4;
                if (swap) bits = byteSwap(bits);
                const float value = std_compat::bitCast<float>(bits);
                if (channels == 1) {
                    p = glm::vec4(value, value, value, 1.0f);
                } else {
                    p[c] = value;
                }
            }
        }
    }
    return image;
}

Image readPng(const std::filesystem::path& path) {
    const std::string bytes = readFile(path);
    if (bytes.empty()) fail(path, "file is empty");
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) fail(path, "file is too large");
    int width = 0, height = 0, channels_in_file = 0;
    stbi_uc* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &width, &height,
                                          &channels_in_file, 4);
    if (data == nullptr) {
        const char* reason = stbi_failure_reason();
        fail(path, std::string("cannot decode the image (") + (reason ? reason : "unknown reason") + ")");
    }
    Image image;
    image.width = width;
    image.height = height;
    image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        image.pixels[i] = glm::vec4(data[4 * i], data[4 * i + 1], data[4 * i + 2], data[4 * i + 3]) / 255.0f;
    }
    stbi_image_free(data);
    return image;
}

}  // namespace shadelab
