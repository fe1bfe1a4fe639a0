// Textured objects against the CPU reference, per pixel (gl tier): renderDebug reads back the
// interpolated uv beside the position and normal, the reference samples the same map in double
// (texture_reference.h) and lights the point; every convention, lighting model and light kind, Phong shading, with
// linear filtering (no mipmaps) and, separately, nearest.
#include "shadelab/gl_api.h"
#include "shadelab/gl_objects.h"
#include "shadelab/image.h"
#include "shadelab/lighting_models.h"
#include "shadelab/srgb.h"
#include "shadelab/preset.h"
#include "shadelab/reference.h"
#include "shadelab/renderer.h"
#include "shadelab/texture_reference.h"
#include "gl_test.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace shadelab {
namespace {

const std::filesystem::path kTextures = std::filesystem::path(SHADELAB_EXAMPLES_DIR) / "textures";
constexpr int kWidth = 160;
constexpr int kHeight = 120;

class GlTextureReference : public GlTest {
protected:
    struct Result {
        double max_error = 0.0;
        std::size_t compared = 0;
        std::size_t skipped = 0;  // nearest: st within 1e-3 texel of a texel border
    };

    // A crate-mapped sphere and a wood-mapped floor under a point, a spot and a directional light.
    static Scene texturedScene(Filter filter, Convention convention) {
        Scene scene;
        scene.shading = ShadingModel::Phong;
        scene.options.convention = convention;
        scene.ambient_light = {0.2, 0.2, 0.2};
        Light point;
        point.position = {1.5, 2.0, 2.5};
        point.attenuation = {1.0, 0.05, 0.01};
        point.ambient = {0.1, 0.1, 0.1};
        Light spot;
        spot.type = LightType::Spot;
        spot.position = {-1.0, 2.5, 1.0};
        spot.direction = {0.4, -1.0, -0.4};
        spot.cutoff_deg = 40.0;
        spot.exponent = 4.0;
        spot.soft_edge_deg = 5.0;
        Light sun;
        sun.type = LightType::Directional;
        sun.direction = {-0.3, -1.0, -0.6};
        sun.color = {0.4, 0.4, 0.4};
        scene.lights = {point, spot, sun};
        Object sphere;
        sphere.mesh.shape = MeshShape::Sphere;
        sphere.material.specular = {0.8, 0.8, 0.8};
        sphere.material.diffuse_map = TextureMap{"crate-diffuse.png", {1.0, 1.0}, {0.0, 0.0}, Wrap::Repeat, filter};
        sphere.material.specular_map = TextureMap{"crate-specular.png", {2.0, 1.0}, {0.25, 0.0}, Wrap::Mirror, filter};
        sphere.transform.translate = {0.0, 0.3, 0.0};
        Object floor;
        floor.mesh.shape = MeshShape::Plane;
        floor.mesh.detail = 8;
        floor.material.diffuse_map = TextureMap{"wood-floor.png", {3.0, 2.0}, {0.1, 0.0}, Wrap::Repeat, filter};
        floor.transform.translate = {0.0, -0.8, 0.0};
        floor.transform.scale = {3.0, 1.0, 2.0};
        scene.objects = {sphere, floor};
        scene.camera.eye = {0.3, 1.2, 3.6};
        return scene;
    }

    static Result compare(const Scene& scene, Filter filter) {
        ResolvedObjs resolved;
        resolved.texture_dir = kTextures;
        Renderer renderer;
        const DebugImages images = renderer.renderDebug({scene, resolved}, kWidth, kHeight);
        std::vector<MaterialMaps> maps;
        for (const Object& object : scene.objects) maps.push_back(loadMaterialMaps(object.material, resolved));
        Result result;
        for (std::size_t i = 0; i < images.color.pixels.size(); ++i) {
            const glm::vec4 polygon = images.polygon.pixels[i];
            if (polygon.y == 0.0f) continue;
            const std::size_t object = static_cast<std::size_t>(polygon.y) - 1;
            const Material& material = scene.objects[object].material;
            EXPECT_EQ(images.uv.pixels[i].w, 1.0f) << "a textured object writes its uv";
            const glm::dvec2 uv(images.uv.pixels[i].x, images.uv.pixels[i].y);
            if (filter == Filter::Nearest) {
                // A point on a texel border may round to either texel: not a filtering difference.
                bool near_border = false;
                for (const auto* map : {&material.diffuse_map, &material.specular_map}) {
                    if (!*map) continue;
                    const glm::dvec2 st = transformUv(**map, uv) * 256.0;
                    near_border |= std::abs(st.x - std::round(st.x)) < 1e-3 || std::abs(st.y - std::round(st.y)) < 1e-3;
                }
                if (near_border) {
                    ++result.skipped;
                    continue;
                }
            }
            const Vec3 relative(images.relative_position.pixels[i]);
            const Vec3 position = relative + scene.camera.eye;
            const Vec3 normal(images.normal.pixels[i]);
            const Vec3 expected =
                shadeReference(scene, materialAt(material, maps[object], uv), position, normal, scene.camera.eye).color;
            const Vec3 actual(images.color.pixels[i]);
            for (int c = 0; c < 3; ++c) result.max_error = std::max(result.max_error, std::abs(actual[c] - expected[c]));
            ++result.compared;
        }
        return result;
    }

