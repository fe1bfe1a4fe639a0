// preset_fields.h — the pieces the preset reader and writer share (private to core/model).
//
// The reader walks the document with an explicit field path ("objects[1].material") so every
// message can name the field and its value. Every key a reader asks for is remembered as known; the
// keys left over in an object are reported as warnings (with a "did you mean" for near misses).
#pragma once

#include "shadelab/number_format.h"
#include "shadelab/preset.h"
#include "shadelab/scene.h"
#include "shadelab/texture.h"
#include "shadelab/validity.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <ranges>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::preset_detail {

namespace fs = std::filesystem;
// ordered_json keeps the file's key order, so warnings come out in reading order and the writer
// emits keys in schema order.
using Json = nlohmann::ordered_json;

// Limits that are part of the schema (docs/presets.md quotes them). The ranges of the numbers and
// vectors themselves are validity.h's (kMaxSceneMagnitude, kMinVectorLength, kMinUpSine).
// "detail" left out of an icosphere mesh: 4 subdivisions (5120 triangles), a smooth sphere.
inline constexpr int kDefaultIcosphereDetail = 4;
// Messages quote at most this many characters of a value.
inline constexpr std::size_t kMaxQuotedChars = 80;
// Keys in messages and warnings are cut after this many bytes (a key may be megabytes long).
inline constexpr std::size_t kMaxQuotedKeyChars = 64;

// Formatting values for messages.
// A JSON value as a message quotes it: "[1, 0]", "\"smooth\"", "-3". Long values are shortened.
std::string describe(const Json& value);
std::string shortenedKey(std::string_view key);
std::string joinPath(const std::string& parent, std::string_view key);
std::size_t editDistance(std::string_view a, std::string_view b);
std::string osError(int error_number);

// "a", "b" or "c" — the accepted names of an enum, in the order given (any sized range of its values).
template <typename Values>
std::string choiceList(const Values& values) {
    std::string out;
    std::size_t i = 0;
    for (auto v : values) {
        if (i > 0) out += (i + 1 == values.size()) ? " or " : ", ";
        out += '"';
        out += toString(v);
        out += '"';
        ++i;
    }
    return out;
}

// Thrown inside the reader with the path and the detail; parsePreset adds the source prefix.
struct FieldError {
    std::string path;
    std::string detail;
};

[[noreturn]] inline void fail(const std::string& path, std::string detail) {
    throw FieldError{path, std::move(detail)};
}

// A validity rule's verdict (validity.h): fails at `path` when it names a problem.
inline void failIf(const std::string& path, const std::string& problem) {
    if (!problem.empty()) fail(path, problem);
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
    fs::path resolved_obj;                // of the mesh read last (empty for a built-in shape)
    std::vector<fs::path> resolved_objs;  // one per object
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
    void warnAboutUnknownKeys();

private:
    const Json& object_;
    std::string path_;
    ReadContext& context_;
    std::set<std::string, std::less<>> known_;
};


double readNumber(const Json& value, const std::string& path);  // finite, within ±1e9
// A JSON integer as int64, or nothing when it does not fit (nlohmann stores non-negative integers as
// uint64, so 2^63 and above would wrap if read as signed).
std::optional<std::int64_t> integerValue(const Json& value);
bool readBool(const Json& value, const std::string& path);
std::string readString(const Json& value, const std::string& path);
Vec3 readVec3(const Json& value, const std::string& path);       // 3 finite numbers within ±1e9
Vec3 readColour(const Json& value, const std::string& path);     // ... each >= 0
Vec3 readDirection(const Json& value, const std::string& path);  // ... of length >= kMinVectorLength

template <typename Values>
auto readEnum(const Json& value, const std::string& path, const Values& values) {
    std::ranges::range_value_t<Values> out{};
    if (!value.is_string() || !parse(value.get<std::string>(), out)) {
        fail(path, "expected " + choiceList(values) + ", got " + describe(value));
    }
    return out;
}

// Optional members: the field keeps its current (default) value when the key is absent.
void optionalNumber(ObjectReader& object, std::string_view key, double& field);
void optionalBool(ObjectReader& object, std::string_view key, bool& field);
void optionalColour(ObjectReader& object, std::string_view key, Vec3& field);
void optionalVec3(ObjectReader& object, std::string_view key, Vec3& field);

// Texture maps (preset_maps.cpp). readTextureMap reads {"file", "uv_scale", "uv_offset", "wrap",
// "filter"}, or a string as {"file": string} (MapForm::file_name_only, which textureMapJson keeps while
// the map has every other default), and, when context.check_obj_file, decodes the file (relative to context.base_dir) so that
// a bad one fails with the map's path. checkMapsHaveUvs refuses a map on a mesh without uvs
// (missingUvReason in mesh.h), naming `path`.material.diffuse_map or .specular_map.
TextureMap readTextureMap(const Json& value, const std::string& path, ReadContext& context, TextureEncoding encoding);
void checkMapsHaveUvs(const Object& object, const std::string& path, const ReadContext& context,
                      const fs::path& resolved_obj);
Json textureMapJson(const TextureMap& map);

// Parses and validates a whole document (preset_read.cpp); savePreset checks what it writes with it.
LoadedPreset parseWith(const std::string& json_text, ReadContext context, const std::string& source_name);

}  // namespace shadelab::preset_detail
