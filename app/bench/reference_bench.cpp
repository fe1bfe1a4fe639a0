// reference_bench.cpp — shadeColor and shadeReference timed per light kind with Google Benchmark.
#include "bench/reference_bench.h"

#include "shadelab/lighting_models.h"
#include "shadelab/reference.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <utility>

namespace shadelab::bench {
namespace {

// The default material and ambient light with `count` lights of one kind: attenuated point and spot
// lights, a spot with an exponent and a soft edge, so every branch of the formulas is exercised.
Scene referenceScene(LightType type, LightingModel model, int count) {
    Scene s = defaultScene();
    s.model = model;
    s.lights.clear();
    for (int i = 0; i < count; ++i) {
        Light l;
        l.type = type;
        l.position = {2.0 + 0.1 * i, 2.0, 2.0};
        l.direction = -l.position;  // at the sphere: the spot cone covers the lit side
        l.attenuation = {1.0, 0.09, 0.032};
        l.cutoff_deg = 40.0;
        l.exponent = 4.0;
        l.soft_edge_deg = 5.0;
        s.lights.push_back(l);
    }
    return s;
}

// Points walk over the unit sphere so the branches (lit side, cone, highlight) see varied inputs.
template <bool kBreakdown>
void BM_Reference(benchmark::State& state, LightType type, LightingModel model, int count) {
    const Scene s = referenceScene(type, model, count);
    const Vec3 eye{0.0, 0.0, 4.0};
    double t = 0.0;
    for (auto _ : state) {
        t += 0.001;
        const Vec3 n = glm::normalize(Vec3{std::sin(t), std::cos(t * 0.7), 1.0});
        if constexpr (kBreakdown)
            benchmark::DoNotOptimize(shadeReference(s, n, n, eye));
        else
            benchmark::DoNotOptimize(shadeColor(s, n, n, eye));
    }
    state.SetItemsProcessed(state.iterations());  // one item = one surface point, all its lights
    state.counters["lights"] = count;
}

}  // namespace

int runReferenceBenchmarks(int argc, char** argv) {
    const std::pair<LightType, const char*> kinds[] = {
        {LightType::Directional, "directional"}, {LightType::Point, "point"}, {LightType::Spot, "spot"}};
    for (const auto& [type, type_name] : kinds)
        for (const LightingModelInfo& m : lightingModels())
            for (int count : {1, 16}) {
                const std::string name =
                    std::string("shadeColor/") + type_name + "/" + m.key + "/lights:" + std::to_string(count);
                benchmark::RegisterBenchmark(name.c_str(), [type = type, model = m.id, count](benchmark::State& st) {
                    BM_Reference<false>(st, type, model, count);
                });
            }
    for (const auto& [type, type_name] : kinds) {
        const std::string name = std::string("shadeReference/") + type_name + "/blinn-phong/lights:1";
        benchmark::RegisterBenchmark(name.c_str(), [type = type](benchmark::State& st) {
            BM_Reference<true>(st, type, LightingModel::BlinnPhong, 1);
        });
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

}  // namespace shadelab::bench
