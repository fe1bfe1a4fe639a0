// Tests of the probe with texture maps (probe.h, ProbeUv): a plane with the crate's diffuse and
// specular maps, probed at the centre of a known texel, against the texture loaded on its own and the
// reference lit with the texturing rule of docs/textures.md applied by hand.
#include "shadelab/probe.h"

#include "shadelab/reference.h"
#include "shadelab/texture.h"
#include "shadelab/texture_reference.h"
#include "shadelab/texture_sampler.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace shadelab {
namespace {

const std::filesystem::path kTextures = std::filesystem::path(SHADELAB_EXAMPLES_DIR) / "textures";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A plane facing +y lit by one point light, seen from above; the crate's maps on its material.
Scene texturedPlane(Filter filter) {
    Scene s;
    s.model = LightingModel::BlinnPhong;
    s.shading = ShadingModel::Phong;
    s.objects[0].mesh.shape = MeshShape::Plane;
    Material& m = s.objects[0].material;
    m = Material{{0.05, 0.05, 0.05}, {0.9, 0.8, 0.7}, {0.6, 0.6, 0.6}, 32.0, 0.5, {}, {}};
    m.diffuse_map = TextureMap{"crate-diffuse.png", {1.0, 1.0}, {0.0, 0.0}, Wrap::Repeat, filter};
    m.specular_map = TextureMap{"crate-specular.png", {2.0, 1.0}, {0.25, 0.0}, Wrap::Mirror, filter};
    s.ambient_light = {1.0, 1.0, 1.0};
    Light light;
    light.type = LightType::Point;
    light.position = {0.3, 1.5, 0.4};
    s.lights = {light};
    s.camera.eye = {0.0, 3.0, 1.0};
    return s;
}

TEST(ProbeTexture, NearestTexelAndTermsMatchTheSampler) {
    const Scene s = texturedPlane(Filter::Nearest);
    ResolvedObjs resolved;
    resolved.texture_dir = kTextures;
    const MaterialMaps maps = loadMaterialMaps(s.objects[0].material, resolved);
    // The centre of diffuse texel (37, 201) of the 256 x 256 crate map (rows counted from the bottom).
    const glm::dvec2 uv{(37 + 0.5) / 256.0, (201 + 0.5) / 256.0};
    const TextureImage diffuse = loadTexture(kTextures / "crate-diffuse.png", TextureEncoding::Srgb, "crate-diffuse.png");
    const TextureImage specular = loadTexture(kTextures / "crate-specular.png", TextureEncoding::Linear, "crate-specular.png");
    const Vec3 d(glm::dvec3(diffuse.at(37, 201)));
    // The specular map's st = uv * (2, 1) + (0.25, 0), mirrored: texel index from the sampler's own rule.
    const glm::dvec2 st = uv * glm::dvec2(2.0, 1.0) + glm::dvec2(0.25, 0.0);
    const Vec3 sp(sampleNearest(specular, st, Wrap::Mirror));

    const Vec3 point{uv.x * 2.0 - 1.0, 0.0, 1.0 - uv.y * 2.0};
    const ProbeReport r = probeAt(s, point, Vec3{0.0, 1.0, 0.0}, Vec3{0.0}, 0, ProbeUv{uv, &maps, {}});
    ASSERT_TRUE(r.uv.has_value());
    EXPECT_EQ(*r.uv, uv);
    ASSERT_TRUE(r.diffuse_map.has_value());
    ASSERT_TRUE(r.specular_map.has_value());
    EXPECT_EQ(r.diffuse_map->texel, d) << "the texel the file holds at (37, 201), decoded from sRGB";
    EXPECT_EQ(r.specular_map->texel, sp);
    EXPECT_EQ(r.specular_map->st, st);
    EXPECT_NE(d, Vec3(1.0)) << "a texel that changes the colour";

    // The rule by hand: k_a' = D k_a, k_d' = D k_d, k_s' = S k_s, then the reference as usual.
    Material by_hand = s.objects[0].material;
    by_hand.ambient *= d;
    by_hand.diffuse *= d;
    by_hand.specular *= sp;
    EXPECT_EQ(r.material.ambient, by_hand.ambient);
    EXPECT_EQ(r.material.diffuse, by_hand.diffuse);
    EXPECT_EQ(r.material.specular, by_hand.specular);
    const ShadeResult expected = shadeReference(s, by_hand, point, Vec3{0.0, 1.0, 0.0}, s.camera.eye);
    EXPECT_EQ(r.ambient, expected.ambient);
    EXPECT_EQ(r.diffuse, expected.diffuse);
    EXPECT_EQ(r.specular, expected.specular);
    EXPECT_EQ(r.reference, expected.color);
    ASSERT_EQ(r.lights.size(), 1u);
    EXPECT_GT(r.lights[0].diffuse.x, 0.0);

    // Without the maps: what the texels changed.
    const ShadeResult plain = shadeReference(s, s.objects[0].material, point, Vec3{0.0, 1.0, 0.0}, s.camera.eye);
    EXPECT_EQ(r.untextured_ambient, plain.ambient);
    EXPECT_EQ(r.untextured_diffuse, plain.diffuse);
    EXPECT_EQ(r.untextured_specular, plain.specular);
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(r.ambient[c], plain.ambient[c] * d[c]) << "ambient is D times the plain one";

    const std::string text = formatProbe(r);
    EXPECT_TRUE(contains(text, "uv = (" + formatProbeNumber(uv.x) + ", " + formatProbeNumber(uv.y) + ")")) << text;
    EXPECT_TRUE(contains(text, "diffuse map \"crate-diffuse.png\"")) << text;
    EXPECT_TRUE(contains(text, "k_a = D∘k_a = (" + formatProbeNumber(d.x))) << text;
    EXPECT_TRUE(contains(text, "k_s = S∘k_s = (" + formatProbeNumber(sp.x))) << text;
    EXPECT_TRUE(contains(text, "nearest, mirror")) << text;
    EXPECT_TRUE(contains(text, "texel's part: ambient")) << text;
}

TEST(ProbeTexture, LinearTexelIsTheSamplersBilinearValue) {
    const Scene s = texturedPlane(Filter::Linear);
    ResolvedObjs resolved;
    resolved.texture_dir = kTextures;
    const MaterialMaps maps = loadMaterialMaps(s.objects[0].material, resolved);
    const glm::dvec2 uv{0.3137, 0.7071};  // between texel centres
    const ProbeReport r = probeAt(s, Vec3{0.0}, Vec3{0.0, 1.0, 0.0}, Vec3{0.0}, 0, ProbeUv{uv, &maps, {}});
    const TextureImage diffuse = loadTexture(kTextures / "crate-diffuse.png", TextureEncoding::Srgb, "crate-diffuse.png");
    ASSERT_TRUE(r.diffuse_map.has_value());
    EXPECT_EQ(r.diffuse_map->texel, Vec3(sampleLinear(diffuse, uv, Wrap::Repeat)));
}

TEST(ProbeTexture, WithoutAUvTheMapsAreNotSampledAndTheNoteSaysSo) {
    const Scene s = texturedPlane(Filter::Nearest);
    const ProbeReport r = probeAt(s, Vec3{0.0}, Vec3{0.0, 1.0, 0.0}, Vec3{0.0});
    EXPECT_FALSE(r.uv.has_value());
    EXPECT_FALSE(r.diffuse_map.has_value());
    EXPECT_EQ(r.material, s.objects[0].material);
    EXPECT_TRUE(contains(r.note, "no uv")) << r.note;
    // An untextured material with a uv: nothing to sample, nothing changes.
    Scene plain = s;
    plain.objects[0].material.diffuse_map.reset();
    plain.objects[0].material.specular_map.reset();
    const MaterialMaps none;
    const ProbeReport q = probeAt(plain, Vec3{0.0}, Vec3{0.0, 1.0, 0.0}, Vec3{0.0}, 0, ProbeUv{{0.5, 0.5}, &none, {}});
    EXPECT_FALSE(q.uv.has_value());
    EXPECT_TRUE(q.note.empty()) << q.note;
}

}  // namespace
}  // namespace shadelab
