// animation.cpp — see animation.h. Each frame's value is made here; applying and validating it is the
// contact sheet's planner, run as one sweep with a value per frame, so an animation and a --sweep of
// the same values give the same scenes and the same messages.
#include "shadelab/animation.h"

#include "shadelab/contact_sheet.h"
#include "shadelab/field_edit.h"
#include "shadelab/number_format.h"
#include "shadelab/preset.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <optional>
#include <regex>

namespace shadelab {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void fail(const std::string& argument, const std::string& problem) {
    throw AnimationError("--animate " + argument + ": " + problem);
}

// Splits "FROM:TO" at the one ':' outside brackets.
std::pair<std::string, std::string> splitRange(const std::string& argument, const std::string& range) {
    int depth = 0;
    std::optional<std::size_t> colon;
    for (std::size_t i = 0; i < range.size(); ++i) {
        const char c = range[i];
        if (c == '[') ++depth;
        if (c == ']') --depth;
        if (c == ':' && depth == 0) {
            if (colon) fail(argument, "expected FROM:TO with one ':' outside brackets");
            colon = i;
        }
    }
    if (!colon || *colon == 0 || *colon + 1 == range.size()) fail(argument, "expected FIELD=FROM:TO, e.g. material.shininess=5:500");
    return {range.substr(0, *colon), range.substr(*colon + 1)};
}

// A number or an array of numbers, as doubles.
std::vector<double> numbersOf(const std::string& argument, const std::string& text) {
    Json value;
    try {
        value = Json::parse(text);
    } catch (const nlohmann::json::exception&) {
        fail(argument, "\"" + text + "\" is not a number or an array of numbers");
    }
    std::vector<double> out;
    if (value.is_number()) {
        out.push_back(value.get<double>());
    } else if (value.is_array() && !value.empty()) {
        for (const Json& element : value) {
            if (!element.is_number()) fail(argument, "\"" + text + "\" holds a value that is not a number");
            out.push_back(element.get<double>());
        }
    } else {
        fail(argument, "\"" + text + "\" is not a number or an array of numbers");
    }
    for (double v : out)
        if (!std::isfinite(v)) fail(argument, "\"" + text + "\" is not finite");
    return out;
}

// Turns (x, z) about the vertical axis by `degrees`, counter-clockwise seen from above.
Json turned(const Json& vector, double degrees, const Vec3& centre) {
    const double radians = degrees * std::acos(-1.0) / 180.0;
    const double c = std::cos(radians), s = std::sin(radians);
    const double x = vector[0].get<double>() - centre.x, z = vector[2].get<double>() - centre.z;
    return Json::array({centre.x + c * x + s * z, vector[1].get<double>(), centre.z - s * x + c * z});
}

}  // namespace

std::vector<AnimationFrame> planAnimation(const Scene& base, const std::string& argument, int frames,
                                          const std::filesystem::path& base_dir, const std::string& source_name) {
    if (frames < 1 || frames > kMaxAnimationFrames) {
        fail(argument, "--frames must be in 1.." + std::to_string(kMaxAnimationFrames) + ", got " + std::to_string(frames));
    }
    const std::size_t equals = argument.find('=');
    if (equals == std::string::npos || equals == 0) fail(argument, "expected FIELD=FROM:TO, e.g. material.shininess=5:500");
    const std::string field = argument.substr(0, equals);
    const auto [from_text, to_text] = splitRange(argument, argument.substr(equals + 1));
    const std::vector<double> from = numbersOf(argument, from_text), to = numbersOf(argument, to_text);
    if (from.size() != to.size()) fail(argument, "FROM and TO must have the same number of elements");

    static const std::regex light_orbit(R"(lights\[(0|[1-9][0-9]*)\]\.orbit)");
    std::smatch match;
    const bool camera_orbit = field == "camera.orbit";
    const bool is_light_orbit = std::regex_match(field, match, light_orbit);
    const bool orbit = camera_orbit || is_light_orbit;
    if (orbit && from.size() != 1) fail(argument, "an orbit goes from one angle in degrees to another, e.g. 0:360");

    const Json root = Json::parse(presetToJson(base));
    Sweep sweep;
    sweep.argument = argument;
    std::size_t light = 0;
    if (camera_orbit) {
        sweep.field = "camera";
    } else if (is_light_orbit) {
        light = std::stoul(match[1].str());
        if (light >= base.lights.size()) {
            fail(argument, "the scene has " + std::to_string(base.lights.size()) + " light(s), numbered from 0 here");
        }
        sweep.field = "lights[" + std::to_string(light) + "]";
    } else {
        sweep.field = field;
    }
    try {
        sweep.json_pointer = fieldPathToJsonPointer(sweep.field);
    } catch (const FieldEditError& error) {
        fail(argument, error.what());
    }

    // A whole number of turns loops: leave out the last frame, which would repeat the first.
    const double span = orbit ? to[0] - from[0] : 0.0;
    const bool loops = orbit && span != 0.0 && std::fmod(std::abs(span), 360.0) == 0.0;
    for (int i = 0; i < frames; ++i) {
        const double t = frames == 1 ? 0.0 : loops ? double(i) / frames : double(i) / (frames - 1);
        std::vector<double> value(from.size());
        for (std::size_t k = 0; k < from.size(); ++k) value[k] = from[k] + t * (to[k] - from[k]);
        Json json;
        std::string label;
        if (camera_orbit) {
            json = root["camera"];
            json["eye"] = turned(json["eye"], value[0], base.camera.target);
            label = formatShort(value[0], 4) + "°";
        } else if (is_light_orbit) {
            json = root["lights"][light];
            const Light& l = base.lights[light];
            if (l.type != LightType::Directional) json["position"] = turned(json["position"], value[0], base.camera.target);
            // A spot keeps pointing the same way relative to the turn; a directional light turns.
            if (l.type != LightType::Point) json["direction"] = turned(json["direction"], value[0], Vec3{0.0, 0.0, 0.0});
            label = formatShort(value[0], 4) + "°";
        } else {
            json = value.size() == 1 ? Json(value[0]) : Json(value);
            for (std::size_t k = 0; k < value.size(); ++k) label += (k ? ", " : "") + formatShort(value[k], 4);
            if (value.size() > 1) label = "[" + label + "]";
        }
        sweep.values.push_back(json.dump());
        sweep.labels.push_back(label);
    }

    ContactSheetPlan plan;
    try {
        plan = planContactSheet(base, {sweep}, base_dir, source_name, static_cast<std::size_t>(frames));
    } catch (const ContactSheetError& error) {
        // The planner speaks of sweeps; the user asked for an animation.
        std::string message = error.what();
        if (message.rfind("--sweep ", 0) == 0) message = "--animate " + message.substr(8);
        throw AnimationError(message);
    }
    std::vector<AnimationFrame> out;
    out.reserve(plan.cells.size());
    for (std::size_t i = 0; i < plan.cells.size(); ++i) {
        AnimationFrame frame;
        frame.scene = std::move(plan.cells[i].scene);
        frame.resolved_objs = std::move(plan.cells[i].resolved_objs);
        frame.label = field + " = " + sweep.labels[i];
        out.push_back(std::move(frame));
    }
    return out;
}

}  // namespace shadelab
