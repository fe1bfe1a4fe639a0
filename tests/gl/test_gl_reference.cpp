// GPU against the double-precision reference, per pipeline:
//   Phong   — every covered pixel: its read-back position, normal and object id, lit by shadeReference
//             in double with that object's material,
//             must match the GPU's float colour to 1e-4 per channel;
//   Gouraud — every vertex, through transform feedback, to the same bound;
//   flat    — every pixel of a polygon has one colour, and it is the reference's colour at the
//             polygon's centroid with the polygon's normal;
// plus a non-uniform scale against the analytic ellipsoid normal. The largest errors are printed
// ("[ accuracy ]" lines) and recorded as test properties for the closing note.
#include "shadelab/gl_api.h"
#include "shadelab/gl_objects.h"
#include "shadelab/camera.h"
#include "shadelab/mesh.h"
#include "gl_test.h"
#include "shadelab/reference.h"
#include "shadelab/renderer.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <functional>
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
// Without the lecture's n.v gate (OpenGL, LearnOpenGL) the Blinn-Phong lobe is defined as 0 at l = -v,
// where the half vector does not exist; next to it h = (l+v)/|l+v| turns by float's 6e-8 / |l+v|
// radians for a rounding in l or v, so points with |l + v| below this are left out as well.
constexpr double kHalfVectorMargin = 1e-2;

// Whether the convention's spot cone has a jump at the cutoff: the lecture's without a soft edge,
// OpenGL's always (it ignores the soft edge), LearnOpenGL's when its ramp is narrower than the
// reference's kMinSpotConeWidth.
bool hardSpotEdge(const Light& light, Convention convention) {
    switch (convention) {
        case Convention::Lecture: return light.soft_edge_deg == 0.0;
        case Convention::OpenGL: return true;
        case Convention::LearnOpenGL:
            return std::cos((light.cutoff_deg - light.soft_edge_deg) * kPi / 180.0) -
                       std::cos(light.cutoff_deg * kPi / 180.0) <=
                   kMinSpotConeWidth;
    }
    return true;
}

