// stress_scenes.h — random and adversarial scenes for the stress tier, shared by the CPU and
// GPU stress tests, plus the formula's upper bound that every colour must respect.
//
// Everything is driven by one seeded generator so a failing seed reproduces. The GPU suite derives one
// generator per scene from (run seed, scene index) with sceneSeed(), so a single failing scene can be
// regenerated on its own and kept as a named regression case.
#pragma once

#include "shadelab/camera.h"
#include "shadelab/mesh.h"
#include "shadelab/preset.h"
#include "shadelab/reference.h"
#include "shadelab/scene.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>

namespace shadelab::stress {

// SHADELAB_STRESS_SEED (an unsigned integer) and SHADELAB_STRESS_SCALE (a multiplier of the default
// volume, > 0) let the long run of docs/testing.md reuse these tests. A malformed value is an error
// naming the variable, not a silent fallback.
inline std::uint64_t seedFromEnv(std::uint64_t fallback) {
    const char* text = std::getenv("SHADELAB_STRESS_SEED");
    if (text == nullptr || *text == '\0') return fallback;
    char* end = nullptr;
    errno = 0;
    const unsigned long long seed = std::strtoull(text, &end, 10);
    if (errno != 0 || *end != '\0' || *text == '-')
        throw std::invalid_argument(std::string("SHADELAB_STRESS_SEED: expected an unsigned integer, got \"") + text + "\"");
    return seed;
}
inline double scaleFromEnv() {
    const char* text = std::getenv("SHADELAB_STRESS_SCALE");
    if (text == nullptr || *text == '\0') return 1.0;
    char* end = nullptr;
    const double scale = std::strtod(text, &end);
    if (*end != '\0' || !(scale > 0.0) || !std::isfinite(scale))
        throw std::invalid_argument(std::string("SHADELAB_STRESS_SCALE: expected a number > 0, got \"") + text + "\"");
    return scale;
}

// One 64-bit seed per (run seed, item index): splitmix64 of the pair, so neighbouring indices get
// unrelated streams and item k can be regenerated without replaying items 0..k-1.
inline std::uint64_t sceneSeed(std::uint64_t run_seed, std::uint64_t index) {
    std::uint64_t z = run_seed * 0x9E3779B97F4A7C15ull + index + 0x632BE59BD9B4E019ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// The attenuation coefficients at the edges of what validateAttenuation (preset.cpp) accepts: a at its
// floor kMinAttenuationConstant (1e-9, below which float cannot carry I/A(d): StressGpu.
// ValidationRefusesAttenuationConstantsFloatCannotCarry) and up to the loader's 1e9, b and c >= 0.
inline constexpr double kAttenuationConstantLimits[] = {kMinAttenuationConstant, 1e-6, 1e-3, 1.0, 1e9};
inline constexpr double kAttenuationSlopeLimits[] = {0.0, 1e-9, 1.0, 1e9};

class SceneGenerator {
public:
    explicit SceneGenerator(std::uint64_t seed) : rng_(seed) {}

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    bool coin() { return integer(0, 1) == 1; }
    // Log-uniform in [lo, hi] (both > 0): spreads samples over every decade.
    double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
    template <typename T, std::size_t N>
    T pick(const T (&values)[N]) { return values[static_cast<std::size_t>(integer(0, static_cast<int>(N) - 1))]; }
    Vec3 unitVector() {
        for (;;) {
            const Vec3 v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
            const double len2 = glm::dot(v, v);
            if (len2 > 1e-6 && len2 <= 1.0) return v / std::sqrt(len2);
        }
    }
    Vec3 colour(double max_intensity) { return {uniform(0, max_intensity), uniform(0, max_intensity), uniform(0, max_intensity)}; }

    // Shininess from the adversarial set or log-uniform over [1e-3, 1e4].
    double shininess() {
        switch (integer(0, 5)) {
            case 0: return 0.0;
            case 1: return 1e-3;
            case 2: return 1e4;
            default: return logUniform(1e-3, 1e4);
        }
    }
    // Attenuation within what validation allows, including its limits (a tiny constant, huge c).
    Attenuation attenuation() {
        switch (integer(0, 5)) {
            case 0: return {1.0, 0.0, 0.0};
            case 1: return {1e-6, 0.0, 0.0};
            case 2: return {1e-6, 1e-6, 1e6};
            case 3: return {1.0, 0.0, 1e6};
            case 4: return attenuationAtLimits();
            default: return {logUniform(1e-6, 10), coin() ? 0.0 : logUniform(1e-6, 10), coin() ? 0.0 : logUniform(1e-6, 10)};
        }
    }
    Attenuation attenuationAtLimits() {
        return {pick(kAttenuationConstantLimits), pick(kAttenuationSlopeLimits), pick(kAttenuationSlopeLimits)};
    }
    double intensityScale() {
        switch (integer(0, 3)) {
            case 0: return 0.0;
            case 1: return 1e6;
            default: return logUniform(1e-3, 10.0);
        }
    }

    Light light() {
        Light l;
        l.type = static_cast<LightType>(integer(0, 2));
        l.enabled = integer(0, 9) != 0;
        const double distance = coin() ? logUniform(1e-6, 1e6) : uniform(0.5, 10.0);
        l.position = unitVector() * distance;
        l.direction = unitVector();
        l.color = colour(1.0) * intensityScale();
        l.attenuation = attenuation();
        l.cutoff_deg = uniform(1.0, 90.0);
        l.exponent = coin() ? 0.0 : logUniform(1e-3, 128.0);
        l.soft_edge_deg = coin() ? 0.0 : uniform(0.0, l.cutoff_deg);
        return l;
    }

    // `any_convention`: also draw the OpenGL and LearnOpenGL conventions (with per-light ambient and
    // the non-local viewer); the default is the lecture's, the one every GPU pipeline implements.
    Scene scene(int max_lights, bool any_convention = false) {
        Scene s;
        if (any_convention) {
            s.options.convention = static_cast<Convention>(integer(0, 2));
            s.options.local_viewer = integer(0, 3) != 0;
        }
        s.model = coin() ? LightingModel::Phong : LightingModel::BlinnPhong;
        s.options.specular_approx = static_cast<SpecularApprox>(integer(0, 2));
        s.options.energy_normalized = integer(0, 3) == 0;
        s.options.terms = {integer(0, 7) != 0, integer(0, 7) != 0, integer(0, 7) != 0};
        s.objects[0].material.ambient = colour(1.0);
        s.objects[0].material.diffuse = colour(1.0);
        s.objects[0].material.specular = colour(1.0);
        s.objects[0].material.shininess = shininess();
        s.ambient_light = colour(1.0) * (coin() ? 1.0 : intensityScale());
        const int n = integer(0, max_lights);
        for (int i = 0; i < n; ++i) {
            s.lights.push_back(light());
            if (any_convention && coin()) s.lights.back().ambient = colour(1.0) * intensityScale();
        }
        return s;
    }

    // Puts an already generated scene under a random convention (a third each: lecture, classic
    // OpenGL with the local viewer on or, a quarter of the time, off, LearnOpenGL), and gives half its
    // lights a per-light ambient intensity (used by OpenGL only). Drawn from this generator alone, so a
    // separate generator leaves the scene's own random stream as it was.
    void applyConvention(Scene& s) {
        s.options.convention = static_cast<Convention>(integer(0, 2));
        s.options.local_viewer = integer(0, 3) != 0;
        for (Light& l : s.lights)
            if (coin()) l.ambient = colour(1.0) * intensityScale();
    }

    // A small built-in mesh (tens to a few hundred triangles), so a render costs little.
    MeshDesc smallMesh() {
        switch (integer(0, 4)) {
            case 0: return {MeshShape::Sphere, integer(3, 8), {}};
            case 1: return {MeshShape::Icosphere, integer(0, 2), {}};
            case 2: return {MeshShape::Cube, integer(1, 2), {}};
            case 3: return {MeshShape::Torus, integer(3, 8), {}};
            default: return {MeshShape::Plane, integer(1, 3), {}};
        }
    }

    // A random rotation and translation; the scale is mostly moderate, sometimes mirrored, and in a
    // quarter of the cases extreme and non-uniform (components from ±1e-4, 1, ±1e4).
    Transform transform() {
        Transform t;
        t.translate = unitVector() * uniform(0.0, 0.5);
        t.rotate_deg = {uniform(-180, 180), uniform(-180, 180), uniform(-180, 180)};
        if (integer(0, 3) == 0) {
            t.scale = extremeScale();
        } else {
            t.scale = Vec3{uniform(0.5, 2.0), uniform(0.5, 2.0), uniform(0.5, 2.0)};
            if (integer(0, 5) == 0) t.scale.x = -t.scale.x;
        }
        return t;
    }
    Vec3 extremeScale() {
        static constexpr double kComponents[] = {1e-4, -1e-4, 1.0, 1e4, -1e4};
        Vec3 s{pick(kComponents), pick(kComponents), pick(kComponents)};
        // At least one component extreme, so "extreme" always means something.
        if (std::abs(s.x) == 1.0 && std::abs(s.y) == 1.0 && std::abs(s.z) == 1.0) s[integer(0, 2)] = coin() ? 1e-4 : 1e4;
        return s;
    }

    // A camera that sees the world-space sphere `world` whole, from a random direction and distance.
    Camera framing(const BoundingSphere& world) {
        const double radius = std::max(world.radius, 1e-12);
        const Vec3 from = unitVector();
        const double distance = radius * uniform(1.6, 6.0);
        return lookingAt(world.center + from * distance, world.center,
                         2.0 * std::asin(std::min(1.0, radius / distance)) * 57.29577951308232 * 1.15,
                         distance - radius, distance + radius);
    }
    // eye -> target with a random up vector that is not parallel to the view, near/far around
    // [closest, farthest] (closest may be <= 0: the eye is inside the object).
    Camera lookingAt(const Vec3& eye, const Vec3& target, double fov_deg, double closest, double farthest) {
        Camera c;
        c.eye = eye;
        c.target = target;
        const Vec3 view = glm::normalize(target - eye);
        for (;;) {
            c.up = unitVector();
            if (glm::length(glm::cross(view, c.up)) > 0.2) break;
        }
        c.fov_deg = std::clamp(fov_deg, 1e-3, 170.0);
        const double depth = std::max(farthest, 1e-9);
        c.near = closest > 0.0 ? closest * 0.5 : depth * 1e-4;
        c.far = std::max(farthest * 2.0, c.near * 4.0);
        return c;
    }

    std::mt19937_64& engine() { return rng_; }

private:
    std::mt19937_64 rng_;
};

// The world-space bounding sphere of a mesh under a transform (the rotations keep lengths, so the
// radius grows by the largest |scale| component).
inline BoundingSphere worldSphere(const MeshData& mesh, const Transform& transform) {
    const BoundingSphere object = boundingSphere(mesh);
    const glm::dvec4 centre = modelMatrix(transform) * glm::dvec4(object.center, 1.0);
    const Vec3& s = transform.scale;
    return {Vec3(centre), object.radius * std::max({std::abs(s.x), std::abs(s.y), std::abs(s.z)})};
}

// The formula's upper bound per channel, from the lecture's colour equation: n.l <= 1, spot <= 1 and
// every lobe approximation is <= 1 on [0, 1], so
//   colour <= I_a k_a + sum_p I_p / A(d_p) * (k_d + k_s * N)  [+ k_a ambient_p / A(d_p) under OpenGL]
// with N the energy-normalisation factor (1 when off). The same holds under every convention (none
// lets a factor exceed 1; the OpenGL one adds the bracketed per-light ambient term). `specular` holds the specular part of the sum
// alone (the part whose float error grows with the shininess). A light whose A(d) is not > 0 (only an
// invalid scene) is left out, as the reference drops it. `min_distance` < 0 means "at `position`";
// otherwise every positional light is taken at distance max(0, |light - centre| - min_distance) from
// `position` = the centre of a sphere of that radius: the bound over the whole sphere (A grows with d).
struct FormulaBound {
    Vec3 total{0.0};
    Vec3 specular{0.0};
};
inline FormulaBound formulaBound(const Scene& s, const Vec3& position, double sphere_radius = -1.0) {
    FormulaBound bound;
    if (s.options.terms.ambient) bound.total = s.ambient_light * s.objects[0].material.ambient;
    const double lobe_scale = s.options.energy_normalized ? energyNormalization(s.model, s.objects[0].material.shininess) : 1.0;
    for (const Light& l : s.lights) {
        if (!l.enabled) continue;
        double a = 1.0;
        if (l.type != LightType::Directional) {
            double d = glm::length(l.position - position);
            if (sphere_radius >= 0.0) d = std::max(0.0, d - sphere_radius);
            a = attenuationAt(l.attenuation, d);
            if (!(a > 0.0) || !std::isfinite(a)) continue;
        }
        const Vec3 kd = s.options.terms.diffuse ? s.objects[0].material.diffuse : Vec3{0.0};
        const Vec3 ks = s.options.terms.specular ? s.objects[0].material.specular * lobe_scale : Vec3{0.0};
        bound.total += l.color / a * (kd + ks);
        bound.specular += l.color / a * ks;
        if (s.options.convention == Convention::OpenGL && s.options.terms.ambient)
            bound.total += l.ambient / a * s.objects[0].material.ambient;
    }
    return bound;
}

}  // namespace shadelab::stress
