// preset_read.cpp — the validating preset reader (schema versions 1 and 2, docs/presets.md).
#include "preset_fields.h"

#include "shadelab/mesh.h"
#include "shadelab/lighting_models.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

namespace shadelab {
namespace preset_detail {
namespace {

constexpr std::initializer_list<ShadingModel> kShadingModels{ShadingModel::Flat, ShadingModel::Gouraud,
                                                             ShadingModel::Phong};
constexpr std::initializer_list<SpecularApprox> kSpecularApproxes{
    SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian};
constexpr std::initializer_list<LightType> kLightTypes{LightType::Directional, LightType::Point,
                                                      LightType::Spot};
constexpr std::initializer_list<Convention> kConventions{Convention::Lecture, Convention::OpenGL,
                                                        Convention::LearnOpenGL};
constexpr std::initializer_list<MeshShape> kMeshShapes{MeshShape::Sphere, MeshShape::Icosphere,
                                                      MeshShape::Cube,   MeshShape::Torus,
                                                      MeshShape::Plane,  MeshShape::Obj};

// Version 1 has no texture maps: a map there is refused rather than dropped.
void readMaterial(const Json& value, const std::string& path, ReadContext& context, Material& material, int version) {
    ObjectReader object(value, path, context);
    optionalColour(object, "ambient", material.ambient);
    optionalColour(object, "diffuse", material.diffuse);
    optionalColour(object, "specular", material.specular);
    if (const Json* v = object.find("shininess")) {
        material.shininess = readNumber(*v, object.pathOf("shininess"));
        failIf(object.pathOf("shininess"), checkShininess(material.shininess));
    }
    if (const Json* v = object.find("roughness")) {
        material.roughness = readNumber(*v, object.pathOf("roughness"));
        failIf(object.pathOf("roughness"), checkRoughness(material.roughness));
    }
    const std::pair<const char*, std::optional<TextureMap>*> maps[] = {{"diffuse_map", &material.diffuse_map},
                                                                      {"specular_map", &material.specular_map}};
    for (const auto& [key, field] : maps) {
        const Json* v = object.find(key);
        if (v == nullptr) continue;
        if (version < 2) fail(object.pathOf(key), "texture maps need version 2 (\"shadelab\": 2)");
        const bool colour = std::string_view(key) == "diffuse_map";
        *field = readTextureMap(*v, object.pathOf(key), context, colour ? TextureEncoding::Srgb : TextureEncoding::Linear);
    }
    object.warnAboutUnknownKeys();
}

Attenuation readAttenuation(const Json& value, const std::string& path) {
    const Vec3 coefficients = readVec3(value, path);
    const Attenuation attenuation{coefficients.x, coefficients.y, coefficients.z};
    if (std::string problem = validateAttenuation(attenuation); !problem.empty()) fail(path, problem);
    return attenuation;
}

Light readLight(const Json& value, const std::string& path, ReadContext& context) {
    ObjectReader object(value, path, context);
    Light light;
    light.type = readEnum(object.require("type", "expected " + choiceList(kLightTypes)),
                          object.pathOf("type"), kLightTypes);
    const std::string type_name = toString(light.type);
    const bool positional = light.type != LightType::Directional;
    const bool directed = light.type != LightType::Point;

    optionalBool(object, "enabled", light.enabled);
    // A field the type needs is required; the others are optional. Fields the type does not use are
    // still validated and kept (the explorer can switch the type back), but have no effect.
    if (positional) {
        light.position = readVec3(object.require("position", "a " + type_name + " light needs it"),
                                  object.pathOf("position"));
    } else {
        optionalVec3(object, "position", light.position);
    }
    if (directed) {
        light.direction = readDirection(object.require("direction", "a " + type_name + " light needs it"),
                                        object.pathOf("direction"));
    } else if (const Json* v = object.find("direction")) {
        light.direction = readDirection(*v, object.pathOf("direction"));
    }
    optionalColour(object, "color", light.color);
    // Read under every convention (only "opengl" uses it), so switching the convention keeps it.
    optionalColour(object, "ambient", light.ambient);
    if (const Json* v = object.find("attenuation")) light.attenuation = readAttenuation(*v, object.pathOf("attenuation"));

    if (const Json* v = object.find("cutoff_deg")) {
        light.cutoff_deg = readNumber(*v, object.pathOf("cutoff_deg"));
        // Against the soft edge when that is read, below.
        failIf(object.pathOf("cutoff_deg"), checkSpotCutoff(light.cutoff_deg, 0.0));
    }
    if (const Json* v = object.find("exponent")) {
        light.exponent = readNumber(*v, object.pathOf("exponent"));
        failIf(object.pathOf("exponent"), checkSpotExponent(light.exponent));
    }
    if (const Json* v = object.find("soft_edge_deg")) {
        light.soft_edge_deg = readNumber(*v, object.pathOf("soft_edge_deg"));
        failIf(object.pathOf("soft_edge_deg"), checkSoftEdge(light.soft_edge_deg, light.cutoff_deg));
    }
    object.warnAboutUnknownKeys();
    return light;
}

void readLights(const Json& value, const std::string& path, ReadContext& context, std::vector<Light>& lights) {
    if (!value.is_array()) fail(path, "expected an array of lights, got " + describe(value));
    lights.clear();
    for (std::size_t i = 0; i < value.size(); ++i) {
        lights.push_back(readLight(value[i], path + "[" + std::to_string(i) + "]", context));
    }
}

std::string shapeWithArticle(MeshShape shape) {
    const std::string name = toString(shape);
    const bool vowel = name.find_first_of("aeiou") == 0;
    return std::string(vowel ? "an " : "a ") + name;
}

// "fit" is read in both versions: a file without it means what it always did (docs/presets.md).
void readMesh(const Json& value, const std::string& path, ReadContext& context, MeshDesc& mesh) {
    ObjectReader object(value, path, context);
    optionalBool(object, "fit", mesh.fit);
    const Json* shape = object.find("shape");
    const Json* obj = object.find("obj");
    const Json* detail = object.find("detail");
    if (shape == nullptr && obj == nullptr) {
        fail(path, "expected \"shape\" (" + choiceList(kMeshShapes) + ") or \"obj\" (a file path), got " +
                       describe(value));
    }
    // "shape" decides when given; "obj" alone means an OBJ mesh.
    mesh.shape = shape != nullptr ? readEnum(*shape, object.pathOf("shape"), kMeshShapes) : MeshShape::Obj;
    if (obj != nullptr) {
        mesh.obj_path = readString(*obj, object.pathOf("obj"));
        if (mesh.obj_path.empty()) fail(object.pathOf("obj"), "expected a path to an OBJ file, got \"\"");
    } else if (mesh.shape == MeshShape::Obj) {
        fail(object.pathOf("obj"), "missing; shape \"obj\" needs the path of the OBJ file");
    }
    if (detail != nullptr) {
        const std::string detail_path = object.pathOf("detail");
        if (!detail->is_number_integer()) fail(detail_path, "expected an integer, got " + describe(*detail));
        const DetailRange range = detailRange(mesh.shape);
        // Compare in 64 bits so a huge integer is reported instead of wrapping.
        const std::optional<std::int64_t> number = integerValue(*detail);
        const bool in_range = number && *number >= range.min && *number <= range.max;
        if (!in_range) {
            if (mesh.shape == MeshShape::Obj) fail(detail_path, "must fit an int, got " + describe(*detail));
            fail(detail_path, "must be an integer in " + std::to_string(range.min) + ".." +
                                  std::to_string(range.max) + " for " + shapeWithArticle(mesh.shape) +
                                  ", got " + describe(*detail));
        }
        mesh.detail = static_cast<int>(*number);
    } else if (mesh.shape == MeshShape::Icosphere) {
        // The Scene default (32) suits the other shapes but is far beyond an icosphere's levels.
        mesh.detail = kDefaultIcosphereDetail;
    }

    if (mesh.shape == MeshShape::Obj && context.check_obj_file) {
        fs::path resolved(mesh.obj_path);
        std::error_code error;
        if (resolved.is_relative()) {
            // Without a base folder (text parsed from memory) the working directory is the base.
            const fs::path base = context.base_dir.empty() ? fs::current_path(error) : context.base_dir;
            if (error) fail(object.pathOf("obj"), "cannot resolve " + describe(*obj) + ": " + error.message());
            resolved = base / resolved;
        }
        resolved = resolved.lexically_normal();
        const fs::file_status status = fs::status(resolved, error);
        std::optional<FieldError> problem;
        if (!fs::exists(status)) {
            problem = FieldError{object.pathOf("obj"), "file not found: " + resolved.string() + " (from " + describe(*obj) + ")"};
        } else if (!fs::is_regular_file(status)) {
            problem = FieldError{object.pathOf("obj"), "not a regular file: " + resolved.string() + " (from " + describe(*obj) + ")"};
        }
        if (problem && !context.report_obj_file) fail(problem->path, problem->detail);
        // The first problem, as ObjFileCheck::Throw would have thrown it; a later good file keeps it.
        if (problem && !context.obj_problem) context.obj_problem = std::move(problem);
        context.resolved_obj = resolved;
    } else {
        context.resolved_obj.clear();
    }
    object.warnAboutUnknownKeys();
}

void readTransform(const Json& value, const std::string& path, ReadContext& context, Transform& transform) {
    ObjectReader object(value, path, context);
    optionalVec3(object, "translate", transform.translate);
    optionalVec3(object, "rotate_deg", transform.rotate_deg);
    if (const Json* v = object.find("scale")) {
        transform.scale = readVec3(*v, object.pathOf("scale"));
        failIf(object.pathOf("scale"), checkScale(transform.scale));
    }
    object.warnAboutUnknownKeys();
}

// One entry of "objects": each member optional (a default sphere, material and transform).
Object readObject(const Json& value, const std::string& path, ReadContext& context, fs::path& resolved_obj) {
    ObjectReader object(value, path, context);
    Object result;
    if (const Json* v = object.find("name")) result.name = readString(*v, object.pathOf("name"));
    if (const Json* v = object.find("mesh")) {
        readMesh(*v, object.pathOf("mesh"), context, result.mesh);
        resolved_obj = context.resolved_obj;
    }
    if (const Json* v = object.find("material")) readMaterial(*v, object.pathOf("material"), context, result.material, 2);
    if (const Json* v = object.find("transform")) {
        readTransform(*v, object.pathOf("transform"), context, result.transform);
    }
    object.warnAboutUnknownKeys();
    checkMapsHaveUvs(result, path, context, resolved_obj);
    return result;
}

void readObjects(const Json& value, const std::string& path, ReadContext& context, std::vector<Object>& objects) {
    if (!value.is_array()) fail(path, "expected an array of objects, got " + describe(value));
    if (value.empty() || value.size() > kMaxObjects) {
        fail(path, "must hold 1.." + std::to_string(kMaxObjects) + " objects, got " + std::to_string(value.size()));
    }
    objects.clear();
    context.resolved_objs.assign(value.size(), fs::path{});
    for (std::size_t i = 0; i < value.size(); ++i) {
        objects.push_back(readObject(value[i], path + "[" + std::to_string(i) + "]", context, context.resolved_objs[i]));
    }
}

void readCamera(const Json& value, const std::string& path, ReadContext& context, Camera& camera) {
    ObjectReader object(value, path, context);
    optionalVec3(object, "eye", camera.eye);
    optionalVec3(object, "target", camera.target);
    optionalVec3(object, "up", camera.up);
    optionalNumber(object, "fov_deg", camera.fov_deg);
    optionalNumber(object, "near", camera.near);
    optionalNumber(object, "far", camera.far);
    if (object.find("aspect") != nullptr) {
        double aspect = 0.0;
        optionalNumber(object, "aspect", aspect);
        failIf(object.pathOf("aspect"), checkAspect(aspect));
        camera.aspect = aspect;
    }

    // Checked after reading all members, because eye, target and up constrain each other (and may
    // each come from the defaults).
    const char* member = "";
    if (const std::string problem = checkCameraFrame(camera.eye, camera.target, camera.up, &member); !problem.empty())
        fail(object.pathOf(member), problem);
    failIf(object.pathOf("fov_deg"), checkFieldOfView(camera.fov_deg));
    if (const std::string problem = checkClipPlanes(camera.near, camera.far, &member); !problem.empty())
        fail(object.pathOf(member), problem);
    object.warnAboutUnknownKeys();
}

void readOptions(const Json& value, const std::string& path, ReadContext& context, Options& options) {
    ObjectReader object(value, path, context);
    optionalBool(object, "energy_normalized", options.energy_normalized);
    if (const Json* v = object.find("specular")) {
        options.specular_approx = readEnum(*v, object.pathOf("specular"), kSpecularApproxes);
    }
    if (const Json* v = object.find("terms")) {
        ObjectReader terms(*v, object.pathOf("terms"), context);
        optionalBool(terms, "ambient", options.terms.ambient);
        optionalBool(terms, "diffuse", options.terms.diffuse);
        optionalBool(terms, "specular", options.terms.specular);
        terms.warnAboutUnknownKeys();
    }
    if (const Json* v = object.find("convention")) {
        options.convention = readEnum(*v, object.pathOf("convention"), kConventions);
    }
    optionalBool(object, "local_viewer", options.local_viewer);
    object.warnAboutUnknownKeys();
}

void readOutput(const Json& value, const std::string& path, ReadContext& context, bool& srgb) {
    ObjectReader object(value, path, context);
    optionalBool(object, "srgb", srgb);
    object.warnAboutUnknownKeys();
}

Scene readScene(const Json& root, ReadContext& context) {
    if (!root.is_object()) fail("(top level)", "expected a JSON object, got " + describe(root));
    ObjectReader object(root, "", context);

    const Json& version = object.require("shadelab", "a preset starts with \"shadelab\": 1 or 2 (the schema version)");
    if (version.is_number_float()) {
        // nlohmann keeps 1.0 as a float; describe() prints it as "1", so say what is wrong with it.
        fail("shadelab", "the schema version must be written as an integer (1 or 2), got " + describe(version) +
                             " written as a floating-point number (such as 1.0 or 1e0)");
    }
    if (!version.is_number_integer()) {
        fail("shadelab", "expected the schema version 1 or 2, got " + describe(version));
    }
    const std::optional<std::int64_t> number = integerValue(version);
    if (number != 1 && number != 2) {
        fail("shadelab", "unsupported schema version " + describe(version) + " (this build reads versions 1 and " +
                             std::to_string(kPresetSchemaVersion) + ")");
    }

    Scene scene;
    scene.origin.version = static_cast<int>(*number);
    scene.objects.assign(1, Object{});
    context.resolved_objs.assign(1, fs::path{});
    if (const Json* v = object.find("name")) scene.name = readString(*v, "name");
    if (const Json* v = object.find("shading")) scene.shading = readEnum(*v, "shading", kShadingModels);
    if (const Json* v = object.find("model")) scene.model = readEnum(*v, "model", lightingModelIds());
    if (scene.origin.version == 1) {
        // Version 1: one object, whose fields sit at the top level (and whose name is empty).
        Object& only = scene.objects.front();
        if (const Json* v = object.find("material")) readMaterial(*v, "material", context, only.material, 1);
        optionalColour(object, "ambient_light", scene.ambient_light);
        if (const Json* v = object.find("lights")) readLights(*v, "lights", context, scene.lights);
        if (const Json* v = object.find("mesh")) {
            readMesh(*v, "mesh", context, only.mesh);
            context.resolved_objs.front() = context.resolved_obj;
        }
        if (const Json* v = object.find("transform")) readTransform(*v, "transform", context, only.transform);
    } else {
        optionalColour(object, "ambient_light", scene.ambient_light);
        if (const Json* v = object.find("lights")) readLights(*v, "lights", context, scene.lights);
        readObjects(object.require("objects", "version 2 lists the scene's objects"), "objects", context, scene.objects);
    }
    if (const Json* v = object.find("camera")) {
        readCamera(*v, "camera", context, scene.camera);
    }
    optionalColour(object, "background", scene.background);
    if (const Json* v = object.find("options")) readOptions(*v, "options", context, scene.options);
    if (const Json* v = object.find("output")) readOutput(*v, "output", context, scene.srgb_output);
    object.warnAboutUnknownKeys();
    return scene;
}

// nlohmann keeps one of two equal keys silently; a preset with a key given twice is ambiguous, so the
// parser callback tracks where it is in the document and records the path of the first repeated key.
// The path is built only when a duplicate is found, so deeply nested input stays linear in time.
class DuplicateKeyFinder {
public:
    bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, Json& parsed) {
        using Event = nlohmann::json::parse_event_t;
        switch (event) {
            case Event::object_start: frames_.push_back({false, 0, {}, {}}); break;
            case Event::array_start: frames_.push_back({true, 0, {}, {}}); break;
            case Event::key: {
                Frame& frame = frames_.back();
                frame.key = parsed.get<std::string>();
                if (!frame.keys.insert(frame.key).second && !duplicate_) duplicate_ = currentPath();
                break;
            }
            case Event::object_end:
            case Event::array_end:
                frames_.pop_back();
                elementDone();
                break;
            case Event::value: elementDone(); break;
        }
        return true;  // keep everything; the reader decides what is valid
    }
    const std::optional<std::string>& duplicate() const { return duplicate_; }

private:
    struct Frame {
        bool is_array;
        std::size_t index;   // arrays: index of the element being read
        std::string key;     // objects: the key being read
        std::set<std::string> keys;
    };
    std::string currentPath() const {
        std::string path;
        for (const Frame& frame : frames_) {
            path = frame.is_array ? path + "[" + std::to_string(frame.index) + "]"
                                  : joinPath(path, shortenedKey(frame.key));
        }
        return path;
    }
    void elementDone() {
        if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
    }
    std::vector<Frame> frames_;
    std::optional<std::string> duplicate_;
};

// nlohmann reports a number overflow ("number overflow parsing '1e999'") without a position; find the
// token in the text so the message can still point at a line and column.
std::string positionOfToken(const std::string& json_text, const std::string& message) {
    const std::size_t open = message.find('\'');
    const std::size_t close = open == std::string::npos ? open : message.find('\'', open + 1);
    if (close == std::string::npos) return {};
    const std::string token = message.substr(open + 1, close - open - 1);
    const std::size_t at = token.empty() ? std::string::npos : json_text.find(token);
    if (at == std::string::npos) return {};
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(json_text.begin(), json_text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    const std::size_t line_start = json_text.rfind('\n', at == 0 ? 0 : at - 1);
    const std::size_t column = line_start == std::string::npos || at == 0 ? at + 1 : at - line_start;
    return " at line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

LoadedPreset parseWith(const std::string& json_text, ReadContext context, const std::string& source_name) {
    Json root;
    DuplicateKeyFinder duplicates;
    // Said in our own words: each nlohmann-json release words an empty input differently.
    if (json_text.find_first_not_of(" \t\r\n") == std::string::npos) {
        throw PresetError(source_name + ": invalid JSON: the file is empty (a preset is a JSON object)");
    }
    try {
        root = Json::parse(json_text, std::ref(duplicates), /*allow_exceptions=*/true, /*ignore_comments=*/false);
    } catch (const nlohmann::json::parse_error& error) {
        throw PresetError(source_name + ": invalid JSON: " + withoutExceptionTag(error.what()));
    } catch (const nlohmann::json::exception& error) {
        const std::string detail = withoutExceptionTag(error.what());
        throw PresetError(source_name + ": invalid JSON" + positionOfToken(json_text, detail) + ": " + detail);
    }
    if (duplicates.duplicate()) {
        throw PresetError(source_name + ": " + *duplicates.duplicate() +
                          ": given twice (each key may appear only once in an object)");
    }
    try {
        LoadedPreset loaded;
        loaded.scene = readScene(root, context);
        loaded.warnings = std::move(context.warnings);
        loaded.texture_dir = context.base_dir;
        loaded.resolved_objs = std::move(context.resolved_objs);
        loaded.resolved_objs.resize(loaded.scene.objects.size());
        for (std::size_t i = 0; i < loaded.scene.objects.size(); ++i) {
            if (loaded.scene.objects[i].mesh.shape != MeshShape::Obj) loaded.resolved_objs[i].clear();
        }
        for (std::size_t i = 0; i < loaded.scene.objects.size() && loaded.resolved_obj.empty(); ++i) {
            loaded.resolved_obj = loaded.resolved_objs[i];
        }
        if (context.obj_problem) {
            loaded.obj_error = source_name + ": " + context.obj_problem->path + ": " + context.obj_problem->detail;
        }
        return loaded;
    } catch (const FieldError& error) {
        throw PresetError(source_name + ": " + error.path + ": " + error.detail);
    } catch (const nlohmann::json::exception& error) {
        // Not expected (every access is type-checked first), but a library error must still name the file.
        throw PresetError(source_name + ": " + withoutExceptionTag(error.what()));
    }
}


}  // namespace preset_detail

using namespace preset_detail;

std::string validateAttenuation(const Attenuation& a) {
    const std::string got =
        "got [" + formatRoundTrip(a.constant) + ", " + formatRoundTrip(a.linear) + ", " + formatRoundTrip(a.quadratic) + "]";
    if (!std::isfinite(a.constant) || !std::isfinite(a.linear) || !std::isfinite(a.quadratic)) {
        return "coefficients must be finite, " + got;
    }
    if (a.constant < 0.0 || a.linear < 0.0 || a.quadratic < 0.0) {
        return "coefficients [a, b, c] must be ≥ 0, " + got;
    }
    // With a, b, c ≥ 0, A(d) is smallest at d = 0, where it equals a.
    if (!(a.constant > 0.0)) {
        const bool has_falloff = a.linear > 0.0 || a.quadratic > 0.0;
        return "a + b·d + c·d² must stay > 0 for d ≥ 0, " + got +
               (has_falloff ? " (A(0) = a = 0; a small a such as 0.001 keeps an inverse-square falloff)" : "");
    }
    if (a.constant < kMinAttenuationConstant) {
        return "the constant a must be ≥ 1e-9 (the GPU divides by A(d) in float, where 1/a would overflow or a "
               "would round to 0), " + got;
    }
    return {};
}

LoadedPreset parsePreset(const std::string& json_text, const std::filesystem::path& base_dir,
                         const std::string& source_name) {
    ReadContext context;
    std::error_code error;
    context.base_dir = base_dir.empty() ? fs::path{} : fs::absolute(base_dir, error);
    if (error) throw PresetError(source_name + ": cannot resolve the base folder " + base_dir.string() + ": " + error.message());
    return parseWith(json_text, std::move(context), source_name);
}

LoadedPreset loadPreset(const std::filesystem::path& path) { return loadPreset(path, ObjFileCheck::Throw); }

LoadedPreset loadPreset(const std::filesystem::path& path, ObjFileCheck obj_check) {
    const std::string source = path.string();
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (!fs::exists(status)) throw PresetError(source + ": cannot read preset: file not found");
    if (fs::is_directory(status)) throw PresetError(source + ": cannot read preset: it is a directory");
    const std::uintmax_t size = fs::file_size(path, error);
    if (!error && size > kMaxPresetFileBytes) {
        throw PresetError(source + ": cannot read preset: " + std::to_string(size) +
                          " bytes is over the limit of " + std::to_string(kMaxPresetFileBytes) + " bytes");
    }

    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) throw PresetError(source + ": cannot read preset: " + osError(errno));
    std::string text;
    std::array<char, 65536> buffer{};
    while (true) {
        const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), file.get());
        text.append(buffer.data(), n);
        if (text.size() > kMaxPresetFileBytes) {
            throw PresetError(source + ": cannot read preset: over the limit of " +
                              std::to_string(kMaxPresetFileBytes) + " bytes");
        }
        if (n < buffer.size()) break;
    }
    if (std::ferror(file.get())) throw PresetError(source + ": cannot read preset: " + osError(errno));

    ReadContext context;
    context.report_obj_file = obj_check == ObjFileCheck::Report;
    context.base_dir = fs::absolute(path, error).parent_path();
    if (error) throw PresetError(source + ": cannot resolve the preset's folder: " + error.message());
    return parseWith(text, std::move(context), source);
}

ResolvedObjs LoadedPreset::resolved() const {
    ResolvedObjs resolved(resolved_objs);
    resolved.texture_dir = texture_dir;
    return resolved;
}

}  // namespace shadelab
