// export_window.h — "copy as GLSL", "copy as C++" and "copy as JSON" for the current scene
// (code_export.h and presetToJson), shown as text with a Copy button that puts it on the clipboard.
//
// Contract: call between ImGui::NewFrame() and ImGui::Render(). Reads the Scene, never edits it. The
// texts are regenerated only when the scene changes. A scene that cannot be exported (a non-finite
// value; invalid UTF-8 in a name for JSON) shows the exporter's message instead of the text.
#pragma once

#include "instrument.h"
#include "pane_split.h"

#include "shadelab/scene.h"

#include <array>
#include <string>

namespace shadelab::instruments {

struct ExportState {
    int select_tab = -1;  // one-shot: 0 GLSL, 1 C++, 2 JSON (reset after use)
    std::string cpp_variable = "scene";
    // Cache of the texts for `exported`.
    Scene exported;
    std::string exported_variable;
    bool valid = false;
    std::string glsl, cpp, json;
    std::string last_copied;  // "GLSL copied to the clipboard", shown under the buttons
    // Where the visible tab's Copy button was drawn last frame (x, y, width, height in window
    // coordinates), for scripted clicks in the window tests.
    std::array<float, 4> copy_button{};
};

void drawExportWindow(const Scene& scene, ExportState& state, bool* open);

}  // namespace shadelab::instruments

namespace shadelab::app {

// The Export window as an explorer instrument: the scene as GLSL, C++ and JSON.
class ExportInstrument final : public WindowInstrument {
public:
    explicit ExportInstrument(const PaneSplit& split)
        : WindowInstrument(split, "export", {"Export: GLSL, C++, JSON"}, {.inset = 40.0f}) {}

private:
    void drawOpenWindow(InstrumentFrame& frame) override;
    instruments::ExportState state_;
};

}  // namespace shadelab::app
