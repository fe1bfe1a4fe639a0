// Stress tier, GPU part: small renders of random and adversarial scenes through every
// pipeline (flat, Gouraud, Phong) and both lighting models. For every render:
//   * no NaN or Inf in any pixel of DebugImages::color (the RGBA32F colour before any clamp; llvmpipe's
//     max/clamp would hide a NaN in a clamped target);
//   * every value within the formula's bound (stress::formulaBound), taken over the ball of float
//     rounding around the point (Gouraud pixels: over the object, with kInterpolationSlack);
//   * the GPU within tolerance of the double reference wherever the reference is finite: Phong per
//     pixel at the read-back position and normal, flat and Gouraud per vertex through
//     captureVertexLighting.
// The tolerance (docs/accuracy.md, "Stress testing"):
//   tol = 1e-4 * max(1, B) + 1e-6 * s * S  [+ 2 * spread]  [+ culled lights * kCullThreshold]
// where B is the formula's bound at the point, S its specular part and s the shininess (float pow's
// error grows like s: exp2(s * log2 x)). Where that fails, the reference is re-evaluated at the point
// and normal moved by 1e-6 relative (about 8 float ulps, what the GPU's float inputs can be off by);
// the error passes if it stays within tol + twice that spread, i.e. the GPU agrees with the reference
// somewhere inside float rounding of its inputs. Points within 1e-4 of a gate (n.l = 0, n.v = 0) or of
// a hard spot cutoff are counted and left out, as in test_gl_reference.
//
// Every scene is round-tripped through the preset loader first, so each one is a scene validation
// allows; the renderer throwing on one of them is a failure. Run seed and volume: SHADELAB_STRESS_SEED
// and SHADELAB_STRESS_SCALE (docs/testing.md); a failing scene (its JSON is printed) goes into
// tests/stress/regressions/, replayed by RegressionScenesStayClean.
#include "shadelab/gl_api.h"
#include "shadelab/gl_objects.h"
#include "light_culling.h"
#include "shadelab/camera.h"
#include "shadelab/mesh.h"
#include "gl_test_context.h"
#include "shadelab/preset.h"
#include "shadelab/reference.h"
#include "shadelab/renderer.h"

#include "stress_scenes.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iterator>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

constexpr int kImageSize = 24;                 // small renders: the volume matters, not the detail
constexpr int kScenesPerRun = 360;             // x 6 renders (3 pipelines x 2 models) = 2160 renders
constexpr int kSpecialisedEvery = 7;           // see run(); coprime with the 16 cases, so each gets some
constexpr int kScenesPerRenderer = 20;         // see run()
// Seeds the per-scene convention draw (run()), apart from the scene's own random stream.
constexpr std::uint64_t kConventionStream = 0xC0117E5710117E57ull;
constexpr double kAbsoluteTolerance = 1e-4;    // the accuracy bound, per channel, relative above 1
constexpr double kPowErrorPerShininess = 1e-6; // float pow: measured ~ s * 3.6e-7 (test_float_vs_double)
constexpr double kPerturbation = 1e-6;         // relative move of the inputs for the sensitivity check
constexpr double kEdgeMargin = 1e-4;           // gates and hard cutoffs closer than this are skipped
constexpr double kInterpolationSlack = 1e-2;   // Gouraud pixels: float interpolation, see Checker::pixel
constexpr double kLightInRoundingBall = 10.0;  // see referenceSpread
constexpr std::size_t kMaxReportedFailures = 25;
constexpr double kPi = 3.14159265358979323846;

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec4& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

std::string format(const Vec3& v) {
    std::ostringstream out;
    out << std::setprecision(9) << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return out.str();
}

// ---------------------------------------------------------------------------------------------
// Adversarial OBJ files, written once per test program into a private temporary folder.

