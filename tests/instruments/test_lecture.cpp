// Tests of lecture mode (lecture.h): the built-in lecture loads and walks through what the lecture
// teaches, navigation clamps at both ends, and a broken index is refused with a message naming the
// field.
#include "shadelab/lecture.h"

#include "shadelab/materials.h"
#include "shadelab/preset.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

fs::path lectureIndex() { return fs::path(SHADELAB_EXAMPLES_DIR) / "lecture" / "lecture.json"; }

// The first step whose preset file name contains `part`.
const LectureStep& stepNamed(const LectureSequence& lecture, const std::string& part) {
    for (std::size_t i = 0; i < lecture.size(); ++i)
        if (lecture.step(i).file.find(part) != std::string::npos) return lecture.step(i);
    ADD_FAILURE() << "no step file contains \"" << part << "\"";
    return lecture.step(0);
}

TEST(Lecture, EveryBuiltInStepLoadsWithACaption) {
    const LectureSequence lecture = LectureSequence::load(lectureIndex());
    EXPECT_FALSE(lecture.title().empty());
    EXPECT_TRUE(lecture.warnings().empty()) << lecture.warnings().front();
    ASSERT_GE(lecture.size(), 12u);
    for (std::size_t i = 0; i < lecture.size(); ++i) {
        const LectureStep& step = lecture.step(i);
        EXPECT_GE(step.caption.size(), 40u) << step.file << ": a caption explains the step";
        EXPECT_FALSE(step.title.empty()) << step.file;
        EXPECT_TRUE(step.preset.is_absolute()) << step.file;
        // The cached scene is the preset as loadPreset reads it (what the explorer will open).
        EXPECT_TRUE(step.scene == loadPreset(step.preset).scene) << step.file;
        // Steps are numbered in order: NN-name.json.
        EXPECT_EQ(std::atoi(step.file.substr(0, 2).c_str()), static_cast<int>(i) + 1) << step.file;
    }
}

TEST(Lecture, BuildsTheSumTermByTerm) {
    const LectureSequence lecture = LectureSequence::load(lectureIndex());
    const Terms& first = lecture.step(0).scene.options.terms;
    const Terms& second = lecture.step(1).scene.options.terms;
    const Terms& third = lecture.step(2).scene.options.terms;
    EXPECT_EQ(first, (Terms{true, false, false}));
    EXPECT_EQ(second, (Terms{true, true, false}));
    EXPECT_EQ(third, (Terms{true, true, true}));
    // Only the terms change between those steps, so the difference on screen is the new term.
    Scene a = lecture.step(0).scene, b = lecture.step(2).scene;
    a.options.terms = b.options.terms = Terms{};
    a.name = b.name;
    EXPECT_TRUE(a == b);
}

TEST(Lecture, ComparesPhongWithBlinnPhongAtTheSameAndAtFourTimesTheExponent) {
    const LectureSequence lecture = LectureSequence::load(lectureIndex());
    const Scene& phong = lecture.step(2).scene;
    const Scene& same = stepNamed(lecture, "same-exponent").scene;
    const Scene& four = stepNamed(lecture, "four-times").scene;
    EXPECT_EQ(phong.model, LightingModel::Phong);
    EXPECT_EQ(same.model, LightingModel::BlinnPhong);
    EXPECT_EQ(four.model, LightingModel::BlinnPhong);
    EXPECT_EQ(same.objects[0].material.shininess, phong.objects[0].material.shininess);
    EXPECT_EQ(four.objects[0].material.shininess, 4.0 * phong.objects[0].material.shininess);
}

TEST(Lecture, ShowsFlatGouraudAndPhongShadingOnOneMesh) {
    const LectureSequence lecture = LectureSequence::load(lectureIndex());
    Scene flat = stepNamed(lecture, "flat-shading").scene;
    Scene gouraud = stepNamed(lecture, "gouraud-shading").scene;
    Scene phong = stepNamed(lecture, "08-phong-shading").scene;
    EXPECT_EQ(flat.shading, ShadingModel::Flat);
    EXPECT_EQ(gouraud.shading, ShadingModel::Gouraud);
    EXPECT_EQ(phong.shading, ShadingModel::Phong);
    // A coarse mesh, where the three differ most; otherwise the same scene.
    EXPECT_LE(flat.objects[0].mesh.detail, 12);
    for (Scene* s : {&flat, &gouraud, &phong}) {
        s->shading = ShadingModel::Phong;
        s->name.clear();
    }
    EXPECT_TRUE(flat == gouraud);
    EXPECT_TRUE(gouraud == phong);
}

