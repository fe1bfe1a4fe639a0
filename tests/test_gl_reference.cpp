// GPU against the double-precision reference, per pipeline:
//   Phong   — every covered pixel: its read-back position and normal, lit by shadeReference in double,
//             must match the GPU's float colour to 1e-4 per channel;
//   Gouraud — every vertex, through transform feedback, to the same bound;
//   flat    — every pixel of a polygon has one colour, and it is the reference's colour at the
//             polygon's centroid with the polygon's normal;
// plus a non-uniform scale against the analytic ellipsoid normal. The largest errors are printed
// ("[ accuracy ]" lines) and recorded as test properties for the closing note.
#include "gl/gl_api.h"
#include "gl/gl_objects.h"
#include "shadelab/camera.h"
#include "shadelab/mesh.h"
#include "shadelab/osmesa_context.h"
#include "shadelab/reference.h"
#include "shadelab/renderer.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace shadelab {
namespace {

constexpr double kTolerance = 1e-4;  // absolute, per channel, on a float colour target
constexpr double kPi = 3.14159265358979323846;

// Points where the formula itself jumps (the n.l > 0 and n.v > 0 gates of the specular term, a hard
// spot cutoff) are not comparable between float and double: a 1e-7 difference in the inputs flips
// the branch. Points closer than this to such an edge are counted and left out.
constexpr double kEdgeMargin = 1e-4;

bool nearADiscontinuity(const Scene& scene, const Vec3& position, const ShadeResult& ref) {
    if (std::abs(glm::dot(ref.n, ref.v)) < kEdgeMargin) return true;
    for (const Light& light : scene.lights) {
        if (!light.enabled) continue;
        // l computed here rather than taken from LightTerms, which leaves it 0 for a light that does
        // not reach the point (outside a spot's cone).
        const Vec3 l = light.type == LightType::Directional ? -glm::normalize(light.direction)
                                                            : glm::normalize(light.position - position);
        if (std::abs(glm::dot(ref.n, l)) < kEdgeMargin) return true;
        if (light.type == LightType::Spot && light.soft_edge_deg == 0.0) {
            const double cos_angle = glm::dot(-l, glm::normalize(light.direction));
            if (std::abs(cos_angle - std::cos(light.cutoff_deg * kPi / 180.0)) < kEdgeMargin) return true;
        }
    }
    return false;
}

// 1e-4 absolute, except that an energy-normalised lobe multiplies the colour (and every float error in
// it) by its factor, (s+2)/2pi or (s+8)/8pi; there the bound scales with that factor.
double toleranceFor(const Scene& scene) {
    if (!scene.options.energy_normalized) return kTolerance;
    return kTolerance * std::max(1.0, energyNormalization(scene.model, scene.material.shininess));
}

double channelError(const Vec3& gpu, const Vec3& ref) {
    return std::max({std::abs(gpu.x - ref.x), std::abs(gpu.y - ref.y), std::abs(gpu.z - ref.z)});
}

// The largest error seen, with where it happened, for the printed summary.
struct ErrorRecord {
    double error = 0.0;
    std::string where;
    std::size_t compared = 0;
    std::size_t skipped = 0;
    void add(double e, const std::string& context) {
        ++compared;
        if (e > error) {
            error = e;
            where = context;
        }
    }
};

void report(const char* pipeline, const ErrorRecord& record) {
    std::cout << "[ accuracy ] " << pipeline << ": largest |GPU - reference| = " << std::scientific
              << std::setprecision(3) << record.error << std::defaultfloat << " over " << record.compared
              << " points (" << record.skipped << " within " << kEdgeMargin
              << " of a gate or hard cutoff left out); worst: " << record.where << "\n";
    ::testing::Test::RecordProperty(std::string("max_error_") + pipeline, std::to_string(record.error));
}

// ---------------------------------------------------------------------------------------------
// Scenes: every light kind, alone and together.

Light pointLight() {
    Light light;
    light.type = LightType::Point;
    light.position = {2.0, 2.5, 3.0};
    light.color = {1.0, 0.9, 0.8};
    light.attenuation = {1.0, 0.1, 0.05};
    return light;
}
Light directionalLight() {
    Light light;
    light.type = LightType::Directional;
    light.direction = {-1.0, -0.4, -0.8};
    light.color = {0.5, 0.55, 0.6};
    return light;
}
Light softSpotLight() {
    Light light;
    light.type = LightType::Spot;
    light.position = {0.3, 3.0, 2.0};
    light.direction = glm::dvec3(0.0, 0.0, 0.0) - light.position;
    light.color = {1.2, 1.1, 1.0};
    light.attenuation = {0.8, 0.05, 0.02};
    light.cutoff_deg = 22.0;
    light.exponent = 6.0;
    light.soft_edge_deg = 7.0;
    return light;
}
Light hardSpotLight() {
    Light light = softSpotLight();
    light.position = {-2.0, 1.0, 2.5};
    light.direction = glm::dvec3(0.2, 0.1, 0.0) - light.position;
    light.soft_edge_deg = 0.0;
    light.exponent = 0.0;
    light.cutoff_deg = 15.0;
    light.color = {0.6, 0.9, 0.7};
    return light;
}

struct LightSet {
    const char* name;
    std::vector<Light> lights;
};

std::vector<LightSet> lightSets() {
    Light second_point = pointLight();
    second_point.position = {-2.5, -1.0, 2.0};
    second_point.color = {0.3, 0.4, 0.9};
    second_point.attenuation = {0.5, 0.0, 0.1};
    return {{"point", {pointLight()}},
            {"directional", {directionalLight()}},
            {"soft spot", {softSpotLight()}},
            {"hard spot", {hardSpotLight()}},
            {"all kinds", {pointLight(), directionalLight(), softSpotLight(), hardSpotLight(), second_point}}};
}

Scene baseScene() {
    Scene scene;
    scene.shading = ShadingModel::Phong;
    scene.material.ambient = {0.1, 0.08, 0.06};
    scene.material.diffuse = {0.6, 0.5, 0.4};
    scene.material.specular = {0.8, 0.8, 0.8};
    scene.ambient_light = {0.2, 0.2, 0.2};
    scene.mesh = {MeshShape::Sphere, 48, {}};
    scene.camera.eye = {0.0, 0.0, 3.2};
    scene.transform.rotate_deg = {10.0, 20.0, 0.0};
    return scene;
}

std::string describe(const Scene& scene, const char* lights) {
    return std::string(toString(scene.shading)) + "/" + toString(scene.model) + " " +
           toString(scene.options.specular_approx) + (scene.options.energy_normalized ? " normalized" : "") +
           " s=" + std::to_string(scene.material.shininess) + " [" + lights + "] " + toString(scene.mesh.shape);
}

// ---------------------------------------------------------------------------------------------

class GlReference : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = OsMesaContext::create(); }
    static void TearDownTestSuite() { context_.reset(); }
    void SetUp() override { context_->makeCurrent(); }

    static void expectNoGlError(const std::string& after) {
        const GLenum error = glGetError();
        EXPECT_EQ(error, static_cast<GLenum>(GL_NO_ERROR)) << gl::glErrorName(error) << " after " << after;
    }

    // Renders the debug targets and compares every covered pixel against the reference. Returns the
    // number of covered pixels.
    static std::size_t comparePixels(Renderer& renderer, const Scene& scene, const char* lights, int size,
                                     ErrorRecord& record, std::map<double, double>* by_shininess = nullptr) {
        const DebugImages images = renderer.renderDebug(scene, size, size);
        expectNoGlError(describe(scene, lights));
        std::size_t covered = 0;
        double scene_error = 0.0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                // The exact float position the GPU lit, made world-space in double.
                const glm::vec4& p = images.relative_position.at(x, y);
                if (p.w == 0.0f) continue;
                ++covered;
                const Vec3 position = Vec3(p.x, p.y, p.z) + scene.camera.eye;
                const glm::vec4& n = images.normal.at(x, y);
                const glm::vec4& c = images.color.at(x, y);
                const ShadeResult ref = shadeReference(scene, position, Vec3(n.x, n.y, n.z), scene.camera.eye);
                if (nearADiscontinuity(scene, position, ref)) {
                    ++record.skipped;
                    continue;
                }
                const double e = channelError(Vec3(c.x, c.y, c.z), ref.color);
                scene_error = std::max(scene_error, e);
                record.add(e, describe(scene, lights) + " pixel (" + std::to_string(x) + "," + std::to_string(y) + ")");
            }
        EXPECT_LE(scene_error, toleranceFor(scene)) << describe(scene, lights);
        if (by_shininess) (*by_shininess)[scene.material.shininess] = std::max((*by_shininess)[scene.material.shininess], scene_error);
        return covered;
    }

    static std::unique_ptr<OsMesaContext> context_;
};
std::unique_ptr<OsMesaContext> GlReference::context_;

