// test_lights.h — lights for test scenes in one call each; every field not named keeps Light's default
// (scene.h: white, no attenuation).
#pragma once

#include "shadelab/scene.h"

namespace shadelab::testing {

// `direction`: the way the light travels.
inline Light directionalLight(const Vec3& direction, const Vec3& color = Vec3{1.0}) {
    Light l;
    l.type = LightType::Directional;
    l.direction = direction;
    l.color = color;
    return l;
}

inline Light pointLight(const Vec3& position, const Attenuation& attenuation = {}, const Vec3& color = Vec3{1.0}) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.attenuation = attenuation;
    l.color = color;
    return l;
}

// Angles in degrees.
inline Light spotLight(const Vec3& position, const Vec3& direction, double cutoff_deg, double exponent,
                       double soft_edge_deg) {
    Light l;
    l.type = LightType::Spot;
    l.position = position;
    l.direction = direction;
    l.cutoff_deg = cutoff_deg;
    l.exponent = exponent;
    l.soft_edge_deg = soft_edge_deg;
    return l;
}

}  // namespace shadelab::testing
