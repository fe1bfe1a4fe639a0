// Overlay geometry: projecting world points into a pane as the renderer does, the wireframe's
// polygon edges and which of them face the eye, and normal glyphs.
#include "overlay_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace shadelab::app {
namespace {

Camera frontCamera(double fov_deg = 90.0) {
    Camera c;
    c.eye = Vec3(0.0, 0.0, 4.0);
    c.target = Vec3(0.0);
    c.up = Vec3(0.0, 1.0, 0.0);
    c.fov_deg = fov_deg;
    return c;
}

TEST(ScreenProjector, TheTargetLandsInThePaneCentre) {
    const PaneRect pane{50.0f, 30.0f, 400.0f, 200.0f};
    const ScreenProjector projector(frontCamera(45.0), pane);
    const auto p = projector.project(Vec3(0.0));
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR(p->x, 250.0, 1e-9);
    EXPECT_NEAR(p->y, 130.0, 1e-9);
}

TEST(ScreenProjector, TheFieldOfViewReachesThePaneEdges) {
    // fov 90: at distance 1 from the eye the view spans -1..1 vertically; the square pane likewise.
    const PaneRect pane{0.0f, 0.0f, 200.0f, 200.0f};
    const ScreenProjector projector(frontCamera(), pane);
    const auto right = projector.project(Vec3(1.0, 0.0, 3.0));
    const auto top = projector.project(Vec3(0.0, 1.0, 3.0));
    ASSERT_TRUE(right && top);
    EXPECT_NEAR(right->x, 200.0, 1e-9);
    EXPECT_NEAR(right->y, 100.0, 1e-9);
    EXPECT_NEAR(top->x, 100.0, 1e-9);
    EXPECT_NEAR(top->y, 0.0, 1e-9) << "up in the world is up on screen (y grows downwards)";
}

TEST(ScreenProjector, PointsBehindTheEyeHaveNoScreenPosition) {
    const ScreenProjector projector(frontCamera(), PaneRect{0.0f, 0.0f, 100.0f, 100.0f});
    EXPECT_FALSE(projector.project(Vec3(0.0, 0.0, 5.0)).has_value());
    EXPECT_FALSE(projector.depth(Vec3(0.0, 0.0, 5.0)).has_value());
    const auto near_depth = projector.depth(Vec3(0.0, 0.0, 3.0));
    const auto far_depth = projector.depth(Vec3(0.0, 0.0, -3.0));
    ASSERT_TRUE(near_depth && far_depth);
    EXPECT_LT(*near_depth, *far_depth);
}

TEST(ScreenProjector, BadCamerasAndEmptyPanesAreRefused) {
    Camera degenerate = frontCamera();
    degenerate.target = degenerate.eye;
    EXPECT_THROW(ScreenProjector(degenerate, PaneRect{0, 0, 10, 10}), std::invalid_argument);
    EXPECT_THROW(ScreenProjector(frontCamera(), PaneRect{0, 0, 0, 10}), std::invalid_argument);
}

TEST(Wireframe, QuadDiagonalsAreLeftOut) {
    const MeshData cube = makeCube(1);  // 6 faces, each one polygon of two triangles
    const WireframeEdges edges = wireframeEdges(cube);
    EXPECT_EQ(edges.edges.size(), 24u) << "4 edges per face; each face has its own vertices";
    const MeshData sphere = makeUvSphere(4, 8);
    const WireframeEdges sphere_edges = wireframeEdges(sphere);
    std::size_t shared = 0;
    for (const auto& e : sphere_edges.edges) shared += e.triangle1 >= 0;
    EXPECT_GT(shared, sphere_edges.edges.size() / 2) << "inside the sphere, edges have a triangle on each side";
}

TEST(Wireframe, OnlyTheFaceTowardsTheEyeIsDrawn) {
    const MeshData cube = makeCube(1);
    const WireframeEdges edges = wireframeEdges(cube);
    const Camera camera = frontCamera(45.0);
    const ScreenProjector projector(camera, PaneRect{0.0f, 0.0f, 300.0f, 300.0f});
    const auto segments = visibleWireframe(cube, edges, Transform{}, camera.eye, projector);
    ASSERT_EQ(segments.size(), 4u) << "seen straight on, only the +z face faces the eye";
    for (const ScreenSegment& s : segments) {
        EXPECT_TRUE(std::abs(s.from.x - s.to.x) < 1e-9 || std::abs(s.from.y - s.to.y) < 1e-9)
            << "a square face seen straight on has horizontal and vertical edges";
        EXPECT_NEAR(std::max(std::abs(s.from.x - s.to.x), std::abs(s.from.y - s.to.y)),
                    std::max(std::abs(segments[0].from.x - segments[0].to.x), std::abs(segments[0].from.y - segments[0].to.y)),
                    1e-9)
            << "all four edges of the square are equally long";
    }
}

TEST(Wireframe, AMirroringScaleKeepsTheFrontFaceVisible) {
    const MeshData cube = makeCube(1);
    const WireframeEdges edges = wireframeEdges(cube);
    const Camera camera = frontCamera(45.0);
    const ScreenProjector projector(camera, PaneRect{0.0f, 0.0f, 300.0f, 300.0f});
    Transform mirrored;
    mirrored.scale = Vec3(-1.0, 1.0, 1.0);
    EXPECT_EQ(visibleWireframe(cube, edges, mirrored, camera.eye, projector).size(), 4u);
    Transform turned;
    turned.rotate_deg = Vec3(0.0, 180.0, 0.0);
    EXPECT_EQ(visibleWireframe(cube, edges, turned, camera.eye, projector).size(), 4u)
        << "the -z face turned towards the eye";
}

TEST(Wireframe, AboutHalfASphereFacesTheEye) {
    const MeshData sphere = makeUvSphere(8, 16);
    const WireframeEdges edges = wireframeEdges(sphere);
    const Camera camera = frontCamera(45.0);
    const ScreenProjector projector(camera, PaneRect{0.0f, 0.0f, 300.0f, 300.0f});
    const auto segments = visibleWireframe(sphere, edges, Transform{}, camera.eye, projector);
    EXPECT_GT(segments.size(), edges.edges.size() / 3);
    EXPECT_LT(segments.size(), 2 * edges.edges.size() / 3);
}

TEST(NormalGlyphs, PerFaceAndPerVertexGlyphsFaceTheEye) {
    const MeshData cube = makeCube(1);
    const Camera camera = frontCamera(45.0);
    const ScreenProjector projector(camera, PaneRect{0.0f, 0.0f, 300.0f, 300.0f});
    const auto faces = normalGlyphs(cube, GlyphKind::PerFace, Transform{}, camera.eye, 0.5, projector);
    ASSERT_EQ(faces.size(), 1u) << "one polygon faces the eye";
    EXPECT_NEAR(faces[0].from.x, 150.0, 1e-9) << "from the face's centroid";
    EXPECT_NEAR(faces[0].from.y, 150.0, 1e-9);
    const auto vertices = normalGlyphs(cube, GlyphKind::PerVertex, Transform{}, camera.eye, 0.5, projector);
    EXPECT_EQ(vertices.size(), 4u) << "the front face's four corners";
}

TEST(NormalGlyphs, NormalsFollowTheInverseTransposeUnderNonUniformScale) {
    // One triangle whose normals are (1,1,1)/sqrt(3), stretched 2x along x. The correct normal is the
    // inverse transpose's (1/2, 1, 1) direction; mat3(model), the lecture's mistake, would give
    // (2, 1, 1). Seen straight down -z, the glyph from the origin leans dx/dy = n.x/n.y on screen.
    MeshData triangle;
    const glm::vec3 n = glm::vec3(1.0f) / std::sqrt(3.0f);
    triangle.vertices = {{{0, 0, 0}, n}, {{1, 0, 0}, n}, {{0, 1, 0}, n}};
    triangle.indices = {0, 1, 2};
    triangle.triangle_polygon = {0};
    const Camera camera = frontCamera(45.0);
    const PaneRect pane{0.0f, 0.0f, 400.0f, 400.0f};
    const ScreenProjector projector(camera, pane);
    Transform stretched;
    stretched.scale = Vec3(2.0, 1.0, 1.0);
    const auto glyphs = normalGlyphs(triangle, GlyphKind::PerVertex, stretched, camera.eye, 0.5, projector);
    ASSERT_EQ(glyphs.size(), 3u);
    const ScreenSegment& at_origin = glyphs[0];
    ASSERT_NEAR(at_origin.from.x, 200.0, 1e-9);
    ASSERT_NEAR(at_origin.from.y, 200.0, 1e-9);
    const double dx = at_origin.to.x - at_origin.from.x;
    const double dy = at_origin.from.y - at_origin.to.y;  // screen y grows downwards
    ASSERT_GT(dy, 0.0);
    EXPECT_NEAR(dx / dy, 0.5, 1e-9);
}

}  // namespace
}  // namespace shadelab::app
