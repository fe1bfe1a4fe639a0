// texture_target.cpp — the textured Phong frame against the untextured one (texture_target.h).
#include "bench/texture_target.h"

#include "bench/bench_grid.h"

#include <filesystem>

namespace shadelab::bench {

TextureTiming measureTexturedPhong(Renderer& renderer, const TimingPlan& plan) {
    const std::filesystem::path& file = benchTextureFile();
    GridConfig c;
    c.lights = 1;
    Scene plain = gridScene(c);
    plain.lights[0].attenuation = Attenuation{1.0, 0.09, 0.032};
    // The maps as a preset without "filter" gives them: the renderer's default decides.
    Scene textured = plain;
    Material& m = textured.objects[0].material;
    m.diffuse_map = TextureMap{file.string(), {4.0, 2.0}, {0.0, 0.0}, Wrap::Repeat};
    m.specular_map = m.diffuse_map;
    const auto naming = [&](Filter filter) {
        Scene scene = textured;
        scene.objects[0].material.diffuse_map->filter = scene.objects[0].material.specular_map->filter = filter;
        return scene;
    };
    const Scene trilinear = naming(Filter::Trilinear);
    RenderOptions options;
    RenderOptions four = options;
    four.max_anisotropy = 4.0f;
    RenderOptions off = options;
    off.max_anisotropy = 1.0f;
    const auto t = timeInterleaved(renderer,
                                   {{textured, options}, {plain, options}, {trilinear, options},
                                    {naming(Filter::Linear), options}, {naming(Filter::Nearest), options},
                                    {trilinear, four}, {trilinear, off}},
                                   800, 600, plan);
    TextureTiming timing;
    timing.default_filter = renderer.defaultFilter();
    timing.textured_ms = t[0].median_ms;
    timing.untextured_ms = t[1].median_ms;
    timing.ratio = pairedRatio(t[0], t[1]);
    timing.trilinear16_ms = t[2].median_ms;
    timing.trilinear16_ratio = pairedRatio(t[2], t[1]);
    timing.linear_ms = t[3].median_ms;
    timing.nearest_ms = t[4].median_ms;
    timing.anisotropy4_ms = t[5].median_ms;
    timing.anisotropy1_ms = t[6].median_ms;
    return timing;
}

}  // namespace shadelab::bench
