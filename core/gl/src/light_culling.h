// light_culling.h — which lights a program needs to draw (CPU light culling).
//
// Lights are left out of the variant key when their largest possible contributions to any colour
// channel, anywhere on the object, add up to less than kCullThreshold (half an 8-bit step): each
// light's bound is below it, and so is their sum, taken smallest first. So the culled image differs
// from the unculled one by less than 1/510 per channel at every pixel, however many lights are culled.
// The bound used for one light:
//
//   max_c ( I_c (k_d,c [diffuse on] + k_s,c E [specular on]) + k_a,c a_c [OpenGL, ambient on] )
//     /  A(d_min)  *  cone
//
// where E is the energy-normalisation factor (1 when off; every lobe approximation is <= 1 on [0,1]),
// a the light's per-light ambient (Light::ambient; only the OpenGL convention adds it, and it needs no
// n.l, so it reaches the unlit side too), d_min the distance from the light to the nearest point of the
// world-space bounding sphere (A grows with d for a, b, c >= 0), and cone, for spot lights, 0 when the
// sphere lies wholly outside the cone and otherwise: cos(smallest angle to the sphere)^exponent for the
// lecture and OpenGL conventions (the lecture's soft edge only lowers it), 1 for LearnOpenGL (its
// ramp has no exponent and reaches 1). n.l <= 1 is the only other factor, and the lobe bound holds
// with or without a gate (LearnOpenGL's gate-free highlights on the unlit side are still <= k_s E), so
// the bound is conservative under every convention. Directional lights have A = 1.
#pragma once

#include "uniform_blocks.h"
#include "shadelab/mesh.h"
#include "shadelab/scene.h"

namespace shadelab::gl {

inline constexpr double kCullThreshold = 1.0 / 510.0;

// False for a light the reference drops whatever the surface: disabled, a zero or non-finite
// direction (directional, spot), a cutoff outside (0, 90], exponent < 0, soft edge outside
// [0, cutoff], non-finite colour, position or attenuation.
bool lightCanContribute(const Light& light);

// The object-space bounding sphere moved by the model matrix T * R * S (radius times max |scale|).
BoundingSphere worldBoundingSphere(const BoundingSphere& object, const Transform& transform);

// The bound above for one light (+infinity when nothing can be bounded, e.g. negative attenuation
// coefficients or a light inside a spot's sphere test).
// `material` is the object's (the one-material form uses firstMaterial(scene), reference.h).
double maxContribution(const Scene& scene, const Material& material, const Light& light,
                       const BoundingSphere& world_sphere);
double maxContribution(const Scene& scene, const Light& light, const BoundingSphere& world_sphere);

struct LightCulling {
    LightSelection selection;
    int culled = 0;            // lights that could contribute but were left out by the bound
    double culled_bound = 0.0; // the sum of their bounds (< kCullThreshold)
};

// Splits the contributing lights by kind (scene order). With `cull`, also leaves out lights, smallest
// bound first, while the sum of the bounds left out stays below kCullThreshold. Throws std::invalid_argument when more than kMaxLights lights are left
// to draw: without `cull`, every contributing light counts; with it, only those that can reach the
// object, so a scene may hold many lights far away (the 64-light target of docs/performance.md). The validity of such a
// scene then depends on the mesh and transform (never on the camera: the bound ignores the viewer).
// Per object: `material` and `world_sphere` are the object's, so a light is kept for the objects it can
// reach and left out for the others.
LightCulling selectLights(const Scene& scene, const Material& material, const BoundingSphere& world_sphere, bool cull);
LightCulling selectLights(const Scene& scene, const BoundingSphere& world_sphere, bool cull);  // firstMaterial

}  // namespace shadelab::gl
