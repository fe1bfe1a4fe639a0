// test_texture.cpp — texture files decoded to linear texels, the wrap and filter names, and the CPU
// sampler against values worked out by hand from the OpenGL definitions (texture_sampler.h).
#include "shadelab/srgb.h"
#include "shadelab/texture.h"
#include "shadelab/texture_map.h"
#include "shadelab/texture_reference.h"
#include "shadelab/texture_sampler.h"

#include "png_bytes.h"

#include <gtest/gtest.h>

#include <stb_image_write.h>

#include <glm/vec3.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

// A texture of `width` x `height` whose red channel holds `reds` (bottom row first); g = b = 0, a = 1.
TextureImage redTexture(int width, int height, const std::vector<float>& reds) {
    TextureImage image;
    image.width = width;
    image.height = height;
    for (float r : reds) image.texels.emplace_back(r, 0.0f, 0.0f, 1.0f);
    return image;
}

double red(const glm::dvec4& c) { return c.x; }

// ---------------------------------------------------------------------------------------------
// Names

TEST(TextureMap, NamesRoundTripAndUnknownNamesAreRefused) {
    for (Wrap w : {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror}) {
        Wrap back = Wrap::Repeat;
        ASSERT_TRUE(parse(toString(w), back)) << toString(w);
        EXPECT_EQ(back, w);
    }
    for (Filter f : {Filter::Nearest, Filter::Linear, Filter::Trilinear}) {
        Filter back = Filter::Nearest;
        ASSERT_TRUE(parse(toString(f), back)) << toString(f);
        EXPECT_EQ(back, f);
    }
    EXPECT_STREQ(toString(Wrap::Clamp), "clamp");
    EXPECT_STREQ(toString(Filter::Trilinear), "trilinear");
    Wrap w = Wrap::Mirror;
    EXPECT_FALSE(parse("clamp_to_edge", w));
    EXPECT_FALSE(parse("Repeat", w));
    EXPECT_EQ(w, Wrap::Mirror) << "a refused name leaves the value alone";
    Filter f = Filter::Linear;
    EXPECT_FALSE(parse("bilinear", f));
    EXPECT_EQ(f, Filter::Linear);
}

TEST(TextureMap, EqualityComparesEveryFieldAndTheTransformIsScaleThenOffset) {
    TextureMap a;
    a.path = "wood.png";
    TextureMap b = a;
    EXPECT_EQ(a, b);
    b.uv_scale.y = 2.0;
    EXPECT_NE(a, b);
    b = a;
    b.wrap = Wrap::Mirror;
    EXPECT_NE(a, b);
    b = a;
    b.filter = Filter::Nearest;
    EXPECT_NE(a, b);
    b = a;
    b.uv_offset.x = 0.5;
    EXPECT_NE(a, b);
    a.uv_scale = {4.0, 2.0};
    a.uv_offset = {0.25, -0.5};
    EXPECT_EQ(transformUv(a, {0.5, 0.5}), glm::dvec2(2.25, 0.5));
}

// ---------------------------------------------------------------------------------------------
// Wrap modes: GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT on integer texel indices

TEST(TextureSampler, WrapIndicesFollowOpenGL) {
    // size 3, i = -7 .. 7
    const int repeat[] = {2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1};
    const int clamp[] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 2, 2, 2, 2, 2};
    // Mirrored: ... 0 1 2 | 2 1 0 | 0 1 2 | 2 1 0 ...; index 0..2 is the unflipped copy.
    const int mirror[] = {0, 0, 1, 2, 2, 1, 0, 0, 1, 2, 2, 1, 0, 0, 1};
    for (int i = -7; i <= 7; ++i) {
        EXPECT_EQ(wrapIndex(i, 3, Wrap::Repeat), repeat[i + 7]) << "i = " << i;
        EXPECT_EQ(wrapIndex(i, 3, Wrap::Clamp), clamp[i + 7]) << "i = " << i;
        EXPECT_EQ(wrapIndex(i, 3, Wrap::Mirror), mirror[i + 7]) << "i = " << i;
    }
    for (Wrap w : {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror}) {
        EXPECT_EQ(wrapIndex(-5, 1, w), 0);
        EXPECT_EQ(wrapIndex(5, 1, w), 0);
    }
}

