// The microfacet models (every lighting model with MicrofacetTerms, lighting_models.h) on the GPU
// against the double-precision reference, in every pipeline: Phong shading per pixel (the read-back
// position, normal and object id lit by shadeReference), Gouraud per vertex and flat per polygon
// centroid (captureVertexLighting), specialised and generic, every light kind, attenuation, the spot
// cone, each convention, several objects, roughness 0.05 to 1 and a view at grazing angles.
//
// The bound: 1e-4 per channel, relative to the reference's colour where that exceeds 1. A microfacet
// highlight at r = 0.05 is D ~ 1/(pi r^4) ~ 5e4 times brighter than its k_s, and float holds such a
// value to ~6e-8 of itself, so no absolute bound below its brightness could hold there
// (docs/accuracy.md gives the measured errors). Points within 1e-4 of a jump (the n.l and n.v gates,
// a hard spot cutoff) are left out, as in test_gl_reference.cpp.
#include "gl_test.h"
#include "shadelab/lighting_models.h"
#include "shadelab/reference.h"
#include "shadelab/renderer.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace shadelab {
namespace {

constexpr double kTolerance = 1e-4;
// The grazing plane at r <= 0.1 under Phong shading: n.v and n.l near 0.1 and v.h near 0.1, where
// float's rounding of h (6e-8 in direction) moves D's exponent (n x h)^2 / (alpha^2 (n.h)^2) by
// ~2 theta 6e-8 / alpha^2 at alpha = 0.0025. Measured 1.9e-4 relative (docs/accuracy.md).
constexpr double kSharpGrazingTolerance = 3e-4;
double toleranceFor(const Scene& scene) {
    const Object& o = scene.objects[0];
    return o.mesh.shape == MeshShape::Plane && o.material.roughness <= 0.1 ? kSharpGrazingTolerance : kTolerance;
}
constexpr double kEdgeMargin = 1e-4;
constexpr double kPi = 3.14159265358979323846;

std::vector<LightingModel> microfacetModels() {
    std::vector<LightingModel> models;
    for (const LightingModelInfo& m : lightingModels())
        if (m.microfacet) models.push_back(m.id);
    return models;
}

std::vector<Light> everyLightKind() {
    Light point;
    point.type = LightType::Point;
    point.position = {2.0, 2.5, 3.0};
    point.color = {1.0, 0.9, 0.8};
    point.attenuation = {1.0, 0.1, 0.05};
    point.ambient = {0.3, 0.2, 0.1};
    Light directional;
    directional.type = LightType::Directional;
    directional.direction = {-1.0, -0.4, -0.8};
    directional.color = {0.5, 0.55, 0.6};
    Light soft_spot;
    soft_spot.type = LightType::Spot;
    soft_spot.position = {0.3, 3.0, 2.0};
    soft_spot.direction = -soft_spot.position;
    soft_spot.color = {1.2, 1.1, 1.0};
    soft_spot.attenuation = {0.8, 0.05, 0.02};
    soft_spot.cutoff_deg = 22.0;
    soft_spot.exponent = 6.0;
    soft_spot.soft_edge_deg = 7.0;
    Light hard_spot = soft_spot;
    hard_spot.position = {-2.0, 1.0, 2.5};
    hard_spot.direction = Vec3{0.2, 0.1, 0.0} - hard_spot.position;
    hard_spot.soft_edge_deg = 0.0;
    hard_spot.exponent = 0.0;
    hard_spot.cutoff_deg = 15.0;
    // Behind the sphere's left side: its light grazes the silhouette the eye sees edge-on.
    Light grazing = point;
    grazing.position = {-2.5, 0.5, -1.5};
    grazing.color = {0.7, 0.7, 0.9};
    return {point, directional, soft_spot, hard_spot, grazing};
}

Scene sphereScene(LightingModel model, double roughness) {
    Scene scene;
    scene.model = model;
    scene.lights = everyLightKind();
    Material& m = scene.objects[0].material;
    m.ambient = {0.1, 0.08, 0.06};
    m.diffuse = {0.6, 0.5, 0.4};
    m.specular = {1.0, 0.71, 0.29};  // gold's F0
    m.roughness = roughness;
    scene.objects[0].mesh = {MeshShape::Sphere, 48, {}};
    scene.objects[0].transform.rotate_deg = {10.0, 20.0, 0.0};
    scene.camera.eye = {0.0, 0.0, 3.2};
    scene.camera.target = {0.2, -0.1, 0.0};
    return scene;
}

// A plane seen at 85 degrees from its normal, lit from 80 degrees on the other side: n.v and n.l near
// 0 and v.h small over much of it.
Scene grazingPlane(LightingModel model, double roughness) {
    Scene scene = sphereScene(model, roughness);
    scene.objects[0].mesh = {MeshShape::Plane, 16, {}};
    scene.objects[0].transform = {};
    scene.objects[0].transform.scale = {3.0, 1.0, 3.0};
    const double view = 85.0 * kPi / 180.0, light = 80.0 * kPi / 180.0;
    scene.camera.eye = {0.0, 2.0 * std::cos(view), 2.0 * std::sin(view)};
    scene.camera.target = {0.0, 0.0, 0.0};
    Light l;
    l.type = LightType::Directional;
    l.direction = -Vec3{0.1, std::cos(light), -std::sin(light)};
    scene.lights = {l};
    scene.objects[0].material.specular = {0.04, 0.04, 0.04};  // a dielectric: F grows to 1 at grazing
    return scene;
}

// Three spheres of different roughness and F0 side by side.
Scene threeObjects(LightingModel model) {
    Scene scene = sphereScene(model, 0.2);
    Object second = scene.objects[0];
    second.transform.translate = {-1.1, 0.0, -0.5};
    second.transform.scale = {0.5, 0.5, 0.5};
    second.material.roughness = 0.6;
    second.material.specular = {0.04, 0.04, 0.04};
    Object third = second;
    third.transform.translate = {1.1, 0.3, -0.4};
    third.material.roughness = 0.08;
    third.material.specular = {0.95, 0.64, 0.54};
    scene.objects[0].transform.scale = {0.6, 0.6, 0.6};
    scene.objects.push_back(second);
    scene.objects.push_back(third);
    return scene;
}

bool nearAJump(const Scene& scene, const Vec3& position, const ShadeResult& ref) {
    if (std::abs(glm::dot(ref.n, ref.v)) < kEdgeMargin) return true;
    for (const Light& light : scene.lights) {
        const Vec3 l = light.type == LightType::Directional ? -glm::normalize(light.direction)
                                                            : glm::normalize(light.position - position);
        if (std::abs(glm::dot(ref.n, l)) < kEdgeMargin) return true;
        const bool hard = scene.options.convention == Convention::OpenGL ||
                          (light.soft_edge_deg == 0.0);
        if (light.type == LightType::Spot && hard &&
            std::abs(glm::dot(-l, glm::normalize(light.direction)) - std::cos(light.cutoff_deg * kPi / 180.0)) < kEdgeMargin)
            return true;
    }
    return false;
}

// The largest error per (model, pipeline), absolute and relative to max(1, |reference|).
struct Errors {
    double absolute = 0.0;
    double relative = 0.0;
    double brightest = 0.0;  // the largest reference channel compared
    std::size_t compared = 0, skipped = 0;
    std::string where;
    void add(const Vec3& gpu, const Vec3& ref, const std::string& what) {
        ++compared;
        for (int c = 0; c < 3; ++c) {
            const double e = std::abs(gpu[c] - ref[c]);
            absolute = std::max(absolute, e);
            brightest = std::max(brightest, std::abs(ref[c]));
            const double r = e / std::max(1.0, std::abs(ref[c]));
            if (r > relative) {
                relative = r;
                where = what;
            }
        }
    }
};

void report(const std::map<std::string, Errors>& errors) {
    for (const auto& [name, e] : errors) {
        std::cout << "[ accuracy ] " << name << ": largest |GPU - reference| = " << std::scientific << std::setprecision(3)
                  << e.absolute << ", relative to max(1, |reference|) " << e.relative << " (brightest channel "
                  << e.brightest << ")" << std::defaultfloat << " over " << e.compared << " points, " << e.skipped
                  << " near a jump left out; worst: " << e.where << "\n";
        std::string property = "max_relative_error_" + name;
        std::replace(property.begin(), property.end(), ' ', '_');
        ::testing::Test::RecordProperty(property, std::to_string(e.relative));
    }
}

std::string describe(const Scene& scene, const char* what) {
    return std::string(toString(scene.model)) + " " + toString(scene.shading) + " " + toString(scene.options.convention) +
           " r=" + std::to_string(scene.objects[0].material.roughness) + " " + what;
}

const struct {
    const char* name;
    Convention convention;
    bool local_viewer;
} kConventions[] = {{"lecture", Convention::Lecture, true},
                    {"opengl", Convention::OpenGL, true},
                    {"opengl-non-local", Convention::OpenGL, false},
                    {"learnopengl", Convention::LearnOpenGL, true}};

const double kRoughness[] = {0.05, 0.1, 0.3, 0.6, 1.0};

class GlMicrofacet : public GlTest {
protected:
    static void comparePixels(Renderer& renderer, const Scene& scene, const std::string& what, Errors& errors) {
        const int size = 96;
        const DebugImages images = renderer.renderDebug(scene, size, size);
        expectNoGlError(what);
        std::size_t covered = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const glm::vec4& p = images.relative_position.at(x, y);
                if (p.w == 0.0f) continue;
                ++covered;
                const Vec3 position = Vec3(p.x, p.y, p.z) + scene.camera.eye;
                const glm::vec4& n = images.normal.at(x, y);
                const auto object = static_cast<std::size_t>(images.polygon.at(x, y).y) - 1;
                ASSERT_LT(object, scene.objects.size()) << what;
                const ShadeResult ref =
                    shadeReference(scene, scene.objects[object].material, position, Vec3(n.x, n.y, n.z), scene.camera.eye);
                if (nearAJump(scene, position, ref)) {
                    ++errors.skipped;
                    continue;
                }
                const glm::vec4& c = images.color.at(x, y);
                const Vec3 gpu(c.x, c.y, c.z);
                errors.add(gpu, ref.color, what + " pixel (" + std::to_string(x) + "," + std::to_string(y) + ")");
                for (int k = 0; k < 3; ++k)
                    ASSERT_LE(std::abs(gpu[k] - ref.color[k]), toleranceFor(scene) * std::max(1.0, std::abs(ref.color[k])))
                        << what << " pixel (" << x << "," << y << ") channel " << k;
            }
        EXPECT_GT(covered, 1000u) << what;
    }

