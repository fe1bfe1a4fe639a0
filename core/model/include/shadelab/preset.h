// preset.h — reading and writing scenes as JSON presets (schema versions 1 and 2, docs/presets.md).
//
// Version 1 holds one object: "material", "mesh" and "transform" at the top level. Version 2 holds
// "objects": [{"name", "mesh", "material", "transform"}, ...] (1..kMaxObjects entries) and adds
// texture maps. "mesh": {"fit": true} is read in both. A version 1 file loads as a scene of one object
// with an empty name.
//
// Contract:
//  * loadPreset validates everything. A bad file throws PresetError whose message names the field path
//    and its value, e.g. "lights[1].attenuation: a + b·d + c·d² must stay > 0 for d ≥ 0, got [0, 0, 0]".
//    It never crashes and never clamps silently. Unknown keys are reported in `warnings`.
//  * savePreset writes through the one file writer (file_writer.h): a file is replaced atomically (a
//    symlink's target, keeping the link), a FIFO is written in place. A failed save leaves the previous
//    file untouched and throws PresetError naming the path and the OS's reason.
//  * save(load(x)) reproduces every value exactly (doubles are written with round-trip precision), and
//    load(save(scene)) == scene for every scene that passes validation.
//  * Messages have the form "<source>: <field path>: <what is wrong>, got <value>"; warnings carry the
//    field path only. The full schema, ranges and defaults are in docs/presets.md.
#pragma once

#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

// The newest schema version this build reads and writes ("shadelab": 2); it reads version 1 too.
inline constexpr int kPresetSchemaVersion = 2;

// Preset files larger than this are refused before they are read.
inline constexpr std::uintmax_t kMaxPresetFileBytes = 16u * 1024u * 1024u;

class PresetError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct LoadedPreset {
    Scene scene;
    std::vector<std::string> warnings;   // e.g. "material.glossiness: unknown key (ignored)"
    // The absolute OBJ path of each object (parallel to scene.objects; empty for a built-in shape),
    // and the first non-empty one (the one-object form).
    std::vector<std::filesystem::path> resolved_objs;
    std::filesystem::path resolved_obj;
    // The folder a material's relative texture map paths belong to (the preset's; empty for text parsed
    // without a base folder: the working directory). Give it to the renderer as ResolvedObjs::texture_dir.
    std::filesystem::path texture_dir;
    // What the renderer needs to find this preset's files: resolved_objs and texture_dir together.
    ResolvedObjs resolved() const;
    // With ObjFileCheck::Report: the message loadPreset would otherwise have thrown for the OBJ file,
    // word for word (e.g. "a.json: mesh.obj: file not found: /p/a.obj (from \"a.obj\")"); else empty.
    std::string obj_error;
};

// What loadPreset does when the mesh names an OBJ file that does not exist or is not a regular file.
// Throw: the preset is refused (PresetError), as shadelab-render does. Report: the scene loads, its
// mesh reference untouched, and LoadedPreset::obj_error says what is wrong, so an editor can open the
// preset, show the problem and save the reference back unchanged. Every other problem throws in both.
enum class ObjFileCheck { Throw, Report };

// Parses JSON text. `base_dir` resolves a relative "obj" path. `source_name` prefixes messages.
LoadedPreset parsePreset(const std::string& json_text, const std::filesystem::path& base_dir = {},
                         const std::string& source_name = "preset");
LoadedPreset loadPreset(const std::filesystem::path& path);  // ObjFileCheck::Throw
LoadedPreset loadPreset(const std::filesystem::path& path, ObjFileCheck obj_check);

// Serialises every field (defaults included), pretty-printed, keys in schema order. The version written
// is 1 when the scene still fits it (one object with an empty name and no texture maps) and was not read from
// a version 2 file (scene.origin); else 2. So save(load(x)) of a version 1 file is version 1, byte for
// byte, and a scene of several objects is version 2.
// Fields a light's type does not use (e.g. a point light's cutoff_deg), a built-in shape's obj_path and
// an OBJ mesh's detail are written only when they differ from their defaults, so files stay tidy and
// the explorer can still switch a light or mesh back without losing values. Likewise a light's
// "ambient" (used by the "opengl" convention only) is written under that convention or when non-zero. Throws PresetError when a
// string is not valid UTF-8 (JSON cannot hold it).
std::string presetToJson(const Scene& scene);
// The same fields as presetToJson on one line with no spaces and no final newline, for a link
// (scene_link.h). Throws PresetError as presetToJson does.
std::string presetToCompactJson(const Scene& scene);

// The message of a JSON library exception without its tag: "[json.exception.parse_error.101] parse
// error at line 3, column 5: ..." -> "parse error at line 3, column 5: ...". Preset and sweep
// messages quote JSON errors this way.
std::string withoutExceptionTag(const char* what);
// Atomic save (see the contract above). `path` may be a symlink: its target is replaced.
void savePreset(const Scene& scene, const std::filesystem::path& path);

// The smallest attenuation constant a that validation accepts. The GPU divides by A(d) in float: with
// a >= 1e-9 and every preset number within ±1e9, I/A(d) times the largest material and energy factor
// stays below 1e36, far from float's 3.4e38 (docs/accuracy.md). Below it float would overflow to Inf
// (a = 1e-30, I = 1e9) or hold a as 0 and drop the light (a < 1.2e-38), while the reference in double
// would light the object with 1e38 and more.
inline constexpr double kMinAttenuationConstant = 1e-9;

// Validation shared with the UI: returns an empty string when valid, else the message (without a path
// prefix), e.g. "a + b·d + c·d² must stay > 0 for d ≥ 0, got [0, 0, 0]". Requires finite a, b, c >= 0
// and a >= kMinAttenuationConstant.
std::string validateAttenuation(const Attenuation& a);

}  // namespace shadelab