// ---------------------------------------------------------------------------------------------
// Nearest

TEST(TextureSampler, NearestPicksTheTexelTheCoordinateFallsIn) {
    const TextureImage t = redTexture(4, 1, {10, 11, 12, 13});
    struct Case {
        double s;
        double repeat, clamp, mirror;
    };
    const Case cases[] = {
        {0.0, 10, 10, 10},   {0.2499, 10, 10, 10}, {0.25, 11, 11, 11},  {0.99, 13, 13, 13},
        {1.0, 10, 13, 13},   {1.26, 11, 13, 12},   {-0.01, 13, 10, 10}, {-0.26, 12, 10, 11},
        {2.0, 10, 13, 10},   {-1.0, 10, 10, 13},
    };
    for (const Case& c : cases) {
        EXPECT_EQ(red(sampleNearest(t, {c.s, 0.5}, Wrap::Repeat)), c.repeat) << "s = " << c.s;
        EXPECT_EQ(red(sampleNearest(t, {c.s, 0.5}, Wrap::Clamp)), c.clamp) << "s = " << c.s;
        EXPECT_EQ(red(sampleNearest(t, {c.s, 0.5}, Wrap::Mirror)), c.mirror) << "s = " << c.s;
    }
    // t picks the row: bottom row first.
    const TextureImage rows = redTexture(1, 2, {1, 2});
    EXPECT_EQ(red(sampleNearest(rows, {0.5, 0.25}, Wrap::Clamp)), 1.0);
    EXPECT_EQ(red(sampleNearest(rows, {0.5, 0.75}, Wrap::Clamp)), 2.0);
}

// ---------------------------------------------------------------------------------------------
// Linear

TEST(TextureSampler, LinearInterpolatesBetweenTexelCentresWithWrappedNeighbours) {
    const TextureImage t = redTexture(4, 1, {0, 1, 2, 3});
    struct Case {
        double s;
        double repeat, clamp, mirror;
    };
    // u = 4 s - 0.5: i0 = floor(u), alpha = frac(u); neighbours i0 and i0 + 1, wrapped.
    const Case cases[] = {
        {0.125, 0, 0, 0},        // texel 0's centre
        {0.25, 0.5, 0.5, 0.5},   // between texels 0 and 1
        {0.3125, 0.75, 0.75, 0.75},
        {0.0, 1.5, 0, 0},        // u = -0.5: texels -1 and 0 half each
        {1.0, 1.5, 3, 3},        // u = 3.5: texels 3 and 4
        {1.1, 0.3, 3, 3},        // u = 3.9: 0.1 of texel 3, 0.9 of texel 4
        {1.2, 0.3, 3, 2.7},      // u = 4.3: texels 4 and 5 (mirror: 3 and 2)
        {-0.1, 2.7, 0, 0},       // u = -0.9: 0.9 of texel -1, 0.1 of texel 0
    };
    for (const Case& c : cases) {
        EXPECT_NEAR(red(sampleLinear(t, {c.s, 0.5}, Wrap::Repeat)), c.repeat, 1e-12) << "s = " << c.s;
        EXPECT_NEAR(red(sampleLinear(t, {c.s, 0.5}, Wrap::Clamp)), c.clamp, 1e-12) << "s = " << c.s;
        EXPECT_NEAR(red(sampleLinear(t, {c.s, 0.5}, Wrap::Mirror)), c.mirror, 1e-12) << "s = " << c.s;
    }
}

