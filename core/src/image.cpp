// image.cpp — PNG (stb_image / stb_image_write) and PFM files for linear float images.
//
// libstb-dev ships the compiled stb implementations in libstb.so (stbi_load, stbi_write_png_to_func
// are exported), so this file only includes the declarations: defining STB_IMAGE_IMPLEMENTATION here
// would duplicate those symbols.
#include "shadelab/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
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

std::string systemReason(int error_number) { return std::generic_category().message(error_number); }

// Writes `bytes` to a temporary file beside `path`, then renames it over `path`: a reader never
// sees a half-written file, and a failed write leaves the previous file untouched.
void writeFileAtomically(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
    const std::filesystem::path folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        fail(path, "cannot write: the folder " + folder.string() + " does not exist");
    }
    if (std::filesystem::is_directory(path, ec)) fail(path, "cannot write: it is a folder");
    std::random_device entropy;
    const std::filesystem::path temp =
        folder / ("." + path.filename().string() + ".tmp-" + std::to_string(entropy()));
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) {
            const int error_number = errno;
            fail(path, "cannot write into " + folder.string() + " (" + systemReason(error_number) + ")");
        }
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out) {
            const int error_number = errno;
            std::filesystem::remove(temp, ec);
            fail(path, "writing failed (" + systemReason(error_number) + ")");
        }
    }
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        fail(path, "cannot replace the file (" + ec.message() + ")");
    }
}

std::vector<unsigned char> readFile(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) fail(path, "file not found");
    if (!std::filesystem::is_regular_file(path, ec)) fail(path, "not a regular file");
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) fail(path, "cannot read the file size (" + ec.message() + ")");
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int error_number = errno;
        fail(path, "cannot open for reading (" + systemReason(error_number) + ")");
    }
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
    if (static_cast<std::uintmax_t>(in.gcount()) != size) fail(path, "could not read the whole file");
    return bytes;
}

// The exact piecewise sRGB encoding (IEC 61966-2-1), not the 2.2 power approximation.
double linearToSrgb(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

unsigned char toByte(float value, bool srgb) {
    // NaN compares false everywhere, so it is written as 0 like any value below the range.
    double v = value > 0.0f ? std::min(static_cast<double>(value), 1.0) : 0.0;
    if (srgb) v = linearToSrgb(v);
    return static_cast<unsigned char>(std::floor(v * 255.0 + 0.5));
}

void appendStbBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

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

bool isPfmSpace(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

void writePng(const Image& image, const std::filesystem::path& path, bool srgb, PngAlpha alpha) {
    requireWellFormed(image, path);
    std::vector<unsigned char> rgba(image.pixels.size() * 4);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const glm::vec4& p = image.pixels[i];
        rgba[4 * i + 0] = toByte(p.r, srgb);
        rgba[4 * i + 1] = toByte(p.g, srgb);
        rgba[4 * i + 2] = toByte(p.b, srgb);
        // Alpha is coverage, never sRGB-encoded.
        rgba[4 * i + 3] = alpha == PngAlpha::Keep ? toByte(p.a, false) : static_cast<unsigned char>(255);
    }
    std::vector<unsigned char> png;
    // Row 0 is the top in both Image and PNG, so no flip is needed.
    if (stbi_write_png_to_func(appendStbBytes, &png, image.width, image.height, 4, rgba.data(),
                               image.width * 4) == 0) {
        fail(path, "PNG encoding failed");
    }
    writeFileAtomically(path, png);
}

void writePfm(const Image& image, const std::filesystem::path& path) {
    requireWellFormed(image, path);
    const std::string header = "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
    std::vector<unsigned char> bytes(header.begin(), header.end());
    bytes.reserve(header.size() + image.pixels.size() * 12);
    for (int row = image.height - 1; row >= 0; --row) {  // PFM stores the bottom row first
        for (int x = 0; x < image.width; ++x) {
            const glm::vec4& p = image.at(x, row);
            for (const float channel : {p.r, p.g, p.b}) {
                const std::uint32_t bits = toLittleEndian(std::bit_cast<std::uint32_t>(channel));
                unsigned char raw[4];
                std::memcpy(raw, &bits, 4);
                bytes.insert(bytes.end(), raw, raw + 4);
            }
        }
    }
    writeFileAtomically(path, bytes);
}

Image readPfm(const std::filesystem::path& path) {
    const std::vector<unsigned char> bytes = readFile(path);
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
                const float value = std::bit_cast<float>(bits);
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
    const std::vector<unsigned char> bytes = readFile(path);
    if (bytes.empty()) fail(path, "file is empty");
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) fail(path, "file is too large");
    int width = 0, height = 0, channels_in_file = 0;
    stbi_uc* data = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width, &height,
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
