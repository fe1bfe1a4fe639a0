// targets.cpp — the ratio targets (targets.h, docs/performance.md), with the scenes they use.
#include "bench/targets.h"

#include "bench/bench_grid.h"
#include "bench/frame_timing.h"
#include "bench/texture_target.h"
#include "shadelab/gl_context.h"
#include "shadelab/materials.h"
#include "shadelab/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace shadelab::bench {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The grid's sphere (Phong shading, Blinn-Phong, shininess 64) with one near point light.
Scene singleLightScene(bool attenuate, bool specular) {
    GridConfig c;
    c.lights = 1;
    Scene s = gridScene(c);
    s.lights[0].attenuation = attenuate ? Attenuation{1.0, 0.09, 0.032} : Attenuation{};
    if (!specular) s.objects[0].material.specular = {0.0, 0.0, 0.0};
    return s;
}

// Four attenuated point lights near the sphere, plus `far_lights` 2000 units away: at d = 1999 the
// classic (1, 0.09, 0.032) attenuation lets through at most 1/128053 of their intensity, so even 60 of
// them stay below the culling budget of 1/510 (light_culling.h).
Scene nearAndFarLights(int far_lights) {
    GridConfig c;
    c.lights = 8;  // gridScene: 4 near + 4 far
    Scene s = gridScene(c);
    s.lights.resize(4);
    const double pi = std::acos(-1.0);
    for (int i = 0; i < far_lights; ++i) {
        Light far;
        far.type = LightType::Point;
        const double angle = 2.0 * pi * i / far_lights;
        far.position = {2000.0 * std::cos(angle), 5.0 + 0.5 * i, 2000.0 * std::sin(angle)};
        far.color = {1.0, 1.0, 1.0};
        far.attenuation = {1.0, 0.09, 0.032};
        s.lights.push_back(far);
    }
    return s;
}

// `count` spheres of `detail` covering about the pixels of the grid's one sphere (GridConfig::objects),
// Phong shading, one near light.
Scene manySpheres(int count, int detail) {
    GridConfig c;
    c.lights = 1;
    c.objects = count;
    c.sphere_detail = detail;
    return gridScene(c);
}

// The material chart of examples/material-chart.json, built from the same table: 28 spheres (32x64)
// in a 7 x 4 grid under one point light.
Scene materialChart() {
    Scene s;
    s.model = LightingModel::Phong;
    s.ambient_light = {0.3, 0.3, 0.3};
    s.camera.eye = {0.0, 0.0, 9.5};
    s.camera.fov_deg = 30.0;
    Light light;
    light.position = {-3.0, 4.0, 8.0};
    s.lights = {light};
    s.objects.clear();
    const auto table = materialLibrary();
    for (std::size_t i = 0; i < table.size(); ++i) {
        Object o;
        o.name = std::string(table[i].name);
        o.material = table[i].material;
        o.transform.translate = {double(i % 7) - 3.0, 1.5 - double(i / 7), 0.0};
        o.transform.scale = Vec3{0.42};
        s.objects.push_back(o);
    }
    return s;
}

RenderOptions specialised(bool constant_color = false) {
    RenderOptions o;
    o.specialize = true;
    o.cull_lights = true;
    o.constant_color = constant_color;
    return o;
}

struct Measured {
    double ratio1 = 0, ratio2 = 0, ratio3 = 0;
    double generic_ms = 0, specialised_ms = 0, floor1_ms = 0;
    double many_ms = 0, four_ms = 0;
    int many_drawn = 0, many_culled = 0;
    double lit_ms = 0, constant_ms = 0;
    // target 4
    std::uint64_t hit_compiles = 0;
    int hit_frames = 0;
    double compile_ms = 0, first_frame_ms = 0, steady_ms = 0;
    double precompile_call_ms = 0, first_after_precompile_ms = 0;
    double first_draw_cold_ms = 0, first_draw_after_precompile_ms = 0, steady_draw_ms = 0;
    // not a target: back faces culled / drawn, for Phong 32x64 and Gouraud 128x256 (4 lights)
    double faces_culled_ms[2] = {0, 0}, faces_drawn_ms[2] = {0, 0}, faces_ratio[2] = {0, 0};
    int precompiled = 0;
    // target 5: renderImage (into a reused Image) against renderOffscreen, 800x600
    double image_ms = 0, offscreen_ms = 0, ratio5 = 0;
    // target 6: 256 small spheres against one big one, the same pixels and triangles
    double one_ms = 0, twenty_four_ms = 0, many_objects_ms = 0, ratio6 = 0;
    double chart_ms = 0;  // the material chart, 1280x720
    // target 7: a textured Phong frame against the untextured one, 800x600
    TextureTiming texture;
    double ratio7 = 0;              // with the renderer's default filter: the target
    double ratio7_trilinear16 = 0;  // not a target: with maps naming trilinear at anisotropy 16
    double ggx_ms = 0, blinn_phong_ms = 0, ratio8 = 0;  // 8: a GGX frame against the Blinn-Phong one
};

