// mesh_fit.cpp — fitting meshes into the unit sphere and the world bounds of objects (mesh_fit.h).
#include "shadelab/mesh_fit.h"

#include "shadelab/camera.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace shadelab {

std::filesystem::path ResolvedObjs::at(std::size_t object) const {
    if (object < per_object.size() && !per_object[object].empty()) return per_object[object];
    return all;
}

bool ResolvedObjs::isNotLoaded(std::size_t object) const {
    return std::find(not_loaded.begin(), not_loaded.end(), object) != not_loaded.end();
}

std::filesystem::path ResolvedObjs::texture(const std::string& map_path) const {
    const std::filesystem::path path(map_path);
    if (path.is_absolute() || texture_dir.empty()) return path;
    return texture_dir / path;
}

const ResolvedObjs& ResolvedObjs::asWritten() {
    static const ResolvedObjs none;
    return none;
}

void fitToUnitSphere(MeshData& mesh) {
    const BoundingSphere bounds = boundingSphere(mesh);
    // In double, then rounded once: the fitted positions are as exact as float allows.
    const double scale = bounds.radius > 0.0 ? 1.0 / bounds.radius : 1.0;
    for (Vertex& v : mesh.vertices) v.position = glm::vec3((glm::dvec3(v.position) - bounds.center) * scale);
}

MeshData buildObjectMesh(const MeshDesc& desc, const std::filesystem::path& resolved_obj) {
    MeshData mesh = buildMesh(desc, resolved_obj);
    if (desc.fit) fitToUnitSphere(mesh);
    return mesh;
}

BoundingSphere transformedSphere(const BoundingSphere& object_space, const Transform& transform) {
    const Vec3& s = transform.scale;
    const double stretch = std::max({std::abs(s.x), std::abs(s.y), std::abs(s.z)});
    const glm::dvec4 centre = modelMatrix(transform) * glm::dvec4(object_space.center, 1.0);
    return {Vec3(centre), object_space.radius * stretch};
}

BoundingSphere enclosingSphere(const BoundingSphere& a, const BoundingSphere& b) {
    if (a.radius < 0.0) return b;
    if (b.radius < 0.0) return a;
    const Vec3 offset = b.center - a.center;
    const double distance = glm::length(offset);
    if (distance + b.radius <= a.radius) return a;  // b inside a
    if (distance + a.radius <= b.radius) return b;  // a inside b
    const double radius = 0.5 * (distance + a.radius + b.radius);
    // distance > 0 here: equal centres always nest one sphere in the other.
    return {a.center + offset * ((radius - a.radius) / distance), radius};
}

BoundingSphere objectBounds(const Object& object, const std::filesystem::path& resolved_obj) {
    return transformedSphere(boundingSphere(buildObjectMesh(object.mesh, resolved_obj)), object.transform);
}

BoundingSphere sceneBounds(const Scene& scene, const ResolvedObjs& resolved) {
    BoundingSphere bounds{Vec3{0.0}, -1.0};
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        if (!resolved.isNotLoaded(i)) bounds = enclosingSphere(bounds, objectBounds(scene.objects[i], resolved.at(i)));
    return bounds;
}

}  // namespace shadelab
