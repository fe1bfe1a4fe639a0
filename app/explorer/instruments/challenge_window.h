// challenge_window.h — challenge mode in the explorer: pick a target (challenge.h), start from it with
// its hidden fields reset, move the sliders, and watch the score as the render approaches the target.
//
// Contract: call between ImGui::NewFrame() and ImGui::Render() with the explorer's GL context current
// (the window renders the target once, and the attempt whenever its lighting changes, with
// Renderer::renderImage at image_width x image_height; the renderer restores the GL state ImGui
// needs). drawChallengeWindow replaces the Scene only when the user presses Start or Restart, and
// returns true in that frame; the explorer should then treat the scene as a new, unsaved document.
// The attempt is scored as scoredAttempt() defines it: with the target's camera, mesh, transform and
// background, so orbiting the view does not change the score. Render failures are shown, not thrown.
#pragma once

#include "instrument.h"
#include "pane_split.h"

#include "shadelab/challenge.h"
#include "shadelab/image.h"
#include "shadelab/renderer.h"
#include "shadelab/scene.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::instruments {

struct ChallengeWindowState {
    std::vector<Challenge> challenges;  // from the index (loaded on first use)
    std::filesystem::path index_path;
    std::string error;                  // index or render failure
    int selected = 0;
    std::optional<Challenge> active;    // the challenge being played
    int image_width = 128, image_height = 96;  // render size of target and attempt
    Image target_image;
    Image attempt_image;
    std::optional<Scene> attempt_rendered_for;  // the scored scene attempt_image shows
    ChallengeScore score;
    double best = 0.0;
    bool revealed = false;
};

// The built-in challenges: challenges/challenges.json in app::examplesDir() (common/data_dir.h).
std::filesystem::path defaultChallengeIndex();

// Loads an index (replacing the list); on failure sets state.error and returns false.
bool openChallenges(ChallengeWindowState& state, const std::filesystem::path& index);

// Starts challenge `index` of the list: renders its target and sets `scene` to the starting scene.
// Returns false (scene untouched) when the index is out of range or the target cannot be rendered.
bool startChallenge(ChallengeWindowState& state, std::size_t index, Scene& scene, Renderer& renderer);

bool drawChallengeWindow(ChallengeWindowState& state, Scene& scene, Renderer& renderer, bool* open);

}  // namespace shadelab::instruments

namespace shadelab::app {

// Challenge mode as an explorer instrument: starting a challenge replaces the scene.
class ChallengeInstrument final : public WindowInstrument {
public:
    explicit ChallengeInstrument(const PaneSplit& split)
        : WindowInstrument(split, "challenge", {"Challenge mode"}, {}) {}
    // None: starting a challenge replaces the scene, so it is not reopened at start-up.
    void appendOpenNames(std::vector<std::string>&) const override {}

private:
    void drawOpenWindow(InstrumentFrame& frame) override;
    instruments::ChallengeWindowState state_;
};

}  // namespace shadelab::app
