// viewport_menu.h — the viewport's context menu: a right click on the viewport (a press and release
// with no pan between them) opens it at that point; in the browser a long press of a finger does the
// same (app/web/touch.js), so a tablet without a keyboard reaches what the shortcuts do.
//
// It offers: select the object under the point, the lighting model and the shading, the teaching
// instruments, the camera, undo and redo, presentation mode, Copy link and the help. Each entry that
// has a shortcut is a Command, named and labelled by the shortcut table (shortcuts.h), so the menu
// and the keys cannot disagree. The menu is drawn in presentation mode too: there it is the way back
// to the panel without the Tab key.
#pragma once

#include "shortcuts.h"
#include "widget_rects.h"

#include "shadelab/scene.h"

#include <array>
#include <optional>

namespace shadelab::app {

struct ViewportMenuState {
    std::optional<std::array<double, 2>> requested;  // open at this window point on the next frame
    std::array<double, 2> at{0.0, 0.0};              // where it was opened (the point "Select" picks)
    // The open menu's rectangle ("viewport_menu") and its entries' ("viewport_menu.<entry>"), window
    // coordinates, for the --layout-file; empty while the menu is closed.
    WidgetRects widget_rects;
};

// What the user chose this frame; at most one of the fields is set.
struct ViewportMenuChoice {
    std::optional<Command> command;
    std::optional<LightingModel> model;    // from the lighting-model list (the table's, lighting_models.h)
    bool select = false;                   // select the object at state.at
    bool copy_link = false;
};

// Call between ImGui::NewFrame() and ImGui::Render(). `scene` marks the model and shading in use;
// undo and redo are greyed where the edit history has no step; `presenting` names the presentation
// entry "Show the panel" instead of "Presentation".
ViewportMenuChoice drawViewportMenu(ViewportMenuState& state, const Scene& scene, bool presenting, bool can_undo,
                                    bool can_redo);

}  // namespace shadelab::app
