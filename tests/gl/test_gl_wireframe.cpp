// The depth-tested wireframe of Renderer::draw (RenderOptions::wireframe): every line pixel
// lies on an edge of a face that faces the eye, the visible edges are drawn along their length, and
// the edges behind the object are hidden. Rendered with draw() into a float framebuffer of the test's
// own, as the explorer draws into its window.
#include "shadelab/gl_api.h"
#include "shadelab/gl_objects.h"
#include "shadelab/camera.h"
#include "shadelab/mesh.h"
#include "gl_test.h"
#include "shadelab/renderer.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace shadelab {
namespace {

constexpr int kSize = 200;

class GlWireframe : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        color_ = gl::Texture2D::create(GL_RGBA32F, kSize, kSize);
        depth_ = gl::Renderbuffer::create(GL_DEPTH_COMPONENT24, kSize, kSize);
        framebuffer_ = gl::Framebuffer::create();
        framebuffer_.attach(GL_COLOR_ATTACHMENT0, color_);
        framebuffer_.attach(GL_DEPTH_ATTACHMENT, depth_);
        ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
    }
    void TearDown() override {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        GlTest::TearDown();
    }

    // draw() into the test's framebuffer; the green channel of every pixel, row 0 at the bottom.
    std::vector<float> drawGreen(Renderer& renderer, const Scene& scene) {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
        renderer.draw(scene, Viewport{0, 0, kSize, kSize});
        std::vector<float> rgba(4 * kSize * kSize);
        glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_FLOAT, rgba.data());
        std::vector<float> green(kSize * kSize);
        for (int i = 0; i < kSize * kSize; ++i) green[i] = rgba[4 * i + 1];
        return green;
    }

    gl::Texture2D color_;
    gl::Renderbuffer depth_;
    gl::Framebuffer framebuffer_;
};

// A coarse sphere seen from above and to the side (so the projected back edges do not coincide with
// front ones), lit red with no green at all: a pixel with green 1 is a line pixel.
Scene redSphere() {
    Scene s;
    s.objects[0].mesh = {MeshShape::Sphere, 6, {}};
    s.camera.eye = {1.3, 1.9, 2.4};
    s.camera.target = {0.0, 0.0, 0.0};
    s.background = {0.0, 0.0, 0.0};
    s.objects[0].material.ambient = {0.2, 0.0, 0.0};
    s.objects[0].material.diffuse = {0.8, 0.0, 0.0};
    s.objects[0].material.specular = {0.0, 0.0, 0.0};
    s.ambient_light = {1.0, 1.0, 1.0};
    Light light;
    light.type = LightType::Directional;
    light.direction = {-0.3, -0.5, -1.0};
    s.lights = {light};
    return s;
}

struct ProjectedEdge {
    glm::dvec2 a, b;       // pixel coordinates, origin bottom-left (as glReadPixels)
    bool both_faces_front; // an interior edge of the visible side, well away from the silhouette
};

// The polygon edges of the scene's mesh with at least one adjacent triangle facing the eye (for a
// convex mesh exactly the visible ones), projected with the camera's double matrices.
std::vector<ProjectedEdge> visibleEdges(const Scene& scene, std::vector<ProjectedEdge>* hidden) {
    const MeshData mesh = buildMesh(scene.objects[0].mesh);
    const glm::dmat4 model = modelMatrix(scene.objects[0].transform);
    const glm::dmat4 clip_from_world = projectionMatrix(scene.camera, 1.0) * viewMatrix(scene.camera);
    std::vector<glm::dvec3> world(mesh.vertices.size());
    std::vector<glm::dvec2> pixel(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        world[i] = glm::dvec3(model * glm::dvec4(glm::dvec3(mesh.vertices[i].position), 1.0));
        const glm::dvec4 clip = clip_from_world * glm::dvec4(world[i], 1.0);
        pixel[i] = (glm::dvec2(clip) / clip.w * 0.5 + 0.5) * static_cast<double>(kSize);
    }
    const auto faces = [&](std::int64_t t) {
        if (t < 0) return false;
        const std::size_t i = static_cast<std::size_t>(t);
        const glm::dvec3& a = world[mesh.indices[3 * i]];
        const glm::dvec3& b = world[mesh.indices[3 * i + 1]];
        const glm::dvec3& c = world[mesh.indices[3 * i + 2]];
        return glm::dot(glm::cross(b - a, c - a), scene.camera.eye - a) > 0.0;
    };
    std::vector<ProjectedEdge> visible;
    for (const MeshEdge& e : polygonEdges(mesh)) {
        const bool f0 = faces(e.triangle0), f1 = faces(e.triangle1);
        const ProjectedEdge projected{pixel[e.a], pixel[e.b], f0 && f1};
        if (f0 || f1) visible.push_back(projected);
        else if (hidden != nullptr) hidden->push_back(projected);
    }
    return visible;
}

double distanceToSegment(const glm::dvec2& p, const ProjectedEdge& e) {
    const glm::dvec2 d = e.b - e.a;
    const double length2 = glm::dot(d, d);
    const double t = length2 > 0.0 ? std::clamp(glm::dot(p - e.a, d) / length2, 0.0, 1.0) : 0.0;
    return glm::length(p - (e.a + t * d));
}

double nearest(const glm::dvec2& p, const std::vector<ProjectedEdge>& edges) {
    double best = std::numeric_limits<double>::infinity();
    for (const ProjectedEdge& e : edges) best = std::min(best, distanceToSegment(p, e));
    return best;
}

