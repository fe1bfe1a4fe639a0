// gl tier: the built-in challenges through the renderer. A render of the target scores 100 against
// itself, the student's starting scene scores lower, and the score rises as the attempt approaches
// the target (half way there scores between the two).
#include "shadelab/challenge.h"
#include "gl_test_context.h"
#include "shadelab/renderer.h"

#include <glm/common.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

TEST(ChallengeGl, RenderedTargetsScoreAsDefined) {
    const auto context = createTestContext();
    Renderer renderer;
    const auto challenges = loadChallenges(fs::path(SHADELAB_EXAMPLES_DIR) / "challenges" / "challenges.json");
    for (const Challenge& c : challenges) {
        SCOPED_TRACE(c.file);
        const Image target = renderer.renderImage({c.target, c.resolved}, 128, 96);
        const Image again = renderer.renderImage({scoredAttempt(c.target, c.target), c.resolved}, 128, 96);
        EXPECT_EQ(challengeScore(target, again), 100.0);

        const Scene start = challengeStart(c.target, c.hidden);
        const double start_score =
            challengeScore(target, renderer.renderImage({scoredAttempt(start, c.target), c.resolved}, 128, 96));
        EXPECT_LT(start_score, 99.0);

        // Half way from the start to the target in every material colour: a better score.
        if (std::find(c.hidden.begin(), c.hidden.end(), "material") != c.hidden.end()) {
            Scene half = start;
            half.objects[0].material.ambient = glm::mix(start.objects[0].material.ambient, c.target.objects[0].material.ambient, 0.5);
            half.objects[0].material.diffuse = glm::mix(start.objects[0].material.diffuse, c.target.objects[0].material.diffuse, 0.5);
            half.objects[0].material.specular = glm::mix(start.objects[0].material.specular, c.target.objects[0].material.specular, 0.5);
            half.objects[0].material.shininess = c.target.objects[0].material.shininess;
            const double half_score =
                challengeScore(target, renderer.renderImage({scoredAttempt(half, c.target), c.resolved}, 128, 96));
            EXPECT_GT(half_score, start_score);
            EXPECT_LT(half_score, 100.0);
        }
    }
}

}  // namespace
}  // namespace shadelab
