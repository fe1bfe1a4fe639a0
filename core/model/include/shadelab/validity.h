// validity.h — the one rule for each Scene field that has a range.
//
// Contract: every function returns an empty string when the value is valid, and otherwise the reason
// in words, without the field's name ("must be ≥ 0, got -1"), which each caller puts in its own
// context: the preset loader after the field path ("objects[0].material.shininess: must be ≥ 0, got
// -1"), the panel under the widget, and the renderer and the lobe plots throw std::invalid_argument
// with it. They therefore agree on every range and say it in the same words (the shininess keys step
// only within the slider's range, slider_mappings.h, which lies inside the rule). Numbers are quoted as formatRoundTrip
// writes them (number_format.h), so a message shows exactly the value refused. Attenuation has its
// own validateAttenuation (preset.h) and mesh detail detailRange (mesh.h).
// Every number must be finite and within ±1e9 (the GPU works in float); vectors that must be
// non-zero are at least 1e-9 long, and up is at least 1e-6 (sine) off the view direction.
#pragma once

#include "shadelab/scene.h"

#include <string>

namespace shadelab {

inline constexpr double kMaxSceneMagnitude = 1e9;
inline constexpr double kMinVectorLength = 1e-9;
inline constexpr double kMinUpSine = 1e-6;

std::string checkNumber(double value);                           // finite, within ±1e9
std::string checkColor(const Vec3& color);                       // every component in [0, 1e9]
std::string checkShininess(double shininess);                    // in [0, 1e9]
// The microfacet roughness r: [0.01, 1]. Below 0.01 the distributions' peak (~1/(pi r^8)) leaves
// float's range of useful precision; above 1 alpha = r^2 would exceed 1, outside the models' fits.
inline constexpr double kMinRoughness = 0.01;
inline constexpr double kMaxRoughness = 1.0;
std::string checkRoughness(double roughness);                    // in [0.01, 1]
std::string checkSpotCutoff(double cutoff_deg, double soft_edge_deg);   // (0, 90], >= soft edge
std::string checkSpotExponent(double exponent);                  // in [0, 1e9]
std::string checkSoftEdge(double soft_edge_deg, double cutoff_deg);     // [0, cutoff]
std::string checkPosition(const Vec3& position);                 // components within ±1e9
std::string checkAngles(const Vec3& degrees);                    // components within ±1e9
std::string checkDirection(const Vec3& direction);               // within ±1e9, length >= 1e-9
std::string checkScale(const Vec3& scale);                       // 1e-9 <= |component| <= 1e9
std::string checkFieldOfView(double fov_deg);                    // (0, 180)
std::string checkAspect(double aspect);                          // width / height: finite, in (0, 1e9]
// 0 < near < far <= 1e9. On a problem, `field` (when given) is set to "near" or "far".
std::string checkClipPlanes(double near, double far, const char** field = nullptr);
// eye != target, up non-zero and not parallel to the view direction. On a problem, `field` (when
// given) is set to the member it is reported at: "eye", "target" or "up".
std::string checkCameraFrame(const Vec3& eye, const Vec3& target, const Vec3& up, const char** field = nullptr);
// detail within detailRange(shape) (mesh.h); anything for an OBJ file, which has no detail level.
std::string checkMeshDetail(MeshShape shape, int detail);

}  // namespace shadelab