TEST_F(GlWireframe, OffByDefaultAndTheSurfaceHasNoGreen) {
    Renderer renderer;
    EXPECT_FALSE(renderer.options().wireframe);
    const std::vector<float> green = drawGreen(renderer, redSphere());
    EXPECT_EQ(std::count_if(green.begin(), green.end(), [](float g) { return g != 0.0f; }), 0);
}

TEST_F(GlWireframe, LinesLieOnVisibleEdgesOnlyAndCoverThem) {
    Renderer renderer;
    renderer.options().wireframe = true;
    renderer.options().wireframe_color = {0.0, 1.0, 0.0};
    const Scene scene = redSphere();
    const std::vector<float> green = drawGreen(renderer, scene);
    std::vector<ProjectedEdge> hidden;
    const std::vector<ProjectedEdge> visible = visibleEdges(scene, &hidden);
    ASSERT_GT(visible.size(), 40u);
    ASSERT_GT(hidden.size(), 40u);

    // Every line pixel is within 1.5 px of a visible edge (line rasterisation stays within half a
    // pixel of the segment; the rest is rounding at the ends).
    int line_pixels = 0, stray = 0;
    double worst = 0.0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (green[static_cast<std::size_t>(y) * kSize + x] != 1.0f) continue;
            ++line_pixels;
            const double d = nearest(glm::dvec2(x + 0.5, y + 0.5), visible);
            worst = std::max(worst, d);
            stray += d > 1.5;
        }
    std::printf("[wireframe] %d line pixels, %zu visible and %zu hidden edges; farthest line pixel %.2f px "
                "from a visible edge\n", line_pixels, visible.size(), hidden.size(), worst);
    EXPECT_GT(line_pixels, 300);
    EXPECT_EQ(stray, 0) << "line pixels away from every visible edge: an edge behind the sphere was drawn";

    // The interior visible edges are drawn along their length: almost every sample point has a line
    // pixel within 1.5 px (the polygon offset keeps the surface from hiding them).
    int samples = 0, found = 0;
    for (const ProjectedEdge& e : visible) {
        if (!e.both_faces_front) continue;
        for (double t = 0.15; t < 0.9; t += 0.1) {
            const glm::dvec2 p = e.a + t * (e.b - e.a);
            ++samples;
            bool hit = false;
            for (int dy = -1; dy <= 1 && !hit; ++dy)
                for (int dx = -1; dx <= 1 && !hit; ++dx) {
                    const int x = static_cast<int>(std::floor(p.x)) + dx, y = static_cast<int>(std::floor(p.y)) + dy;
                    if (x < 0 || y < 0 || x >= kSize || y >= kSize) continue;
                    hit = green[static_cast<std::size_t>(y) * kSize + x] == 1.0f;
                }
            found += hit;
        }
    }
    ASSERT_GT(samples, 200);
    EXPECT_GE(found, samples * 95 / 100) << found << " of " << samples << " points along the visible edges";

    // And the hidden edges would have shown: many of their points are far from every visible edge,
    // where the picture has no line pixel.
    int hidden_points = 0, hidden_drawn = 0;
    for (const ProjectedEdge& e : hidden)
        for (double t = 0.25; t < 0.8; t += 0.25) {
            const glm::dvec2 p = e.a + t * (e.b - e.a);
            if (nearest(p, visible) < 3.0) continue;
            ++hidden_points;
            const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
            if (x >= 0 && y >= 0 && x < kSize && y < kSize) hidden_drawn += green[static_cast<std::size_t>(y) * kSize + x] == 1.0f;
        }
    EXPECT_GT(hidden_points, 30) << "the view does not separate hidden edges from visible ones";
    EXPECT_EQ(hidden_drawn, 0);
}

// The overlay changes line pixels only: every other pixel is the surface as drawn without it, and a
// frame after it (wireframe off again) has no trace of it.
TEST_F(GlWireframe, LeavesTheSurfaceAndTheNextFrameAlone) {
    Renderer renderer;
    const Scene scene = redSphere();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    renderer.draw(scene, Viewport{0, 0, kSize, kSize});
    std::vector<float> plain(4 * kSize * kSize);
    glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_FLOAT, plain.data());

    renderer.options().wireframe = true;
    renderer.options().wireframe_color = {0.0, 1.0, 0.0};
    renderer.draw(scene, Viewport{0, 0, kSize, kSize});
    std::vector<float> with(4 * kSize * kSize);
    glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_FLOAT, with.data());
    int changed_elsewhere = 0;
    for (int i = 0; i < kSize * kSize; ++i) {
        if (with[4 * i + 1] == 1.0f) continue;  // a line pixel
        for (int c = 0; c < 4; ++c) changed_elsewhere += with[4 * i + c] != plain[4 * i + c];
    }
    EXPECT_EQ(changed_elsewhere, 0);

    renderer.options().wireframe = false;
    renderer.draw(scene, Viewport{0, 0, kSize, kSize});
    std::vector<float> after(4 * kSize * kSize);
    glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_FLOAT, after.data());
    EXPECT_EQ(after, plain);
    GLint depth_func = 0, offset_fill = 0;
    glGetIntegerv(GL_DEPTH_FUNC, &depth_func);
    glGetIntegerv(GL_POLYGON_OFFSET_FILL, &offset_fill);
    EXPECT_EQ(depth_func, GL_LESS);
    EXPECT_EQ(offset_fill, GL_FALSE);
}

}  // namespace
}  // namespace shadelab
