// scene_objects.cpp — object list edits and framing (scene_objects.h).
#include "scene_objects.h"

#include "document.h"
#include "shadelab/framing.h"

#include <algorithm>
#include <exception>
#include <utility>

namespace shadelab::app {

std::size_t clampSelection(const Scene& scene, std::size_t selected) {
    if (scene.objects.empty()) return 0;
    return std::min(selected, scene.objects.size() - 1);
}

namespace {
// "name", or "name 2", "name 3", ... : the first not yet taken ("cube 2" counts on from "cube").
std::string freeName(const Scene& scene, std::string base) {
    const std::size_t space = base.find_last_of(' ');
    if (space != std::string::npos && space + 1 < base.size() &&
        base.find_first_not_of("0123456789", space + 1) == std::string::npos)
        base.erase(space);
    auto taken = [&](const std::string& name) {
        return std::any_of(scene.objects.begin(), scene.objects.end(), [&](const Object& o) { return o.name == name; });
    };
    if (!taken(base)) return base;
    for (int i = 2;; ++i)
        if (!taken(base + " " + std::to_string(i))) return base + " " + std::to_string(i);
}

std::size_t append(Scene& scene, Object object, std::size_t selected) {
    if (scene.objects.size() >= kMaxObjects) return selected;
    scene.objects.push_back(std::move(object));
    return scene.objects.size() - 1;
}
}  // namespace

std::size_t addShape(Scene& scene, MeshShape shape, std::size_t selected) {
    Object object;
    object.name = freeName(scene, toString(shape));
    object.mesh.shape = shape;
    object.mesh.detail = shape == MeshShape::Icosphere ? 3 : shape == MeshShape::Cube ? 1 : shape == MeshShape::Plane ? 8 : 32;
    return append(scene, std::move(object), selected);
}

std::size_t addObj(Scene& scene, const std::string& obj_path, std::size_t selected) {
    Object object;
    const std::string stem = std::filesystem::path(obj_path).stem().string();
    object.name = freeName(scene, stem.empty() ? std::string("model") : stem);
    object.mesh.shape = MeshShape::Obj;
    object.mesh.obj_path = obj_path;
    object.mesh.fit = true;
    return append(scene, std::move(object), selected);
}

std::size_t duplicateObject(Scene& scene, std::size_t index) {
    if (index >= scene.objects.size() || scene.objects.size() >= kMaxObjects) return clampSelection(scene, index);
    Object copy = scene.objects[index];
    copy.name = freeName(scene, copy.name.empty() ? std::string("object") : copy.name);
    scene.objects.insert(scene.objects.begin() + static_cast<std::ptrdiff_t>(index) + 1, std::move(copy));
    return index + 1;
}

std::size_t deleteObject(Scene& scene, std::size_t index) {
    if (scene.objects.size() <= 1 || index >= scene.objects.size()) return clampSelection(scene, index);
    scene.objects.erase(scene.objects.begin() + static_cast<std::ptrdiff_t>(index));
    return clampSelection(scene, index);
}

std::size_t moveObject(Scene& scene, std::size_t index, int direction) {
    if (index >= scene.objects.size()) return clampSelection(scene, index);
    if (direction < 0 && index > 0) {
        std::swap(scene.objects[index], scene.objects[index - 1]);
        return index - 1;
    }
    if (direction > 0 && index + 1 < scene.objects.size()) {
        std::swap(scene.objects[index], scene.objects[index + 1]);
        return index + 1;
    }
    return index;
}

bool shareMaterial(Scene& scene, std::size_t index) {
    if (index >= scene.objects.size()) return false;
    const Material material = scene.objects[index].material;
    bool changed = false;
    for (Object& object : scene.objects) {
        if (object.material == material) continue;
        object.material = material;
        changed = true;
    }
    return changed;
}

std::optional<MeshFailure> firstMeshFailure(const Scene& scene, const ResolvedObjs& resolved) {
    std::vector<std::pair<MeshDesc, std::filesystem::path>> built;  // descriptions already found good
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (resolved.isNotLoaded(i)) continue;  // already known
        const MeshDesc& desc = scene.objects[i].mesh;
        const std::filesystem::path path = desc.shape == MeshShape::Obj ? resolved.at(i) : std::filesystem::path{};
        if (std::find(built.begin(), built.end(), std::pair{desc, path}) != built.end()) continue;
        try {
            if (buildObjectMesh(desc, path).triangleCount() == 0) return MeshFailure{i, "mesh has no triangles"};
        } catch (const std::exception& e) {
            return MeshFailure{i, e.what()};
        }
        built.emplace_back(desc, path);
    }
    return std::nullopt;
}

std::vector<MeshDesc> meshesOf(const Scene& scene) {
    std::vector<MeshDesc> meshes;
    meshes.reserve(scene.objects.size());
    for (const Object& object : scene.objects) meshes.push_back(object.mesh);
    return meshes;
}

std::string objectLabel(std::size_t index, const std::string& name) {
    return "object " + std::to_string(index + 1) + (name.empty() ? std::string() : ", \"" + name + "\"");
}

ResolvedObjs resolvedObjs(const Scene& scene, const std::filesystem::path& base_dir) {
    std::vector<std::filesystem::path> paths;
    for (const Object& object : scene.objects)
        paths.push_back(object.mesh.shape == MeshShape::Obj ? resolveObjPath(object.mesh, base_dir) : std::filesystem::path{});
    ResolvedObjs resolved(std::move(paths));
    resolved.texture_dir = base_dir;  // maps resolve against the document's folder, as the loader's do
    return resolved;
}

Camera framedCamera(const Scene& scene, const ResolvedObjs& resolved, std::optional<std::size_t> object, double aspect,
                    std::string* error) {
    try {
        BoundingSphere bounds;
        if (object && *object < scene.objects.size())
            bounds = objectBounds(scene.objects[*object], resolved.at(*object));
        else
            bounds = sceneBounds(scene, resolved);
        if (bounds.radius < 0.0) return scene.camera;
        return frameSphere(scene.camera, bounds, aspect > 0.0 ? aspect : 1.0);
    } catch (const std::exception& e) {
        if (error) *error = e.what();
        return scene.camera;
    }
}

}  // namespace shadelab::app