// Target 5: what returning the picture costs on top of the render. renderImage into one reused Image
// and renderOffscreen (which ends with glFinish, no read-back) are timed in turn, frame by frame.
void measureReadBack(Renderer& renderer, const Scene& scene, const TimingPlan& plan, Measured& m) {
    Image reused;
    FrameTiming with_image, offscreen;
    for (int i = 0; i < plan.warmup; ++i) {
        renderer.renderImage(scene, 800, 600, reused);
        renderer.renderOffscreen(scene, 800, 600);
    }
    const auto start = Clock::now();
    for (int round = 0; round < plan.max_frames; ++round) {
        if (round >= plan.min_frames && msSince(start) >= plan.min_seconds * 1000.0) break;
        auto t0 = Clock::now();
        renderer.renderImage(scene, 800, 600, reused);
        with_image.frame_ms.push_back(msSince(t0));
        t0 = Clock::now();
        renderer.renderOffscreen(scene, 800, 600);
        offscreen.frame_ms.push_back(msSince(t0));
    }
    const auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    m.image_ms = median(with_image.frame_ms);
    m.offscreen_ms = median(offscreen.frame_ms);
    m.ratio5 = pairedRatio(with_image, offscreen);
}

Measured measureOnce(int width, int height, int run) {
    Measured m;
    const TimingPlan plan{.min_frames = 40, .min_seconds = 1.0, .max_frames = 400, .warmup = 3};
    {
        Renderer renderer;
        // 1. Specialised vs generic: Phong shading, one point light, A = 1, k_s = 0.
        const Scene s = singleLightScene(false, false);
        RenderOptions generic = specialised();
        generic.specialize = false;
        // The constant-colour floor of the same scene shows how much of each frame is lighting at all.
        const auto t =
            timeInterleaved(renderer, {{s, generic}, {s, specialised()}, {s, specialised(true)}}, width, height, plan);
        m.generic_ms = t[0].median_ms;
        m.specialised_ms = t[1].median_ms;
        m.floor1_ms = t[2].median_ms;
        m.ratio1 = pairedRatio(t[0], t[1]);

        // 2. 64 point lights, 4 of which reach the object, vs only those 4 (both specialised, culled).
        const Scene many = nearAndFarLights(60);
        const Scene four = nearAndFarLights(0);
        const auto u = timeInterleaved(renderer, {{many, specialised()}, {four, specialised()}}, width, height, plan);
        m.many_ms = u[0].median_ms;
        m.four_ms = u[1].median_ms;
        m.ratio2 = pairedRatio(u[0], u[1]);
        renderer.options() = specialised();
        renderer.renderOffscreen(many, width, height);
        m.many_drawn = renderer.stats().lights_drawn;
        m.many_culled = renderer.stats().lights_culled;

        // 3. Phong shading, one attenuated Blinn-Phong light, 800x600, vs constant colour k_d.
        const Scene lit = singleLightScene(true, true);
        const auto v = timeInterleaved(renderer, {{lit, specialised()}, {lit, specialised(true)}}, 800, 600, plan);
        m.lit_ms = v[0].median_ms;
        m.constant_ms = v[1].median_ms;
        m.ratio3 = pairedRatio(v[0], v[1]);

        // 8. The same frame under GGX (r = 0.5) against Blinn-Phong: what the microfacet terms cost.
        Scene ggx = lit;
        ggx.model = LightingModel::Ggx;
        const auto g = timeInterleaved(renderer, {{ggx, specialised()}, {lit, specialised()}}, 800, 600, plan);
        m.ggx_ms = g[0].median_ms;
        m.blinn_phong_ms = g[1].median_ms;
        m.ratio8 = pairedRatio(g[0], g[1]);
        renderer.options() = specialised();
        measureReadBack(renderer, lit, plan, m);
        m.texture = measureTexturedPhong(renderer, plan);
        m.ratio7 = m.texture.ratio;
        m.ratio7_trilinear16 = m.texture.trilinear16_ratio;

        // 6. 256 spheres of 8x16 (256 triangles each) against one of 128x256 (65536 triangles), the same
        // pixels and the same triangle count: what remains is the cost of an object. 24 of 26x52 between.
        const Scene one = manySpheres(1, 128);
        const Scene twenty_four = manySpheres(24, 26);
        const Scene many_objects = manySpheres(256, 8);
        const auto x = timeInterleaved(renderer, {{many_objects, specialised()}, {one, specialised()},
                                                  {twenty_four, specialised()}}, width, height, plan);
        m.many_objects_ms = x[0].median_ms;
        m.one_ms = x[1].median_ms;
        m.twenty_four_ms = x[2].median_ms;
        m.ratio6 = pairedRatio(x[0], x[1]);
        m.chart_ms = timeFrames(renderer, {materialChart(), specialised()}, 1280, 720, plan).median_ms;

        // Not a target: what skipping back faces saves (face_culling.h), on the grid's 4-light scene.
        for (int i = 0; i < 2; ++i) {
            GridConfig c;
            c.lights = 4;
            c.shading = i == 0 ? ShadingModel::Phong : ShadingModel::Gouraud;
            c.sphere_detail = i == 0 ? 32 : 128;
            const Scene sphere = gridScene(c);
            RenderOptions two_sided = specialised();
            two_sided.cull_back_faces = false;
            const auto w = timeInterleaved(renderer, {{sphere, specialised()}, {sphere, two_sided}}, width, height, plan);
            m.faces_culled_ms[i] = w[0].median_ms;
            m.faces_drawn_ms[i] = w[1].median_ms;
            m.faces_ratio[i] = pairedRatio(w[1], w[0]);
        }
    }
    {
        // 4. A fresh renderer, so every key below is new to its program cache. The key differs per run
        // (one more directional light each time) so Mesa's on-disk shader cache, when enabled, has not
        // seen it in this process either (it may have in an earlier process: see docs/performance.md).
        Renderer renderer;
        renderer.options() = specialised();
        Scene s = singleLightScene(true, true);
        s.model = LightingModel::Phong;
        s.options.specular_approx = SpecularApprox::Schlick;
        for (int i = 0; i <= run; ++i) {
            Light fill;
            fill.type = LightType::Directional;
            fill.direction = {0.3 * i, -1.0, -0.5};
            fill.color = {0.05, 0.05, 0.05};
            s.lights.push_back(fill);
        }
        // The time of one call; a draw() is timed to the end of its rendering (Renderer::finish).
        const auto timedMs = [](auto&& work) {
            const auto start = Clock::now();
            work();
            return msSince(start);
        };
        const Viewport window{0, 0, GlContext::kDefaultBufferSize, GlContext::kDefaultBufferSize};
        const auto drawMs = [&](const Scene& scene) {
            return timedMs([&] {
                renderer.draw(scene, window);
                Renderer::finish();
            });
        };
        m.first_frame_ms = timedMs([&] { renderer.renderOffscreen(s, width, height); });
        m.compile_ms = renderer.stats().last_compile_ms;
        const std::uint64_t compiles_before_hits = renderer.stats().programs_compiled;
        const FrameTiming hits = timeFrames(renderer, {s, specialised()}, width, height, plan);
        m.hit_compiles = renderer.stats().programs_compiled - compiles_before_hits;
        m.hit_frames = hits.frames + plan.warmup + 1;
        m.steady_ms = hits.median_ms;

        // Compile ahead as the explorer does when idle, then switch to neighbours: the other lighting
        // model in renderOffscreen, flat shading in draw() into the bound framebuffer (here the headless
        // context's default one, in the explorer its window). Before that, a key nobody compiled ahead (Gouraud
        // shading) drawn with draw() for comparison.
        Scene cold = s;
        cold.shading = ShadingModel::Gouraud;
        m.first_draw_cold_ms = drawMs(cold);
        const PrecompileStats pre = renderer.precompile(s, 1000);
        m.precompile_call_ms = pre.ms;
        m.precompiled = pre.compiled;
        const std::uint64_t compiles_before_neighbours = renderer.stats().programs_compiled;
        Scene neighbour = s;
        neighbour.model = LightingModel::BlinnPhong;
        m.first_after_precompile_ms = timedMs([&] { renderer.renderOffscreen(neighbour, width, height); });
        Scene flat_neighbour = s;
        flat_neighbour.shading = ShadingModel::Flat;
        m.first_draw_after_precompile_ms = drawMs(flat_neighbour);
        m.steady_draw_ms = drawMs(flat_neighbour);
        if (renderer.stats().programs_compiled != compiles_before_neighbours)
            std::printf("  (unexpected: a precompiled neighbour compiled at its first frame)\n");
    }
    return m;
}

