// Animations (animation.h) and their GIFs (gif_writer.h): the frames' values, the orbit's geometry,
// the refusals, and a GIF that decodes back to its frames.
#include "shadelab/animation.h"
#include "shadelab/gif_writer.h"
#include "shadelab/image.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

std::string errorOf(const std::string& argument, int frames) {
    try {
        planAnimation(defaultScene(), argument, frames, {}, "scene");
    } catch (const AnimationError& e) {
        return e.what();
    }
    ADD_FAILURE() << argument << " was accepted";
    return {};
}

TEST(Animation, NumbersAndArraysGoLinearlyFromFromToTo) {
    const auto frames = planAnimation(defaultScene(), "material.shininess=5:500", 4, {}, "scene");
    ASSERT_EQ(frames.size(), 4u);
    EXPECT_DOUBLE_EQ(frames[0].scene.objects[0].material.shininess, 5.0);
    EXPECT_DOUBLE_EQ(frames[1].scene.objects[0].material.shininess, 170.0);
    EXPECT_DOUBLE_EQ(frames[3].scene.objects[0].material.shininess, 500.0);
    EXPECT_EQ(frames[3].label, "material.shininess = 500");
    const auto colours = planAnimation(defaultScene(), "lights[0].color=[1,0,0]:[0,0,1]", 3, {}, "scene");
    EXPECT_EQ(colours[1].scene.lights[0].color, (Vec3{0.5, 0.0, 0.5}));
    EXPECT_EQ(planAnimation(defaultScene(), "material.shininess=5:500", 1, {}, "scene")[0].scene.objects[0].material.shininess, 5.0);
}

TEST(Animation, AnOrbitTurnsAboutTheTargetKeepingHeightAndRadiusAndAWholeTurnLoops) {
    Scene base = defaultScene();
    base.camera.target = {1.0, 0.0, 0.0};
    base.lights[0].type = LightType::Point;
    base.lights[0].position = {3.0, 2.0, 0.0};  // 2 from the target, along +x
    const auto frames = planAnimation(base, "lights[0].orbit=0:360", 4, {}, "scene");
    ASSERT_EQ(frames.size(), 4u);
    // t = i / 4 for a whole turn: 0, 90, 180, 270 degrees, never 360 (the same as 0).
    EXPECT_EQ(frames[3].label, "lights[0].orbit = 270°");
    const Vec3 quarter = frames[1].scene.lights[0].position;  // +x turned counter-clockwise from above: -z
    EXPECT_NEAR(quarter.x, 1.0, 1e-12);
    EXPECT_NEAR(quarter.y, 2.0, 1e-12);
    EXPECT_NEAR(quarter.z, -2.0, 1e-12);
    const auto camera = planAnimation(base, "camera.orbit=0:180", 2, {}, "scene");
    const Vec3 eye = camera[1].scene.camera.eye;
    EXPECT_NEAR(std::hypot(eye.x - 1.0, eye.z), std::hypot(base.camera.eye.x - 1.0, base.camera.eye.z), 1e-12);
    EXPECT_NEAR(eye.z, -base.camera.eye.z, 1e-12);
}

TEST(Animation, RefusesWhatItCannotAnimateNamingTheArgument) {
    EXPECT_NE(errorOf("material.shininess=5", 3).find("expected FIELD=FROM:TO"), std::string::npos);
    EXPECT_NE(errorOf("material.shininess=5:[1,2]", 3).find("same number of elements"), std::string::npos);
    EXPECT_NE(errorOf("model=phong:blinn", 3).find("not a number"), std::string::npos);
    EXPECT_NE(errorOf("lights[7].orbit=0:90", 3).find("light(s)"), std::string::npos);
    EXPECT_NE(errorOf("material.shininess=5:500", 0).find("--frames"), std::string::npos);
    EXPECT_NE(errorOf("material.shininess=5:500", kMaxAnimationFrames + 1).find("--frames"), std::string::npos);
    // The preset's own validation, in --animate's words.
    const std::string negative = errorOf("material.shininess=5:-5", 3);
    EXPECT_EQ(negative.rfind("--animate material.shininess=5:-5", 0), 0u) << negative;
    EXPECT_NE(negative.find("shininess"), std::string::npos) << negative;
}

Image gradient(int width, int height, float shift) {
    Image image;
    image.width = width;
    image.height = height;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.pixels.emplace_back(float(x) / (width - 1), shift, float(y) / (height - 1), 1.0f);
    return image;
}

TEST(GifWriter, WritesADecodableLoopingGifAndStatesItsError) {
    const fs::path dir = fs::temp_directory_path() / ("shadelab-gif-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    // 16 colours in all: the palette is exact.
    GifWriter exact(5);
    for (int i = 0; i < 2; ++i) exact.addFrame(gradient(4, 4, i * 1.0f));
    EXPECT_THROW(exact.addFrame(gradient(5, 4, 0.0f)), ImageError);
    const GifError8 none = exact.finish(dir / "exact.gif");
    EXPECT_EQ(none.max_abs, 0);
    EXPECT_EQ(none.rmse, 0.0);
    const Image first = readPng(dir / "exact.gif");  // stb_image decodes a GIF's first frame
    EXPECT_EQ(first.width, 4);
    EXPECT_NEAR(first.at(3, 0).r, 1.0f, 1e-6f);
    // Two smooth ramps of 256 levels each (a highlight's falloff is such a ramp): 512 colours for 256
    // palette entries, so each entry spans two neighbouring levels at most.
    GifWriter ramps(4);
    ramps.addFrame(gradient(512, 1, 0.25f));
    ramps.addFrame(gradient(512, 1, 0.75f));
    const GifError8 error = ramps.finish(dir / "ramps.gif");
    EXPECT_LE(error.max_abs, 1);
    EXPECT_LT(error.rmse, 1.0);
    std::ifstream in(dir / "ramps.gif", std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
    EXPECT_NE(bytes.find("NETSCAPE2.0"), std::string::npos);
    EXPECT_THROW(GifWriter(4).finish(dir / "empty.gif"), ImageError);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadelab
