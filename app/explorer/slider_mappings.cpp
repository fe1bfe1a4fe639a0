#include "slider_mappings.h"

#include "shadelab/reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shadelab::app {

double shininessToSlider(double shininess) {
    if (!(shininess > 0.0)) {
        // log(0) is -inf: report the position as "left of the track" instead of producing NaN.
        return -1.0;
    }
    return std::log(shininess / kShininessSliderMin) / std::log(kShininessSliderMax / kShininessSliderMin);
}

double sliderToShininess(double t) {
    // Guard the two ends so a slider dragged fully left or right yields exactly the advertised range
    // ends, whatever pow's last-bit rounding does.
    if (t == 0.0) return kShininessSliderMin;
    if (t == 1.0) return kShininessSliderMax;
    return kShininessSliderMin * std::pow(kShininessSliderMax / kShininessSliderMin, t);
}

bool shininessOnSlider(double shininess) {
    return shininess >= kShininessSliderMin && shininess <= kShininessSliderMax;
}

float sliderPixelX(double t, float frame_min_x, float frame_width, float grab_min_size) {
    constexpr float kGrabPadding = 2.0f;  // ImGui's hard-coded padding around the grab
    const float track = frame_width - 2.0f * kGrabPadding;
    const float grab = std::min(grab_min_size, track);
    const float usable = track - grab;
    return frame_min_x + kGrabPadding + 0.5f * grab + static_cast<float>(t) * usable;
}

ColorStrength splitColor(const Vec3& color) {
    const double strength = std::max({color.x, color.y, color.z});
    if (!(strength > 0.0)) return {Vec3{0.0}, 0.0};
    return {color / strength, strength};
}

Vec3 joinColor(const Vec3& base, double strength) { return base * strength; }

Vec3 withStrength(const Vec3& color, double strength) {
    const ColorStrength split = splitColor(color);
    if (split.strength == 0.0) return Vec3{strength};
    return joinColor(split.base, strength);
}

Vec3 withBase(const Vec3& color, const Vec3& base) {
    const ColorStrength split = splitColor(color);
    if (split.strength == 0.0) return base;
    return joinColor(base, split.strength);
}

AttenuationPlot sampleAttenuation(const Attenuation& attenuation, double max_distance, int samples) {
    if (samples < 2) throw std::invalid_argument("sampleAttenuation: need at least 2 samples, got " + std::to_string(samples));
    if (!(max_distance > 0.0)) throw std::invalid_argument("sampleAttenuation: max_distance must be > 0");
    AttenuationPlot plot;
    plot.max_distance = max_distance;
    plot.inverse_attenuation.reserve(static_cast<std::size_t>(samples));
    for (int i = 0; i < samples; ++i) {
        const double d = max_distance * i / (samples - 1);
        const double a = attenuationAt(attenuation, d);
        const float value = a > 0.0 ? static_cast<float>(1.0 / a) : 0.0f;
        plot.inverse_attenuation.push_back(value);
        plot.max_value = std::max(plot.max_value, value);
    }
    return plot;
}

double attenuationPlotRange(double object_distance) {
    return std::max(10.0, 2.0 * object_distance);
}

}  // namespace shadelab::app
