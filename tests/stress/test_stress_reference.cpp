// Stress tier, CPU part: at least 10^6 evaluations of the double-precision reference over random and
// adversarial inputs, under every convention (Lecture, OpenGL with and without the local viewer,
// LearnOpenGL). What must hold for every one: a finite colour, every channel >= 0, and every
// channel within the bound the formula allows:
//   colour <= I_a k_a + sum_p I_p / A(d_p) * (k_d + k_s * N)
// where N is the energy-normalisation factor (1 when off), because n.l <= 1, spot <= 1 and the
// specular base is at most 1 for every approximation.
#include "shadelab/reference.h"

#include "stress_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace shadelab {
namespace {

// Normals of the adversarial lengths 0, 1e-20 and 1e20, or random unit normals.
Vec3 adversarialNormal(stress::SceneGenerator& g) {
    switch (g.integer(0, 5)) {
        case 0: return Vec3{0.0};
        case 1: return g.unitVector() * 1e-20;
        case 2: return g.unitVector() * 1e20;
        default: return g.unitVector();
    }
}

struct Counters {
    long evaluations = 0;
    long non_finite = 0;
    long negative = 0;
    long over_bound = 0;
};

void check(const Scene& s, const Vec3& p, const Vec3& n, const Vec3& eye, Counters& counters) {
    const Vec3 c = shadeColor(s, p, n, eye);
    ++counters.evaluations;
    const Vec3 bound_total = stress::formulaBound(s, p).total;
    for (int ch = 0; ch < 3; ++ch) {
        if (!std::isfinite(c[ch])) {
            ++counters.non_finite;
            ADD_FAILURE() << "non-finite colour channel " << ch << " = " << c[ch];
            return;
        }
        if (c[ch] < 0.0) {
            ++counters.negative;
            ADD_FAILURE() << "negative colour channel " << ch << " = " << c[ch];
        }
        const double bound = bound_total[ch];
        // Relative slack for rounding in the sum only.
        if (c[ch] > bound * (1.0 + 1e-12) + 1e-300) {
            ++counters.over_bound;
            ADD_FAILURE() << "channel " << ch << " = " << c[ch] << " exceeds the formula's bound " << bound;
        }
    }
}

TEST(StressReference, RandomAndAdversarialInputsStayFiniteAndBounded) {
    const std::uint64_t seed = stress::seedFromEnv(20261213);
    const long target = static_cast<long>(1'000'000 * stress::scaleFromEnv());
    stress::SceneGenerator g(seed);
    Counters counters;
    while (counters.evaluations < target && !HasFailure()) {
        const Scene s = g.scene(6, /*any_convention=*/true);
        // 50 surface points per scene, each with one of the adversarial configurations.
        for (int i = 0; i < 50; ++i) {
            Vec3 p = g.unitVector() * (g.coin() ? 1.0 : g.logUniform(1e-6, 1e6));
            Vec3 n = adversarialNormal(g);
            Vec3 eye = p + g.unitVector() * g.logUniform(1e-6, 1e6);
            switch (g.integer(0, 7)) {
                case 0:  // eye exactly at the surface point
                    eye = p;
                    break;
                case 1:  // l = -v for the first positional light: the eye opposite the light
                    if (!s.lights.empty()) eye = p - (s.lights[0].position - p);
                    break;
                case 2:  // the first light exactly at the surface point
                    if (!s.lights.empty()) p = s.lights[0].position;
                    break;
                case 3:  // the first light exactly behind the surface along the normal
                    if (!s.lights.empty() && glm::dot(n, n) > 0.0)
                        p = s.lights[0].position + glm::normalize(n) * g.logUniform(1e-6, 1e6);
                    break;
                default: break;
            }
            check(s, p, n, eye, counters);
        }
    }
    std::printf("[stress] reference evaluations: %ld (seed %llu), non-finite %ld, negative %ld, over bound %ld\n",
                counters.evaluations, static_cast<unsigned long long>(seed), counters.non_finite,
                counters.negative, counters.over_bound);
    RecordProperty("evaluations", std::to_string(counters.evaluations));
    EXPECT_GE(counters.evaluations, target);
}

}  // namespace
}  // namespace shadelab