class AdversarialObjs {
public:
    AdversarialObjs() {
        dir_ = fs::temp_directory_path() / ("shadelab-stress-gpu-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        // Zero-area triangles of every kind next to proper ones: a repeated corner, collinear
        // corners, all three corners equal (vertex 7 belongs to no face with area, so its computed
        // normal is 0), and a zero-area quad (one polygon, flat normal 0).
        degenerate_ = write("degenerate.obj",
                            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 0.5 0.5 0.5\nv -1 -1 -1\n"
                            "v 3 0 0\nv 4 0 0\n"
                            "f 1 2 3\nf 1 3 4\nf 2 6 3\n"   // proper faces
                            "f 1 2 5\n"                     // collinear
                            "f 3 3 4\n"                     // repeated corner
                            "f 7 7 7\n"                     // a point
                            "f 2 8 9 5\n");                 // zero-area quad (all on the x axis)
        // Explicit normals of length 0, 1e-20, 1e20 (and a float denormal, 1e-40, and 1e-30) on a
        // curved 4x4 grid: each vertex takes one of them, scaled from the true normal.
        std::ostringstream normals;
        const double lengths[] = {0.0, 1e-20, 1e20, 1.0, 1e-40, 1e-30};
        int k = 0;
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                const double x = i / 1.5 - 1.0, y = j / 1.5 - 1.0;
                normals << "v " << x << " " << y << " " << 0.3 * (x * x - y * y) << "\n";
                const Vec3 n = glm::normalize(Vec3(-0.6 * x, 0.6 * y, 1.0)) * lengths[k++ % 6];
                normals << std::setprecision(17) << "vn " << n.x << " " << n.y << " " << n.z << "\n";
            }
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) {
                const int a = j * 4 + i + 1, b = a + 1, c = a + 5, d = a + 4;
                normals << "f " << a << "//" << a << " " << b << "//" << b << " " << c << "//" << c << "\n";
                normals << "f " << a << "//" << a << " " << c << "//" << c << " " << d << "//" << d << "\n";
            }
        normals_ = write("normals.obj", normals.str());
        // A bumpy 5x5 wall at z = -1.5 .. -1.75 with exactly representable coordinates, seen from the
        // origin: with the eye at the origin and an identity transform, the GPU's camera-relative
        // positions are these floats exactly, so a light can sit exactly on a vertex or centroid.
        std::ostringstream wall;
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i) wall << "v " << i * 0.5 - 1.0 << " " << j * 0.5 - 1.0 << " " << (((i + j) % 2) ? -1.75 : -1.5) << "\n";
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                const int a = j * 5 + i + 1;
                wall << "f " << a << " " << a + 1 << " " << a + 6 << "\nf " << a << " " << a + 6 << " " << a + 5 << "\n";
            }
        wall_ = write("wall.obj", wall.str());
    }
    ~AdversarialObjs() {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }
    AdversarialObjs(const AdversarialObjs&) = delete;
    AdversarialObjs& operator=(const AdversarialObjs&) = delete;

    const fs::path& dir() const { return dir_; }
    const fs::path& degenerate() const { return degenerate_; }
    const fs::path& normals() const { return normals_; }
    const fs::path& wall() const { return wall_; }
    fs::path write(const std::string& name, const std::string& text) const {
        const fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }

private:
    fs::path dir_, degenerate_, normals_, wall_;
};

// ---------------------------------------------------------------------------------------------
// The adversarial cases. Each builds a whole scene from the generator; the OBJ path (if any) is
// absolute in scene.mesh.obj_path.

MeshData meshOf(const Scene& scene) { return buildMesh(scene.objects[0].mesh, scene.objects[0].mesh.obj_path); }

Vec3 worldPoint(const Transform& t, const glm::vec3& p) { return Vec3(modelMatrix(t) * glm::dvec4(Vec3(p), 1.0)); }
Vec3 worldNormal(const Transform& t, const glm::vec3& n) {
    const Vec3 w = normalMatrix(modelMatrix(t)) * Vec3(n);
    const double length = glm::length(w);
    return length > 0.0 ? w / length : Vec3{0.0, 0.0, 1.0};
}

void frame(stress::SceneGenerator& g, Scene& s) {
    s.camera = g.framing(stress::worldSphere(meshOf(s), s.objects[0].transform));
}

// A random scene of up to four lights on a small built-in mesh, framed by the camera.
Scene randomScene(stress::SceneGenerator& g) {
    Scene s = g.scene(4);
    s.objects[0].mesh = g.smallMesh();
    s.objects[0].transform = g.transform();
    frame(g, s);
    return s;
}

Scene withObj(stress::SceneGenerator& g, const fs::path& obj) {
    Scene s = g.scene(4);
    s.objects[0].mesh = {MeshShape::Obj, 32, obj.string()};
    s.objects[0].transform = g.transform();
    frame(g, s);
    return s;
}

// The wall seen from the origin through an identity transform (exact camera-relative positions).
Scene wallFromOrigin(stress::SceneGenerator& g, const AdversarialObjs& objs) {
    Scene s = g.scene(1);
    s.objects[0].mesh = {MeshShape::Obj, 32, objs.wall().string()};
    s.objects[0].transform = {};
    s.camera = g.lookingAt(Vec3{0.0}, Vec3{0.0, 0.0, -1.0}, 90.0, 1.0, 2.0);
    return s;
}

Light pointAt(stress::SceneGenerator& g, const Vec3& position) {
    Light l = g.light();
    l.type = LightType::Point;
    l.enabled = true;
    l.position = position;
    return l;
}

struct StressCase {
    const char* name;
    std::function<Scene(stress::SceneGenerator&, const AdversarialObjs&)> make;
};

