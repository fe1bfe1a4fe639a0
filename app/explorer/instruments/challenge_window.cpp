#include "challenge_window.h"

#include "common/data_dir.h"
#include "image_view.h"
#include "widgets.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <exception>

namespace shadelab::instruments {

namespace {

// Re-renders the attempt when its scored scene changed. A render is small (image_width x
// image_height) and cheap on llvmpipe, so it follows a slider drag live.
void updateAttempt(ChallengeWindowState& state, const Scene& scene, Renderer& renderer) {
    if (!state.active) return;
    const Scene scored = scoredAttempt(scene, state.active->target);
    if (state.attempt_rendered_for && *state.attempt_rendered_for == scored) return;
    state.attempt_rendered_for = scored;
    try {
        state.attempt_image = renderer.renderImage({scored, state.active->resolved}, state.image_width, state.image_height);
        state.score = scoreChallenge(state.target_image, state.attempt_image);
        state.best = std::max(state.best, state.score.score);
        state.error.clear();
    } catch (const std::exception& e) {
        // An edit the renderer refuses (say, too many lights) scores nothing until it is undone.
        state.error = std::string("cannot render the attempt: ") + e.what();
        state.score = {};
    }
}

}  // namespace

std::filesystem::path defaultChallengeIndex() {
    return app::examplesDir() / "challenges" / "challenges.json";
}

bool openChallenges(ChallengeWindowState& state, const std::filesystem::path& index) {
    try {
        state.challenges = loadChallenges(index);
        state.index_path = index;
        state.selected = 0;
        state.error.clear();
        return true;
    } catch (const ChallengeError& e) {
        state.error = e.what();
        return false;
    }
}

std::string challengeName(const Challenge& challenge) { return std::filesystem::path(challenge.file).stem().string(); }

std::optional<std::size_t> findChallenge(const std::string& name, std::string& error) {
    ChallengeWindowState state;
    if (!openChallenges(state, defaultChallengeIndex())) {
        error = "--challenge: " + state.error;
        return std::nullopt;
    }
    std::string known;
    for (std::size_t i = 0; i < state.challenges.size(); ++i) {
        if (challengeName(state.challenges[i]) == name) return i;
        known += (known.empty() ? "" : ", ") + challengeName(state.challenges[i]);
    }
    error = "--challenge " + name + ": no such challenge; the challenges: " + known;
    return std::nullopt;
}

bool startChallenge(ChallengeWindowState& state, std::size_t index, Scene& scene, Renderer& renderer) {
    if (index >= state.challenges.size()) return false;
    const Challenge& challenge = state.challenges[index];
    try {
        state.target_image = renderer.renderImage({challenge.target, challenge.resolved}, state.image_width, state.image_height);
    } catch (const std::exception& e) {
        state.error = "cannot render the target of " + challenge.file + ": " + e.what();
        return false;
    }
    state.active = challenge;
    state.attempt_rendered_for.reset();
    state.best = 0.0;
    state.revealed = false;
    state.error.clear();
    scene = challengeStart(challenge.target, challenge.hidden);
    updateAttempt(state, scene, renderer);
    return true;
}

bool drawChallengeWindow(ChallengeWindowState& state, Scene& scene, Renderer& renderer, bool* open,
                         app::WidgetRects* rects) {
    if (open != nullptr && !*open) return false;
    if (state.challenges.empty() && state.error.empty()) openChallenges(state, defaultChallengeIndex());
    bool replaced = false;
    updateAttempt(state, scene, renderer);

    ImGui::SetNextWindowSize(ImVec2(600, 520), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Challenge", open)) {
        ImGui::End();
        return false;
    }
    if (rects != nullptr) app::recordWindow(*rects, "challenge.window");
    if (!state.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
        ImGui::TextWrapped("%s", state.error.c_str());
        ImGui::PopStyleColor();
    }
    if (!state.challenges.empty()) {
        state.selected = std::clamp(state.selected, 0, static_cast<int>(state.challenges.size()) - 1);
        const Challenge& chosen = state.challenges[static_cast<std::size_t>(state.selected)];
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 16.0f);
        if (ImGui::BeginCombo("##challenge", chosen.title.c_str())) {
            for (std::size_t i = 0; i < state.challenges.size(); ++i)
                if (ImGui::Selectable(state.challenges[i].title.c_str(), static_cast<int>(i) == state.selected))
                    state.selected = static_cast<int>(i);
            ImGui::EndCombo();
        }
        ImGui::SameLine();
        if (ImGui::Button("Start")) replaced = startChallenge(state, static_cast<std::size_t>(state.selected), scene, renderer);
        if (!state.active) ImGui::TextWrapped("%s", chosen.task.c_str());
    }

