// texture_map.h — how a material refers to a texture: the file, the uv transform, wrapping, filtering.
//
// Contract: a TextureMap is a plain description (no pixels, no GL). The texture coordinate a surface
// point samples is  uv' = uv * uv_scale + uv_offset  (component-wise, uv from the mesh), then the
// wrap mode maps uv' into the texture and the filter reconstructs the colour. The exact definitions
// of each wrap and filter are those of texture_sampler.h (OpenGL's), and docs/textures.md.
#pragma once

#include <glm/vec2.hpp>

#include <string>

namespace shadelab {

// How texel indices outside the texture are brought back in (OpenGL names in brackets):
//   Repeat [GL_REPEAT]: the texture tiles, period 1 in uv.
//   Clamp  [GL_CLAMP_TO_EDGE]: the edge texels extend outward (never the border colour).
//   Mirror [GL_MIRRORED_REPEAT]: the texture tiles, every other copy flipped, period 2 in uv.
enum class Wrap { Repeat, Clamp, Mirror };

// How a colour is reconstructed from the texels:
//   Nearest   [GL_NEAREST, no mipmaps]: the texel the point falls in.
//   Linear    [GL_LINEAR, no mipmaps]: bilinear between the four nearest texel centres.
//   Trilinear [min GL_LINEAR_MIPMAP_LINEAR, mag GL_LINEAR]: bilinear on the two mip levels around
//             the level of detail, blended; anisotropic filtering where the driver has it (the CPU
//             reference does not model anisotropy).
enum class Filter { Nearest, Linear, Trilinear };

const char* toString(Wrap);    // "repeat", "clamp", "mirror"
const char* toString(Filter);  // "nearest", "linear", "trilinear"
// The value a name gives; false (and `out` untouched) for any other name. Names are lower case.
bool parse(const std::string& name, Wrap& out);
bool parse(const std::string& name, Filter& out);

// How a preset wrote a map. Bookkeeping, like PresetOrigin: two maps compare equal whatever it holds.
struct MapForm {
    bool file_name_only = false;  // "diffuse_map": "wood.png" rather than {"file": "wood.png", ...}
    bool operator==(const MapForm&) const { return true; }
};

struct TextureMap {
    std::string path;                  // as written (a preset resolves it relative to itself)
    glm::dvec2 uv_scale{1.0, 1.0};     // any finite values; negative flips the image
    glm::dvec2 uv_offset{0.0, 0.0};    // in uv units (1 = one whole texture)
    Wrap wrap = Wrap::Repeat;
    Filter filter = Filter::Trilinear;  // what a textured surface needs far away; tests pick their own
    MapForm form{};
    bool operator==(const TextureMap&) const = default;
};

// uv * uv_scale + uv_offset.
inline glm::dvec2 transformUv(const TextureMap& map, const glm::dvec2& uv) {
    return uv * map.uv_scale + map.uv_offset;
}

}  // namespace shadelab
