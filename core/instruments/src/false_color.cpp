// false_color.cpp — per-pixel n·l, 1/A(d), spot factor, microfacet D and F and normal colours from a
// rendered surface.
//
// Every quantity goes through the reference's own definitions (reference.h) so that the view and the
// probe can never disagree: the unit vectors are made exactly as reference.cpp makes them (hypot, and
// "undefined" for a zero or non-finite length), A(d) is attenuationAt and the spot factor is
// spotFactor with the scene's convention, D the model's own distribution (lighting_models.h) and F
// schlickFresnel.
#include "shadelab/std_compat.h"
#include "shadelab/false_color.h"

#include "shadelab/lighting_models.h"
#include "shadelab/number_format.h"
#include "shadelab/reference.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <functional>
#include <span>
#include <stdexcept>
#include <thread>
#include <utility>

namespace shadelab {
namespace {

std::string sizeText(const Image& image) { return std::to_string(image.width) + "x" + std::to_string(image.height); }

void checkPixelCount(const Image& image, const char* name) {
    if (image.width < 0 || image.height < 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
        throw std::invalid_argument(std::string("computeFalseColor: the ") + name + " image (" + sizeText(image) +
                                    ") holds " + std::to_string(image.pixels.size()) + " pixels");
    }
}

std::string number(double v) { return formatShort(v, 3); }

const char* conventionName(Convention convention) {
    switch (convention) {
    case Convention::Lecture: return "lecture convention";
    case Convention::OpenGL: return "classic OpenGL convention";
    case Convention::LearnOpenGL: return "LearnOpenGL convention";
    }
    return "?";
}

// Piecewise-linear interpolation through evenly spaced colour stops, t in [0, 1].
glm::vec3 ramp(std::span<const glm::vec3> stops, double t) {
    const double scaled = std::clamp(t, 0.0, 1.0) * static_cast<double>(stops.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(scaled), stops.size() - 2);
    return glm::mix(stops[i], stops[i + 1], static_cast<float>(scaled - static_cast<double>(i)));
}

// The lit half of the n·l map: black at 0 (no diffuse light), brightening through red and orange.
constexpr std::array<glm::vec3, 5> kLitStops{glm::vec3{0.00f, 0.00f, 0.00f}, glm::vec3{0.50f, 0.06f, 0.12f},
                                             glm::vec3{0.86f, 0.27f, 0.05f}, glm::vec3{0.98f, 0.65f, 0.13f},
                                             glm::vec3{1.00f, 0.97f, 0.70f}};
// The unlit half, by |n·l|: starts at a clearly visible blue, so 0- never looks like 0+.
constexpr std::array<glm::vec3, 3> kUnlitStops{glm::vec3{0.10f, 0.22f, 0.55f}, glm::vec3{0.20f, 0.45f, 0.85f},
                                               glm::vec3{0.60f, 0.85f, 1.00f}};
// Viridis at 0, 1/4, 1/2, 3/4, 1 (van der Walt and Smith's matplotlib map).
constexpr std::array<glm::vec3, 5> kSequentialStops{glm::vec3{0.267f, 0.005f, 0.329f}, glm::vec3{0.229f, 0.322f, 0.546f},
                                                    glm::vec3{0.128f, 0.567f, 0.551f}, glm::vec3{0.369f, 0.789f, 0.383f},
                                                    glm::vec3{0.993f, 0.906f, 0.144f}};

struct Stats {
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
    void add(double v) {
        min = std::min(min, v);
        max = std::max(max, v);
    }
    bool any() const { return min <= max; }
};

}  // namespace

const char* toString(FalseColorView view) {
    switch (view) {
    case FalseColorView::NDotL: return "n-dot-l";
    case FalseColorView::Attenuation: return "attenuation";
    case FalseColorView::Spot: return "spot";
    case FalseColorView::Normal: return "normal";
    case FalseColorView::Uv: return "uv";
    case FalseColorView::Texture: return "texture";
    case FalseColorView::Distribution: return "distribution";
    case FalseColorView::Fresnel: return "fresnel";
    }
    return "?";
}

std::string falseColorViewNames(const std::string& separator, const std::string& last_separator) {
    std::string names;
    for (std::size_t k = 0; k < kFalseColorViews.size(); ++k) {
        if (k > 0) names += k + 1 == kFalseColorViews.size() ? last_separator : separator;
        names += toString(kFalseColorViews[k]);
    }
    return names;
}

bool parse(const std::string& name, FalseColorView& out) {
    for (FalseColorView view : kFalseColorViews) {
        if (name == toString(view)) {
            out = view;
            return true;
        }
    }
    return false;
}

const char* label(FalseColorView view) {
    switch (view) {
    case FalseColorView::NDotL: return "n·l";
    case FalseColorView::Attenuation: return "attenuation 1/A(d)";
    case FalseColorView::Spot: return "spot factor";
    case FalseColorView::Normal: return "normal as colour";
    case FalseColorView::Uv: return "uv as colour";
    case FalseColorView::Texture: return "texture (unlit)";
    case FalseColorView::Distribution: return "distribution D";
    case FalseColorView::Fresnel: return "Fresnel F (mean of RGB)";
    }
    return "?";
}

bool usesLight(FalseColorView view) {
    return view == FalseColorView::NDotL || view == FalseColorView::Attenuation || view == FalseColorView::Spot ||
           view == FalseColorView::Distribution || view == FalseColorView::Fresnel;
}

namespace {
bool isMicrofacetView(FalseColorView view) {
    return view == FalseColorView::Distribution || view == FalseColorView::Fresnel;
}
}  // namespace

bool usesMaps(FalseColorView view) { return view == FalseColorView::Uv || view == FalseColorView::Texture; }

FalseColorField computeFalseColor(const Scene& scene, FalseColorView view, int light_index,
                                  const Image& relative_position, const Image& normal, const Vec3& eye,
                                  const Image* polygon) {
    checkPixelCount(relative_position, "position");
    checkPixelCount(normal, "normal");
    if (relative_position.width != normal.width || relative_position.height != normal.height) {
        throw std::invalid_argument("computeFalseColor: the position (" + sizeText(relative_position) + ") and normal (" +
                                    sizeText(normal) + ") images differ in size");
    }
    if (polygon && (polygon->width != normal.width || polygon->height != normal.height || polygon->pixels.size() != normal.pixels.size())) {
        throw std::invalid_argument("computeFalseColor: the polygon (" + sizeText(*polygon) + ") and normal (" +
                                    sizeText(normal) + ") images differ in size");
    }
    if (usesMaps(view)) {
        throw std::invalid_argument(std::string("computeFalseColor: the ") + label(view) +
                                    " view reads the uv image and the maps: use computeMapFalseColor");
    }
    if (usesLight(view) && (light_index < 0 || static_cast<std::size_t>(light_index) >= scene.lights.size())) {
        throw std::invalid_argument(std::string("computeFalseColor: the ") + label(view) + " view needs a light, and " +
                                    "light index " + std::to_string(light_index) + " is not one of the scene's " +
                                    std::to_string(scene.lights.size()) + " light(s)");
    }

    FalseColorField field;
    field.view = view;
    field.light = usesLight(view) ? light_index : -1;
    field.width = relative_position.width;
    field.height = relative_position.height;
    const std::size_t count = relative_position.pixels.size();
    field.states.assign(count, PixelState::Background);
    if (view == FalseColorView::Normal) field.normals.assign(count, Vec3{0.0});
    else field.values.assign(count, 0.0);

    const Light* light = usesLight(view) ? &scene.lights[static_cast<std::size_t>(light_index)] : nullptr;
    const std::string light_name = light ? "light " + std::to_string(light_index + 1) : std::string();
    const LightingModelInfo& model = info(scene.model);
    if (light) {
        if (isMicrofacetView(view) && !model.microfacet) {
            field.applies = false;
            field.message = std::string(model.name) + " is not a microfacet model: it has no " +
                            (view == FalseColorView::Distribution ? "distribution D" : "Fresnel factor F");
        } else if (view == FalseColorView::Attenuation && light->type == LightType::Directional) {
            field.applies = false;
            field.message = light_name + " is directional: no attenuation (directional)";
        } else if (view == FalseColorView::Spot && light->type != LightType::Spot) {
            field.applies = false;
            field.message = light_name + " is a " + toString(light->type) + " light: it has no spot factor";
        } else if (light->type == LightType::Directional && !directionOf(light->direction).defined) {
            // A zero direction is refused by the preset loader; the reference drops such a light.
            field.applies = false;
            field.message = light_name + " has no direction (zero vector): nothing to show";
        } else if (!light->enabled) {
            field.message = light_name + " is switched off: it adds nothing (shown as if it were on)";
        }
    }
    // A directional light's l is the same at every point, and a spot light's cone too.
    const Direction directional_l =
        light && light->type == LightType::Directional ? directionOf(-light->direction) : Direction{};
    const SpotCone cone = light ? spotConeOf(*light, scene.options.convention) : SpotCone{};
    const auto materialOf = [&](std::size_t i) -> const Material& {
        const double id = polygon ? polygon->pixels[i].y : 0.0;
        if (id >= 1.0 && id <= static_cast<double>(scene.objects.size()))
            return scene.objects[static_cast<std::size_t>(id) - 1].material;
        return firstMaterial(scene);
    };

    // Each pixel is independent: the picture is cut into bands evaluated on their own threads (a
    // spot factor costs a few cosines and a pow per pixel), each with its own statistics, merged after.
    struct BandStats {
        Stats values, attenuations, distances;
    };
    const auto evaluate = [&](std::size_t begin, std::size_t end, BandStats& stats) {
        for (std::size_t i = begin; i < end; ++i) {
            const glm::vec4& rel = relative_position.pixels[i];
            if (!(rel.a > 0.5f)) continue;  // background
            PixelState& state = field.states[i];
            state = PixelState::Undefined;
            if (!field.applies) continue;
            const Vec3 position = eye + Vec3(rel.x, rel.y, rel.z);
            const glm::vec4& nrm = normal.pixels[i];
            const Direction n = directionOf(Vec3(nrm.x, nrm.y, nrm.z));

            if (view == FalseColorView::Normal) {
                if (!n.defined) continue;
                field.normals[i] = n.unit;
                state = PixelState::Value;
                continue;
            }
            // l and d as evaluateLight in reference.cpp makes them.
            Direction l = directional_l;
            if (light->type != LightType::Directional) l = directionOf(light->position - position);

            double value = 0.0;
            switch (view) {
            case FalseColorView::NDotL:
                if (!n.defined || !l.defined) continue;  // zero normal, or the light on the point
                value = glm::dot(n.unit, l.unit);
                break;
            case FalseColorView::Attenuation: {
                // d = 0 is fine here (A(0) = a), though l is undefined there; only a distance that
                // overflowed has no value. The same hypot as the reference's, so d is its d_p.
                const Vec3 to_light = light->position - position;
                const double d = l.defined ? l.length : std::hypot(to_light.x, to_light.y, to_light.z);
                if (!std::isfinite(d)) continue;
                const double a = attenuationAt(light->attenuation, d);
                if (!(a > 0.0) || !std::isfinite(a) || !std::isfinite(1.0 / a)) continue;  // invalid scene
                value = 1.0 / a;
                stats.attenuations.add(a);
                stats.distances.add(d);
                break;
            }
            case FalseColorView::Spot:
                if (!l.defined) continue;  // the light on the point: no direction to compare with the axis
                value = spotFactor(cone, -l.unit);  // the reference's spotFactor, its cone computed once
                break;
            case FalseColorView::Distribution:
            case FalseColorView::Fresnel: {
                if (!n.defined || !l.defined) continue;
                const Vec3 v = viewVector(scene, position, eye);
                const Direction h = directionOf(l.unit + v);  // the half vector as the reference makes it
                if (!h.defined) continue;                     // l = -v, or v undefined
                const Material& material = materialOf(i);
                if (view == FalseColorView::Fresnel) {
                    const Vec3 f = schlickFresnel(material.specular, glm::dot(v, h.unit));
                    value = (f.x + f.y + f.z) / 3.0;
                } else {
                    const double alpha = material.roughness * material.roughness;
                    if (!(alpha > 0.0) || !std::isfinite(alpha)) continue;  // an invalid roughness has no lobe
                    value = model.microfacet->distribution(glm::dot(n.unit, h.unit), alpha);
                }
                break;
            }
            case FalseColorView::Normal:
            case FalseColorView::Uv:
            case FalseColorView::Texture: break;
            }
            if (!std::isfinite(value)) continue;
            field.values[i] = value;
            stats.values.add(value);
            state = PixelState::Value;
        }
    };
    constexpr std::size_t kPixelsPerBand = 1u << 16;
    const std::size_t bands = std::clamp<std::size_t>(count / kPixelsPerBand, 1,
                                                      std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 8));
    std::vector<BandStats> band_stats(bands);
    {
        std::vector<std_compat::JoiningThread> workers;
        for (std::size_t b = 1; b < bands; ++b)
            workers.emplace_back(evaluate, count * b / bands, count * (b + 1) / bands, std::ref(band_stats[b]));
        evaluate(0, count / bands, band_stats[0]);
    }  // the workers join here
    Stats values, attenuations, distances;
    for (const BandStats& band : band_stats) {
        for (auto [total, part] : {std::pair{&values, &band.values}, std::pair{&attenuations, &band.attenuations},
                                   std::pair{&distances, &band.distances}}) {
            if (part->any()) {
                total->add(part->min);
                total->add(part->max);
            }
        }
    }
    for (PixelState s : field.states) {
        field.covered += s != PixelState::Background;
        field.undefined += s == PixelState::Undefined;
    }
    if (values.any()) {
        field.min = values.min;
        field.max = values.max;
    }
    if (attenuations.any()) {
        field.attenuation_min = attenuations.min;
        field.attenuation_max = attenuations.max;
        field.distance_min = distances.min;
        field.distance_max = distances.max;
    }
    return field;
}