void printRun(const Measured& m, int run, int width, int height) {
    std::printf("run %d\n", run + 1);
    std::printf("  1. %dx%d, Phong shading, 1 point light, A = 1, k_s = 0: generic %.3f ms, specialised %.3f ms"
                " -> %.2fx (constant-colour floor %.3f ms)\n",
                width, height, m.generic_ms, m.specialised_ms, m.ratio1, m.floor1_ms);
    std::printf("  2. %dx%d, 64 point lights (%d drawn, %d culled): %.3f ms; only the 4 near ones: %.3f ms -> %.3fx\n",
                width, height, m.many_drawn, m.many_culled, m.many_ms, m.four_ms, m.ratio2);
    std::printf("  3. 800x600, Phong shading, 1 attenuated Blinn-Phong light: %.3f ms; constant colour: %.3f ms"
                " -> %.2fx\n",
                m.lit_ms, m.constant_ms, m.ratio3);
    std::printf("  8. 800x600, Phong shading, 1 attenuated light: GGX %.3f ms, Blinn-Phong %.3f ms -> %.3fx\n",
                m.ggx_ms, m.blinn_phong_ms, m.ratio8);
    std::printf("  4. new key: first frame %.2f ms (compile + link %.2f ms, the rest is llvmpipe's JIT and the "
                "draw; a steady frame takes %.3f ms); %d cache-hit frames compiled %llu programs\n"
                "     draw() of a key not compiled ahead (16x16 default framebuffer): first frame %.2f ms\n"
                "     precompile of the neighbours: %d programs in %.1f ms; then first frame of a precompiled "
                "neighbour: renderOffscreen %.3f ms, draw() %.3f ms (its second draw() %.3f ms)\n",
                m.first_frame_ms, m.compile_ms, m.steady_ms, m.hit_frames, static_cast<unsigned long long>(m.hit_compiles),
                m.first_draw_cold_ms, m.precompiled, m.precompile_call_ms, m.first_after_precompile_ms,
                m.first_draw_after_precompile_ms, m.steady_draw_ms);
    std::printf("  5. 800x600, the scene of 3: renderImage into a reused Image %.3f ms, renderOffscreen %.3f ms "
                "-> %.3fx\n",
                m.image_ms, m.offscreen_ms, m.ratio5);
    std::printf("  6. %dx%d, spheres covering the same pixels with the same 65536 triangles: 1 sphere %.3f ms, 24 "
                "%.3f ms, 256 %.3f ms -> %.2fx; overhead per object %.4f ms (24), %.4f ms (256)\n"
                "     (not a target) the material chart (28 spheres of 32x64), 1280x720: %.3f ms per frame\n",
                width, height, m.one_ms, m.twenty_four_ms, m.many_objects_ms, m.ratio6,
                (m.twenty_four_ms - m.one_ms) / 23.0, (m.many_objects_ms - m.one_ms) / 255.0, m.chart_ms);
    std::printf("  7. 800x600, Phong, 1 attenuated Blinn-Phong light, diffuse + specular map (256x256, no filter named: "
                "the default, %s): %.3f ms; untextured %.3f ms -> %.3fx\n"
                "     (not a target) the same maps trilinear, anisotropy 16 (a GPU's default) %.3f ms -> %.3fx; linear "
                "%.3f ms, nearest %.3f ms; trilinear with anisotropy 4 %.3f ms, off %.3f ms\n",
                toString(m.texture.default_filter), m.texture.textured_ms, m.texture.untextured_ms, m.ratio7,
                m.texture.trilinear16_ms, m.ratio7_trilinear16, m.texture.linear_ms, m.texture.nearest_ms,
                m.texture.anisotropy4_ms, m.texture.anisotropy1_ms);
    std::printf("     (not a target) back faces culled vs drawn, 4 lights: Phong 32x64 %.3f vs %.3f ms (%.2fx), "
                "Gouraud 128x256 %.3f vs %.3f ms (%.2fx)\n",
                m.faces_culled_ms[0], m.faces_drawn_ms[0], m.faces_ratio[0], m.faces_culled_ms[1], m.faces_drawn_ms[1],
                m.faces_ratio[1]);
    std::fflush(stdout);
}

