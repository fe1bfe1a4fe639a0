// Tests of challenge mode (challenge.h): the score's definition and its monotonicity, the student's
// starting scene, and the built-in challenges.
#include "shadelab/challenge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

// A smooth, non-trivial target: a colour ramp with a bright spot.
Image targetImage(int width = 32, int height = 24) {
    Image image{width, height, {}};
    image.pixels.resize(static_cast<std::size_t>(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float spot = std::exp(-0.02f * static_cast<float>((x - 20) * (x - 20) + (y - 8) * (y - 8)));
            image.at(x, y) = {0.2f + 0.6f * x / width, 0.1f + 0.5f * y / height, 0.3f + spot, 1.0f};
        }
    return image;
}

Image scaled(const Image& image, float factor) {
    Image out = image;
    for (auto& p : out.pixels) p = {p.r * factor, p.g * factor, p.b * factor, p.a};
    return out;
}

TEST(ChallengeScore, IdenticalImagesScore100) {
    const Image target = targetImage();
    const ChallengeScore s = scoreChallenge(target, target);
    EXPECT_EQ(s.score, 100.0);
    EXPECT_EQ(s.rmse, 0.0);
    EXPECT_GT(s.rmse_of_black, 0.0);
}

TEST(ChallengeScore, BlackScoresZeroAndSoDoesAnythingFurtherOff) {
    const Image target = targetImage();
    EXPECT_EQ(challengeScore(target, scaled(target, 0.0f)), 0.0);
    EXPECT_EQ(challengeScore(target, scaled(target, 3.0f)), 0.0);  // RMSE = 2 x RMSE of black: clamped to 0
}

// attempt = (1 + e) target: RMSE = e * RMS(target) = e * RMSE(target, black), so the score is 100 (1 - e).
TEST(ChallengeScore, UniformlyTooBrightByHand) {
    const Image target = targetImage();
    EXPECT_NEAR(challengeScore(target, scaled(target, 1.1f)), 90.0, 1e-4);
    EXPECT_NEAR(challengeScore(target, scaled(target, 0.75f)), 75.0, 1e-4);
}

TEST(ChallengeScore, WorseAttemptsScoreLower) {
    const Image target = targetImage();
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.0f, 1.0f);
    Image direction = target;
    for (auto& p : direction.pixels) p = {noise(rng), noise(rng), noise(rng), 0.0f};
    double previous = 100.0;
    for (float k : {0.001f, 0.01f, 0.03f, 0.1f, 0.2f}) {
        Image attempt = target;
        for (std::size_t i = 0; i < attempt.pixels.size(); ++i) attempt.pixels[i] += k * direction.pixels[i];
        const double score = challengeScore(target, attempt);
        EXPECT_LT(score, previous) << "k = " << k;
        EXPECT_GE(score, 0.0);
        previous = score;
    }
}

TEST(ChallengeScore, AlphaIsIgnored) {
    const Image target = targetImage();
    Image attempt = target;
    for (auto& p : attempt.pixels) p.a = 0.0f;
    EXPECT_EQ(challengeScore(target, attempt), 100.0);
}

TEST(ChallengeScore, BlackTarget) {
    const Image black = scaled(targetImage(), 0.0f);
    EXPECT_EQ(challengeScore(black, black), 100.0);
    EXPECT_EQ(challengeScore(black, targetImage()), 0.0);
}

TEST(ChallengeScore, BadImages) {
    const Image target = targetImage(32, 24);
    try {
        challengeScore(target, targetImage(24, 32));
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "the attempt is 24x32 but the target is 32x24");
    }
    Image broken = target;
    broken.pixels.pop_back();
    EXPECT_THROW(challengeScore(target, broken), std::invalid_argument);
    Image nan_attempt = target;
    nan_attempt.at(3, 2).g = NAN;
    EXPECT_EQ(challengeScore(target, nan_attempt), 0.0);
    Image nan_target = target;
    nan_target.at(3, 2).r = INFINITY;
    try {
        challengeScore(nan_target, target);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "target: pixel 3, 2 is not finite");
    }
}

