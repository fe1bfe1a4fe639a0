#include "export_window.h"

#include "shadelab/code_export.h"
#include "shadelab/preset.h"

#include <imgui.h>

#include <exception>

namespace shadelab::instruments {

namespace {

// Runs an exporter, turning its refusal into the text shown in place of the code.
template <typename Export>
std::string exported(Export&& run) {
    try {
        return run();
    } catch (const std::exception& e) {
        return std::string("// cannot export this scene: ") + e.what() + "\n";
    }
}

void codeTab(const char* what, const std::string& text, ExportState& state) {
    if (ImGui::Button((std::string("Copy ") + what).c_str())) {
        ImGui::SetClipboardText(text.c_str());
        state.last_copied = std::string(what) + " copied to the clipboard";
    }
    const ImVec2 button_min = ImGui::GetItemRectMin(), button_max = ImGui::GetItemRectMax();
    state.copy_button = {button_min.x, button_min.y, button_max.x - button_min.x, button_max.y - button_min.y};
    if (!state.last_copied.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s", state.last_copied.c_str());
    }
    // Read-only multiline text: selectable and scrollable, like a code view. The buffer is not
    // written (ReadOnly), so handing ImGui the string's storage is safe.
    ImGui::InputTextMultiline("##code", const_cast<char*>(text.c_str()), text.size() + 1,
                              ImVec2(-1.0f, -1.0f), ImGuiInputTextFlags_ReadOnly);
}

}  // namespace

void drawExportWindow(const Scene& scene, ExportState& state, bool* open) {
    if (open != nullptr && !*open) return;
    if (!state.valid || !(state.exported == scene) || state.exported_variable != state.cpp_variable) {
        state.glsl = exported([&] { return exportGlsl(scene); });
        state.cpp = exported([&] { return exportCpp(scene, state.cpp_variable); });
        state.json = exported([&] { return presetToJson(scene); });
        state.exported = scene;
        state.exported_variable = state.cpp_variable;
        state.valid = true;
    }
    ImGui::SetNextWindowSize(ImVec2(640, 480), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Export", open)) {
        ImGui::End();
        return;
    }
    if (ImGui::BeginTabBar("export")) {
        auto flags = [&state](int tab) { return state.select_tab == tab ? ImGuiTabItemFlags_SetSelected : 0; };
        if (ImGui::BeginTabItem("GLSL", nullptr, flags(0))) {
            ImGui::TextWrapped("Uniform declarations holding the scene's values (GLSL 4.10 allows initialisers on "
                               "uniforms). Paste them above main() in a fragment shader.");
            codeTab("GLSL", state.glsl, state);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("C++", nullptr, flags(1))) {
            ImGui::TextWrapped("A C++20 statement that fills shadelab::Scene with designated initialisers; it compiles "
                               "against core/model/include/shadelab/scene.h and reproduces the scene exactly.");
            codeTab("C++", state.cpp, state);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("JSON", nullptr, flags(2))) {
            ImGui::TextWrapped("The scene as a preset file (docs/presets.md), as Save writes it.");
            codeTab("JSON", state.json, state);
            ImGui::EndTabItem();
        }
        state.select_tab = -1;
        ImGui::EndTabBar();
    }
    ImGui::End();
}

}  // namespace shadelab::instruments

namespace shadelab::app {

void ExportInstrument::drawOpenWindow(InstrumentFrame& frame) {
    instruments::drawExportWindow(frame.scene, state_, &open_);
}

}  // namespace shadelab::app
