// preset.cpp — JSON presets (schema version 1): validating reader, canonical writer, atomic save.
//
// The reader walks the document with an explicit field path ("lights[1].attenuation") so every
// message can name the field and its value. Every key a reader asks for is remembered as known; the
// keys left over in an object are reported as warnings (with a "did you mean" for near misses).
#include "shadelab/preset.h"

#include "shadelab/file_writer.h"

#include "shadelab/mesh.h"

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string_view>
#include <system_error>
#include <utility>


namespace shadelab {
namespace {

namespace fs = std::filesystem;
// ordered_json keeps the file's key order, so warnings come out in reading order and the writer
// emits keys in schema order.
using Json = nlohmann::ordered_json;

// ---------------------------------------------------------------------------------------------------
// Limits that are part of the schema (docs/presets.md quotes them).

// Every number must stay within ±1e9: the GPU path converts to float, and squared distances or
// normalisations of larger values would overflow float arithmetic long before double does.
constexpr double kMaxMagnitude = 1e9;
// Directions, the camera's view vector and up vector, and scale components must be at least this long
// (in absolute value); smaller ones vanish or become denormal when the GPU normalises them in float.
constexpr double kMinLength = 1e-9;
// |cross(unit view, unit up)| below this means the camera's up vector is parallel to the view.
constexpr double kMinUpSine = 1e-6;
// "detail" left out of an icosphere mesh: 4 subdivisions (5120 triangles), a smooth sphere.
constexpr int kDefaultIcosphereDetail = 4;

// ---------------------------------------------------------------------------------------------------
// Formatting values for messages.

std::string formatNumber(double value) {
    std::array<char, 64> buffer{};
    // Shortest text that reads back as the same double: messages quote exactly what was read.
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

std::string formatVec3(const Vec3& v) {
    return "[" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + "]";
}

// The first `max_bytes` of `text`, without a UTF-8 sequence cut in half (the cut one is dropped).
std::string cutAtUtf8Boundary(std::string_view text, std::size_t max_bytes) {
    if (text.size() <= max_bytes) return std::string(text);
    std::size_t end = max_bytes;
    // Back up over continuation bytes (10xxxxxx) to the lead byte of the sequence that was cut.
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
    return std::string(text.substr(0, end));
}

// Messages quote at most this many characters of a value.
constexpr std::size_t kMaxQuotedChars = 80;

// Stops early once `out` is long enough, so a huge or deeply nested value costs little (and the
// recursion depth stays bounded by what fits in kMaxQuotedChars).
void describeInto(const Json& value, std::string& out) {
    if (out.size() > kMaxQuotedChars) return;
    switch (value.type()) {
        case Json::value_t::array: {
            out += '[';
            bool first = true;
            for (const auto& element : value) {
                if (out.size() > kMaxQuotedChars) return;
                if (!first) out += ", ";
                first = false;
                describeInto(element, out);
            }
            out += ']';
            return;
        }
        case Json::value_t::object: {
            out += '{';
            bool first = true;
            for (const auto& [key, element] : value.items()) {
                if (out.size() > kMaxQuotedChars) return;
                if (!first) out += ", ";
                first = false;
                out += Json(key).dump();
                out += ": ";
                describeInto(element, out);
            }
            out += '}';
            return;
        }
        case Json::value_t::number_float: out += formatNumber(value.get<double>()); return;
        default: out += value.dump(); return;  // integers, strings (quoted, escaped), bools, null
    }
}

// A JSON value as a message quotes it: "[1, 0]", "\"smooth\"", "-3". Long values are shortened.
std::string describe(const Json& value) {
    std::string out;
    describeInto(value, out);
    if (out.size() > kMaxQuotedChars) {
        out = cutAtUtf8Boundary(out, kMaxQuotedChars) + "…";
    }
    return out;
}

// "a", "b" or "c" — the accepted names of an enum, in the order given.
template <typename Enum>
std::string choiceList(std::initializer_list<Enum> values) {
    std::string out;
    std::size_t i = 0;
    for (Enum v : values) {
        if (i > 0) out += (i + 1 == values.size()) ? " or " : ", ";
        out += '"';
        out += toString(v);
        out += '"';
        ++i;
    }
    return out;
}

// Keys in messages and warnings are cut after this many bytes (a key may be megabytes long).
constexpr std::size_t kMaxQuotedKeyChars = 64;

std::string shortenedKey(std::string_view key) {
    return key.size() <= kMaxQuotedKeyChars ? std::string(key) : cutAtUtf8Boundary(key, kMaxQuotedKeyChars) + "…";
}

std::string joinPath(const std::string& parent, std::string_view key) {
    return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// ---------------------------------------------------------------------------------------------------
// Reading.

// Thrown inside the reader with the path and the detail; parsePreset adds the source prefix.
struct FieldError {
    std::string path;
    std::string detail;
};

[[noreturn]] void fail(const std::string& path, std::string detail) {
    throw FieldError{path, std::move(detail)};
}

struct ReadContext {
    fs::path base_dir;
    // false when savePreset validates a scene: the OBJ path is then neither resolved nor checked (a
    // relative path belongs to the folder the preset is saved into, which may be filled later).
    bool check_obj_file = true;
    // ObjFileCheck::Report: a missing OBJ (or one that is not a file) is kept here instead of thrown.
    bool report_obj_file = false;
    std::optional<FieldError> obj_problem;
    std::vector<std::string> warnings;
    fs::path resolved_obj;
};

// One JSON object being read: hands out its members by key and remembers which keys were asked for.
class ObjectReader {
public:
    ObjectReader(const Json& value, std::string path, ReadContext& context)
        : object_(value), path_(std::move(path)), context_(context) {
        if (!value.is_object()) fail(path_, "expected an object, got " + describe(value));
    }
    ObjectReader(const ObjectReader&) = delete;
    ObjectReader& operator=(const ObjectReader&) = delete;

    // The member or nullptr; either way `key` becomes a known key of this object.
    const Json* find(std::string_view key) {
        known_.emplace(key);
        const auto it = object_.find(std::string(key));
        return it == object_.end() ? nullptr : &*it;
    }
    const Json& require(std::string_view key, const std::string& why) {
        const Json* member = find(key);
        if (member == nullptr) fail(pathOf(key), "missing; " + why);
        return *member;
    }
    std::string pathOf(std::string_view key) const { return joinPath(path_, key); }

    // Call once every known key has been asked for: every other key becomes a warning.
    void warnAboutUnknownKeys() {
        for (const auto& [key, value] : object_.items()) {
            if (known_.count(key) != 0) continue;
            std::string warning = pathOf(shortenedKey(key)) + ": unknown key (ignored)";
            const std::string* closest = nullptr;
            std::size_t best = 3;  // suggest only near misses (typos), not unrelated keys
            // Typos of known keys are short; a long key is compared with none (keeps the cost linear).
            for (const auto& candidate : known_) {
                if (key.size() > kMaxQuotedKeyChars) break;
                const std::size_t distance = editDistance(key, candidate);
                if (distance < best) {
                    best = distance;
                    closest = &candidate;
                }
            }
            if (closest != nullptr) warning += "; did you mean \"" + *closest + "\"?";
            context_.warnings.push_back(std::move(warning));
        }
    }

private:
    const Json& object_;
    std::string path_;
    ReadContext& context_;
    std::set<std::string, std::less<>> known_;
};

double readNumber(const Json& value, const std::string& path) {
    if (!value.is_number()) fail(path, "expected a number, got " + describe(value));
    const double number = value.get<double>();
    if (!std::isfinite(number)) fail(path, "must be finite, got " + describe(value));
    if (std::abs(number) > kMaxMagnitude) {
        fail(path, "must be within ±1e9 (the GPU works in float), got " + describe(value));
    }
    return number;
}

// A JSON integer as int64, or nothing when it does not fit (nlohmann stores non-negative integers as
// uint64, so 2^63 and above would wrap if read as signed).
std::optional<std::int64_t> integerValue(const Json& value) {
    if (value.is_number_unsigned()) {
        const std::uint64_t u = value.get<std::uint64_t>();
        if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return std::nullopt;
        return static_cast<std::int64_t>(u);
    }
    if (value.is_number_integer()) return value.get<std::int64_t>();
    return std::nullopt;
}

bool readBool(const Json& value, const std::string& path) {
    if (!value.is_boolean()) fail(path, "expected true or false, got " + describe(value));
    return value.get<bool>();
}

std::string readString(const Json& value, const std::string& path) {
    if (!value.is_string()) fail(path, "expected a string, got " + describe(value));
    return value.get<std::string>();
}

Vec3 readVec3(const Json& value, const std::string& path) {
    const bool shape_ok = value.is_array() && value.size() == 3 &&
                          std::all_of(value.begin(), value.end(), [](const Json& e) { return e.is_number(); });
    if (!shape_ok) fail(path, "expected an array of 3 numbers, got " + describe(value));
    Vec3 v{value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(v[i])) fail(path, "components must be finite, got " + describe(value));
        if (std::abs(v[i]) > kMaxMagnitude) {
            fail(path, "components must be within ±1e9 (the GPU works in float), got " + describe(value));
        }
    }
    return v;
}

Vec3 readColour(const Json& value, const std::string& path) {
    const Vec3 c = readVec3(value, path);
    if (c.x < 0.0 || c.y < 0.0 || c.z < 0.0) {
        fail(path, "colour components must be ≥ 0, got " + describe(value));
    }
    return c;
}

Vec3 readDirection(const Json& value, const std::string& path) {
    const Vec3 d = readVec3(value, path);
    if (glm::length(d) < kMinLength) {
        fail(path, "must be a non-zero vector (length ≥ 1e-9), got " + describe(value));
    }
    return d;
}

template <typename Enum>
Enum readEnum(const Json& value, const std::string& path, std::initializer_list<Enum> values) {
    Enum out{};
    if (!value.is_string() || !parse(value.get<std::string>(), out)) {
        fail(path, "expected " + choiceList(values) + ", got " + describe(value));
    }
    return out;
}

// Optional members: the field keeps its current (default) value when the key is absent.
void optionalNumber(ObjectReader& object, std::string_view key, double& field) {
    if (const Json* v = object.find(key)) field = readNumber(*v, object.pathOf(key));
}
void optionalBool(ObjectReader& object, std::string_view key, bool& field) {
    if (const Json* v = object.find(key)) field = readBool(*v, object.pathOf(key));
}
void optionalColour(ObjectReader& object, std::string_view key, Vec3& field) {
    if (const Json* v = object.find(key)) field = readColour(*v, object.pathOf(key));
}
void optionalVec3(ObjectReader& object, std::string_view key, Vec3& field) {
    if (const Json* v = object.find(key)) field = readVec3(*v, object.pathOf(key));
}

constexpr std::initializer_list<ShadingModel> kShadingModels{ShadingModel::Flat, ShadingModel::Gouraud,
                                                             ShadingModel::Phong};
constexpr std::initializer_list<LightingModel> kLightingModels{LightingModel::Phong, LightingModel::BlinnPhong};
constexpr std::initializer_list<SpecularApprox> kSpecularApproxes{
    SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian};
constexpr std::initializer_list<LightType> kLightTypes{LightType::Directional, LightType::Point,
                                                      LightType::Spot};
constexpr std::initializer_list<Convention> kConventions{Convention::Lecture, Convention::OpenGL,
                                                        Convention::LearnOpenGL};
constexpr std::initializer_list<MeshShape> kMeshShapes{MeshShape::Sphere, MeshShape::Icosphere,
                                                      MeshShape::Cube,   MeshShape::Torus,
                                                      MeshShape::Plane,  MeshShape::Obj};

void readMaterial(const Json& value, const std::string& path, ReadContext& context, Material& material) {
    ObjectReader object(value, path, context);
    optionalColour(object, "ambient", material.ambient);
    optionalColour(object, "diffuse", material.diffuse);
    optionalColour(object, "specular", material.specular);
    if (const Json* v = object.find("shininess")) {
        material.shininess = readNumber(*v, object.pathOf("shininess"));
        if (material.shininess < 0.0) fail(object.pathOf("shininess"), "must be ≥ 0, got " + describe(*v));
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
        if (!(light.cutoff_deg > 0.0 && light.cutoff_deg <= 90.0)) {
            fail(object.pathOf("cutoff_deg"), "must be in (0, 90], got " + describe(*v));
        }
    }
    if (const Json* v = object.find("exponent")) {
        light.exponent = readNumber(*v, object.pathOf("exponent"));
        if (light.exponent < 0.0) fail(object.pathOf("exponent"), "must be ≥ 0, got " + describe(*v));
    }
    if (const Json* v = object.find("soft_edge_deg")) {
        light.soft_edge_deg = readNumber(*v, object.pathOf("soft_edge_deg"));
        if (!(light.soft_edge_deg >= 0.0 && light.soft_edge_deg <= light.cutoff_deg)) {
            fail(object.pathOf("soft_edge_deg"),
                 "must be in [0, cutoff_deg = " + formatNumber(light.cutoff_deg) + "], got " + describe(*v));
        }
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

void readMesh(const Json& value, const std::string& path, ReadContext& context, MeshDesc& mesh) {
    ObjectReader object(value, path, context);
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
        context.obj_problem = std::move(problem);
        context.resolved_obj = resolved;
    }
    object.warnAboutUnknownKeys();
}

void readTransform(const Json& value, const std::string& path, ReadContext& context, Transform& transform) {
    ObjectReader object(value, path, context);
    optionalVec3(object, "translate", transform.translate);
    optionalVec3(object, "rotate_deg", transform.rotate_deg);
    if (const Json* v = object.find("scale")) {
        transform.scale = readVec3(*v, object.pathOf("scale"));
        for (int i = 0; i < 3; ++i) {
            if (std::abs(transform.scale[i]) < kMinLength) {
                fail(object.pathOf("scale"),
                     "every component must be non-zero (|s| ≥ 1e-9; a zero scale flattens the mesh and "
                     "leaves its normals undefined), got " + describe(*v));
            }
        }
    }
    object.warnAboutUnknownKeys();
}

void readCamera(const Json& value, const std::string& path, ReadContext& context, Camera& camera) {
    ObjectReader object(value, path, context);
    optionalVec3(object, "eye", camera.eye);
    optionalVec3(object, "target", camera.target);
    optionalVec3(object, "up", camera.up);
    optionalNumber(object, "fov_deg", camera.fov_deg);
    optionalNumber(object, "near", camera.near);
    optionalNumber(object, "far", camera.far);

    // Checked after reading all members, because eye, target and up constrain each other (and may
    // each come from the defaults).
    const Vec3 view = camera.target - camera.eye;
    if (glm::length(view) < kMinLength) {
        fail(object.pathOf("target"), "must differ from eye (the view direction target - eye would be zero), "
                                      "got eye = " + formatVec3(camera.eye) + ", target = " +
                                          formatVec3(camera.target));
    }
    if (glm::length(camera.up) < kMinLength) {
        fail(object.pathOf("up"), "must be a non-zero vector (length ≥ 1e-9), got " + formatVec3(camera.up));
    }
    if (glm::length(glm::cross(glm::normalize(view), glm::normalize(camera.up))) < kMinUpSine) {
        fail(object.pathOf("up"), "must not be parallel to the view direction target - eye = " +
                                      formatVec3(view) + ", got " + formatVec3(camera.up));
    }
    if (!(camera.fov_deg > 0.0 && camera.fov_deg < 180.0)) {
        fail(object.pathOf("fov_deg"), "must be in (0, 180) degrees (vertical field of view), got " +
                                           formatNumber(camera.fov_deg));
    }
    if (!(camera.near > 0.0)) fail(object.pathOf("near"), "must be > 0, got " + formatNumber(camera.near));
    if (!(camera.far > camera.near)) {
        fail(object.pathOf("far"),
             "must be > near = " + formatNumber(camera.near) + ", got " + formatNumber(camera.far));
    }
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

    const Json& version = object.require("shadelab", "a preset starts with \"shadelab\": 1 (the schema version)");
    if (version.is_number_float()) {
        // nlohmann keeps 1.0 as a float; describe() prints it as "1", so say what is wrong with it.
        fail("shadelab", "the schema version must be written as the integer 1, got " + describe(version) +
                             " written as a floating-point number (such as 1.0 or 1e0)");
    }
    if (!version.is_number_integer()) {
        fail("shadelab", "expected the schema version 1, got " + describe(version));
    }
    if (integerValue(version) != kPresetSchemaVersion) {
        fail("shadelab", "unsupported schema version " + describe(version) + " (this build reads version " +
                             std::to_string(kPresetSchemaVersion) + ")");
    }

    Scene scene;
    if (const Json* v = object.find("name")) scene.name = readString(*v, "name");
    if (const Json* v = object.find("shading")) scene.shading = readEnum(*v, "shading", kShadingModels);
    if (const Json* v = object.find("model")) scene.model = readEnum(*v, "model", kLightingModels);
    if (const Json* v = object.find("material")) readMaterial(*v, "material", context, scene.material);
    optionalColour(object, "ambient_light", scene.ambient_light);
    if (const Json* v = object.find("lights")) readLights(*v, "lights", context, scene.lights);
    if (const Json* v = object.find("mesh")) readMesh(*v, "mesh", context, scene.mesh);
    if (const Json* v = object.find("transform")) readTransform(*v, "transform", context, scene.transform);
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

// "[json.exception.parse_error.101] parse error at line 3, column 5: ..." -> "parse error at ...".
std::string withoutExceptionTag(const char* what) {
    std::string text = what;
    if (!text.empty() && text.front() == '[') {
        const std::size_t close = text.find("] ");
        if (close != std::string::npos) text.erase(0, close + 2);
    }
    return text;
}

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

LoadedPreset parseWith(const std::string& json_text, ReadContext context, const std::string& source_name) {
    Json root;
    DuplicateKeyFinder duplicates;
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
        if (loaded.scene.mesh.shape == MeshShape::Obj) loaded.resolved_obj = std::move(context.resolved_obj);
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

// ---------------------------------------------------------------------------------------------------
// Writing.

Json vec3Json(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }

// `convention` decides whether the per-light ambient is written at its default (0): only the "opengl"
// convention uses it, so other presets stay tidy unless a light carries a non-zero value.
Json lightJson(const Light& light, Convention convention) {
    const Light defaults;
    const bool positional = light.type != LightType::Directional;
    const bool directed = light.type != LightType::Point;
    const bool spot = light.type == LightType::Spot;
    Json j = Json::object();
    j["type"] = toString(light.type);
    j["enabled"] = light.enabled;
    // Fields the type does not use are written only when they carry a non-default value (see preset.h).
    if (positional || light.position != defaults.position) j["position"] = vec3Json(light.position);
    if (directed || light.direction != defaults.direction) j["direction"] = vec3Json(light.direction);
    j["color"] = vec3Json(light.color);
    if (convention == Convention::OpenGL || light.ambient != defaults.ambient) j["ambient"] = vec3Json(light.ambient);
    if (positional || light.attenuation != defaults.attenuation) {
        j["attenuation"] = Json::array({light.attenuation.constant, light.attenuation.linear, light.attenuation.quadratic});
    }
    if (spot || light.cutoff_deg != defaults.cutoff_deg) j["cutoff_deg"] = light.cutoff_deg;
    if (spot || light.exponent != defaults.exponent) j["exponent"] = light.exponent;
    if (spot || light.soft_edge_deg != defaults.soft_edge_deg) j["soft_edge_deg"] = light.soft_edge_deg;
    return j;
}

Json sceneJson(const Scene& scene) {
    Json j = Json::object();
    j["shadelab"] = kPresetSchemaVersion;
    j["name"] = scene.name;
    j["shading"] = toString(scene.shading);
    j["model"] = toString(scene.model);
    j["material"] = {{"ambient", vec3Json(scene.material.ambient)},
                     {"diffuse", vec3Json(scene.material.diffuse)},
                     {"specular", vec3Json(scene.material.specular)},
                     {"shininess", scene.material.shininess}};
    j["ambient_light"] = vec3Json(scene.ambient_light);
    j["lights"] = Json::array();
    for (const Light& light : scene.lights) j["lights"].push_back(lightJson(light, scene.options.convention));

    Json mesh = Json::object();
    if (scene.mesh.shape == MeshShape::Obj) {
        mesh["obj"] = scene.mesh.obj_path;
        if (scene.mesh.detail != MeshDesc{}.detail) mesh["detail"] = scene.mesh.detail;
    } else {
        mesh["shape"] = toString(scene.mesh.shape);
        mesh["detail"] = scene.mesh.detail;
        if (!scene.mesh.obj_path.empty()) mesh["obj"] = scene.mesh.obj_path;
    }
    j["mesh"] = std::move(mesh);

    j["transform"] = {{"translate", vec3Json(scene.transform.translate)},
                      {"rotate_deg", vec3Json(scene.transform.rotate_deg)},
                      {"scale", vec3Json(scene.transform.scale)}};
    j["camera"] = {{"eye", vec3Json(scene.camera.eye)},   {"target", vec3Json(scene.camera.target)},
                   {"up", vec3Json(scene.camera.up)},     {"fov_deg", scene.camera.fov_deg},
                   {"near", scene.camera.near},           {"far", scene.camera.far}};
    j["background"] = vec3Json(scene.background);
    j["options"] = {{"energy_normalized", scene.options.energy_normalized},
                    {"specular", toString(scene.options.specular_approx)},
                    {"terms",
                     {{"ambient", scene.options.terms.ambient},
                      {"diffuse", scene.options.terms.diffuse},
                      {"specular", scene.options.terms.specular}}},
                    {"convention", toString(scene.options.convention)},
                    {"local_viewer", scene.options.local_viewer}};
    j["output"] = {{"srgb", scene.srgb_output}};
    return j;
}

bool isScalar(const Json& j) { return !j.is_array() && !j.is_object(); }

// Pretty printer: nlohmann's own indent puts every array element on its own line; here arrays of
// scalars ([r, g, b]) stay on one line. Scalars are dumped by nlohmann, whose floating-point output
// is the shortest text that reads back to the same double (round-trip exact).
void writePretty(const Json& j, int indent, std::string& out) {
    const std::string pad(static_cast<std::size_t>(indent) + 2, ' ');
    const std::string closing_pad(static_cast<std::size_t>(indent), ' ');
    if (j.is_object()) {
        if (j.empty()) {
            out += "{}";
            return;
        }
        out += "{\n";
        bool first = true;
        for (const auto& [key, value] : j.items()) {
            if (!first) out += ",\n";
            first = false;
            out += pad + Json(key).dump() + ": ";
            writePretty(value, indent + 2, out);
        }
        out += "\n" + closing_pad + "}";
    } else if (j.is_array()) {
        if (j.empty()) {
            out += "[]";
        } else if (std::all_of(j.begin(), j.end(), isScalar)) {
            out += "[";
            for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump();
            out += "]";
        } else {
            out += "[\n";
            for (std::size_t i = 0; i < j.size(); ++i) {
                if (i) out += ",\n";
                out += pad;
                writePretty(j[i], indent + 2, out);
            }
            out += "\n" + closing_pad + "]";
        }
    } else {
        out += j.dump();
    }
}

std::string osError(int error_number) { return std::generic_category().message(error_number); }

}  // namespace

std::string validateAttenuation(const Attenuation& a) {
    const std::string got =
        "got [" + formatNumber(a.constant) + ", " + formatNumber(a.linear) + ", " + formatNumber(a.quadratic) + "]";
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

std::string presetToJson(const Scene& scene) {
    std::string out;
    try {
        writePretty(sceneJson(scene), 0, out);
    } catch (const nlohmann::json::type_error& error) {
        // The only type error dump() raises is a string that is not valid UTF-8 (name or obj path).
        throw PresetError("cannot write preset \"" + scene.name + "\": " + withoutExceptionTag(error.what()));
    }
    out += '\n';
    return out;
}

void savePreset(const Scene& scene, const std::filesystem::path& path) {
    const std::string text = presetToJson(scene);

    // Refuse to write a file that loadPreset would refuse. The OBJ file is not checked: a relative
    // path is relative to the preset's folder, which may be created or filled later.
    try {
        ReadContext context;
        context.check_obj_file = false;
        parseWith(text, std::move(context), "scene");
    } catch (const PresetError& error) {
        throw PresetError("cannot save preset " + path.string() + ": the scene is invalid: " + error.what());
    }

    // The one writer: atomic for a file (through a symlink to its target), in place for a FIFO.
    try {
        writeFile(path, text);
    } catch (const WriteError& error) {
        throw PresetError("cannot save preset " + path.string() + ": " + error.reason());
    }
}

}  // namespace shadelab