bool sameSurfaceGeometry(const Scene& a, const Scene& b) {
    if (a.objects.size() != b.objects.size()) return false;
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
        const Material& ma = a.objects[i].material;
        const Material& mb = b.objects[i].material;
        if (a.objects[i].mesh != b.objects[i].mesh || a.objects[i].transform != b.objects[i].transform) return false;
        // The uv image is read back only for objects with a map.
        if (ma.diffuse_map.has_value() != mb.diffuse_map.has_value() ||
            ma.specular_map.has_value() != mb.specular_map.has_value())
            return false;
    }
    return a.camera == b.camera && a.shading == b.shading;
}

// ---- colours ------------------------------------------------------------------------------------

glm::vec3 nDotLColour(double n_dot_l) {
    if (std::isnan(n_dot_l)) return kNoDataColour;
    if (n_dot_l >= 0.0) return ramp(kLitStops, n_dot_l);
    return ramp(kUnlitStops, -n_dot_l);
}

glm::vec3 sequentialColour(double t) {
    if (std::isnan(t)) return kNoDataColour;
    return ramp(kSequentialStops, t);
}

glm::vec3 normalColour(const Vec3& unit_normal) {
    const glm::dvec3 c = glm::clamp(unit_normal * 0.5 + 0.5, 0.0, 1.0);
    return glm::vec3(c);
}

