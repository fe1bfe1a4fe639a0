// instrument.h — the one small interface every teaching instrument in the explorer implements.
//
// The host (instrument_host.h) keeps a list of instruments and reaches them only through this
// interface, calling each of them, in its list's order, at fixed points of the frame: its menu items
// (the Instruments menu), its commands (keys), its windows, its drawing over the panes, the notice
// that the scene changed, and the explorer's questions between frames (a press or click in the
// viewport, idle work, a scripted run's report). An instrument owns all of its own state; what
// several instruments share is the split of the viewport into panes (pane_split.h), which they
// receive at construction, and the widget rectangles the window tests read (widget_rects.h). What
// an instrument needs of the explorer outside a frame comes as an InstrumentContext.
//
// Nothing here makes GL calls of its own: pictures come from the core's Renderer, numbers from the
// core's reference, and drawing over the panes goes through Dear ImGui's draw lists.
#pragma once

#include "compare_scenes.h"
#include "overlay_geometry.h"
#include "pane_split.h"
#include "shortcuts.h"
#include "widget_rects.h"

#include "shadelab/false_color.h"
#include "shadelab/image.h"
#include "shadelab/renderer.h"
#include "shadelab/scene.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::app {

// Start-up choices (command line; the window tests use them to open an instrument directly). Each
// instrument takes its own part (Instrument::start).
struct InstrumentOptions {
    // Any of instrumentNames() (instrument_host.h). Unknown names are refused by the command line, not here.
    std::vector<std::string> open;
    // Probe the point at this fraction of pane A (x right, y down, 0..1) after the first frame.
    std::optional<std::array<double, 2>> probe_fraction;
    std::filesystem::path shader_dir;  // the folder "watch shaders" reads (default: shaderSourceDir())
    bool watch_shaders = false;
    int plots_tab = -1;                // 0 lobe, 1 polar, 2 alpha <-> beta, 3 attenuation
    int lecture_step = 1;              // with "lecture": the step to open first (1-based; past the end: the last)
    // With "challenge": the built-in challenge to start at once (its index in challenges.json's list).
    std::optional<std::size_t> challenge;
    // A false-colour view to show from the start (explorer --view), and its light (0-based; unset:
    // the first light that suits the view, see preferredLight in term_views.h).
    std::optional<FalseColorView> false_color_view;
    std::optional<int> false_color_light;

    // Whether `open` names `name`.
    bool opens(std::string_view name) const { return std::find(open.begin(), open.end(), name) != open.end(); }
};

// What an instrument may use of the explorer outside its windows (a press, idle work, the first frame).
struct InstrumentContext {
    const Scene& scene;         // scene A, the document
    Renderer& main;             // the explorer's renderer (it draws pane 0)
    const ResolvedObjs& obj;    // each object's OBJ file, resolved against the document's folder
};

// What a press or click in the viewport found.
struct ClickPick {
    bool on_scene_pane = false;         // false: outside every pane that shows a scene (or it failed to render)
    std::optional<std::size_t> object;  // the object under the cursor; empty: the background
    // Why nothing could be picked, in the status line's words with the instrument's own name first
    // ("Select: ...", "Probe: ..."); empty when something was.
    std::string error;
};

// The explorer's selection, handed to every instrument each frame before the panes are drawn.
struct Selection {
    std::size_t object = 0;              // the object the panel edits (and the outline shows)
    bool same_material_for_all = false;  // the panel edits every object's material at once
    bool settled = true;                 // no gesture or held widget is changing the scene
};