std::vector<StressCase> stressCases() {
    return {
        {"random", [](auto& g, auto&) { return randomScene(g); }},
        {"shininess 0", [](auto& g, auto&) { Scene s = randomScene(g); s.objects[0].material.shininess = 0.0; return s; }},
        {"shininess 1e-3", [](auto& g, auto&) { Scene s = randomScene(g); s.objects[0].material.shininess = 1e-3; return s; }},
        {"shininess 1e4", [](auto& g, auto&) { Scene s = randomScene(g); s.objects[0].material.shininess = 1e4; return s; }},
        {"degenerate triangles", [](auto& g, auto& objs) { return withObj(g, objs.degenerate()); }},
        {"normals of length 0, 1e-20, 1e20", [](auto& g, auto& objs) { return withObj(g, objs.normals()); }},
        {"light exactly at a surface point",
         [](auto& g, auto& objs) {
             // On a vertex (exact for Gouraud) and on a polygon's centroid (exact for flat), both in
             // the float positions the GPU lights; a spot light on another vertex aims at the wall.
             Scene s = wallFromOrigin(g, objs);
             const MeshData mesh = meshOf(s);
             const FlatMesh flat = expandFlat(mesh);
             const auto vertex = [&] { return Vec3(mesh.vertices[static_cast<std::size_t>(g.integer(0, static_cast<int>(mesh.vertices.size()) - 1))].position); };
             s.lights.push_back(pointAt(g, vertex()));
             s.lights.push_back(pointAt(g, Vec3(flat.face_centroid[static_cast<std::size_t>(g.integer(0, static_cast<int>(flat.face_centroid.size()) - 1))])));
             Light spot = pointAt(g, vertex());
             spot.type = LightType::Spot;
             spot.direction = Vec3{0.0, 0.0, -1.0};
             s.lights.push_back(spot);
             return s;
         }},
        {"light exactly behind the surface",
         [](auto& g, auto&) {
             // Along the inward normal of a vertex, at 1e-6, 1 and 1e6; and a directional light
             // travelling along the outward normal (l = -n).
             Scene s = randomScene(g);
             const MeshData mesh = meshOf(s);
             for (double depth : {1e-6, 1.0, 1e6}) {
                 const Vertex& v = mesh.vertices[static_cast<std::size_t>(g.integer(0, static_cast<int>(mesh.vertices.size()) - 1))];
                 s.lights.push_back(pointAt(g, worldPoint(s.objects[0].transform, v.position) - worldNormal(s.objects[0].transform, v.normal) * depth));
             }
             Light directional = g.light();
             directional.type = LightType::Directional;
             directional.enabled = true;
             directional.direction = worldNormal(s.objects[0].transform, mesh.vertices[0].normal);
             s.lights.push_back(directional);
             return s;
         }},
        {"l = -v",
         [](auto& g, auto& objs) {
             // The light straight behind a vertex as seen from the eye at the origin: at 2p (exact in
             // float), l = p/|p| = -v exactly. A directional light travelling from behind the wall
             // towards the eye along the same line.
             Scene s = wallFromOrigin(g, objs);
             const MeshData mesh = meshOf(s);
             const Vec3 p = Vec3(mesh.vertices[static_cast<std::size_t>(g.integer(0, static_cast<int>(mesh.vertices.size()) - 1))].position);
             s.lights.push_back(pointAt(g, 2.0 * p));
             Light directional = g.light();
             directional.type = LightType::Directional;
             directional.enabled = true;
             directional.direction = -p;
             s.lights.push_back(directional);
             return s;
         }},
        {"light distances 1e-6 and 1e6",
         [](auto& g, auto&) {
             Scene s = randomScene(g);
             const MeshData mesh = meshOf(s);
             for (double distance : {1e-6, 1e6}) {
                 const Vertex& v = mesh.vertices[static_cast<std::size_t>(g.integer(0, static_cast<int>(mesh.vertices.size()) - 1))];
                 Light l = pointAt(g, worldPoint(s.objects[0].transform, v.position) + worldNormal(s.objects[0].transform, v.normal) * distance);
                 if (distance > 1.0) l.color = g.colour(1.0) * g.logUniform(1.0, 1e9);  // bright enough to matter
                 s.lights.push_back(l);
             }
             if (g.coin()) {
                 // The eye 1e6 away, with the field of view narrowed to frame the object.
                 const BoundingSphere sphere = stress::worldSphere(mesh, s.objects[0].transform);
                 const Vec3 eye = sphere.center + g.unitVector() * 1e6;
                 s.camera = g.lookingAt(eye, sphere.center, 2.0 * std::atan(sphere.radius / 1e6) * 180.0 / kPi * 1.2,
                                        1e6 - sphere.radius, 1e6 + sphere.radius);
             }
             return s;
         }},
        {"attenuation at the validation limits",
         [](auto& g, auto&) {
             // One point or spot light per limit of the constant term (down to validation's floor
             // kMinAttenuationConstant), each with b and c at their limits too.
             Scene s = randomScene(g);
             for (double constant : stress::kAttenuationConstantLimits) {
                 Light l = pointAt(g, g.unitVector() * g.uniform(0.5, 5.0));
                 if (g.coin()) l.type = LightType::Spot;
                 l.attenuation = {constant, g.pick(stress::kAttenuationSlopeLimits), g.pick(stress::kAttenuationSlopeLimits)};
                 l.color = g.colour(1.0) * g.pick({1.0, 1e6, 1e9});
                 s.lights.push_back(l);
             }
             return s;
         }},
        {"intensities 0 and 1e6",
         [](auto& g, auto&) {
             Scene s = randomScene(g);
             s.lights.push_back(pointAt(g, g.unitVector() * g.uniform(1.5, 5.0)));
             for (Light& l : s.lights)
                 for (int c = 0; c < 3; ++c) l.color[c] = g.coin() ? 0.0 : 1e6;
             for (int c = 0; c < 3; ++c) s.ambient_light[c] = g.coin() ? 0.0 : 1e6;
             return s;
         }},
        {"extreme non-uniform scale",
         [](auto& g, auto&) {
             Scene s = randomScene(g);
             s.objects[0].transform.scale = g.extremeScale();
             frame(g, s);
             return s;
         }},
        {"scale near the validation limits",
         [](auto& g, auto&) {
             // Components down to the loader's smallest |scale|, 1e-9 (normals then grow by 1e9 before
             // they are renormalised), and up to 1e6 (framed from a few 1e6 away, inside ±1e9).
             Scene s = randomScene(g);
             static constexpr double kComponents[] = {1e-9, -1e-9, 1e-6, 1.0, 1e6};
             s.objects[0].transform.scale = {g.pick(kComponents), g.pick(kComponents), g.pick(kComponents)};
             frame(g, s);
             return s;
         }},
        {"camera inside the object",
         [](auto& g, auto&) {
             Scene s = g.scene(4);
             static constexpr MeshShape kClosed[] = {MeshShape::Sphere, MeshShape::Icosphere, MeshShape::Cube};
             s.objects[0].mesh = {g.pick(kClosed), 0, {}};
             s.objects[0].mesh.detail = s.objects[0].mesh.shape == MeshShape::Icosphere ? g.integer(0, 2) : s.objects[0].mesh.shape == MeshShape::Cube ? 2 : g.integer(4, 8);
             s.objects[0].transform = g.transform();
             const BoundingSphere sphere = stress::worldSphere(meshOf(s), s.objects[0].transform);
             s.camera = g.lookingAt(sphere.center, sphere.center + g.unitVector(), g.uniform(30.0, 120.0), -1.0,
                                    2.0 * sphere.radius);
             s.camera.near = sphere.radius * 1e-3;
             return s;
         }},
        {"far from the origin",
         [](auto& g, auto&) {
             // Object, lights and eye moved 1e6..1e8 away: camera-relative lighting must keep them.
             Scene s = randomScene(g);
             const Vec3 offset = g.unitVector() * g.logUniform(1e6, 1e8);
             s.objects[0].transform.translate += offset;
             s.camera.eye += offset;
             s.camera.target += offset;
             for (Light& l : s.lights) l.position += offset;
             return s;
         }},
    };
}

