// dialogs.h — the explorer's windows besides the panel: the help window (shortcuts), the Open and
// Save-as dialogs (a path field plus the examples with their sub-folders, the user's presets and the
// recent files: Dear ImGui has no native file dialog), the "unsaved changes" question on quit, and error messages. Call drawDialogs() once per
// frame between ImGui::NewFrame() and ImGui::Render(), outside any other ImGui window.
#pragma once

#include "example_files.h"
#include "widget_rects.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

struct DialogState {
    bool help_visible = false;
    // Set these to open a dialog on the next drawDialogs().
    bool open_requested = false;
    bool save_as_requested = false;
    bool quit_requested = false;
    bool discard_requested = false;  // "discard unsaved changes?" before opening another scene
    bool quit_after_save = false;  // a "Save" answer to the quit question went through Save as
    std::string open_path;
    std::string save_as_path;
    std::vector<std::string> errors;  // shown one after the other
    // Copy link's words when the scene uses files of the user's own (copy_link.h): shown with a
    // Download button that opens Save as.
    std::string copy_link_refusal;
    WidgetRects widget_rects;         // the open dialog's buttons, for the window tests
};

struct DialogEnvironment {
    std::string document_label;  // "gold_sphere.json" or "untitled"
    bool has_path = false;  // a path Save may write to (false for an untitled or read-only document)
    std::vector<ListedPreset> example_presets;  // read-only; labels relative to the examples folder
    std::vector<ListedPreset> user_presets;     // in user_presets_folder
    std::filesystem::path user_presets_folder;
    std::vector<std::filesystem::path> recent_presets;
};

struct DialogResults {
    std::optional<std::filesystem::path> open;     // open this preset
    std::optional<std::filesystem::path> save_as;  // save the scene here
    bool save = false;                             // save to the document's path (quit question)
    bool quit = false;                             // quit now, discarding or after saving
    bool discard_confirmed = false;                // drop the unsaved changes and open the other scene
    bool discard_cancelled = false;
    bool download = false;                         // Copy link's Download: Save as, with its proposed path
};

DialogResults drawDialogs(DialogState& state, const DialogEnvironment& env, float ui_scale);

}  // namespace shadelab::app