TEST_F(GlReference, PhongPipelineMatchesTheReferencePerPixel) {
    Renderer renderer;
    ErrorRecord record;
    std::map<double, double> by_shininess;
    for (const LightSet& set : lightSets())
        for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong})
            for (double shininess : {1.0, 10.0, 100.0, 1000.0}) {
                Scene scene = baseScene();
                scene.lights = set.lights;
                scene.model = model;
                scene.material.shininess = shininess;
                const std::size_t covered = comparePixels(renderer, scene, set.name, 96, record, &by_shininess);
                EXPECT_GT(covered, 3000u) << "the sphere should cover a good part of the image";
            }
    for (const auto& [shininess, error] : by_shininess)
        std::cout << "[ accuracy ] phong pipeline, shininess " << shininess << ": largest error " << error << "\n";
    report("phong", record);
}

TEST_F(GlReference, PhongPipelineMatchesWithApproximationsNormalisationAndTerms) {
    Renderer renderer;
    ErrorRecord record;
    const LightSet all = lightSets().back();
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong})
        for (SpecularApprox approx : {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian})
            for (double shininess : {0.0, 10.0, 100.0}) {
                Scene scene = baseScene();
                scene.lights = all.lights;
                scene.model = model;
                scene.options.specular_approx = approx;
                scene.options.energy_normalized = approx != SpecularApprox::Pow;
                scene.material.shininess = shininess;
                comparePixels(renderer, scene, all.name, 64, record);
            }
    // Term toggles and a disabled light.
    for (int mask = 0; mask < 8; ++mask) {
        Scene scene = baseScene();
        scene.lights = all.lights;
        scene.lights[1].enabled = false;
        scene.material.shininess = 20.0;
        scene.options.terms = {(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
        comparePixels(renderer, scene, "terms", 48, record);
    }
    report("phong-options", record);
}

TEST_F(GlReference, CameraRelativeLightingKeepsPrecisionFarFromTheOrigin) {
    // Object, lights and eye 10^4 units from the origin: lighting camera-relative keeps the float
    // error where it is near the origin.
    Renderer renderer;
    ErrorRecord record;
    const Vec3 offset{1.0e4, -2.0e4, 5.0e3};
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        Scene scene = baseScene();
        scene.lights = lightSets().back().lights;
        for (Light& light : scene.lights) light.position += offset;
        scene.transform.translate = offset;
        scene.camera.eye += offset;
        scene.camera.target += offset;
        scene.model = model;
        scene.material.shininess = 50.0;
        comparePixels(renderer, scene, "far from origin", 64, record);
    }
    report("phong-far", record);
}

