// camera.cpp — model, normal, view and projection matrices, and the explorer's orbit controls.
#include "shadelab/camera.h"

#include "shadelab/validity.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace shadelab {
namespace {

bool isFinite(double x) { return std::isfinite(x); }
bool isFinite(const Vec3& v) { return isFinite(v.x) && isFinite(v.y) && isFinite(v.z); }

std::string str(double x) {
    std::ostringstream out;
    out.precision(17);
    out << x;
    return out.str();
}
std::string str(const Vec3& v) { return "[" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + "]"; }

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

void requireFinite(const char* what, const Vec3& v) {
    if (!isFinite(v)) fail(std::string(what) + ": must be finite, got " + str(v));
}
void requireFinite(const char* what, double x) {
    if (!isFinite(x)) fail(std::string(what) + ": must be finite, got " + str(x));
}

double length(const Vec3& v) { return std::hypot(v.x, v.y, v.z); }

Vec3 unitUp(const char* what, const Vec3& up) {
    requireFinite(what, up);
    const double len = length(up);
    if (!(len > 0.0)) fail(std::string(what) + ": must not be the zero vector, got " + str(up));
    return up / len;
}

void requireFov(const char* what, double fov_deg) {
    if (!(fov_deg > 0.0 && fov_deg < 180.0)) fail(std::string(what) + ": must be in (0, 180) degrees, got " + str(fov_deg));
}

// The right-handed frame (e_x, up, e_z) the orbit angles are measured in. It depends on `up` only,
// so orbitFromCamera and cameraFromOrbit agree exactly. The reference axis is +z (giving e_x = +x,
// e_z = +z for up = +y), or -y when up is close to the z axis (z-up worlds: e_x = +x, e_z = -y).
struct OrbitFrame {
    Vec3 ex, up, ez;
};
OrbitFrame orbitFrame(const Vec3& unit_up) {
    const Vec3 reference = std::abs(unit_up.z) < 0.9 ? Vec3{0.0, 0.0, 1.0} : Vec3{0.0, -1.0, 0.0};
    const Vec3 ez = glm::normalize(reference - glm::dot(reference, unit_up) * unit_up);
    return {glm::cross(unit_up, ez), unit_up, ez};
}

// Unit vector from the target to the eye.
Vec3 orbitOffsetDirection(const Orbit& o, const OrbitFrame& f) {
    const double cp = std::cos(o.pitch);
    return cp * std::sin(o.yaw) * f.ex + std::sin(o.pitch) * f.up + cp * std::cos(o.yaw) * f.ez;
}

void validateOrbit(const Orbit& o) {
    requireFinite("orbit.yaw", o.yaw);
    requireFinite("orbit.pitch", o.pitch);
    requireFinite("orbit.target", o.target);
    if (!(o.distance > 0.0) || !isFinite(o.distance))
        fail("orbit.distance: must be finite and > 0, got " + str(o.distance));
    unitUp("orbit.up", o.up);
}

}  // namespace

glm::dmat4 modelMatrix(const Transform& t) {
    requireFinite("transform.translate", t.translate);
    requireFinite("transform.rotate_deg", t.rotate_deg);
    requireFinite("transform.scale", t.scale);
    const glm::dmat4 identity(1.0);
    const glm::dmat4 translate = glm::translate(identity, t.translate);
    const glm::dmat4 rotate_z = glm::rotate(identity, glm::radians(t.rotate_deg.z), Vec3{0.0, 0.0, 1.0});
    const glm::dmat4 rotate_y = glm::rotate(identity, glm::radians(t.rotate_deg.y), Vec3{0.0, 1.0, 0.0});
    const glm::dmat4 rotate_x = glm::rotate(identity, glm::radians(t.rotate_deg.x), Vec3{1.0, 0.0, 0.0});
    const glm::dmat4 scale = glm::scale(identity, t.scale);
    return translate * rotate_z * rotate_y * rotate_x * scale;
}

