#include "overlay_geometry.h"

#include "shadelab/camera.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace shadelab::app {

ScreenProjector::ScreenProjector(const Camera& camera, const PaneRect& pane) : pane_(pane) {
    if (!(pane.w > 0.0f) || !(pane.h > 0.0f)) {
        throw std::invalid_argument("ScreenProjector: the pane has no area (" + std::to_string(pane.w) + " x " +
                                    std::to_string(pane.h) + ")");
    }
    view_projection_ = projectionMatrix(camera, static_cast<double>(pane.w) / pane.h) * viewMatrix(camera);
}

std::optional<glm::dvec2> ScreenProjector::project(const Vec3& world) const {
    const glm::dvec4 clip = view_projection_ * glm::dvec4(world, 1.0);
    if (!(clip.w > 1e-12)) return std::nullopt;
    const double x = clip.x / clip.w, y = clip.y / clip.w;
    const glm::dvec2 out(pane_.x + (x + 1.0) * 0.5 * pane_.w, pane_.y + (1.0 - y) * 0.5 * pane_.h);
    if (!std::isfinite(out.x) || !std::isfinite(out.y)) return std::nullopt;
    return out;
}

std::optional<double> ScreenProjector::depth(const Vec3& world) const {
    const glm::dvec4 clip = view_projection_ * glm::dvec4(world, 1.0);
    if (!(clip.w > 1e-12)) return std::nullopt;
    return clip.z / clip.w;
}

WireframeEdges wireframeEdges(const MeshData& mesh) {
    return {polygonEdges(mesh)};
}

std::vector<ScreenSegment> visibleWireframe(const MeshData& mesh, const WireframeEdges& edges, const Transform& transform,
                                            const Vec3& eye, const ScreenProjector& projector) {
    const glm::dmat4 model = modelMatrix(transform);
    const bool mirrored = glm::determinant(glm::dmat3(model)) < 0.0;
    std::vector<Vec3> world(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        world[i] = Vec3(model * glm::dvec4(glm::dvec3(mesh.vertices[i].position), 1.0));

    const std::size_t triangles = mesh.triangleCount();
    std::vector<char> facing(triangles, 0);
    for (std::size_t t = 0; t < triangles; ++t) {
        const Vec3& a = world[mesh.indices[3 * t]];
        const Vec3& b = world[mesh.indices[3 * t + 1]];
        const Vec3& c = world[mesh.indices[3 * t + 2]];
        const double side = glm::dot(glm::cross(b - a, c - a), eye - a);
        facing[t] = mirrored ? side < 0.0 : side > 0.0;
    }
    std::vector<std::optional<glm::dvec2>> screen(world.size());
    std::vector<char> projected(world.size(), 0);
    const auto at = [&](std::uint32_t i) -> const std::optional<glm::dvec2>& {
        if (!projected[i]) {
            screen[i] = projector.project(world[i]);
            projected[i] = 1;
        }
        return screen[i];
    };
    std::vector<ScreenSegment> segments;
    for (const WireframeEdges::Edge& e : edges.edges) {
        const bool visible = facing[e.triangle0] || (e.triangle1 >= 0 && facing[static_cast<std::size_t>(e.triangle1)]);
        if (!visible) continue;
        const auto& p = at(e.a);
        const auto& q = at(e.b);
        if (!p || !q) continue;
        segments.push_back({*p, *q});
    }
    return segments;
}

std::vector<ScreenSegment> normalGlyphs(const MeshData& mesh, GlyphKind kind, const Transform& transform,
                                        const Vec3& eye, double length, const ScreenProjector& projector) {
    const glm::dmat4 model = modelMatrix(transform);
    const glm::dmat3 normal_matrix = normalMatrix(model);
    std::vector<std::pair<Vec3, Vec3>> anchors;  // object-space point and normal
    if (kind == GlyphKind::PerVertex) {
        anchors.reserve(mesh.vertices.size());
        for (const Vertex& v : mesh.vertices) anchors.emplace_back(Vec3(v.position), Vec3(v.normal));
    } else {
        const FlatMesh flat = expandFlat(mesh);
        std::map<std::uint32_t, std::size_t> first_vertex_of_polygon;
        for (std::size_t t = 0; t < flat.mesh.triangleCount(); ++t) {
            first_vertex_of_polygon.try_emplace(flat.mesh.triangle_polygon[t], 3 * t);
        }
        anchors.reserve(first_vertex_of_polygon.size());
        for (const auto& [polygon, vertex] : first_vertex_of_polygon) {
            anchors.emplace_back(Vec3(flat.face_centroid[vertex]), Vec3(flat.mesh.vertices[vertex].normal));
        }
    }
    std::vector<ScreenSegment> segments;
    segments.reserve(anchors.size());
    for (const auto& [object_point, object_normal] : anchors) {
        const Vec3 n = normal_matrix * object_normal;
        const double n_length = glm::length(n);
        if (!(n_length > 0.0) || !std::isfinite(n_length)) continue;
        const Vec3 p = Vec3(model * glm::dvec4(object_point, 1.0));
        const Vec3 unit = n / n_length;
        if (!(glm::dot(unit, eye - p) > 0.0)) continue;
        const auto from = projector.project(p);
        const auto to = projector.project(p + unit * length);
        if (!from || !to) continue;
        segments.push_back({*from, *to});
    }
    return segments;
}

}  // namespace shadelab::app
