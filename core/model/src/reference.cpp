// reference.cpp — the double-precision evaluator of the lecture's lighting formulas.
//
// Written from the lecture's equations (lecture 05, "Phong Model" and "Complete Blinn-Phong Model"),
// not from the shaders, so that a shader bug cannot hide in both. Every guard below exists because
// the plain formula would produce 0/0, x/0 or inf*0 for some input; docs/accuracy.md lists each case
// with what the reference returns and what the shaders must do. The conventions switch
// (docs/conventions.md) changes the gates, the spot cone, the view vector and the per-light ambient
// term; each difference is one branch on scene.options.convention below.
#include "shadelab/reference.h"

#include "shadelab/lighting_models.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shadelab {
namespace {

bool isFinite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// x^e for x >= 0 and e >= 0, with x^0 = 1 for every x (including 0^0, which std::pow also gives, but
// the GLSL spec leaves undefined; stating it here makes the reference's choice explicit).
double powNonNegative(double x, double e) { return e == 0.0 ? 1.0 : std::pow(x, e); }

double radians(double degrees) { return degrees * (std::numbers::pi / 180.0); }

// The surface point with its unit normal and unit view vector (either may be undefined).
struct Surface {
    Vec3 position{0.0};
    Direction n;
    Direction v;
};

bool nonLocalViewer(const Scene& scene) {
    return scene.options.convention == Convention::OpenGL && !scene.options.local_viewer;
}

Surface surfaceAt(const Scene& scene, const Vec3& position, const Vec3& normal, const Vec3& eye) {
    // GL without GL_LIGHT_MODEL_LOCAL_VIEWER uses the eye-space constant (0,0,1): the direction from
    // the target back to the eye in world space, the same at every point.
    const Vec3 toward_viewer = nonLocalViewer(scene) ? scene.camera.eye - scene.camera.target : eye - position;
    return {position, directionOf(normal), directionOf(toward_viewer)};
}

// Whether the convention lets a specular lobe through at this point (before the lobe is evaluated).
bool specularPasses(Convention convention, double n_dot_l, double n_dot_v) {
    switch (convention) {
        case Convention::Lecture: return n_dot_l > 0.0 && n_dot_v > 0.0;
        case Convention::OpenGL: return n_dot_l > 0.0;  // f_i of GL 2.1 (2.14.1); GL has no n.v gate
        case Convention::LearnOpenGL: return true;      // pow(max(x, 0), s) with no gate at all
    }
    return false;
}

// Everything one light does at one surface point. The diffuse and specular terms are zero whenever
// `contributes` ends up false; the OpenGL per-light ambient term survives a missing normal.
LightTerms evaluateLight(const Scene& scene, const Material& material, const Light& light, const Surface& surface) {
    LightTerms t;
    if (!light.enabled) return t;

    if (light.type == LightType::Directional) {
        // `direction` is the way the light travels, so l points against it; no attenuation.
        const Direction travel = directionOf(light.direction);
        if (!travel.defined) return t;
        t.l = -travel.unit;
    } else {
        const Direction to_light = directionOf(light.position - surface.position);
        // d = 0: the light sits on the point and l has no direction. Non-finite: positions overflowed.
        if (!to_light.defined) return t;
        t.l = to_light.unit;
        t.distance = to_light.length;
        const double attenuation = attenuationAt(light.attenuation, t.distance);
        // A(d) <= 0 or non-finite only happens for an invalid scene (or d^2 overflowing, where the
        // light's true contribution is 0 anyway); 1/A(d) overflowing would make the colour infinite.
        if (!(attenuation > 0.0) || !std::isfinite(attenuation) || !std::isfinite(1.0 / attenuation)) {
            if (std::isfinite(attenuation)) t.attenuation = attenuation;
            return t;
        }
        t.attenuation = attenuation;
        if (light.type == LightType::Spot) {
            t.spot = spotFactor(light, -t.l, scene.options.convention);
            if (!(t.spot > 0.0)) return t;  // outside the cone (or an invalid spot light)
        }
    }
    const Terms& terms = scene.options.terms;
    // I_p / A(d_p) * spot_p, the light arriving at the point.
    const double reach = t.spot / t.attenuation;
    if (scene.options.convention == Convention::OpenGL && terms.ambient) {
        // a_cm * a_cli, attenuated and spotted like the other terms of the light (GL 2.1, 2.14.1).
        t.ambient = light.ambient * reach * material.ambient;
        if (!isFinite(t.ambient)) t.ambient = Vec3{0.0};
    }
    // Without a normal there is no n.l: the point is lit by the ambient terms only.
    if (!surface.n.defined) return t;

    const Vec3& n = surface.n.unit;
    t.n_dot_l = glm::dot(n, t.l);
    t.r = 2.0 * t.n_dot_l * n - t.l;  // r = 2(l.n)n - l (lecture: "Compute the Reflection Vector r")

    double specular_factor = 0.0;
    if (surface.v.defined) {
        const Vec3& v = surface.v.unit;
        t.r_dot_v = glm::dot(t.r, v);
        // l = -v leaves h undefined. The lecture's gates reject that case anyway (n.l > 0 and n.v > 0
        // give n.(l+v) > 0, so |l+v| > 0); OpenGL and LearnOpenGL have no n.v gate, so there a lobe
        // made of h is defined by its model (lighting_models.cpp: Blinn-Phong's is 0).
        const Direction half = directionOf(t.l + v);
        if (half.defined) {
            t.h = half.unit;
            t.n_dot_h = glm::dot(n, t.h);
        }
        if (specularPasses(scene.options.convention, t.n_dot_l, glm::dot(n, v))) {
            t.n_dot_v = glm::dot(n, v);
            t.v_dot_h = half.defined ? glm::dot(v, t.h) : 0.0;
            const LobeGeometry geometry{t.n_dot_l, t.r_dot_v, t.n_dot_h, half.defined, t.n_dot_v, t.v_dot_h};
            specular_factor = info(scene.model).reference_lobe(geometry, scene.options.specular_approx, material);
            if (scene.options.energy_normalized)
                specular_factor *= energyNormalization(scene.model, material.shininess);
        }
    }
    t.specular_factor = specular_factor;

    const Vec3 arriving = light.color * reach;
    t.diffuse = terms.diffuse ? arriving * material.diffuse * std::max(t.n_dot_l, 0.0) : Vec3{0.0};
    // The microfacet models weight the lobe by Schlick's F, F0 = k_s; the others by k_s itself.
    t.specular_weight = info(scene.model).microfacet ? schlickFresnel(material.specular, t.v_dot_h) : material.specular;
    t.specular = terms.specular ? arriving * t.specular_weight * specular_factor : Vec3{0.0};
    // Non-finite intensities or materials (an invalid scene) or an overflowing product: drop the light
    // rather than poison the whole colour.
    if (!isFinite(t.diffuse) || !isFinite(t.specular)) {
        t.diffuse = Vec3{0.0};
        t.specular = Vec3{0.0};
        t.ambient = Vec3{0.0};
        return t;
    }
    t.contributes = true;
    return t;
}

Vec3 ambientTerm(const Scene& scene, const Material& material) {
    if (!scene.options.terms.ambient) return Vec3{0.0};
    const Vec3 ambient = scene.ambient_light * material.ambient;  // I_a k_a
    return isFinite(ambient) ? ambient : Vec3{0.0};
}

}  // namespace