bool nearADiscontinuity(const Scene& scene, const Vec3& position, const ShadeResult& ref) {
    const Convention convention = scene.options.convention;
    // The n.v gate is the lecture's alone; OpenGL gates on n.l, LearnOpenGL not at all.
    if (convention == Convention::Lecture && std::abs(glm::dot(ref.n, ref.v)) < kEdgeMargin) return true;
    for (const Light& light : scene.lights) {
        if (!light.enabled) continue;
        // l computed here rather than taken from LightTerms, which leaves it 0 for a light that does
        // not reach the point (outside a spot's cone).
        const Vec3 l = light.type == LightType::Directional ? -glm::normalize(light.direction)
                                                            : glm::normalize(light.position - position);
        if (convention != Convention::LearnOpenGL && std::abs(glm::dot(ref.n, l)) < kEdgeMargin) return true;
        if (convention != Convention::Lecture && scene.model == LightingModel::BlinnPhong &&
            glm::length(l + ref.v) < kHalfVectorMargin)
            return true;
        if (light.type == LightType::Spot && hardSpotEdge(light, convention)) {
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
    return kTolerance * std::max(1.0, energyNormalization(scene.model, scene.objects[0].material.shininess));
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
    scene.objects[0].material.ambient = {0.1, 0.08, 0.06};
    scene.objects[0].material.diffuse = {0.6, 0.5, 0.4};
    scene.objects[0].material.specular = {0.8, 0.8, 0.8};
    scene.ambient_light = {0.2, 0.2, 0.2};
    scene.objects[0].mesh = {MeshShape::Sphere, 48, {}};
    scene.camera.eye = {0.0, 0.0, 3.2};
    scene.objects[0].transform.rotate_deg = {10.0, 20.0, 0.0};
    return scene;
}

std::string describe(const Scene& scene, const char* lights) {
    const Options& o = scene.options;
    const std::string convention =
        o.convention == Convention::Lecture
            ? ""
            : std::string(" ") + toString(o.convention) +
                  (o.convention == Convention::OpenGL && !o.local_viewer ? " non-local-viewer" : "");
    return std::string(toString(scene.shading)) + "/" + toString(scene.model) + " " +
           toString(scene.options.specular_approx) + (scene.options.energy_normalized ? " normalized" : "") +
           convention + " s=" + std::to_string(scene.objects[0].material.shininess) + " [" + lights + "] " +
           toString(scene.objects[0].mesh.shape);
}

// ---------------------------------------------------------------------------------------------
// The conventions switch (docs/conventions.md): one scene per convention setting, every light kind.

struct ConventionCase {
    const char* name;
    Convention convention;
    bool local_viewer;
};

const ConventionCase kConventionCases[] = {
    {"lecture", Convention::Lecture, true},
    {"opengl", Convention::OpenGL, true},
    {"opengl non-local viewer", Convention::OpenGL, false},
    {"learnopengl", Convention::LearnOpenGL, true},
};

// Every light kind (the soft spot's 7 degree edge is LearnOpenGL's ramp, the hard spot its hard edge),
// each with a per-light ambient (used by OpenGL only), and one point light behind the sphere's left
// side whose highlights LearnOpenGL keeps on the unlit side.
std::vector<Light> conventionLights() {
    std::vector<Light> lights = lightSets().back().lights;
    lights[0].ambient = {0.5, 0.4, 0.3};   // point
    lights[1].ambient = {0.1, 0.2, 0.3};   // directional
    lights[2].ambient = {0.6, 0.6, 0.5};   // soft spot
    lights[3].ambient = {0.3, 0.5, 0.4};   // hard spot
    Light behind = pointLight();
    behind.position = {-2.5, 0.5, -1.5};
    behind.color = {0.7, 0.7, 0.9};
    behind.ambient = {0.4, 0.3, 0.2};
    lights.push_back(behind);
    return lights;
}

Scene conventionScene(const ConventionCase& c) {
    Scene scene = baseScene();
    scene.lights = conventionLights();
    scene.options.convention = c.convention;
    scene.options.local_viewer = c.local_viewer;
    // The non-local viewer looks along eye - target; aim the camera off-centre so that direction is
    // not the local one at the image centre.
    scene.camera.target = {0.2, -0.1, 0.0};
    return scene;
}

// What the comparisons saw of the convention's distinguishing features, so a test can show they
// were exercised: per-light ambient on the unlit side, a highlight where n.l <= 0, a point inside
// LearnOpenGL's ramp (spot factor strictly between 0 and 1).
struct ConventionCoverage {
    std::size_t ambient_on_unlit_side = 0;
    std::size_t highlight_on_unlit_side = 0;
    std::size_t inside_ramp = 0;
    void add(const Scene& scene, const ShadeResult& ref) {
        for (std::size_t i = 0; i < ref.lights.size(); ++i) {
            const LightTerms& t = ref.lights[i];
            const bool unlit = t.n_dot_l <= 0.0;
            if (unlit && glm::length(t.ambient) > 1e-3) ++ambient_on_unlit_side;
            if (unlit && glm::length(t.specular) > 1e-3) ++highlight_on_unlit_side;
            if (scene.lights[i].type == LightType::Spot && scene.lights[i].soft_edge_deg > 0.0 && t.spot > 0.0 &&
                t.spot < 1.0 && scene.options.convention == Convention::LearnOpenGL)
                ++inside_ramp;
        }
    }
};

// The bound of the convention comparisons: kTolerance (1e-4), except at the top shininess 1000, where
// float itself cannot hold it everywhere. There the lobe x^s has the slope s x^(s-1) ~ 850 at a
// highlight's brightest pixels, and float resolves r.v (or n.h) near 1 only to 6e-8, so each rounding
// of x (in l, r and the dot product) moves the colour by ~5e-5 per unit of I k_s / A. Measured: 9.1e-5
// (lecture, opengl, learnopengl) and 1.2e-4 (opengl with the non-local viewer, the Phong lobe at
// r.v = 0.99983, where about 4 float ulps of r.v account for it). The foundation scenes of
// PhongPipelineMatchesTheReferencePerPixel keep 1e-4 at every shininess.
constexpr double kTopShininess = 1000.0;
constexpr double kTopShininessTolerance = 2e-4;
double conventionTolerance(const Scene& scene) {
    return scene.objects[0].material.shininess >= kTopShininess ? kTopShininessTolerance : toleranceFor(scene);
}

// The largest error per convention, printed at the end of each convention test.
void reportConventions(const char* pipeline, const std::map<std::string, ErrorRecord>& records) {
    for (const auto& [name, record] : records) {
        const std::string label = std::string(pipeline) + ", " + name;
        std::cout << "[ accuracy ] " << label << ": largest |GPU - reference| = " << std::scientific
                  << std::setprecision(3) << record.error << std::defaultfloat << " over " << record.compared
                  << " points (" << record.skipped << " near a jump left out); worst: " << record.where << "\n";
        std::string property = std::string("max_error_") + pipeline + "_" + name;
        std::replace(property.begin(), property.end(), ' ', '_');
        ::testing::Test::RecordProperty(property, std::to_string(record.error));
    }
}

// ---------------------------------------------------------------------------------------------

class GlReference : public GlTest {
protected:
    // Renders the debug targets and compares every covered pixel against the reference (the points
    // within 1e-4 of a jump are counted in record.skipped instead); `on_compared` sees the reference
    // at every compared pixel.
    struct PixelComparison {
        std::size_t covered = 0;  // pixels the object covers
        double largest = 0.0;     // the largest channel error over the compared pixels
    };
    static PixelComparison renderAndCompare(Renderer& renderer, const Scene& scene, const std::string& what, int size,
                                            ErrorRecord& record,
                                            const std::function<void(const ShadeResult&)>& on_compared = {}) {
        const DebugImages images = renderer.renderDebug(scene, size, size);
        expectNoGlError(what);
        PixelComparison result;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                // The exact float position the GPU lit, made world-space in double.
                const glm::vec4& p = images.relative_position.at(x, y);
                if (p.w == 0.0f) continue;
                ++result.covered;
                const Vec3 position = Vec3(p.x, p.y, p.z) + scene.camera.eye;
                const glm::vec4& n = images.normal.at(x, y);
                const glm::vec4& c = images.color.at(x, y);
                // The object id (polygon.y = index + 1) names whose material lit the pixel.
                const float id = images.polygon.at(x, y).y;
                EXPECT_TRUE(id >= 1.0f && id <= static_cast<float>(scene.objects.size())) << what << " object id " << id;
                const std::size_t object = std::min(static_cast<std::size_t>(std::max(id, 1.0f)) - 1, scene.objects.size() - 1);
                const ShadeResult ref = shadeReference(scene, scene.objects[object].material, position,
                                                       Vec3(n.x, n.y, n.z), scene.camera.eye);
                if (nearADiscontinuity(scene, position, ref)) {
                    ++record.skipped;
                    continue;
                }
                if (on_compared) on_compared(ref);
                const double e = channelError(Vec3(c.x, c.y, c.z), ref.color);
                result.largest = std::max(result.largest, e);
                record.add(e, what + " pixel (" + std::to_string(x) + "," + std::to_string(y) + ")");
            }
        return result;
    }

    // Compares each captured vertex (captureVertexLighting) against the reference at its own position
    // and normal, as renderAndCompare does for pixels. Returns the largest channel error.
    static double compareVertices(const Scene& scene, const std::vector<VertexLighting>& vertices,
                                  const std::string& what, ErrorRecord& record) {
        double largest = 0.0;
        for (std::size_t i = 0; i < vertices.size(); ++i) {
            const VertexLighting& v = vertices[i];
            const ShadeResult ref = shadeReference(scene, v.position, v.normal, scene.camera.eye);
            if (nearADiscontinuity(scene, v.position, ref)) {
                ++record.skipped;
                continue;
            }
            const double e = channelError(v.color, ref.color);
            largest = std::max(largest, e);
            record.add(e, what + " vertex " + std::to_string(i));
        }
        return largest;
    }

    // renderAndCompare for the lecture scenes, against toleranceFor. Returns the number of covered pixels.
    static std::size_t comparePixels(Renderer& renderer, const Scene& scene, const char* lights, int size,
                                     ErrorRecord& record, std::map<double, double>* by_shininess = nullptr) {
        const auto [covered, scene_error] = renderAndCompare(renderer, scene, describe(scene, lights), size, record);
        EXPECT_LE(scene_error, toleranceFor(scene)) << describe(scene, lights);
        if (by_shininess) (*by_shininess)[scene.objects[0].material.shininess] = std::max((*by_shininess)[scene.objects[0].material.shininess], scene_error);
        return covered;
    }

};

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
                scene.objects[0].material.shininess = shininess;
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
                scene.objects[0].material.shininess = shininess;
                comparePixels(renderer, scene, all.name, 64, record);
            }
    // Term toggles and a disabled light.
    for (int mask = 0; mask < 8; ++mask) {
        Scene scene = baseScene();
        scene.lights = all.lights;
        scene.lights[1].enabled = false;
        scene.objects[0].material.shininess = 20.0;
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
        scene.objects[0].transform.translate = offset;
        scene.camera.eye += offset;
        scene.camera.target += offset;
        scene.model = model;
        scene.objects[0].material.shininess = 50.0;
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
                    scene.objects[0].mesh = mesh;
                    scene.lights = set.lights;
                    scene.model = model;
                    scene.objects[0].material.shininess = shininess;
                    const std::vector<VertexLighting> vertices = renderer.captureVertexLighting(scene);
                    expectNoGlError("capture " + describe(scene, set.name));
                    ASSERT_EQ(vertices.size(), buildMesh(mesh).vertices.size());
                    const double scene_error = compareVertices(scene, vertices, describe(scene, set.name), record);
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
    scene.objects[0].mesh = {MeshShape::Torus, 16, {}};
    scene.objects[0].transform = {{0.5, -0.25, 0.1}, {30.0, -15.0, 60.0}, {1.0, 2.0, 0.5}};
    scene.lights = {pointLight()};
    const MeshData mesh = buildMesh(scene.objects[0].mesh);
    const std::vector<VertexLighting> vertices = renderer.captureVertexLighting(scene);
    expectNoGlError("capture torus");
    ASSERT_EQ(vertices.size(), mesh.vertices.size());
    const glm::dmat4 model = modelMatrix(scene.objects[0].transform);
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
    const FlatMesh flat = expandFlat(buildMesh(scene.objects[0].mesh));
    const glm::dmat4 model = modelMatrix(scene.objects[0].transform);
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
                    scene.objects[0].mesh = mesh;
                    scene.lights = set.lights;
                    scene.model = model;
                    scene.objects[0].material.shininess = shininess;
                    if (mesh.shape == MeshShape::Plane) scene.objects[0].transform.rotate_deg = {60.0, 0.0, 0.0};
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
    scene.objects[0].mesh = {MeshShape::Sphere, 96, {}};
    scene.objects[0].transform = {{0.3, -0.2, 0.0}, {0.0, 0.0, 0.0}, {1.0, 3.0, 1.0}};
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
        const Vec3 q = Vec3(p) - scene.objects[0].transform.translate;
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
    scene.objects[0].transform = {};
    scene.lights = {pointLight()};
    const Image plain = renderer.renderImage(scene, 48, 48);
    scene.objects[0].transform.scale = {-1.0, 1.0, 1.0};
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
    scene.objects[0].mesh = {MeshShape::Plane, 4, {}};
    scene.objects[0].transform = {};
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

TEST_F(GlReference, PhongPipelineMatchesTheReferenceUnderEachConvention) {
    // Per pixel, to the same 1e-4 bound, under each convention, with both lighting models, shininess
    // 1 to 1000, and the specialised as well as the generic program (which reads the convention from
    // a uniform).
    Renderer renderer;
    std::map<std::string, ErrorRecord> records;
    std::map<std::string, ConventionCoverage> coverage;
    std::map<std::string, double> largest_by_shininess;
    for (bool specialize : {true, false}) {
        renderer.options().specialize = specialize;
        for (const ConventionCase& c : kConventionCases)
            for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong})
                for (double shininess : {1.0, 10.0, 100.0, 1000.0}) {
                    Scene scene = conventionScene(c);
                    scene.model = model;
                    scene.objects[0].material.shininess = shininess;
                    const std::string what = describe(scene, c.name) + (specialize ? "" : " generic");
                    ConventionCoverage& covers = coverage[c.name];
                    const auto [covered, scene_error] = renderAndCompare(
                        renderer, scene, what, 96, records[c.name], [&](const ShadeResult& ref) { covers.add(scene, ref); });
                    EXPECT_EQ(renderer.stats().variant.find("generic") != std::string::npos, !specialize)
                        << renderer.stats().variant;
                    EXPECT_GT(covered, 3000u) << what;
                    EXPECT_LE(scene_error, conventionTolerance(scene)) << what;
                    double& by_shininess = largest_by_shininess[std::string(c.name) + ", shininess " +
                                                                std::to_string(static_cast<int>(shininess))];
                    by_shininess = std::max(by_shininess, scene_error);
                }
    }
    for (const auto& [what, error] : largest_by_shininess)
        std::cout << "[ accuracy ] phong pipeline, " << what << ": largest error " << error << "\n";
    // Each convention's own features were compared, not just present in the scene.
    EXPECT_EQ(coverage["lecture"].ambient_on_unlit_side, 0u);
    EXPECT_EQ(coverage["lecture"].highlight_on_unlit_side, 0u);
    EXPECT_GT(coverage["opengl"].ambient_on_unlit_side, 1000u);
    EXPECT_GT(coverage["opengl non-local viewer"].ambient_on_unlit_side, 1000u);
    EXPECT_EQ(coverage["opengl"].highlight_on_unlit_side, 0u);
    EXPECT_GT(coverage["learnopengl"].highlight_on_unlit_side, 100u);
    EXPECT_GT(coverage["learnopengl"].inside_ramp, 100u);
    EXPECT_EQ(coverage["learnopengl"].ambient_on_unlit_side, 0u);
    reportConventions("phong", records);
}

