// The headless backends side by side: names and the SHADELAB_GL_BACKEND variable, each built-in
// backend's context, and the same presets rendered on EGL and on OSMesa in one process agreeing.
#include "shadelab/gl_api.h"
#include "file_text.h"
#include "image_compare.h"
#include "gl_test_context.h"
#include "shadelab/gl_loader.h"
#include "shadelab/headless_context.h"
#include "shadelab/preset.h"
#include "shadelab/renderer.h"
#if SHADELAB_TEST_HAVE_EGL
#include "shadelab/egl_context.h"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

constexpr GlBackend kBackends[] = {GlBackend::Egl, GlBackend::OsMesa};

// Sets an environment variable for one scope and puts the old value back.
class ScopedEnvironment {
public:
    ScopedEnvironment(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        ::setenv(name, value, 1);
    }
    ~ScopedEnvironment() {
        if (old_) ::setenv(name_, old_->c_str(), 1);
        else ::unsetenv(name_);
    }

private:
    const char* name_;
    std::optional<std::string> old_;
};

TEST(GlBackends, NamesRoundTripAndAnythingElseIsRefused) {
    for (const GlBackend backend : {GlBackend::Auto, GlBackend::Egl, GlBackend::OsMesa})
        EXPECT_EQ(parseGlBackend(toString(backend)), backend);
    EXPECT_EQ(parseGlBackend("EGL"), std::nullopt);
    EXPECT_EQ(parseGlBackend(""), std::nullopt);
    EXPECT_EQ(parseGlBackend("glx"), std::nullopt);
    EXPECT_EQ(badGlBackendMessage("--backend", "glx"), "--backend: expected egl, osmesa or auto, got \"glx\"");
    EXPECT_TRUE(isBuiltIn(GlBackend::Auto));
    EXPECT_TRUE(isBuiltIn(GlBackend::Egl) || isBuiltIn(GlBackend::OsMesa));
}

TEST(GlBackends, TheTestVariableChoosesTheBackendAndABadValueNamesIt) {
    {
        const ScopedEnvironment unset("SHADELAB_GL_BACKEND", "");
        EXPECT_EQ(testGlBackend(), GlBackend::Auto);
    }
    {
        const ScopedEnvironment egl("SHADELAB_GL_BACKEND", "osmesa");
        EXPECT_EQ(testGlBackend(), GlBackend::OsMesa);
    }
    const ScopedEnvironment bad("SHADELAB_GL_BACKEND", "vulkan");
    try {
        testGlBackend();
        FAIL() << "a bad SHADELAB_GL_BACKEND was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("SHADELAB_GL_BACKEND: expected egl, osmesa or auto, got \"vulkan\""),
                  std::string::npos)
            << e.what();
    }
}

TEST(GlBackends, ABackendLeftOutOfTheBuildSaysSo) {
    for (const GlBackend backend : kBackends) {
        if (isBuiltIn(backend)) continue;
        try {
            createHeadlessContext(backend);
            ADD_FAILURE() << toString(backend) << " started although it is not built in";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("this build has no"), std::string::npos) << e.what();
        }
    }
    if (isBuiltIn(GlBackend::Egl) && isBuiltIn(GlBackend::OsMesa)) GTEST_SKIP() << "both backends are built in";
}

