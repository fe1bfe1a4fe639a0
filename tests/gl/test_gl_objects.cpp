// Scenes of several objects on the GPU: every pixel against the CPU reference with the object id
// read back beside position and normal (1e-4, as for one object), the vertex stages per object, and
// what the renderer skips: lights per object, objects outside the frustum, program switches, shared
// meshes, the depth skip; and framing a bounding sphere, measured on the rendered picture.
#include "shadelab/file_writer.h"
#include "shadelab/framing.h"
#include "shadelab/gl_api.h"
#include "shadelab/mesh_fit.h"
#include "shadelab/reference.h"
#include "shadelab/renderer.h"
#include "gl_test.h"
#include "image_compare.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

constexpr double kTolerance = 1e-4;
// Points this close to a jump of the formula (a gate, a hard cone edge) are not comparable between
// float and double (as in test_gl_reference.cpp).
constexpr double kEdgeMargin = 1e-4;

Material material(Vec3 ka, Vec3 kd, Vec3 ks, double s) { return {ka, kd, ks, s, 0.5, {}, {}}; }

// Four objects of different shapes, materials and transforms (non-uniform and mirrored scales).
Scene fourObjects() {
    Scene scene;
    scene.shading = ShadingModel::Phong;
    scene.ambient_light = {0.2, 0.2, 0.2};
    scene.camera.eye = {0.3, 0.8, 5.0};
    scene.camera.target = {0.0, 0.0, 0.0};
    scene.objects.clear();
    scene.objects.push_back({"ball", {MeshShape::Sphere, 32, {}},
                             material({0.1, 0.05, 0.0}, {0.7, 0.3, 0.1}, {0.9, 0.9, 0.9}, 60.0),
                             {{-1.1, 0.6, 0.0}, {0.0, 0.0, 0.0}, {0.7, 0.7, 0.7}}});
    scene.objects.push_back({"squashed ball", {MeshShape::Sphere, 24, {}},
                             material({0.0, 0.1, 0.0}, {0.1, 0.6, 0.2}, {0.5, 0.5, 0.5}, 8.0),
                             {{1.1, 0.6, 0.0}, {20.0, 10.0, 0.0}, {0.9, 0.4, 0.6}}});
    scene.objects.push_back({"box", {MeshShape::Cube, 2, {}},
                             material({0.05, 0.05, 0.1}, {0.2, 0.3, 0.8}, {0.3, 0.3, 0.3}, 200.0),
                             {{-1.0, -0.8, 0.3}, {25.0, 40.0, 10.0}, {0.6, -0.5, 0.4}}});
    scene.objects.push_back({"ring", {MeshShape::Torus, 24, {}},
                             material({0.1, 0.1, 0.1}, {0.6, 0.6, 0.5}, {0.0, 0.0, 0.0}, 1.0),
                             {{1.0, -0.8, -0.2}, {70.0, 0.0, 15.0}, {0.8, 0.8, 1.3}}});
    Light key;
    key.type = LightType::Point;
    key.position = {2.0, 3.0, 4.0};
    key.color = {1.0, 0.95, 0.9};
    key.attenuation = {1.0, 0.05, 0.02};
    Light fill;
    fill.type = LightType::Directional;
    fill.direction = {1.0, -0.3, -0.6};
    fill.color = {0.3, 0.35, 0.4};
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.0, 3.5, 2.0};
    spot.direction = Vec3{0.0, -0.3, 0.0} - spot.position;
    spot.color = {0.9, 0.8, 0.7};
    spot.cutoff_deg = 40.0;
    spot.exponent = 3.0;
    spot.soft_edge_deg = 10.0;
    scene.lights = {key, fill, spot};
    return scene;
}

