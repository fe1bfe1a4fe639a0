// probe.h — the vector probe: every number of the lighting formula at one surface point.
//
// Contract:
//  * probeAt lights one world-space point with the CPU reference (shadeReference in reference.h, the
//    eye at scene.camera.eye) and keeps every intermediate value per light: n·l, r·v, n·h, d, A(d),
//    the spot factor, the specular factor, the RGB of each term and their sum, plus the unit vectors
//    n, v, l, r and h for drawing. It adds nothing of its own to the lighting: each number is the one
//    shadeReference computed, so the probe cannot disagree with the reference.
//  * The GPU colour of the probed pixel is carried beside the reference, with the per-channel
//    difference |gpu - reference|. For Phong shading that difference is the pipeline's error (about
//    1e-5 on llvmpipe); for Gouraud and flat shading it also holds the interpolation the lecture
//    explains (the GPU lit the vertices or the polygon, the reference lights the pixel's own point).
//  * formatProbe renders a report as the plain text a panel prints: one line per formula with the
//    numbers put in ("A(d) = 1 + 0.09·3.000 + 0.032·9.000 = 1.558"). UTF-8; the characters used
//    (· ² α β Σ − ≤ ∘) are in the explorer's font ranges.
//  * Texture maps: given the point's mesh uv and the material's loaded maps (ProbeUv), the probe
//    samples each map with the reference's own sampler (sampleMap, as materialAt does), keeps the uv,
//    each map's st and its linear texel, lights the point with the textured material (k_a' = D∘k_a,
//    k_d' = D∘k_d, k_s' = S∘k_s, docs/textures.md) and also lights it once without the maps, so the
//    report can say how much of each term the texel makes. Without a ProbeUv a material's maps are
//    not sampled and `note` says so.
//  * Degenerate points (zero normal, eye on the point, a light on the point) are reported, never
//    thrown: `note` says what happened, and the numbers are shadeReference's defined results.
#pragma once

#include "shadelab/scene.h"
#include "shadelab/texture_reference.h"

#include <glm/vec2.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

// One light at the probed point.
struct ProbeLight {
    std::size_t index = 0;     // position in scene.lights
    LightType type = LightType::Point;
    bool enabled = true;
    bool contributes = false;  // shadeReference's LightTerms::contributes
    // Unit vectors from the point (0 where undefined): to the light, its mirror image about n, and
    // the half vector between l and v.
    Vec3 l{0.0};
    Vec3 r{0.0};
    Vec3 h{0.0};
    double n_dot_l = 0.0;  // raw (not clamped)
    double r_dot_v = 0.0;
    double n_dot_h = 0.0;
    double distance = 0.0;     // d (0 for directional lights)
    Attenuation coefficients;  // a, b, c of A(d) (the light's own; 1, 0, 0 for directional lights)
    double attenuation = 1.0;  // A(d) (1 for directional lights)
    double spot = 1.0;         // spot factor (1 for non-spot lights)
    double spot_cos_angle = 1.0;   // spot: cos of the angle between the axis and the light-to-point ray
    double spot_cos_cutoff = 0.0;  // spot: cos(cutoff_deg)
    double cutoff_deg = 0.0;       // spot: the light's cone parameters (0 for other lights)
    double spot_exponent = 0.0;
    double soft_edge_deg = 0.0;
    // The specular base (r·v for Phong, n·h for Blinn-Phong) and the lobe after the n·l > 0 and
    // n·v > 0 gates and the optional energy normalisation (LightTerms::specular_factor).
    double specular_base = 0.0;
    double specular_factor = 0.0;
    // A microfacet model's terms (lighting_models.h), where its gates let the lobe through: D, V
    // (per steradian) and Schlick's F, which weights spec in place of k_s (LightTerms::specular_weight).
    double microfacet_d = 0.0;
    double microfacet_v = 0.0;
    Vec3 fresnel{0.0};
    Vec3 intensity{0.0};  // I_p (the light's colour)
    Vec3 arriving{0.0};   // I_p / A(d) · spot, the light reaching the point (0 when it does not contribute)
    Vec3 diffuse{0.0};    // I_p/A · spot · k_d · max(n·l, 0)
    Vec3 specular{0.0};   // I_p/A · spot · k_s · spec
    // Classic OpenGL convention only: the light's own ambient term k_a · a_i / A(d) · spot (0 under the
    // other conventions; LightTerms::ambient). Part of ProbeReport::ambient, not of `sum`.
    Vec3 ambient{0.0};
    Vec3 light_ambient{0.0};  // a_i, the light's ambient intensity (Light::ambient)
    Vec3 sum{0.0};        // diffuse + specular
    std::string note;     // why the light adds nothing or only part ("disabled", "outside the cone",
                          // "faces away: n·l ≤ 0", ...); empty when it adds both terms
};