TEST(TextureSampler, BilinearWeightsBothAxes) {
    // Bottom row 1 2, top row 3 4.
    const TextureImage t = redTexture(2, 2, {1, 2, 3, 4});
    EXPECT_NEAR(red(sampleLinear(t, {0.5, 0.5}, Wrap::Clamp)), 2.5, 1e-12);
    // u = 0.25, v = 0.75: 0.75*0.25*1 + 0.25*0.25*2 + 0.75*0.75*3 + 0.25*0.75*4
    EXPECT_NEAR(red(sampleLinear(t, {0.375, 0.625}, Wrap::Clamp)), 2.75, 1e-12);
    // The corner (0, 0): clamp keeps texel (0, 0); repeat mixes all four equally.
    EXPECT_NEAR(red(sampleLinear(t, {0.0, 0.0}, Wrap::Clamp)), 1.0, 1e-12);
    EXPECT_NEAR(red(sampleLinear(t, {0.0, 0.0}, Wrap::Repeat)), 2.5, 1e-12);
    EXPECT_NEAR(red(sampleLinear(t, {0.0, 0.0}, Wrap::Mirror)), 1.0, 1e-12);
    // Every channel is filtered the same way.
    TextureImage colour = t;
    for (glm::vec4& c : colour.texels) c = glm::vec4(c.x, 2 * c.x, 3 * c.x, 0.5f);
    const glm::dvec4 mixed = sampleLinear(colour, {0.375, 0.625}, Wrap::Clamp);
    EXPECT_NEAR(mixed.y, 5.5, 1e-12);
    EXPECT_NEAR(mixed.z, 8.25, 1e-12);
    EXPECT_NEAR(mixed.w, 0.5, 1e-12);
    EXPECT_EQ(sampleLinear(t, {NAN, 0.5}, Wrap::Repeat), glm::dvec4(0.0));
    EXPECT_EQ(sampleNearest(t, {0.5, INFINITY}, Wrap::Repeat), glm::dvec4(0.0));
}

// ---------------------------------------------------------------------------------------------
// Mip chain and trilinear

TEST(TextureSampler, MipChainAveragesTwoByTwoBlocksDownToOneTexel) {
    const TextureImage t = redTexture(4, 2, {0, 1, 2, 3, 4, 5, 6, 7});
    const MipChain chain = buildMipChain(t);
    ASSERT_EQ(chain.levels.size(), 3u);  // 4x2, 2x1, 1x1
    EXPECT_EQ(chain.levels[1].width, 2);
    EXPECT_EQ(chain.levels[1].height, 1);
    EXPECT_FLOAT_EQ(chain.levels[1].at(0, 0).x, (0 + 1 + 4 + 5) / 4.0f);
    EXPECT_FLOAT_EQ(chain.levels[1].at(1, 0).x, (2 + 3 + 6 + 7) / 4.0f);
    EXPECT_EQ(chain.levels[2].width, 1);
    EXPECT_FLOAT_EQ(chain.levels[2].at(0, 0).x, 3.5f);  // a side of 1 averages its texel with itself
    const MipChain tall = buildMipChain(redTexture(1, 4, {1, 3, 5, 7}));
    ASSERT_EQ(tall.levels.size(), 3u);
    EXPECT_FLOAT_EQ(tall.levels[1].at(0, 0).x, 2.0f);
    EXPECT_FLOAT_EQ(tall.levels[1].at(0, 1).x, 6.0f);
    EXPECT_FLOAT_EQ(tall.levels[2].at(0, 0).x, 4.0f);
}

TEST(TextureSampler, LevelOfDetailIsLog2OfTheLongerScaledDerivative) {
    EXPECT_DOUBLE_EQ(levelOfDetail(8, 8, {{1.0 / 8, 0.0}, {0.0, 1.0 / 8}}), 0.0);
    EXPECT_DOUBLE_EQ(levelOfDetail(8, 8, {{4.0 / 8, 0.0}, {0.0, 1.0 / 8}}), 2.0);
    EXPECT_DOUBLE_EQ(levelOfDetail(8, 4, {{0.0, 0.0}, {0.0, 3.0 / 4}}), std::log2(3.0));
    EXPECT_DOUBLE_EQ(levelOfDetail(16, 16, {{3.0 / 16, 4.0 / 16}, {0.0, 0.0}}), std::log2(5.0));
}

