// texture_sampler.h — the CPU texture sampler, in double, defined exactly as OpenGL's (the GL 4.6
// core specification, section 8.14 "Texture Minification" and 8.15 "Texture Magnification").
//
// Contract (w, h: the level's size; u = s * w and v = t * h in texel units):
//  * wrapIndex maps an integer texel index into [0, size):
//      Repeat: i mod size;  Clamp: clamp(i, 0, size - 1);
//      Mirror: (size - 1) - mirror((i mod 2 size) - size), mirror(a) = a >= 0 ? a : -(1 + a).
//  * Nearest: the texel (wrap(floor(u)), wrap(floor(v))).
//  * Linear: i0 = floor(u - 0.5), j0 = floor(v - 0.5), alpha = frac(u - 0.5), beta = frac(v - 0.5);
//    the four texels (i0 | i0 + 1, j0 | j0 + 1), each index wrapped, weighted (1 - alpha)(1 - beta),
//    alpha (1 - beta), (1 - alpha) beta, alpha beta. Texel centres are at (i + 0.5) / w.
//  * Mip chain: level k is max(1, w >> k) x max(1, h >> k), down to 1 x 1. Each texel of level k + 1
//    is the mean of the 2 x 2 texels (2i | 2i + 1, 2j | 2j + 1) of level k (indices clamped to the
//    level, where a side is already 1), of the LINEAR values: the box filter glGenerateMipmap uses
//    on a float texture (Mesa and NVIDIA do this for power-of-two sizes; for odd sizes drivers
//    differ, so this chain drops the last odd column or row, and exact tests use power-of-two sizes).
//  * Level of detail from the caller's derivatives of (s, t) along the screen x and y:
//      rho = max(|(ds/dx w, dt/dx h)|, |(ds/dy w, dt/dy h)|),  lambda = log2(rho).
//    GPUs approximate rho (the specification allows it), so trilinear results are compared with
//    a GPU loosely, never at 1e-4.
//  * Trilinear (GL_LINEAR_MIPMAP_LINEAR with GL_LINEAR magnification): lambda <= 0 is magnification,
//    Linear on level 0. Otherwise d = min(lambda, q) with q the last level; d1 = floor(d), and the
//    Linear samples of levels d1 and min(d1 + 1, q) are blended by frac(d).
//  * Decode first, then filter: the texels are already linear (texture.h), as a GPU samples an
//    sRGB texture (it decodes each texel before filtering).
//  * Non-finite coordinates give (0, 0, 0, 0) rather than undefined behaviour.
#pragma once

#include "shadelab/texture.h"
#include "shadelab/texture_map.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <vector>

namespace shadelab {

// The texel index `i` wrapped into [0, size) (size >= 1).
long long wrapIndex(long long i, long long size, Wrap wrap);

glm::dvec4 sampleNearest(const TextureImage& level, glm::dvec2 st, Wrap wrap);
glm::dvec4 sampleLinear(const TextureImage& level, glm::dvec2 st, Wrap wrap);

// Level 0 is the image itself; the chain ends with a 1 x 1 level.
struct MipChain {
    std::vector<TextureImage> levels;
};
MipChain buildMipChain(const TextureImage& image);
// The next level down (as buildMipChain makes it); `level` must be at least 2 texels on a side.
TextureImage downsampleBox(const TextureImage& level);

// Screen-space derivatives of the texture coordinate (s, t), per pixel.
struct UvDerivatives {
    glm::dvec2 d_dx{0.0};
    glm::dvec2 d_dy{0.0};
};
// lambda = log2(rho) for a level-0 size of width x height (-inf where both derivatives are 0).
double levelOfDetail(int width, int height, const UvDerivatives& derivatives);

glm::dvec4 sampleTrilinear(const MipChain& chain, glm::dvec2 st, const UvDerivatives& derivatives, Wrap wrap);

// The filter the reference samples `map` with: its own, else a GPU's default (defaultFilter(false)).
// A renderer on a software rasteriser draws a map without a filter as Linear; give such a map its
// filter (Renderer::defaultFilter) to compare the two.
inline Filter referenceFilter(const TextureMap& map) { return filterOf(map, defaultFilter(false)); }

// A whole map: st = transformUv(map, uv) (derivatives scaled by uv_scale), then referenceFilter(map)
// and map.wrap. Nearest and Linear use level 0 only (`chain` needs only level 0 for them).
glm::dvec4 sampleMap(const TextureMap& map, const MipChain& chain, glm::dvec2 uv, const UvDerivatives& derivatives = {});

}  // namespace shadelab
