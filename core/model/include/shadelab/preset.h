// preset.h — reading and writing scenes as JSON presets (schema version 1, docs/presets.md).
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

#include "shadelab/scene.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

// The schema version this build reads and writes ("shadelab": 1).
inline constexpr int kPresetSchemaVersion = 1;

// Preset files larger than this are refused before they are read.
inline constexpr std::uintmax_t kMaxPresetFileBytes = 16u * 1024u * 1024u;

class PresetError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct LoadedPreset {
    Scene scene;
    std::vector<std::string> warnings;   // e.g. "material.glossiness: unknown key (ignored)"
    std::filesystem::path resolved_obj;  // absolute OBJ path when scene.mesh.shape == Obj, else empty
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

// Serialises every field (defaults included) as schema version 1, pretty-printed, keys in schema order.
// Fields a light's type does not use (e.g. a point light's cutoff_deg), a built-in shape's obj_path and
// an OBJ mesh's detail are written only when they differ from their defaults, so files stay tidy and
// the explorer can still switch a light or mesh back without losing values. Likewise a light's
// "ambient" (used by the "opengl" convention only) is written under that convention or when non-zero. Throws PresetError when a
// string is not valid UTF-8 (JSON cannot hold it).
std::string presetToJson(const Scene& scene);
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
