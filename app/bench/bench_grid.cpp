// bench_grid.cpp — the benchmark scene and the grids of configurations (bench_grid.h).
#include "bench/bench_grid.h"

#include "shadelab/image.h"
#include "shadelab/lighting_models.h"

#include <cmath>
#include <unistd.h>

namespace shadelab::bench {

std::string GridConfig::name() const {
    std::string n = std::string(toString(shading)) + " " + std::to_string(sphere_detail) + "x" +
                    std::to_string(2 * sphere_detail) + " " + toString(model) + " L" + std::to_string(lights) +
                    (specialize ? " spec" : " generic") + (cull ? " cull" : " nocull") + " " + toString(approx);
    if (objects > 1) n += " O" + std::to_string(objects);
    if (textures) n += std::string(" tex-") + toString(filter);
    return n;
}

Scene gridScene(const GridConfig& c) {
    Scene s;
    s.name = c.name();
    s.shading = c.shading;
    s.model = c.model;
    s.options.specular_approx = c.approx;
    s.objects[0].mesh = {MeshShape::Sphere, c.sphere_detail, {}};
    s.objects[0].material.ambient = {0.1, 0.1, 0.12};
    s.objects[0].material.diffuse = {0.55, 0.5, 0.45};
    s.objects[0].material.specular = {0.5, 0.5, 0.5};
    s.objects[0].material.shininess = 64.0;
    if (c.textures) {
        Material& m = s.objects[0].material;
        const std::string file = benchTextureFile().string();
        m.diffuse_map = TextureMap{file, {4.0, 2.0}, {0.0, 0.0}, Wrap::Repeat, c.filter};
        m.specular_map = TextureMap{file, {4.0, 2.0}, {0.0, 0.0}, Wrap::Repeat, c.filter};
    }
    if (c.objects > 1) {
        const Object sphere = s.objects[0];
        s.objects.clear();
        for (const Transform& t : sphereGrid(c.objects)) {
            s.objects.push_back(sphere);
            s.objects.back().transform = t;
        }
    }
    s.ambient_light = {0.2, 0.2, 0.2};
    s.camera.eye = {0.0, 0.0, 3.2};
    s.background = {0.0, 0.0, 0.0};
    const int near_lights = (c.lights + 1) / 2;
    const int far_lights = c.lights / 2;
    const double pi = std::acos(-1.0);
    for (int i = 0; i < near_lights; ++i) {
        Light l;
        l.type = LightType::Point;
        const double angle = 2.0 * pi * (i + 0.25) / near_lights;
        l.position = {3.0 * std::cos(angle), 1.5 + 0.3 * i, 3.0 * std::sin(angle) + 1.0};
        l.color = Vec3{1.6, 1.5, 1.4} / double(near_lights);
        l.attenuation = {1.0, 0.09, 0.032};  // the classic range-50 triple
        s.lights.push_back(l);
    }
    for (int i = 0; i < far_lights; ++i) {
        Light l;
        l.type = LightType::Point;
        const double angle = 2.0 * pi * i / std::max(far_lights, 1);
        l.position = {2000.0 * std::cos(angle), 5.0, 2000.0 * std::sin(angle)};
        l.color = {1.0, 1.0, 1.0};
        // At d = 1999, A = 128053: each adds at most 8.2e-6 to a channel, 60 of them 4.9e-4, below the
        // culling budget of 1/510 (light_culling.h), so culling leaves them all out.
        l.attenuation = {1.0, 0.09, 0.032};
        s.lights.push_back(l);
    }
    return s;
}

namespace {

// Removes the texture's folder when the process ends.
struct BenchTexture {
    std::filesystem::path file;
    BenchTexture() {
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
        file = dir / "bench-map.png";
        writePng(image, file);
    }
    ~BenchTexture() {
        std::error_code ignored;  // a folder that is already gone is fine
        std::filesystem::remove_all(file.parent_path(), ignored);
    }
    BenchTexture(const BenchTexture&) = delete;
    BenchTexture& operator=(const BenchTexture&) = delete;
};

}  // namespace

const std::filesystem::path& benchTextureFile() {
    static const BenchTexture texture;
    return texture.file;
}

std::vector<Transform> sphereGrid(int count) {
    const double radius = 1.0 / std::sqrt(double(count));
    const int columns = static_cast<int>(std::ceil(std::sqrt(double(count))));
    const int rows = (count + columns - 1) / columns;
    const double spacing = 2.2 * radius;
    std::vector<Transform> grid;
    for (int i = 0; i < count; ++i) {
        Transform t;
        const int column = i % columns, row = i / columns;
        t.translate = {(column - 0.5 * (columns - 1)) * spacing, (0.5 * (rows - 1) - row) * spacing, 0.0};
        t.scale = Vec3{radius};
        grid.push_back(t);
    }
    return grid;
}

// The object counts measured: per shading and light count, on the 16x32 sphere.
void addObjectCounts(std::vector<GridConfig>& grid) {
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (int lights : {1, 4, 16})
            for (int objects : {24, 256}) {
                // The one-object row of the same configuration is in the grid already (16x32).
                GridConfig c{shading, 16, LightingModel::BlinnPhong, lights, true, true, SpecularApprox::Pow};
                c.objects = objects;
                grid.push_back(c);
            }
}

// Textures on, with each filter, per shading and light count, on the 32x64 sphere. The untextured
// row of the same configuration is in every grid that calls this.
void addTextures(std::vector<GridConfig>& grid, std::initializer_list<ShadingModel> shadings,
                 std::initializer_list<int> light_counts) {
    for (ShadingModel shading : shadings)
        for (int lights : light_counts)
            for (Filter filter : {Filter::Nearest, Filter::Linear, Filter::Trilinear}) {
                GridConfig c{shading, 32, LightingModel::BlinnPhong, lights, true, true, SpecularApprox::Pow};
                c.textures = true;
                c.filter = filter;
                grid.push_back(c);
            }
}

std::vector<GridConfig> fullGrid() {
    std::vector<GridConfig> grid;
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (int detail : {8, 16, 32, 64, 128})
            for (LightingModel model : lightingModelIds())
                for (int lights : {1, 4, 16})
                    for (bool specialize : {true, false})
                        for (bool cull : {true, false})
                            for (SpecularApprox approx :
                                 {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian})
                                grid.push_back({shading, detail, model, lights, specialize, cull, approx});
    addObjectCounts(grid);
    addTextures(grid, {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}, {1, 4});
    return grid;
}

std::vector<GridConfig> sampledGrid() {
    // Every shading x tessellation x model x light count with the default program (specialised, culled,
    // exact pow); then, on two representative meshes, every program/culling/approximation choice.
    std::vector<GridConfig> grid;
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (int detail : {8, 16, 32, 64, 128})
            for (LightingModel model : lightingModelIds())
                for (int lights : {1, 4, 16}) grid.push_back({shading, detail, model, lights, true, true, SpecularApprox::Pow});
    for (ShadingModel shading : {ShadingModel::Gouraud, ShadingModel::Phong})
        for (int detail : {16, 64})
            for (int lights : {1, 4, 16})
                for (bool specialize : {true, false})
                    for (bool cull : {true, false})
                        for (SpecularApprox approx :
                             {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian}) {
                            if (specialize && cull && approx == SpecularApprox::Pow) continue;  // already above
                            grid.push_back({shading, detail, LightingModel::BlinnPhong, lights, specialize, cull, approx});
                        }
    addObjectCounts(grid);
    addTextures(grid, {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}, {1, 4});
    return grid;
}

std::vector<GridConfig> quickGrid() {
    std::vector<GridConfig> grid;
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (int detail : {8, 32, 128}) grid.push_back({shading, detail, LightingModel::BlinnPhong, 4, true, true, SpecularApprox::Pow});
    for (bool specialize : {true, false})
        for (bool cull : {true, false})
            grid.push_back({ShadingModel::Phong, 32, LightingModel::Phong, 16, specialize, cull, SpecularApprox::Pow});
    for (SpecularApprox approx : {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian})
        grid.push_back({ShadingModel::Phong, 64, LightingModel::BlinnPhong, 1, true, true, approx});
    for (int objects : {1, 24, 256}) {
        GridConfig c{ShadingModel::Phong, 16, LightingModel::BlinnPhong, 4, true, true, SpecularApprox::Pow};
        c.objects = objects;
        grid.push_back(c);
    }
    // Next to the quick grid's Phong 32x64 row with 4 lights.
    addTextures(grid, {ShadingModel::Phong}, {4});
    return grid;
}

}  // namespace shadelab::bench
