// reference.h — the double-precision CPU evaluator of the lecture's lighting formulas.
//
// This is what "accurate" is measured against. It is written from the formulas, independently of the
// shaders. Under the default convention (Convention::Lecture):
//
//   colour = I_a k_a + sum_p (I_p / A(d_p)) * spot_p * (k_d max(n.l, 0) + k_s spec_p)
//   Phong:       spec = (max(r.v, 0))^alpha,  r = 2(l.n)n - l
//   Blinn-Phong: spec = (max(n.h, 0))^beta,   h = (l+v)/|l+v|
//   Cook-Torrance, GGX (microfacet, lighting_models.h): spec = D V (n.l) with alpha = roughness^2, and
//   k_s replaced by Schlick's F with F0 = k_s; 0 where n.l <= 0 or n.v <= 0 under every convention.
//   spec = 0 wherever n.l <= 0 (no highlights on the unlit side) or n.v <= 0 (surface seen edge-on or
//   from behind its normal); both models use both gates, which also rules out l = -v.
//   Energy-normalised (option): spec *= (alpha+2)/(2pi) for Phong, (beta+8)/(8pi) for Blinn-Phong.
//   Term toggles (options.terms) zero the colour of a switched-off term, in the totals and in every
//   LightTerms; the intermediate values (dots, spot, specular_factor) are still filled in.
//   The specular base x (r.v or n.h) is taken as max(x, 0) and clamped to at most 1 before x^s.
//
// scene.options.convention changes exactly these parts (docs/conventions.md has the full definitions):
//   * OpenGL (GL 2.1 section 2.14.1): each light adds a per-light ambient term k_a * ambient_p, divided
//     by A(d_p) and multiplied by spot_p like the others (and zeroed by the ambient term toggle);
//     spec is gated by n.l > 0 only (f_i; no n.v gate); spot_p = (max(-l.s, 0))^exponent inside the
//     cutoff, 0 outside, soft_edge_deg ignored; with options.local_viewer false, v is the constant
//     unit vector normalize(camera.eye - camera.target) instead of normalize(eye - point), for h and
//     r.v alike (the `eye` argument is then unused).
//   * LearnOpenGL: spec = pow(max(x, 0), s) with no gate at all (highlights on the unlit side are
//     kept); spot_p = clamp((cos - cos_outer) / (cos_inner - cos_outer), 0, 1), outer = cutoff_deg,
//     inner = cutoff_deg - soft_edge_deg, no exponent; when cos_inner - cos_outer <= kMinSpotConeWidth
//     (soft_edge_deg = 0 included) the cone has a hard edge: 1 where cos > cos_outer, else 0.
//   Light::ambient is ignored outside OpenGL, options.local_viewer outside OpenGL.
//
// All vectors are in one common space (the renderer uses world space). Every degenerate input has a
// defined, finite result; docs/accuracy.md lists each one. In short:
//   * zero-length (or non-finite) normal        -> the point gets ambient only (no direction defined);
//                                                   under OpenGL the per-light ambient terms included
//   * light at the surface point (d = 0)         -> l undefined: that light contributes nothing
//   * l = -v (half vector undefined)             -> Lecture: cannot pass the n.l > 0 and n.v > 0 gates.
//                                                   OpenGL, LearnOpenGL (no n.v gate): Blinn-Phong spec
//                                                   is defined as 0 there; Phong's r.v stays defined
//   * eye at the surface point (v undefined)     -> spec = 0, diffuse kept (also the OpenGL non-local
//                                                   viewer with camera.eye == camera.target)
//   * pow(0, 0) with shininess 0                 -> defined as 1 for x >= 0 (x^0 = 1), still subject to
//                                                   the convention's gates
//   * A(d) <= 0 or non-finite (invalid scene),   -> that light contributes nothing
//     or 1/A(d) overflowing
//   * huge distances (1e6) and shininess (1e4)   -> evaluated in double, finite
//   * invalid light parameters (zero direction, cutoff outside (0, 90], exponent < 0, soft edge outside
//     [0, cutoff], non-finite values) or a contribution that would not be finite -> that light
//     contributes nothing (under every convention); shininess < 0 or non-finite -> no specular lobe
#pragma once

#include "shadelab/scene.h"

#include <glm/geometric.hpp>  // dot, length, normalize: callers compare against these vectors

#include <vector>