// Each built-in backend: a current context that says which backend it is, with a complete
// kDefaultBufferSize-square default framebuffer bound.
void checkBackend(GlBackend backend) {
    if (!isBuiltIn(backend)) GTEST_SKIP() << toString(backend) << " is not built in";
    const auto context = createHeadlessContext(backend);
    EXPECT_EQ(backendOf(*context), backend);
    EXPECT_FALSE(context->description().empty());
    std::cout << toString(backend) << ": " << context->description() << "\n";
    // The version and profile: loadGlFunctions() refuses anything below 4.1 core, and
    // GlObjects.ContextIsCoreProfile41OrNewer checks them on the backend it is given.
    GLint viewport[4] = {};
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(viewport[2], GlContext::kDefaultBufferSize);
    EXPECT_EQ(viewport[3], GlContext::kDefaultBufferSize);
    EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
    context->makeCurrent();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(GlBackends, EglGivesACoreContext) { checkBackend(GlBackend::Egl); }
TEST(GlBackends, OsMesaGivesACoreContext) { checkBackend(GlBackend::OsMesa); }

#if SHADELAB_TEST_HAVE_EGL
// The device platform, asked for explicitly: a GPU where there is one, otherwise Mesa's software device.
TEST(GlBackends, EglDevicePlatformRenders) {
    std::unique_ptr<EglContext> context;
    try {
        context = EglContext::create(EglPlatform::Device);
    } catch (const std::runtime_error& e) {
        GTEST_SKIP() << "no EGL device: " << e.what();
    }
    EXPECT_EQ(context->platform(), EglPlatform::Device);
    EXPECT_NE(context->description().find("device platform"), std::string::npos) << context->description();
    std::cout << context->description() << "\n";
    Renderer renderer;
    const Image image = renderer.renderImage(defaultScene(), 32, 24);
    EXPECT_TRUE(std::any_of(image.pixels.begin(), image.pixels.end(), [](const glm::vec4& p) { return p.r > 0.0f; }));
}

TEST(GlBackends, EglContextsMoveAndLiveSideBySide) {
    auto first = EglContext::create(EglPlatform::Surfaceless);
    EglContext moved = std::move(*first);
    first.reset();  // a moved-from context releases nothing
    auto second = EglContext::create(EglPlatform::Surfaceless);
    second.reset();  // the display stays initialised for `moved`
    moved.makeCurrent();
    Renderer renderer;
    EXPECT_EQ(renderer.renderImage(defaultScene(), 8, 8).width, 8);
}
#endif

struct Rendered {
    std::string name;
    Image image;
};

// Thrown only when the backend's context cannot be made, so that a failing render is a failure, not a skip.
struct NoContext : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::vector<Rendered> renderExamples(GlBackend backend, int width, int height) {
    std::unique_ptr<GlContext> context;
    try {
        context = createHeadlessContext(backend);
    } catch (const std::runtime_error& e) {
        throw NoContext(e.what());
    }
    Renderer renderer;
    std::vector<Rendered> images;
    std::vector<fs::path> presets;
    // Every preset, the lecture's steps and the challenges' targets included; their two index files
    // are not presets.
    for (const auto& entry : fs::recursive_directory_iterator(SHADELAB_EXAMPLES_DIR)) {
        if (entry.path().extension() != ".json") continue;
        const std::string text = testing::readFileText(entry.path());
        if (text.find("\"shadelab_lecture\"") != std::string::npos || text.find("\"shadelab_challenges\"") != std::string::npos)
            continue;
        presets.push_back(entry.path());
    }
    std::sort(presets.begin(), presets.end());
    for (const fs::path& preset : presets) {
        const LoadedPreset loaded = loadPreset(preset);
        images.push_back({preset.lexically_relative(SHADELAB_EXAMPLES_DIR).string(),
                          renderer.renderImage({loaded.scene, loaded.resolved()}, width, height)});
    }
    return images;
}

// One context at a time: OSMesa's, destroyed, then EGL's. llvmpipe behind both should give the same
// pixels; the requirement is 1/255.
TEST(GlBackends, EveryExampleRendersTheSameOnEglAndOsMesa) {
    for (const GlBackend backend : kBackends)
        if (!isBuiltIn(backend)) GTEST_SKIP() << toString(backend) << " is not built in";
    constexpr int kWidth = 96, kHeight = 72;
    std::vector<Rendered> osmesa, egl;
    try {
        osmesa = renderExamples(GlBackend::OsMesa, kWidth, kHeight);
        egl = renderExamples(GlBackend::Egl, kWidth, kHeight);
    } catch (const NoContext& e) {
        GTEST_SKIP() << "a backend cannot start here: " << e.what();
    }
    ASSERT_EQ(osmesa.size(), egl.size());
    ASSERT_FALSE(osmesa.empty());
    double worst = 0.0;
    for (std::size_t i = 0; i < osmesa.size(); ++i) {
        const Image& a = osmesa[i].image;
        const Image& b = egl[i].image;
        ASSERT_EQ(a.pixels.size(), b.pixels.size()) << osmesa[i].name;
        const double max_difference = testing::largestDifference(a, b);
        EXPECT_LE(max_difference, 1.0 / 255.0) << osmesa[i].name;
        worst = std::max(worst, max_difference);
    }
    std::cout << osmesa.size() << " presets at " << kWidth << "x" << kHeight
              << ": max |OSMesa - EGL| = " << worst << " (" << worst * 255.0 << "/255)\n";
    RecordProperty("max_abs_difference", std::to_string(worst));
}

}  // namespace
}  // namespace shadelab