    // max |b - texel a| over the pixels `a` covers, and how many it covers.
    static std::pair<double, std::size_t> maxScaledDifference(const Scene& a_scene, const Scene& b_scene, double texel) {
        Renderer renderer;
        const Image a = renderer.renderImage(a_scene, kWidth, kHeight);
        const Image b = renderer.renderImage(b_scene, kWidth, kHeight);
        double max_error = 0.0;
        std::size_t covered = 0;
        for (std::size_t i = 0; i < a.pixels.size(); ++i) {
            if (a.pixels[i].w == 0.0f) continue;
            ++covered;
            for (int c = 0; c < 3; ++c)
                max_error = std::max(max_error, std::abs(double(b.pixels[i][c]) - texel * a.pixels[i][c]));
        }
        return {max_error, covered};
    }
};


TEST_F(GlTextureReference, LinearFilteringWithoutMipmapsMatchesPerPixel) {
    for (Convention convention : {Convention::Lecture, Convention::OpenGL, Convention::LearnOpenGL}) {
        for (const LightingModelInfo& info : lightingModels()) {
            const LightingModel model = info.id;
            Scene scene = texturedScene(Filter::Linear, convention);
            scene.model = model;
            const Result r = compare(scene, Filter::Linear);
            std::cout << "[ measured ] linear, " << toString(convention) << ", " << toString(model)
                      << ": max |GPU - reference| = " << r.max_error << " over " << r.compared << " pixels\n";
            EXPECT_GT(r.compared, 4000u);
            EXPECT_LE(r.max_error, 1e-4) << toString(convention) << " " << toString(model);
        }
    }
}

TEST_F(GlTextureReference, NearestFilteringMatchesPerPixel) {
    for (Convention convention : {Convention::Lecture, Convention::OpenGL, Convention::LearnOpenGL}) {
        const Scene scene = texturedScene(Filter::Nearest, convention);
        const Result r = compare(scene, Filter::Nearest);
        std::cout << "[ measured ] nearest, " << toString(convention) << ": max |GPU - reference| = " << r.max_error
                  << " over " << r.compared << " pixels (" << r.skipped << " on a texel border skipped)\n";
        EXPECT_GT(r.compared, 4000u);
        EXPECT_LE(r.max_error, 1e-4) << toString(convention);
    }
}

// A file of one grey level everywhere: the texel is that level decoded (sRGB for a colour map).
std::filesystem::path writeGreyPng(const std::string& name, float linear_level) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
    Image image;
    image.width = image.height = 8;
    image.pixels.assign(64, glm::vec4(linear_level, linear_level, linear_level, 1.0f));
    writePng(image, file);
    return file;
}