// ---------------------------------------------------------------- the starting scene

Scene target() {
    Scene s = defaultScene();
    s.model = LightingModel::Phong;
    s.shading = ShadingModel::Gouraud;
    s.ambient_light = {0.4, 0.4, 0.4};
    s.lights[0].color = {1.0, 0.5, 0.25};
    s.lights[0].attenuation = {1.0, 0.09, 0.032};
    return s;
}

TEST(ChallengeStart, HiddenFieldsStartAtTheirDefaultsTheRestIsKept) {
    const Scene t = target();
    Scene start = challengeStart(t, {"material"});
    EXPECT_EQ(start.objects[0].material, Material{});
    EXPECT_EQ(start.name, "Challenge: " + t.name);
    start.objects[0].material = t.objects[0].material;
    start.name = t.name;
    EXPECT_TRUE(start == t);

    start = challengeStart(t, {"material.shininess", "model", "lights[0].color", "lights[0].attenuation"});
    EXPECT_EQ(start.objects[0].material.shininess, Material{}.shininess);
    EXPECT_EQ(start.objects[0].material.diffuse, t.objects[0].material.diffuse);
    EXPECT_EQ(start.model, Scene{}.model);
    EXPECT_EQ(start.shading, t.shading);
    EXPECT_EQ(start.lights[0].color, Light{}.color);
    EXPECT_EQ(start.lights[0].attenuation, Attenuation{});
    EXPECT_EQ(start.lights[0].position, t.lights[0].position);
    EXPECT_EQ(start.lights[1], t.lights[1]);

    start = challengeStart(t, {"shading", "ambient_light", "lights[1].direction", "lights[0].position"});
    EXPECT_EQ(start.shading, Scene{}.shading);
    EXPECT_EQ(start.ambient_light, Scene{}.ambient_light);
    EXPECT_EQ(start.lights[1].direction, Light{}.direction);
    EXPECT_EQ(start.lights[0].position, Light{}.position);
}

TEST(ChallengeStart, UnknownFieldsAndMissingLightsAreNamed) {
    const Scene t = target();
    try {
        challengeStart(t, {"material", "colour"});
        FAIL() << "no exception";
    } catch (const ChallengeError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("hidden[1]: unknown field \"colour\"; hideable: material, ", 0), 0u) << e.what();
    }
    try {
        challengeStart(t, {"lights[2].color"});
        FAIL() << "no exception";
    } catch (const ChallengeError& e) {
        EXPECT_STREQ(e.what(), "hidden[0]: lights[2].color: the target has 2 lights");
    }
    EXPECT_THROW(challengeStart(t, {"lights[0].colour"}), ChallengeError);
}

TEST(ChallengeStart, RevealNamesEveryHiddenValue) {
    const Scene t = target();
    const auto lines = revealHidden(t, {"material", "lights[0].color"});
    ASSERT_EQ(lines.size(), 5u);
    EXPECT_EQ(lines[0], "material.ambient = [0.24725, 0.1995, 0.0745]");
    EXPECT_EQ(lines[3], "material.shininess = 51.2");
    EXPECT_EQ(lines[4], "lights[0].color = [1.0, 0.5, 0.25]");
}

TEST(ChallengeStart, TheScoreSeesTheAttemptFromTheTargetsCamera) {
    const Scene t = target();
    Scene attempt = challengeStart(t, {"material"});
    attempt.camera.eye = {5.0, 1.0, 2.0};
    attempt.objects[0].mesh.detail = 8;
    attempt.objects[0].transform.scale = {2.0, 2.0, 2.0};
    attempt.background = {1.0, 0.0, 0.0};
    attempt.objects[0].material.shininess = 7.0;
    const Scene scored = scoredAttempt(attempt, t);
    EXPECT_EQ(scored.camera, t.camera);
    EXPECT_EQ(scored.objects[0].mesh, t.objects[0].mesh);
    EXPECT_EQ(scored.objects[0].transform, t.objects[0].transform);
    EXPECT_EQ(scored.background, t.background);
    EXPECT_EQ(scored.objects[0].material.shininess, 7.0);
}

