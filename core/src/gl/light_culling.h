// light_culling.h — which lights a program needs to draw (issue 4's CPU light culling).
//
// A light is left out of the variant key when its largest possible contribution to any colour
// channel, anywhere on the object, stays below kCullThreshold (half an 8-bit step). The bound used:
//
//   max_c I_c (k_d,c [diffuse on] + k_s,c E [specular on])  /  A(d_min)  *  cone
//
// where E is the energy-normalisation factor (1 when off; every lobe approximation is <= 1 on [0,1]),
// d_min the distance from the light to the nearest point of the world-space bounding sphere (A grows
// with d for a, b, c >= 0), and cone, for spot lights, is 0 when the sphere lies wholly outside the
// cone and cos(smallest angle to the sphere)^exponent otherwise (the soft edge only lowers it).
// n.l <= 1 is the only other factor, so the bound is conservative. Directional lights have A = 1.
#pragma once

#include "gl/uniform_blocks.h"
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
double maxContribution(const Scene& scene, const Light& light, const BoundingSphere& world_sphere);

struct LightCulling {
    LightSelection selection;
    int culled = 0;  // lights that could contribute but were left out by the bound
};

// Splits the contributing lights by kind (scene order). With `cull`, also leaves out the lights whose
// bound is below kCullThreshold. Throws std::invalid_argument when more than kMaxLights lights can
// contribute (before culling, so validity never depends on the camera or the mesh).
LightCulling selectLights(const Scene& scene, const BoundingSphere& world_sphere, bool cull);

}  // namespace shadelab::gl
