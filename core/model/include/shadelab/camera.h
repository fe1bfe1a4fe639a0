// camera.h — camera and transform maths, in double (no GL).
//
// Conventions: right-handed world, OpenGL clip space (z in [-1,1]), column vectors, matrices as
// glm::dmat4. Angles in degrees in the Scene, radians inside.
// Errors: a degenerate camera (eye == target, up parallel to the view direction or zero, fov outside
// (0, 180), aspect <= 0, near <= 0, far <= near, non-finite values) or a bad orbit argument throws
// std::invalid_argument whose message names the argument and its value; nothing is clamped silently.
#pragma once

#include "shadelab/scene.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace shadelab {

glm::dmat4 modelMatrix(const Transform& t);             // T * Rz * Ry * Rx * S
// transpose(inverse(mat3(model))) exactly when mat3(model) is well conditioned. When it is singular
// or nearly so (|det| <= 1e-12 * |c0||c1||c2|, the product of its column lengths), the cofactor
// matrix det * transpose(inverse) instead: finite, the same normal directions up to det's sign and
// scale (shaders renormalise). A non-finite model gives a non-finite result.
glm::dmat3 normalMatrix(const glm::dmat4& model);
glm::dmat4 viewMatrix(const Camera& c);                 // lookAt(eye, target, up)
// The framing rule: the vertical field of view (degrees) a view of `aspect` = width / height shows
// camera `c` with. Without c.aspect, or for a view at least as wide as c.aspect: c.fov_deg itself. For
// a view narrower than c.aspect: widened so that the horizontal extent stays that of a view of
// c.aspect with c.fov_deg, tan(fov / 2) = tan(c.fov_deg / 2) * c.aspect / aspect (below 180 degrees).
// So a scene composed for 16:9 shows all of its width in a square or upright view, with more above
// and below. Throws for fov_deg outside (0, 180) or an aspect (either) that is not finite and > 0.
double viewFovDeg(const Camera& c, double aspect);
// perspective(viewFovDeg(c, aspect), aspect, near, far)
glm::dmat4 projectionMatrix(const Camera& c, double aspect);

// Orbit controls for the explorer. Angles in radians; distances in scene units.
// The eye sits at target + distance * (cos(pitch) sin(yaw) e_x + sin(pitch) up + cos(pitch) cos(yaw) e_z),
// where (e_x, up, e_z) is a right-handed frame built from `up` alone (for up = +y: e_x = +x, e_z = +z,
// so yaw = pitch = 0 looks down -z from +z).
struct Orbit {
    double yaw = 0.0;     // around the up axis
    double pitch = 0.0;   // elevation, kept inside [-kOrbitMaxPitch, kOrbitMaxPitch]
    double distance = 4.0;
    Vec3 target{0.0};
    Vec3 up{0.0, 1.0, 0.0};  // unit axis the yaw turns around (orbitFromCamera takes the camera's up)
};
// Pitch stays 0.01 rad (~0.57 deg) short of the poles, where lookAt's up vector would be parallel to the
// view direction.
inline constexpr double kOrbitMaxPitch = 1.5707963267948966 - 0.01;
// Exact inverse of cameraFromOrbit for any valid camera whose pitch lies within kOrbitMaxPitch; a
// camera nearer the poles gets pitch = +-kOrbitMaxPitch (the orbit's own invariant, stated here).
Orbit orbitFromCamera(const Camera& c);
Camera cameraFromOrbit(const Orbit& o, const Camera& base);  // keeps fov, near, far, up of base
                                                             // (the frame comes from o.up)
// Drag by (dx, dy) pixels (window coordinates, y down): yaw -= dx * radians_per_pixel (the scene turns
// with the cursor), pitch += dy * radians_per_pixel, clamped to +-kOrbitMaxPitch; yaw wraps to [-pi, pi].
Orbit orbitDrag(Orbit o, double dx, double dy, double radians_per_pixel = 0.01);
// Pan moves the target in the view plane by 2 * distance * tan(fov/2) / viewport_height_px scene units
// per pixel, so a point at the target's depth stays under the cursor: dx > 0 moves the target to the
// camera's left, dy > 0 (cursor down) moves it towards the camera's up. The distance is unchanged.
Orbit orbitPan(Orbit o, double dx, double dy, double viewport_height_px, double fov_deg);
// Zoom by wheel steps: distance *= 0.9^steps, kept within [min_distance, max_distance].
Orbit orbitZoom(Orbit o, double steps, double min_distance = 0.05, double max_distance = 1e4);

}  // namespace shadelab
