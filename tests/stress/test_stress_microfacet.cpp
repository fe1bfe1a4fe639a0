// The microfacet models (lighting_models.h's entries with MicrofacetTerms) at their numerical edges, in
// every pipeline, specialised and generic, on the GPU and in the reference: n.v -> 0 (a sphere's
// silhouette and a plane seen edge-on), n.l -> 0 (a light on the horizon), v.h -> 0 (light and eye
// almost opposite, both grazing), r = 0.01 and 1, and intensities of 1e9. Every pixel must be finite
// and not negative; the reference must be finite at every pixel the GPU lit.
#include "gl_test_context.h"
#include "shadelab/gl_api.h"
#include "shadelab/lighting_models.h"
#include "shadelab/reference.h"
#include "shadelab/renderer.h"
#include "shadelab/validity.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace shadelab {
namespace {

constexpr double kPi = 3.14159265358979323846;

Light directionalFrom(const Vec3& to_light, double intensity) {
    Light l;
    l.type = LightType::Directional;
    l.direction = -to_light;
    l.color = Vec3{intensity};
    return l;
}

// A plane (normal +y) seen from `view_deg` off its normal and lit from `light_deg` on the far side.
Scene plane(double view_deg, double light_deg, double intensity) {
    Scene s;
    s.objects[0].mesh = {MeshShape::Plane, 8, {}};
    s.objects[0].transform.scale = {3.0, 1.0, 3.0};
    const double v = view_deg * kPi / 180.0, l = light_deg * kPi / 180.0;
    s.camera.eye = {0.0, 2.0 * std::cos(v), 2.0 * std::sin(v)};
    s.camera.target = {0.0, 0.0, 0.0};
    s.lights = {directionalFrom({0.0, std::cos(l), -std::sin(l)}, intensity)};
    return s;
}

// A sphere lit from just behind its silhouette by a point light and head-on by a directional light.
Scene sphere(double intensity) {
    Scene s;
    s.objects[0].mesh = {MeshShape::Sphere, 64, {}};
    Light behind;
    behind.type = LightType::Point;
    behind.position = {3.0, 0.2, -0.05};
    behind.color = Vec3{intensity};
    s.lights = {behind, directionalFrom({0.0, 0.0, 1.0}, intensity)};
    return s;
}

struct Case {
    std::string name;
    Scene scene;
};

std::vector<Case> edgeCases() {
    std::vector<Case> cases;
    for (double intensity : {1.0, 1e9}) {
        const std::string i = intensity > 1.0 ? " I=1e9" : "";
        cases.push_back({"sphere silhouette" + i, sphere(intensity)});
        cases.push_back({"plane n.v->0" + i, plane(89.99, 45.0, intensity)});
        cases.push_back({"plane n.l->0" + i, plane(45.0, 89.99, intensity)});
        cases.push_back({"plane v.h->0" + i, plane(89.9, 89.9, intensity)});
    }
    return cases;
}

bool finiteNonNegative(const glm::vec4& c) {
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(c[k]) || c[k] < 0.0f) return false;
    return true;
}

TEST(StressMicrofacet, NoNanOrInfAtGrazingAnglesExtremeRoughnessOrHugeIntensities) {
    const std::unique_ptr<GlContext> context = createTestContext();
    context->makeCurrent();
    Renderer renderer;
    constexpr int kSize = 64;
    std::size_t renders = 0, pixels = 0;
    for (const LightingModelInfo& m : lightingModels()) {
        if (!m.microfacet) continue;
        for (const Case& c : edgeCases())
            for (double r : {kMinRoughness, 0.05, kMaxRoughness})
                for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
                    for (bool specialize : {true, false}) {
                        Scene scene = c.scene;
                        scene.model = m.id;
                        scene.shading = shading;
                        scene.objects[0].material.roughness = r;
                        scene.objects[0].material.specular = {1.0, 0.71, 0.29};
                        renderer.options().specialize = specialize;
                        const std::string what = std::string(m.key) + " " + toString(shading) + (specialize ? "" : " generic") +
                                                 " r=" + std::to_string(r) + " " + c.name;
                        const DebugImages images = renderer.renderDebug(scene, kSize, kSize);
                        ++renders;
                        ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << what;
                        for (int y = 0; y < kSize; ++y)
                            for (int x = 0; x < kSize; ++x) {
                                const glm::vec4& p = images.relative_position.at(x, y);
                                if (p.w == 0.0f) continue;
                                ++pixels;
                                ASSERT_TRUE(finiteNonNegative(images.color.at(x, y)))
                                    << what << " pixel (" << x << "," << y << "): " << images.color.at(x, y).x << " "
                                    << images.color.at(x, y).y << " " << images.color.at(x, y).z;
                                const glm::vec4& n = images.normal.at(x, y);
                                const Vec3 ref = shadeColor(scene, Vec3(p.x, p.y, p.z) + scene.camera.eye,
                                                            Vec3(n.x, n.y, n.z), scene.camera.eye);
                                ASSERT_TRUE(std::isfinite(ref.x) && std::isfinite(ref.y) && std::isfinite(ref.z)) << what;
                            }
                    }
    }
    std::cout << "[ stress ] microfacet edges: " << renders << " renders, " << pixels << " lit pixels, all finite\n";
    EXPECT_GT(pixels, 10000u);
}

}  // namespace
}  // namespace shadelab
