// bench_grid.h — the configurations shadelab-bench measures, and the scene each one renders.
#pragma once

#include "shadelab/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::bench {

struct GridConfig {
    ShadingModel shading = ShadingModel::Phong;
    int sphere_detail = 32;  // UV sphere: detail stacks x 2*detail slices
    LightingModel model = LightingModel::BlinnPhong;
    int lights = 1;          // total point lights; half of them (rounded down) sit out of reach
    bool specialize = true;
    bool cull = true;
    SpecularApprox approx = SpecularApprox::Pow;
    // Spheres drawn: 1 is the sphere of radius 1; n > 1 spheres of radius 1/sqrt(n) in a grid, so they
    // cover about the same pixels as the one (each with sphere_detail, the same material).
    int objects = 1;
    // Texture maps on every sphere: a 256x256 diffuse and specular map (benchTextureFile), uv scale 4 x 2,
    // repeat, with `filter`. Off: no maps (the filter is then unused).
    bool textures = false;
    Filter filter = Filter::Trilinear;

    std::string name() const;
};

// The benchmark scene for a configuration: a white-plastic-ish UV sphere of radius 1 at the origin,
// seen from (0, 0, 3.2), shininess 64, ceil(lights/2) attenuated point lights on a ring near the
// object and floor(lights/2) attenuated point lights 2000 units away (they cannot reach the object:
// culling leaves them out of the program). With config.objects > 1 the one sphere becomes that many
// smaller ones (see GridConfig::objects). With config.textures every sphere gets the bench's maps.
Scene gridScene(const GridConfig& config);
// The bench's 256x256 texture (a checker with a grain, so filtering has real work), written once per
// process to a temporary folder on first use and removed at exit: the bench needs no files of its own.
const std::filesystem::path& benchTextureFile();
// The transforms of `count` spheres of radius 1/sqrt(count) in a near-square grid centred at the
// origin (spacing 2.2 radii), covering about the pixels of one sphere of radius 1.
std::vector<Transform> sphereGrid(int count);

// The full grid (every combination: 3 shadings x 5 tessellations x 2 models x 3 light counts x
// specialised/generic x culling on/off x 3 specular approximations = 1080, plus 24 and 256 spheres for
// every shading and light count, plus textures on with each filter for every shading, 1 and 4 lights)
// and the sampled subsets that run by default and with --quick (CI). docs/performance.md gives their run times.
std::vector<GridConfig> fullGrid();
std::vector<GridConfig> sampledGrid();  // the documented default run
std::vector<GridConfig> quickGrid();    // CI: under a minute

}  // namespace shadelab::bench