TEST_F(GlReference, GouraudVerticesMatchTheReference) {
    Renderer renderer;
    ErrorRecord record;
    const MeshDesc meshes[] = {{MeshShape::Sphere, 12, {}}, {MeshShape::Icosphere, 2, {}}, {MeshShape::Plane, 8, {}}};
    for (const MeshDesc& mesh : meshes)
        for (const LightSet& set : lightSets())
            for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong})
                for (double shininess : {1.0, 10.0, 100.0, 1000.0}) {
                    Scene scene = baseScene();
                    scene.shading = ShadingModel::Gouraud;
                    scene.mesh = mesh;
                    scene.lights = set.lights;
                    scene.model = model;
                    scene.material.shininess = shininess;
                    const std::vector<VertexLighting> vertices = renderer.captureVertexLighting(scene);
                    expectNoGlError("capture " + describe(scene, set.name));
                    ASSERT_EQ(vertices.size(), buildMesh(mesh).vertices.size());
                    double scene_error = 0.0;
                    for (std::size_t i = 0; i < vertices.size(); ++i) {
                        const VertexLighting& v = vertices[i];
                        const ShadeResult ref = shadeReference(scene, v.position, v.normal, scene.camera.eye);
                        if (nearADiscontinuity(scene, v.position, ref)) {
                            ++record.skipped;
                            continue;
                        }
                        const double e = channelError(v.color, ref.color);
                        scene_error = std::max(scene_error, e);
                        record.add(e, describe(scene, set.name) + " vertex " + std::to_string(i));
                    }
                    EXPECT_LE(scene_error, kTolerance) << describe(scene, set.name);
                }
    report("gouraud", record);
}