TEST(TextureSampler, TrilinearBlendsTheTwoLevelsAroundTheLevelOfDetail) {
    // An 8x8 checker of 0 and 1: level 0 is the checker, every coarser level is 0.5 everywhere.
    std::vector<float> checker;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) checker.push_back(static_cast<float>((i + j) % 2));
    const MipChain chain = buildMipChain(redTexture(8, 8, checker));
    ASSERT_EQ(chain.levels.size(), 4u);
    const glm::dvec2 white_centre{1.5 / 8, 0.5 / 8};  // texel (1, 0)
    const auto at_lod = [&](double lambda) {
        const double d = std::exp2(lambda) / 8.0;
        return red(sampleTrilinear(chain, white_centre, {{d, 0.0}, {0.0, d}}, Wrap::Repeat));
    };
    EXPECT_NEAR(at_lod(-1.0), 1.0, 1e-12) << "magnification: bilinear on level 0";
    EXPECT_NEAR(at_lod(0.0), 1.0, 1e-12);
    EXPECT_NEAR(at_lod(0.25), 0.875, 1e-12) << "0.75 of level 0 and 0.25 of level 1";
    EXPECT_NEAR(at_lod(0.5), 0.75, 1e-12);
    EXPECT_NEAR(at_lod(1.0), 0.5, 1e-12);
    EXPECT_NEAR(at_lod(7.0), 0.5, 1e-12) << "beyond the last level: the 1x1 level";
    EXPECT_NEAR(red(sampleTrilinear(chain, white_centre, {}, Wrap::Repeat)), 1.0, 1e-12) << "no derivatives";
}

TEST(TextureSampler, SampleMapAppliesScaleOffsetFilterAndWrap) {
    const MipChain chain = buildMipChain(redTexture(4, 1, {0, 1, 2, 3}));
    TextureMap map;
    map.filter = Filter::Nearest;
    map.wrap = Wrap::Clamp;
    map.uv_scale = {2.0, 1.0};
    map.uv_offset = {0.25, 0.0};
    EXPECT_EQ(red(sampleMap(map, chain, {0.1, 0.5})), 1.0);   // s = 0.45
    EXPECT_EQ(red(sampleMap(map, chain, {0.45, 0.5})), 3.0);  // s = 1.15, clamped
    map.wrap = Wrap::Repeat;
    EXPECT_EQ(red(sampleMap(map, chain, {0.45, 0.5})), 0.0);  // s = 1.15 -> 0.15
    map.filter = Filter::Linear;
    EXPECT_NEAR(red(sampleMap(map, chain, {0.0, 0.5})), 0.5, 1e-12);  // s = 0.25
    // Trilinear scales the derivatives by uv_scale: 1/8 per pixel in uv is 2/8 in s, lambda = 0.
    map.filter = Filter::Trilinear;
    map.uv_scale = {2.0, 2.0};
    EXPECT_NEAR(red(sampleMap(map, chain, {0.0, 0.25}, {{1.0 / 8, 0.0}, {0.0, 1.0 / 8}})), 0.5, 1e-12);
    EXPECT_NEAR(red(sampleMap(map, chain, {0.0, 0.25}, {{2.0 / 8, 0.0}, {0.0, 0.0}})),
                red(sampleLinear(chain.levels[1], {0.25, 0.5}, Wrap::Repeat)), 1e-12) << "lambda = 1";
}

// ---------------------------------------------------------------------------------------------
// Loading

class TextureFiles : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() / ("shadelab_texture_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path write(const std::string& name, const std::vector<unsigned char>& bytes) const {
        const fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                    static_cast<std::streamsize>(bytes.size()));
        return path;
    }
    std::string messageOf(const fs::path& path, const std::string& shown = {}) const {
        try {
            loadTexture(path, TextureEncoding::Srgb, shown);
        } catch (const TextureError& e) {
            return e.what();
        }
        ADD_FAILURE() << "no TextureError for " << path;
        return {};
    }
    fs::path dir_;
};

