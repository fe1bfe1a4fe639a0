// false_color_maps.cpp — the uv and texture false-colour views (false_color.h, computeMapFalseColor).
//
// The texel is sampled with the reference's own sampler (sampleMap), so the texture view shows the
// D that the reference and the probe multiply k_a and k_d by.
#include "shadelab/false_color.h"

#include "shadelab/srgb.h"
#include "shadelab/texture_sampler.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace shadelab {
namespace {

bool sameSize(const Image& a, const Image& b) { return a.width == b.width && a.height == b.height; }

void checkImage(const Image& image, const char* name) {
    if (image.width < 0 || image.height < 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
        throw std::invalid_argument(std::string("computeMapFalseColor: the ") + name + " image (" +
                                    std::to_string(image.width) + "x" + std::to_string(image.height) + ") holds " +
                                    std::to_string(image.pixels.size()) + " pixels");
    }
}

// The fractional part in [0, 1): fract(1) = 0, as GL_REPEAT sees it.
double fract(double x) { return x - std::floor(x); }

}  // namespace

FalseColorField computeMapFalseColor(const Scene& scene, FalseColorView view, const Image& relative_position,
                                     const Image& uv, const Image& polygon, std::span<const MaterialMaps> maps) {
    if (!usesMaps(view))
        throw std::invalid_argument(std::string("computeMapFalseColor: the ") + label(view) +
                                    " view is not a map view: use computeFalseColor");
    checkImage(relative_position, "position");
    checkImage(uv, "uv");
    checkImage(polygon, "polygon");
    if (!sameSize(relative_position, uv) || !sameSize(relative_position, polygon))
        throw std::invalid_argument("computeMapFalseColor: the position, uv and polygon images differ in size");

    FalseColorField field;
    field.view = view;
    field.light = -1;
    field.width = relative_position.width;
    field.height = relative_position.height;
    const std::size_t count = relative_position.pixels.size();
    field.states.assign(count, PixelState::Background);
    field.colours.assign(count, kNoDataColour);

    const int w = field.width;
    const int h = field.height;
    // The object at pixel (x, y), or -1 for background or a pixel without a uv.
    const auto objectAt = [&](int x, int y) -> int {
        const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
        if (!(relative_position.pixels[i].a > 0.5f) || !(uv.pixels[i].a > 0.5f)) return -1;
        return static_cast<int>(polygon.pixels[i].y) - 1;
    };
    const auto uvAt = [&](int x, int y) {
        const glm::vec4& p = uv.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
        return glm::dvec2(p.x, p.y);
    };
    // d(uv)/d(pixel) along one axis: the central difference where both neighbours are the same object,
    // one-sided where only one is, 0 where neither is.
    const auto derivative = [&](int x, int y, int dx, int dy, int object) {
        const bool ahead = x + dx < w && y + dy < h && objectAt(x + dx, y + dy) == object;
        const bool behind = x - dx >= 0 && y - dy >= 0 && objectAt(x - dx, y - dy) == object;
        if (ahead && behind) return (uvAt(x + dx, y + dy) - uvAt(x - dx, y - dy)) * 0.5;
        if (ahead) return uvAt(x + dx, y + dy) - uvAt(x, y);
        if (behind) return uvAt(x, y) - uvAt(x - dx, y - dy);
        return glm::dvec2(0.0);
    };

    glm::dvec2 lo(std::numeric_limits<double>::infinity());
    glm::dvec2 hi(-std::numeric_limits<double>::infinity());
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
            if (!(relative_position.pixels[i].a > 0.5f)) continue;  // background
            field.states[i] = PixelState::Undefined;
            const int object = objectAt(x, y);
            if (object < 0 || static_cast<std::size_t>(object) >= scene.objects.size()) continue;  // no uv read back
            const glm::dvec2 at = uvAt(x, y);
            if (!std::isfinite(at.x) || !std::isfinite(at.y)) continue;
            if (view == FalseColorView::Uv) {
                field.colours[i] = glm::vec3(static_cast<float>(fract(at.x)), static_cast<float>(fract(at.y)), 0.0f);
                lo = glm::min(lo, at);
                hi = glm::max(hi, at);
            } else {
                const Material& material = scene.objects[static_cast<std::size_t>(object)].material;
                const std::size_t k = static_cast<std::size_t>(object);
                if (!material.diffuse_map || k >= maps.size() || !maps[k].diffuse) continue;
                UvDerivatives derivatives;
                if (referenceFilter(*material.diffuse_map) == Filter::Trilinear) {
                    // Image rows run top to bottom; the screen's y derivative is taken as the rows run,
                    // which only flips its sign: the level of detail uses its length.
                    derivatives.d_dx = derivative(x, y, 1, 0, object);
                    derivatives.d_dy = derivative(x, y, 0, 1, object);
                }
                const glm::dvec4 texel = sampleMap(*material.diffuse_map, *maps[k].diffuse, at, derivatives);
                field.colours[i] = glm::vec3(static_cast<float>(srgbEncode(std::clamp(texel.r, 0.0, 1.0))),
                                             static_cast<float>(srgbEncode(std::clamp(texel.g, 0.0, 1.0))),
                                             static_cast<float>(srgbEncode(std::clamp(texel.b, 0.0, 1.0))));
            }
            field.states[i] = PixelState::Value;
        }
    }
    for (PixelState s : field.states) {
        field.covered += s != PixelState::Background;
        field.undefined += s == PixelState::Undefined;
    }
    if (lo.x <= hi.x) {
        field.uv_min = lo;
        field.uv_max = hi;
    }
    return field;
}

}  // namespace shadelab
