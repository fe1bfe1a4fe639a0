// document_actions.h — what the explorer shows when the open preset's own model cannot be loaded.
//
// The document actions themselves (open, save, save as, the recent list, the settings files) are
// ExplorerApp members defined in document_actions.cpp; the rules they follow (which files are
// read-only, where the user's presets go) are the UI-free ones in document.h.
//
// A preset whose OBJ cannot be loaded (missing, unreadable, not an OBJ) still opens: the document
// keeps the preset's mesh reference untouched, so it is not "modified" and Save writes the reference
// back as it was. The renderer leaves that object out (ResolvedObjs::not_loaded) and draws the others;
// the viewport marks the object where it stands with "Model not loaded: <file>", the Objects list flags
// it, and a banner gives the core's message — the words shadelab-render prints for the same file.
#pragma once

#include "compare_scenes.h"
#include "widget_rects.h"

#include "shadelab/scene.h"

#include <imgui.h>

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::app {

struct ModelError {
    MeshDesc mesh;                // the mesh reference that failed, exactly as the document holds it
    std::filesystem::path file;   // the OBJ it resolved to
    std::string message;          // the core's MeshError text, naming the file and the reason
    std::size_t object = 0;       // the index in scene.objects of the object whose mesh it is
    std::string object_name;      // that object's name (may be empty)
    // Whether `scene` still holds that mesh at that object (an edit of it ends the error).
    bool stillIn(const Scene& scene) const { return object < scene.objects.size() && scene.objects[object].mesh == mesh; }
};

// Marks each error's object in `pane` (window coordinates): a ring at its origin (transform.translate,
// projected with scene.camera; brought inside the pane when it lies outside it or behind the eye) and
// the label "Model not loaded: <file> (<name>)", on ImGui's background draw list; and the banner, one
// small ImGui window at the pane's top listing every error. Records "model_error.marker.<object>" and
// "model_error.banner" (window coordinates) in `rects`. Call between ImGui::NewFrame() and Render().
void drawModelErrors(const std::vector<ModelError>& errors, const Scene& scene, const PaneRect& pane, float ui_scale,
                     WidgetRects& rects);

}  // namespace shadelab::app