TEST_F(TextureFiles, EightBitColourMapsAreDecodedFromSrgbAndDataMapsAreNot) {
    // 2x2 RGBA, top row first in the file: (0, 10, 128, 255) and (255, 64, 1, 128) / ...
    const std::vector<std::uint16_t> levels = {0, 10, 128, 255, 255, 64, 1, 128,
                                               20, 40, 60, 80, 200, 220, 240, 0};
    const fs::path path = write("c.png", test::encodePng(2, 2, 8, 6, levels));
    const TextureImage colour = loadTexture(path, TextureEncoding::Srgb);
    const TextureImage data = loadTexture(path, TextureEncoding::Linear);
    ASSERT_EQ(colour.width, 2);
    ASSERT_EQ(colour.height, 2);
    EXPECT_EQ(colour.file_bits, 8);
    // The file's top row is row 1 here (bottom row first).
    const glm::vec4 top_left = colour.at(0, 1);
    EXPECT_EQ(top_left.x, static_cast<float>(srgbDecode(0.0)));
    EXPECT_EQ(top_left.y, static_cast<float>(srgbDecode(10.0 / 255.0)));
    EXPECT_EQ(top_left.z, static_cast<float>(srgbDecode(128.0 / 255.0)));
    EXPECT_EQ(top_left.w, 1.0f) << "alpha is never decoded";
    EXPECT_EQ(colour.at(1, 1).w, static_cast<float>(128.0 / 255.0));
    EXPECT_EQ(colour.at(0, 0).x, static_cast<float>(srgbDecode(20.0 / 255.0)));
    EXPECT_EQ(data.at(0, 1).z, static_cast<float>(128.0 / 255.0));
    EXPECT_EQ(data.at(1, 0).y, static_cast<float>(220.0 / 255.0));
}

TEST_F(TextureFiles, SixteenBitPngsKeepTheirPrecision) {
    const std::vector<std::uint16_t> levels = {32768, 1000, 65535, 257};  // 1x1 RGBA
    const fs::path path = write("deep.png", test::encodePng(1, 1, 16, 6, levels));
    const TextureImage colour = loadTexture(path, TextureEncoding::Srgb);
    EXPECT_EQ(colour.file_bits, 16);
    EXPECT_EQ(colour.at(0, 0).x, static_cast<float>(srgbDecode(32768.0 / 65535.0)));
    EXPECT_EQ(colour.at(0, 0).y, static_cast<float>(srgbDecode(1000.0 / 65535.0)));
    EXPECT_EQ(colour.at(0, 0).z, 1.0f);
    EXPECT_EQ(colour.at(0, 0).w, static_cast<float>(257.0 / 65535.0));
    const TextureImage data = loadTexture(path, TextureEncoding::Linear);
    EXPECT_EQ(data.at(0, 0).y, static_cast<float>(1000.0 / 65535.0));
    EXPECT_NE(data.at(0, 0).y, static_cast<float>(std::round(1000.0 / 257.0) / 255.0)) << "not cut to 8 bits";
}

TEST_F(TextureFiles, GreyAndRgbFilesGetEqualChannelsAndOpaqueAlpha) {
    const TextureImage grey = loadTexture(write("g.png", test::encodePng(2, 1, 8, 0, {51, 204})), TextureEncoding::Linear);
    EXPECT_EQ(grey.at(1, 0), glm::vec4(glm::vec3(static_cast<float>(204.0 / 255.0)), 1.0f));
    const TextureImage grey_alpha =
        loadTexture(write("ga.png", test::encodePng(1, 1, 16, 4, {65535, 0})), TextureEncoding::Srgb);
    EXPECT_EQ(grey_alpha.at(0, 0), glm::vec4(1.0f, 1.0f, 1.0f, 0.0f));
    const TextureImage rgb = loadTexture(write("rgb.png", test::encodePng(1, 1, 8, 2, {255, 0, 51})), TextureEncoding::Linear);
    EXPECT_EQ(rgb.at(0, 0), glm::vec4(1.0f, 0.0f, 0.2f, 1.0f));
}

TEST_F(TextureFiles, JpegsAreDecodedFromSrgb) {
    std::vector<unsigned char> grey(8 * 8 * 3, 128);
    std::vector<unsigned char> jpeg;
    stbi_write_jpg_to_func(
        [](void* context, void* data, int size) {
            auto* out = static_cast<std::vector<unsigned char>*>(context);
            out->insert(out->end(), static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + size);
        },
        &jpeg, 8, 8, 3, grey.data(), 95);
    const TextureImage t = loadTexture(write("grey.jpg", jpeg), TextureEncoding::Srgb);
    ASSERT_EQ(t.width, 8);
    EXPECT_EQ(t.file_bits, 8);
    for (const glm::vec4& texel : t.texels) {
        EXPECT_NEAR(texel.x, srgbDecode(128.0 / 255.0), srgbDecode(130.0 / 255.0) - srgbDecode(128.0 / 255.0));
        EXPECT_EQ(texel.w, 1.0f);
    }
}

