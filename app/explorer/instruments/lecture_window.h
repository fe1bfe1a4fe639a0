// lecture_window.h — lecture mode in the explorer: the built-in sequence of presets (lecture.h) with
// each step's caption shown large, Next / Previous buttons and keys, and a font size for projectors.
//
// Contract: call between ImGui::NewFrame() and ImGui::Render(). The window does not edit the Scene
// itself: drawLectureWindow returns the preset file of the step the user moved to (and of the first
// step when a lecture is opened), for the explorer to open the way it opens any preset. Hosts without
// documents can use state.lecture->current().scene (and .resolved) directly.
//
// Keys (while the window is open and no text field has the keyboard): PageDown or N = next step,
// PageUp or P = previous step. Navigation clamps at both ends, as LectureSequence does. A lecture that
// fails to load shows its LectureError message in the window.
#pragma once

#include "instrument.h"
#include "pane_split.h"

#include "widget_rects.h"

#include "shadelab/lecture.h"

#include <filesystem>
#include <optional>
#include <string>

namespace shadelab::instruments {

struct LectureWindowState {
    std::optional<LectureSequence> lecture;
    std::filesystem::path index_path;
    std::string error;         // the last load failure
    float font_scale = 1.6f;   // captions; 1 = the UI font, up to 4 for a projector
    bool keys = true;          // PageDown/PageUp and N/P move through the steps
    bool pending_open = false; // the current step has not been handed to the explorer yet
};

// The built-in lecture: lecture/lecture.json in app::examplesDir() (common/data_dir.h).
std::filesystem::path defaultLectureIndex();

// Loads `index` (replacing any open lecture); on failure keeps the previous one and sets state.error.
// Returns whether it loaded. A loaded lecture starts at its first step and asks for it to be opened.
bool openLecture(LectureWindowState& state, const std::filesystem::path& index);

// The step of the built-in lecture that `text` names (explorer --lecture-step, the page's ?lecture=),
// 1-based. Otherwise nullopt, with `error` naming the text and the valid range
// ("--lecture-step 99: the lecture has 17 steps: give 1 to 17") or the lecture's own load error.
std::optional<int> parseLectureStep(const std::string& text, std::string& error);

// Draws the "Lecture" window (nothing while *open is false; the keys are then off too). Returns the
// preset to open now, if any. With `rects`, the window's rectangle goes there as "lecture.window".
std::optional<std::filesystem::path> drawLectureWindow(LectureWindowState& state, bool* open,
                                                       app::WidgetRects* rects = nullptr);

}  // namespace shadelab::instruments

namespace shadelab::app {

// Lecture mode as an explorer instrument: moving to a step opens the step's preset.
class LectureInstrument final : public WindowInstrument {
public:
    LectureInstrument(const PaneSplit& split, WidgetRects& rects)
        : WindowInstrument(split, "lecture", {"Lecture mode"}, {.bottom_left = true}), rects_(rects) {}
    // Opens the built-in lecture at `step` (1-based, as parseLectureStep checks it; past the end: the last).
    void openAt(int step);
    // "lecture" in InstrumentOptions::open: the lecture at InstrumentOptions::lecture_step.
    void start(const InstrumentOptions& options) override {
        if (options.opens(name())) openAt(options.lecture_step);
    }
    // None: opening lecture mode replaces the scene, so it is not reopened at start-up.
    void appendOpenNames(std::vector<std::string>&) const override {}
    // "lecture step=4 of=17 file=04-blinn-phong-same-exponent.json" while the window shows a lecture.
    std::string report(const Scene& scene) const override;

private:
    void drawOpenWindow(InstrumentFrame& frame) override;

    WidgetRects& rects_;
    instruments::LectureWindowState state_;
};

}  // namespace shadelab::app