    static void compareVertices(Renderer& renderer, const Scene& scene, const std::string& what, Errors& errors) {
        for (std::size_t object = 0; object < scene.objects.size(); ++object) {
            const std::vector<VertexLighting> vertices = renderer.captureVertexLighting(scene, object);
            expectNoGlError(what);
            ASSERT_FALSE(vertices.empty()) << what;
            for (std::size_t i = 0; i < vertices.size(); ++i) {
                const VertexLighting& v = vertices[i];
                const ShadeResult ref =
                    shadeReference(scene, scene.objects[object].material, v.position, v.normal, scene.camera.eye);
                if (nearAJump(scene, v.position, ref)) {
                    ++errors.skipped;
                    continue;
                }
                errors.add(v.color, ref.color, what + " vertex " + std::to_string(i));
                for (int k = 0; k < 3; ++k)
                    ASSERT_LE(std::abs(v.color[k] - ref.color[k]), toleranceFor(scene) * std::max(1.0, std::abs(ref.color[k])))
                        << what << " vertex " << i << " channel " << k;
            }
        }
    }

    static void compare(Renderer& renderer, const Scene& scene, const std::string& what, Errors& errors) {
        if (scene.shading == ShadingModel::Phong)
            comparePixels(renderer, scene, what, errors);
        else
            compareVertices(renderer, scene, what, errors);
    }
};