// ---------------------------------------------------------------- the built-in challenges

TEST(Challenges, EveryBuiltInChallengeLoadsAndHasSomethingToFind) {
    const auto challenges = loadChallenges(fs::path(SHADELAB_EXAMPLES_DIR) / "challenges" / "challenges.json");
    ASSERT_GE(challenges.size(), 4u);
    for (const Challenge& c : challenges) {
        EXPECT_GE(c.task.size(), 20u) << c.file;
        EXPECT_FALSE(c.title.empty()) << c.file;
        EXPECT_FALSE(c.hidden.empty()) << c.file;
        EXPECT_TRUE(c.preset.is_absolute()) << c.file;
        // Each hidden field on its own must start away from the target, or it gives nothing to find.
        for (const std::string& field : c.hidden) {
            Scene start = challengeStart(c.target, {field});
            start.name = c.target.name;
            EXPECT_FALSE(start == c.target) << c.file << ": hidden " << field << " already matches its default";
        }
        EXPECT_EQ(revealHidden(c.target, c.hidden).empty(), false) << c.file;
    }
}

TEST(Challenges, AnyPresetIsAChallengeOfItsMaterial) {
    const Challenge c = loadChallengePreset(fs::path(SHADELAB_EXAMPLES_DIR) / "gold-sphere.json");
    EXPECT_EQ(c.hidden, std::vector<std::string>{"material"});
    EXPECT_EQ(c.title, "Gold sphere");
    EXPECT_EQ(c.task, "Match the target image.");
}

class ChallengeIndexErrors : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("shadelab-challenge-test-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        std::ofstream(dir_ / "target.json") << R"({"shadelab": 1, "name": "T"})";
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string refusal(const std::string& json) {
        std::ofstream(dir_ / "index.json") << json;
        try {
            loadChallenges(dir_ / "index.json");
        } catch (const ChallengeError& e) {
            return e.what();
        }
        return "(accepted)";
    }
    fs::path dir_;
};

TEST_F(ChallengeIndexErrors, EachProblemIsNamed) {
    EXPECT_EQ(refusal(R"({"challenges": []})"), "index.json: shadelab_challenges: must be 1, got nothing");
    EXPECT_EQ(refusal(R"({"shadelab_challenges": 1, "challenges": []})"),
              "index.json: challenges: must be a non-empty array of {file, task, hidden}");
    EXPECT_EQ(refusal(R"({"shadelab_challenges": 1, "challenges": [{"file": "target.json"}]})"),
              "index.json: challenges[0].task: must be a non-empty string saying what to match");
    EXPECT_EQ(refusal(R"({"shadelab_challenges": 1, "challenges": [{"file": "none.json", "task": "t"}]})"),
              "index.json: challenges[0].file: file not found: " + (dir_ / "none.json").string());
    EXPECT_EQ(refusal(R"({"shadelab_challenges": 1, "challenges": [{"file": "target.json", "task": "t", "hidden": []}]})"),
              "index.json: challenges[0].hidden: must be a non-empty array of field names");
    const std::string unknown =
        refusal(R"({"shadelab_challenges": 1, "challenges": [{"file": "target.json", "task": "t", "hidden": ["mat"]}]})");
    EXPECT_EQ(unknown.rfind("index.json: challenges[0].hidden[0]: unknown field \"mat\"", 0), 0u) << unknown;
    EXPECT_EQ(refusal(R"({"shadelab_challenges": 1, "challenges": [{"file": "target.json", "task": "t"}]})"), "(accepted)");
}

}  // namespace
}  // namespace shadelab
