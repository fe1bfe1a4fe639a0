// uniform_blocks.cpp — fills the std140 mirrors from a Scene, in double until the last step.
#include "uniform_blocks.h"

#include "shadelab/camera.h"
#include "shadelab/reference.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>
#include <numbers>

namespace shadelab::gl {
namespace {

glm::vec4 point4(const Vec3& v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), 1.0f}; }
glm::vec4 vector4(const Vec3& v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), 0.0f}; }

// Unit vector in double, 0 for a zero or non-finite one (the reference then drops the light: a zero
// direction in the GPU gives n.l = 0 and no contribution either).
Vec3 unitOrZero(const Vec3& v) {
    const double length = std::hypot(v.x, v.y, v.z);
    if (!(length > 0.0) || !std::isfinite(length)) return Vec3{0.0};
    return v / length;
}

glm::vec4 attenuation4(const Attenuation& a) {
    return {static_cast<float>(a.constant), static_cast<float>(a.linear), static_cast<float>(a.quadratic), 0.0f};
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// k_a * a_cli, the OpenGL convention's per-light ambient term before attenuation and spot (0 where
// the convention or the ambient toggle leaves it out, and where the product is not finite, which the
// reference drops too).
glm::vec4 lightAmbient4(const Scene& scene, const Material& material, const Light& light) {
    if (scene.options.convention != Convention::OpenGL || !scene.options.terms.ambient) return glm::vec4(0.0f);
    const Vec3 term = light.ambient * material.ambient;
    return finite(term) ? vector4(term) : glm::vec4(0.0f);
}

}  // namespace

FrameBlock packFrame(const Scene& scene, double aspect, const LightSelection& lights) {
    return packFrame(scene, scene.objects.empty() ? Transform{} : scene.objects.front().transform, 0, aspect, lights);
}

FrameBlock packFrame(const Scene& scene, const Transform& transform, int object_index, double aspect,
                     const LightSelection& lights) {
    const glm::dmat4 model = modelMatrix(transform);
    const glm::dmat4 view = viewMatrix(scene.camera);
    const glm::dmat4 projection = projectionMatrix(scene.camera, aspect);
    const glm::dmat4 from_eye = glm::translate(glm::dmat4(1.0), scene.camera.eye);
    const glm::dmat4 to_eye = glm::translate(glm::dmat4(1.0), -scene.camera.eye);
    const glm::dmat3 normal = normalMatrix(model);

    FrameBlock block{};
    block.clip_from_relative = glm::mat4(projection * view * from_eye);
    block.relative_from_object = glm::mat4(to_eye * model);
    for (int c = 0; c < 3; ++c) block.normal_from_object[c] = vector4(normal[c]);
    block.light_counts = {static_cast<int>(lights.directional.size()), static_cast<int>(lights.point.size()),
                          static_cast<int>(lights.spot.size()), 0};
    const Terms& terms = scene.options.terms;
    block.modes = {static_cast<int>(scene.model), static_cast<int>(scene.options.specular_approx),
                   scene.options.energy_normalized ? 1 : 0,
                   (terms.ambient ? kTermAmbientBit : 0) | (terms.diffuse ? kTermDiffuseBit : 0) |
                       (terms.specular ? kTermSpecularBit : 0)};
    // GL's eye-space (0, 0, 1) in world space, as the reference's surfaceAt computes it: normalised in
    // double, so every pixel gets the same correctly rounded unit vector.
    const bool non_local_viewer = scene.options.convention == Convention::OpenGL && !scene.options.local_viewer;
    const Vec3 toward_viewer = unitOrZero(scene.camera.eye - scene.camera.target);
    block.view_direction = {static_cast<float>(toward_viewer.x), static_cast<float>(toward_viewer.y),
                            static_cast<float>(toward_viewer.z), non_local_viewer ? 1.0f : 0.0f};
    block.convention = {static_cast<int>(scene.options.convention), non_local_viewer ? 1 : 0, object_index, 0};
    return block;
}

