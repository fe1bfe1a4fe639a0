// test_gl_texture.cpp — Texture2D against the CPU sampler: a fragment shader samples the uploaded
// texture at given uvs into an RGBA32F target, and every pixel is compared with texture_sampler.h.
#include "shadelab/gl_objects.h"
#include "shadelab/texture_sampler.h"
#include "gl_test.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace shadelab::gl {
namespace {

constexpr const char* kVertex = R"(#version 410 core
void main() {
    // One triangle covering the viewport.
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID >> 1) * 4 - 1));
    gl_Position = vec4(p, 0.0, 1.0);
}
)";
// Pixel (x, y) samples `tex` at the uv (and level of detail, for textureLod) stored at (x, y) of `uvs`.
constexpr const char* kFragment = R"(#version 410 core
uniform sampler2D tex;
uniform sampler2D uvs;
uniform int with_lod;
out vec4 colour;
void main() {
    vec4 q = texelFetch(uvs, ivec2(gl_FragCoord.xy), 0);
    colour = with_lod != 0 ? textureLod(tex, q.xy, q.z) : texture(tex, q.xy);
}
)";

// A deterministic texture of varied colours in [0, 1].
TextureImage pseudoRandomTexture(int width, int height, std::uint32_t seed) {
    TextureImage image;
    image.width = width;
    image.height = height;
    std::uint32_t state = seed;
    const auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / 16777216.0f;
    };
    for (int i = 0; i < width * height; ++i) image.texels.emplace_back(next(), next(), next(), next());
    return image;
}

struct Query {
    glm::vec2 uv;
    float lod = 0.0f;
};

class GlTexture : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        ShaderSource vs{kVertex, {"texture_test.vert"}, "texture test"};
        ShaderSource fs{kFragment, {"texture_test.frag"}, "texture test"};
        program_ = Program::link(Shader::compile(ShaderStage::Vertex, vs), Shader::compile(ShaderStage::Fragment, fs));
        vertex_array_ = VertexArray::create();
    }
    void TearDown() override {
        program_.reset();
        vertex_array_.reset();
        GlTest::TearDown();
    }

    // The GPU's sample of `texture` at every query (one pixel each).
    std::vector<glm::dvec4> sampleOnGpu(const Texture2D& texture, const std::vector<Query>& queries, bool with_lod) {
        const int width = static_cast<int>(queries.size());
        TextureImage uv_image;
        uv_image.width = width;
        uv_image.height = 1;
        for (const Query& q : queries) uv_image.texels.emplace_back(q.uv.x, q.uv.y, q.lod, 0.0f);
        const Texture2D uvs = Texture2D::upload(uv_image, {Wrap::Clamp, Filter::Nearest, 1.0f});
        const Texture2D target = Texture2D::create(GL_RGBA32F, width, 1);
        Framebuffer framebuffer = Framebuffer::create();
        framebuffer.attach(GL_COLOR_ATTACHMENT0, target);
        framebuffer.checkComplete();
        glViewport(0, 0, width, 1);
        glUseProgram(program_.id());
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture.id());
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, uvs.id());
        glUniform1i(program_.uniformLocation("tex"), 0);
        glUniform1i(program_.uniformLocation("uvs"), 1);
        glUniform1i(program_.uniformLocation("with_lod"), with_lod ? 1 : 0);
        glBindVertexArray(vertex_array_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        std::vector<float> pixels(static_cast<std::size_t>(width) * 4);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glReadPixels(0, 0, width, 1, GL_RGBA, GL_FLOAT, pixels.data());
        glBindVertexArray(0);
        glBindTexture(GL_TEXTURE_2D, 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glUseProgram(0);
        std::vector<glm::dvec4> out;
        for (int i = 0; i < width; ++i) {
            out.emplace_back(pixels[4 * i], pixels[4 * i + 1], pixels[4 * i + 2], pixels[4 * i + 3]);
        }
        return out;
    }

    static double maxDifference(const std::vector<glm::dvec4>& a, const std::vector<glm::dvec4>& b) {
        double worst = 0.0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(a[i][c] - b[i][c]));
        }
        return worst;
    }

    Program program_;
    VertexArray vertex_array_;
};

// uvs whose texel-space fractions (s w - 0.5, t h - 0.5) are multiples of 1/16, over [-1.5, 2.5]: every
// wrap region, the edges, texel centres and borders. GPUs keep bilinear weights to 8 bits at least, so
// at these fractions the weights are exact and the comparison tests the definitions themselves.
std::vector<Query> gridQueries(int width, int height) {
    std::vector<Query> queries;
    for (int k = -24 * width; k <= 40 * width; k += 5) {
        const double s = (k / 16.0 + 0.5) / width;
        const int m = (k * 7) % (64 * height) - 24 * height;
        const double t = (m / 16.0 + 0.5) / height;
        queries.push_back({glm::vec2(static_cast<float>(s), static_cast<float>(t))});
    }
    return queries;
}

