// scene_objects.h — the explorer's edits of a scene's object list, each a change of the Scene value
// (so an edit history can keep snapshots), and framing the camera on the selection or the scene.
// No UI here: objects_section.cpp draws the controls.
#pragma once

#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

// `selected` kept inside the list (the last object when it is past the end); a scene always holds at
// least one object in the explorer, so the result is a valid index once the list is not empty.
std::size_t clampSelection(const Scene& scene, std::size_t selected);

// Each returns the index of the object to select afterwards. A scene at kMaxObjects gets no new
// object (the index of the selection is returned unchanged).
// A built-in shape, named after it ("sphere 2"), at the origin with the default material.
std::size_t addShape(Scene& scene, MeshShape shape, std::size_t selected);
// An OBJ file, fitted into the unit sphere (MeshDesc::fit), named after the file's stem.
std::size_t addObj(Scene& scene, const std::string& obj_path, std::size_t selected);
std::size_t duplicateObject(Scene& scene, std::size_t index);  // the copy follows the original
// Removes the object unless it is the only one (the explorer always shows at least one object).
std::size_t deleteObject(Scene& scene, std::size_t index);
// Swaps with the neighbour before (-1) or after (+1); at an end nothing changes.
std::size_t moveObject(Scene& scene, std::size_t index, int direction);

// "Same material for all": every object gets the material of scene.objects[index]. Returns whether
// anything changed.
bool shareMaterial(Scene& scene, std::size_t index);

// How a message names the object at `index` (0-based) called `name`: "object 2, \"statue\"", or
// "object 2" when it has no name.
std::string objectLabel(std::size_t index, const std::string& name);

// Where each object's OBJ file and texture maps are, resolved against the document's folder (document.h).
ResolvedObjs resolvedObjs(const Scene& scene, const std::filesystem::path& base_dir);

// The first object whose mesh cannot be built (buildObjectMesh: an OBJ file that is missing or does
// not parse, a mesh without triangles), with the reason; nullopt when every mesh builds. Objects that
// resolved.not_loaded names are passed over (already known). Builds each distinct mesh description
// once, so call it when a draw has failed, not every frame.
struct MeshFailure {
    std::size_t object = 0;
    std::string message;
};
std::optional<MeshFailure> firstMeshFailure(const Scene& scene, const ResolvedObjs& resolved);

// Each object's mesh description, in order (what the explorer goes back to when an edit is refused).
std::vector<MeshDesc> meshesOf(const Scene& scene);

// The camera framed (framing.h) on one object, or on the whole scene when `object` is empty, for a view
// of `aspect` = width / height. Keeps the camera when a mesh cannot be built (and says why in `error`).
Camera framedCamera(const Scene& scene, const ResolvedObjs& resolved, std::optional<std::size_t> object, double aspect,
                    std::string* error = nullptr);

}  // namespace shadelab::app