Direction directionOf(const Vec3& v) {
    // hypot instead of sqrt(dot(v, v)): the squares underflow for components below ~1e-154 and
    // overflow above ~1e154, while the length itself is representable.
    const double length = std::hypot(v.x, v.y, v.z);
    if (!(length > 0.0) || !std::isfinite(length)) return {};
    return {v / length, length, true};
}

double attenuationAt(const Attenuation& a, double d) { return a.constant + a.linear * d + a.quadratic * d * d; }

double specularPower(SpecularApprox approx, double x, double s) {
    if (!std::isfinite(s) || s < 0.0) return 0.0;  // invalid shininess: no lobe at all
    // Dot products of unit vectors can exceed 1 by an ulp; a negative base means "no highlight".
    x = std::isnan(x) ? 0.0 : std::clamp(x, 0.0, 1.0);
    if (s == 0.0) return 1.0;  // x^0 = 1, pow(0, 0) included, for every approximation
    switch (approx) {
        case SpecularApprox::Pow: return std::pow(x, s);
        // Schlick's rational form; the denominator s(1 - x) + x is > 0 for s > 0 and x in [0, 1].
        case SpecularApprox::Schlick: return x / (s - s * x + x);
        // x^s = exp(s ln x) ~ exp(s (x - 1)) near x = 1, written with exp2 as the shaders do.
        case SpecularApprox::SphericalGaussian: return std::exp2(s * std::numbers::log2e * (x - 1.0));
    }
    return 0.0;
}

Vec3 schlickFresnel(const Vec3& f0, double v_dot_h) {
    const double x = 1.0 - std::clamp(v_dot_h, 0.0, 1.0);
    const double x2 = x * x;
    return f0 + (Vec3{1.0} - f0) * (x2 * x2 * x);
}

double energyNormalization(LightingModel model, double shininess) {
    // An invalid shininess has no lobe (specularPower returns 0); returning 0 here too keeps
    // factor * lobe from becoming inf * 0.
    if (!std::isfinite(shininess) || shininess < 0.0) return 0.0;
    const LightingModelInfo& m = info(model);
    return m.energy_factor ? m.energy_factor(shininess) : 1.0;
}

