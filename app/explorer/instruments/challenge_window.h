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
#include "widget_rects.h"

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

// What a challenge is called on the command line (explorer --challenge) and in the page's ?challenge=:
// its file's name without the folder and ".json" ("gold", "ggx-highlight"; app/web/start_list.py names
// the start page's links the same way).
std::string challengeName(const Challenge& challenge);

// The index in the built-in challenges of the one called `name`. Otherwise nullopt, with `error`
// naming it and every known name ("--challenge nope: no such challenge; the challenges: gold, ..."),
// or the index's own load error.
std::optional<std::size_t> findChallenge(const std::string& name, std::string& error);

// Starts challenge `index` of the list: renders its target and sets `scene` to the starting scene.
// Returns false (scene untouched) when the index is out of range or the target cannot be rendered.
bool startChallenge(ChallengeWindowState& state, std::size_t index, Scene& scene, Renderer& renderer);

// With `rects`, the window's rectangle goes there as "challenge.window".
bool drawChallengeWindow(ChallengeWindowState& state, Scene& scene, Renderer& renderer, bool* open,
                         app::WidgetRects* rects = nullptr);

}  // namespace shadelab::instruments

namespace shadelab::app {

// Challenge mode as an explorer instrument: starting a challenge replaces the scene.
class ChallengeInstrument final : public WindowInstrument {
public:
    ChallengeInstrument(const PaneSplit& split, WidgetRects& rects)
        : WindowInstrument(split, "challenge", {"Challenge mode"}, {}), rects_(rects) {}
    // "challenge" in InstrumentOptions::open opens the window; InstrumentOptions::challenge also starts
    // that challenge in the window's first frame.
    void start(const InstrumentOptions& options) override {
        WindowInstrument::start(options);
        pending_start_ = options.challenge;
    }
    // None: starting a challenge replaces the scene, so it is not reopened at start-up.
    void appendOpenNames(std::vector<std::string>&) const override {}
    // "challenge gold.json score=12.3" while a challenge is being played.
    std::string report(const Scene& scene) const override;

private:
    void drawOpenWindow(InstrumentFrame& frame) override;
    WidgetRects& rects_;
    instruments::ChallengeWindowState state_;
    std::optional<std::size_t> pending_start_;
};

}  // namespace shadelab::app
