// Float against double, per shininess decade: the worst relative error of the GPU's float
// shader path against the double reference. The Phong pipeline renders a specular-only sphere
// (k_s = 1, one light of intensity 1, so the colour IS the lobe); each covered pixel's read-back
// position and normal are relit by the reference, so interpolation is not part of the error, only the
// float evaluation of the formula (dot products, normalisations, pow). The table is printed in
// Markdown and copied into docs/accuracy.md ("Float against double"); reproduce it with
//   ./build/default/tests/shadelab_stress_gpu_tests --gtest_filter='FloatVsDouble.*'
#include "gl_test_context.h"
#include "shadelab/reference.h"
#include "shadelab/renderer.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace shadelab {
namespace {

constexpr int kSize = 192;
// Relative errors are taken where the lobe is at least this large (the highlight). Below it a relative
// error mostly measures the float cancellation in a dot product near 0 (at s = 1 the lobe is r.v
// itself: 1e-7 absolute is 1e-4 relative at r.v = 1e-3); the absolute column covers every pixel.
constexpr double kRelativeFloor = 1e-2;
// Pixels this close to the n.l = 0 or n.v = 0 gates are left out (a float/double branch flip).
constexpr double kEdgeMargin = 1e-4;
// The stress suite's tolerance (test_stress_gpu.cpp) for a point whose bound is 1, all of it specular.
constexpr double kAbsoluteTolerance = 1e-4;
constexpr double kPowErrorPerShininess = 1e-6;

struct Row {
    double worst_relative = 0.0;
    double worst_absolute = 0.0;
    long highlight_pixels = 0;
    long pixels = 0;
};

Scene lobeScene(LightingModel model, double shininess, const Vec3& light_direction) {
    Scene scene;
    scene.shading = ShadingModel::Phong;
    scene.model = model;
    scene.objects[0].material.ambient = Vec3{0.0};
    scene.objects[0].material.diffuse = Vec3{0.0};
    scene.objects[0].material.specular = Vec3{1.0};
    scene.objects[0].material.shininess = shininess;
    scene.options.terms = {false, false, true};
    scene.ambient_light = Vec3{0.0};
    Light light;
    light.type = LightType::Directional;
    light.direction = light_direction;
    light.color = Vec3{1.0};
    scene.lights = {light};
    scene.objects[0].mesh = {MeshShape::Sphere, 128, {}};
    scene.camera.eye = {0.0, 0.0, 2.8};
    scene.camera.fov_deg = 45.0;
    return scene;
}

void accumulate(Renderer& renderer, const Scene& scene, Row& row) {
    const DebugImages images = renderer.renderDebug(scene, kSize, kSize);
    const Vec3 l = -glm::normalize(scene.lights[0].direction);
    for (std::size_t i = 0; i < images.color.pixels.size(); ++i) {
        const glm::vec4& p = images.relative_position.pixels[i];
        if (p.w == 0.0f) continue;
        const Vec3 position = Vec3(p.x, p.y, p.z) + scene.camera.eye;
        const Vec3 normal = Vec3(glm::vec3(images.normal.pixels[i]));
        const Vec3 n = glm::normalize(normal);
        const Vec3 v = glm::normalize(scene.camera.eye - position);
        if (std::abs(glm::dot(n, l)) < kEdgeMargin || std::abs(glm::dot(n, v)) < kEdgeMargin) continue;
        const double reference = shadeColor(scene, position, normal, scene.camera.eye).x;
        const double gpu = images.color.pixels[i].x;
        ASSERT_TRUE(std::isfinite(gpu)) << "pixel " << i;
        const double error = std::abs(gpu - reference);
        ++row.pixels;
        row.worst_absolute = std::max(row.worst_absolute, error);
        if (reference >= kRelativeFloor) {
            ++row.highlight_pixels;
            row.worst_relative = std::max(row.worst_relative, error / reference);
        }
    }
}

TEST(FloatVsDouble, WorstRelativeErrorPerShininessDecade) {
    const auto context = createTestContext();
    context->makeCurrent();
    Renderer renderer;
    // Light directions that put the highlight at several places (and sub-pixel offsets) on the sphere.
    const Vec3 directions[] = {{-0.3, -0.2, -1.0}, {0.5, -0.4, -1.0}, {-0.7, 0.6, -1.0}, {0.2, 0.9, -1.0},
                               {0.9, 0.1, -1.0},   {-0.05, 0.02, -1.0}, {0.33, -0.71, -1.0}, {-0.61, -0.37, -1.0}};
    std::printf("[float-vs-double] %s\n", context->description().c_str());
    std::printf("| shininess | model | highlight pixels (lobe >= 1e-2) | worst relative error | worst absolute error "
                "(all covered pixels) | s * 2^-21 * ln 2 |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (double shininess : {1.0, 10.0, 100.0, 1000.0, 10000.0})
        for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
            Row row;
            for (const Vec3& direction : directions) accumulate(renderer, lobeScene(model, shininess, direction), row);
            const double predicted = shininess * std::ldexp(1.0, -21) * std::log(2.0);
            std::printf("| %g | %s | %ld | %.2e | %.2e (%ld pixels) | %.1e |\n", shininess, toString(model),
                        row.highlight_pixels, row.worst_relative, row.worst_absolute, row.pixels, predicted);
            RecordProperty("relative_" + std::string(toString(model)) + "_" + std::to_string(static_cast<int>(shininess)),
                           std::to_string(row.worst_relative));
            // Enough highlight pixels for a worst case to mean something, and every pixel within the
            // tolerance the stress suite grants float pow.
            EXPECT_GE(row.highlight_pixels, 20) << "shininess " << shininess;
            EXPECT_LE(row.worst_absolute, kAbsoluteTolerance + kPowErrorPerShininess * shininess)
                << toString(model) << " shininess " << shininess;
        }
}

}  // namespace
}  // namespace shadelab