TEST_F(GlReference, GouraudAndFlatVerticesMatchTheReferenceUnderEachConvention) {
    // The vertex stage's lighting through transform feedback (Gouraud: at every vertex; flat: at each
    // polygon's centroid with its normal), under each convention, specialised and generic.
    Renderer renderer;
    std::map<std::string, ErrorRecord> records;
    const MeshDesc gouraud_meshes[] = {{MeshShape::Sphere, 12, {}}, {MeshShape::Icosphere, 2, {}},
                                       {MeshShape::Plane, 8, {}}};
    const MeshDesc flat_meshes[] = {{MeshShape::Sphere, 10, {}}, {MeshShape::Cube, 3, {}}};
    for (bool specialize : {true, false}) {
        renderer.options().specialize = specialize;
        for (ShadingModel shading : {ShadingModel::Gouraud, ShadingModel::Flat}) {
            const auto& meshes = shading == ShadingModel::Gouraud ? std::vector<MeshDesc>(std::begin(gouraud_meshes), std::end(gouraud_meshes))
                                                                   : std::vector<MeshDesc>(std::begin(flat_meshes), std::end(flat_meshes));
            for (const MeshDesc& mesh : meshes)
                for (const ConventionCase& c : kConventionCases)
                    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong})
                        for (double shininess : {1.0, 100.0, 1000.0}) {
                            Scene scene = conventionScene(c);
                            scene.shading = shading;
                            scene.objects[0].mesh = mesh;
                            scene.model = model;
                            scene.objects[0].material.shininess = shininess;
                            const std::string what =
                                describe(scene, c.name) + (specialize ? "" : " generic");
                            const std::vector<VertexLighting> vertices = renderer.captureVertexLighting(scene);
                            expectNoGlError("capture " + what);
                            ASSERT_FALSE(vertices.empty()) << what;
                            ErrorRecord& record = records[std::string(toString(shading)) + " " + c.name];
                            const double scene_error = compareVertices(scene, vertices, what, record);
                            EXPECT_LE(scene_error, conventionTolerance(scene)) << what;
                        }
        }
    }
    reportConventions("vertex", records);
}