// What the instruments together ask of the panes' drawing this frame; each sets its own part
// (Instrument::shapePanes) and the host reads the whole.
struct PaneRequests {
    bool heat_map_pane = false;     // the |A - B| heat map takes a pane of its own (pane_split.h)
    bool picture_replaced = false;  // a false-colour view is chosen: its picture covers the drawn scene
    bool wireframe = false;         // the wireframe overlay is on
    // Whether the panes' renderers draw the wireframe: not under a false-colour picture, which covers
    // the drawn scene (the mesh overlays draw the wireframe over the picture instead).
    bool rendererWireframe() const { return wireframe && !picture_replaced; }
};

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

    // ---- start-up and settings ----
    // Opens what `options` ask of this instrument (InstrumentOptions::open names it, or its own fields).
    virtual void start(const InstrumentOptions& options) { (void)options; }
    // Appends the names InstrumentOptions::open reopens this instrument's present state with (the
    // explorer remembers them). An instrument whose opening replaces the scene appends none.
    virtual void appendOpenNames(std::vector<std::string>& names) const { (void)names; }

    // ---- the panes ----
    // Sets this instrument's part of what the panes' drawing needs this frame.
    virtual void shapePanes(PaneRequests& requests) const { (void)requests; }
    // True when this instrument's picture covers pane `pane` this frame: the explorer does not draw
    // the shaded scene under it.
    virtual bool coversPane(std::size_t pane) const {
        (void)pane;
        return false;
    }
    // The picture of pane `pane` in a viewport screenshot at `width` x `height` pixels, for a pane
    // that shows no scene but this instrument's own picture (the |A - B| heat map); empty otherwise.
    virtual std::optional<Image> screenshotPane(std::size_t pane, int width, int height, const InstrumentContext& context) {
        (void)pane, (void)width, (void)height, (void)context;
        return std::nullopt;
    }

    // ---- the pointer and the selection ----
    // True when a left press in the viewport with these GLFW modifier bits is this instrument's: the
    // explorer neither orbits nor selects then, and hands the press to press().
    virtual bool claimsPress(int mods) const {
        (void)mods;
        return false;
    }
    // A press this instrument claimed, at window point (x, y). `object`: the object the explorer selects.
    virtual ClickPick press(double x, double y, const InstrumentContext& context) {
        (void)x, (void)y, (void)context;
        return {};
    }
    // A click that selects (press and release in place, claimed by no instrument) at window point
    // (x, y): what lies under it, when this instrument is the one that finds out; empty otherwise.
    virtual std::optional<ClickPick> click(double x, double y, const InstrumentContext& context) {
        (void)x, (void)y, (void)context;
        return std::nullopt;
    }
    // The explorer's selection, every frame before the panes are drawn.
    virtual void setSelection(const Selection& selection) { (void)selection; }

    // ---- between frames ----
    // Whether idleWork() has something to do now (the explorer then does it when no frame is pending).
    virtual bool idlePending(const InstrumentContext& context) const {
        (void)context;
        return false;
    }
    // Does the work idlePending() announced. Returns whether a frame is needed to show its result.
    virtual bool idleWork(const InstrumentContext& context) {
        (void)context;
        return false;
    }
    // How often the explorer should wake to call poll() while it is idle; empty: no need.
    virtual std::optional<std::chrono::milliseconds> pollInterval() const { return std::nullopt; }
    // Looks at what this instrument watches outside the explorer (files). Returns whether a frame is needed.
    virtual bool poll(Renderer& main) {
        (void)main;
        return false;
    }
    // The explorer's renderers read their shaders from `folder` (empty: the embedded copies), or, with
    // `refusal` not empty, refused to switch to it (why), keeping the folder they had.
    virtual void shaderFolderChanged(const std::filesystem::path& folder, const std::string& refusal) {
        (void)folder, (void)refusal;
    }
    // After the explorer's first frame (the pane layout is known).
    virtual void afterFirstFrame(const InstrumentContext& context) { (void)context; }
    // One line for scripted runs and the window tests (empty: nothing to say).
    virtual std::string report(const Scene& scene) const {
        (void)scene;
        return {};
    }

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
    // Opens the window when InstrumentOptions::open names it (name()).
    void start(const InstrumentOptions& options) override {
        if (options.opens(name())) open_ = true;
    }
    // Its name while the window is open (see Instrument::appendOpenNames).
    void appendOpenNames(std::vector<std::string>& names) const override {
        if (open_) names.emplace_back(name());
    }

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