// The texture coordinate at the probed point, for a material with maps.
struct ProbeUv {
    glm::dvec2 uv{0.0};                  // the mesh uv, before a map's uv_scale and uv_offset (DebugImages::uv)
    const MaterialMaps* maps = nullptr;  // the material's maps (loadMaterialMaps); read during probeAt only
    UvDerivatives derivatives;           // of the mesh uv per screen pixel, for trilinear maps
};

// One map sampled at the probed point.
struct ProbeMapSample {
    TextureMap map;        // the material's map (file as written, uv transform, wrap, filter)
    glm::dvec2 st{0.0};    // uv ⊙ uv_scale + uv_offset, the coordinate sampled
    Vec3 texel{0.0};       // the filtered texel, linear RGB (a diffuse map decoded from sRGB on load)
};

struct ProbeReport {
    std::size_t object = 0;   // index of the probed object in scene.objects
    std::string object_name;  // its name (may be empty)
    Vec3 position{0.0};  // the probed world-space point
    Vec3 eye{0.0};       // scene.camera.eye
    Vec3 n{0.0};         // unit normal used (0 when the given normal had no direction)
    Vec3 v{0.0};         // unit vector to the eye (0 when the eye sits on the point)
    double n_dot_v = 0.0;
    LightingModel model = LightingModel::BlinnPhong;
    ShadingModel shading = ShadingModel::Phong;
    SpecularApprox specular_approx = SpecularApprox::Pow;
    bool energy_normalized = false;
    double energy_factor = 1.0;  // (α+2)/2π or (β+8)/8π when energy_normalized, else 1
    Material material;       // the material the point is lit with (the maps applied at the uv)
    Material base_material;  // the material as the scene holds it (k_a, k_d, k_s before the maps)
    // Texture maps: the uv and each sampled map (both unset without a ProbeUv or without maps).
    std::optional<glm::dvec2> uv;
    std::optional<ProbeMapSample> diffuse_map;   // D scales k_a and k_d
    std::optional<ProbeMapSample> specular_map;  // S scales k_s
    // The terms lit with base_material, when a map was applied: what the texels changed.
    Vec3 untextured_ambient{0.0};
    Vec3 untextured_diffuse{0.0};
    Vec3 untextured_specular{0.0};
    Vec3 ambient_light{0.0};  // I_a
    Terms terms;              // which terms are switched on
    Convention convention = Convention::Lecture;
    bool local_viewer = true;  // OpenGL only: false when v is the constant viewer direction
    Vec3 global_ambient{0.0};  // I_a k_a (0 when the ambient term is off)
    // Every ambient term: I_a k_a, plus under the OpenGL convention each light's k_a a_i / A · spot.
    Vec3 ambient{0.0};
    Vec3 diffuse{0.0};        // Σ per-light diffuse
    Vec3 specular{0.0};       // Σ per-light specular
    Vec3 reference{0.0};      // ambient + diffuse + specular: the reference colour, unclamped
    std::vector<ProbeLight> lights;  // one per scene light, in scene order
    Vec3 gpu{0.0};            // the GPU colour passed in
    Vec3 difference{0.0};     // |gpu - reference| per channel
    double max_difference = 0.0;  // the largest channel of `difference`
    std::string note;         // the point's own degenerate cases ("no normal: ambient only", ...)
};

// Probes `world_position` with `world_normal` (need not be unit length), seen from scene.camera.eye.
// `gpu_color` is the GPU's colour of the pixel (e.g. DebugImages::color at the clicked pixel).
// `object` is the index of the object the point lies on (its material is evaluated); an index out of
// range throws std::out_of_range.
ProbeReport probeAt(const Scene& scene, const Vec3& world_position, const Vec3& world_normal, const Vec3& gpu_color,
                    std::size_t object = 0);
// The same with the point's uv and the material's maps: the maps are sampled and applied (see above).
// `uv.maps` must have been loaded for this object's material; a map it lacks is left out, as
// materialAt does.
ProbeReport probeAt(const Scene& scene, const Vec3& world_position, const Vec3& world_normal, const Vec3& gpu_color,
                    std::size_t object, const ProbeUv& uv);

// The report as formula text, one formula per line, for a panel or a terminal.
std::string formatProbe(const ProbeReport& report);

// Formats one number as formatProbe does: 3 decimals, or 3 significant digits in e-notation for
// magnitudes below 0.001 (so a faint 2.4e-05 highlight does not print as 0.000). Non-finite: "nan"/"inf".
std::string formatProbeNumber(double value);

}  // namespace shadelab
