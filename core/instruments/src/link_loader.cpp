// link_loader.cpp — see link_loader.h. The fields go through the contact sheet's planner as one
// single-valued sweep each, so a link's field and a --sweep of the same value are the same edit.
#include "shadelab/link_loader.h"

#include "shadelab/contact_sheet.h"
#include "shadelab/preset.h"
#include "shadelab/scene_link.h"

#include <system_error>
#include <utility>

namespace shadelab {
namespace {

// The planner's words are for --sweep; a link's reader asked for fields.
std::string asLinkMessage(std::string message) {
    const std::string sweep = "--sweep ";
    for (std::size_t at = message.find(sweep); at != std::string::npos; at = message.find(sweep, at)) {
        message.replace(at, sweep.size(), "link field ");
    }
    return message;
}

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
    try {
        std::vector<Sweep> sweeps;
        for (const auto& [field, value] : parameters.fields) {
            sweeps.push_back(parseSweep(field + "=" + value));
            if (sweeps.back().values.size() != 1) {
                throw LinkError("link field " + field + "=" + value + ": one value per field (a ',' outside brackets "
                                "and quotes starts a second one; quote a string that holds one)");
            }
        }
        ContactSheetPlan plan = planContactSheet(out.scene, sweeps, out.base_dir, out.source_name, 1);
        out.scene = std::move(plan.cells.front().scene);
        out.files = std::move(plan.cells.front().resolved_objs);
    } catch (const ContactSheetError& e) {
        throw LinkError(asLinkMessage(e.what()));
    }
    return out;
}

}  // namespace shadelab