// Nearest needs uvs off the texel borders, where float rounding on either side picks a neighbour.
std::vector<Query> nearestQueries(int width, int height) {
    std::vector<Query> queries;
    for (const Query& q : gridQueries(width, height)) {
        const double fs = q.uv.x * width - std::floor(q.uv.x * width);
        const double ft = q.uv.y * height - std::floor(q.uv.y * height);
        if (fs > 0.01 && fs < 0.99 && ft > 0.01 && ft < 0.99) queries.push_back(q);
    }
    return queries;
}

TEST_F(GlTexture, NearestAndLinearMatchTheCpuSamplerForEveryWrap) {
    // Power-of-two sizes keep s * w exact in float on both sides.
    const TextureImage image = pseudoRandomTexture(8, 4, 7u);
    const MipChain chain = buildMipChain(image);
    for (Wrap wrap : {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror}) {
        for (Filter filter : {Filter::Nearest, Filter::Linear}) {
            const Texture2D texture = Texture2D::upload(image, {wrap, filter, 16.0f});
            EXPECT_FALSE(texture.mipmapped());
            const std::vector<Query> queries =
                filter == Filter::Nearest ? nearestQueries(image.width, image.height) : gridQueries(image.width, image.height);
            ASSERT_GT(queries.size(), 50u);
            const std::vector<glm::dvec4> gpu = sampleOnGpu(texture, queries, false);
            std::vector<glm::dvec4> cpu;
            TextureMap map;
            map.wrap = wrap;
            map.filter = filter;
            for (const Query& q : queries) cpu.push_back(sampleMap(map, chain, glm::dvec2(q.uv)));
            const double error = maxDifference(gpu, cpu);
            EXPECT_LE(error, 1e-4) << toString(wrap) << " " << toString(filter);
            std::cout << "[ texture  ] " << toString(filter) << " " << toString(wrap) << ": max |GPU - CPU| = " << error
                      << " over " << queries.size() << " samples\n";
        }
    }
}

TEST_F(GlTexture, LinearAtArbitraryFractionsShowsTheDriversWeightPrecision) {
    // A texture that is not a power of two and uvs at arbitrary fractions: the difference is the GPU's
    // precision of the bilinear weights (8 bits is the least Direct3D allows: 1/256 of a texel step,
    // at most 1/512 of the range here), reported and bounded by that.
    const TextureImage image = pseudoRandomTexture(5, 3, 11u);
    const MipChain chain = buildMipChain(image);
    std::vector<Query> queries;
    std::uint32_t state = 3u;
    for (int i = 0; i < 256; ++i) {
        state = state * 1664525u + 1013904223u;
        const float s = static_cast<float>(state >> 8) / 16777216.0f * 4.0f - 1.5f;
        state = state * 1664525u + 1013904223u;
        const float t = static_cast<float>(state >> 8) / 16777216.0f * 4.0f - 1.5f;
        queries.push_back({{s, t}});
    }
    for (Wrap wrap : {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror}) {
        const Texture2D texture = Texture2D::upload(image, {wrap, Filter::Linear, 1.0f});
        const std::vector<glm::dvec4> gpu = sampleOnGpu(texture, queries, false);
        std::vector<glm::dvec4> cpu;
        for (const Query& q : queries) cpu.push_back(sampleLinear(image, glm::dvec2(q.uv), wrap));
        const double error = maxDifference(gpu, cpu);
        EXPECT_LE(error, 1.0 / 256.0) << toString(wrap);
        std::cout << "[ texture  ] linear " << toString(wrap) << " at arbitrary uvs: max |GPU - CPU| = " << error << "\n";
    }
}