TEST_F(TextureFiles, AnUnreadableTextureNamesTheFileAndTheReason) {
    EXPECT_EQ(messageOf(dir_ / "wood.png", "wood.png"), "cannot read \"wood.png\": file not found");
    EXPECT_EQ(messageOf(dir_ / "wood.png"), "cannot read \"" + (dir_ / "wood.png").string() + "\": file not found");
    EXPECT_EQ(messageOf(dir_, "textures"), "cannot read \"textures\": not a regular file");
    EXPECT_EQ(messageOf(write("empty.png", {}), "empty.png"), "cannot read \"empty.png\": file is empty");
    const std::vector<unsigned char> bmp = {'B', 'M', 0, 0, 0, 0, 0, 0, 0, 0};
    EXPECT_EQ(messageOf(write("a.bmp", bmp), "a.bmp"), "cannot read \"a.bmp\": not a PNG or JPEG file");
    std::vector<unsigned char> truncated = test::encodePng(4, 4, 8, 6, std::vector<std::uint16_t>(64, 7));
    truncated.resize(40);
    const std::string cut = messageOf(write("cut.png", truncated), "cut.png");
    EXPECT_EQ(cut.rfind("cannot read \"cut.png\": cannot decode", 0), 0u) << cut;
    // Only the header is read before the size is checked.
    std::vector<unsigned char> huge = test::encodePng(kMaxTextureSize + 1, 1, 8, 0, std::vector<std::uint16_t>(kMaxTextureSize + 1, 0));
    huge.resize(33);  // signature + IHDR
    const std::string big = messageOf(write("huge.png", huge), "huge.png");
    EXPECT_EQ(big, "cannot read \"huge.png\": image is 8193x1, over the limit of 8192 texels a side");
    try {
        loadTexture(dir_ / "nope.png", TextureEncoding::Linear, "maps/nope.png");
        FAIL() << "no TextureError";
    } catch (const TextureError& e) {
        EXPECT_EQ(e.name(), "maps/nope.png");
        EXPECT_EQ(e.reason(), "file not found");
    }
}


// ---------------------------------------------------------------------------------------------
// The example textures (examples/textures, made by make_textures.py)

const fs::path kTextures = fs::path(SHADELAB_EXAMPLES_DIR) / "textures";

glm::dvec4 meanOver(const TextureImage& t, int x0, int y0, int x1, int y1) {
    glm::dvec4 sum(0.0);
    for (int j = y0; j < y1; ++j)
        for (int i = x0; i < x1; ++i) sum += glm::dvec4(t.at(i, j));
    return sum / static_cast<double>((x1 - x0) * (y1 - y0));
}

TEST(ExampleTextures, AreSmallTileableSquaresAndTheSpecularMapShinesOnTheFrameOnly) {
    for (const char* name : {"wood-floor.png", "crate-diffuse.png", "crate-specular.png", "checker.png"}) {
        const fs::path path = kTextures / name;
        ASSERT_TRUE(fs::exists(path)) << path;
        EXPECT_LE(fs::file_size(path), 64u * 1024u) << name;
        const TextureImage t = loadTexture(path, TextureEncoding::Srgb);
        EXPECT_EQ(t.width, 256) << name;
        EXPECT_EQ(t.height, 256) << name;
    }
    const TextureImage specular = loadTexture(kTextures / "crate-specular.png", TextureEncoding::Linear);
    const glm::dvec4 frame = meanOver(specular, 2, 60, 18, 196);   // the left bar of the frame
    const glm::dvec4 wood = meanOver(specular, 40, 40, 216, 216);  // the boards
    EXPECT_GT(frame.x, 0.6);
    EXPECT_LT(wood.x, 0.08);
    EXPECT_EQ(frame.x, frame.y) << "grey: one value on every channel";
    // The checker: squares 32 texels wide, light at the top left of the picture, so (8 squares
    // down, bottom row first) dark at uv (0, 0); the red line at u = 0.
    const TextureImage checker = loadTexture(kTextures / "checker.png", TextureEncoding::Srgb);
    EXPECT_GT(checker.at(16, 255 - 16).x, 0.7f);
    EXPECT_LT(checker.at(16, 16).x, 0.05f);
    EXPECT_GT(checker.at(48, 16).x, 0.7f);
    EXPECT_GT(checker.at(0, 100).x, 0.5f);
    EXPECT_LT(checker.at(0, 100).y, 0.05f);
    // The wooden floor is brown: red above green above blue on average.
    const glm::dvec4 wood_floor = meanOver(loadTexture(kTextures / "wood-floor.png", TextureEncoding::Srgb), 0, 0, 256, 256);
    EXPECT_GT(wood_floor.x, wood_floor.y);
    EXPECT_GT(wood_floor.y, wood_floor.z);
}