bool nearAJump(const Scene& scene, const Vec3& position, const ShadeResult& ref) {
    const Convention c = scene.options.convention;
    if (c == Convention::Lecture && std::abs(glm::dot(ref.n, ref.v)) < kEdgeMargin) return true;
    for (const Light& light : scene.lights) {
        const Vec3 l = light.type == LightType::Directional ? -glm::normalize(light.direction)
                                                            : glm::normalize(light.position - position);
        if (c != Convention::LearnOpenGL && std::abs(glm::dot(ref.n, l)) < kEdgeMargin) return true;
        if (c != Convention::Lecture && scene.model == LightingModel::BlinnPhong && glm::length(l + ref.v) < 1e-2)
            return true;
        if (light.type == LightType::Spot && c == Convention::OpenGL) {
            const double cos_angle = glm::dot(-l, glm::normalize(light.direction));
            if (std::abs(cos_angle - std::cos(light.cutoff_deg * 3.14159265358979323846 / 180.0)) < kEdgeMargin)
                return true;
        }
    }
    return false;
}

class GlObjects : public GlTest {};

struct PixelResult {
    double largest = 0.0;
    std::vector<std::size_t> covered_per_object;
};

// Every covered pixel, lit by the reference with the material of the object its id names.
PixelResult comparePixels(Renderer& renderer, const Scene& scene, int size) {
    const DebugImages images = renderer.renderDebug(scene, size, size);
    PixelResult result;
    result.covered_per_object.assign(scene.objects.size(), 0);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::vec4& p = images.relative_position.at(x, y);
            const float id = images.polygon.at(x, y).y;
            if (p.w == 0.0f) {
                EXPECT_EQ(id, 0.0f) << "background has object id 0";
                continue;
            }
            EXPECT_GE(id, 1.0f);
            EXPECT_LE(id, static_cast<float>(scene.objects.size()));
            const auto object = static_cast<std::size_t>(id) - 1;
            if (object >= scene.objects.size()) continue;
            ++result.covered_per_object[object];
            const Vec3 position = Vec3(p.x, p.y, p.z) + scene.camera.eye;
            const glm::vec4& n = images.normal.at(x, y);
            const ShadeResult ref = shadeReference(scene, scene.objects[object].material, position,
                                                   Vec3(n.x, n.y, n.z), scene.camera.eye);
            if (nearAJump(scene, position, ref)) continue;
            const glm::vec4& c = images.color.at(x, y);
            result.largest = std::max({result.largest, std::abs(c.x - ref.color.x), std::abs(c.y - ref.color.y),
                                       std::abs(c.z - ref.color.z)});
        }
    return result;
}

TEST_F(GlObjects, EveryPixelOfSeveralObjectsMatchesTheReferenceWithItsObjectsMaterial) {
    Renderer renderer;
    double worst = 0.0;
    for (Convention convention : {Convention::Lecture, Convention::OpenGL, Convention::LearnOpenGL})
        for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
            Scene scene = fourObjects();
            scene.options.convention = convention;
            scene.model = model;
            if (convention == Convention::OpenGL) scene.lights[0].ambient = {0.2, 0.1, 0.1};
            const PixelResult result = comparePixels(renderer, scene, 128);
            for (std::size_t i = 0; i < scene.objects.size(); ++i)
                EXPECT_GT(result.covered_per_object[i], 150u) << scene.objects[i].name << " is seen";
            EXPECT_LE(result.largest, kTolerance) << toString(convention) << " " << toString(model);
            worst = std::max(worst, result.largest);
        }
    std::cout << "[ accuracy ] several objects, phong shading: largest |GPU - reference| = " << worst << "\n";
    ::testing::Test::RecordProperty("max_error_objects_phong", std::to_string(worst));
}