MaterialBlock packMaterial(const Scene& scene) { return packMaterial(scene, firstMaterial(scene)); }

MaterialBlock packMaterial(const Scene& scene, const Material& m) {
    MaterialBlock block{};
    block.ambient_term = vector4(scene.options.terms.ambient ? scene.ambient_light * m.ambient : Vec3{0.0});
    block.diffuse = vector4(m.diffuse);
    block.specular = vector4(m.specular);
    // alpha = r^2 in double, then rounded once (the microfacet models' parameter).
    block.lobe = {static_cast<float>(m.shininess), static_cast<float>(energyNormalization(scene.model, m.shininess)),
                  static_cast<float>(m.roughness * m.roughness), 0.0f};
    auto uv = [](const std::optional<TextureMap>& map) {
        if (!map) return glm::vec4(1.0f, 1.0f, 0.0f, 0.0f);
        return glm::vec4(glm::vec2(map->uv_scale), glm::vec2(map->uv_offset));
    };
    block.uv_diffuse = uv(m.diffuse_map);
    block.uv_specular = uv(m.specular_map);
    return block;
}

LightsBlock packLights(const Scene& scene, const LightSelection& lights) {
    return packLights(scene, firstMaterial(scene), lights);
}

LightsBlock packLights(const Scene& scene, const Material& material, const LightSelection& lights) {
    LightsBlock block{};
    const Vec3& eye = scene.camera.eye;
    for (std::size_t i = 0; i < lights.directional.size() && i < block.directional.size(); ++i) {
        const Light& light = scene.lights[lights.directional[i]];
        block.directional[i].to_light = vector4(-unitOrZero(light.direction));
        block.directional[i].color = vector4(light.color);
        block.directional[i].ambient = lightAmbient4(scene, material, light);
    }
    for (std::size_t i = 0; i < lights.point.size() && i < block.point.size(); ++i) {
        const Light& light = scene.lights[lights.point[i]];
        block.point[i].position = point4(light.position - eye);
        block.point[i].color = vector4(light.color);
        block.point[i].attenuation = attenuation4(light.attenuation);
        block.point[i].ambient = lightAmbient4(scene, material, light);
    }
    for (std::size_t i = 0; i < lights.spot.size() && i < block.spot.size(); ++i) {
        const Light& light = scene.lights[lights.spot[i]];
        SpotLightStd140& out = block.spot[i];
        out.position = point4(light.position - eye);
        out.color = vector4(light.color);
        out.attenuation = attenuation4(light.attenuation);
        out.axis = vector4(unitOrZero(light.direction));
        constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
        const float cos_cutoff = static_cast<float>(std::cos(light.cutoff_deg * kRadiansPerDegree));
        const float cos_inner =
            static_cast<float>(std::cos((light.cutoff_deg - light.soft_edge_deg) * kRadiansPerDegree));
        // smoothstep(e0, e1, x) is undefined for e0 >= e1: an edge thinner than float resolution is
        // drawn hard (the reference does the same at double resolution).
        const bool soft = light.soft_edge_deg > 0.0 && cos_inner > cos_cutoff;
        out.cone = {cos_cutoff, static_cast<float>(light.exponent), cos_inner, soft ? 1.0f : 0.0f};
        // LearnOpenGL's linear ramp: its width is taken in double, where the reference decides between
        // the ramp and the hard edge, so the GPU makes the same decision.
        const double width = std::cos((light.cutoff_deg - light.soft_edge_deg) * kRadiansPerDegree) -
                             std::cos(light.cutoff_deg * kRadiansPerDegree);
        const bool ramp = width > kMinSpotConeWidth;
        out.ramp = {cos_cutoff, ramp ? static_cast<float>(width) : 0.0f, ramp ? 1.0f : 0.0f, 0.0f};
        out.ambient = lightAmbient4(scene, material, light);
    }
    return block;
}

bool modelMirrors(const Transform& transform) {
    return glm::determinant(glm::dmat3(modelMatrix(transform))) < 0.0;
}

}  // namespace shadelab::gl
