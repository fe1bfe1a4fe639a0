// face_culling.cpp — the closed-mesh test and the eye test of face_culling.h.
#include "face_culling.h"

#include "shadelab/camera.h"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <unordered_map>
#include <vector>

namespace shadelab::gl {

bool isClosedOutward(const MeshData& mesh) {
    // Built-in shapes and OBJ files may split a vertex (per-face normals): weld by exact position.
    std::map<std::array<float, 3>, std::uint32_t> welded;
    std::vector<std::uint32_t> canonical(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec3& p = mesh.vertices[i].position;
        canonical[i] = welded.emplace(std::array<float, 3>{p.x, p.y, p.z}, static_cast<std::uint32_t>(welded.size()))
                           .first->second;
    }
    std::unordered_map<std::uint64_t, int> directed_edges;
    auto edge = [](std::uint32_t from, std::uint32_t to) { return (std::uint64_t{from} << 32) | to; };
    double six_volume = 0.0;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = canonical[mesh.indices[t]];
        const std::uint32_t b = canonical[mesh.indices[t + 1]];
        const std::uint32_t c = canonical[mesh.indices[t + 2]];
        if (a == b || b == c || c == a) continue;  // degenerate after welding: covers no pixel
        for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
            if (++directed_edges[edge(from, to)] > 1) return false;  // a non-manifold or flipped neighbour
        const glm::dvec3 pa(mesh.vertices[mesh.indices[t]].position);
        const glm::dvec3 pb(mesh.vertices[mesh.indices[t + 1]].position);
        const glm::dvec3 pc(mesh.vertices[mesh.indices[t + 2]].position);
        six_volume += glm::dot(pa, glm::cross(pb, pc));
    }
    if (directed_edges.empty()) return false;
    for (const auto& entry : directed_edges) {
        const auto from = static_cast<std::uint32_t>(entry.first >> 32);
        const auto to = static_cast<std::uint32_t>(entry.first & 0xffffffffu);
        if (!directed_edges.contains(edge(to, from))) return false;  // a border edge: the mesh is open
    }
    return six_volume > 0.0;
}

bool backFacesHidden(const BoundingSphere& world_sphere, const Camera& camera, double aspect) {
    // The farthest point of the near plane's rectangle from the eye.
    const double half_height = std::tan(0.5 * viewFovDeg(camera, aspect) * std::numbers::pi / 180.0);
    const double corner = camera.near * std::sqrt(1.0 + half_height * half_height * (1.0 + aspect * aspect));
    const double distance = glm::length(camera.eye - world_sphere.center);
    // 1e-9 relative slack against rounding in the sphere's radius.
    return std::isfinite(distance) && distance > world_sphere.radius * (1.0 + 1e-9) + corner;
}

}  // namespace shadelab::gl

namespace shadelab::gl {

bool sphereInFrustum(const BoundingSphere& world_sphere, const Camera& camera, double aspect) {
    // The six planes of clip = P V x (Gribb and Hartmann): row 3 plus or minus rows 0, 1, 2.
    const glm::dmat4 m = projectionMatrix(camera, aspect) * viewMatrix(camera);
    auto row = [&](int r) { return glm::dvec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
    const glm::dvec4 w = row(3);
    const std::array<glm::dvec4, 6> planes{w + row(0), w - row(0), w + row(1), w - row(1), w + row(2), w - row(2)};
    for (const glm::dvec4& plane : planes) {
        const double length = glm::length(glm::dvec3(plane));
        if (!(length > 0.0) || !std::isfinite(length)) continue;
        const double distance = (glm::dot(glm::dvec3(plane), world_sphere.center) + plane.w) / length;
        if (distance < -world_sphere.radius) return false;
    }
    return true;
}

}  // namespace shadelab::gl
