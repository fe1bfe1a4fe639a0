// objects_section.cpp — the Objects section of the panel (objects_section.h).
#include "objects_section.h"

#include "scene_objects.h"
#include "widgets.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <array>
#include <filesystem>
#include <string>

namespace shadelab::app {

Object& selectedObject(Scene& scene, PanelState& state) {
    if (scene.objects.empty()) scene.objects.push_back(Object{});  // the panel always edits an object
    state.selected_object = clampSelection(scene, state.selected_object);
    return scene.objects[state.selected_object];
}

namespace {
std::string labelOf(const Object& object, std::size_t index) {
    const std::string name = object.name.empty() ? "(unnamed)" : object.name;
    return std::to_string(index + 1) + ". " + name + "  [" + toString(object.mesh.shape) + "]##object" +
           std::to_string(index);
}

void select(PanelState& state, const Scene& scene, std::size_t index) {
    state.selected_object = clampSelection(scene, index);
    state.object_name_input = scene.objects.empty() ? std::string() : scene.objects[state.selected_object].name;
}
}  // namespace

void objectsSection(Scene& scene, PanelState& state, const ResolvedObjs& resolved, PanelRequests& requests) {
    Object& current = selectedObject(scene, state);
    if (state.object_name_input != current.name && !ImGui::IsAnyItemActive()) state.object_name_input = current.name;
    const float rows = static_cast<float>(std::min<std::size_t>(scene.objects.size(), 8));
    if (ImGui::BeginListBox("##objects", ImVec2(-1.0f, (rows + 0.5f) * ImGui::GetTextLineHeightWithSpacing()))) {
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const bool not_loaded = resolved.isNotLoaded(i);
            if (not_loaded) ImGui::PushStyleColor(ImGuiCol_Text, refusedColour());
            const std::string label = not_loaded ? "(not loaded) " + labelOf(scene.objects[i], i) : labelOf(scene.objects[i], i);
            if (ImGui::Selectable(label.c_str(), i == state.selected_object)) select(state, scene, i);
            if (not_loaded) {
                ImGui::PopStyleColor();
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("Its model did not load: see the banner over the viewport");
                recordRect(state, ("objects.not_loaded." + std::to_string(i)).c_str());
            }
        }
        ImGui::EndListBox();
    }
    ImGui::TextDisabled("%zu of at most %zu objects", scene.objects.size(), kMaxObjects);

    if (ImGui::InputText("Name", &state.object_name_input)) selectedObject(scene, state).name = state.object_name_input;
    if (ImGui::Button("Duplicate")) select(state, scene, duplicateObject(scene, state.selected_object));
    ImGui::SameLine();
    ImGui::BeginDisabled(scene.objects.size() <= 1);
    if (ImGui::Button("Delete")) select(state, scene, deleteObject(scene, state.selected_object));
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::ArrowButton("##up", ImGuiDir_Up)) select(state, scene, moveObject(scene, state.selected_object, -1));
    ImGui::SameLine();
    if (ImGui::ArrowButton("##down", ImGuiDir_Down)) select(state, scene, moveObject(scene, state.selected_object, +1));

    const std::array<MeshShape, 5> shapes{MeshShape::Sphere, MeshShape::Icosphere, MeshShape::Cube, MeshShape::Torus,
                                          MeshShape::Plane};
    if (ImGui::BeginCombo("Add shape", "choose...")) {
        for (MeshShape shape : shapes)
            if (ImGui::Selectable(toString(shape))) select(state, scene, addShape(scene, shape, state.selected_object));
        ImGui::EndCombo();
    }
    ImGui::InputText("##add_obj", &state.add_obj_input);
    ImGui::SameLine();
    if (ImGui::Button("Add OBJ")) {
        std::error_code ec;
        const std::filesystem::path typed(state.add_obj_input);
        if (!typed.empty() && std::filesystem::is_regular_file(typed, ec)) {
            select(state, scene,
                   addObj(scene, std::filesystem::absolute(typed, ec).lexically_normal().string(), state.selected_object));
            requests.frame_selection = true;  // a model the user brings is framed
        }
    }

    ImGui::Checkbox("Same material for all", &state.same_material_for_all);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The Material section edits every object at once (each takes the selected object's material)");
    if (selectedObject(scene, state).mesh.shape == MeshShape::Obj)
        ImGui::Checkbox("Fit into the unit sphere", &selectedObject(scene, state).mesh.fit);
    if (ImGui::Button("Frame selection (F)")) requests.frame_selection = true;
    ImGui::SameLine();
    if (ImGui::Button("Frame scene")) requests.frame_scene = true;
}

}  // namespace shadelab::app
