// reference.h — the double-precision CPU evaluator of the lecture's lighting formulas.
//
// This is what "accurate" is measured against. It is written from the formulas, independently of the
// shaders:
//
//   colour = I_a k_a + sum_p (I_p / A(d_p)) * spot_p * (k_d max(n.l, 0) + k_s spec_p)
//   Phong:       spec = (max(r.v, 0))^alpha,  r = 2(l.n)n - l
//   Blinn-Phong: spec = (max(n.h, 0))^beta,   h = (l+v)/|l+v|
//   spec = 0 wherever n.l <= 0 (no highlights on the unlit side) or n.v <= 0 (surface seen edge-on or
//   from behind its normal); both models use both gates, which also rules out l = -v.
//   Energy-normalised (option): spec *= (alpha+2)/(2pi) for Phong, (beta+8)/(8pi) for Blinn-Phong.
//   Term toggles (options.terms) zero the colour of a switched-off term, in the totals and in every
//   LightTerms; the intermediate values (dots, spot, specular_factor) are still filled in.
//   The specular base x (r.v or n.h) is taken as max(x, 0) and clamped to at most 1 before x^s.
//
// All vectors are in one common space (the renderer uses world space). Every degenerate input has a
// defined, finite result; docs/accuracy.md lists each one. In short:
//   * zero-length (or non-finite) normal        -> the point gets ambient only (no direction defined)
//   * light at the surface point (d = 0)         -> l undefined: that light contributes nothing
//   * l = -v (half vector undefined)             -> cannot pass the n.l > 0 and n.v > 0 gates; spec = 0
//   * eye at the surface point (v undefined)     -> spec = 0, diffuse kept
//   * pow(0, 0) with shininess 0                 -> defined as 1 for x >= 0 (x^0 = 1), still gated by
//                                                   n.l > 0 and n.v > 0
//   * A(d) <= 0 or non-finite (invalid scene),   -> that light contributes nothing
//     or 1/A(d) overflowing
//   * huge distances (1e6) and shininess (1e4)   -> evaluated in double, finite
//   * invalid light parameters (zero direction, cutoff outside (0, 90], exponent < 0, soft edge outside
//     [0, cutoff], non-finite values) or a contribution that would not be finite -> that light
//     contributes nothing; shininess < 0 or non-finite -> no specular lobe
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
    double distance = 0.0;      // d_p (0 for directional lights)
    double attenuation = 1.0;   // A(d_p) (1 for directional lights)
    double spot = 1.0;          // spot factor in [0,1] (1 for non-spot lights)
    double specular_factor = 0.0;  // spec_p after the n.l gate and normalisation
    Vec3 diffuse{0.0};          // I_p/A * spot * k_d max(n.l,0)
    Vec3 specular{0.0};         // I_p/A * spot * k_s spec_p
};

struct ShadeResult {
    Vec3 ambient{0.0};   // I_a k_a (zero when the ambient term is off)
    Vec3 diffuse{0.0};   // sum of the per-light diffuse terms
    Vec3 specular{0.0};  // sum of the per-light specular terms
    Vec3 color{0.0};     // ambient + diffuse + specular, unclamped
    Vec3 n{0.0};         // the unit normal actually used
    Vec3 v{0.0};         // unit vector from the point to the eye
    std::vector<LightTerms> lights;  // one entry per scene light, same order as scene.lights
};

// Lights the surface point `position` with (not necessarily unit) normal `normal`, seen from `eye`.
// Uses scene.material, scene.ambient_light, scene.lights, scene.model and scene.options; ignores the
// mesh, transform, camera and shading model. Disabled lights contribute nothing.
ShadeResult shadeReference(const Scene& scene, const Vec3& position, const Vec3& normal, const Vec3& eye);

// Only the colour (no per-light breakdown, no allocation) — for the stress suite and benchmarks.
Vec3 shadeColor(const Scene& scene, const Vec3& position, const Vec3& normal, const Vec3& eye);

// x^s as the chosen approximation evaluates it, for x in [0,1], s >= 0 (x < 0 is treated as 0).
double specularPower(SpecularApprox approx, double x, double s);

// The energy-normalisation factor for the model and shininess.
double energyNormalization(LightingModel model, double shininess);

// A(d) = a + b d + c d^2.
double attenuationAt(const Attenuation& a, double d);

// Spot factor for a unit vector `to_point` from the light to the point (classic exponent, hard cutoff,
// optional soft edge). Returns 0 outside the cone; 1 for non-spot lights.
double spotFactor(const Light& light, const Vec3& to_point_unit);

}  // namespace shadelab
