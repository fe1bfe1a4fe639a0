// edit_checks.h — the explorer's checks on values typed or dragged into the panel (no ImGui).
//
// The panel edits a copy of a value and applies it only when its check returns an empty string;
// otherwise it shows the message under the widget and leaves the Scene as it was, so the Scene never
// holds a value the renderer or the preset loader would refuse. Attenuation is checked by the core's
// own validateAttenuation (preset.h) and mesh detail by detailRange (mesh.h); the other rules are the
// preset loader's (docs/presets.md): every number finite and within +-1e9 (the GPU works in float),
// vectors that must be non-zero at least 1e-9 long, up at least 1e-6 (sine) off the view direction.
#pragma once

#include "shadelab/scene.h"

#include <string>

namespace shadelab::app {

inline constexpr double kMaxEditMagnitude = 1e9;
inline constexpr double kMinEditLength = 1e-9;
inline constexpr double kMinUpSine = 1e-6;

std::string checkColor(const Vec3& color);                       // every component in [0, 1e9]
std::string checkShininess(double shininess);                    // in [0, 1e9]
std::string checkSpotCutoff(double cutoff_deg, double soft_edge_deg);   // (0, 90], >= soft edge
std::string checkSpotExponent(double exponent);                  // in [0, 1e9]
std::string checkSoftEdge(double soft_edge_deg, double cutoff_deg);     // [0, cutoff]
std::string checkPosition(const Vec3& position);                 // components within +-1e9
std::string checkAngles(const Vec3& degrees);                    // components within +-1e9
std::string checkDirection(const Vec3& direction);               // within +-1e9, length >= 1e-9
std::string checkScale(const Vec3& scale);                       // 1e-9 <= |component| <= 1e9
std::string checkFieldOfView(double fov_deg);                    // (0, 180)
std::string checkClipPlanes(double near, double far);            // 0 < near < far <= 1e9
// eye != target, up non-zero and not parallel to the view direction.
std::string checkCameraFrame(const Vec3& eye, const Vec3& target, const Vec3& up);
// detail within detailRange(shape) (mesh.h); anything for an OBJ file, which has no detail level.
std::string checkMeshDetail(MeshShape shape, int detail);

}  // namespace shadelab::app
