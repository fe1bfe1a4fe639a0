// menu_bar.cpp — the explorer's main menu bar (File, Edit, View, the instruments' menu, Help) and the
// document's name at its right end. A member of ExplorerApp kept in its own file: it only turns menu
// clicks into PanelRequests and Commands, which frame() carries out like the panel's.
#include "explorer_app.h"

#include <string>

namespace shadelab::app {

namespace fs = std::filesystem;

void ExplorerApp::drawMenuBar(PanelRequests& requests, float& menu_height) {
    menu_height = 0.0f;
    if (!ImGui::BeginMainMenuBar()) return;
    const bool file_menu = ImGui::BeginMenu("File");
    if (!file_menu) slides_.noteMenuItem("menu.file");  // while it is open the last item is its popup
    if (file_menu) {
        if (ImGui::MenuItem("Default scene")) requests.new_default_scene = true;
        if (ImGui::MenuItem("Open...", "Ctrl+O")) requests.show_open_dialog = true;
        if (ImGui::BeginMenu("Open recent", !docs_.recent.items().empty())) {
            for (const fs::path& p : docs_.recent.items()) {
                if (ImGui::MenuItem(p.string().c_str())) requests.open_preset = p;
            }
            ImGui::EndMenu();
        }
        if (ImGui::BeginMenu("Examples (read-only)", !docs_.example_presets.empty())) {
            for (const ListedPreset& p : docs_.example_presets) {
                if (ImGui::MenuItem(p.label.c_str())) requests.open_preset = p.path;
            }
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Save", "Ctrl+S")) requests.save = true;
        if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S")) requests.show_save_as_dialog = true;
        if (ImGui::MenuItem("Copy link")) requests.copy_link = true;
        slides_.noteMenuItem("file.copy_link");
        ImGui::Separator();
        if (ImGui::MenuItem("Screenshot of the viewport", "S")) requests.screenshot = true;
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem(docs_.history.undoLabel().c_str(), "Ctrl+Z", false, docs_.history.canUndo())) runCommand(Command::Undo);
        if (ImGui::MenuItem(docs_.history.redoLabel().c_str(), "Ctrl+Shift+Z", false, docs_.history.canRedo()))
            runCommand(Command::Redo);
        if (ImGui::BeginMenu("History")) {
            // Newest first; the step shown is ticked, a step equal to the saved file is marked.
            const auto& steps = docs_.history.steps();
            for (std::size_t i = steps.size(); i-- > 0;) {
                const std::string text = steps[i].label + (docs_.document.isModified(steps[i].scene) ? "" : "   (saved)") +
                                         "##step" + std::to_string(i);
                if (ImGui::MenuItem(text.c_str(), nullptr, i == docs_.history.current())) showHistoryScene(docs_.history.jumpTo(i));
            }
            ImGui::EndMenu();
        }
        ImGui::EndMenu();
    }
    const bool view_menu = ImGui::BeginMenu("View");
    if (!view_menu) slides_.noteMenuItem("menu.view");  // while it is open the last item is its popup
    if (view_menu) {
        ImGui::MenuItem("Light markers", "L", &view_.light_markers);
        if (ImGui::MenuItem("Reset camera", "R")) requests.reset_camera = true;
        if (ImGui::MenuItem("Frame selection", "F")) requests.frame_selection = true;
        if (ImGui::MenuItem("Frame scene")) requests.frame_scene = true;
        ImGui::Separator();
        if (ImGui::MenuItem("Fullscreen", "F11", glue_.fullscreen())) runCommand(Command::ToggleFullscreen);
        ImGui::MenuItem("Presentation: only the scene", "Tab", &view_.presentation);
        if (ImGui::MenuItem("Larger text", "Ctrl+=")) runCommand(Command::UiScaleUp);
        if (ImGui::MenuItem("Smaller text", "Ctrl+-")) runCommand(Command::UiScaleDown);
        if (ImGui::MenuItem("Usual text size", "Ctrl+0")) runCommand(Command::UiScaleReset);
        if (ImGui::MenuItem("High-contrast light theme", nullptr, &view_.light_theme)) glue_.setLightTheme(view_.light_theme);
        slides_.noteMenuItem("theme.menu_item");
        ImGui::Separator();
        slides_.drawMenuItems();
        ImGui::EndMenu();
    }
    instruments_.drawMenu(scene_);
    if (ImGui::BeginMenu("Help")) {
        ImGui::MenuItem("Shortcuts and mouse", "H / F1", &dialogs_.help_visible);
        ImGui::EndMenu();
    }
    const std::string label = docs_.document.label() + (docs_.document.isModified(scene_) ? "  (modified)" : "");
    ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(label.c_str()).x - ImGui::GetStyle().ItemSpacing.x * 2.0f);
    if (docs_.document.isModified(scene_)) {
        ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "%s", label.c_str());
    } else {
        ImGui::TextDisabled("%s", label.c_str());
    }
    menu_height = ImGui::GetWindowSize().y;
    ImGui::EndMainMenuBar();
}

}  // namespace shadelab::app
