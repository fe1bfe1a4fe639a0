// framing.cpp — frameSphere (framing.h).
#include "shadelab/framing.h"

#include "shadelab/camera.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace shadelab {

Camera frameSphere(const Camera& camera, const BoundingSphere& sphere, double aspect, double fill) {
    if (!(fill > 0.0 && fill < 1.0)) throw std::invalid_argument("frameSphere: fill must be in (0, 1), got " + std::to_string(fill));
    if (!(aspect > 0.0) || !std::isfinite(aspect))
        throw std::invalid_argument("frameSphere: aspect must be > 0, got " + std::to_string(aspect));
    const Vec3 view = camera.target - camera.eye;
    const double view_length = glm::length(view);
    if (!(view_length > 0.0) || !std::isfinite(view_length))
        throw std::invalid_argument("frameSphere: the camera's eye and target must differ");
    if (!(camera.fov_deg > 0.0 && camera.fov_deg < 180.0))
        throw std::invalid_argument("frameSphere: fov_deg must be in (0, 180), got " + std::to_string(camera.fov_deg));
    const Vec3 direction = view / view_length;

    Camera framed = camera;
    framed.target = sphere.center;
    double distance = view_length;
    if (sphere.radius > 0.0) {
        const double tan_half_vertical = std::tan(viewFovDeg(camera, aspect) * std::numbers::pi / 360.0);
        // The horizontal half-angle's tangent is the vertical one's times the aspect ratio.
        const double t = tan_half_vertical * std::min(1.0, aspect);
        // A sphere of radius r at distance d has an outline of angular radius asin(r/d), whose tangent
        // r / sqrt(d^2 - r^2) must be fill * t.
        const double k = fill * t;
        distance = sphere.radius * std::sqrt(1.0 + 1.0 / (k * k));
        framed.near = std::min(camera.near, 0.5 * (distance - sphere.radius));
        framed.far = std::max(camera.far, 2.0 * (distance + sphere.radius));
    }
    framed.eye = sphere.center - direction * distance;
    return framed;
}

}  // namespace shadelab
