// texture_sampler.cpp — wrap modes, nearest, bilinear and trilinear sampling, the mip chain.
#include "shadelab/texture_sampler.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace shadelab {
namespace {

long long floorToIndex(double x) {
    // Coordinates far outside the texture wrap the same as their value modulo a large period;
    // clamping first keeps the conversion defined (repeat and mirror are periodic in 2 size,
    // and 2^52 is a multiple of every power-of-two size; other sizes see a shift only beyond it).
    constexpr double kLimit = 4503599627370496.0;  // 2^52
    return static_cast<long long>(std::floor(std::clamp(x, -kLimit, kLimit)));
}

glm::dvec4 texel(const TextureImage& level, long long i, long long j, Wrap wrap) {
    const auto x = static_cast<int>(wrapIndex(i, level.width, wrap));
    const auto y = static_cast<int>(wrapIndex(j, level.height, wrap));
    return glm::dvec4(level.at(x, y));
}

bool finite(glm::dvec2 st) { return std::isfinite(st.x) && std::isfinite(st.y); }

void requireTexels(const TextureImage& level) {
    if (level.width < 1 || level.height < 1 ||
        level.texels.size() != static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height)) {
        throw std::invalid_argument("texture sampler: the image has no texels or the wrong number of them");
    }
}

}  // namespace

long long wrapIndex(long long i, long long size, Wrap wrap) {
    switch (wrap) {
        case Wrap::Repeat: {
            const long long r = i % size;
            return r < 0 ? r + size : r;
        }
        case Wrap::Clamp: return std::clamp(i, 0LL, size - 1);
        case Wrap::Mirror: {
            long long r = i % (2 * size);
            if (r < 0) r += 2 * size;
            const long long a = r - size;
            const long long mirrored = a >= 0 ? a : -(1 + a);
            return (size - 1) - mirrored;
        }
    }
    return 0;
}

glm::dvec4 sampleNearest(const TextureImage& level, glm::dvec2 st, Wrap wrap) {
    requireTexels(level);
    if (!finite(st)) return glm::dvec4(0.0);
    return texel(level, floorToIndex(st.x * level.width), floorToIndex(st.y * level.height), wrap);
}

glm::dvec4 sampleLinear(const TextureImage& level, glm::dvec2 st, Wrap wrap) {
    requireTexels(level);
    if (!finite(st)) return glm::dvec4(0.0);
    const double u = st.x * level.width - 0.5;
    const double v = st.y * level.height - 0.5;
    const long long i0 = floorToIndex(u), j0 = floorToIndex(v);
    const double alpha = u - std::floor(u), beta = v - std::floor(v);
    return (1.0 - alpha) * (1.0 - beta) * texel(level, i0, j0, wrap) +
           alpha * (1.0 - beta) * texel(level, i0 + 1, j0, wrap) +
           (1.0 - alpha) * beta * texel(level, i0, j0 + 1, wrap) +
           alpha * beta * texel(level, i0 + 1, j0 + 1, wrap);
}

TextureImage downsampleBox(const TextureImage& level) {
    requireTexels(level);
    if (level.width < 2 && level.height < 2) throw std::invalid_argument("downsampleBox: the level is already 1x1");
    TextureImage next;
    next.width = std::max(1, level.width / 2);
    next.height = std::max(1, level.height / 2);
    next.file_bits = level.file_bits;
    next.texels.resize(static_cast<std::size_t>(next.width) * static_cast<std::size_t>(next.height));
    for (int j = 0; j < next.height; ++j) {
        const int y0 = std::min(2 * j, level.height - 1), y1 = std::min(2 * j + 1, level.height - 1);
        for (int i = 0; i < next.width; ++i) {
            const int x0 = std::min(2 * i, level.width - 1), x1 = std::min(2 * i + 1, level.width - 1);
            // Summed in double and rounded to float once, as the level is stored.
            const glm::dvec4 sum = glm::dvec4(level.at(x0, y0)) + glm::dvec4(level.at(x1, y0)) +
                                   glm::dvec4(level.at(x0, y1)) + glm::dvec4(level.at(x1, y1));
            next.at(i, j) = glm::vec4(0.25 * sum);
        }
    }
    return next;
}

MipChain buildMipChain(const TextureImage& image) {
    requireTexels(image);
    MipChain chain;
    chain.levels.push_back(image);
    while (chain.levels.back().width > 1 || chain.levels.back().height > 1) {
        chain.levels.push_back(downsampleBox(chain.levels.back()));
    }
    return chain;
}

double levelOfDetail(int width, int height, const UvDerivatives& derivatives) {
    const glm::dvec2 size(width, height);
    const double rho = std::max(glm::length(derivatives.d_dx * size), glm::length(derivatives.d_dy * size));
    return std::log2(rho);
}

glm::dvec4 sampleTrilinear(const MipChain& chain, glm::dvec2 st, const UvDerivatives& derivatives, Wrap wrap) {
    if (chain.levels.empty()) throw std::invalid_argument("sampleTrilinear: the mip chain is empty");
    const TextureImage& base = chain.levels.front();
    const double lambda = levelOfDetail(base.width, base.height, derivatives);
    // NaN derivatives count as magnification: level 0.
    if (!(lambda > 0.0)) return sampleLinear(base, st, wrap);
    const auto q = static_cast<double>(chain.levels.size() - 1);
    const double d = std::min(lambda, q);
    const auto d1 = static_cast<std::size_t>(std::floor(d));
    const std::size_t d2 = std::min(d1 + 1, chain.levels.size() - 1);
    const double f = d - std::floor(d);
    const glm::dvec4 a = sampleLinear(chain.levels[d1], st, wrap);
    if (f == 0.0 || d1 == d2) return a;
    return (1.0 - f) * a + f * sampleLinear(chain.levels[d2], st, wrap);
}

glm::dvec4 sampleMap(const TextureMap& map, const MipChain& chain, glm::dvec2 uv, const UvDerivatives& derivatives) {
    if (chain.levels.empty()) throw std::invalid_argument("sampleMap: the mip chain is empty");
    const glm::dvec2 st = transformUv(map, uv);
    switch (referenceFilter(map)) {
        case Filter::Nearest: return sampleNearest(chain.levels.front(), st, map.wrap);
        case Filter::Linear: return sampleLinear(chain.levels.front(), st, map.wrap);
        case Filter::Trilinear:
            return sampleTrilinear(chain, st, {derivatives.d_dx * map.uv_scale, derivatives.d_dy * map.uv_scale},
                                   map.wrap);
    }
    return glm::dvec4(0.0);
}

}  // namespace shadelab