// A plane facing +y seen from above, lit only by a directional light from just below its horizon: n.l
// < 0 everywhere, so no diffuse, while the mirror and half vectors still lean toward the eye.
Scene unlitSidePlane() {
    Scene scene = baseScene();
    scene.objects[0].mesh = {MeshShape::Plane, 4, {}};
    scene.objects[0].transform = {};
    scene.camera.eye = {0.0, 2.5, 1.5};
    scene.ambient_light = {0.0, 0.0, 0.0};
    scene.objects[0].material.shininess = 2.0;
    Light grazing = directionalLight();
    grazing.direction = {0.0, 0.2, 1.0};  // l = normalize(0, -0.2, -1): below the plane's horizon
    grazing.color = {1.0, 1.0, 1.0};
    scene.lights = {grazing};
    return scene;
}

TEST_F(GlReference, LearnOpenGLKeepsTheHighlightOnTheUnlitSideWhereTheOthersHaveNone) {
    Renderer renderer;
    for (bool specialize : {true, false})
        for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
            renderer.options().specialize = specialize;
            Scene scene = unlitSidePlane();
            scene.model = model;
            std::map<Convention, double> brightest;
            for (Convention convention : {Convention::Lecture, Convention::OpenGL, Convention::LearnOpenGL}) {
                scene.options.convention = convention;
                const DebugImages images = renderer.renderDebug(scene, 48, 48);
                const std::string what = describe(scene, "grazing") + (specialize ? "" : " generic");
                expectNoGlError(what);
                const Vec3 l = -glm::normalize(scene.lights[0].direction);
                std::size_t covered = 0;
                double largest_error = 0.0;
                for (std::size_t i = 0; i < images.color.pixels.size(); ++i) {
                    if (images.relative_position.pixels[i].w == 0.0f) continue;
                    ++covered;
                    const Vec3 n = Vec3(glm::vec3(images.normal.pixels[i]));
                    ASSERT_LT(glm::dot(n, l), 0.0) << what << ": the light must be below every visible point";
                    const Vec3 colour = Vec3(glm::vec3(images.color.pixels[i]));
                    brightest[convention] = std::max({brightest[convention], colour.x, colour.y, colour.z});
                    const glm::vec4& p = images.relative_position.pixels[i];
                    const Vec3 position = Vec3(p.x, p.y, p.z) + scene.camera.eye;
                    largest_error = std::max(
                        largest_error, channelError(colour, shadeReference(scene, position, n, scene.camera.eye).color));
                }
                EXPECT_GT(covered, 500u) << what;
                EXPECT_LE(largest_error, kTolerance) << what;
            }
            // Gated by n.l > 0: exactly black. Not gated: a visible highlight.
            EXPECT_EQ(brightest[Convention::Lecture], 0.0) << toString(model);
            EXPECT_EQ(brightest[Convention::OpenGL], 0.0) << toString(model);
            EXPECT_GT(brightest[Convention::LearnOpenGL], 0.05) << toString(model);
        }
}