TEST_F(GlObjects, TheVertexStagesLightEveryObjectWithItsOwnMaterialAndTransform) {
    Renderer renderer;
    double worst = 0.0;
    for (ShadingModel shading : {ShadingModel::Gouraud, ShadingModel::Flat}) {
        Scene scene = fourObjects();
        scene.shading = shading;
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const std::vector<VertexLighting> vertices = renderer.captureVertexLighting(scene, i);
            ASSERT_FALSE(vertices.empty());
            for (const VertexLighting& v : vertices) {
                const ShadeResult ref =
                    shadeReference(scene, scene.objects[i].material, v.position, v.normal, scene.camera.eye);
                if (nearAJump(scene, v.position, ref)) continue;
                worst = std::max({worst, std::abs(v.color.x - ref.color.x), std::abs(v.color.y - ref.color.y),
                                  std::abs(v.color.z - ref.color.z)});
            }
            // The captured positions are this object's: inside its world bound.
            const BoundingSphere bound = objectBounds(scene.objects[i]);
            for (const VertexLighting& v : vertices)
                EXPECT_LE(glm::length(v.position - bound.center), bound.radius * (1.0 + 1e-5)) << scene.objects[i].name;
        }
    }
    EXPECT_LE(worst, kTolerance);
    std::cout << "[ accuracy ] several objects, gouraud and flat vertices: largest |GPU - reference| = " << worst << "\n";
    ::testing::Test::RecordProperty("max_error_objects_vertices", std::to_string(worst));
}

TEST_F(GlObjects, ALightIsLeftOutForAnObjectItCannotReachAndKeptForOneItCan) {
    Renderer renderer;
    Scene scene;
    scene.objects.clear();
    scene.objects.push_back({"near", {MeshShape::Sphere, 16, {}}, Material{}, {{-2.0, 0.0, 0.0}, {}, {0.5, 0.5, 0.5}}});
    scene.objects.push_back({"far", {MeshShape::Sphere, 16, {}}, Material{}, {{2.0, 0.0, 0.0}, {}, {0.5, 0.5, 0.5}}});
    Light lamp;
    lamp.position = {-2.0, 0.0, 1.0};
    lamp.attenuation = {1.0, 0.0, 400.0};  // reaches a few tenths of a unit
    scene.lights = {lamp};
    scene.camera.eye = {0.0, 0.0, 6.0};
    const Image culled = renderer.renderImage(scene, 96, 64);
    EXPECT_EQ(renderer.stats().lights_drawn, 1) << "kept for the near sphere";
    EXPECT_EQ(renderer.stats().lights_culled, 1) << "left out for the far one";
    renderer.options().cull_lights = false;
    const Image full = renderer.renderImage(scene, 96, 64);
    EXPECT_EQ(renderer.stats().lights_drawn, 2);
    EXPECT_LT(testing::largestDifference(full, culled, 3), 1.0 / 510.0);
}

TEST_F(GlObjects, ObjectsOutsideTheFrustumAreNotDrawnAndChangeNoPixel) {
    Renderer renderer;
    Scene scene = fourObjects();
    const Image four = renderer.renderImage(scene, 64, 64);
    EXPECT_EQ(renderer.stats().objects_drawn, 4);
    EXPECT_EQ(renderer.stats().objects_culled, 0);
    Object behind = scene.objects[0];
    behind.transform.translate = scene.camera.eye + Vec3{0.0, 0.0, 3.0};  // behind the camera
    Object aside = scene.objects[1];
    aside.transform.translate = {40.0, 0.0, 0.0};  // far off to the right
    scene.objects.push_back(behind);
    scene.objects.push_back(aside);
    const Image six = renderer.renderImage(scene, 64, 64);
    EXPECT_EQ(renderer.stats().objects_drawn, 4);
    EXPECT_EQ(renderer.stats().objects_culled, 2);
    EXPECT_EQ(six.pixels, four.pixels);
}

