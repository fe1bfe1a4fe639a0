// preset.h — reading and writing scenes as JSON presets (schema version 1, docs/presets.md).
//
// Contract:
//  * loadPreset validates everything. A bad file throws PresetError whose message names the field path
//    and its value, e.g. "lights[1].attenuation: a + b·d + c·d² must stay > 0 for d ≥ 0, got [0, 0, 0]".
//    It never crashes and never clamps silently. Unknown keys are reported in `warnings`.
//  * savePreset is atomic: it writes "<path>.tmp-XXXX" in the same folder, flushes it, then renames it
//    over `path`. A failed save leaves the previous file untouched and throws PresetError.
//  * save(load(x)) reproduces every value exactly (doubles are written with round-trip precision).
#pragma once

#include "shadelab/scene.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

class PresetError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct LoadedPreset {
    Scene scene;
    std::vector<std::string> warnings;   // e.g. "material.glossiness: unknown key (ignored)"
    std::filesystem::path resolved_obj;  // absolute OBJ path when scene.mesh.shape == Obj, else empty
};

// Parses JSON text. `base_dir` resolves a relative "obj" path. `source_name` prefixes messages.
LoadedPreset parsePreset(const std::string& json_text, const std::filesystem::path& base_dir = {},
                         const std::string& source_name = "preset");
LoadedPreset loadPreset(const std::filesystem::path& path);

// Serialises every field (defaults included) as schema version 1.
std::string presetToJson(const Scene& scene);
void savePreset(const Scene& scene, const std::filesystem::path& path);

// Validation shared with the UI: returns an empty string when valid, else the message (without a path
// prefix), e.g. "a + b·d + c·d² must stay > 0 for d ≥ 0, got [0, 0, 0]".
std::string validateAttenuation(const Attenuation& a);

}  // namespace shadelab
