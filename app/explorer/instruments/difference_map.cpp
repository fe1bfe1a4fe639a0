#include "difference_map.h"

#include "shadelab/srgb.h"

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace shadelab::app {

namespace {

std::string sizeText(const Image& image) { return std::to_string(image.width) + "x" + std::to_string(image.height); }

void checkPixelCount(const Image& image, const char* name) {
    if (image.width < 0 || image.height < 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
        throw std::invalid_argument(std::string("differenceOf: image ") + name + " (" + sizeText(image) + ") holds " +
                                    std::to_string(image.pixels.size()) + " pixels");
    }
}

}  // namespace

DifferenceMap differenceOf(const Image& a, const Image& b) {
    checkPixelCount(a, "A");
    checkPixelCount(b, "B");
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("differenceOf: the images differ in size (A " + sizeText(a) + ", B " + sizeText(b) + ")");
    }
    DifferenceMap map;
    map.width = a.width;
    map.height = a.height;
    map.values.resize(a.pixels.size());
    if (a.pixels.empty()) return map;
    double sum = 0.0;
    long differing = 0;
    map.min = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const glm::vec4& p = a.pixels[i];
        const glm::vec4& q = b.pixels[i];
        const double d = std::max({std::abs(static_cast<double>(p.r) - q.r), std::abs(static_cast<double>(p.g) - q.g),
                                   std::abs(static_cast<double>(p.b) - q.b)});
        double value = d;
        if (!std::isfinite(d)) {
            // Counted and shown as 0 so one bad pixel cannot blow the scale away; the window reports it.
            ++map.nonfinite;
            value = 0.0;
        }
        map.values[i] = static_cast<float>(value);
        map.min = std::min(map.min, value);
        map.max = std::max(map.max, value);
        sum += value;
        differing += value > 1.0 / 255.0;
    }
    map.mean = sum / static_cast<double>(a.pixels.size());
    map.differing_fraction = static_cast<double>(differing) / static_cast<double>(a.pixels.size());
    return map;
}

glm::vec3 heatColour(double t) {
    // Control points of an inferno-like ramp; luminance increases from each point to the next.
    static constexpr std::array<std::array<float, 3>, 6> kStops{{{0.00f, 0.00f, 0.00f},
                                                                 {0.34f, 0.06f, 0.43f},
                                                                 {0.73f, 0.13f, 0.33f},
                                                                 {0.97f, 0.45f, 0.08f},
                                                                 {0.99f, 0.85f, 0.20f},
                                                                 {1.00f, 1.00f, 1.00f}}};
    const double clamped = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
    const double scaled = clamped * static_cast<double>(kStops.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(scaled), kStops.size() - 2);
    const float f = static_cast<float>(scaled - static_cast<double>(i));
    const glm::vec3 lo(kStops[i][0], kStops[i][1], kStops[i][2]);
    const glm::vec3 hi(kStops[i + 1][0], kStops[i + 1][1], kStops[i + 1][2]);
    return glm::mix(lo, hi, f);
}

std::vector<std::uint8_t> heatMapRgba(const DifferenceMap& map, double scale_max) {
    std::vector<std::uint8_t> rgba(map.values.size() * 4);
    for (std::size_t i = 0; i < map.values.size(); ++i) {
        const glm::vec3 c = heatColour(scale_max > 0.0 ? map.values[i] / scale_max : 0.0);
        for (int k = 0; k < 3; ++k) rgba[4 * i + k] = static_cast<std::uint8_t>(std::lround(c[k] * 255.0f));
        rgba[4 * i + 3] = 255;
    }
    return rgba;
}

Image heatMapImage(const DifferenceMap& map, double scale_max, bool srgb_output) {
    Image heat;
    heat.width = map.width;
    heat.height = map.height;
    heat.pixels.reserve(map.values.size());
    for (float value : map.values) {
        glm::vec3 c = heatColour(scale_max > 0.0 ? value / scale_max : 0.0);
        if (srgb_output) c = {srgbDecode(c.x), srgbDecode(c.y), srgbDecode(c.z)};
        heat.pixels.emplace_back(c, 1.0f);
    }
    return heat;
}

std::vector<glm::vec3> heatLegend(int count) {
    if (count < 2) throw std::invalid_argument("heatLegend: count must be >= 2, got " + std::to_string(count));
    std::vector<glm::vec3> colours;
    colours.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) colours.push_back(heatColour(static_cast<double>(i) / (count - 1)));
    return colours;
}

}  // namespace shadelab::app
