// texture_slot_edits.h — the edits behind the panel's texture slots: set a map's file, clear it, and
// change its options, each as a change of the Scene value (so the explorer's undo history records it
// like any other panel edit). No ImGui, no GL.
//
// Contract:
//  * A slot is an object's diffuse map (a colour texture, sRGB-decoded) or specular map (linear).
//  * setMapFile reads and decodes the file first, as the preset loader does, and checks that the
//    object's mesh has texture coordinates. On any problem the Scene is left exactly as it was and
//    the message names the field, the file and the reason, in the loader's words:
//      objects[0].material.diffuse_map: cannot read "wood.png": file not found
//      objects[1].material.specular_map: a texture map needs texture coordinates, and the mesh has no
//      texture coordinates (no face has vt)
//    A new map starts with the options of the slot's current map, if it has one, else TextureMap's
//    defaults. The file is stored as written (relative paths are relative to the document's folder,
//    ResolvedObjs::texture_dir), as a preset stores it.
//  * checkMapOptions refuses a uv_scale or uv_offset with a component that is not a finite number.
#pragma once

#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"
#include "shadelab/texture.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

enum class MapSlot { Diffuse, Specular };

const char* slotKey(MapSlot slot);              // "diffuse_map", "specular_map"
TextureEncoding slotEncoding(MapSlot slot);     // Srgb for the diffuse map, Linear for the specular map
// The field path of a slot, as the loader names it: "objects[2].material.diffuse_map".
std::string slotField(std::size_t object, MapSlot slot);

std::optional<TextureMap>& slotMap(Material& material, MapSlot slot);
const std::optional<TextureMap>& slotMap(const Material& material, MapSlot slot);

// Sets the slot's file (see the top of this file). Returns "" when the Scene was changed, else the
// message (and the Scene is unchanged). `object` out of range is a message too.
std::string setMapFile(Scene& scene, std::size_t object, MapSlot slot, const std::string& file,
                       const ResolvedObjs& resolved);
// Removes the slot's map. Returns whether the Scene changed.
bool clearMap(Scene& scene, std::size_t object, MapSlot slot);

// "" when `map`'s options are acceptable, else what is wrong ("uv_scale[1]: must be a finite number").
std::string checkMapOptions(const TextureMap& map);

// Image files (.png, .jpg, .jpeg) to offer for a slot: those in `folder` and in its "textures"
// sub-folder, as paths relative to `folder`, sorted. Unreadable folders give none.
std::vector<std::string> listTextureFiles(const std::filesystem::path& folder);

}  // namespace shadelab::app
