// document_actions.h — what the explorer shows when the open preset's own model cannot be loaded.
//
// The document actions themselves (open, save, save as, the recent list, the settings files) are
// ExplorerApp members defined in document_actions.cpp; the rules they follow (which files are
// read-only, where the user's presets go) are the UI-free ones in document.h.
//
// A preset whose OBJ cannot be loaded (missing, unreadable, not an OBJ) still opens: the document
// keeps the preset's mesh reference untouched, so it is not "modified" and Save writes the reference
// back as it was. The viewport shows the scene's background with a centred "Model not loaded: <file>"
// and a banner above it with the core's message — the words shadelab-render prints for the same file.
#pragma once

#include "widget_rects.h"

#include "shadelab/scene.h"

#include <imgui.h>

#include <filesystem>
#include <string>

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

// Draws the placeholder into `viewport` (window coordinates x, y, w, h) on ImGui's background draw
// list, and the banner as a small ImGui window at the viewport's top. Call between ImGui::NewFrame()
// and ImGui::Render(). `background` is the scene's linear background colour; `srgb` encodes it for
// display as the renderer would. Returns the banner's rectangle (window coordinates).
WidgetRect drawModelNotLoaded(const ModelError& error, const ImVec4& viewport, const Vec3& background, bool srgb,
                              float ui_scale);

}  // namespace shadelab::app
