// The uv and texture false-colour views (false_color.h, computeMapFalseColor) on synthetic debug
// images: the uv colours with their fract, the texel against the reference's sampler, and the stated
// neutral colour for objects without a uv or a diffuse map.
#include "shadelab/false_color.h"

#include "shadelab/srgb.h"
#include "shadelab/texture.h"
#include "shadelab/texture_reference.h"
#include "shadelab/texture_sampler.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {
namespace {

const std::filesystem::path kTextures = std::filesystem::path(SHADELAB_EXAMPLES_DIR) / "textures";

// One pixel of the debug images: covered or not, the object it shows, and its uv (if read back).
struct Pixel {
    bool covered = true;
    int object = 0;
    bool has_uv = true;
    glm::dvec2 uv{0.0};
};

struct Images {
    Image position, uv, polygon;
};

Images imagesOf(const std::vector<Pixel>& pixels) {
    Images m;
    for (Image* image : {&m.position, &m.uv, &m.polygon}) {
        image->width = static_cast<int>(pixels.size());
        image->height = 1;
    }
    for (const Pixel& p : pixels) {
        const float covered = p.covered ? 1.0f : 0.0f;
        m.position.pixels.emplace_back(0.0f, 0.0f, -1.0f, covered);
        const bool uv = p.covered && p.has_uv;
        m.uv.pixels.emplace_back(uv ? static_cast<float>(p.uv.x) : 0.0f, uv ? static_cast<float>(p.uv.y) : 0.0f, 0.0f,
                                 uv ? 1.0f : 0.0f);
        m.polygon.pixels.emplace_back(p.covered ? 1.0f : 0.0f, p.covered ? static_cast<float>(p.object + 1) : 0.0f, 0.0f,
                                      covered);
    }
    return m;
}

Scene twoObjects() {
    Scene s;
    s.objects.resize(2);
    s.objects[0].mesh.shape = MeshShape::Plane;
    s.objects[0].material.diffuse_map = TextureMap{"checker.png", {1.0, 1.0}, {0.0, 0.0}, Wrap::Repeat, Filter::Nearest};
    // Object 1 has no maps.
    return s;
}

TEST(FalseColorUvTexture, UvIsFractOfUAndVAsRedAndGreen) {
    const Scene s = twoObjects();
    const Images m = imagesOf({{true, 0, true, {0.25, 0.75}},
                               {true, 0, true, {1.5, -0.25}},  // repeating uvs: fract
                               {true, 1, false, {}},           // an object without maps: no uv read back
                               {false, 0, false, {}}});        // background
    const FalseColorField f = computeMapFalseColor(s, FalseColorView::Uv, m.position, m.uv, m.polygon, {});
    ASSERT_EQ(f.states.size(), 4u);
    EXPECT_EQ(f.states[0], PixelState::Value);
    EXPECT_EQ(pixelColour(f, 0), glm::vec3(0.25f, 0.75f, 0.0f));
    EXPECT_EQ(pixelColour(f, 1), glm::vec3(0.5f, 0.75f, 0.0f));
    EXPECT_EQ(f.states[2], PixelState::Undefined);
    EXPECT_EQ(pixelColour(f, 2), kNoDataColour);
    EXPECT_EQ(f.states[3], PixelState::Background);
    EXPECT_EQ(f.covered, 3);
    EXPECT_EQ(f.undefined, 1);
    EXPECT_DOUBLE_EQ(f.uv_min.x, 0.25);
    EXPECT_DOUBLE_EQ(f.uv_max.x, 1.5);
    EXPECT_DOUBLE_EQ(f.uv_min.y, -0.25);
    EXPECT_DOUBLE_EQ(f.uv_max.y, 0.75);

    const FalseColorLegend legend = falseColorLegend(s, f);
    EXPECT_NE(legend.title.find("fract"), std::string::npos) << legend.title;
    bool says_fract = false, says_grey = false;
    for (const std::string& line : legend.lines) {
        says_fract |= line.find("repeating uvs wrap") != std::string::npos;
        says_grey |= line.find("grey (0.35): no uv read back") != std::string::npos;
    }
    EXPECT_TRUE(says_fract);
    EXPECT_TRUE(says_grey);
}

TEST(FalseColorUvTexture, TextureIsTheSamplersTexelSrgbEncoded) {
    Scene s = twoObjects();
    s.objects[0].material.diffuse_map->uv_scale = {2.0, 3.0};
    s.objects[0].material.diffuse_map->uv_offset = {0.1, 0.0};
    ResolvedObjs resolved;
    resolved.texture_dir = kTextures;
    const std::vector<MaterialMaps> maps{loadMaterialMaps(s.objects[0].material, resolved),
                                         loadMaterialMaps(s.objects[1].material, resolved)};
    const glm::dvec2 uv{0.3125, 0.40625};  // exact in float
    const Images m = imagesOf({{true, 0, true, uv}, {true, 1, false, {}}});
    const FalseColorField f = computeMapFalseColor(s, FalseColorView::Texture, m.position, m.uv, m.polygon, maps);

    // The texel by hand: st = uv * scale + offset, nearest, repeat, on the decoded file.
    const TextureImage checker = loadTexture(kTextures / "checker.png", TextureEncoding::Srgb, "checker.png");
    const glm::dvec4 texel = sampleNearest(checker, uv * glm::dvec2(2.0, 3.0) + glm::dvec2(0.1, 0.0), Wrap::Repeat);
    ASSERT_EQ(f.states[0], PixelState::Value);
    for (int c = 0; c < 3; ++c)
        EXPECT_FLOAT_EQ(pixelColour(f, 0)[c], static_cast<float>(srgbEncode(texel[c]))) << "channel " << c;
    EXPECT_EQ(f.states[1], PixelState::Undefined) << "no diffuse map";
    EXPECT_EQ(pixelColour(f, 1), kNoDataColour);
    const FalseColorLegend legend = falseColorLegend(s, f);
    bool says_grey = false;
    for (const std::string& line : legend.lines) says_grey |= line.find("no diffuse map") != std::string::npos;
    EXPECT_TRUE(says_grey);
}

TEST(FalseColorUvTexture, RefusesOtherViewsAndMismatchedImages) {
    const Scene s = twoObjects();
    const Images m = imagesOf({{true, 0, true, {0.5, 0.5}}});
    EXPECT_THROW(computeMapFalseColor(s, FalseColorView::NDotL, m.position, m.uv, m.polygon, {}), std::invalid_argument);
    EXPECT_THROW(computeFalseColor(s, FalseColorView::Uv, 0, m.position, m.position, Vec3{0.0}), std::invalid_argument);
    Image wider = m.uv;
    wider.width = 2;
    wider.pixels.push_back(wider.pixels.back());
    EXPECT_THROW(computeMapFalseColor(s, FalseColorView::Uv, m.position, wider, m.polygon, {}), std::invalid_argument);
    EXPECT_TRUE(usesMaps(FalseColorView::Uv));
    EXPECT_TRUE(usesMaps(FalseColorView::Texture));
    EXPECT_FALSE(usesLight(FalseColorView::Texture));
    FalseColorView parsed = FalseColorView::NDotL;
    EXPECT_TRUE(parse("texture", parsed));
    EXPECT_EQ(parsed, FalseColorView::Texture);
}

TEST(FalseColorUvTexture, AddingAMapChangesTheSurfaceImages) {
    Scene a = twoObjects();
    Scene b = a;
    b.objects[0].material.diffuse_map->filter = Filter::Linear;  // an option: the same uv image
    EXPECT_TRUE(sameSurfaceGeometry(a, b));
    b.objects[1].material.specular_map = TextureMap{"checker.png"};  // now its uv is read back
    EXPECT_FALSE(sameSurfaceGeometry(a, b));
}

}  // namespace
}  // namespace shadelab
