// overlay_geometry.h — where the explorer's viewport overlays go on screen (no ImGui, no GL): world
// points projected into a pane with the core's camera matrices (camera.h), and the wireframe of a
// mesh as 2D line segments.
//
// The overlays (the probe's vectors, the wireframe over the flat/Gouraud/Phong comparison) are drawn
// by Dear ImGui's draw lists on top of the renderer's picture, so they need no renderer support and
// no GL: they only have to land on the same pixels, which they do because the projection is the one
// the renderer uses (viewMatrix, projectionMatrix with the pane's aspect ratio).
#pragma once

#include "compare_scenes.h"

#include "shadelab/mesh.h"
#include "shadelab/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace shadelab::app {

class ScreenProjector {
public:
    // Throws std::invalid_argument (from camera.h, naming the value) for a degenerate camera, or for a
    // pane without area.
    ScreenProjector(const Camera& camera, const PaneRect& pane);

    // Window coordinates of a world point; nullopt behind the eye (clip w <= 0), where the point has
    // no place on screen. Points outside the pane are returned (the caller clips).
    std::optional<glm::dvec2> project(const Vec3& world) const;
    // Depth in [-1, 1] of a world point in front of the eye (OpenGL's NDC z); nullopt behind it.
    std::optional<double> depth(const Vec3& world) const;
    const PaneRect& pane() const { return pane_; }

private:
    glm::dmat4 view_projection_{1.0};
    PaneRect pane_;
};

// The edges of a mesh for a wireframe: the core's polygonEdges (mesh.h), every polygon boundary edge
// with the one or two triangles on either side.
struct WireframeEdges {
    using Edge = MeshEdge;
    std::vector<Edge> edges;
};
WireframeEdges wireframeEdges(const MeshData& mesh);

struct ScreenSegment {
    glm::dvec2 from{0.0}, to{0.0};
};
// The edges whose triangle (either one) faces the eye, transformed by `transform` and projected; an
// edge with an end behind the eye is left out. Facing is judged per triangle in world space, with the
// winding flipped for a mirroring transform (negative determinant). On a convex mesh that is exactly
// the visible wireframe; on a concave one (a torus) a few front-facing edges hidden behind other
// parts of the mesh are drawn too, since the overlay has no depth buffer.
std::vector<ScreenSegment> visibleWireframe(const MeshData& mesh, const WireframeEdges& edges, const Transform& transform,
                                            const Vec3& eye, const ScreenProjector& projector);

// Normals as line glyphs: from each point along its world-space unit normal, `length` scene units,
// projected. Per vertex: every vertex with its own normal; per face: every polygon's centroid with
// its area-weighted normal (as flat shading lights it, expandFlat in mesh.h). Only glyphs whose
// normal faces the eye are kept (the others stick out of hidden surfaces); zero normals are skipped.
// Normals go through the inverse transpose of the model matrix (normalMatrix in camera.h).
enum class GlyphKind { PerVertex, PerFace };
std::vector<ScreenSegment> normalGlyphs(const MeshData& mesh, GlyphKind kind, const Transform& transform,
                                        const Vec3& eye, double length, const ScreenProjector& projector);

}  // namespace shadelab::app
