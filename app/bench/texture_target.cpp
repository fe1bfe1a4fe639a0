// texture_target.cpp — the textured Phong frame against the untextured one (texture_target.h).
#include "bench/texture_target.h"

#include "bench/bench_grid.h"
#include "shadelab/image.h"

#include <filesystem>
#include <string>
#include <unistd.h>

namespace shadelab::bench {
namespace {

// A 256x256 checker with a grain, so filtering has real work (no constant regions the cache hides).
std::filesystem::path writeBenchTexture() {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("shadelab-bench-textures-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    Image image;
    image.width = image.height = 256;
    image.pixels.resize(256 * 256);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            const float checker = ((x / 32 + y / 32) % 2 == 0) ? 0.8f : 0.3f;
            const float grain = static_cast<float>((x * 7 + y * 13) % 17) / 170.0f;
            image.at(x, y) = {checker + grain, checker * 0.7f + grain, checker * 0.4f, 1.0f};
        }
    const std::filesystem::path file = dir / "bench-map.png";
    writePng(image, file);
    return file;
}

}  // namespace

TextureTiming measureTexturedPhong(Renderer& renderer, const TimingPlan& plan) {
    const std::filesystem::path file = writeBenchTexture();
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
    std::filesystem::remove_all(file.parent_path());
    return {t[0].median_ms, t[1].median_ms, pairedRatio(t[0], t[1]), t[2].median_ms, t[3].median_ms,
            t[4].median_ms, t[5].median_ms};
}

}  // namespace shadelab::bench