double scaleTop(const FalseColorField& field) {
    switch (field.view) {
    case FalseColorView::NDotL:
    case FalseColorView::Spot:
    case FalseColorView::Fresnel: return 1.0;
    case FalseColorView::Attenuation:
    case FalseColorView::Distribution: return field.max > 0.0 ? field.max : 1.0;
    case FalseColorView::Normal:
    case FalseColorView::Uv:
    case FalseColorView::Texture: return 0.0;
    }
    return 1.0;
}

glm::vec3 pixelColour(const FalseColorField& field, std::size_t i) {
    if (field.states.at(i) != PixelState::Value) return kNoDataColour;
    switch (field.view) {
    case FalseColorView::NDotL: return nDotLColour(field.values[i]);
    case FalseColorView::Attenuation:
    case FalseColorView::Distribution: return sequentialColour(field.values[i] / scaleTop(field));
    case FalseColorView::Spot:
    case FalseColorView::Fresnel: return sequentialColour(field.values[i]);
    case FalseColorView::Normal: return normalColour(field.normals[i]);
    case FalseColorView::Uv:
    case FalseColorView::Texture: return field.colours[i];
    }
    return kNoDataColour;
}

std::vector<std::uint8_t> falseColorRgba(const FalseColorField& field) {
    std::vector<std::uint8_t> rgba(field.states.size() * 4);
    for (std::size_t i = 0; i < field.states.size(); ++i) {
        const glm::vec3 c = pixelColour(field, i);
        for (int k = 0; k < 3; ++k) rgba[4 * i + k] = static_cast<std::uint8_t>(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
        rgba[4 * i + 3] = 255;
    }
    return rgba;
}

Image falseColorImage(const FalseColorField& field) {
    Image image;
    image.width = field.width;
    image.height = field.height;
    image.pixels.resize(field.states.size());
    for (std::size_t i = 0; i < field.states.size(); ++i)
        image.pixels[i] = glm::vec4(pixelColour(field, i), field.states[i] == PixelState::Value ? 1.0f : 0.0f);
    return image;
}

// ---- the labelled scale -------------------------------------------------------------------------

FalseColorLegend falseColorLegend(const Scene& scene, const FalseColorField& field, int bar_colours) {
    if (bar_colours < 2)
        throw std::invalid_argument("falseColorLegend: bar_colours must be >= 2, got " + std::to_string(bar_colours));
    FalseColorLegend legend;
    const Light* light = field.light >= 0 && static_cast<std::size_t>(field.light) < scene.lights.size()
                             ? &scene.lights[static_cast<std::size_t>(field.light)]
                             : nullptr;
    const std::string light_part =
        light ? ", light " + std::to_string(field.light + 1) + " (" + toString(light->type) + ")" : std::string();
    const auto fill_bar = [&](auto colour_at) {
        for (int i = 0; i < bar_colours; ++i) legend.bar.push_back(colour_at(static_cast<double>(i) / (bar_colours - 1)));
    };
    if (!field.message.empty()) legend.lines.push_back(field.message);
    const bool has_values = field.covered > field.undefined;
    if (!field.applies) {
        // Nothing is mapped, so no scale: the title and why.
        legend.title = std::string(label(field.view)) + light_part;
        return legend;
    }
    switch (field.view) {
    case FalseColorView::NDotL:
        legend.title = "n·l" + light_part;
        fill_bar([](double t) { return nDotLColour(2.0 * t - 1.0); });
        legend.ticks = {{0.0, "-1"}, {0.5, "0"}, {1.0, "1"}};
        if (has_values) legend.lines.push_back("min " + number(field.min) + "   max " + number(field.max));
        legend.lines.push_back("blue: n·l < 0, the unlit side");
        break;
    case FalseColorView::Attenuation: {
        legend.title = std::string(label(field.view)) + light_part;
        const double top = scaleTop(field);
        fill_bar([](double t) { return sequentialColour(t); });
        legend.ticks = {{0.0, "0"}, {0.5, number(0.5 * top)}, {1.0, number(top)}};
        if (field.applies && light) {
            const Attenuation& c = light->attenuation;
            legend.lines.push_back("A(d) = " + number(c.constant) + " + " + number(c.linear) + "·d + " + number(c.quadratic) +
                                   "·d²");
            if (has_values) {
                legend.lines.push_back("1/A(d) " + number(field.min) + " .. " + number(field.max));
                legend.lines.push_back("A(d) " + number(field.attenuation_min) + " .. " + number(field.attenuation_max) +
                                       "   d " + number(field.distance_min) + " .. " + number(field.distance_max));
            }
            if (c.isConstantOne()) legend.lines.push_back("A(d) = 1: this light does not fall off");
        }
        break;
    }
    case FalseColorView::Spot:
        legend.title = "spot factor" + light_part;
        fill_bar([](double t) { return sequentialColour(t); });
        legend.ticks = {{0.0, "0"}, {0.5, "0.5"}, {1.0, "1"}};
        if (field.applies && light) {
            if (has_values) legend.lines.push_back("min " + number(field.min) + "   max " + number(field.max));
            std::string cone = "cutoff " + number(light->cutoff_deg) + "°";
            if (scene.options.convention != Convention::LearnOpenGL) cone += ", exponent " + number(light->exponent);
            if (scene.options.convention != Convention::OpenGL) cone += ", soft edge " + number(light->soft_edge_deg) + "°";
            legend.lines.push_back(cone + " (" + conventionName(scene.options.convention) + ")");
        }
        break;
    case FalseColorView::Distribution: {
        legend.title = std::string(label(field.view)) + " (" + info(scene.model).microfacet->distribution_name + ")" + light_part;
        const double top = scaleTop(field);
        fill_bar([](double t) { return sequentialColour(t); });
        legend.ticks = {{0.0, "0"}, {0.5, number(0.5 * top)}, {1.0, number(top)}};
        if (has_values) legend.lines.push_back("min " + number(field.min) + "   max " + number(field.max) + " per sr");
        if (scene.objects.size() <= 1) {
            const double alpha = firstMaterial(scene).roughness * firstMaterial(scene).roughness;
            legend.lines.push_back("peak 1/(π α²) = " + number(1.0 / (std::numbers::pi * alpha * alpha)) +
                                   " at n·h = 1 (α = " + number(alpha) + ")");
        } else {
            legend.lines.push_back("α = r² of each object; peak 1/(π α²) at n·h = 1");
        }
        break;
    }
    case FalseColorView::Fresnel:
        legend.title = std::string(label(field.view)) + light_part;
        fill_bar([](double t) { return sequentialColour(t); });
        legend.ticks = {{0.0, "0"}, {0.5, "0.5"}, {1.0, "1"}};
        if (has_values) legend.lines.push_back("min " + number(field.min) + "   max " + number(field.max));
        legend.lines.push_back("F = F0 + (1 − F0)(1 − v·h)^5, F0 = k_s (no map)");
        break;
    case FalseColorView::Normal:
        legend.title = "normal as colour: n·0.5 + 0.5";
        legend.swatches = {{normalColour(Vec3(1, 0, 0)), "+x"}, {normalColour(Vec3(-1, 0, 0)), "-x"},
                           {normalColour(Vec3(0, 1, 0)), "+y"}, {normalColour(Vec3(0, -1, 0)), "-y"},
                           {normalColour(Vec3(0, 0, 1)), "+z"}, {normalColour(Vec3(0, 0, -1)), "-z"}};
        legend.lines.push_back("x→R y→G z→B (world space, unit length)");
        break;
    case FalseColorView::Uv:
        legend.title = "uv as colour: (fract u, fract v, 0)";
        legend.swatches = {{glm::vec3(0.0f, 0.0f, 0.0f), "(0,0)"}, {glm::vec3(1.0f, 0.0f, 0.0f), "(1,0)"},
                           {glm::vec3(0.0f, 1.0f, 0.0f), "(0,1)"}, {glm::vec3(1.0f, 1.0f, 0.0f), "(1,1)"}};
        legend.lines.push_back("u→R v→G: the mesh uv, before uv_scale and uv_offset");
        legend.lines.push_back("fract: repeating uvs wrap to 0..1");
        if (has_values)
            legend.lines.push_back("u " + number(field.uv_min.x) + " .. " + number(field.uv_max.x) + "   v " +
                                   number(field.uv_min.y) + " .. " + number(field.uv_max.y));
        break;
    case FalseColorView::Texture:
        legend.title = "texture: the diffuse texel, unlit";
        legend.lines.push_back("with the map's uv_scale, uv_offset, wrap, filter");
        legend.lines.push_back("sRGB-encoded, as the file holds it");
        break;
    }
    if (field.undefined > 0 && usesMaps(field.view)) {
        legend.lines.push_back(std::to_string(field.undefined) + " pixel(s) grey (0.35): " +
                               (field.view == FalseColorView::Uv ? "no uv read back (an object without maps)"
                                                                 : "no diffuse map on the object"));
    } else if (field.undefined > 0 && field.applies) {
        legend.lines.push_back(std::to_string(field.undefined) + " pixel(s) without a value (grey): " +
                               (field.view == FalseColorView::Attenuation ? "A(d) not positive"
                                : field.view == FalseColorView::Spot  ? "the light on the point"
                                : isMicrofacetView(field.view)        ? "zero normal, or no half vector (l = -v)"
                                                                      : "zero normal or the light on the point"));
    }
    return legend;
}

Image falseColorPicture(const FalseColorField& field, const FalseColorLegend& legend, const Font& font, float pixel_height) {
    const Image picture = falseColorImage(field);
    const int pad = std::max(4, static_cast<int>(std::lround(pixel_height * 0.45f)));
    const int line = font.measureText("Ag", pixel_height).line_height;
    const int bar_h = std::max(6, static_cast<int>(std::lround(pixel_height * 0.9f)));
    const bool has_bar = !legend.bar.empty();
    const bool has_swatches = !legend.swatches.empty();
    int strip = pad + line + pad / 2;                    // the title
    if (has_bar) strip += bar_h + 2 + line;              // the bar and its numbers
    if (has_swatches) strip += std::max(bar_h, line) + 2;
    strip += static_cast<int>(legend.lines.size()) * line + pad;

    Image out;
    out.width = picture.width;
    out.height = picture.height + strip;
    out.pixels.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height),
                      glm::vec4(0.12f, 0.12f, 0.13f, 1.0f));
    for (int y = 0; y < picture.height; ++y)
        for (int x = 0; x < picture.width; ++x) out.at(x, y) = glm::vec4(glm::vec3(picture.at(x, y)), 1.0f);

    const glm::vec3 text{0.92f, 0.92f, 0.92f};
    int y = picture.height + pad;
    font.drawText(out, pad, y, legend.title, pixel_height, text);
    y += line + pad / 2;
    const int bar_w = std::max(1, out.width - 2 * pad);
    if (has_bar) {
        for (int x = 0; x < bar_w; ++x) {
            // The bar's colour list sampled at this column, so the bar shows what the map does.
            const double t = bar_w > 1 ? static_cast<double>(x) / (bar_w - 1) : 0.0;
            const std::size_t k = std::min(legend.bar.size() - 1, static_cast<std::size_t>(std::lround(t * (legend.bar.size() - 1))));
            for (int row = 0; row < bar_h && y + row < out.height; ++row)
                if (pad + x < out.width) out.at(pad + x, y + row) = glm::vec4(legend.bar[k], 1.0f);
        }
        y += bar_h + 2;
        for (const LegendTick& tick : legend.ticks) {
            const int w = font.measureText(tick.text, pixel_height).width;
            const int x = pad + static_cast<int>(std::lround(tick.at * bar_w - tick.at * w));
            font.drawText(out, x, y, tick.text, pixel_height, text);
        }
        y += line;
    }
    if (has_swatches) {
        int x = pad;
        for (const LegendSwatch& s : legend.swatches) {
            for (int row = 0; row < bar_h; ++row)
                for (int col = 0; col < bar_h; ++col)
                    if (x + col < out.width && y + row < out.height) out.at(x + col, y + row) = glm::vec4(s.colour, 1.0f);
            x += bar_h + 3;
            x += font.drawText(out, x, y + (bar_h - line) / 2, s.text, pixel_height, text).width + pad;
        }
        y += std::max(bar_h, line) + 2;
    }
    for (const std::string& l : legend.lines) {
        font.drawText(out, pad, y, l, pixel_height, text);
        y += line;
    }
    return out;
}

}  // namespace shadelab