// Gouraud and flat light per vertex (per polygon) and apply the texel per pixel: with a constant
// texel d on the diffuse map and no specular, the textured colour is d times the untextured one; with
// a constant specular texel s and no ambient or diffuse, s times it; with white maps, the same.
TEST_F(GlTextureReference, GouraudAndFlatScaleTheirTwoPartsByTheTexels) {
    const float level = 128.0f / 255.0f;
    const std::filesystem::path grey = writeGreyPng("shadelab-grey-map.png", level);
    const double srgb_texel = srgbDecode(128.0 / 255.0);
    const double linear_texel = 128.0 / 255.0;
    for (ShadingModel shading : {ShadingModel::Gouraud, ShadingModel::Flat}) {
        for (int part = 0; part < 2; ++part) {
            Scene plain = texturedScene(Filter::Linear, Convention::Lecture);
            plain.shading = shading;
            plain.objects.resize(1);  // the sphere
            Material& m = plain.objects[0].material;
            m.diffuse_map.reset();
            m.specular_map.reset();
            if (part == 0) m.specular = {0.0, 0.0, 0.0};
            if (part == 1) m.ambient = m.diffuse = {0.0, 0.0, 0.0};
            Scene textured = plain;
            Material& t = textured.objects[0].material;
            (part == 0 ? t.diffuse_map : t.specular_map) = TextureMap{grey.string(), {1.0, 1.0}, {0.0, 0.0}, Wrap::Repeat, Filter::Linear};
            const double texel = part == 0 ? srgb_texel : linear_texel;
            const auto [max_error, covered] = maxScaledDifference(plain, textured, texel);
            std::cout << "[ measured ] " << toString(shading) << (part == 0 ? ", diffuse map" : ", specular map")
                      << ": max |textured - texel x untextured| = " << max_error << "\n";
            EXPECT_GT(covered, 2000u);
            EXPECT_LE(max_error, 1e-5) << toString(shading) << " part " << part;
        }
    }
    std::filesystem::remove(grey);
}

// Under a microfacet model the specular texel S scales F0 (docs/textures.md), also where Gouraud and
// flat light per vertex: a constant specular map S renders as the untextured object with k_s' = S k_s
// (and differs from S times the untextured render, F's (1 - v.h)^5 part being left unscaled).
TEST_F(GlTextureReference, GouraudAndFlatScaleMicrofacetF0ByTheSpecularTexel) {
    const float level = 128.0f / 255.0f;
    const std::filesystem::path grey = writeGreyPng("shadelab-grey-f0-map.png", level);
    const double texel = 128.0 / 255.0;
    for (LightingModel model : {LightingModel::CookTorrance, LightingModel::Ggx}) {
        for (ShadingModel shading : {ShadingModel::Gouraud, ShadingModel::Flat}) {
            Scene scaled = texturedScene(Filter::Linear, Convention::Lecture);
            scaled.model = model;
            scaled.shading = shading;
            scaled.objects.resize(1);  // the sphere
            Material& m = scaled.objects[0].material;
            m.diffuse_map.reset();
            m.specular_map.reset();
            m.ambient = m.diffuse = {0.0, 0.0, 0.0};
            m.roughness = 0.3;
            Scene textured = scaled;
            textured.objects[0].material.specular_map =
                TextureMap{grey.string(), {1.0, 1.0}, {0.0, 0.0}, Wrap::Repeat, Filter::Linear};
            const Scene plain = scaled;
            m.specular *= texel;
            const auto [max_error, covered] = maxScaledDifference(scaled, textured, 1.0);
            const double after_f = maxScaledDifference(plain, textured, texel).first;
            std::cout << "[ measured ] " << toString(model) << ", " << toString(shading)
                      << ": max |textured - untextured with S k_s| = " << max_error
                      << ", max |textured - S untextured| = " << after_f << "\n";
            EXPECT_GT(after_f, 1e-3) << "the grazing part of F is not scaled by S";
            EXPECT_GT(covered, 2000u);
            // Gouraud interpolates the two specular parts apart and sums them per pixel: a float rounding
            // of the highlight's size, below the GPU bound of docs/accuracy.md.
            EXPECT_LE(max_error, 1e-4) << toString(model) << " " << toString(shading);
        }
    }
    std::filesystem::remove(grey);
}

TEST_F(GlTextureReference, UntexturedObjectsWriteNoUv) {
    Scene scene;  // the default sphere, no maps
    Renderer renderer;
    const DebugImages images = renderer.renderDebug(scene, 64, 48);
    for (const glm::vec4& uv : images.uv.pixels) ASSERT_EQ(uv, glm::vec4(0.0f));
}

