// texture.h — texture images: PNG (8- or 16-bit) and JPEG files decoded to linear RGBA.
//
// Contract:
//  * Row order: texel (i, j) is column i from the left and row j from the BOTTOM of the picture, so
//    texel centres sit at uv ((i + 0.5) / width, (j + 0.5) / height) with v = 0 at the bottom, as in
//    OpenGL and OBJ files (the file's top row is the last row here).
//  * Values are linear. A colour map (TextureEncoding::Srgb) is decoded with the sRGB curve
//    (srgb.h) from the file's 8- or 16-bit levels, in double; a data map (TextureEncoding::Linear,
//    e.g. a specular map) is level / 255 or level / 65535. Alpha is always linear. Grey and
//    grey-alpha files give r = g = b; files without alpha give alpha 1.
//  * Texels are stored as float: exactly the values an RGBA32F upload gives the GPU, so the CPU
//    sampler (texture_sampler.h), which filters in double, and the GPU filter the same numbers.
//  * Only PNG and JPEG are accepted (by their signatures), at most kMaxTextureSize texels a side.
#pragma once

#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace shadelab {

enum class TextureEncoding {
    Srgb,    // colour maps (diffuse_map): sRGB-encoded files, decoded to linear on load
    Linear,  // data maps (specular_map): the levels are the linear values
};

struct TextureImage {
    int width = 0;
    int height = 0;
    int file_bits = 8;               // 8 or 16: the precision of the file's levels
    std::vector<glm::vec4> texels;   // width * height, bottom row first, linear RGBA
    const glm::vec4& at(int i, int j) const { return texels[static_cast<std::size_t>(j) * width + i]; }
    glm::vec4& at(int i, int j) { return texels[static_cast<std::size_t>(j) * width + i]; }
};

// A texture that cannot be read. what() is  cannot read "<name>": <reason>  (e.g. cannot read
// "wood.png": file not found), so a preset loader can prefix the field path
// ("objects[2].material.diffuse_map: cannot read ...").
class TextureError : public std::runtime_error {
public:
    TextureError(std::string name, std::string reason)
        : std::runtime_error("cannot read \"" + name + "\": " + reason), name_(std::move(name)),
          reason_(std::move(reason)) {}
    const std::string& name() const { return name_; }      // the file as the caller named it
    const std::string& reason() const { return reason_; }  // e.g. "file not found"

private:
    std::string name_;
    std::string reason_;
};

inline constexpr int kMaxTextureSize = 8192;                       // texels per side
inline constexpr std::uintmax_t kMaxTextureFileBytes = 256u << 20;  // checked before reading

// Reads and decodes `path`. `shown_name` is how messages name the file (the path as the preset
// wrote it); empty means path.string(). Throws TextureError: file not found, not a regular file,
// empty, over the size limit, cannot open (the OS's reason), not a PNG or JPEG file, cannot decode
// (stb_image's reason), or dimensions over kMaxTextureSize.
TextureImage loadTexture(const std::filesystem::path& path, TextureEncoding encoding,
                         const std::string& shown_name = {});
// The same for a file's bytes already in memory; `name` is used in messages only.
TextureImage decodeTexture(std::span<const unsigned char> bytes, TextureEncoding encoding, const std::string& name);

}  // namespace shadelab