TEST_F(GlReference, GouraudCapturedPositionsAndNormalsAreTheMeshTransformed) {
    // The capture reports what the vertex stage used; check that it is the mesh itself, transformed
    // by the model matrix and the inverse transpose, so the comparison above tests the right inputs.
    Renderer renderer;
    Scene scene = baseScene();
    scene.shading = ShadingModel::Gouraud;
    scene.mesh = {MeshShape::Torus, 16, {}};
    scene.transform = {{0.5, -0.25, 0.1}, {30.0, -15.0, 60.0}, {1.0, 2.0, 0.5}};
    scene.lights = {pointLight()};
    const MeshData mesh = buildMesh(scene.mesh);
    const std::vector<VertexLighting> vertices = renderer.captureVertexLighting(scene);
    expectNoGlError("capture torus");
    ASSERT_EQ(vertices.size(), mesh.vertices.size());
    const glm::dmat4 model = modelMatrix(scene.transform);
    const glm::dmat3 normal = normalMatrix(model);
    double position_error = 0.0, normal_error = 0.0;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const Vec3 p = Vec3(model * glm::dvec4(Vec3(mesh.vertices[i].position), 1.0));
        const Vec3 n = glm::normalize(normal * Vec3(mesh.vertices[i].normal));
        position_error = std::max(position_error, glm::length(vertices[i].position - p));
        normal_error = std::max(normal_error, glm::length(vertices[i].normal - n));
    }
    EXPECT_LT(position_error, 1e-5);
    EXPECT_LT(normal_error, 1e-5);
}

// What the reference says about one polygon of `scene`'s flat-expanded mesh: its world normal and
// the colours at its centroid for both sides.
struct PolygonReference {
    Vec3 normal;
    Vec3 front;
    Vec3 back;
    bool near_edge = false;
};

std::map<std::uint32_t, PolygonReference> polygonReferences(const Scene& scene) {
    const FlatMesh flat = expandFlat(buildMesh(scene.mesh));
    const glm::dmat4 model = modelMatrix(scene.transform);
    const glm::dmat3 normal_matrix = normalMatrix(model);
    std::map<std::uint32_t, PolygonReference> result;
    for (std::size_t i = 0; i < flat.mesh.vertices.size(); i += 3) {
        const std::uint32_t polygon = flat.mesh.triangle_polygon[i / 3];
        if (result.contains(polygon)) continue;
        const Vec3 centroid = Vec3(model * glm::dvec4(Vec3(flat.face_centroid[i]), 1.0));
        const Vec3 n = normal_matrix * Vec3(flat.mesh.vertices[i].normal);
        const ShadeResult front = shadeReference(scene, centroid, n, scene.camera.eye);
        const ShadeResult back = shadeReference(scene, centroid, -n, scene.camera.eye);
        result[polygon] = {n, front.color, back.color,
                           nearADiscontinuity(scene, centroid, front) || nearADiscontinuity(scene, centroid, back)};
    }
    return result;
}