// RenderOptions::max_anisotropy reaches the trilinear maps and only them: on a floor seen at a grazing
// angle, 16 and 1 differ where the footprint is long (when the driver filters anisotropically at all),
// and linear maps give the same pixels whatever the option says.
TEST_F(GlTextureReference, MaxAnisotropyChangesTrilinearMapsOnly) {
    const auto grazing = [](Filter filter) {
        Scene scene = texturedScene(filter, Convention::Lecture);
        scene.camera.eye = {0.0, -0.55, 3.6};
        scene.camera.target = {0.0, -0.8, 0.0};
        return scene;
    };
    ResolvedObjs resolved;
    resolved.texture_dir = kTextures;
    Renderer renderer;
    const auto render = [&](const Scene& scene, float anisotropy) {
        renderer.options().max_anisotropy = anisotropy;
        return renderer.renderImage({scene, resolved}, kWidth, kHeight);
    };
    const auto differing = [](const Image& a, const Image& b) {
        std::size_t count = 0;
        for (std::size_t i = 0; i < a.pixels.size(); ++i) count += a.pixels[i] != b.pixels[i] ? 1u : 0u;
        return count;
    };
    const Scene linear = grazing(Filter::Linear);
    EXPECT_EQ(differing(render(linear, 16.0f), render(linear, 1.0f)), 0u);
    const Scene trilinear = grazing(Filter::Trilinear);
    const std::size_t changed = differing(render(trilinear, 16.0f), render(trilinear, 1.0f));
    std::cout << "[ texture  ] anisotropy 16 vs off: " << changed << " of " << kWidth * kHeight << " pixels differ\n";
    if (gl::maxTextureAnisotropy() > 1.0f) {
        EXPECT_GT(changed, 0u) << "the grazing floor should look different with anisotropic filtering";
    } else {
        EXPECT_EQ(changed, 0u);
    }
}

// A map whose preset names no filter is drawn with the renderer's default filter. On a software
// rasteriser (llvmpipe, which the gl tier runs on) that is linear: a floor seen at a grazing angle gets
// the pixels of a map that names "linear", while a map that names "trilinear" keeps its mipmaps.
TEST_F(GlTextureReference, AMapWithoutAFilterGetsTheSoftwareDefault) {
    const std::string gl_renderer = Renderer::glRendererString();
    if (!isSoftwareRasterizer(gl_renderer)) GTEST_SKIP() << "not a software rasteriser: " << gl_renderer;
    const auto floor = [](const std::string& filter) {
        const std::string map = R"({"file": "wood-floor.png", "uv_scale": [6, 6])" + filter + "}";
        return parsePreset(R"({"shadelab": 2, "lights": [{"type": "directional", "direction": [0, -1, -0.5]}],
            "camera": {"eye": [0, -0.55, 3.6], "target": [0, -0.8, 0]},
            "objects": [{"mesh": {"shape": "plane"}, "material": {"diffuse_map": )" + map + R"(},
                         "transform": {"translate": [0, -0.8, 0], "scale": [3, 1, 3]}}]})",
                           kTextures)
            .scene;
    };
    ResolvedObjs resolved;
    resolved.texture_dir = kTextures;
    Renderer renderer;
    EXPECT_EQ(renderer.defaultFilter(), Filter::Linear);
    const auto pixels = [&](const Scene& scene) { return renderer.renderImage({scene, resolved}, kWidth, kHeight).pixels; };
    const auto unset = pixels(floor(""));
    EXPECT_EQ(unset, pixels(floor(R"(, "filter": "linear")")));
    EXPECT_NE(unset, pixels(floor(R"(, "filter": "trilinear")"))) << "the grazing floor differs with mipmaps";
}

// Two objects sharing one file with different sampling make the cache change the texture's state
// between their draws, every frame; the other map bound at that moment must stay bound. The sphere's
// and the floor's diffuse map are the same file (repeat vs mirror), and the sphere's specular map
// changes its wrap every frame too; each frame must still match the reference.
TEST_F(GlTextureReference, SharedFileWithDifferentSamplingKeepsEveryMapBound) {
    Scene scene = texturedScene(Filter::Linear, Convention::Lecture);
    scene.objects[1].material.diffuse_map->path = "crate-diffuse.png";
    scene.objects[1].material.diffuse_map->wrap = Wrap::Mirror;
    Object second_sphere = scene.objects[0];
    second_sphere.transform.translate = {1.2, 0.1, -0.5};
    second_sphere.transform.scale = {0.4, 0.4, 0.4};
    second_sphere.material.specular_map->wrap = Wrap::Clamp;
    scene.objects.push_back(second_sphere);
    for (int frame = 0; frame < 3; ++frame) {
        const Result r = compare(scene, Filter::Linear);
        EXPECT_GT(r.compared, 1000u);
        EXPECT_LE(r.max_error, 1e-4) << "frame " << frame;
    }
}

}  // namespace
}  // namespace shadelab