TEST_F(GlReference, OpenGLPerLightAmbientLightsTheUnlitSide) {
    // A point light to the right of the sphere, with no global ambient: the left half gets nothing
    // from it under the lecture, and k_a a_cli / A(d) under OpenGL, falling off with the distance.
    Renderer renderer;
    for (bool specialize : {true, false}) {
        renderer.options().specialize = specialize;
        Scene scene = baseScene();
        scene.objects[0].transform = {};
        scene.ambient_light = {0.0, 0.0, 0.0};
        Light side = pointLight();
        side.position = {3.0, 0.0, 0.0};
        side.attenuation = {1.0, 0.3, 0.0};
        side.ambient = {2.0, 1.5, 1.0};
        scene.lights = {side};
        std::map<Convention, std::pair<double, double>> unlit_range;  // darkest and brightest unlit pixel
        for (Convention convention : {Convention::Lecture, Convention::OpenGL}) {
            scene.options.convention = convention;
            const DebugImages images = renderer.renderDebug(scene, 64, 64);
            const std::string what = describe(scene, "side") + (specialize ? "" : " generic");
            expectNoGlError(what);
            EXPECT_EQ(renderer.stats().lights_drawn, 1) << what;
            if (specialize && convention == Convention::OpenGL) {
                EXPECT_NE(renderer.stats().variant.find("opengl light-ambient"), std::string::npos)
                    << renderer.stats().variant;
            }
            auto& [darkest, brightest] = unlit_range[convention];
            darkest = 1e9;
            brightest = 0.0;
            std::size_t unlit = 0;
            for (std::size_t i = 0; i < images.color.pixels.size(); ++i) {
                const glm::vec4& p = images.relative_position.pixels[i];
                if (p.w == 0.0f) continue;
                const Vec3 position = Vec3(p.x, p.y, p.z) + scene.camera.eye;
                const Vec3 n = Vec3(glm::vec3(images.normal.pixels[i]));
                if (glm::dot(n, glm::normalize(side.position - position)) > -1e-3) continue;
                ++unlit;
                const Vec3 colour = Vec3(glm::vec3(images.color.pixels[i]));
                const ShadeResult ref = shadeReference(scene, position, n, scene.camera.eye);
                EXPECT_LE(channelError(colour, ref.color), kTolerance) << what << " pixel " << i;
                darkest = std::min(darkest, colour.x);
                brightest = std::max(brightest, colour.x);
            }
            EXPECT_GT(unlit, 500u) << what;
        }
        EXPECT_EQ(unlit_range[Convention::Lecture].second, 0.0) << "the lecture has no per-light ambient";
        // On the unit sphere n = p, so n.l < 0 means 3x < 1, and d = |light - p| = sqrt(10 - 6x) lies in
        // (sqrt 8, 4]: k_a a / A(d) over that range brackets every unlit pixel, and falls off across it.
        const double k_a = scene.objects[0].material.ambient.x, a = side.ambient.x;
        EXPECT_GE(unlit_range[Convention::OpenGL].first, k_a * a / attenuationAt(side.attenuation, 4.0) - kTolerance);
        EXPECT_LE(unlit_range[Convention::OpenGL].second,
                  k_a * a / attenuationAt(side.attenuation, std::sqrt(8.0)) + kTolerance);
        EXPECT_GT(unlit_range[Convention::OpenGL].second, unlit_range[Convention::OpenGL].first * 1.1);
    }
}

}  // namespace
}  // namespace shadelab