TEST_F(GlMicrofacet, EveryPipelineMatchesTheReferenceAtEveryRoughness) {
    Renderer renderer;
    std::map<std::string, Errors> errors;
    for (LightingModel model : microfacetModels())
        for (ShadingModel shading : {ShadingModel::Phong, ShadingModel::Gouraud, ShadingModel::Flat})
            for (bool specialize : {true, false}) {
                renderer.options().specialize = specialize;
                for (double r : kRoughness) {
                    Scene scene = sphereScene(model, r);
                    scene.shading = shading;
                    if (shading != ShadingModel::Phong) scene.objects[0].mesh.detail = 24;
                    const std::string key = std::string(toString(model)) + " " + toString(shading);
                    compare(renderer, scene, describe(scene, specialize ? "sphere" : "sphere generic"), errors[key]);
                    Scene plane = grazingPlane(model, r);
                    plane.shading = shading;
                    compare(renderer, plane, describe(plane, specialize ? "grazing plane" : "grazing plane generic"),
                            errors[key + " grazing"]);
                }
            }
    report(errors);
}

TEST_F(GlMicrofacet, EachConventionAndSeveralObjectsMatchTheReference) {
    Renderer renderer;
    std::map<std::string, Errors> errors;
    for (LightingModel model : microfacetModels())
        for (ShadingModel shading : {ShadingModel::Phong, ShadingModel::Gouraud, ShadingModel::Flat})
            for (const auto& c : kConventions) {
                Scene scene = threeObjects(model);
                scene.shading = shading;
                scene.options.convention = c.convention;
                scene.options.local_viewer = c.local_viewer;
                if (shading != ShadingModel::Phong)
                    for (Object& o : scene.objects) o.mesh.detail = 16;
                compare(renderer, scene, describe(scene, c.name),
                        errors[std::string(toString(model)) + " " + toString(shading) + " " + c.name]);
            }
    report(errors);
}

TEST_F(GlMicrofacet, TheSpecularOfAMicrofacetModelIsNotKsTimesALobe) {
    // At grazing the dielectric's F rises from F0 = 0.04 towards 1: the specular is white where a k_s
    // lobe would stay a twenty-fifth of the light. The reference says so and the GPU follows it.
    for (LightingModel model : microfacetModels()) {
        const Scene scene = grazingPlane(model, 0.3);
        const Vec3 point{0.0, 0.0, 0.0};
        const ShadeResult ref = shadeReference(scene, point, Vec3{0.0, 1.0, 0.0}, scene.camera.eye);
        ASSERT_EQ(ref.lights.size(), 1u);
        EXPECT_GT(ref.lights[0].specular_weight.x, 0.3) << toString(model);
        EXPECT_GT(ref.lights[0].specular.x, 0.0) << toString(model);
    }
}

}  // namespace
}  // namespace shadelab