glm::dmat3 normalMatrix(const glm::dmat4& model) {
    const glm::dmat3 m(model);
    const double det = glm::determinant(m);
    // Hadamard: |det| <= |c0||c1||c2|, so the ratio measures how close m is to singular regardless
    // of its overall scale (a uniform scale of 1e-5 is still perfectly invertible).
    const double column_volume = length(m[0]) * length(m[1]) * length(m[2]);
    if (column_volume > 0.0 && std::abs(det) > 1e-12 * column_volume) return glm::transpose(glm::inverse(m));
    // Cofactor matrix = det * transpose(inverse(m)), written without the division: column i is the
    // cross product of the other two columns. Finite for any finite m; a flattened axis maps every
    // normal onto the flattening direction, which is the right answer for a flat object.
    return glm::dmat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

glm::dmat4 viewMatrix(const Camera& c) {
    requireFinite("camera.eye", c.eye);
    requireFinite("camera.target", c.target);
    const Vec3 up = unitUp("camera.up", c.up);
    const Vec3 forward = c.target - c.eye;
    const double distance = length(forward);
    if (!(distance > 0.0)) fail("camera.eye: must differ from camera.target, both are " + str(c.eye));
    // lookAt normalises cross(forward, up); when they are parallel that is 0/0.
    if (length(glm::cross(forward / distance, up)) < 1e-12)
        fail("camera.up: must not be parallel to the view direction, got up " + str(c.up) + " for eye " +
             str(c.eye) + " and target " + str(c.target));
    return glm::lookAt(c.eye, c.target, c.up);
}

double viewFovDeg(const Camera& c, double aspect) {
    requireFov("camera.fov_deg", c.fov_deg);
    if (!(aspect > 0.0) || !isFinite(aspect)) fail("aspect: must be finite and > 0, got " + str(aspect));
    if (!c.aspect) return c.fov_deg;
    if (const std::string problem = checkAspect(*c.aspect); !problem.empty()) fail("camera.aspect: " + problem);
    if (aspect >= *c.aspect) return c.fov_deg;
    // The narrower view keeps the composed horizontal half-angle: tan(h) = tan(v / 2) * composed aspect.
    constexpr double kPi = 3.14159265358979323846;
    const double half = c.fov_deg * kPi / 360.0;
    return 2.0 * std::atan(std::tan(half) * *c.aspect / aspect) * 180.0 / kPi;
}

glm::dmat4 projectionMatrix(const Camera& c, double aspect) {
    const double fov_deg = viewFovDeg(c, aspect);
    if (!(c.near > 0.0) || !isFinite(c.near)) fail("camera.near: must be finite and > 0, got " + str(c.near));
    if (!(c.far > c.near) || !isFinite(c.far))
        fail("camera.far: must be finite and > camera.near (" + str(c.near) + "), got " + str(c.far));
    return glm::perspective(glm::radians(fov_deg), aspect, c.near, c.far);
}

Orbit orbitFromCamera(const Camera& c) {
    requireFinite("camera.eye", c.eye);
    requireFinite("camera.target", c.target);
    const OrbitFrame frame = orbitFrame(unitUp("camera.up", c.up));
    const Vec3 offset = c.eye - c.target;
    const double distance = length(offset);
    if (!(distance > 0.0)) fail("camera.eye: must differ from camera.target, both are " + str(c.eye));

    const double x = glm::dot(offset, frame.ex);
    const double y = glm::dot(offset, frame.up);
    const double z = glm::dot(offset, frame.ez);
    Orbit o;
    o.target = c.target;
    o.up = frame.up;
    o.distance = distance;
    o.yaw = std::atan2(x, z);  // atan2(0, 0) = 0: a camera on the up axis gets yaw 0
    o.pitch = std::clamp(std::atan2(y, std::hypot(x, z)), -kOrbitMaxPitch, kOrbitMaxPitch);
    return o;
}

Camera cameraFromOrbit(const Orbit& o, const Camera& base) {
    validateOrbit(o);
    const OrbitFrame frame = orbitFrame(unitUp("orbit.up", o.up));
    Camera c = base;
    c.target = o.target;
    c.eye = o.target + o.distance * orbitOffsetDirection(o, frame);
    return c;
}

Orbit orbitDrag(Orbit o, double dx, double dy, double radians_per_pixel) {
    requireFinite("orbitDrag dx", dx);
    requireFinite("orbitDrag dy", dy);
    requireFinite("orbitDrag radians_per_pixel", radians_per_pixel);
    validateOrbit(o);
    // remainder keeps yaw in [-pi, pi] so long drags do not lose precision in sin/cos.
    o.yaw = std::remainder(o.yaw - dx * radians_per_pixel, 2.0 * std::numbers::pi);
    o.pitch = std::clamp(o.pitch + dy * radians_per_pixel, -kOrbitMaxPitch, kOrbitMaxPitch);
    return o;
}

Orbit orbitPan(Orbit o, double dx, double dy, double viewport_height_px, double fov_deg) {
    requireFinite("orbitPan dx", dx);
    requireFinite("orbitPan dy", dy);
    if (!(viewport_height_px > 0.0) || !isFinite(viewport_height_px))
        fail("orbitPan viewport_height_px: must be finite and > 0, got " + str(viewport_height_px));
    requireFov("orbitPan fov_deg", fov_deg);
    validateOrbit(o);
    const OrbitFrame frame = orbitFrame(unitUp("orbit.up", o.up));
    const Vec3 forward = -orbitOffsetDirection(o, frame);
    // |pitch| <= kOrbitMaxPitch keeps forward away from up, so this cross product is never 0.
    const Vec3 right = glm::normalize(glm::cross(forward, frame.up));
    const Vec3 camera_up = glm::cross(right, forward);
    // The view's height at the target's depth, spread over the viewport's pixels.
    const double units_per_px = 2.0 * o.distance * std::tan(glm::radians(fov_deg) / 2.0) / viewport_height_px;
    o.target += (-dx * right + dy * camera_up) * units_per_px;
    return o;
}

Orbit orbitZoom(Orbit o, double steps, double min_distance, double max_distance) {
    requireFinite("orbitZoom steps", steps);
    if (!(min_distance > 0.0) || !isFinite(min_distance))
        fail("orbitZoom min_distance: must be finite and > 0, got " + str(min_distance));
    if (!(max_distance >= min_distance) || !isFinite(max_distance))
        fail("orbitZoom max_distance: must be finite and >= min_distance (" + str(min_distance) + "), got " +
             str(max_distance));
    validateOrbit(o);
    o.distance = std::clamp(o.distance * std::pow(0.9, steps), min_distance, max_distance);
    return o;
}

}  // namespace shadelab