TEST(Lecture, AttenuationStepsDifferOnlyInTheFalloff) {
    const LectureSequence lecture = LectureSequence::load(lectureIndex());
    Scene none = stepNamed(lecture, "no-attenuation").scene;
    Scene with = stepNamed(lecture, "10-attenuation").scene;
    ASSERT_EQ(none.lights.size(), 1u);
    ASSERT_EQ(with.lights.size(), 1u);
    EXPECT_TRUE(none.lights[0].attenuation.isConstantOne());
    EXPECT_FALSE(with.lights[0].attenuation.isConstantOne());
    EXPECT_EQ(validateAttenuation(with.lights[0].attenuation), "");
    with.lights[0].attenuation = none.lights[0].attenuation;
    with.name = none.name;
    EXPECT_TRUE(with == none);
}

// The lecture's rules: metals k_s = k_d with shininess 100-200, plastics grey k_s with 5-10.
TEST(Lecture, PlasticAndMetalFollowTheLecturesRules) {
    const LectureSequence lecture = LectureSequence::load(lectureIndex());
    const Material& plastic = stepNamed(lecture, "plastic").scene.objects[0].material;
    const Material& metal = stepNamed(lecture, "metal").scene.objects[0].material;
    EXPECT_EQ(plastic.specular.x, plastic.specular.y);
    EXPECT_EQ(plastic.specular.y, plastic.specular.z);
    EXPECT_GE(plastic.shininess, kPlasticShininessMin);
    EXPECT_LE(plastic.shininess, kPlasticShininessMax);
    EXPECT_EQ(metal.specular, metal.diffuse);
    EXPECT_GE(metal.shininess, kMetalShininessMin);
    EXPECT_LE(metal.shininess, kMetalShininessMax);
    EXPECT_EQ(plastic.ambient, plastic.diffuse);  // "usually k_a = k_d"
}

TEST(Lecture, ShininessFiveAgainst150AndNothingElse) {
    const LectureSequence lecture = LectureSequence::load(lectureIndex());
    Scene low = stepNamed(lecture, "shininess-5").scene;
    Scene high = stepNamed(lecture, "shininess-150").scene;
    EXPECT_EQ(low.objects[0].material.shininess, 5.0);
    EXPECT_EQ(high.objects[0].material.shininess, 150.0);
    high.objects[0].material.shininess = low.objects[0].material.shininess;
    high.name = low.name;
    EXPECT_TRUE(high == low);
}

TEST(Lecture, NavigationClampsAtBothEnds) {
    LectureSequence lecture = LectureSequence::load(lectureIndex());
    EXPECT_EQ(lecture.index(), 0u);
    EXPECT_TRUE(lecture.atFirst());
    EXPECT_FALSE(lecture.previous());  // stays on the first step
    EXPECT_EQ(lecture.index(), 0u);
    EXPECT_TRUE(lecture.next());
    EXPECT_EQ(lecture.index(), 1u);
    EXPECT_EQ(&lecture.current(), &lecture.step(1));
    EXPECT_TRUE(lecture.previous());
    EXPECT_EQ(lecture.index(), 0u);
    std::size_t moves = 0;
    while (lecture.next()) ++moves;
    EXPECT_EQ(moves, lecture.size() - 1);
    EXPECT_TRUE(lecture.atLast());
    EXPECT_FALSE(lecture.next());  // stays on the last step, no wrap to the first
    EXPECT_EQ(lecture.index(), lecture.size() - 1);
    lecture.goTo(3);
    EXPECT_EQ(lecture.index(), 3u);
    try {
        lecture.goTo(lecture.size());
        FAIL() << "no exception";
    } catch (const std::out_of_range& e) {
        EXPECT_EQ(std::string(e.what()), "lecture step " + std::to_string(lecture.size()) +
                                             " does not exist: the lecture has " + std::to_string(lecture.size()) +
                                             " steps (0 to " + std::to_string(lecture.size() - 1) + ")");
    }
    EXPECT_EQ(lecture.index(), 3u);
}

// ---------------------------------------------------------------- malformed indexes

