#include "shadelab/validity.h"

#include "shadelab/mesh.h"
#include "shadelab/number_format.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>

namespace shadelab {

namespace {
std::string number(double v) { return formatShort(v); }
std::string vec(const Vec3& v) { return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]"; }
bool inRange(double v) { return std::isfinite(v) && std::abs(v) <= kMaxSceneMagnitude; }
bool inRange(const Vec3& v) { return inRange(v.x) && inRange(v.y) && inRange(v.z); }
}  // namespace

std::string checkColor(const Vec3& c) {
    if (!inRange(c) || c.x < 0.0 || c.y < 0.0 || c.z < 0.0) {
        return "colour components must be in [0, 1e9], got " + vec(c);
    }
    return {};
}

std::string checkShininess(double s) {
    if (!inRange(s) || s < 0.0) return "shininess must be in [0, 1e9], got " + number(s);
    return {};
}

std::string checkSpotCutoff(double cutoff, double soft_edge) {
    if (!std::isfinite(cutoff) || cutoff <= 0.0 || cutoff > 90.0) {
        return "cutoff must be in (0, 90] degrees, got " + number(cutoff);
    }
    if (cutoff < soft_edge) {
        return "cutoff must stay >= the soft edge (" + number(soft_edge) + " degrees), got " + number(cutoff);
    }
    return {};
}

std::string checkSpotExponent(double e) {
    if (!inRange(e) || e < 0.0) return "spot exponent must be in [0, 1e9], got " + number(e);
    return {};
}

std::string checkSoftEdge(double soft_edge, double cutoff) {
    if (!std::isfinite(soft_edge) || soft_edge < 0.0 || soft_edge > cutoff) {
        return "soft edge must be in [0, cutoff = " + number(cutoff) + "] degrees, got " + number(soft_edge);
    }
    return {};
}

std::string checkPosition(const Vec3& p) {
    if (!inRange(p)) return "coordinates must be finite and within +-1e9, got " + vec(p);
    return {};
}

std::string checkAngles(const Vec3& a) {
    if (!inRange(a)) return "angles must be finite and within +-1e9 degrees, got " + vec(a);
    return {};
}

std::string checkDirection(const Vec3& d) {
    if (!inRange(d) || glm::length(d) < kMinVectorLength) {
        return "a direction must be a non-zero vector (length >= 1e-9) within +-1e9, got " + vec(d);
    }
    return {};
}

std::string checkScale(const Vec3& s) {
    const auto ok = [](double v) { return inRange(v) && std::abs(v) >= kMinVectorLength; };
    if (!ok(s.x) || !ok(s.y) || !ok(s.z)) {
        return "every scale component must be non-zero (1e-9 <= |s| <= 1e9; a zero scale flattens the mesh), got " +
               vec(s);
    }
    return {};
}

std::string checkFieldOfView(double fov) {
    if (!std::isfinite(fov) || fov <= 0.0 || fov >= 180.0) {
        return "field of view must be in (0, 180) degrees, got " + number(fov);
    }
    return {};
}

std::string checkClipPlanes(double near, double far) {
    if (!inRange(near) || !inRange(far) || near <= 0.0 || far <= near) {
        return "clip planes need 0 < near < far <= 1e9, got near " + number(near) + ", far " + number(far);
    }
    return {};
}

std::string checkCameraFrame(const Vec3& eye, const Vec3& target, const Vec3& up) {
    if (!inRange(eye) || !inRange(target) || !inRange(up)) return "camera vectors must be finite and within +-1e9";
    const Vec3 view = target - eye;
    if (glm::length(view) < kMinVectorLength) return "eye and target must differ, both are " + vec(eye);
    if (glm::length(up) < kMinVectorLength) return "up must be a non-zero vector (length >= 1e-9)";
    // |cross of the unit vectors| = sin(angle): lookAt has no stable right vector when it is ~0.
    const double sine = glm::length(glm::cross(glm::normalize(view), glm::normalize(up)));
    if (sine < kMinUpSine) return "up " + vec(up) + " must not be parallel to the view direction " + vec(view);
    return {};
}

std::string checkMeshDetail(MeshShape shape, int detail) {
    if (shape == MeshShape::Obj) return {};
    const DetailRange range = detailRange(shape);
    if (!range.contains(detail)) {
        return std::string(toString(shape)) + " detail must be in [" + std::to_string(range.min) + ", " +
               std::to_string(range.max) + "], got " + std::to_string(detail);
    }
    return {};
}

}  // namespace shadelab