SpotCone spotConeOf(const Light& light, Convention convention) {
    SpotCone cone;
    cone.convention = convention;
    if (light.type != LightType::Spot) return cone;
    cone.spot = true;
    const Direction axis = directionOf(light.direction);
    // Parameters outside scene.h's ranges (the preset loader refuses them) switch the light off.
    const bool valid_cutoff = light.cutoff_deg > 0.0 && light.cutoff_deg <= 90.0;
    const bool valid_exponent = light.exponent >= 0.0 && std::isfinite(light.exponent);
    const bool valid_soft_edge = light.soft_edge_deg >= 0.0 && light.soft_edge_deg <= light.cutoff_deg;
    cone.lit = axis.defined && valid_cutoff && valid_exponent && valid_soft_edge;
    if (!cone.lit) return cone;
    cone.axis = axis.unit;
    cone.exponent = light.exponent;
    cone.cos_cutoff = std::cos(radians(light.cutoff_deg));
    cone.cos_inner = std::cos(radians(light.cutoff_deg - light.soft_edge_deg));
    cone.soft_edge = light.soft_edge_deg > 0.0;
    return cone;
}

double spotFactor(const SpotCone& cone, const Vec3& to_point_unit) {
    if (!cone.spot) return 1.0;
    const Direction to_point = directionOf(to_point_unit);
    if (!cone.lit || !to_point.defined) return 0.0;

    // Compare cosines, not angles: acos is ill-conditioned near the axis and undefined past |x| > 1.
    const double cos_angle = glm::dot(to_point.unit, cone.axis);
    const double cos_cutoff = cone.cos_cutoff;

    if (cone.convention == Convention::LearnOpenGL) {
        // intensity = clamp((theta - outerCutOff) / epsilon, 0, 1), theta = cos_angle, no exponent.
        const double width = cone.cos_inner - cos_cutoff;
        if (width > kMinSpotConeWidth) return std::clamp((cos_angle - cos_cutoff) / width, 0.0, 1.0);
        // The ramp's limit as the edge narrows: 0 at and outside the outer cone, 1 inside it.
        return cos_angle > cos_cutoff ? 1.0 : 0.0;
    }

    if (!(cos_angle >= cos_cutoff)) return 0.0;  // classic OpenGL: outside the cone
    // GL's spot has no soft edge: (max(-l.s, 0))^exponent inside the cutoff.
    if (cone.convention == Convention::OpenGL) return powNonNegative(std::max(cos_angle, 0.0), cone.exponent);

    double factor = powNonNegative(std::max(cos_angle, 0.0), cone.exponent);
    if (cone.soft_edge) {
        // An edge narrower than double resolution (cos_inner == cos_cutoff) is a hard edge; this also
        // keeps smoothstep away from its undefined edge0 >= edge1 case.
        if (cone.cos_inner > cos_cutoff) {
            const double t = std::clamp((cos_angle - cos_cutoff) / (cone.cos_inner - cos_cutoff), 0.0, 1.0);
            factor *= t * t * (3.0 - 2.0 * t);  // smoothstep(cos_cutoff, cos_inner, cos_angle)
        }
    }
    return factor;
}

double spotFactor(const Light& light, const Vec3& to_point_unit, Convention convention) {
    return spotFactor(spotConeOf(light, convention), to_point_unit);
}

Vec3 viewVector(const Scene& scene, const Vec3& position, const Vec3& eye) {
    return surfaceAt(scene, position, Vec3{0.0}, eye).v.unit;
}

ShadeResult shadeReference(const Scene& scene, const Vec3& position, const Vec3& normal, const Vec3& eye) {
    return shadeReference(scene, firstMaterial(scene), position, normal, eye);
}

Vec3 shadeColor(const Scene& scene, const Vec3& position, const Vec3& normal, const Vec3& eye) {
    return shadeColor(scene, firstMaterial(scene), position, normal, eye);
}

const Material& firstMaterial(const Scene& scene) {
    static const Material kDefault{};
    return scene.objects.empty() ? kDefault : scene.objects.front().material;
}

ShadeResult shadeReference(const Scene& scene, const Material& material, const Vec3& position, const Vec3& normal,
                           const Vec3& eye) {
    const Surface surface = surfaceAt(scene, position, normal, eye);
    ShadeResult result;
    result.n = surface.n.unit;
    result.v = surface.v.unit;
    result.global_ambient = ambientTerm(scene, material);
    result.ambient = result.global_ambient;
    result.lights.reserve(scene.lights.size());
    for (const Light& light : scene.lights) {
        result.lights.push_back(evaluateLight(scene, material, light, surface));
        result.ambient += result.lights.back().ambient;
        result.diffuse += result.lights.back().diffuse;
        result.specular += result.lights.back().specular;
    }
    result.color = result.ambient + result.diffuse + result.specular;
    return result;
}

Vec3 shadeColor(const Scene& scene, const Material& material, const Vec3& position, const Vec3& normal,
                const Vec3& eye) {
    // The same operations in the same order as shadeReference, so the two agree bit for bit.
    const Surface surface = surfaceAt(scene, position, normal, eye);
    Vec3 ambient = ambientTerm(scene, material);
    Vec3 diffuse{0.0};
    Vec3 specular{0.0};
    for (const Light& light : scene.lights) {
        const LightTerms terms = evaluateLight(scene, material, light, surface);
        ambient += terms.ambient;
        diffuse += terms.diffuse;
        specular += terms.specular;
    }
    return ambient + diffuse + specular;
}

}  // namespace shadelab
