#include "shadelab/validity.h"

#include "shadelab/mesh.h"
#include "shadelab/number_format.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>

namespace shadelab {

namespace {
std::string number(double v) { return formatRoundTrip(v); }
std::string vec(const Vec3& v) { return formatRoundTrip(v); }

std::string vectorProblem(const Vec3& v) {
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(v[i])) return "components must be finite, got " + vec(v);
        if (std::abs(v[i]) > kMaxSceneMagnitude)
            return "components must be within ±1e9 (the GPU works in float), got " + vec(v);
    }
    return {};
}
}  // namespace

std::string checkNumber(double v) {
    if (!std::isfinite(v)) return "must be finite, got " + number(v);
    if (std::abs(v) > kMaxSceneMagnitude) return "must be within ±1e9 (the GPU works in float), got " + number(v);
    return {};
}

namespace {
// Shininess and the spot exponent: a number that is not negative.
std::string nonNegativeProblem(double v) {
    if (std::string problem = checkNumber(v); !problem.empty()) return problem;
    if (v < 0.0) return "must be ≥ 0, got " + number(v);
    return {};
}
}  // namespace

std::string checkColor(const Vec3& c) {
    if (std::string problem = vectorProblem(c); !problem.empty()) return problem;
    if (c.x < 0.0 || c.y < 0.0 || c.z < 0.0) return "colour components must be ≥ 0, got " + vec(c);
    return {};
}

std::string checkShininess(double s) { return nonNegativeProblem(s); }

std::string checkRoughness(double r) {
    if (std::string problem = checkNumber(r); !problem.empty()) return problem;
    if (!(r >= kMinRoughness && r <= kMaxRoughness))
        return "must be in [" + number(kMinRoughness) + ", " + number(kMaxRoughness) + "], got " + number(r);
    return {};
}

std::string checkSpotCutoff(double cutoff, double soft_edge) {
    if (!(cutoff > 0.0 && cutoff <= 90.0)) return "must be in (0, 90], got " + number(cutoff);
    if (cutoff < soft_edge) return "must be ≥ soft_edge_deg = " + number(soft_edge) + ", got " + number(cutoff);
    return {};
}

std::string checkSpotExponent(double e) { return nonNegativeProblem(e); }

std::string checkSoftEdge(double soft_edge, double cutoff) {
    if (!(soft_edge >= 0.0 && soft_edge <= cutoff)) {
        return "must be in [0, cutoff_deg = " + number(cutoff) + "], got " + number(soft_edge);
    }
    return {};
}

std::string checkPosition(const Vec3& p) { return vectorProblem(p); }

std::string checkAngles(const Vec3& a) { return vectorProblem(a); }

std::string checkDirection(const Vec3& d) {
    if (std::string problem = vectorProblem(d); !problem.empty()) return problem;
    if (glm::length(d) < kMinVectorLength) return "must be a non-zero vector (length ≥ 1e-9), got " + vec(d);
    return {};
}

std::string checkScale(const Vec3& s) {
    if (std::string problem = vectorProblem(s); !problem.empty()) return problem;
    if (std::abs(s.x) < kMinVectorLength || std::abs(s.y) < kMinVectorLength || std::abs(s.z) < kMinVectorLength) {
        return "every component must be non-zero (|s| ≥ 1e-9; a zero scale flattens the mesh and leaves its "
               "normals undefined), got " + vec(s);
    }
    return {};
}

std::string checkFieldOfView(double fov) {
    if (!(fov > 0.0 && fov < 180.0)) return "must be in (0, 180) degrees (vertical field of view), got " + number(fov);
    return {};
}

std::string checkAspect(double aspect) {
    if (std::string p = checkNumber(aspect); !p.empty()) return p;
    if (!(aspect > 0.0)) return "must be > 0 (width / height of the view the scene was composed for), got " + number(aspect);
    return {};
}

std::string checkClipPlanes(double near, double far, const char** field) {
    const auto problem = [&](const char* name, std::string message) {
        if (field != nullptr) *field = name;
        return message;
    };
    if (std::string p = checkNumber(near); !p.empty()) return problem("near", p);
    if (std::string p = checkNumber(far); !p.empty()) return problem("far", p);
    if (!(near > 0.0)) return problem("near", "must be > 0, got " + number(near));
    // Said the same way from either side, since the panel shows it under whichever was edited.
    if (!(far > near)) return problem("far", "far = " + number(far) + " must be > near = " + number(near));
    return {};
}

std::string checkCameraFrame(const Vec3& eye, const Vec3& target, const Vec3& up, const char** field) {
    const auto problem = [&](const char* name, std::string message) {
        if (field != nullptr) *field = name;
        return message;
    };
    if (std::string p = vectorProblem(eye); !p.empty()) return problem("eye", p);
    if (std::string p = vectorProblem(target); !p.empty()) return problem("target", p);
    if (std::string p = vectorProblem(up); !p.empty()) return problem("up", p);
    const Vec3 view = target - eye;
    if (glm::length(view) < kMinVectorLength) {
        return problem("target", "must differ from eye (the view direction target - eye would be zero), got eye = " +
                                     vec(eye) + ", target = " + vec(target));
    }
    if (glm::length(up) < kMinVectorLength) return problem("up", "must be a non-zero vector (length ≥ 1e-9), got " + vec(up));
    // |cross of the unit vectors| = sin(angle): lookAt has no stable right vector when it is ~0.
    if (glm::length(glm::cross(glm::normalize(view), glm::normalize(up))) < kMinUpSine) {
        return problem("up", "must not be parallel to the view direction target - eye = " + vec(view) + ", got " + vec(up));
    }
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
