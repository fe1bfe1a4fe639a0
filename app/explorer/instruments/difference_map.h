// difference_map.h — |A − B| between two renders, as numbers and as a heat map (no ImGui, no GL).
//
// The compare view renders scene A and scene B offscreen at the same size (Renderer::renderImage,
// linear unclamped RGB) and shows where they differ. Per pixel the difference is the largest channel
// of |A − B| — the same measure as the probe's "largest difference" — in linear colour units (1 is
// full white). Alpha (coverage) is not compared: a background pixel holds the scene's background
// colour in both images.
#pragma once

#include "shadelab/image.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace shadelab::app {

struct DifferenceMap {
    int width = 0, height = 0;
    std::vector<float> values;  // width*height, top row first: max over RGB of |A − B|
    double min = 0.0;           // smallest and largest value (0 and 0 for identical images)
    double max = 0.0;
    double mean = 0.0;
    double differing_fraction = 0.0;  // share of pixels whose value exceeds 1/255 (visible in 8 bits)
    int nonfinite = 0;          // pixels where either image held NaN or infinity (value set to 0)
};

// Throws std::invalid_argument when the sizes differ or an image's pixel count is not width*height.
DifferenceMap differenceOf(const Image& a, const Image& b);

// The heat colour map, from black (t = 0) through purple, red, orange and yellow to white (t = 1):
// brightness rises monotonically, so it reads in grey too. t outside [0, 1] (including NaN) shows
// as the nearest end: this is a display mapping, not an edit of any value.
glm::vec3 heatColour(double t);

// The map as 8-bit RGBA (opaque), value / scale_max through heatColour. scale_max <= 0 (identical
// images) paints everything black.
std::vector<std::uint8_t> heatMapRgba(const DifferenceMap& map, double scale_max);

// The map as a linear picture for writePng: heatColour(value / scale_max) per pixel, opaque. The heat
// colours are display values; with `srgb_output` (writePng then encodes the file to sRGB) they are
// decoded first (shadelab/srgb.h), so the file shows the colours of the on-screen map.
Image heatMapImage(const DifferenceMap& map, double scale_max, bool srgb_output);

// `count` colours of the legend bar, evenly from t = 0 to t = 1 (count >= 2).
std::vector<glm::vec3> heatLegend(int count);

}  // namespace shadelab::app