TEST_F(GlReference, FlatPolygonsHaveOneColourTheReferencesAtTheirCentroid) {
    Renderer renderer;
    ErrorRecord record;
    std::size_t polygons_seen = 0;
    const MeshDesc meshes[] = {{MeshShape::Sphere, 10, {}}, {MeshShape::Icosphere, 1, {}}, {MeshShape::Cube, 3, {}},
                               {MeshShape::Plane, 4, {}}};
    for (const MeshDesc& mesh : meshes)
        for (const LightSet& set : lightSets())
            for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong})
                for (double shininess : {1.0, 100.0}) {
                    Scene scene = baseScene();
                    scene.shading = ShadingModel::Flat;
                    scene.mesh = mesh;
                    scene.lights = set.lights;
                    scene.model = model;
                    scene.material.shininess = shininess;
                    if (mesh.shape == MeshShape::Plane) scene.transform.rotate_deg = {60.0, 0.0, 0.0};
                    const int size = 80;
                    const DebugImages images = renderer.renderDebug(scene, size, size);
                    expectNoGlError(describe(scene, set.name));
                    const auto references = polygonReferences(scene);
                    // (polygon, visible side) -> the first colour seen there
                    std::map<std::pair<std::uint32_t, bool>, glm::vec4> colour_of;
                    double scene_error = 0.0;
                    for (int y = 0; y < size; ++y)
                        for (int x = 0; x < size; ++x) {
                            const float id = images.polygon.at(x, y).x;
                            if (id == 0.0f) continue;
                            const auto polygon = static_cast<std::uint32_t>(id) - 1;
                            const auto ref = references.find(polygon);
                            ASSERT_NE(ref, references.end()) << "polygon id " << polygon << " is not in the mesh";
                            const bool front = glm::dot(Vec3(glm::vec3(images.normal.at(x, y))), ref->second.normal) > 0.0;
                            const glm::vec4& c = images.color.at(x, y);
                            // Every pixel of a polygon (on one side) has exactly one colour, bit for bit.
                            const auto [first, inserted] = colour_of.emplace(std::make_pair(polygon, front), c);
                            if (!inserted) {
                                EXPECT_EQ(first->second, c) << describe(scene, set.name) << " polygon " << polygon
                                                           << " pixel (" << x << "," << y << ")";
                            }
                            if (ref->second.near_edge) {
                                ++record.skipped;
                                continue;
                            }
                            const double e = channelError(Vec3(c.x, c.y, c.z), front ? ref->second.front : ref->second.back);
                            scene_error = std::max(scene_error, e);
                            record.add(e, describe(scene, set.name) + " polygon " + std::to_string(polygon));
                        }
                    polygons_seen += colour_of.size();
                    EXPECT_LE(scene_error, kTolerance) << describe(scene, set.name);
                }
    EXPECT_GT(polygons_seen, 1000u);
    report("flat", record);
}

