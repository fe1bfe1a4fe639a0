// instrument_host.h — the teaching instruments inside the explorer, behind one host: the vector
// probe, the A/B comparison and its |A − B| heat map, flat/Gouraud/Phong side by side, the mesh
// overlays, the false-colour and term views, the plots, export, lecture mode, challenge mode and the
// live shader folder (one Instrument each, instrument.h).
//
// One InstrumentHost lives in the ExplorerApp. It owns the viewport's split into panes (pane_split.h),
// the widget rectangles the window tests read, and a list of instruments, which it reaches only
// through the Instrument interface; it keeps none of their state. Each frame the explorer asks it how
// the viewport is divided (panes()), which scene each pane shows (paneScenes()) and which renderer
// draws it (paneRenderer()), then lets it draw the instruments' windows and their drawing over the
// panes.
#pragma once

#include "instrument.h"
#include "pane_split.h"

#include "shadelab/image.h"

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

// The names InstrumentOptions::open accepts: probe, compare, shading, difference, plots, export,
// shaders, lecture, challenge, wireframe, normals.
const std::vector<std::string>& instrumentNames();

class InstrumentHost {
public:
    explicit InstrumentHost(const InstrumentOptions& options);
    ~InstrumentHost();
    InstrumentHost(const InstrumentHost&) = delete;
    InstrumentHost& operator=(const InstrumentHost&) = delete;

    // The instruments open now, as the names InstrumentOptions::open reopens them with (the explorer
    // remembers them). Lecture and challenge mode are left out: opening them replaces the scene.
    std::vector<std::string> openNames() const;

    // The instruments, in the order their windows are drawn.
    const std::vector<std::unique_ptr<Instrument>>& instruments() const { return instruments_; }

    // ---- layout --------------------------------------------------------------------------------
    // The panes of this frame for the viewport rectangle (window units), and the framebuffer's height
    // and scale (pixels per window unit), used to map clicks to pixels.
    void layout(const PaneRect& viewport, int framebuffer_height, float scale_x, float scale_y);
    const std::vector<PaneRect>& panes() const { return split_.panes(); }
    const PanePixels& panePixels(int pane) const { return split_.panePixels(pane); }
    ViewLayout viewLayout() const { return split_.viewLayout(); }
    std::vector<Scene> paneScenes(const Scene& a) const { return split_.paneScenes(a); }
    Renderer& paneRenderer(int pane, Renderer& main) { return split_.paneRenderer(pane, main); }

    // ---- input ---------------------------------------------------------------------------------
    // True when an instrument claims a left press with these GLFW modifier bits (Instrument::claimsPress):
    // the explorer then neither orbits nor selects, and hands the press to press().
    bool claimsPress(int mods) const;
    // The press at window point (x, y), handed to the first instrument that claims it.
    ClickPick press(double x, double y, int mods, const InstrumentContext& context);
    // The object under window point (x, y) for a click that selects (Instrument::click): the first
    // instrument's answer, or nothing found.
    ClickPick click(double x, double y, const InstrumentContext& context);
    // The explorer's selection, every frame before the panes are drawn: the object B's material goes
    // to in A | B (or every object) and the object outlined.
    void setSelection(const Selection& selection);
    // Whether an instrument has idle work to do, and doing it (Instrument::idlePending, idleWork).
    // idleWork returns whether a frame is needed to show its result.
    bool idlePending(const InstrumentContext& context) const;
    bool idleWork(const InstrumentContext& context);
    // The first instrument that answers `command` runs it. Returns false when none does.
    bool runCommand(Command command);

    // ---- what the explorer draws ---------------------------------------------------------------
    // What the instruments together ask of the panes' drawing this frame (the renderers' wireframe).
    PaneRequests paneRequests() const;
    // True when an instrument's picture covers pane `pane` this frame (Instrument::coversPane).
    bool coversPane(std::size_t pane) const;
    // The picture of a pane that shows no scene, for a viewport screenshot (Instrument::screenshotPane).
    std::optional<Image> screenshotPane(std::size_t pane, int width, int height, const InstrumentContext& context);

    // ---- each frame ----------------------------------------------------------------------------
    // The Instruments menu: each instrument's items, groups apart by separators.
    void drawMenu(Scene& scene);
    // The instruments' windows. `selected_light` is the panel's selection (the plots' attenuation
    // table applies to it). May edit `scene` (plots, term views, tessellation, challenge start).
    // `windows_hidden` (presentation mode): the instruments keep their state up to date and draw no window.
    InstrumentRequests drawWindows(Scene& scene, Renderer& main, const ResolvedObjs& obj, int selected_light,
                                   float ui_scale, bool windows_hidden = false);
    // The instruments' drawing over the panes (captions, wireframes, glyphs, false colour, the probe),
    // under every window.
    void drawOverlays(const Scene& scene, float ui_scale);
    // The scene differs from the one the last frame showed.
    void sceneChanged(const Scene& scene);
    // After the first frame (the start-up probe, InstrumentOptions::probe_fraction).
    void afterFirstFrame(const InstrumentContext& context);
    // The instruments' lines for scripted runs and the window tests (Instrument::report), the empty ones left out.
    std::vector<std::string> reports(const Scene& a) const;

    // ---- between frames ------------------------------------------------------------------------
    // The shortest Instrument::pollInterval; empty: no instrument needs waking.
    std::optional<std::chrono::milliseconds> pollInterval() const;
    // Every instrument's poll(). Returns whether any needs a frame.
    bool poll(Renderer& main);
    // The explorer's renderers read their shaders from `folder`, or refused it (Instrument::shaderFolderChanged).
    void shaderFolderChanged(const std::filesystem::path& folder, const std::string& refusal = {});

    const WidgetRects& widgetRects() const { return rects_; }

private:
    PaneSplit split_;
    WidgetRects rects_;
    std::vector<std::unique_ptr<Instrument>> instruments_;  // window order
    std::vector<Instrument*> menu_;                         // menu order
};

}  // namespace shadelab::app
