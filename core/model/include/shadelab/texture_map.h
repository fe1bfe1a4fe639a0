// texture_map.h — how a material refers to a texture: the file, the uv transform, wrapping, filtering.
//
// Contract: a TextureMap is a plain description (no pixels, no GL). The texture coordinate a surface
// point samples is  uv' = uv * uv_scale + uv_offset  (component-wise, uv from the mesh), then the
// wrap mode maps uv' into the texture and the filter reconstructs the colour. The exact definitions
// of each wrap and filter are those of texture_sampler.h (OpenGL's), and docs/textures.md.
#pragma once

#include <glm/vec2.hpp>

#include <optional>
#include <string>
#include <string_view>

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

// Whether a GL_RENDERER string names a software rasteriser: Mesa's llvmpipe or softpipe, or
// SwiftShader (case-insensitive; a GPU driver's name, "radeonsi ... LLVM 15" included, is not one).
// There every texel a filter reads costs CPU time (docs/performance.md, target 7).
bool isSoftwareRasterizer(std::string_view gl_renderer);

// The filter a renderer gives a map that names none. A GPU filters in hardware: Trilinear (mipmaps
// and anisotropy, what a surface far away or at a grazing angle needs). A software rasteriser: Linear,
// the cheapest filter that still interpolates (on llvmpipe at 800x600 a textured frame costs about
// 1.5x the untextured one with it, 4.5x with trilinear and anisotropy 16: docs/performance.md).
Filter defaultFilter(bool software_rasterizer);
// That default for a GL_RENDERER string, in words for the explorer's status line and
// `shadelab-render --info`: "linear (software rasteriser)" or "trilinear".
std::string defaultFilterText(std::string_view gl_renderer);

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
    // The filter the preset or an edit chose; empty: the renderer's own (defaultFilter), and a preset
    // writer leaves it out again.
    std::optional<Filter> filter{};
    MapForm form{};
    bool operator==(const TextureMap&) const = default;
};

// The filter `map` is sampled with where the default is `renderer_default`.
inline Filter filterOf(const TextureMap& map, Filter renderer_default) { return map.filter.value_or(renderer_default); }

// uv * uv_scale + uv_offset.
inline glm::dvec2 transformUv(const TextureMap& map, const glm::dvec2& uv) {
    return uv * map.uv_scale + map.uv_offset;
}

}  // namespace shadelab
