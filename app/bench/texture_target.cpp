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
    Scene textured = plain;
    Material& m = textured.objects[0].material;
    m.diffuse_map = TextureMap{file.string(), {4.0, 2.0}, {0.0, 0.0}, Wrap::Repeat, Filter::Trilinear};
    m.specular_map = TextureMap{file.string(), {4.0, 2.0}, {0.0, 0.0}, Wrap::Repeat, Filter::Trilinear};
    Scene linear = textured;
    linear.objects[0].material.diffuse_map->filter = linear.objects[0].material.specular_map->filter = Filter::Linear;
    Scene nearest = textured;
    nearest.objects[0].material.diffuse_map->filter = nearest.objects[0].material.specular_map->filter = Filter::Nearest;
    RenderOptions options;
    RenderOptions four = options;
    four.max_anisotropy = 4.0f;
    RenderOptions off = options;
    off.max_anisotropy = 1.0f;
    const auto t = timeInterleaved(renderer,
                                   {{textured, options}, {plain, options}, {linear, options}, {nearest, options},
                                    {textured, four}, {textured, off}},
                                   800, 600, plan);
    return {t[0].median_ms, t[1].median_ms, pairedRatio(t[0], t[1]), t[2].median_ms, t[3].median_ms,
            t[4].median_ms, t[5].median_ms};
}

}  // namespace shadelab::bench
