// light_culling.cpp — the conservative per-light bound of light_culling.h.
#include "light_culling.h"

#include "shadelab/mesh_fit.h"

#include "shadelab/camera.h"
#include "shadelab/gl_interface.h"
#include "shadelab/reference.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace shadelab::gl {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
double maxComponent(const Vec3& v) { return std::max({v.x, v.y, v.z}); }
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The largest spot factor of a spot light over a sphere under `convention`, 0 when the sphere is outside
// the cone, 1 when the light is inside the sphere (every direction is possible): cos(angle)^exponent
// for the classic cones, 1 for LearnOpenGL's ramp (which has no exponent and reaches 1 inside).
double spotConeBound(const Light& light, const BoundingSphere& sphere, Convention convention) {
    const Vec3 to_centre = sphere.center - light.position;
    const double distance = glm::length(to_centre);
    if (!(distance > sphere.radius)) return 1.0;
    const Vec3 axis = glm::normalize(light.direction);
    const double cos_to_centre = std::clamp(glm::dot(to_centre / distance, axis), -1.0, 1.0);
    const double angle_to_centre = std::acos(cos_to_centre);
    const double angular_radius = std::asin(std::min(sphere.radius / distance, 1.0));
    // 1e-9 rad of slack so a sphere that just touches the cone is never rounded out of it.
    const double nearest_angle = std::max(0.0, angle_to_centre - angular_radius - 1e-9);
    const double cutoff = light.cutoff_deg * (std::numbers::pi / 180.0);
    if (nearest_angle > cutoff) return 0.0;
    if (light.exponent == 0.0 || convention == Convention::LearnOpenGL) return 1.0;
    return std::pow(std::max(std::cos(nearest_angle), 0.0), light.exponent);
}

}  // namespace

bool lightCanContribute(const Light& light) {
    if (!light.enabled || !finite(light.color)) return false;
    const bool needs_direction = light.type != LightType::Point;
    if (needs_direction && (!finite(light.direction) || glm::length(light.direction) == 0.0)) return false;
    if (light.type == LightType::Directional) return true;
    const Attenuation& a = light.attenuation;
    if (!finite(light.position) || !std::isfinite(a.constant) || !std::isfinite(a.linear) ||
        !std::isfinite(a.quadratic))
        return false;
    if (light.type == LightType::Spot) {
        const bool valid_cutoff = light.cutoff_deg > 0.0 && light.cutoff_deg <= 90.0;
        const bool valid_exponent = light.exponent >= 0.0 && std::isfinite(light.exponent);
        const bool valid_soft_edge = light.soft_edge_deg >= 0.0 && light.soft_edge_deg <= light.cutoff_deg;
        if (!valid_cutoff || !valid_exponent || !valid_soft_edge) return false;
    }
    return true;
}

BoundingSphere worldBoundingSphere(const BoundingSphere& object, const Transform& transform) {
    return transformedSphere(object, transform);
}

double maxContribution(const Scene& scene, const Light& light, const BoundingSphere& sphere) {
    return maxContribution(scene, firstMaterial(scene), light, sphere);
}

double maxContribution(const Scene& scene, const Material& m, const Light& light, const BoundingSphere& sphere) {
    const Terms& terms = scene.options.terms;
    const double energy = scene.options.energy_normalized ? energyNormalization(scene.model, m.shininess) : 1.0;
    Vec3 response{0.0};
    if (terms.diffuse) response += glm::max(m.diffuse, Vec3{0.0});
    if (terms.specular) response += glm::max(m.specular, Vec3{0.0}) * energy;
    Vec3 per_channel = glm::max(light.color, Vec3{0.0}) * response;
    // The OpenGL per-light ambient term: attenuated and spotted like the rest, but independent of n.l,
    // so a light with ambient and no colour still lights the object (and its unlit side).
    if (scene.options.convention == Convention::OpenGL && terms.ambient)
        per_channel += glm::max(light.ambient, Vec3{0.0}) * glm::max(m.ambient, Vec3{0.0});
    const double reach = maxComponent(per_channel);
    if (light.type == LightType::Directional) return reach;

    const Attenuation& a = light.attenuation;
    if (a.constant < 0.0 || a.linear < 0.0 || a.quadratic < 0.0) return kInfinity;
    const double nearest = std::max(0.0, glm::length(light.position - sphere.center) - sphere.radius);
    const double attenuation = attenuationAt(a, nearest);
    if (!(attenuation > 0.0)) return kInfinity;
    const double cone = light.type == LightType::Spot ? spotConeBound(light, sphere, scene.options.convention) : 1.0;
    return reach / attenuation * cone;
}

LightCulling selectLights(const Scene& scene, const BoundingSphere& world_sphere, bool cull) {
    return selectLights(scene, firstMaterial(scene), world_sphere, cull);
}

LightCulling selectLights(const Scene& scene, const Material& material, const BoundingSphere& world_sphere, bool cull) {
    LightCulling result;
    int contributing = 0;
    for (const Light& light : scene.lights) contributing += lightCanContribute(light) ? 1 : 0;
    if (!cull && contributing > gl_interface::kMaxLights)
        throw std::invalid_argument("scene.lights: " + std::to_string(contributing) +
                                    " enabled lights, the renderer draws at most " +
                                    std::to_string(gl_interface::kMaxLights) +
                                    " (with light culling on, lights that cannot reach the object do not count)");
    // Lights are left out smallest bound first while the bounds of all the lights left out add up to
    // less than kCullThreshold: however many lights a scene holds far away, the image moves by less
    // than half an 8-bit step (a per-light test alone would let 60 lights of 1/600 each add up to 0.1).
    std::vector<bool> left_out(scene.lights.size(), false);
    if (cull) {
        std::vector<std::pair<double, std::size_t>> bounds;
        for (std::size_t i = 0; i < scene.lights.size(); ++i)
            if (lightCanContribute(scene.lights[i]))
                bounds.emplace_back(maxContribution(scene, material, scene.lights[i], world_sphere), i);
        std::sort(bounds.begin(), bounds.end());  // by bound, then by index: deterministic
        double budget_used = 0.0;
        for (const auto& [bound, index] : bounds) {
            if (!(budget_used + bound < kCullThreshold)) break;
            budget_used += bound;
            left_out[index] = true;
            ++result.culled;
        }
        result.culled_bound = budget_used;
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (!lightCanContribute(light) || left_out[i]) continue;
        switch (light.type) {
            case LightType::Directional: result.selection.directional.push_back(i); break;
            case LightType::Point: result.selection.point.push_back(i); break;
            case LightType::Spot: result.selection.spot.push_back(i); break;
        }
    }
    // Culling is conservative, so the lights left are those that may change a pixel: more than the
    // program's arrays hold cannot be drawn correctly, and dropping any would be a silent error.
    if (result.selection.total() > gl_interface::kMaxLights)
        throw std::invalid_argument("scene.lights: " + std::to_string(result.selection.total()) +
                                    " enabled lights can reach the object, the renderer draws at most " +
                                    std::to_string(gl_interface::kMaxLights));
    return result;
}

}  // namespace shadelab::gl
