// challenge.cpp — challenge targets, the student's starting scene and the score.
#include "shadelab/challenge.h"

#include "shadelab/code_export.h"
#include "shadelab/preset.h"
#include "shadelab/reference.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

namespace shadelab {

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

const std::vector<std::string>& defaultHidden() {
    static const std::vector<std::string> hidden{"material"};
    return hidden;
}

std::string vec(const Vec3& v) {
    return "[" + exportNumber(v.x) + ", " + exportNumber(v.y) + ", " + exportNumber(v.z) + "]";
}

// A hideable field, parsed: the name without the light index, and the index for per-light fields.
struct HiddenField {
    std::string name;        // "material.shininess", "lights.color", ...
    std::size_t light = 0;   // for "lights.*"
};

HiddenField parseHidden(const std::string& field, const Scene& target) {
    static const std::vector<std::string> whole{"material",         "material.ambient", "material.diffuse",
                                                "material.specular", "material.shininess", "model",
                                                "shading",          "ambient_light"};
    if (std::find(whole.begin(), whole.end(), field) != whole.end()) return {field, 0};
    static const std::regex per_light(R"(^lights\[([0-9]{1,6})\]\.(color|position|direction|attenuation)$)");
    std::smatch m;
    if (std::regex_match(field, m, per_light)) {
        const std::size_t index = std::stoul(m[1].str());
        if (index >= target.lights.size())
            throw ChallengeError(field + ": the target has " + std::to_string(target.lights.size()) + " light" +
                                 (target.lights.size() == 1 ? "" : "s"));
        return {"lights." + m[2].str(), index};
    }
    std::string list;
    for (const std::string& name : hideableFields()) list += (list.empty() ? "" : ", ") + name;
    throw ChallengeError("unknown field \"" + field + "\"; hideable: " + list);
}

std::string quoted(const Json& value) {
    std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
    return text.size() > 80 ? text.substr(0, 77) + "..." : text;
}

// Loads a target preset and checks its hidden list; `where` prefixes messages ("challenges[2]").
Challenge makeChallenge(const std::string& file, const fs::path& preset, std::string task,
                        std::vector<std::string> hidden, const std::string& where) {
    Challenge c;
    c.file = file;
    c.preset = preset;
    c.task = std::move(task);
    c.hidden = std::move(hidden);
    std::error_code ec;
    if (!fs::is_regular_file(preset, ec)) throw ChallengeError(where + "file: file not found: " + preset.string());
    try {
        LoadedPreset loaded = loadPreset(preset);
        c.target = std::move(loaded.scene);
        c.resolved = loaded.resolved();
        // The explorer resolves a relative OBJ path against its own document, which a challenge does
        // not have: carry the absolute path instead.
        for (std::size_t i = 0; i < c.target.objects.size() && i < loaded.resolved_objs.size(); ++i) {
            MeshDesc& mesh = c.target.objects[i].mesh;
            if (mesh.shape == MeshShape::Obj && !loaded.resolved_objs[i].empty()) mesh.obj_path = loaded.resolved_objs[i].string();
        }
    } catch (const PresetError& e) {
        throw ChallengeError(where + "file: " + e.what());
    }
    c.title = c.target.name;
    for (std::size_t i = 0; i < c.hidden.size(); ++i) {
        try {
            parseHidden(c.hidden[i], c.target);
        } catch (const ChallengeError& e) {
            throw ChallengeError(where + "hidden[" + std::to_string(i) + "]: " + e.what());
        }
    }
    return c;
}

}  // namespace