// The one rule for "software rasteriser": Mesa's llvmpipe and softpipe and SwiftShader, by GL_RENDERER,
// whatever the case; a GPU driver whose name mentions LLVM (radeonsi) is not one.
TEST(TextureDefaults, SoftwareRasterisersAreNamedByTheirGlRenderer) {
    for (const char* software : {"llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile) Mesa 22.3.6", "softpipe",
                                 "SwiftShader Device (Subzero) (0x0000C0DE)", "Google SwiftShader",
                                 "zink Vulkan 1.3(llvmpipe (LLVM 15.0.6, 256 bits) (MESA_LLVMPIPE))", "LLVMPIPE"})
        EXPECT_TRUE(isSoftwareRasterizer(software)) << software;
    for (const char* gpu : {"NVIDIA GeForce RTX 3080/PCIe/SSE2", "AMD Radeon RX 6800 (radeonsi, navi21, LLVM 15.0.6, DRM 3.49)",
                            "Mesa Intel(R) UHD Graphics 620 (KBL GT2)", "Apple M1", ""})
        EXPECT_FALSE(isSoftwareRasterizer(gpu)) << gpu;
    EXPECT_EQ(defaultFilter(true), Filter::Linear);
    EXPECT_EQ(defaultFilter(false), Filter::Trilinear);
    EXPECT_EQ(defaultFilterText("llvmpipe (LLVM 15.0.6, 256 bits)"), "linear (software rasteriser)");
    EXPECT_EQ(defaultFilterText("NVIDIA GeForce RTX 3080/PCIe/SSE2"), "trilinear");
    // A map keeps the filter it names; one that names none takes the default it is given.
    TextureMap map{"a.png"};
    EXPECT_EQ(filterOf(map, Filter::Linear), Filter::Linear);
    map.filter = Filter::Trilinear;
    EXPECT_EQ(filterOf(map, Filter::Linear), Filter::Trilinear);
}

// The probe and false colour sample maps through the reference: one that names no filter must be
// sampled with the filter the renderer gave it, and one that names a filter keeps it.
TEST(TextureDefaults, TheReferenceTakesTheRenderersFilterForMapsThatNameNone) {
    Scene scene;
    scene.objects.resize(2);
    scene.objects[0].material.diffuse_map = TextureMap{.path = "a.png"};
    scene.objects[0].material.specular_map = TextureMap{.path = "b.png", .filter = Filter::Nearest};
    scene.objects[1].material.specular_map = TextureMap{.path = "c.png"};
    ASSERT_EQ(referenceFilter(*scene.objects[0].material.diffuse_map), Filter::Trilinear);
    const Scene sampled = withMapFilterDefault(scene, Filter::Linear);
    EXPECT_EQ(referenceFilter(*sampled.objects[0].material.diffuse_map), Filter::Linear);
    EXPECT_EQ(referenceFilter(*sampled.objects[0].material.specular_map), Filter::Nearest);
    EXPECT_EQ(referenceFilter(*sampled.objects[1].material.specular_map), Filter::Linear);
    EXPECT_FALSE(sampled.objects[1].material.diffuse_map);
    EXPECT_EQ(withMapFilterDefault(scene, Filter::Trilinear).objects[0].material.diffuse_map->filter, Filter::Trilinear);
}

}  // namespace
}  // namespace shadelab
