// The explorer's --lecture-step and --challenge (the web page's ?lecture= and ?challenge=): checked
// against the built-in lecture and challenges, with messages that name what is valid.
#include "challenge_window.h"
#include "lecture_window.h"

#include "shadelab/challenge.h"
#include "shadelab/lecture.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace shadelab;

TEST(StartModes, EveryStepOfTheLectureIsAcceptedAndNothingElse) {
    const LectureSequence lecture = LectureSequence::load(instruments::defaultLectureIndex());
    const int steps = static_cast<int>(lecture.size());
    std::string error;
    for (int step = 1; step <= steps; ++step) EXPECT_EQ(instruments::parseLectureStep(std::to_string(step), error), step);
    EXPECT_EQ(error, "");
    const std::string range = "the lecture has " + std::to_string(steps) + " steps: give 1 to " + std::to_string(steps);
    for (const std::string& text : {std::string("0"), std::to_string(steps + 1), std::string("99999999999"), std::string("-1"),
                                   std::string("+3"), std::string(" 3"), std::string("3x"), std::string("two")}) {
        error.clear();
        EXPECT_FALSE(instruments::parseLectureStep(text, error)) << text;
        EXPECT_EQ(error, "--lecture-step " + text + ": " + range);
    }
}

TEST(StartModes, EveryChallengeIsFoundByItsFilesNameAndAnUnknownOneGetsTheList) {
    const std::vector<Challenge> challenges = loadChallenges(instruments::defaultChallengeIndex());
    ASSERT_FALSE(challenges.empty());
    std::string error, known;
    for (std::size_t i = 0; i < challenges.size(); ++i) {
        const std::string name = challenges[i].file.substr(0, challenges[i].file.size() - std::string(".json").size());
        EXPECT_EQ(instruments::challengeName(challenges[i]), name);
        EXPECT_EQ(instruments::findChallenge(name, error), i) << name;
        known += (known.empty() ? "" : ", ") + name;
    }
    EXPECT_EQ(error, "");
    for (const std::string& name : std::vector<std::string>{"nope", "gold.json", "challenges/gold", "GOLD", ""}) {
        error.clear();
        EXPECT_FALSE(instruments::findChallenge(name, error)) << name;
        EXPECT_EQ(error, "--challenge " + name + ": no such challenge; the challenges: " + known);
    }
}

}  // namespace
