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
    virtual const char* name() const = 0;
    // Instruments with the same group stand together in the Instruments menu, groups apart by a separator.
    virtual int menuGroup() const = 0;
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
};

// An instrument that is one window, opened and closed from its menu item (the plots, export, lecture
// and challenge windows). Its first appearance keeps to a corner of the viewport.
class WindowInstrument : public Instrument {
public:
    int menuGroup() const override { return 4; }
    void openWindow() { open_ = true; }
    bool windowOpen() const { return open_; }

protected:
    explicit WindowInstrument(const PaneSplit& split) : split_(split) {}
    // The next window first appears `inset` window units (times the UI scale) from the viewport's
    // top-left corner, or 8 units in from its bottom-left corner.
    void firstAtTopLeft(float ui_scale, float inset) const {
        const PaneRect& v = split_.viewport();
        ImGui::SetNextWindowPos(ImVec2(v.x + inset * ui_scale, v.y + inset * ui_scale), ImGuiCond_FirstUseEver);
    }
    void firstAtBottomLeft(float ui_scale) const {
        const PaneRect& v = split_.viewport();
        ImGui::SetNextWindowPos(ImVec2(v.x + 8.0f * ui_scale, v.y + v.h - 8.0f * ui_scale), ImGuiCond_FirstUseEver,
                                ImVec2(0.0f, 1.0f));
    }

    const PaneSplit& split_;
    bool open_ = false;
};

}  // namespace shadelab::app
