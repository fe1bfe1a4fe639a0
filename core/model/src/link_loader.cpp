// link_loader.cpp — see link_loader.h. The fields go through the FieldEditor that --sweep and
// --animate use (field_edit.h): each value alone first, so that a refusal names its own parameter,
// then all of them together.
#include "shadelab/link_loader.h"

#include "shadelab/field_edit.h"
#include "shadelab/preset.h"
#include "shadelab/scene_link.h"

#include <system_error>
#include <utility>

namespace shadelab {
namespace {

LoadedLink baseOf(const LinkParameters& parameters, const std::filesystem::path& examples_dir) {
    LoadedLink out;
    LoadedPreset loaded;
    if (parameters.scene) {
        if (parameters.preset) {
            throw LinkError("the link gives both scene= and preset=" + *parameters.preset + "; it starts from one of them");
        }
        loaded = loadScenePayload(*parameters.scene, examples_dir);
        out.base_dir = examples_dir;
        out.source_name = "link";
    } else if (parameters.preset) {
        const std::filesystem::path file = linkPresetPath(*parameters.preset, examples_dir);
        std::error_code error;
        if (!std::filesystem::is_regular_file(file, error)) {
            throw LinkError("link parameter preset=" + *parameters.preset + ": no such example preset (" + file.string() + ")");
        }
        try {
            loaded = loadPreset(file);
        } catch (const PresetError& e) {
            throw LinkError("link parameter preset=" + *parameters.preset + ": " + e.what());
        }
        out.base_dir = file.parent_path();
        out.source_name = file.string();
    } else {
        throw LinkError("the link names no scene: it needs scene=... (Copy link) or preset=NAME (an example, e.g. "
                        "preset=lecture/03-plus-specular)");
    }
    out.scene = std::move(loaded.scene);
    out.files = loaded.resolved();
    out.warnings = std::move(loaded.warnings);
    return out;
}

}  // namespace

LoadedLink loadLink(std::string_view link, const std::filesystem::path& examples_dir) {
    const LinkParameters parameters = parseLinkParameters(link);
    LoadedLink out = baseOf(parameters, examples_dir);
    if (parameters.fields.empty()) return out;
    std::unique_ptr<FieldEditor> editor;
    try {
        editor = std::make_unique<FieldEditor>(out.scene);
    } catch (const FieldEditError& e) {
        throw LinkError(e.what());
    }
    std::vector<FieldValue> values;
    std::vector<std::string> named;  // "link field F=V" of each value, for messages
    for (const auto& [field, value] : parameters.fields) {
        const std::string parameter = "link field " + field + "=" + value;
        try {
            FieldValue set{fieldPathToJsonPointer(field), fieldValueJson(value)};
            for (std::size_t i = 0; i < values.size(); ++i) {
                if (fieldPointersOverlap(values[i].json_pointer, set.json_pointer)) {
                    throw LinkError(parameter + ": " + field + " overlaps " + parameters.fields[i].first +
                                    " of the earlier " + named[i] + "; set each field once");
                }
            }
            editor->checkField(field);
            (void)editor->apply({set}, out.base_dir, out.source_name);
            values.push_back(std::move(set));
            named.push_back(parameter);
        } catch (const FieldEditError& e) {
            throw LinkError(parameter + ": " + e.what());
        } catch (const PresetError& e) {
            throw LinkError(parameter + ": " + e.what());
        }
    }
    try {
        LoadedPreset loaded = editor->apply(values, out.base_dir, out.source_name);
        out.scene = std::move(loaded.scene);
        out.files = loaded.resolved();
    } catch (const PresetError& e) {
        throw LinkError("the link's fields together: " + std::string(e.what()));
    } catch (const FieldEditError& e) {
        throw LinkError("the link's fields together: " + std::string(e.what()));
    }
    return out;
}

}  // namespace shadelab