TEST_F(GlReference, NonUniformScaleGivesTheEllipsoidsNormals) {
    // A unit sphere scaled by (1, 3, 1) is the ellipsoid x^2 + y^2/9 + z^2 = 1, whose normal at p is
    // proportional to (x, y/9, z). mat3(model) would give (x, y/3, z) instead: a large difference
    // that the test must see as an error.
    Renderer renderer;
    Scene scene = baseScene();
    scene.mesh = {MeshShape::Sphere, 96, {}};
    scene.transform = {{0.3, -0.2, 0.0}, {0.0, 0.0, 0.0}, {1.0, 3.0, 1.0}};
    scene.camera.eye = {0.0, 0.0, 9.0};
    scene.lights = {pointLight(), directionalLight()};
    const int size = 128;
    const DebugImages images = renderer.renderDebug(scene, size, size);
    expectNoGlError("ellipsoid");
    double largest_angle = 0.0, largest_naive_angle = 0.0;
    std::size_t covered = 0;
    for (std::size_t i = 0; i < images.position.pixels.size(); ++i) {
        const glm::vec4& p = images.position.pixels[i];
        if (p.w == 0.0f) continue;
        ++covered;
        const Vec3 q = Vec3(p) - scene.transform.translate;
        const Vec3 analytic = glm::normalize(Vec3(q.x, q.y / 9.0, q.z));
        const Vec3 naive = glm::normalize(Vec3(q.x, q.y / 3.0, q.z));
        const Vec3 gpu = glm::normalize(Vec3(glm::vec3(images.normal.pixels[i])));
        largest_angle = std::max(largest_angle, std::acos(std::clamp(glm::dot(gpu, analytic), -1.0, 1.0)));
        largest_naive_angle = std::max(largest_naive_angle, std::acos(std::clamp(glm::dot(naive, analytic), -1.0, 1.0)));
    }
    EXPECT_GT(covered, 2000u);
    std::cout << "[ accuracy ] non-uniform scale (1,3,1): largest normal angle vs analytic = " << largest_angle
              << " rad (mat3(model) would be off by up to " << largest_naive_angle << " rad)\n";
    RecordProperty("ellipsoid_normal_angle", std::to_string(largest_angle));
    EXPECT_LT(largest_angle, 0.01);
    EXPECT_GT(largest_naive_angle, 0.3);  // the test can tell the wrong transform apart
}

TEST_F(GlReference, MirroringScaleStillLightsTheOutside) {
    // det(model) < 0 reverses the winding; the outside must stay front-facing and lit as without the
    // mirror (a sphere is symmetric, so the mirrored image equals the plain one).
    Renderer renderer;
    Scene scene = baseScene();
    scene.transform = {};
    scene.lights = {pointLight()};
    const Image plain = renderer.renderImage(scene, 48, 48);
    scene.transform.scale = {-1.0, 1.0, 1.0};
    const DebugImages mirrored = renderer.renderDebug(scene, 48, 48);
    expectNoGlError("mirrored sphere");
    double largest = 0.0;
    for (std::size_t i = 0; i < plain.pixels.size(); ++i) {
        largest = std::max(largest, channelError(Vec3(plain.pixels[i]), Vec3(mirrored.color.pixels[i])));
        if (mirrored.position.pixels[i].w != 0.0f) {
            // Outward normal: points away from the centre.
            EXPECT_GT(glm::dot(glm::vec3(mirrored.normal.pixels[i]), glm::vec3(mirrored.position.pixels[i])), 0.0f);
        }
    }
    EXPECT_LT(largest, 1e-3);
}

TEST_F(GlReference, PlaneSeenFromBelowIsLitOnItsUnderside) {
    Renderer renderer;
    Scene scene = baseScene();
    scene.mesh = {MeshShape::Plane, 4, {}};
    scene.transform = {};
    scene.camera.eye = {0.3, -3.0, 0.5};  // below the plane, whose normal is +y
    Light below = pointLight();
    below.position = {0.0, -2.0, 0.0};
    scene.lights = {below};
    ErrorRecord record;
    for (ShadingModel shading : {ShadingModel::Phong, ShadingModel::Gouraud, ShadingModel::Flat}) {
        scene.shading = shading;
        const DebugImages images = renderer.renderDebug(scene, 48, 48);
        expectNoGlError("plane from below");
        std::size_t covered = 0;
        for (std::size_t i = 0; i < images.position.pixels.size(); ++i) {
            if (images.position.pixels[i].w == 0.0f) continue;
            ++covered;
            EXPECT_LT(images.normal.pixels[i].y, 0.0f) << "the visible side's normal faces the eye";
            // Lit by the light below: brighter than ambient alone.
            EXPECT_GT(images.color.pixels[i].r, 0.1f * 0.2f + 0.01f);
        }
        EXPECT_GT(covered, 100u) << toString(shading);
    }
}

}  // namespace
}  // namespace shadelab
