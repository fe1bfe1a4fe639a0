// texture.cpp — texture files through stb_image, decoded to linear texels.
//
// libstb-dev ships stb_image compiled in libstb.so: stbi_load_16_from_memory keeps a 16-bit PNG's
// precision, stbi_load_from_memory gives 8-bit levels for everything else. The image is decoded
// from levels to linear in double (one sRGB curve, srgb.h) and rounded to float once.
#include "shadelab/texture.h"

#include "file_reader.h"

#include "shadelab/srgb.h"

#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <optional>
#include <system_error>

namespace shadelab {
namespace {

bool startsWith(std::span<const unsigned char> bytes, std::initializer_list<unsigned char> signature) {
    return bytes.size() >= signature.size() && std::equal(signature.begin(), signature.end(), bytes.begin());
}

double linearFromLevel(double level_fraction, bool srgb_channel) {
    return srgb_channel ? srgbDecode(level_fraction) : level_fraction;
}

// Fills `image` from stb's interleaved RGBA levels (top row first), flipping to bottom row first.
template <typename Level>
void fillTexels(TextureImage& image, const Level* levels, double max_level, TextureEncoding encoding) {
    const bool srgb = encoding == TextureEncoding::Srgb;
    image.texels.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
    for (int row = 0; row < image.height; ++row) {
        const Level* source = levels + static_cast<std::size_t>(row) * image.width * 4;
        const int j = image.height - 1 - row;
        for (int i = 0; i < image.width; ++i) {
            const Level* p = source + static_cast<std::size_t>(i) * 4;
            image.at(i, j) = glm::vec4(static_cast<float>(linearFromLevel(p[0] / max_level, srgb)),
                                       static_cast<float>(linearFromLevel(p[1] / max_level, srgb)),
                                       static_cast<float>(linearFromLevel(p[2] / max_level, srgb)),
                                       static_cast<float>(p[3] / max_level));
        }
    }
}

// A PNG's size from its IHDR chunk, which the format places first (bytes 8..32), read here rather than
// by stb: stb releases differ in what else they want to see before they report it.
std::optional<std::array<std::uint32_t, 2>> pngHeaderSize(std::span<const unsigned char> bytes) {
    if (bytes.size() < 24 || !std::equal(bytes.begin() + 12, bytes.begin() + 16, "IHDR")) return std::nullopt;
    const auto be32 = [&](std::size_t at) {
        return std::uint32_t{bytes[at]} << 24 | std::uint32_t{bytes[at + 1]} << 16 | std::uint32_t{bytes[at + 2]} << 8 |
               std::uint32_t{bytes[at + 3]};
    };
    return std::array<std::uint32_t, 2>{be32(16), be32(20)};
}

void checkSize(std::uint64_t width, std::uint64_t height, const std::string& name) {
    if (width > kMaxTextureSize || height > kMaxTextureSize) {
        throw TextureError(name, "image is " + std::to_string(width) + "x" + std::to_string(height) +
                                     ", over the limit of " + std::to_string(kMaxTextureSize) + " texels a side");
    }
}

std::string stbReason() {
    const char* reason = stbi_failure_reason();
    return reason != nullptr ? reason : "unknown reason";
}

}  // namespace

TextureImage decodeTexture(std::span<const unsigned char> bytes, TextureEncoding encoding, const std::string& name) {
    const bool png = startsWith(bytes, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
    const bool jpeg = startsWith(bytes, {0xff, 0xd8, 0xff});
    if (!png && !jpeg) throw TextureError(name, "not a PNG or JPEG file");
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        throw TextureError(name, "file is too large");
    }
    const auto length = static_cast<int>(bytes.size());
    int width = 0, height = 0, channels = 0;
    // The header alone first, so a huge image is refused before any memory is spent on its pixels.
    if (png) {
        if (const auto size = pngHeaderSize(bytes)) checkSize((*size)[0], (*size)[1], name);
    }
    if (stbi_info_from_memory(bytes.data(), length, &width, &height, &channels) == 0) {
        throw TextureError(name, "cannot decode the " + std::string(png ? "PNG" : "JPEG") + " image (" + stbReason() + ")");
    }
    checkSize(static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height), name);
    TextureImage image;
    // stb gives 16-bit levels for a 16-bit PNG and 8-bit levels for everything else; both are
    // decoded to linear floats the same way.
    const auto take = [&](auto* levels, int bits, double full_scale) {
        if (levels == nullptr) throw TextureError(name, "cannot decode the image (" + stbReason() + ")");
        image.width = width;
        image.height = height;
        image.file_bits = bits;
        fillTexels(image, levels, full_scale, encoding);
        stbi_image_free(levels);
    };
    if (stbi_is_16_bit_from_memory(bytes.data(), length) != 0)
        take(stbi_load_16_from_memory(bytes.data(), length, &width, &height, &channels, 4), 16, 65535.0);
    else
        take(stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 4), 8, 255.0);
    return image;
}

TextureImage loadTexture(const std::filesystem::path& path, TextureEncoding encoding, const std::string& shown_name) {
    const std::string name = shown_name.empty() ? path.string() : shown_name;
    const detail::FileBytes file =
        detail::readWholeFile(path, {.max_bytes = kMaxTextureFileBytes, .allow_empty = false, .kind = "textures"});
    if (!file.problem.empty()) throw TextureError(name, file.problem);
    return decodeTexture(file.bytes(), encoding, name);
}

}  // namespace shadelab