namespace shadelab {

// Per-light intermediate values at one surface point (used by the tests and the explorer's probe).
struct LightTerms {
    bool contributes = false;   // false when culled by a degenerate case, disabled, or outside the cone
    Vec3 l{0.0};                // unit vector from the point to the light (0 when undefined)
    Vec3 r{0.0};                // reflection of l about n (Phong)
    Vec3 h{0.0};                // half vector (Blinn-Phong)
    double n_dot_l = 0.0;       // raw n.l (not clamped)
    double r_dot_v = 0.0;       // raw r.v
    double n_dot_h = 0.0;       // raw n.h
    double n_dot_v = 0.0;       // raw n.v, where the lobe was evaluated (the convention's gate passed)
    double v_dot_h = 0.0;       // raw v.h, there and where h is defined
    double distance = 0.0;      // d_p (0 for directional lights)
    double attenuation = 1.0;   // A(d_p) (1 for directional lights)
    double spot = 1.0;          // spot factor in [0,1] (1 for non-spot lights)
    double specular_factor = 0.0;  // spec_p after the n.l gate and normalisation
    Vec3 ambient{0.0};          // OpenGL only: ambient_p/A * spot * k_a (0 under the other
                                // conventions). Needs no normal, so it is kept where the normal is
                                // undefined (contributes is false there)
    Vec3 diffuse{0.0};          // I_p/A * spot * k_d max(n.l,0)
    Vec3 specular_weight{0.0};  // what weights spec_p: k_s, or for a microfacet model Schlick's F
    Vec3 specular{0.0};         // I_p/A * spot * specular_weight * spec_p
};

struct ShadeResult {
    Vec3 ambient{0.0};   // every ambient term: I_a k_a plus, under OpenGL, the sum of the per-light
                         // ambient terms (zero when the ambient term is off)
    Vec3 global_ambient{0.0};  // I_a k_a alone (equal to `ambient` outside the OpenGL convention)
    Vec3 diffuse{0.0};   // sum of the per-light diffuse terms
    Vec3 specular{0.0};  // sum of the per-light specular terms
    Vec3 color{0.0};     // ambient + diffuse + specular, unclamped
    Vec3 n{0.0};         // the unit normal actually used
    Vec3 v{0.0};         // the unit view vector used: toward the eye, or the OpenGL non-local constant
    std::vector<LightTerms> lights;  // one entry per scene light, same order as scene.lights
};

// Lights the surface point `position` of an object with `material`, with (not necessarily unit)
// normal `normal`, seen from `eye`. Uses scene.ambient_light, scene.lights, scene.model and
// scene.options; ignores the objects, the shading model, and the camera too except for the OpenGL
// convention's non-local viewer (v = normalize(camera.eye - camera.target)). Disabled lights
// contribute nothing. Any object is evaluated by passing its material (scene.objects[i].material);
// position and normal are world space, i.e. after the object's transform.
ShadeResult shadeReference(const Scene& scene, const Material& material, const Vec3& position, const Vec3& normal,
                           const Vec3& eye);
// The same for the first object's material (firstMaterial): the form for one-object scenes.
ShadeResult shadeReference(const Scene& scene, const Vec3& position, const Vec3& normal, const Vec3& eye);

// Only the colour (no per-light breakdown, no allocation) — for the stress suite and benchmarks.
Vec3 shadeColor(const Scene& scene, const Material& material, const Vec3& position, const Vec3& normal,
                const Vec3& eye);
Vec3 shadeColor(const Scene& scene, const Vec3& position, const Vec3& normal, const Vec3& eye);

// scene.objects.front().material, or a default Material for a scene without objects.
const Material& firstMaterial(const Scene& scene);

// x^s as the chosen approximation evaluates it, for x in [0,1], s >= 0 (x < 0 is treated as 0).
double specularPower(SpecularApprox approx, double x, double s);

// Schlick's Fresnel factor F = F0 + (1 - F0)(1 - v.h)^5, per channel, v.h clamped to [0, 1]; the
// microfacet models' F with F0 = k_s. Between F0 and 1 for F0 in [0, 1].
Vec3 schlickFresnel(const Vec3& f0, double v_dot_h);

// The energy-normalisation factor for the model and shininess: the model's energy_factor
// (lighting_models.h), 1 for a model without one, 0 for a shininess that is negative or not finite.
double energyNormalization(LightingModel model, double shininess);

// A(d) = a + b d + c d^2.
double attenuationAt(const Attenuation& a, double d);

// A unit direction together with the length it came from, as the reference makes every unit vector:
// the length is std::hypot (the squares of components below ~1e-154 or above ~1e154 would under- or
// overflow while the length is representable); `defined` is false for a zero or non-finite vector,
// where no direction exists (unit and length are then 0).
struct Direction {
    Vec3 unit{0.0};
    double length = 0.0;
    bool defined = false;
};
Direction directionOf(const Vec3& v);

// Below this width in cosine (cos_inner - cos_outer) the LearnOpenGL cone is a hard edge: the ramp's
// division would be ill-conditioned in float (float resolves cosines near 1 to about 6e-8), and the
// shaders make the same choice from the same double-precision decision made at upload.
inline constexpr double kMinSpotConeWidth = 1e-6;

// Spot factor for a unit vector `to_point` from the light to the point, as `convention` defines it
// (see above). Lecture: classic exponent, hard cutoff, optional soft edge. Returns 0 outside the cone
// and for an invalid spot light; 1 for non-spot lights.
double spotFactor(const Light& light, const Vec3& to_point_unit, Convention convention = Convention::Lecture);

// The same spot factor with the light's part computed once (its unit axis, the cosines of the cutoff
// and of the inner edge, the validity checks): for evaluating one light at many points, e.g. every
// pixel of a false-colour view. spotFactor(spotConeOf(light, c), t) == spotFactor(light, t, c),
// bit for bit: it is how the three-argument form is computed.
struct SpotCone {
    bool spot = false;   // false: not a spot light (factor 1)
    bool lit = false;    // a spot light with a defined axis and parameters in scene.h's ranges
    Convention convention = Convention::Lecture;
    Vec3 axis{0.0};      // unit direction the light travels
    double exponent = 0.0;
    double cos_cutoff = 1.0;
    double cos_inner = 1.0;  // cos(cutoff_deg - soft_edge_deg)
    bool soft_edge = false;  // soft_edge_deg > 0
};
SpotCone spotConeOf(const Light& light, Convention convention = Convention::Lecture);
double spotFactor(const SpotCone& cone, const Vec3& to_point_unit);

// The unit view vector at `position` under scene.options (see shadeReference); {0,0,0} where it is
// undefined (eye at the point, or eye == target for the OpenGL non-local viewer).
Vec3 viewVector(const Scene& scene, const Vec3& position, const Vec3& eye);

}  // namespace shadelab
