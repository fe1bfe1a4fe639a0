// copy_link.h — File > Copy link: what the explorer puts in the clipboard, or says instead, for the
// scene being edited (the link itself is the core's, scene_link.h). No ImGui, no GLFW.
#pragma once

#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace shadelab::app {

struct LinkOffer {
    std::string url;             // for the clipboard; empty when no link can be made
    std::string status;          // the status line: "Link copied: 1234 characters ..." or why not
    // When the scene uses files of the user's own: the Copy link dialog's text naming each one (field and
    // file), which offers Download (Save as) instead; else empty.
    std::string local_files;
};

// `files` resolves the scene's OBJ and texture paths (the explorer's resolvedObjects()); `examples_dir`
// is examplesDir(); `site` is webSiteUrl(). Never throws: a scene that cannot become a link says why in
// `status`.
LinkOffer offerLink(const Scene& scene, const ResolvedObjs& files, const std::filesystem::path& examples_dir,
                    std::string_view site);

// `scene` with each OBJ and texture map named by the file `files` resolves it to (a link's scene, whose
// names are relative to the examples folder, opened as an untitled document that resolves against the
// working directory). A built-in shape's unused OBJ path is left as it is.
Scene withFullFilePaths(Scene scene, const ResolvedObjs& files);

}  // namespace shadelab::app
