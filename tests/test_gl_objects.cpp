// GL objects: move-only RAII, empty states, compile/link errors that name the file and line.
#include "shadelab/gl_objects.h"
#include "shader_variant.h"
#include "gl_test_context.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <type_traits>

namespace shadelab::gl {
namespace {

// Copying a GL object would delete its id twice; moving must be possible and never throw.
template <typename T>
constexpr bool isMoveOnly = !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T> &&
                            std::is_nothrow_move_constructible_v<T> && std::is_nothrow_move_assignable_v<T>;
static_assert(isMoveOnly<Buffer>);
static_assert(isMoveOnly<VertexArray>);
static_assert(isMoveOnly<Shader>);
static_assert(isMoveOnly<Program>);
static_assert(isMoveOnly<Texture2D>);
static_assert(isMoveOnly<Renderbuffer>);
static_assert(isMoveOnly<Framebuffer>);

// No context exists in this test: the empty state must not touch GL, not even in the destructor.
TEST(GlObjectsWithoutContext, DefaultConstructedObjectsAreEmpty) {
    Buffer buffer;
    Program program;
    Framebuffer framebuffer;
    EXPECT_EQ(buffer.id(), 0u);
    EXPECT_EQ(program.id(), 0u);
    EXPECT_EQ(framebuffer.id(), 0u);
    EXPECT_FALSE(static_cast<bool>(buffer));
    Buffer moved = std::move(buffer);
    EXPECT_EQ(moved.id(), 0u);
}

TEST(GlObjectsWithoutContext, InfoLogPositionsAreTranslatedToFileNames) {
    const std::vector<std::string> files{"<variant defines>", "surface.frag", "lighting.glsl"};
    const std::string log = "2:41(12): error: syntax error, unexpected IDENTIFIER\n"
                            "1:7(3): warning: unused\n"
                            "9:1(1): error: unknown string number stays as it is\n"
                            "0(5) : error C0000: NVIDIA style\n";
    const std::string translated = translateInfoLog(log, files);
    EXPECT_NE(translated.find("lighting.glsl:41(12): error: syntax error"), std::string::npos) << translated;
    EXPECT_NE(translated.find("surface.frag:7(3): warning"), std::string::npos) << translated;
    EXPECT_NE(translated.find("9:1(1): error"), std::string::npos) << translated;
    EXPECT_NE(translated.find("<variant defines>:5) : error C0000"), std::string::npos) << translated;
}

class GlObjects : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = createTestContext(); }
    static void TearDownTestSuite() { context_.reset(); }
    void SetUp() override { context_->makeCurrent(); }
    void TearDown() override { EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << glErrorName(glGetError()); }

    static std::unique_ptr<GlContext> context_;
};
std::unique_ptr<GlContext> GlObjects::context_;

TEST_F(GlObjects, ContextIsCoreProfile41OrNewer) {
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    EXPECT_GE(major * 10 + minor, 41);
    GLint profile = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_TRUE(backendOf(*context_).has_value()) << context_->description();
    std::cout << "[ context  ] " << context_->description() << "\n";
}

TEST_F(GlObjects, MoveTransfersTheIdAndLeavesTheSourceEmpty) {
    Buffer a = Buffer::create();
    const GLuint id = a.id();
    ASSERT_NE(id, 0u);
    Buffer b = std::move(a);
    EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): the moved-from state is the contract
    EXPECT_EQ(b.id(), id);
    Buffer c;
    c = std::move(b);
    EXPECT_EQ(b.id(), 0u);  // NOLINT(bugprone-use-after-move)
    EXPECT_EQ(c.id(), id);
}

TEST_F(GlObjects, DestructorDeletesAndReleaseGivesUp) {
    GLuint kept = 0;
    GLuint deleted = 0;
    {
        Texture2D texture = Texture2D::create(GL_RGBA32F, 4, 4);
        Texture2D other = Texture2D::create(GL_RGBA32F, 4, 4);
        deleted = texture.id();
        kept = other.release();
        EXPECT_EQ(other.id(), 0u);
        EXPECT_EQ(glIsTexture(deleted), GL_TRUE);
    }
    EXPECT_EQ(glIsTexture(deleted), GL_FALSE);
    EXPECT_EQ(glIsTexture(kept), GL_TRUE);
    glDeleteTextures(1, &kept);
}

