// panel.h — the Dear ImGui panel that edits a shadelab::Scene.
//
// Contract: drawPanel() must be called between ImGui::NewFrame() and ImGui::Render(). It edits the
// Scene in place (only ever with values that pass shadelab/validity.h / validateAttenuation) and reports what
// it cannot do itself — opening or saving files, screenshots, a camera reset — as PanelRequests for
// the explorer to carry out. It holds no lighting maths; its one GL work is the texture slots'
// thumbnails (texture_slots.h), uploaded with the explorer's context current.
#pragma once

#include "example_files.h"
#include "widget_rects.h"

#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"

#include <imgui.h>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

class TextureSlots;  // texture_slots.cpp: the slots' inputs and thumbnails

// Explorer settings the panel edits that are not part of the Scene (and so not saved in presets).
struct ViewSettings {
    bool light_markers = true;
    bool screenshot_custom_size = false;
    int screenshot_width = 1920;
    int screenshot_height = 1080;
    std::string screenshot_folder;  // empty: the current working directory
    bool presentation = false;      // Tab: only the scene (no menu bar, panel, status line or instrument window)
    bool light_theme = false;       // the high-contrast light theme, for bright rooms
};

// What a slider's context menu asks for ("Animate this field...", widgets.h's animateFieldMenu): a
// field path as shadelab-render --animate takes it and the values to start from.
struct AnimateFieldRequest {
    std::string field;  // "objects[0].material.shininess", "lights[0].orbit", "camera.orbit"
    std::string from;   // JSON: "51.2", "[1, 2, 3]"
    std::string to;
};

// Panel state that outlives a frame but is not part of the Scene.
struct PanelState {
    bool link_ambient_to_diffuse = false;
    bool uniform_scale = false;
    int selected_light = 0;
    std::string obj_path_input;
    std::string mesh_error;  // set by the explorer when the renderer refused a mesh
    bool open_objects = false;  // set by the explorer: open the Objects section once (a model did not load)
    // The object the panel edits (an index into scene.objects, kept in range by selectedObject) and the
    // Objects section's inputs (objects_section.h).
    std::size_t selected_object = 0;
    bool same_material_for_all = false;
    std::string object_name_input;
    std::string add_obj_input;
    // Messages for edits that were refused, keyed by the widget's ImGui ID; shown under the widget
    // until it receives a valid value.
    std::map<ImGuiID, std::string> refused;
    // Where some widgets were drawn this frame (window coordinates), for the window tests.
    WidgetRects widget_rects;
    // Set by a slider's context menu; the explorer takes it and opens the Animate window.
    std::optional<AnimateFieldRequest> animate_request;
    // The material's texture slots (texture_slots.h), made on first use.
    std::shared_ptr<TextureSlots> texture_slots;
    // Sets link_ambient_to_diffuse from the scene (call after a preset is opened).
    void resetFor(const Scene& scene);
};

// What the panel shows but does not own.
struct PanelEnvironment {
    std::string document_label;    // "gold_sphere.json" or "untitled"
    bool modified = false;
    std::vector<ListedPreset> example_presets;  // with sub-folders ("lecture/01-ambient-only.json")
    std::vector<std::filesystem::path> example_objs;
    std::vector<std::filesystem::path> recent_presets;
    int viewport_width = 0;        // framebuffer pixels, for "screenshot at window size"
    int viewport_height = 0;
    std::string last_screenshot;   // path of the last screenshot written, if any
    ResolvedObjs resolved;         // the objects' OBJ files and the folder texture maps resolve against
    Filter default_filter = Filter::Trilinear;  // the renderer's, for maps that name none (Renderer::defaultFilter)
};

// Actions the explorer carries out after the frame.
struct PanelRequests {
    std::optional<std::filesystem::path> open_preset;
    bool show_open_dialog = false;
    bool save = false;
    bool show_save_as_dialog = false;
    bool new_default_scene = false;
    bool screenshot = false;
    bool copy_link = false;        // File -> Copy link
    bool reset_camera = false;
    bool frame_selection = false;  // View -> Frame selection (F)
    bool frame_scene = false;      // View -> Frame scene
    void merge(const PanelRequests& other);
};

// The object the panel edits: scene.objects[state.selected_object], the index brought into range first.
Object& selectedObject(Scene& scene, PanelState& state);

// Draws the panel as an ImGui window pinned to the right edge of the area
// [area_min, area_min + area_size] (window coordinates), resizable in width. Returns the requests
// and writes the panel's left edge (the viewport's right edge) to `panel_left`.
PanelRequests drawPanel(Scene& scene, PanelState& state, ViewSettings& view, const PanelEnvironment& env,
                        ImVec2 area_min, ImVec2 area_size, float ui_scale, float& panel_left);

}  // namespace shadelab::app
