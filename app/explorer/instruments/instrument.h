// instrument.h — the one small interface every teaching instrument in the explorer implements.
//
// The host (instrument_host.h) keeps a list of instruments and calls each of them, in its list's
// order, at fixed points of the frame: its menu items (the Instruments menu), its commands (keys),
// its windows, its drawing over the panes, and the notice that the scene changed. An instrument owns
// all of its own state; what several instruments share is the split of the viewport into panes
// (pane_split.h), which they receive at construction, and the widget rectangles the window tests
// read (widget_rects.h).
//
// Nothing here makes GL calls of its own: pictures come from the core's Renderer, numbers from the
// core's reference, and drawing over the panes goes through Dear ImGui's draw lists.
#pragma once

#include "compare_scenes.h"
#include "overlay_geometry.h"
#include "pane_split.h"
#include "shortcuts.h"
#include "widget_rects.h"

#include "shadelab/renderer.h"
#include "shadelab/scene.h"

#include <imgui.h>

#include <cstddef>
#include <filesystem>
#include <optional>

namespace shadelab::app {

// What the explorer has to do for the instruments after the frame.
struct InstrumentRequests {
    std::optional<std::filesystem::path> open_preset;  // lecture mode moved to another step
    bool lecture_step = false;                         // open_preset is a lecture step (no "discard?" question)
    bool scene_replaced = false;                       // challenge mode started: a new, unsaved scene
    // Switch the renderers to this shader folder (empty path: back to the embedded shaders).
    std::optional<std::filesystem::path> use_shader_folder;
};

// One frame as the instruments see it, handed to Instrument::drawWindow.
struct InstrumentFrame {
    Scene& scene;                       // scene A, the document: an instrument may edit it
    Renderer& main;                     // the explorer's renderer (it draws pane 0)
    const ResolvedObjs& obj;   // each object's OBJ file, resolved against the document's folder
    int selected_light = 0;             // the panel's selected light (0-based)
    float ui_scale = 1.0f;              // window units per 96-dpi pixel (fonts and widgets)
    InstrumentRequests& requests;       // what the explorer does after the frame
    bool windows_hidden = false;        // presentation mode: keep the state up to date, draw no window
};

// The drawing passes over one pane, in this order, all clipped to the pane except Markers.
enum class PaneLayer {
    Picture,  // what replaces the shaded picture (false colour, the |A - B| heat map)
    Lines,    // wireframes and normal glyphs
    Labels,   // captions and legends
    Markers,  // the probe's arrows and legend (not clipped: a legend may reach past a narrow pane)
};

// One pane being drawn over.
struct PaneView {
    ImDrawList* list = nullptr;                 // the background draw list (under every window)
    std::size_t index = 0;                      // 0 = A
    PaneRect rect;                              // window coordinates
    const Scene* scene = nullptr;               // the scene it shows; null for the |A - B| pane
    const ScreenProjector* projector = nullptr; // the scene's camera over the pane; null with `scene`
    bool picture_replaced = false;              // a false-colour picture covers the shaded scene
    float ui_scale = 1.0f;
};

class Instrument {
public:
    virtual ~Instrument() = default;

    // A short name for the command line and the settings ("probe", "compare", ...).
    const char* name() const { return name_; }
    // Instruments with the same group stand together in the Instruments menu, groups apart by a separator.
    int menuGroup() const { return menu_group_; }
    // Its entries in the Instruments menu (inside BeginMenu/EndMenu). May edit the scene.
    virtual void drawMenuItems(Scene& scene) { (void)scene; }
    // A key the instrument answers (shortcuts.h). Returns false when the command is not its own.
    virtual bool runCommand(Command command) {
        (void)command;
        return false;
    }
    // Its windows, once per frame, after the pane layout of the frame is known.
    virtual void drawWindow(InstrumentFrame& frame) { (void)frame; }
    // Its drawing over one pane, once per pane and layer (PaneLayer's order).
    virtual void drawPane(const PaneView& pane, PaneLayer layer) {
        (void)pane;
        (void)layer;
    }
    // The scene differs from the one the last frame showed (an edit, an open, undo).
    virtual void sceneChanged(const Scene& scene) { (void)scene; }

protected:
    // `name`: a string literal (it is kept, not copied).
    Instrument(const char* name, int menu_group) : name_(name), menu_group_(menu_group) {}

private:
    const char* name_;
    int menu_group_;
};

// An instrument that is one window, opened and closed from its menu item (the plots, export, lecture
// and challenge windows). It answers name(), its menu item and the frame's window; the instrument
// draws only the open window's contents (drawOpenWindow). Its first appearance keeps to a corner of
// the viewport.
class WindowInstrument : public Instrument {
public:
    // Where the window first appears: `inset` window units (times the UI scale) in from the
    // viewport's top-left corner, or 8 units in from its bottom-left corner.
    struct Placement {
        bool bottom_left = false;
        float inset = 8.0f;
    };
    // The menu item's text and its key hint (shortcuts.h; null: none).
    struct MenuItem {
        const char* label;
        const char* shortcut = nullptr;
    };

    void drawMenuItems(Scene&) final { ImGui::MenuItem(menu_.label, menu_.shortcut, &open_); }
    // Draws nothing while closed or in presentation mode (the state stays as it is).
    void drawWindow(InstrumentFrame& frame) final {
        if (!open_ || frame.windows_hidden) return;
        const PaneRect& v = split_.viewport();
        const float s = frame.ui_scale;
        if (placement_.bottom_left)
            ImGui::SetNextWindowPos(ImVec2(v.x + 8.0f * s, v.y + v.h - 8.0f * s), ImGuiCond_FirstUseEver,
                                    ImVec2(0.0f, 1.0f));
        else
            ImGui::SetNextWindowPos(ImVec2(v.x + placement_.inset * s, v.y + placement_.inset * s),
                                    ImGuiCond_FirstUseEver);
        drawOpenWindow(frame);
    }
    void openWindow() { open_ = true; }
    bool windowOpen() const { return open_; }

protected:
    // `name`: as Instrument::name(). Window instruments share the menu's last group.
    WindowInstrument(const PaneSplit& split, const char* name, MenuItem menu, Placement placement)
        : Instrument(name, 4), split_(split), menu_(menu), placement_(placement) {}
    // The window itself (ImGui::Begin ... End), after its first position is set. `open_` is its
    // close box.
    virtual void drawOpenWindow(InstrumentFrame& frame) = 0;

    const PaneSplit& split_;
    bool open_ = false;

private:
    MenuItem menu_;
    Placement placement_;
};

}  // namespace shadelab::app
