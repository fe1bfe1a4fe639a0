// lighting_models.h — the lighting models ("Phong", "Blinn-Phong", and the microfacet models), one
// entry each, in one table.
//
// Everything that shows, names, steps through or normalises a lighting model asks this table: the
// preset and CLI names (toString/parse in scene.h), the panel, the B shortcut, A | B, the probe and
// the benchmark grid. An entry holds what is said about a model and its lobe: in double for the
// reference (reference_lobe, which shadeReference calls) and in GLSL (glsl_file, which
// shaders/lighting.glsl calls as modelSpecular).
#pragma once

#include "shadelab/scene.h"

#include <span>

namespace shadelab {

// The dot products a lobe is made of at one point, as the reference computes them: raw (unclamped),
// for unit n, l, v; n_dot_h and v_dot_h only where the half vector exists (half_defined: l = -v leaves
// h undefined).
struct LobeGeometry {
    double n_dot_l = 0.0;
    double r_dot_v = 0.0;  // r = 2(l.n)n - l
    double n_dot_h = 0.0;  // h = (l+v)/|l+v|
    bool half_defined = false;
    double n_dot_v = 0.0;
    double v_dot_h = 0.0;
};

// The microfacet terms of a model that has them (Cook-Torrance, GGX), for alpha = r^2 in (0, 1]: its
// distribution D(n.h) (per steradian) and its visibility V = G / (4 (n.l)(n.v)) at a point where
// n.l > 0 and n.v > 0. spec = D V F (n.l), with F Schlick's (schlickFresnel, reference.h).
struct MicrofacetTerms {
    double (*distribution)(double n_dot_h, double alpha);
    double (*visibility)(const LobeGeometry&, double alpha);
    const char* distribution_name;  // "Beckmann", "GGX"
    const char* visibility_name;    // "Cook-Torrance G", "height-correlated Smith"
};

struct LightingModelInfo {
    LightingModel id;
    const char* key;               // preset and command-line spelling: "phong", "blinn-phong"
    const char* name;              // shown in the UI: "Phong", "Blinn-Phong"
    const char* shininess_symbol;  // its parameter's letter: "α" (Phong), "β" (Blinn-Phong), "r" (microfacet)
    const char* shininess_ascii;   // the same spelt out in ASCII: "alpha", "beta", "roughness"
    // The material number that shapes its lobe (&Material::shininess or &Material::roughness) and that
    // number's preset field ("material.shininess"), for the probe, the code export and the panel.
    double Material::*parameter;
    const char* parameter_field;
    const char* base_symbol;       // what is raised to the exponent: "r·v", "n·h" (UTF-8)
    const char* formula;           // the specular term, UTF-8: "k_s (r·v)^α"
    const char* formula_ascii;     // the same in ASCII, for tooltips and code comments: "k_s (r.v)^alpha"
    const char* vectors;           // how its vectors are made, ASCII: "r = 2(l.n)n - l"
    const char* lobe_vector;       // the probe vector its lobe is measured against: "r" or "h"
    const char* glsl_file;         // its lobe in GLSL, shaders/<glsl_file>, defining modelSpecular
    // The number its lobe raises to the shininess, as the probe shows it: r.v or n.h.
    double (*lobe_base)(const LobeGeometry&);
    // The double-precision lobe (the reference's), without k_s (or F) and without the energy factor,
    // at a point the convention's gate let through, for the material's shininess or roughness: the
    // Phong models `approx` of the base at shininess s (specularPower, reference.h); the microfacet
    // models D V (n.l), 0 where n.l <= 0 or n.v <= 0. 0 where the model's lobe is undefined.
    double (*reference_lobe)(const LobeGeometry&, SpecularApprox approx, const Material& material);
    // The microfacet models' D and V, nullptr for the others. A model with them weights its lobe by
    // Schlick's F with F0 = k_s per channel where the others weight it by k_s.
    const MicrofacetTerms* microfacet;
    // The energy-normalisation factor for a shininess s >= 0 (dimensionless, per steradian), or
    // nullptr where the model has none (energyNormalization then returns 1), with its formula text.
    double (*energy_factor)(double shininess);
    const char* energy_formula;        // UTF-8: "(α+2)/2π"
    const char* energy_formula_ascii;  // ASCII: "(alpha+2)/(2 pi)"
};

// Blinn-Phong's exponent and Beckmann's alpha that give about the same highlight (Walter et al.
// 2007): alpha = sqrt(2 / (beta + 2)), beta = 2 / alpha^2 - 2, for beta >= 0 and alpha in (0, 1].
// The roughness r of a material is sqrt(alpha).
double beckmannAlphaForBlinnPhong(double beta);
double blinnPhongExponentForBeckmann(double alpha);

// Every model, in the order of the enum (lightingModels()[i].id == LightingModel(i)).
std::span<const LightingModelInfo> lightingModels();
// The ids of lightingModels(), in the same order (for loops and choice lists over the models).
std::span<const LightingModel> lightingModelIds();
// The entry of `model`; throws std::invalid_argument for a value outside the enum.
const LightingModelInfo& info(LightingModel model);
// The model after `model` in the table, wrapping from the last to the first (the B shortcut).
LightingModel nextModel(LightingModel model);

}  // namespace shadelab