// An object whose model does not load (ResolvedObjs::not_loaded: its OBJ file is missing) is left out
// of every render; the other objects draw exactly as in the scene without it, and its own index stays
// its own (the polygon image's object ids are unchanged), while the scene's bounds leave it out too.
TEST_F(GlObjects, AnObjectWhoseModelDoesNotLoadIsLeftOutAndTheOthersDraw) {
    Renderer renderer;
    Scene scene = fourObjects();
    Scene without = scene;
    without.objects.erase(without.objects.begin() + 2);
    scene.objects[2].mesh = {MeshShape::Obj, 32, "/nowhere/gone.obj"};
    EXPECT_THROW(renderer.renderImage(scene, 64, 64), MeshError) << "unmarked, the missing file is an error";
    ResolvedObjs resolved;
    resolved.not_loaded = {2};
    const Image left_out = renderer.renderImage({scene, resolved}, 64, 64);
    EXPECT_EQ(renderer.stats().objects_drawn, 3);
    EXPECT_EQ(left_out.pixels, renderer.renderImage(without, 64, 64).pixels);
    const DebugImages debug = renderer.renderDebug({scene, resolved}, 64, 64);
    std::set<int> ids;
    for (const glm::vec4& p : debug.polygon.pixels) ids.insert(static_cast<int>(p.y));
    EXPECT_EQ(ids, (std::set<int>{0, 1, 2, 4})) << "object 3 (index 2) is not drawn; the ring keeps id 4";
    EXPECT_NO_THROW(renderer.draw({scene, resolved}, Viewport{0, 0, 16, 16}));
    EXPECT_NO_THROW(renderer.precompile({scene, resolved}, 1));
    const BoundingSphere bounds = sceneBounds(scene, resolved);
    EXPECT_EQ(bounds.center, sceneBounds(without).center);
    EXPECT_EQ(bounds.radius, sceneBounds(without).radius);
}

// A scene whose one object did not load draws nothing but its background, in every entry point (an
// empty per-object uniform array: the sanitizer build checks that nothing is read from it).
TEST_F(GlObjects, ASceneWhoseOnlyObjectDidNotLoadDrawsItsBackground) {
    Renderer renderer;
    Scene scene;
    scene.objects.front().mesh = {MeshShape::Obj, 32, "/nowhere/gone.obj"};
    ResolvedObjs resolved;
    resolved.not_loaded = {0};
    const Image image = renderer.renderImage({scene, resolved}, 32, 32);
    EXPECT_EQ(renderer.stats().objects_drawn, 0);
    for (const glm::vec4& p : image.pixels) ASSERT_EQ(p, image.pixels.front()) << "only the background";
    EXPECT_NO_THROW(renderer.draw({scene, resolved}, Viewport{0, 0, 16, 16}));
    EXPECT_NO_THROW(renderer.renderDebug({scene, resolved}, 16, 16));
    EXPECT_NO_THROW(renderer.precompile({scene, resolved}, 1));
}

TEST_F(GlObjects, DrawsAreSortedByProgramAndShareOneMeshPerDescription) {
    Renderer renderer;
    Scene scene;
    scene.objects.clear();
    for (int i = 0; i < 256; ++i) {
        Object o;
        o.mesh = {MeshShape::Sphere, 8, {}};
        // Every other sphere has no specular term: a second program, interleaved in scene order.
        o.material.specular = i % 2 == 0 ? Vec3{0.5} : Vec3{0.0};
        o.transform.translate = {-1.5 + 0.2 * (i % 16), -1.5 + 0.2 * (i / 16), 0.0};
        o.transform.scale = Vec3{0.09};
        scene.objects.push_back(o);
    }
    renderer.renderImage(scene, 128, 128);
    EXPECT_EQ(renderer.stats().objects_drawn, 256);
    EXPECT_EQ(renderer.stats().program_switches, 2) << "one switch per program, not per object";
    EXPECT_EQ(renderer.stats().mesh_uploads, 1u) << "256 spheres of one description share one buffer";
    EXPECT_FALSE(renderer.stats().depth_test_skipped) << "several objects keep the depth test";
}

