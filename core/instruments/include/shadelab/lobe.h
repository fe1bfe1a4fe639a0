// lobe.h — the numbers behind the explorer's plots: specular lobes, the reflectance in the plane of
// incidence, the Phong α ↔ Blinn-Phong β conversion and the attenuation range table.
//
// Contract:
//  * Angles in arguments and samples are in DEGREES (as in the Scene); the formulas use radians.
//  * Lobes are evaluated with the reference's own functions (specularPower, energyNormalization in
//    reference.h), so a plot shows exactly what the reference and the shaders compute, approximation
//    (options.specular_approx) and energy normalisation included.
//  * Bad arguments (a sample count outside [2, kMaxPlotSamples], a negative or non-finite shininess,
//    an angle outside its range) throw std::invalid_argument naming the argument and its value.
#pragma once

#include "shadelab/scene.h"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace shadelab {

inline constexpr int kMaxPlotSamples = 100000;

// ---- specular lobes ------------------------------------------------------------------------------
//
// Both lobes are plotted against ONE angle, θ_r: the angle between v and the mirror direction r.
// Phong's lobe is (cos θ_r)^α. Blinn-Phong's lobe is (n·h)^β = (cos θ_h)^β, where θ_h is the angle
// between n and h; when v moves away from r inside the plane of incidence (the plane of n and l),
// θ_h = θ_r / 2, so the Blinn-Phong lobe is (cos(θ_r/2))^β. That halving is why β ≈ 4α: near 0,
// cos^α θ ≈ 1 − αθ²/2 and cos^β(θ/2) ≈ 1 − βθ²/8. Out of the plane the relation does not hold
// (the Blinn lobe stretches at grazing angles): the plot is of the plane of incidence only.
// The n·l and n·v gates of the reference are not applied here: these are the lobes' shapes.

struct LobeSample {
    double angle_deg = 0.0;  // θ_r, the angle between v and r
    double phong = 0.0;      // (cos θ_r)^α, with the scene's approximation and normalisation
    double blinn = 0.0;      // (cos(θ_r/2))^β, likewise
};

// Phong's lobe at θ_r (0 where cos θ_r ≤ 0, i.e. θ_r ≥ 90°).
double phongLobe(double angle_deg, double alpha, const Options& options = {});
// Blinn-Phong's lobe at θ_r, in the plane of incidence (θ_h = θ_r/2).
double blinnLobe(double angle_deg, double beta, const Options& options = {});

// Beckmann's distribution (Cook-Torrance's D, lighting_models.h) at the alpha that matches Blinn-Phong's
// beta (beckmannAlphaForBlinnPhong), at θ_r in the plane of incidence (θ_h = θ_r/2), divided by its
// peak D(n·h = 1): the microfacet lobe drawn beside (n·h)^β. 0 from θ_r = 180° on.
double beckmannLobe(double angle_deg, double beta);

// `count` samples of both lobes at θ_r = 0 … max_angle_deg (both ends included, evenly spaced).
// max_angle_deg in (0, 180].
std::vector<LobeSample> sampleLobes(double alpha, double beta, int count, double max_angle_deg = 90.0,
                                    const Options& options = {});

// ---- reflectance in the plane of incidence (BRDF Explorer's polar plot) --------------------------
//
// One white directional light of intensity 1 arrives at incidence angle θ_i (from the normal); the
// outgoing direction sweeps the plane of incidence from −90° (back towards the light's side) to +90°,
// with +θ_i the mirror direction. Each sample is the reference's reflected colour for that view:
// k_d max(n·l, 0) + k_s spec, with the scene's material, lighting model, approximation, normalisation
// and diffuse/specular toggles (the ambient term is left out: it is not reflected light). As a polar
// plot, radius = intensity along the outgoing direction; the diffuse part is a half circle of radius
// k_d cos θ_i, and the specular lobe points along the mirror direction.
struct PolarSample {
    double outgoing_deg = 0.0;  // signed angle of v from n; +incident_deg is the mirror direction
    Vec3 diffuse{0.0};
    Vec3 specular{0.0};
    Vec3 total{0.0};            // diffuse + specular
};

// incident_deg in [0, 90]; count samples from −90° to +90°, both ends included. The two ends are
// grazing views (n·v = 0), where the reference's n·v > 0 gate leaves no highlight.
std::vector<PolarSample> samplePlaneOfIncidence(const Scene& scene, double incident_deg, int count);

// ---- Phong α ↔ Blinn-Phong β -----------------------------------------------------------------------

inline constexpr double kBlinnPerPhongExponent = 4.0;  // β ≈ 4α (see the lobe note above)

double blinnExponentFromPhong(double alpha);  // 4α
double phongExponentFromBlinn(double beta);   // β/4

// Mean squared difference between the Phong lobe (cos θ)^α and the Blinn-Phong lobe (cos(θ/2))^β
// over θ in [0°, 90°] (exact pow, no normalisation), on a fine uniform grid. The measure that
// fitBlinnExponent minimises; the plot shows it for 4α and for the fit.
double lobeMismatch(double alpha, double beta);
// The β that minimises lobeMismatch for the given α > 0 (golden-section search over [α, 8α], to
// 1e-6 relative). It tends to 4α as α grows (about 4.3α at α = 4, 4.0α at α = 64).
double fitBlinnExponent(double alpha);

// ---- the attenuation range table -------------------------------------------------------------------
//
// The constant/linear/quadratic triples used by LearnOpenGL and Ogre3D for a light that should reach
// about `range` units (wiki.ogre3d.org "Point Light Attenuation"; learnopengl.com "Light casters").
// At d = range each leaves 1/A(d) between roughly 1% and 1.5% of the light.
struct AttenuationRange {
    double range = 0.0;
    Attenuation attenuation;
};

// The 12 rows, range 7 to 3250, in increasing range.
std::span<const AttenuationRange> attenuationRangeTable();

// The row whose coefficients equal `a` exactly, if any (the plot highlights the light's current row).
std::optional<std::size_t> findAttenuationRange(const Attenuation& a);

// The distance d >= 0 at which 1/A(d) falls to `fraction` of the light, i.e. A(d) = 1/fraction:
// the light's practical reach. fraction in (0, 1]. Returns 0 when A(0) >= 1/fraction already, and
// +infinity when A never reaches 1/fraction (b = c = 0). Throws std::invalid_argument for a fraction
// outside (0, 1] or an attenuation that validateAttenuation (preset.h) refuses.
double distanceForFraction(const Attenuation& a, double fraction);

}  // namespace shadelab