// ---------------------------------------------------------------------------------------------
// Checking one point: finite, within the bound, within tolerance of the reference.

struct Tally {
    long renders = 0;
    long captures = 0;
    long pixels = 0;          // colour pixels checked for NaN/Inf
    long compared = 0;        // points compared with the reference
    long within_spread = 0;   // ... of which passed only through the sensitivity check
    long skipped_edges = 0;
    long non_finite = 0;
    long over_bound = 0;
    long over_tolerance = 0;
    long renderer_threw = 0;
    double worst_ratio = 0.0;  // error / static tolerance, over the points that passed directly
    std::string worst_where;
    void add(const Tally& o) {
        renders += o.renders; captures += o.captures; pixels += o.pixels; compared += o.compared;
        within_spread += o.within_spread; skipped_edges += o.skipped_edges; non_finite += o.non_finite;
        over_bound += o.over_bound; over_tolerance += o.over_tolerance; renderer_threw += o.renderer_threw;
        if (o.worst_ratio > worst_ratio) { worst_ratio = o.worst_ratio; worst_where = o.worst_where; }
    }
    long failures() const { return non_finite + over_bound + over_tolerance + renderer_threw; }
};

// True when the point is within kEdgeMargin of a place where the formula jumps (see the file comment).
bool nearADiscontinuity(const Scene& scene, const Vec3& position, const Vec3& normal) {
    const double n_length = glm::length(normal);
    if (!(n_length > 0.0)) return false;  // no normal: ambient only, nothing jumps
    const Vec3 n = normal / n_length;
    const Vec3 to_eye = scene.camera.eye - position;
    if (glm::length(to_eye) > 0.0 && std::abs(glm::dot(n, glm::normalize(to_eye))) < kEdgeMargin) return true;
    for (const Light& light : scene.lights) {
        if (!light.enabled) continue;
        const Vec3 to_light = light.type == LightType::Directional ? -light.direction : light.position - position;
        if (!(glm::length(to_light) > 0.0)) continue;
        const Vec3 l = glm::normalize(to_light);
        if (std::abs(glm::dot(n, l)) < kEdgeMargin) return true;
        if (light.type == LightType::Spot && light.soft_edge_deg == 0.0) {
            const double cos_angle = glm::dot(-l, glm::normalize(light.direction));
            if (std::abs(cos_angle - std::cos(light.cutoff_deg * kPi / 180.0)) < kEdgeMargin) return true;
        }
    }
    return false;
}

// The largest change of the reference colour when the point or the normal moves by kPerturbation
// (relative) along each axis. A positional light closer to the point than kLightInRoundingBall such
// steps has no direction the GPU can resolve (float positions camera-relative): its whole
// contribution counts as spread.
Vec3 referenceSpread(const Scene& scene, const Vec3& position, const Vec3& normal, const Vec3& centre) {
    const Vec3& eye = scene.camera.eye;
    const double step_p = kPerturbation * std::max(glm::length(position - eye), 1e-30);
    const double step_n = kPerturbation * std::max(glm::length(normal), 1e-30);
    Vec3 spread{0.0};
    Scene one_light = scene;
    one_light.options.terms.ambient = false;  // I_a k_a has no direction: not part of the spread
    for (const Light& light : scene.lights) {
        if (!light.enabled || light.type == LightType::Directional) continue;
        const double distance = glm::length(light.position - position);
        if (distance > kLightInRoundingBall * step_p) continue;
        one_light.lights = {light};
        spread += stress::formulaBound(one_light, light.position, kLightInRoundingBall * step_p).total;
    }
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0}) {
            Vec3 dp{0.0}, dn{0.0};
            dp[axis] = sign * step_p;
            dn[axis] = sign * step_n;
            spread = glm::max(spread, glm::abs(shadeColor(scene, position + dp, normal, eye) - centre));
            spread = glm::max(spread, glm::abs(shadeColor(scene, position, normal + dn, eye) - centre));
        }
    return spread;
}

