// copy_link.cpp — see copy_link.h.
#include "copy_link.h"

#include "shadelab/preset.h"
#include "shadelab/scene_link.h"

namespace shadelab::app {

LinkOffer offerLink(const Scene& scene, const ResolvedObjs& files, const std::filesystem::path& examples_dir,
                    std::string_view site) {
    LinkOffer offer;
    try {
        const SceneLink link = makeSceneLink(scene, files, examples_dir, site);
        if (link.local_files.empty()) {
            offer.url = link.url;
            offer.status = "Link copied: " + std::to_string(link.url.size()) + " characters (" +
                           (link.format == kDeflatedJsonFormat ? "deflated" : "plain") + " JSON of " +
                           std::to_string(link.json_bytes) + " bytes)";
            return offer;
        }
        offer.status = "No link: the scene uses " + std::to_string(link.local_files.size()) + " file(s) of your own";
        offer.local_files = "A link carries only the examples' own models and textures. This scene uses:\n";
        for (const LinkLocalFile& file : link.local_files) {
            offer.local_files += "  " + file.field + ": " + file.file.string() + "\n";
        }
        offer.local_files += "Download the scene as a preset file instead, and share it with its files.";
    } catch (const std::exception& error) {  // LinkError (too long), PresetError (not valid UTF-8)
        offer.status = std::string("No link: ") + error.what();
    }
    return offer;
}

Scene withFullFilePaths(Scene scene, const ResolvedObjs& files) {
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        Object& object = scene.objects[i];
        if (object.mesh.shape == MeshShape::Obj && !files.at(i).empty()) object.mesh.obj_path = files.at(i).string();
        for (std::optional<TextureMap>* map : {&object.material.diffuse_map, &object.material.specular_map}) {
            if (*map) (*map)->path = files.texture((*map)->path).string();
        }
    }
    return scene;
}

}  // namespace shadelab::app