struct Range {
    double lo, median, hi;
};
Range rangeOf(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    const double median = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return {v.front(), median, v.back()};
}

}  // namespace

int runTargets(int width, int height, int repeats) {
    const char* cache = std::getenv("MESA_SHADER_CACHE_DISABLE");
    std::printf("shadelab-bench targets (%dx%d; target 3 at 800x600) on %s\n%s; Mesa shader disk cache %s\n"
                "Each ratio: the two contenders are timed frame by frame in turn (>= 40 frames and 1 s each); the\n"
                "ratio is the median over those rounds of (frame of A / next frame of B); the ms are medians.\n\n",
                width, height, Renderer::glRendererString().c_str(), llvmpipeThreadsNote().c_str(),
                cache ? (std::string("MESA_SHADER_CACHE_DISABLE=") + cache).c_str() : "as configured (enabled by default)");
    std::vector<Measured> runs;
    for (int run = 0; run < repeats; ++run) {
        runs.push_back(measureOnce(width, height, run));
        printRun(runs.back(), run, width, height);
    }
    auto collect = [&](double Measured::*field) {
        std::vector<double> v;
        for (const Measured& m : runs) v.push_back(m.*field);
        return rangeOf(v);
    };
    struct Row {
        const char* what;
        Range range;
        double target;
        bool higher_is_better;
        bool is_target = true;  // false: printed beside a target for comparison, never "MISSED"
    };
    std::uint64_t hit_compiles = 0;
    for (const Measured& m : runs) hit_compiles += m.hit_compiles;
    const Row rows[] = {
        {"1. generic / specialised (1 light, A = 1, k_s = 0)", collect(&Measured::ratio1), 3.0, true},
        {"2. 64 lights (4 reach) / only those 4", collect(&Measured::ratio2), 1.2, false},
        {"3. Phong 1 light / constant colour (800x600)", collect(&Measured::ratio3), 2.0, false},
        {"4. programs compiled during cache hits", {double(hit_compiles), double(hit_compiles), double(hit_compiles)}, 0.0,
         false},
        {"5. renderImage / renderOffscreen (800x600)", collect(&Measured::ratio5), 1.15, false},
        {"6. 256 small spheres / 1 big sphere (same pixels)", collect(&Measured::ratio6), 2.0, false},
        {"7. textured Phong / untextured (800x600)", collect(&Measured::ratio7), 1.3, false},
        {"   the same, trilinear + anisotropy 16 (not a target)", collect(&Measured::ratio7_trilinear16), 1.3, false,
         false},
        {"8. GGX / Blinn-Phong (800x600, Phong shading, 1 light)", collect(&Measured::ratio8), 1.3, false},
    };
    std::printf("\n%-52s %8s %18s %10s %s\n", "target", "median", "range", "target", "");
    bool all = true;
    for (const Row& r : rows) {
        const bool met = r.higher_is_better ? r.range.median >= r.target : r.range.median <= r.target;
        char range[64];
        std::snprintf(range, sizeof range, "%.2f - %.2f", r.range.lo, r.range.hi);
        std::printf("%-52s %8.2f %18s %s%8.2f  %s\n", r.what, r.range.median, range, r.higher_is_better ? ">=" : "<=",
                    r.target, !r.is_target ? "" : met ? "met" : "MISSED");
        all = all && (met || !r.is_target);
    }
    const Range compile = collect(&Measured::compile_ms);
    const Range first = collect(&Measured::first_frame_ms);
    const Range after = collect(&Measured::first_after_precompile_ms);
    const Range steady = collect(&Measured::steady_ms);
    const Range cold_draw = collect(&Measured::first_draw_cold_ms);
    const Range warm_draw = collect(&Measured::first_draw_after_precompile_ms);
    std::printf("   first use of a new key (%dx%d offscreen): compile + link %.1f ms (%.1f - %.1f), first frame %.1f ms "
                "(%.1f - %.1f), steady frame %.2f ms;\n"
                "   after precompile, first frame of a neighbour: offscreen %.2f ms (%.2f - %.2f), draw() %.2f ms "
                "(%.2f - %.2f; %.2f ms without precompile)\n",
                width, height, compile.median, compile.lo, compile.hi, first.median, first.lo, first.hi, steady.median,
                after.median, after.lo, after.hi, warm_draw.median, warm_draw.lo, warm_draw.hi, cold_draw.median);
    return all ? 0 : 3;
}

}  // namespace shadelab::bench