    if (state.active) {
        const Challenge& c = *state.active;
        ImGui::Separator();
        ImGui::TextWrapped("%s", c.task.c_str());
        std::string hidden;
        for (const std::string& field : c.hidden) hidden += (hidden.empty() ? "" : ", ") + field;
        ImGui::TextDisabled("hidden: %s", hidden.c_str());

        // Target and attempt side by side, as large as the window allows (at least 1:1).
        const float half = std::max(static_cast<float>(state.image_width),
                                    (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2.0f);
        const ImVec2 size(half, half * state.image_height / static_cast<float>(state.image_width));
        ImGui::BeginGroup();
        ImGui::TextUnformatted("Target");
        drawImage("##target", state.target_image, size, c.target.srgb_output);
        ImGui::EndGroup();
        ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::TextUnformatted("Yours (seen from the target's camera)");
        drawImage("##attempt", state.attempt_image, size, c.target.srgb_output);
        ImGui::EndGroup();

        char overlay[64];
        std::snprintf(overlay, sizeof overlay, "%.1f / 100", state.score.score);
        ImGui::SetWindowFontScale(1.6f);
        ImGui::Text("Score %.1f   (best %.1f)", state.score.score, state.best);
        ImGui::SetWindowFontScale(1.0f);
        ImGui::ProgressBar(static_cast<float>(state.score.score / 100.0), ImVec2(-1.0f, 0.0f), overlay);
        ImGui::TextDisabled("score = 100·(1 − RMSE(target, yours) / RMSE(target, black)); RMSE %.4f, of black %.4f",
                            state.score.rmse, state.score.rmse_of_black);

        if (ImGui::Button("Restart")) {
            scene = challengeStart(c.target, c.hidden);
            state.best = 0.0;
            replaced = true;
        }
        ImGui::SameLine();
        if (ImGui::Button(state.revealed ? "Hide the answer" : "Reveal the answer")) state.revealed = !state.revealed;
        if (state.revealed)
            for (const std::string& line : revealHidden(c.target, c.hidden)) ImGui::BulletText("%s", line.c_str());
    }
    ImGui::End();
    if (replaced) updateAttempt(state, scene, renderer);
    return replaced;
}

}  // namespace shadelab::instruments

namespace shadelab::app {

std::string ChallengeInstrument::report(const Scene&) const {
    if (!state_.active) return {};
    char score[32];
    std::snprintf(score, sizeof score, "%.1f", state_.score.score);
    return "challenge " + state_.active->file + " score=" + score;
}

void ChallengeInstrument::drawOpenWindow(InstrumentFrame& frame) {
    if (pending_start_) {
        // The challenge the command line named (the page's ?challenge=), started as Start would.
        if (state_.challenges.empty()) instruments::openChallenges(state_, instruments::defaultChallengeIndex());
        state_.selected = static_cast<int>(*pending_start_);
        if (instruments::startChallenge(state_, *pending_start_, frame.scene, frame.main)) frame.requests.scene_replaced = true;
        pending_start_.reset();
    }
    if (instruments::drawChallengeWindow(state_, frame.scene, frame.main, &open_, &rects_)) frame.requests.scene_replaced = true;
}

}  // namespace shadelab::app