class Checker {
public:
    Checker(const Scene& scene, std::string where, Tally& tally, std::vector<std::string>& failures, double extra_tolerance)
        : scene_(scene), where_(std::move(where)), tally_(tally), failures_(failures), extra_(extra_tolerance) {}

    void fail(const std::string& what) {
        if (failures_.size() < kMaxReportedFailures) failures_.push_back(where_ + ": " + what);
    }

    double staticTolerance(const stress::FormulaBound& bound, int c) const {
        return kAbsoluteTolerance * std::max(1.0, bound.total[c]) +
               kPowErrorPerShininess * scene_.objects[0].material.shininess * bound.specular[c] + extra_;
    }

    // A colour pixel of any pipeline: finite, and where the object covers it, within the bound over
    // the whole object (background pixels hold the background colour). `slack` (relative to the
    // bound) allows for the rasteriser's float interpolation of Gouraud colours: where the vertex
    // colours of one triangle differ by much (a light 1e-6 from a vertex, a zero normal next to a
    // lit one) and the triangle is a sliver on screen, llvmpipe's plane equations over- or undershoot
    // the vertex colours: by 3e-4 and 3.5e-3 of the largest in the two scenes kept in
    // tests/stress/regressions/ (gouraud-*.json).
    void pixel(const glm::vec4& c, bool covered, const stress::FormulaBound& object_bound, double slack, const std::string& at) {
        ++tally_.pixels;
        if (!finite(c)) {
            ++tally_.non_finite;
            fail("non-finite colour " + format(Vec3(c)) + " at " + at);
            return;
        }
        if (!covered) return;
        for (int ch = 0; ch < 3; ++ch)
            if (const double allowed = staticTolerance(object_bound, ch) + slack * object_bound.total[ch];
                c[ch] < -allowed || c[ch] > object_bound.total[ch] + allowed) {
                ++tally_.over_bound;
                fail("colour " + format(Vec3(c)) + " outside [0, bound " + format(object_bound.total) + "] at " + at);
                return;
            }
    }

    // A lit point (Phong pixel, Gouraud vertex, flat centroid) against the reference.
    void point(const Vec3& position, const Vec3& normal, const Vec3& gpu, const std::string& at) {
        if (!finite(gpu)) {
            ++tally_.non_finite;
            fail("non-finite colour " + format(gpu) + " at " + at + " p=" + format(position) + " n=" + format(normal));
            return;
        }
        // The bound over the ball of float rounding around the point (see referenceSpread): the GPU
        // rounds the camera-relative point and light positions, so a light near the point may sit
        // anywhere within it as far as the GPU knows (1e6 from the eye the ball has a radius of 10).
        const double rounding = kLightInRoundingBall * kPerturbation * glm::length(position - scene_.camera.eye);
        const stress::FormulaBound bound = stress::formulaBound(scene_, position, rounding);
        for (int ch = 0; ch < 3; ++ch)
            if (gpu[ch] < -staticTolerance(bound, ch) || gpu[ch] > bound.total[ch] + staticTolerance(bound, ch)) {
                ++tally_.over_bound;
                fail("colour " + format(gpu) + " outside [0, bound " + format(bound.total) + "] at " + at);
                return;
            }
        const Vec3 reference = shadeColor(scene_, position, normal, scene_.camera.eye);
        if (!finite(reference)) return;  // nothing to compare with (never happens: the reference is total)
        if (nearADiscontinuity(scene_, position, normal)) {
            ++tally_.skipped_edges;
            return;
        }
        ++tally_.compared;
        double ratio = 0.0;
        bool direct = true;
        for (int ch = 0; ch < 3; ++ch) {
            const double error = std::abs(gpu[ch] - reference[ch]);
            const double tolerance = staticTolerance(bound, ch);
            if (error <= tolerance) {
                ratio = std::max(ratio, error / tolerance);
                continue;
            }
            direct = false;
            const Vec3 spread = referenceSpread(scene_, position, normal, reference);
            if (error <= tolerance + 2.0 * spread[ch]) continue;
            ++tally_.over_tolerance;
            std::ostringstream out;
            out << std::setprecision(9) << "channel " << ch << ": GPU " << gpu[ch] << " vs reference " << reference[ch]
                << " (error " << error << ", tolerance " << tolerance << ", spread " << spread[ch] << ") at " << at
                << " p=" << format(position) << " n=" << format(normal);
            fail(out.str());
            return;
        }
        if (!direct) ++tally_.within_spread;
        if (direct && ratio > tally_.worst_ratio) {
            tally_.worst_ratio = ratio;
            tally_.worst_where = where_ + " " + at;
        }
    }

private:
    const Scene& scene_;
    std::string where_;
    Tally& tally_;
    std::vector<std::string>& failures_;
    double extra_;
};