TEST_F(GlObjects, TheConvexDepthSkipIsOnlyForASingleObject) {
    Renderer renderer;
    Scene scene;
    renderer.renderImage(scene, 32, 32);
    EXPECT_TRUE(renderer.stats().depth_test_skipped) << "one convex sphere: front faces never overlap";
    // Two spheres, the far one drawn first in scene order but hidden behind the near one.
    scene.objects.clear();
    scene.objects.push_back({"far", {MeshShape::Sphere, 16, {}}, material({0, 0, 0}, {0, 0, 1}, {0, 0, 0}, 1.0),
                             {{0.0, 0.0, -1.0}, {}, Vec3{1.0}}});
    scene.objects.push_back({"near", {MeshShape::Sphere, 16, {}}, material({0, 0, 0}, {1, 0, 0}, {0, 0, 0}, 1.0),
                             {{0.0, 0.0, 1.0}, {}, Vec3{0.5}}});
    const DebugImages images = renderer.renderDebug(scene, 32, 32);
    EXPECT_FALSE(renderer.stats().depth_test_skipped);
    EXPECT_EQ(images.polygon.at(16, 16).y, 2.0f) << "the near sphere covers the centre";
}

// The covered pixels' bounding box of a render (alpha is coverage).
struct Coverage {
    int min_x, min_y, max_x, max_y;
    std::size_t pixels = 0;
};
Coverage coverageOf(const Image& image) {
    Coverage c{image.width, image.height, -1, -1, 0};
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.at(x, y).w != 0.0f) {
                c.min_x = std::min(c.min_x, x);
                c.max_x = std::max(c.max_x, x);
                c.min_y = std::min(c.min_y, y);
                c.max_y = std::max(c.max_y, y);
                ++c.pixels;
            }
    return c;
}

// A small OBJ the test writes: an octahedron of half-size `size` around `centre`.
fs::path writeOctahedron(const fs::path& dir, const std::string& name, const Vec3& centre, double size) {
    fs::create_directories(dir);
    const fs::path path = dir / name;
    std::ostringstream out;
    out.precision(17);
    const Vec3 corners[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const Vec3& c : corners) {
        const Vec3 p = centre + c * size;
        out << "v " << p.x << " " << p.y << " " << p.z << "\n";
    }
    out << "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
    writeFile(path, out.str());
    return path;
}

TEST_F(GlObjects, FramingFillsAStatedShareOfThePictureAndTouchesNoEdge) {
    Renderer renderer;
    const fs::path dir = fs::temp_directory_path() / "shadelab_gl_objects_framing";
    struct Case {
        const char* what;
        fs::path obj;
        Transform transform;
    };
    const Case cases[] = {
        {"tiny, far from the origin", writeOctahedron(dir, "tiny.obj", {300.0, -120.0, 80.0}, 1e-3), {}},
        {"huge", writeOctahedron(dir, "huge.obj", {0.0, 0.0, 0.0}, 1.0), {{0, 0, 0}, {10, 20, 0}, Vec3{5e3}}},
        {"behind the default camera", writeOctahedron(dir, "behind.obj", {0.0, 0.0, 9.0}, 0.5), {}},
    };
    const int width = 160, height = 120;
    for (const Case& c : cases) {
        Scene scene;
        scene.objects.front().mesh = {MeshShape::Obj, 32, c.obj.string()};
        scene.objects.front().transform = c.transform;
        const Image before = renderer.renderImage(scene, width, height);
        const Coverage unframed = coverageOf(before);
        const BoundingSphere bounds = sceneBounds(scene);
        scene.camera = frameSphere(scene.camera, bounds, double(width) / height);
        EXPECT_NEAR(glm::length(scene.camera.target - bounds.center), 0.0, 1e-9 * (1.0 + glm::length(bounds.center)));
        EXPECT_NEAR(glm::dot(glm::normalize(scene.camera.target - scene.camera.eye), Vec3(0, 0, -1)), 1.0, 1e-12)
            << "the view direction is kept";
        const Coverage framed = coverageOf(renderer.renderImage(scene, width, height));
        ASSERT_GT(framed.pixels, 0u) << c.what;
        // The octahedron's corners lie on its bounding sphere, whose outline spans 80% of the height:
        // its extent is between 1/sqrt(2) of that (edge-on) and all of it.
        const double share = double(std::max(framed.max_x - framed.min_x, framed.max_y - framed.min_y) + 1) / height;
        EXPECT_GE(share, 0.5) << c.what;
        EXPECT_LE(share, 0.85) << c.what;
        EXPECT_GT(framed.min_x, 0) << c.what;
        EXPECT_GT(framed.min_y, 0) << c.what;
        EXPECT_LT(framed.max_x, width - 1) << c.what;
        EXPECT_LT(framed.max_y, height - 1) << c.what;
        std::cout << "[ framing ] " << c.what << ": " << unframed.pixels << " pixels before, " << framed.pixels
                  << " after; extent " << share * 100.0 << "% of the height\n";
    }
    fs::remove_all(dir);
}