ChallengeScore scoreChallenge(const Image& target, const Image& attempt) {
    auto requireShape = [](const Image& image, const char* what) {
        if (image.width <= 0 || image.height <= 0 ||
            image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
            throw std::invalid_argument(std::string(what) + ": " + std::to_string(image.width) + "x" +
                                        std::to_string(image.height) + " image with " +
                                        std::to_string(image.pixels.size()) + " pixels");
    };
    requireShape(target, "target");
    requireShape(attempt, "attempt");
    if (target.width != attempt.width || target.height != attempt.height)
        throw std::invalid_argument("the attempt is " + std::to_string(attempt.width) + "x" +
                                    std::to_string(attempt.height) + " but the target is " +
                                    std::to_string(target.width) + "x" + std::to_string(target.height));
    double error = 0.0, energy = 0.0;
    bool attempt_finite = true;
    for (std::size_t i = 0; i < target.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const double t = target.pixels[i][c];
            const double a = attempt.pixels[i][c];
            if (!std::isfinite(t))
                throw std::invalid_argument("target: pixel " + std::to_string(i % target.width) + ", " +
                                            std::to_string(i / target.width) + " is not finite");
            if (!std::isfinite(a)) attempt_finite = false;
            error += (t - a) * (t - a);
            energy += t * t;
        }
    }
    const double samples = 3.0 * static_cast<double>(target.pixels.size());
    ChallengeScore result;
    result.rmse_of_black = std::sqrt(energy / samples);
    result.rmse = attempt_finite ? std::sqrt(error / samples) : std::numeric_limits<double>::infinity();
    if (!attempt_finite) return result;  // score 0
    if (result.rmse_of_black == 0.0) {
        result.score = result.rmse == 0.0 ? 100.0 : 0.0;
        return result;
    }
    // The clamp is part of the score's definition: an attempt further off than black scores 0.
    result.score = std::clamp(100.0 * (1.0 - result.rmse / result.rmse_of_black), 0.0, 100.0);
    return result;
}

double challengeScore(const Image& target, const Image& attempt) { return scoreChallenge(target, attempt).score; }

const std::vector<std::string>& hideableFields() {
    static const std::vector<std::string> fields{
        "material",      "material.ambient",  "material.diffuse",   "material.specular",   "material.shininess",
        "model",         "shading",           "ambient_light",      "lights[i].color",     "lights[i].position",
        "lights[i].direction", "lights[i].attenuation"};
    return fields;
}

Scene challengeStart(const Scene& target, const std::vector<std::string>& hidden) {
    Scene start = target;
    const Scene defaults;
    const Light default_light;
    for (std::size_t i = 0; i < hidden.size(); ++i) {
        HiddenField field;
        try {
            field = parseHidden(hidden[i], target);
        } catch (const ChallengeError& e) {
            throw ChallengeError("hidden[" + std::to_string(i) + "]: " + e.what());
        }
        const std::string& f = field.name;
        // A hidden material field is hidden on every object.
        const Material default_material;
        if (f.starts_with("material")) {
            for (Object& object : start.objects) {
                Material& m = object.material;
                if (f == "material") m = default_material;
                else if (f == "material.ambient") m.ambient = default_material.ambient;
                else if (f == "material.diffuse") m.diffuse = default_material.diffuse;
                else if (f == "material.specular") m.specular = default_material.specular;
                else if (f == "material.shininess") m.shininess = default_material.shininess;
            }
        }
        else if (f == "model") start.model = defaults.model;
        else if (f == "shading") start.shading = defaults.shading;
        else if (f == "ambient_light") start.ambient_light = defaults.ambient_light;
        else if (f == "lights.color") start.lights[field.light].color = default_light.color;
        else if (f == "lights.position") start.lights[field.light].position = default_light.position;
        else if (f == "lights.direction") start.lights[field.light].direction = default_light.direction;
        else if (f == "lights.attenuation") start.lights[field.light].attenuation = default_light.attenuation;
    }
    start.name = "Challenge: " + target.name;
    return start;
}

std::vector<std::string> revealHidden(const Scene& target, const std::vector<std::string>& hidden) {
    std::vector<std::string> lines;
    const Material& m = firstMaterial(target);
    for (const std::string& entry : hidden) {
        const HiddenField field = parseHidden(entry, target);
        const std::string& f = field.name;
        if (f == "material" || f == "material.ambient") lines.push_back("material.ambient = " + vec(m.ambient));
        if (f == "material" || f == "material.diffuse") lines.push_back("material.diffuse = " + vec(m.diffuse));
        if (f == "material" || f == "material.specular") lines.push_back("material.specular = " + vec(m.specular));
        if (f == "material" || f == "material.shininess")
            lines.push_back("material.shininess = " + exportNumber(m.shininess));
        if (f == "model") lines.push_back(std::string("model = ") + toString(target.model));
        if (f == "shading") lines.push_back(std::string("shading = ") + toString(target.shading));
        if (f == "ambient_light") lines.push_back("ambient_light = " + vec(target.ambient_light));
        if (f.rfind("lights.", 0) == 0) {
            const Light& l = target.lights[field.light];
            const std::string prefix = "lights[" + std::to_string(field.light) + "].";
            if (f == "lights.color") lines.push_back(prefix + "color = " + vec(l.color));
            if (f == "lights.position") lines.push_back(prefix + "position = " + vec(l.position));
            if (f == "lights.direction") lines.push_back(prefix + "direction = " + vec(l.direction));
            if (f == "lights.attenuation")
                lines.push_back(prefix + "attenuation = " +
                                vec(Vec3{l.attenuation.constant, l.attenuation.linear, l.attenuation.quadratic}));
        }
    }
    return lines;
}