// ---------------------------------------------------------------------------------------------

class StressGpu : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        context_ = createTestContext();
        objs_ = std::make_unique<AdversarialObjs>();
    }
    static void TearDownTestSuite() {
        objs_.reset();
        context_.reset();
    }
    void SetUp() override { context_->makeCurrent(); }

    // The scene as the preset loader reads it back, or a failure if validation refuses it (then the
    // case generator is wrong, not the renderer).
    static bool validated(const Scene& scene, std::string& json, std::string& problem) {
        try {
            json = presetToJson(scene);
            const LoadedPreset loaded = parsePreset(json, objs_->dir(), "stress scene");
            if (!(loaded.scene == scene)) {
                problem = "the preset loader does not read the scene back unchanged";
                return false;
            }
            return true;
        } catch (const PresetError& e) {
            problem = e.what();
            return false;
        }
    }

    // Renders `scene` through every pipeline and both models and checks everything. Returns false if
    // the scene was not valid (reported as a failure).
    static void renderAndCheck(Renderer& renderer, const Scene& base, const std::string& name, Tally& tally,
                               std::vector<std::string>& failures) {
        std::string json, problem;
        if (!validated(base, json, problem)) {
            ++tally.renderer_threw;
            if (failures.size() < kMaxReportedFailures) failures.push_back(name + ": generated scene is invalid: " + problem);
            return;
        }
        const fs::path obj = base.objects[0].mesh.shape == MeshShape::Obj ? fs::path(base.objects[0].mesh.obj_path) : fs::path{};
        bool printed_scene = false;
        for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
            for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
                Scene scene = base;
                scene.shading = shading;
                scene.model = model;
                const std::string where = name + " [" + toString(shading) + "/" + toString(model) +
                                          (renderer.options().specialize ? "" : " generic") +
                                          (renderer.options().cull_lights ? " culled" : "") + "]";
                const std::size_t failures_before = failures.size();
                const long failed_before = tally.failures();
                try {
                    const DebugImages images = renderer.renderDebug({scene, obj}, kImageSize, kImageSize);
                    ++tally.renders;
                    const GLenum error = glGetError();
                    if (error != GL_NO_ERROR && failures.size() < kMaxReportedFailures)
                        failures.push_back(where + ": " + gl::glErrorName(error));
                    // Each culled light may take up to kCullThreshold off a channel (light_culling.h).
                    const double culled = renderer.stats().lights_culled * gl::kCullThreshold;
                    Checker check(scene, where, tally, failures, culled);
                    const BoundingSphere sphere = stress::worldSphere(meshOf(scene), scene.objects[0].transform);
                    const stress::FormulaBound object_bound = stress::formulaBound(scene, sphere.center, sphere.radius);
                    for (int y = 0; y < kImageSize; ++y)
                        for (int x = 0; x < kImageSize; ++x) {
                            const std::string at = "pixel (" + std::to_string(x) + "," + std::to_string(y) + ")";
                            const glm::vec4& p = images.relative_position.at(x, y);
                            check.pixel(images.color.at(x, y), p.w != 0.0f, object_bound,
                                        shading == ShadingModel::Gouraud ? kInterpolationSlack : 0.0, at);
                            if (shading != ShadingModel::Phong || p.w == 0.0f) continue;
                            const glm::vec4& n = images.normal.at(x, y);
                            const glm::vec4& c = images.color.at(x, y);
                            check.point(Vec3(p.x, p.y, p.z) + scene.camera.eye, Vec3(n.x, n.y, n.z), Vec3(c.x, c.y, c.z), at);
                        }
                    if (shading != ShadingModel::Phong) {
                        const std::vector<VertexLighting> vertices = renderer.captureVertexLighting({scene, obj});
                        ++tally.captures;
                        for (std::size_t i = 0; i < vertices.size(); ++i)
                            check.point(vertices[i].position, vertices[i].normal, vertices[i].color, "vertex " + std::to_string(i));
                    }
                } catch (const std::exception& e) {
                    ++tally.renderer_threw;
                    if (failures.size() < kMaxReportedFailures)
                        failures.push_back(where + ": the renderer threw on a valid scene: " + e.what());
                }
                if (tally.failures() != failed_before && !printed_scene && failures.size() > failures_before &&
                    failures.size() < kMaxReportedFailures) {
                    failures.push_back(name + ": scene = " + json);
                    printed_scene = true;
                }
            }
    }

    struct RunResult {
        Tally total;
        std::map<std::string, Tally> by_case;
        std::vector<std::string> failures;
    };

    // Scenes `first` .. `first + count - 1` of the run `seed`; scene i uses case i % cases.
    static RunResult run(std::uint64_t seed, long first, long count) {
        // Most scenes go through the generic program (every switch a uniform: one program per
        // pipeline, compiled once), every kSpecialisedEvery-th through the specialised variants its
        // key asks for. Nearly every random scene needs new variants, a compile costs 20-50 ms on
        // llvmpipe with a cold shader cache, and the program cache keeps every program (about 1 MB of
        // JIT code each): so the specialised renderer is replaced every kScenesPerRenderer scenes.
        Renderer generic;
        generic.options().specialize = false;
        std::optional<Renderer> specialised;
        long specialised_scenes = 0;
        const std::vector<StressCase> cases = stressCases();
        RunResult result;
        if (std::gcd(static_cast<std::size_t>(kSpecialisedEvery), cases.size()) != 1)
            result.failures.push_back("kSpecialisedEvery must be coprime with the number of cases, or some "
                                      "cases never meet the specialised programs");
        for (long i = first; i < first + count; ++i) {
            stress::SceneGenerator g(stress::sceneSeed(seed, static_cast<std::uint64_t>(i)));
            const StressCase& c = cases[static_cast<std::size_t>(i) % cases.size()];
            Renderer* renderer = &generic;
            if (i % kSpecialisedEvery == 0) {
                if (specialised_scenes++ % kScenesPerRenderer == 0) {
                    specialised.reset();
                    specialised.emplace();
                }
                renderer = &*specialised;
            }
            // Every fourth round of the cases keeps light culling on (its error is then part of the
            // tolerance); by rounds, so each case gets both.
            renderer->options().cull_lights = (i / static_cast<long>(cases.size())) % 4 == 1;
            Scene scene;
            try {
                scene = c.make(g, *objs_);
            } catch (const std::exception& e) {
                result.failures.push_back(std::string(c.name) + ": building the case threw: " + e.what());
                continue;
            }
            // Every scene under a random convention (the conventions switch), drawn from a generator of its
            // own so that the case's scene is the same as it was before conventions existed.
            stress::SceneGenerator conventions(stress::sceneSeed(seed ^ kConventionStream, static_cast<std::uint64_t>(i)));
            conventions.applyConvention(scene);
            scene.name = std::string("stress ") + c.name;
            const std::string name = std::string(c.name) + " (seed " + std::to_string(seed) + ", scene " + std::to_string(i) +
                                     ", " + toString(scene.options.convention) +
                                     (scene.options.convention == Convention::OpenGL && !scene.options.local_viewer ? " infinite viewer" : "") + ")";
            Tally& tally = result.by_case[c.name];
            renderAndCheck(*renderer, scene, name, tally, result.failures);
        }
        for (const auto& [name, tally] : result.by_case) result.total.add(tally);
        return result;
    }

    static void expectClean(const RunResult& result) {
        for (const std::string& failure : result.failures) ADD_FAILURE() << failure;
        EXPECT_EQ(result.total.non_finite, 0) << "pixels or vertices with NaN/Inf";
        EXPECT_EQ(result.total.over_bound, 0) << "values outside the formula's bound";
        EXPECT_EQ(result.total.over_tolerance, 0) << "points outside the tolerance of the reference";
        EXPECT_EQ(result.total.renderer_threw, 0) << "renders that threw (or invalid generated scenes)";
    }

    static std::unique_ptr<GlContext> context_;
    static std::unique_ptr<AdversarialObjs> objs_;
};
std::unique_ptr<GlContext> StressGpu::context_;
std::unique_ptr<AdversarialObjs> StressGpu::objs_;

