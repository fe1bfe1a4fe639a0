// texture_slot_edits.cpp — setting, clearing and checking a material's texture maps (texture_slot_edits.h).
#include "texture_slot_edits.h"

#include "shadelab/mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;

const char* slotKey(MapSlot slot) { return slot == MapSlot::Diffuse ? "diffuse_map" : "specular_map"; }

TextureEncoding slotEncoding(MapSlot slot) {
    return slot == MapSlot::Diffuse ? TextureEncoding::Srgb : TextureEncoding::Linear;
}

std::string slotField(std::size_t object, MapSlot slot) {
    return "objects[" + std::to_string(object) + "].material." + slotKey(slot);
}

std::optional<TextureMap>& slotMap(Material& material, MapSlot slot) {
    return slot == MapSlot::Diffuse ? material.diffuse_map : material.specular_map;
}

const std::optional<TextureMap>& slotMap(const Material& material, MapSlot slot) {
    return slot == MapSlot::Diffuse ? material.diffuse_map : material.specular_map;
}

std::string setMapFile(Scene& scene, std::size_t object, MapSlot slot, const std::string& file,
                       const ResolvedObjs& resolved) {
    if (object >= scene.objects.size())
        return "objects[" + std::to_string(object) + "]: the scene has " + std::to_string(scene.objects.size()) +
               " object(s)";
    const std::string field = slotField(object, slot);
    if (file.empty()) return field + ".file: must name an image file, got \"\"";
    // Read and decode now, as the preset loader does, so a bad file is refused here and not at the
    // next draw.
    try {
        (void)loadTexture(resolved.texture(file), slotEncoding(slot), file);
    } catch (const TextureError& error) {
        return field + ": " + error.what();
    }
    const Object& target = scene.objects[object];
    try {
        const std::string refusal = mapUvRefusal(buildObjectMesh(target.mesh, resolved.at(object)));
        if (!refusal.empty()) return field + ": " + refusal;
    } catch (const std::exception& error) {
        return "objects[" + std::to_string(object) + "].mesh: " + error.what();
    }
    std::optional<TextureMap>& map = slotMap(scene.objects[object].material, slot);
    TextureMap next = map.value_or(TextureMap{});
    next.path = file;
    map = next;
    return {};
}

bool clearMap(Scene& scene, std::size_t object, MapSlot slot) {
    if (object >= scene.objects.size()) return false;
    std::optional<TextureMap>& map = slotMap(scene.objects[object].material, slot);
    if (!map) return false;
    map.reset();
    return true;
}

std::string checkMapOptions(const TextureMap& map) {
    const std::pair<const char*, const glm::dvec2*> fields[] = {{"uv_scale", &map.uv_scale}, {"uv_offset", &map.uv_offset}};
    for (const auto& [name, value] : fields)
        for (int c = 0; c < 2; ++c)
            if (!std::isfinite((*value)[c]))
                return std::string(name) + "[" + std::to_string(c) + "]: must be a finite number";
    return {};
}

std::vector<std::string> listTextureFiles(const fs::path& folder) {
    std::vector<std::string> files;
    if (folder.empty()) return files;
    for (const fs::path& dir : {folder, folder / "textures"}) {
        std::error_code error;
        for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
            std::error_code type_error;
            if (!it->is_regular_file(type_error)) continue;
            std::string ext = it->path().extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
            if (ext != ".png" && ext != ".jpg" && ext != ".jpeg") continue;
            files.push_back(it->path().lexically_relative(folder).generic_string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace shadelab::app