TEST_F(GlTexture, GeneratedMipmapsAreTheBoxFilteredChainAndTrilinearBlendsThem) {
    const TextureImage image = pseudoRandomTexture(16, 8, 5u);
    const MipChain chain = buildMipChain(image);
    const Texture2D texture = Texture2D::upload(image, {Wrap::Repeat, Filter::Trilinear, 1.0f});
    EXPECT_TRUE(texture.mipmapped());
    glBindTexture(GL_TEXTURE_2D, texture.id());
    double worst_level = 0.0;
    for (std::size_t k = 0; k < chain.levels.size(); ++k) {
        const TextureImage& level = chain.levels[k];
        GLint w = 0, h = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, static_cast<GLint>(k), GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, static_cast<GLint>(k), GL_TEXTURE_HEIGHT, &h);
        ASSERT_EQ(w, level.width) << "level " << k;
        ASSERT_EQ(h, level.height) << "level " << k;
        std::vector<float> texels(level.texels.size() * 4);
        glGetTexImage(GL_TEXTURE_2D, static_cast<GLint>(k), GL_RGBA, GL_FLOAT, texels.data());
        for (std::size_t i = 0; i < level.texels.size(); ++i) {
            for (int c = 0; c < 4; ++c) {
                worst_level = std::max(worst_level, std::abs(static_cast<double>(texels[4 * i + c]) - level.texels[i][c]));
            }
        }
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    EXPECT_LE(worst_level, 1e-6) << "glGenerateMipmap is the 2x2 box filter of the linear values";
    std::cout << "[ texture  ] glGenerateMipmap vs the CPU chain: max difference " << worst_level << "\n";

    // Trilinear at given levels of detail (quarter steps, which GPUs keep exactly).
    std::vector<Query> queries;
    std::vector<glm::dvec4> cpu;
    const std::vector<Query> grid = gridQueries(image.width, image.height);
    for (std::size_t i = 0; i < grid.size(); ++i) {
        const float lod = static_cast<float>(i % 22) * 0.25f - 0.5f;  // -0.5 .. 4.75 (the last level is 4)
        queries.push_back({grid[i].uv, lod});
        const double d = std::exp2(static_cast<double>(lod)) / image.width;  // rho = 2^lod
        cpu.push_back(sampleTrilinear(chain, glm::dvec2(grid[i].uv), {{d, 0.0}, {0.0, 0.0}}, Wrap::Repeat));
    }
    const double error = maxDifference(sampleOnGpu(texture, queries, true), cpu);
    EXPECT_LE(error, 1e-4);
    std::cout << "[ texture  ] trilinear at quarter-step levels: max |GPU - CPU| = " << error << "\n";
}

TEST_F(GlTexture, HalfFloatStorageKeepsElevenSignificantBits) {
    const TextureImage image = pseudoRandomTexture(4, 4, 9u);
    const Texture2D texture = Texture2D::upload(image, {Wrap::Clamp, Filter::Nearest, 1.0f}, TexelStorage::Float16);
    std::vector<float> texels(image.texels.size() * 4);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, texels.data());
    glBindTexture(GL_TEXTURE_2D, 0);
    double worst = 0.0;
    for (std::size_t i = 0; i < image.texels.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            const double value = image.texels[i][c];
            // Under one half-precision step: relative 2^-10 for normal halves (a driver may truncate
            // rather than round: llvmpipe does); below 2^-14 halves are denormal, with step 2^-24.
            const double allowed = std::max(std::abs(value) * std::exp2(-10.0), std::exp2(-24.0));
            EXPECT_LE(std::abs(texels[4 * i + c] - value), allowed) << "texel " << i << " channel " << c;
            worst = std::max(worst, std::abs(texels[4 * i + c] - value));
        }
    }
    std::cout << "[ texture  ] RGBA16F storage: max rounding " << worst << "\n";
}

TEST_F(GlTexture, SettingsAndAnisotropyAreAppliedAndBadImagesAreRefused) {
    const float anisotropy = maxTextureAnisotropy();
    EXPECT_GE(anisotropy, 1.0f);
    std::cout << "[ texture  ] max anisotropy " << anisotropy << " (" << context_->description() << ")\n";
    Texture2D texture = Texture2D::upload(pseudoRandomTexture(4, 4, 1u), {Wrap::Mirror, Filter::Linear, 16.0f});
    glBindTexture(GL_TEXTURE_2D, texture.id());
    GLint value = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &value);
    EXPECT_EQ(value, GL_MIRRORED_REPEAT);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &value);
    EXPECT_EQ(value, GL_LINEAR);
    texture.setSampling({Wrap::Clamp, Filter::Trilinear, 8.0f});
    EXPECT_TRUE(texture.mipmapped());
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &value);
    EXPECT_EQ(value, GL_CLAMP_TO_EDGE);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &value);
    EXPECT_EQ(value, GL_LINEAR_MIPMAP_LINEAR);
    if (anisotropy > 1.0f) {
        GLfloat applied = 0.0f;
        glGetTexParameterfv(GL_TEXTURE_2D, 0x84FE, &applied);  // GL_TEXTURE_MAX_ANISOTROPY
        EXPECT_EQ(applied, std::min(8.0f, anisotropy));
    }
    glBindTexture(GL_TEXTURE_2D, 0);

    TextureImage wrong = pseudoRandomTexture(4, 4, 1u);
    wrong.texels.pop_back();
    EXPECT_THROW(Texture2D::upload(wrong, {}), std::runtime_error);
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    TextureImage too_wide;
    too_wide.width = max_size + 1;
    too_wide.height = 1;
    too_wide.texels.resize(static_cast<std::size_t>(max_size) + 1);
    try {
        Texture2D::upload(too_wide, {});
        ADD_FAILURE() << "no error for a texture over GL_MAX_TEXTURE_SIZE";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("GL_MAX_TEXTURE_SIZE"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace shadelab::gl