// VmHWM from /proc/self/status ("123456 kB"), or "?" where there is none.
std::string peakMemory() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0) return line.substr(line.find_first_not_of(" \t", 6));
    return "?";
}

void printSummary(const std::map<std::string, Tally>& by_case, const Tally& total) {
    std::cout << "[stress] " << std::left << std::setw(38) << "case" << std::right << std::setw(8) << "renders"
              << std::setw(9) << "captures" << std::setw(9) << "pixels" << std::setw(9) << "compared" << std::setw(8)
              << "spread" << std::setw(8) << "edges" << std::setw(9) << "failures" << std::setw(12) << "worst/tol" << "\n";
    const auto row = [](const std::string& name, const Tally& t) {
        std::cout << "[stress] " << std::left << std::setw(38) << name << std::right << std::setw(8) << t.renders
                  << std::setw(9) << t.captures << std::setw(9) << t.pixels << std::setw(9) << t.compared << std::setw(8)
                  << t.within_spread << std::setw(8) << t.skipped_edges << std::setw(9) << t.failures() << std::setw(12)
                  << std::setprecision(3) << t.worst_ratio << "\n";
    };
    for (const auto& [name, tally] : by_case) row(name, tally);
    row("total", total);
}

TEST_F(StressGpu, RandomAndAdversarialScenesStayFiniteBoundedAndMatchTheReference) {
    const std::uint64_t seed = stress::seedFromEnv(20261213);
    const long scenes = static_cast<long>(std::ceil(kScenesPerRun * stress::scaleFromEnv()));
    const auto start = std::chrono::steady_clock::now();
    const RunResult result = run(seed, 0, scenes);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    printSummary(result.by_case, result.total);
    std::printf("[stress] GPU renders: %ld (%ld scenes x 3 pipelines x 2 models, %dx%d), vertex captures: %ld, "
                "seed %llu, %.1f s, peak memory %s; worst error / tolerance %.3g at %s\n",
                result.total.renders, scenes, kImageSize, kImageSize, result.total.captures,
                static_cast<unsigned long long>(seed), seconds, peakMemory().c_str(), result.total.worst_ratio,
                result.total.worst_where.c_str());
    RecordProperty("renders", std::to_string(result.total.renders));
    RecordProperty("captures", std::to_string(result.total.captures));
    expectClean(result);
    EXPECT_GE(result.total.renders, 6 * scenes);
    EXPECT_GT(result.total.compared, 100 * scenes) << "too few points compared: the cameras miss the objects";
}

