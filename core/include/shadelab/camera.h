// camera.h — camera and transform maths, in double (no GL).
//
// Conventions: right-handed world, OpenGL clip space (z in [-1,1]), column vectors, matrices as
// glm::dmat4. Angles in degrees in the Scene, radians inside.
#pragma once

#include "shadelab/scene.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace shadelab {

glm::dmat4 modelMatrix(const Transform& t);             // T * Rz * Ry * Rx * S
glm::dmat3 normalMatrix(const glm::dmat4& model);       // transpose(inverse(mat3(model))), cofactor form
                                                        // so a singular model gives a finite matrix
glm::dmat4 viewMatrix(const Camera& c);                 // lookAt(eye, target, up)
glm::dmat4 projectionMatrix(const Camera& c, double aspect);  // perspective(fov_deg, aspect, near, far)

// Orbit controls for the explorer. Angles in radians; distances in scene units.
struct Orbit {
    double yaw = 0.0;     // around the up axis
    double pitch = 0.0;   // elevation, kept inside (-pi/2, pi/2)
    double distance = 4.0;
    Vec3 target{0.0};
};
Orbit orbitFromCamera(const Camera& c);
Camera cameraFromOrbit(const Orbit& o, const Camera& base);  // keeps fov, near, far, up of base
// Drag by (dx, dy) pixels: orbit rotates by `radians_per_pixel`; pitch is clamped short of the poles.
Orbit orbitDrag(Orbit o, double dx, double dy, double radians_per_pixel = 0.01);
// Pan moves the target in the view plane by a fraction of the distance per pixel.
Orbit orbitPan(Orbit o, double dx, double dy, double viewport_height_px, double fov_deg);
// Zoom by wheel steps: distance *= 0.9^steps, kept within [min_distance, max_distance].
Orbit orbitZoom(Orbit o, double steps, double min_distance = 0.05, double max_distance = 1e4);

}  // namespace shadelab
