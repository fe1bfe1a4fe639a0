#include "viewport_menu.h"

#include "shadelab/lighting_models.h"

#include <imgui.h>

#include <string>

namespace shadelab::app {

namespace {

constexpr const char* kPopupId = "viewport_menu";

void recordItem(ViewportMenuState& state, const std::string& entry) {
    const ImVec2 min = ImGui::GetItemRectMin(), size = ImGui::GetItemRectSize();
    state.widget_rects[std::string(kPopupId) + "." + entry] = WidgetRect{min.x, min.y, size.x, size.y};
}

// One entry for a command: the shortcut table's description and keys, so the menu teaches the key.
bool commandItem(ViewportMenuState& state, Command command, const char* entry, bool selected = false, bool enabled = true,
                 const char* label = nullptr) {
    const Shortcut* shortcut = shortcutFor(command);
    const char* text = label != nullptr ? label : shortcut != nullptr ? shortcut->description : entry;
    const bool chosen = ImGui::MenuItem(text, shortcut != nullptr ? shortcut->keys : nullptr, selected, enabled);
    recordItem(state, entry);
    return chosen;
}

}  // namespace

ViewportMenuChoice drawViewportMenu(ViewportMenuState& state, const Scene& scene, bool presenting, bool can_undo,
                                    bool can_redo) {
    ViewportMenuChoice choice;
    if (state.requested) {
        state.at = *std::exchange(state.requested, std::nullopt);
        ImGui::SetNextWindowPos(ImVec2(static_cast<float>(state.at[0]), static_cast<float>(state.at[1])));
        ImGui::OpenPopup(kPopupId);
    }
    state.widget_rects.clear();
    if (!ImGui::BeginPopup(kPopupId)) return choice;
    state.widget_rects[kPopupId] = WidgetRect{ImGui::GetWindowPos().x, ImGui::GetWindowPos().y, ImGui::GetWindowSize().x,
                                              ImGui::GetWindowSize().y};
    if (ImGui::MenuItem("Select the object here")) choice.select = true;
    recordItem(state, "select");
    ImGui::Separator();
    for (const LightingModelInfo& m : lightingModels()) {
        if (ImGui::MenuItem(m.name, nullptr, scene.model == m.id)) choice.model = m.id;
        recordItem(state, std::string("model.") + m.key);
    }
    ImGui::Separator();
    const struct {
        Command command;
        const char* entry;
        ShadingModel shading;
    } shadings[] = {{Command::ShadingFlat, "shading.flat", ShadingModel::Flat},
                    {Command::ShadingGouraud, "shading.gouraud", ShadingModel::Gouraud},
                    {Command::ShadingPhong, "shading.phong", ShadingModel::Phong}};
    for (const auto& s : shadings) {
        if (commandItem(state, s.command, s.entry, scene.shading == s.shading)) choice.command = s.command;
    }
    ImGui::Separator();
    const struct {
        Command command;
        const char* entry;
    } tools[] = {{Command::ToggleProbeTool, "probe"},   {Command::ToggleCompare, "compare"},
                 {Command::ToggleShadingTriptych, "triptych"}, {Command::ToggleDifference, "difference"},
                 {Command::TogglePlots, "plots"},       {Command::ResetCamera, "reset_camera"},
                 {Command::FrameSelection, "frame_selection"}};
    for (const auto& t : tools) {
        if (commandItem(state, t.command, t.entry)) choice.command = t.command;
    }
    ImGui::Separator();
    if (commandItem(state, Command::Undo, "undo", false, can_undo)) choice.command = Command::Undo;
    if (commandItem(state, Command::Redo, "redo", false, can_redo)) choice.command = Command::Redo;
    ImGui::Separator();
    if (commandItem(state, Command::TogglePresentation, "presentation", presenting, true,
                    presenting ? "Show the panel and the menus" : nullptr))
        choice.command = Command::TogglePresentation;
    if (ImGui::MenuItem("Copy link")) choice.copy_link = true;
    recordItem(state, "copy_link");
    if (commandItem(state, Command::ToggleHelp, "help")) choice.command = Command::ToggleHelp;
    ImGui::EndPopup();
    return choice;
}

}  // namespace shadelab::app
