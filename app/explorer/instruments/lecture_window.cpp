#include "lecture_window.h"

#include "common/data_dir.h"
#include "imgui_compat.h"
#include "widgets.h"

#include <imgui.h>

#include <algorithm>
#include <string>

namespace shadelab::instruments {

std::filesystem::path defaultLectureIndex() {
    return app::examplesDir() / "lecture" / "lecture.json";
}

bool openLecture(LectureWindowState& state, const std::filesystem::path& index) {
    try {
        state.lecture = LectureSequence::load(index);
        state.index_path = index;
        state.error.clear();
        state.pending_open = true;
        return true;
    } catch (const LectureError& e) {
        state.error = e.what();
        return false;
    }
}

std::optional<int> parseLectureStep(const std::string& text, std::string& error) {
    LectureWindowState lecture;
    if (!openLecture(lecture, defaultLectureIndex())) {
        error = "--lecture-step: " + lecture.error;
        return std::nullopt;
    }
    const std::size_t steps = lecture.lecture->size();
    std::size_t step = 0;
    // Digits only (no sign, no spaces), and few enough of them to fit.
    const bool digits = !text.empty() && text.size() <= 9 && text.find_first_not_of("0123456789") == std::string::npos;
    if (digits) step = std::stoul(text);
    if (step >= 1 && step <= steps) return static_cast<int>(step);
    error = "--lecture-step " + text + ": the lecture has " + std::to_string(steps) + " steps: give 1 to " +
            std::to_string(steps);
    return std::nullopt;
}

std::optional<std::filesystem::path> drawLectureWindow(LectureWindowState& state, bool* open, app::WidgetRects* rects) {
    if (open != nullptr && !*open) return std::nullopt;
    LectureSequence* lecture = state.lecture ? &*state.lecture : nullptr;
    bool moved = false;
    if (lecture != nullptr && state.keys && !ImGui::GetIO().WantTextInput) {
        namespace keys = app::imgui_compat;
        if (keys::keyPressed(ImGuiKey_PageDown, false) || keys::letterPressed('N')) moved |= lecture->next();
        if (keys::keyPressed(ImGuiKey_PageUp, false) || keys::letterPressed('P')) moved |= lecture->previous();
    }

    ImGui::SetNextWindowSize(ImVec2(560, 300), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Lecture", open)) {
        if (rects != nullptr) app::recordWindow(*rects, "lecture.window");
        if (!state.error.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
            ImGui::TextWrapped("%s", state.error.c_str());
            ImGui::PopStyleColor();
        }
        if (lecture == nullptr) {
            ImGui::TextWrapped("Lecture mode walks through the lecture with prepared scenes: ambient, diffuse, "
                               "specular, Phong against Blinn-Phong, flat, Gouraud and Phong shading, attenuation, "
                               "plastic against metal and shininess.");
            if (ImGui::Button("Start the lecture")) openLecture(state, defaultLectureIndex());
        } else {
            const LectureStep& step = lecture->current();
            ImGui::TextDisabled("%s   step %zu / %zu", lecture->title().c_str(), lecture->index() + 1, lecture->size());
            ImGui::Separator();
            ImGui::SetWindowFontScale(state.font_scale * 1.3f);
            ImGui::TextWrapped("%s", step.title.c_str());
            ImGui::SetWindowFontScale(state.font_scale);
            ImGui::TextWrapped("%s", step.caption.c_str());
            ImGui::SetWindowFontScale(1.0f);
            ImGui::Separator();

            ImGui::BeginDisabled(lecture->atFirst());
            if (ImGui::Button("< Previous")) moved |= lecture->previous();
            ImGui::EndDisabled();
            ImGui::SameLine();
            ImGui::BeginDisabled(lecture->atLast());
            if (ImGui::Button("Next >")) moved |= lecture->next();
            ImGui::EndDisabled();
            ImGui::SameLine();
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 14.0f);
            if (ImGui::BeginCombo("##step", step.title.c_str())) {
                for (std::size_t i = 0; i < lecture->size(); ++i) {
                    const std::string label = std::to_string(i + 1) + ". " + lecture->step(i).title;
                    if (ImGui::Selectable(label.c_str(), i == lecture->index()) && i != lecture->index()) {
                        lecture->goTo(i);
                        moved = true;
                    }
                }
                ImGui::EndCombo();
            }
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
            ImGui::SliderFloat("caption size", &state.font_scale, 1.0f, 4.0f, "%.1fx");
            ImGui::SameLine();
            ImGui::Checkbox("keys", &state.keys);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("PageDown or N: next step\nPageUp or P: previous step");
            for (const std::string& warning : lecture->warnings()) ImGui::TextDisabled("warning: %s", warning.c_str());
        }
    }
    ImGui::End();

    if (moved) state.pending_open = true;
    if (state.lecture && state.pending_open) {
        state.pending_open = false;
        return state.lecture->current().preset;
    }
    return std::nullopt;
}

}  // namespace shadelab::instruments

namespace shadelab::app {

void LectureInstrument::openAt(int step) {
    open_ = true;
    if (instruments::openLecture(state_, instruments::defaultLectureIndex()) && step > 1) {
        const std::size_t index = static_cast<std::size_t>(step) - 1;
        state_.lecture->goTo(std::min(index, state_.lecture->size() - 1));
    }
}

std::string LectureInstrument::report(const Scene&) const {
    if (!open_ || !state_.lecture) return {};
    const LectureSequence& lecture = *state_.lecture;
    return "lecture step=" + std::to_string(lecture.index() + 1) + " of=" + std::to_string(lecture.size()) +
           " file=" + lecture.current().file;
}

void LectureInstrument::drawOpenWindow(InstrumentFrame& frame) {
    if (auto step = instruments::drawLectureWindow(state_, &open_, &rects_)) {
        frame.requests.open_preset = *step;
        frame.requests.lecture_step = true;
    }
}

}  // namespace shadelab::app