class LectureErrors : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("shadelab-lecture-test-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        std::ofstream(dir_ / "good.json") << R"({"shadelab": 1, "name": "Good step"})";
        std::ofstream(dir_ / "bad.json") << R"({"shadelab": 1, "material": {"shininess": -1}})";
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string refusal(const std::string& json) {
        try {
            LectureSequence::parse(json, dir_, "index.json");
        } catch (const LectureError& e) {
            return e.what();
        }
        return "(accepted)";
    }
    fs::path dir_;
};

TEST_F(LectureErrors, EachProblemHasItsOwnMessage) {
    EXPECT_EQ(refusal(R"([1, 2])"), "index.json: the index must be a JSON object, got [1,2]");
    EXPECT_EQ(refusal(R"({"steps": []})"),
              "index.json: shadelab_lecture: missing (a lecture index starts with \"shadelab_lecture\": 1)");
    EXPECT_EQ(refusal(R"({"shadelab_lecture": 2, "steps": []})"),
              "index.json: shadelab_lecture: this build reads version 1, got 2");
    EXPECT_EQ(refusal(R"({"shadelab_lecture": 1})"), "index.json: steps: missing");
    EXPECT_EQ(refusal(R"({"shadelab_lecture": 1, "steps": {}})"),
              "index.json: steps: must be an array of {file, caption}, got {}");
    EXPECT_EQ(refusal(R"({"shadelab_lecture": 1, "steps": []})"), "index.json: steps: a lecture needs at least one step");
    EXPECT_EQ(refusal(R"({"shadelab_lecture": 1, "title": 5, "steps": []})"), "index.json: title: must be a string, got 5");
    EXPECT_EQ(refusal(R"({"shadelab_lecture": 1, "steps": ["good.json"]})"),
              "index.json: steps[0]: must be an object {file, caption}, got \"good.json\"");
    EXPECT_EQ(refusal(R"({"shadelab_lecture": 1, "steps": [{"file": "good.json"}]})"),
              "index.json: steps[0].caption: missing");
    EXPECT_EQ(refusal(R"({"shadelab_lecture": 1, "steps": [{"file": "good.json", "caption": ""}]})"),
              "index.json: steps[0].caption: must not be empty");
    EXPECT_EQ(refusal(R"({"shadelab_lecture": 1, "steps": [{"file": 3, "caption": "x"}]})"),
              "index.json: steps[0].file: must be a string, got 3");
    EXPECT_EQ(refusal(R"({"shadelab_lecture": 1, "steps": [{"file": "good.json", "caption": "a"},
                                                            {"file": "gone.json", "caption": "b"}]})"),
              "index.json: steps[1].file: file not found: " + (dir_ / "gone.json").string());
    EXPECT_EQ(refusal("{not json").rfind("index.json: not valid JSON: ", 0), 0u);
    // A step whose preset is refused carries the preset's own message.
    const std::string bad = refusal(R"({"shadelab_lecture": 1, "steps": [{"file": "bad.json", "caption": "b"}]})");
    EXPECT_EQ(bad.rfind("index.json: steps[0].file: ", 0), 0u) << bad;
    EXPECT_NE(bad.find("material.shininess"), std::string::npos) << bad;
}

TEST_F(LectureErrors, UnknownKeysAreWarningsAndTitlesComeFromThePreset) {
    const LectureSequence lecture = LectureSequence::parse(
        R"({"shadelab_lecture": 1, "author": "me", "steps": [{"file": "good.json", "caption": "c", "note": 1}]})",
        dir_, "index.json");
    ASSERT_EQ(lecture.warnings().size(), 2u);
    EXPECT_EQ(lecture.warnings()[0], "author: unknown key (ignored)");
    EXPECT_EQ(lecture.warnings()[1], "steps[0].note: unknown key (ignored)");
    EXPECT_EQ(lecture.size(), 1u);
    EXPECT_EQ(lecture.current().title, "Good step");
    EXPECT_EQ(lecture.current().preset, dir_ / "good.json");
    EXPECT_TRUE(lecture.atFirst() && lecture.atLast());
}

TEST_F(LectureErrors, AMissingIndexFileIsNamed) {
    try {
        LectureSequence::load(dir_ / "nowhere.json");
        FAIL() << "no exception";
    } catch (const LectureError& e) {
        EXPECT_EQ(std::string(e.what()), "nowhere.json: cannot open " + (dir_ / "nowhere.json").string());
    }
}

}  // namespace
}  // namespace shadelab
