// field_edit.h — preset fields set by their path: the one home of the field paths and values that
// `--sweep`, `--animate` and field links (link_loader.h) take.
//
// Contract:
//  * A field path is a preset field as preset messages write it: names joined by '.', array elements
//    as [index] — "material.shininess", "lights[0].color", "lights[0].color[2]". Names are
//    [A-Za-z_][A-Za-z0-9_]*, indices decimal without leading zeros.
//  * A value is JSON (5, 0.5, true, "phong", [1,0,0], {...}); a bare word that is not JSON (phong,
//    blinn-phong) is the string it spells. Anything else that is not JSON (5x, [1,0) is refused.
//  * FieldEditor writes values into the base scene's canonical JSON (presetToJson writes every field,
//    defaults included, so "model" can be set even when a file leaves it out) at the fields' JSON
//    pointers, and reads the result with parsePreset: every value gets the preset loader's own checks
//    and messages. A key the preset does not know is refused, not ignored.
//  * Messages carry no prefix of their own; callers put theirs in front ("--sweep ARG: ").
#pragma once

#include "shadelab/preset.h"
#include "shadelab/scene.h"

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

class FieldEditError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// "lights[0].color" -> "/lights/0/color". Throws FieldEditError naming the path and what is wrong with it.
std::string fieldPathToJsonPointer(const std::string& field_path);

// A value as compact JSON ("5", "\"phong\"", "[1,0,0]"), by the rule above. Throws FieldEditError naming it.
std::string fieldValueJson(const std::string& text);

// Whether two JSON pointers name the same field, or one lies inside the other ("/lights/0" and
// "/lights/0/color").
bool fieldPointersOverlap(const std::string& a, const std::string& b);

struct FieldValue {
    std::string json_pointer;  // fieldPathToJsonPointer of the field
    std::string value;         // compact JSON (fieldValueJson)
};

class FieldEditor {
public:
    // Throws FieldEditError when `base` cannot be written as JSON.
    explicit FieldEditor(const Scene& base);
    ~FieldEditor();
    FieldEditor(const FieldEditor&) = delete;
    FieldEditor& operator=(const FieldEditor&) = delete;

    // Whether `field_path` can be written: every step but the last must exist in the base, an index must
    // be inside its list, and only the last name may be new (apply then says whether the preset knows it).
    // Throws FieldEditError naming the first step that is wrong: "lights[3]: no such element; lights has
    // 2 element(s)".
    void checkField(const std::string& field_path) const;

    // The base with `values` written in, read by parsePreset(`base_dir`, `source_name`). Throws
    // PresetError (the loader's message) or FieldEditError for a key the preset does not know
    // ("material.shinyness: unknown key (not a preset field); did you mean ...").
    LoadedPreset apply(const std::vector<FieldValue>& values, const std::filesystem::path& base_dir,
                       const std::string& source_name) const;

private:
    struct Base;
    std::unique_ptr<Base> base_;
};

}  // namespace shadelab
