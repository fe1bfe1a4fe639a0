// link_loader.h — a link as a preset (docs/links.md): the scene a link holds (scene=, scene_link.h) or
// the example preset it names (preset=lecture/03-plus-specular), with the link's fields set on top
// (material.shininess=64&model=blinn-phong).
//
// Contract:
//  * A field is "FIELD=VALUE" with the field paths and values of --sweep and --animate (field_edit.h):
//    the same checks by the preset loader and the same messages, after "link field FIELD=VALUE: ".
//    Each field once (a field and a part of it count as one).
//  * Everything refused throws LinkError naming the parameter and its fault: a link with no scene=
//    and no preset=, both at once, an example preset that does not exist, a field the preset does not
//    know or a value it refuses, and every fault of the scene data (scene_link.h).
#pragma once

#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

struct LoadedLink {
    Scene scene;
    ResolvedObjs files;                  // LoadedPreset::resolved(): each object's OBJ, the texture folder
    std::vector<std::string> warnings;   // the preset loader's (unknown keys in the scene data)
    std::filesystem::path base_dir;      // where the scene's relative files resolve
    std::string source_name;             // prefixes messages: "link" or the preset's path
};

// `examples_dir` holds the examples a link names (app::examplesDir() in the binaries).
LoadedLink loadLink(std::string_view link, const std::filesystem::path& examples_dir);

}  // namespace shadelab
