// slider_mappings.h — how the explorer's widgets map onto Scene values (no ImGui, no GL).
//
// Everything here is a pure function so it can be unit tested without a window:
//   * the logarithmic shininess slider (slider position t in [0,1] <-> shininess in [1, 1000]);
//   * where a value lands, in pixels, on an ImGui slider (to draw the lecture's plastic and metal
//     bands under the shininess slider);
//   * "colour + strength" editing of an RGB value that may exceed 1 (material colours, light
//     intensities): the picker edits a base colour in [0,1], the strength scales it;
//   * samples of the attenuation curve 1/A(d) for the lights panel (A(d) comes from the core's
//     shadelab::attenuationAt, so no lighting formula is repeated here).
#pragma once

#include "shadelab/scene.h"

#include <vector>

namespace shadelab::app {

// The shininess slider's range (the lecture: plastics 5-10, metals 100-200; 1000 is very glossy).
inline constexpr double kShininessSliderMin = 1.0;
inline constexpr double kShininessSliderMax = 1000.0;

// Shininess -> slider position t = log(s / min) / log(max / min). Values outside [min, max] map to
// t outside [0, 1] (the caller decides how to show them; nothing is clamped here).
double shininessToSlider(double shininess);
// Slider position -> shininess = min * (max / min)^t. Exact inverse of shininessToSlider.
double sliderToShininess(double t);
// True when `shininess` can be shown on the slider without leaving its range.
bool shininessOnSlider(double shininess);

// Horizontal pixel position of slider position t (0..1) on an ImGui 1.86 float slider whose frame
// starts at `frame_min_x` and is `frame_width` pixels wide. ImGui keeps a 2 px padding on each side
// and centres the grab (style.GrabMinSize wide for float sliders) on the value, so the usable track is
// [min_x + 2 + grab/2, max_x - 2 - grab/2] (imgui_widgets.cpp, SliderBehaviorT).
float sliderPixelX(double t, float frame_min_x, float frame_width, float grab_min_size);

// An RGB value split into a base colour (max component 1, or all 0) and a non-negative strength.
struct ColorStrength {
    Vec3 base{0.0};
    double strength = 0.0;
};
// strength = max(r, g, b) (0 for black), base = colour / strength. Requires non-negative components.
ColorStrength splitColor(const Vec3& color);
// base * strength.
Vec3 joinColor(const Vec3& base, double strength);
// The colour with its strength changed and its hue kept. A black colour has no hue: it becomes grey
// (strength, strength, strength).
Vec3 withStrength(const Vec3& color, double strength);
// The colour with its base changed and its strength kept. A black colour has no strength to keep: the
// base itself becomes the colour (so picking a colour on a black swatch does something visible).
Vec3 withBase(const Vec3& color, const Vec3& base);

// The attenuation plot: 1/A(d) sampled at `samples` evenly spaced distances from 0 to max_distance
// (inclusive). A(d) <= 0 (only possible for an invalid Attenuation) gives 0 at that sample.
struct AttenuationPlot {
    double max_distance = 0.0;
    std::vector<float> inverse_attenuation;  // 1/A(d_i), d_i = i * max_distance / (samples - 1)
    float max_value = 0.0f;                  // the largest sample (the plot's top)
};
AttenuationPlot sampleAttenuation(const Attenuation& attenuation, double max_distance, int samples);
// The distance range the plot shows for an object at `object_distance`: at least 10 scene units and
// at least twice the object's distance, so the marker sits inside the plot.
double attenuationPlotRange(double object_distance);

}  // namespace shadelab::app