// ---------------------------------------------------------------------------------------------
// Findings: minimal reproductions of the bugs this suite found; docs/accuracy.md ("Stress testing").

// FINDING (fixed): validation used to accept every attenuation constant a > 0, including ones the
// GPU's float cannot carry. For a = 1e-30 and I = 1e9, I/a = 1e39 overflowed float: Inf and NaN pixels
// (0 * Inf in a channel that is 0, Inf * 0 where n.l <= 0), in every pipeline. For a below float's
// normal range (1e-39, 1e-45, 1e-300) float held a as 0 (or a flushed denormal), inverseAttenuation()
// returned 0 and the GPU silently dropped the light, while the reference lit the sphere with I/a =
// 1e39 .. 1e300. The fix is the floor a >= kMinAttenuationConstant (1e-9) in validateAttenuation: the
// reproductions are refused with a message naming the field, and the floor itself with the largest
// intensity the loader allows renders clean, within the reference's tolerance.
TEST_F(StressGpu, ValidationRefusesAttenuationConstantsFloatCannotCarry) {
    const auto presetWith = [](const std::string& a, const std::string& intensity, const std::string& half) {
        return std::string(R"({"shadelab": 1, "name": "finding", "mesh": {"shape": "sphere", "detail": 8},)") +
               R"( "lights": [{"type": "point", "position": [2, 2, 2], "color": [)" + intensity + ", 0, " + half +
               R"(], "attenuation": [)" + a + ", 0, 0]}]}";
    };
    struct Reproduction {
        const char* a;
        const char* intensity;
        const char* half_intensity;
    };
    const Reproduction reproductions[] = {{"1e-30", "1e9", "5e8"}, {"1e-39", "1", "0.5"}, {"1e-45", "1", "0.5"},
                                          {"1e-300", "1", "0.5"}, {"9.99e-10", "1e9", "5e8"}};
    for (const Reproduction& r : reproductions) {
        const std::string json = presetWith(r.a, r.intensity, r.half_intensity);
        SCOPED_TRACE(json);
        try {
            parsePreset(json);
            ADD_FAILURE() << "a = " << r.a << " loads: validation no longer refuses it";
        } catch (const PresetError& e) {
            EXPECT_NE(std::string(e.what()).find("lights[0].attenuation: the constant a must be ≥ 1e-9"), std::string::npos)
                << e.what();
        }
    }

    Renderer renderer;
    renderer.options().cull_lights = false;
    Tally tally;
    std::vector<std::string> failures;
    for (const char* intensity : {"1", "1e9"}) {
        const std::string json = presetWith("1e-9", intensity, "0.5");
        SCOPED_TRACE(json);
        LoadedPreset loaded;
        ASSERT_NO_THROW(loaded = parsePreset(json));
        EXPECT_TRUE(loaded.warnings.empty());
        renderAndCheck(renderer, loaded.scene, std::string("a = 1e-9, I = ") + intensity, tally, failures);
    }
    for (std::size_t i = 0; i < std::min<std::size_t>(failures.size(), 3); ++i) ADD_FAILURE() << failures[i];
    EXPECT_EQ(tally.non_finite, 0) << "NaN/Inf pixels or vertices";
    EXPECT_EQ(tally.over_tolerance, 0) << "points where the GPU is far from the reference";
    EXPECT_GT(tally.compared, 0);
}

// Scenes that once failed, kept as presets in tests/stress/regressions/ (a failure prints the
// failing scene's JSON: save it there under a name that says what it found, docs/accuracy.md; an OBJ
// of the suite is named by its file name alone). Each is rendered with the generic and the
// specialised programs, with light culling off and on.
TEST_F(StressGpu, RegressionScenesStayClean) {
    std::vector<fs::path> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(SHADELAB_STRESS_REGRESSIONS_DIR))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    ASSERT_FALSE(files.empty()) << "no regression scenes in " << SHADELAB_STRESS_REGRESSIONS_DIR;
    // Generic and specialised programs, culling off and on: four renderers, shared by every file.
    std::vector<Renderer> renderers(4);
    for (std::size_t i = 0; i < renderers.size(); ++i) {
        renderers[i].options().specialize = (i & 1) != 0;
        renderers[i].options().cull_lights = (i & 2) != 0;
    }
    RunResult result;
    for (const fs::path& file : files) {
        // A relative "obj" names one of the suite's adversarial OBJ files (normals.obj, wall.obj, ...).
        std::ifstream in(file, std::ios::binary);
        const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        LoadedPreset loaded = parsePreset(text, objs_->dir(), file.filename().string());
        if (loaded.scene.objects[0].mesh.shape == MeshShape::Obj) loaded.scene.objects[0].mesh.obj_path = loaded.resolved_obj.string();
        for (Renderer& renderer : renderers)
            renderAndCheck(renderer, loaded.scene, file.filename().string(), result.by_case[file.filename().string()],
                           result.failures);
    }
    for (const auto& [name, tally] : result.by_case) result.total.add(tally);
    printSummary(result.by_case, result.total);
    expectClean(result);
    EXPECT_EQ(result.total.renders, static_cast<long>(files.size()) * 4 * 6);
}

}  // namespace
}  // namespace shadelab