// The framing rule (viewFovDeg, camera.h) on the rendered picture: two spheres inside a 16:9 view but
// outside a square one with the same vertical field of view.
TEST_F(GlObjects, AComposedAspectKeepsTheWholeWidthInANarrowerViewAndChangesNoWiderOne) {
    Renderer renderer;
    Scene scene;
    scene.objects.clear();
    for (double x : {-3.5, 3.5})
        scene.objects.push_back({"ball", {MeshShape::Sphere, 32, {}}, Material{}, {{x, 0.0, 0.0}, {}, Vec3{0.6}}});
    scene.camera.eye = {0.0, 0.0, 10.0};
    scene.camera.fov_deg = 30.0;  // half extents at the spheres: 2.7 up, 4.8 across at 16:9
    Scene composed = scene;
    composed.camera.aspect = 16.0 / 9.0;

    const int size = 64;
    const Coverage cut = coverageOf(renderer.renderImage(scene, size, size));
    EXPECT_TRUE(cut.pixels == 0 || cut.min_x == 0 || cut.max_x == size - 1) << "without aspect the sides are cut off";
    const Coverage kept = coverageOf(renderer.renderImage(composed, size, size));
    ASSERT_GT(kept.pixels, 0u);
    EXPECT_GT(kept.min_x, 0) << "both spheres whole, touching no edge";
    EXPECT_LT(kept.max_x, size - 1);
    EXPECT_NEAR(kept.min_x, size - 1 - kept.max_x, 1) << "symmetric about the centre";
    // An upright view keeps the same horizontal extent: the spheres' outer edges at the same share.
    const Coverage upright = coverageOf(renderer.renderImage(composed, size, 2 * size));
    EXPECT_NEAR(double(upright.max_x - upright.min_x), double(kept.max_x - kept.min_x), 2.0);
    // At the composed shape, and wider, the picture is the one without aspect, byte for byte.
    for (const auto& [w, h] : {std::pair{64, 36}, std::pair{96, 36}})
        EXPECT_EQ(renderer.renderImage(composed, w, h).pixels, renderer.renderImage(scene, w, h).pixels) << w << "x" << h;
}

TEST_F(GlObjects, AFittedModelStandsInTheUnitSphere) {
    Renderer renderer;
    const fs::path dir = fs::temp_directory_path() / "shadelab_gl_objects_fit";
    Scene scene;
    scene.objects.front().mesh = {MeshShape::Obj, 32, writeOctahedron(dir, "far.obj", {500.0, 0.0, 0.0}, 40.0).string()};
    EXPECT_EQ(coverageOf(renderer.renderImage(scene, 64, 64)).pixels, 0u) << "out of view without fit";
    scene.objects.front().mesh.fit = true;
    const Coverage fitted = coverageOf(renderer.renderImage(scene, 64, 64));
    EXPECT_GT(fitted.pixels, 400u) << "in view with fit";
    EXPECT_NEAR((fitted.min_x + fitted.max_x) / 2.0, 31.5, 1.0) << "centred";
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadelab
