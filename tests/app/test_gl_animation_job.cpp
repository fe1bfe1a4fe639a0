// AnimationJob on the headless backend (gl tier): the job behind `shadelab-render --animate` and the
// explorer's Animate window renders one frame per call, and what it writes is the render of each
// planned frame (compared with renders the test makes itself from planAnimation's scenes).
#include "common/animation_job.h"
#include "gl_test_context.h"

#include "shadelab/animation.h"
#include "shadelab/image.h"
#include "shadelab/renderer.h"
#include "shadelab/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace shadelab::app {
namespace {

namespace fs = std::filesystem;

class TempFolder {
public:
    TempFolder() : path_(fs::temp_directory_path() / ("shadelab-animation-job-" + std::to_string(::getpid()))) {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempFolder() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

// Largest |a - b| over RGB, `a` clamped to [0, 1] as an 8-bit PNG holds it.
float maxRgbDifference(const Image& a, const Image& b) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    if (a.pixels.size() != b.pixels.size()) return INFINITY;
    float worst = 0.0f;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(std::clamp(a.pixels[i][c], 0.0f, 1.0f) - b.pixels[i][c]));
    }
    return worst;
}

AnimationRequest request(const std::string& output, int frames) {
    AnimationRequest r;
    r.argument = "material.shininess=5:200";
    r.frames = frames;
    r.width = 48;
    r.height = 32;
    EXPECT_FALSE(checkAnimationOutput(output, r.output).has_value()) << output;
    return r;
}

TEST(AnimationJob, RendersOneFramePerCallAndWritesThePlannedFrames) {
    const auto context = createTestContext();
    TempFolder folder;
    const std::string pattern = (folder.path() / "shininess-%03d.png").string();
    const Scene base = defaultScene();
    AnimationJob job(base, folder.path(), "test", request(pattern, 3), false);
    ASSERT_EQ(job.frameCount(), 3);
    Renderer renderer;
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(job.framesDone(), i);
        EXPECT_FALSE(job.allRendered());
        job.renderNext(renderer);
        EXPECT_TRUE(fs::exists(framePath(pattern, i + 1))) << "frame " << i + 1 << " is written as it is rendered";
        EXPECT_FALSE(fs::exists(framePath(pattern, i + 2)));
    }
    EXPECT_TRUE(job.allRendered());
    const std::string message = job.finish();
    EXPECT_NE(message.find("wrote 3 frames"), std::string::npos) << message;
    EXPECT_NE(message.find("material.shininess = 5 ... material.shininess = 200"), std::string::npos) << message;
    EXPECT_EQ(base, defaultScene()) << "the job works on its own copy";

    const std::vector<AnimationFrame> planned = planAnimation(base, "material.shininess=5:200", 3, folder.path(), "test");
    for (int i = 0; i < 3; ++i) {
        const Image expected = renderer.renderImage(planned[static_cast<std::size_t>(i)].scene, 48, 32);
        const Image written = readPng(framePath(pattern, i + 1));
        EXPECT_LE(maxRgbDifference(expected, written), 0.5f / 255.0f + 1e-6f) << "frame " << i + 1;
    }
    EXPECT_GT(maxRgbDifference(readPng(framePath(pattern, 1)), readPng(framePath(pattern, 3))), 0.05f)
        << "the highlight changes from the first frame to the last";
}

TEST(AnimationJob, WritesOneGifWhenItIsFinished) {
    const auto context = createTestContext();
    TempFolder folder;
    const fs::path gif = folder.path() / "shininess.gif";
    AnimationJob job(defaultScene(), folder.path(), "test", request(gif.string(), 4), false);
    Renderer renderer;
    while (!job.allRendered()) job.renderNext(renderer);
    EXPECT_FALSE(fs::exists(gif)) << "nothing is written before finish()";
    const std::string message = job.finish();
    EXPECT_NE(message.find("(4 frames at 25 fps, 48x32"), std::string::npos) << message;
    std::ifstream in(gif, std::ios::binary);
    std::string magic(6, '\0');
    in.read(magic.data(), 6);
    EXPECT_EQ(magic, "GIF89a");
}

TEST(AnimationJob, RefusesABadAnimationBeforeAnyWork) {
    AnimationOutput out;
    EXPECT_TRUE(checkAnimationOutput("one.png", out).has_value()) << "a single image holds no animation";
    EXPECT_TRUE(checkAnimationOutput("a-%d.gif", out).has_value());
    EXPECT_FALSE(checkAnimationOutput("frames-%03d.png", out).has_value());
    TempFolder folder;
    AnimationRequest bad_fps = request((folder.path() / "a.gif").string(), 3);
    bad_fps.fps = 0;
    EXPECT_THROW(AnimationJob(defaultScene(), folder.path(), "test", bad_fps, false), AnimationError);
    AnimationRequest bad_field = request((folder.path() / "a.gif").string(), 3);
    bad_field.argument = "model=phong:blinn";
    EXPECT_THROW(AnimationJob(defaultScene(), folder.path(), "test", bad_field, false), AnimationError);
    EXPECT_TRUE(fs::is_empty(folder.path())) << "a refused animation writes nothing";
}

}  // namespace
}  // namespace shadelab::app