TEST_F(GlObjects, CompileErrorNamesStageFileAndLine) {
    // Source string 1 is "broken.vert"; the error is on its third line.
    ShaderSource source;
    source.label = "test";
    source.file_names = {"<variant defines>", "broken.vert"};
    source.text = "#version 410 core\n#define X 1\n#line 1 1\nvoid main() {\n    gl_Position = vec4(0.0);\n"
                  "    this is not glsl;\n}\n";
    try {
        Shader::compile(ShaderStage::Vertex, source);
        FAIL() << "a syntax error compiled";
    } catch (const ShaderError& e) {
        EXPECT_EQ(e.stage(), "vertex");
        EXPECT_EQ(e.file(), "broken.vert");
        EXPECT_EQ(e.line(), 3) << e.what();
        EXPECT_NE(std::string(e.what()).find("broken.vert:3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("vertex shader 'test'"), std::string::npos) << e.what();
        EXPECT_FALSE(e.log().empty());
    }
}

TEST_F(GlObjects, AssembledIncludesMapErrorsToTheIncludedFile) {
    // The real chunks, joined as the renderer joins them: an error in an included file must point at
    // that file, and one after the include back at the main file, at the right lines.
    const ShaderLibrary library = ShaderLibrary::embedded();
    const ShaderSource joined = assembleStage(library, "surface.frag", variantDefines(VariantKey{}), "default");
    ASSERT_GE(joined.file_names.size(), 4u);
    EXPECT_EQ(joined.file_names[1], "surface.frag");
    EXPECT_NO_THROW(Shader::compile(ShaderStage::Fragment, joined));

    ShaderSource broken = joined;
    // Break the last line of surface.frag ("}"), which follows two includes.
    const std::size_t last_brace = broken.text.rfind('}');
    broken.text.insert(last_brace, "error_here\n");
    const std::string& frag = library.text("surface.frag");
    const int frag_lines = static_cast<int>(std::count(frag.begin(), frag.end(), '\n'));
    try {
        Shader::compile(ShaderStage::Fragment, broken);
        FAIL() << "a syntax error compiled";
    } catch (const ShaderError& e) {
        EXPECT_EQ(e.file(), "surface.frag") << e.what();
        // The inserted line takes the closing brace's line number (or the next, if the driver reports
        // the token after it).
        EXPECT_GE(e.line(), frag_lines) << e.what();
        EXPECT_LE(e.line(), frag_lines + 1) << e.what();
    }
}

TEST_F(GlObjects, LinkErrorThrowsAndNamesTheLinkStage) {
    // The stages disagree on the varying's type: each compiles, the pair cannot link.
    ShaderSource vertex{"#version 410 core\nout vec4 v_value;\n"
                        "void main() { v_value = vec4(1.0); gl_Position = vec4(0.0); }\n",
                        {"<defines>"},
                        "link test"};
    ShaderSource fragment{"#version 410 core\nin vec3 v_value;\nout vec4 o;\n"
                          "void main() { o = vec4(v_value, 1.0); }\n",
                          {"<defines>"},
                          "link test"};
    const Shader vs = Shader::compile(ShaderStage::Vertex, vertex);
    const Shader fs = Shader::compile(ShaderStage::Fragment, fragment);
    try {
        Program::link(vs, fs, {}, "link test");
        FAIL() << "mismatched interfaces linked";
    } catch (const ShaderError& e) {
        EXPECT_EQ(e.stage(), "link");
        EXPECT_NE(std::string(e.what()).find("program 'link test' failed to link"), std::string::npos) << e.what();
    }
}

TEST_F(GlObjects, IncompleteFramebufferIsReportedByName) {
    Framebuffer framebuffer = Framebuffer::create();
    try {
        framebuffer.checkComplete();
        FAIL() << "an attachment-less framebuffer was complete";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT"), std::string::npos)
            << e.what();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

TEST_F(GlObjects, CompleteFloatFramebufferRoundTripsAClearColour) {
    Framebuffer framebuffer = Framebuffer::create();
    Texture2D color = Texture2D::create(GL_RGBA32F, 8, 8);
    Renderbuffer depth = Renderbuffer::create(GL_DEPTH_COMPONENT24, 8, 8);
    framebuffer.attach(GL_COLOR_ATTACHMENT0, color);
    framebuffer.attach(GL_DEPTH_ATTACHMENT, depth);
    EXPECT_NO_THROW(framebuffer.checkComplete());
    // A float target keeps values outside [0, 1]: the renderer relies on this for unclamped colour.
    const GLfloat value[4] = {2.5f, -0.25f, 0.125f, 1.0f};
    glClearBufferfv(GL_COLOR, 0, value);
    GLfloat read[4] = {};
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(3, 3, 1, 1, GL_RGBA, GL_FLOAT, read);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(read[i], value[i]);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace
}  // namespace shadelab::gl
