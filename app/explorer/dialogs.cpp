#include "dialogs.h"

#include "imgui_compat.h"
#include "shortcuts.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;

namespace {

void recordRect(DialogState& state, const char* name) {
    const ImVec2 min = ImGui::GetItemRectMin();
    const ImVec2 size = ImGui::GetItemRectSize();
    state.widget_rects[name] = WidgetRect{min.x, min.y, size.x, size.y};
}

void helpWindow(DialogState& state, float ui_scale) {
    if (!state.help_visible) return;
    ImGui::SetNextWindowSize(ImVec2(460.0f * ui_scale, 0.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowPos(ImVec2(40.0f * ui_scale, 60.0f * ui_scale), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Help", &state.help_visible)) {
        ImGui::TextUnformatted("Keyboard (ignored while typing in a text field)");
        if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            ImGui::TableSetupColumn("Keys", ImGuiTableColumnFlags_WidthFixed);
            ImGui::TableSetupColumn("Does");
            ImGui::TableHeadersRow();
            for (const Shortcut& s : shortcutTable()) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextUnformatted(s.keys);
                ImGui::TableSetColumnIndex(1);
                ImGui::TextUnformatted(s.description);
            }
            ImGui::EndTable();
        }
        ImGui::Spacing();
        ImGui::TextUnformatted("Mouse, over the viewport");
        ImGui::BulletText("Left drag: orbit around the target");
        ImGui::BulletText("Right or middle drag: pan");
        ImGui::BulletText("Wheel: zoom");
        ImGui::BulletText("Click: select the object under the cursor");
        ImGui::BulletText("Right click: the viewport's menu (model, shading, instruments, camera, Copy link)");
        ImGui::BulletText("Ctrl+click (or click with the probe tool, V): probe the point: n, l, v, r, h and the numbers");
        ImGui::Spacing();
        ImGui::TextWrapped("Right-click a slider of the panel (shininess, field of view, a light's position or cutoff, the "
                           "eye) for \"Animate this field...\": a GIF or numbered PNGs of it moving. View > Record "
                           "viewport records what the viewport shows into a GIF.");
        ImGui::TextWrapped("Drop a .json preset or an .obj file on the window to open it.");
        ImGui::TextWrapped("On a touch screen (the web page): one finger orbits or drags a slider, two fingers pinch to "
                           "zoom, a tap clicks, and a long press is a right click.");
    }
    ImGui::End();
}

// The files an Open or Save-as dialog offers to pick from, each shown as `label`.
void pathChoice(const std::string& label, const fs::path& path, std::string& target, bool& activated) {
    const std::string text = path.string();
    ImGui::PushID(text.c_str());
    if (ImGui::Selectable(label.c_str(), target == text, ImGuiSelectableFlags_AllowDoubleClick)) {
        target = text;
        if (ImGui::IsMouseDoubleClicked(0)) activated = true;
    }
    if (ImGui::IsItemHovered() && label != text) ImGui::SetTooltip("%s", text.c_str());
    ImGui::PopID();
}

void pathChoices(const char* title, const std::vector<fs::path>& paths, std::string& target, bool& activated) {
    if (paths.empty()) return;
    ImGui::TextDisabled("%s", title);
    for (const fs::path& p : paths) pathChoice(p.string(), p, target, activated);
}

void pathChoices(const std::string& title, const std::vector<ListedPreset>& presets, std::string& target,
                 bool& activated) {
    ImGui::TextDisabled("%s", title.c_str());
    if (presets.empty()) ImGui::TextDisabled("  (none yet)");
    ImGui::Indent();
    for (const ListedPreset& p : presets) pathChoice(p.label, p.path, target, activated);
    ImGui::Unindent();
}

void openDialog(DialogState& state, const DialogEnvironment& env, DialogResults& results, float ui_scale) {
    if (state.open_requested) {
        ImGui::OpenPopup("Open preset");
        state.open_requested = false;
    }
    ImGui::SetNextWindowSize(ImVec2(560.0f * ui_scale, 0.0f), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal("Open preset", nullptr)) return;
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    bool activated = ImGui::InputText("Path", &state.open_path, ImGuiInputTextFlags_EnterReturnsTrue);
    // The lists scroll inside the dialog so it fits a small window.
    const float rows = static_cast<float>(env.example_presets.size() + env.user_presets.size() +
                                          env.recent_presets.size() + 4);
    const float list_height = std::min(rows * ImGui::GetTextLineHeightWithSpacing(),
                                       ImGui::GetMainViewport()->Size.y * 0.6f);
    ImGui::BeginChild("choices", ImVec2(0.0f, list_height));
    if (!env.user_presets_folder.empty()) {
        pathChoices("Your presets (" + env.user_presets_folder.string() + ")", env.user_presets, state.open_path,
                    activated);
    }
    if (!env.example_presets.empty()) {
        pathChoices("Examples (read-only: Save asks where to keep your copy)", env.example_presets, state.open_path,
                    activated);
    }
    pathChoices("Recent", env.recent_presets, state.open_path, activated);
    ImGui::EndChild();
    ImGui::Separator();
    ImGui::BeginDisabled(state.open_path.empty());
    if (ImGui::Button("Open") || (activated && !state.open_path.empty())) {
        results.open = fs::path(state.open_path);
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || imgui_compat::keyPressed(ImGuiKey_Escape)) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

void saveAsDialog(DialogState& state, DialogResults& results, float ui_scale) {
    if (state.save_as_requested) {
        ImGui::OpenPopup("Save preset as");
        state.save_as_requested = false;
    }
    ImGui::SetNextWindowSize(ImVec2(560.0f * ui_scale, 0.0f), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal("Save preset as", nullptr)) return;
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool activated = ImGui::InputText("Path", &state.save_as_path, ImGuiInputTextFlags_EnterReturnsTrue);
    recordRect(state, "save_as.path");
    std::error_code ec;
    const bool exists = !state.save_as_path.empty() && fs::exists(fs::path(state.save_as_path), ec);
    if (exists) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "The file exists and will be replaced.");
    ImGui::TextDisabled("Saving is atomic: a failed save leaves any existing file as it was.");
    ImGui::Separator();
    ImGui::BeginDisabled(state.save_as_path.empty());
    if (ImGui::Button(exists ? "Replace" : "Save") || (activated && !state.save_as_path.empty())) {
        results.save_as = fs::path(state.save_as_path);
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || imgui_compat::keyPressed(ImGuiKey_Escape)) {
        state.quit_after_save = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

// Opens the question `title` when `requested` (and clears it); while it is open, draws its words and
// returns true: the caller adds the buttons and ends the popup.
bool beginUnsavedQuestion(const char* title, bool& requested, const DialogEnvironment& env, const char* question) {
    if (requested) {
        ImGui::OpenPopup(title);
        requested = false;
    }
    if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return false;
    ImGui::Text("%s has unsaved changes.", env.document_label.c_str());
    ImGui::TextUnformatted(question);
    ImGui::Separator();
    return true;
}

void quitQuestion(DialogState& state, const DialogEnvironment& env, DialogResults& results) {
    if (!beginUnsavedQuestion("Unsaved changes", state.quit_requested, env, "Save them before quitting?")) return;
    const bool save_clicked = ImGui::Button("Save");
    recordRect(state, "quit.save");
    if (save_clicked) {
        if (env.has_path) {
            results.save = true;
            results.quit = true;
        } else {
            state.quit_after_save = true;
            state.save_as_requested = true;
        }
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    const bool discard_clicked = ImGui::Button("Quit without saving");
    recordRect(state, "quit.discard");
    if (discard_clicked) {
        results.quit = true;
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    const bool cancel_clicked = ImGui::Button("Cancel");
    recordRect(state, "quit.cancel");
    if (cancel_clicked || imgui_compat::keyPressed(ImGuiKey_Escape)) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

void discardQuestion(DialogState& state, const DialogEnvironment& env, DialogResults& results) {
    if (!beginUnsavedQuestion("Discard changes?", state.discard_requested, env, "Opening another scene discards them."))
        return;
    if (ImGui::Button("Discard and open")) {
        results.discard_confirmed = true;
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || imgui_compat::keyPressed(ImGuiKey_Escape)) {
        results.discard_cancelled = true;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

void errorMessages(DialogState& state, float ui_scale) {
    if (state.errors.empty()) return;
    if (!ImGui::IsPopupOpen("Error")) ImGui::OpenPopup("Error");
    ImGui::SetNextWindowSize(ImVec2(520.0f * ui_scale, 0.0f), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal("Error", nullptr)) return;
    ImGui::TextWrapped("%s", state.errors.front().c_str());
    ImGui::Separator();
    if (ImGui::Button("OK") || imgui_compat::keyPressed(ImGuiKey_Enter) ||
        imgui_compat::keyPressed(ImGuiKey_Escape)) {
        state.errors.erase(state.errors.begin());
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

// File > Copy link, for a scene that uses files of the user's own: which ones, and Download instead.
void copyLinkRefusal(DialogState& state, DialogResults& results, float ui_scale) {
    if (state.copy_link_refusal.empty()) return;
    if (!ImGui::IsPopupOpen("Copy link")) ImGui::OpenPopup("Copy link");
    ImGui::SetNextWindowSize(ImVec2(560.0f * ui_scale, 0.0f), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal("Copy link", nullptr)) return;
    ImGui::TextWrapped("%s", state.copy_link_refusal.c_str());
    ImGui::Separator();
    const bool download = ImGui::Button("Download (Save as...)");
    recordRect(state, "copy_link.download");
    results.download = download;
    ImGui::SameLine();
    if (download || ImGui::Button("Cancel") || imgui_compat::keyPressed(ImGuiKey_Escape)) {
        state.copy_link_refusal.clear();
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

}  // namespace

DialogResults drawDialogs(DialogState& state, const DialogEnvironment& env, float ui_scale) {
    DialogResults results;
    state.widget_rects.clear();
    helpWindow(state, ui_scale);
    openDialog(state, env, results, ui_scale);
    saveAsDialog(state, results, ui_scale);
    quitQuestion(state, env, results);
    discardQuestion(state, env, results);
    errorMessages(state, ui_scale);
    copyLinkRefusal(state, results, ui_scale);
    return results;
}

}  // namespace shadelab::app