Scene scoredAttempt(const Scene& attempt, const Scene& target) {
    Scene scored = attempt;
    scored.camera = target.camera;
    // The geometry is the target's; the materials are the attempt's, object by object.
    std::vector<Object> objects = target.objects;
    for (std::size_t i = 0; i < objects.size() && i < attempt.objects.size(); ++i)
        objects[i].material = attempt.objects[i].material;
    scored.objects = std::move(objects);
    scored.background = target.background;
    return scored;
}

std::vector<Challenge> loadChallenges(const fs::path& index_path) {
    const std::string src = index_path.filename().string();
    std::ifstream in(index_path, std::ios::binary);
    if (!in) throw ChallengeError(src + ": cannot open " + index_path.string());
    std::ostringstream text;
    text << in.rdbuf();
    Json root;
    try {
        root = Json::parse(text.str());
    } catch (const Json::parse_error& e) {
        throw ChallengeError(src + ": not valid JSON: " + e.what());
    }
    if (!root.is_object()) throw ChallengeError(src + ": the index must be a JSON object, got " + quoted(root));
    const auto version = root.find("shadelab_challenges");
    if (version == root.end() || !version->is_number_integer() || version->get<long long>() != kChallengeSchemaVersion)
        throw ChallengeError(src + ": shadelab_challenges: must be 1, got " +
                             (version == root.end() ? std::string("nothing") : quoted(*version)));
    const auto list = root.find("challenges");
    if (list == root.end() || !list->is_array() || list->empty())
        throw ChallengeError(src + ": challenges: must be a non-empty array of {file, task, hidden}");
    std::error_code ec;
    fs::path base = fs::absolute(index_path, ec).parent_path();
    if (ec) base = index_path.parent_path();

    std::vector<Challenge> challenges;
    for (std::size_t i = 0; i < list->size(); ++i) {
        const Json& entry = (*list)[i];
        const std::string where = src + ": challenges[" + std::to_string(i) + "].";
        if (!entry.is_object()) throw ChallengeError(where.substr(0, where.size() - 1) + ": must be an object, got " + quoted(entry));
        const auto file = entry.find("file");
        if (file == entry.end() || !file->is_string() || file->get<std::string>().empty())
            throw ChallengeError(where + "file: must be a non-empty string");
        const auto task = entry.find("task");
        if (task == entry.end() || !task->is_string() || task->get<std::string>().empty())
            throw ChallengeError(where + "task: must be a non-empty string saying what to match");
        std::vector<std::string> hidden = defaultHidden();
        if (const auto h = entry.find("hidden"); h != entry.end()) {
            if (!h->is_array() || h->empty()) throw ChallengeError(where + "hidden: must be a non-empty array of field names");
            hidden.clear();
            for (std::size_t j = 0; j < h->size(); ++j) {
                if (!(*h)[j].is_string())
                    throw ChallengeError(where + "hidden[" + std::to_string(j) + "]: must be a string, got " + quoted((*h)[j]));
                hidden.push_back((*h)[j].get<std::string>());
            }
        }
        const fs::path path = fs::path(file->get<std::string>());
        challenges.push_back(makeChallenge(file->get<std::string>(), path.is_absolute() ? path : base / path,
                                           task->get<std::string>(), std::move(hidden), where));
    }
    return challenges;
}

Challenge loadChallengePreset(const fs::path& preset_path) {
    std::error_code ec;
    fs::path absolute = fs::absolute(preset_path, ec);
    if (ec) absolute = preset_path;
    return makeChallenge(preset_path.filename().string(), absolute, "Match the target image.", defaultHidden(),
                         preset_path.filename().string() + ": ");
}

}  // namespace shadelab
