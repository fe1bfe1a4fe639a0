// mesh_fit.h — the meshes of a scene's objects: fitting into the unit sphere, bounds in world space,
// and where each object's OBJ file lies.
//
// Contract: no GL. Bounds are the conservative spheres of boundingSphere (mesh.h) moved by the
// object's model matrix (camera.h: T * Rz * Ry * Rx * S), so a world sphere holds every vertex.
#pragma once

#include "shadelab/mesh.h"
#include "shadelab/scene.h"

#include <cstddef>
#include <filesystem>
#include <vector>

namespace shadelab {

// Where each object's OBJ file is (the preset loader resolves them: LoadedPreset::resolved_objs).
// at(i): per_object[i] when it exists and is not empty, else `all`. An empty result means "obj_path as
// written". The one-path form (`all`) serves scenes with one OBJ object; objects that are built-in
// shapes ignore their entry.
struct ResolvedObjs {
    std::vector<std::filesystem::path> per_object;
    std::filesystem::path all;
    // The folder relative texture map paths are resolved against (the preset's folder,
    // LoadedPreset::texture_dir); empty: relative to the working directory.
    std::filesystem::path texture_dir;
    // Objects (indices into scene.objects) whose model is known not to load, such as an OBJ file that
    // is missing or does not parse: the renderer and sceneBounds leave them out, so the other objects
    // still draw (the explorer marks these itself).
    std::vector<std::size_t> not_loaded;
    bool isNotLoaded(std::size_t object) const;
    ResolvedObjs() = default;
    ResolvedObjs(std::filesystem::path one) : all(std::move(one)) {}  // NOLINT: implicit on purpose
    ResolvedObjs(std::vector<std::filesystem::path> each) : per_object(std::move(each)) {}  // NOLINT
    std::filesystem::path at(std::size_t object) const;
    bool operator==(const ResolvedObjs&) const = default;
    // A map's file: `map_path` itself when absolute (or texture_dir is empty), else texture_dir / map_path.
    std::filesystem::path texture(const std::string& map_path) const;
    // The empty one: every path as written, every object loaded.
    static const ResolvedObjs& asWritten();
};

// What the renderer needs to draw a scene, as one value: the scene and where its objects' files lie
// (the Renderer's draw, render and precompile calls take it). A view: it refers to both and copies
// neither (two pointers, cheap to hand down each frame), so it is valid only while both live. Pass it
// down a call; never keep it past the call.
struct SceneView {
    SceneView(const Scene& s, const ResolvedObjs& r) : scene(s), resolved(r) {}
    // A scene whose OBJ and texture paths are used as written (ResolvedObjs::asWritten).
    SceneView(const Scene& s) : scene(s), resolved(ResolvedObjs::asWritten()) {}  // NOLINT: implicit on purpose
    const Scene& scene;
    const ResolvedObjs& resolved;
};

// Moves and scales `mesh` uniformly so that boundingSphere(mesh) has centre 0 and radius 1 (normals are
// unchanged: a uniform scale keeps them). A mesh with radius 0 (empty, or a single point) is only
// moved to the origin.
void fitToUnitSphere(MeshData& mesh);

// buildMesh (mesh.h), then fitToUnitSphere when desc.fit. Throws MeshError as buildMesh.
MeshData buildObjectMesh(const MeshDesc& desc, const std::filesystem::path& resolved_obj = {});

// An object-space sphere moved by the model matrix of `transform`: centre transformed, radius times
// max |scale| (rotations keep lengths).
BoundingSphere transformedSphere(const BoundingSphere& object_space, const Transform& transform);

// The smallest sphere holding both (a sphere of radius < 0 counts as empty).
BoundingSphere enclosingSphere(const BoundingSphere& a, const BoundingSphere& b);

// World-space bounds of one object, and of every object of a scene but those resolved.not_loaded names
// (radius -1 when none is left). Build the meshes (throw MeshError as buildObjectMesh).
BoundingSphere objectBounds(const Object& object, const std::filesystem::path& resolved_obj = {});
BoundingSphere sceneBounds(const Scene& scene, const ResolvedObjs& resolved = {});

}  // namespace shadelab
