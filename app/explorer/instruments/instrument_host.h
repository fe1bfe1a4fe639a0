// instrument_host.h — the teaching instruments inside the explorer, behind one host: the vector
// probe, the A/B comparison and its |A − B| heat map, flat/Gouraud/Phong side by side, the mesh
// overlays, the false-colour and term views, the plots, export, lecture mode, challenge mode and the
// live shader folder (one Instrument each, instrument.h).
//
// One InstrumentHost lives in the ExplorerApp. It owns the viewport's split into panes (pane_split.h),
// the widget rectangles the window tests read, and a list of instruments; it keeps none of their
// state. Each frame the explorer asks it how the viewport is divided (panes()), which scene each pane
// shows (paneScenes()) and which renderer draws it (paneRenderer()), then lets it draw the
// instruments' windows and their drawing over the panes.
#pragma once

#include "difference_map.h"
#include "instrument.h"
#include "pane_split.h"
#include "selection_outline.h"

#include "shadelab/false_color.h"

#include <array>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

class CompareInstrument;
class FalseColorInstrument;
class LiveShaders;
class MeshOverlays;
class ProbeInstrument;
class SelectionOutline;

// Start-up choices (command line; the window tests use them to open an instrument directly).
struct InstrumentOptions {
    // Any of instrumentNames(). Unknown names are refused by the command line, not here.
    std::vector<std::string> open;
    // Probe the point at this fraction of pane A (x right, y down, 0..1) after the first frame.
    std::optional<std::array<double, 2>> probe_fraction;
    std::filesystem::path shader_dir;  // the folder "watch shaders" reads (default: shaderSourceDir())
    bool watch_shaders = false;
    int plots_tab = -1;                // 0 lobe, 1 polar, 2 alpha <-> beta, 3 attenuation
    int lecture_step = 1;              // with "lecture": the step to open first (1-based; past the end: the last)
    // A false-colour view to show from the start (explorer --view), and its light (0-based; unset:
    // the first light that suits the view, see preferredLight in term_views.h).
    std::optional<FalseColorView> false_color_view;
    std::optional<int> false_color_light;
};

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
    // True when a left press with these GLFW modifier bits probes instead of orbiting.
    bool probesOnClick(int mods) const;
    // Probes window point (x, y) if it lies on a pane (ProbeInstrument::probeAt).
    // The object under the probe's point, once a point is probed (the explorer selects it).
    std::optional<std::size_t> probedObject() const;
    bool probeAt(double x, double y, const Scene& a, Renderer& main, const ResolvedObjs& obj);
    // The object under window point (x, y) for a click that selects (SelectionOutline::pick).
    ClickPick pickAt(double x, double y, const Scene& a, Renderer& main, const ResolvedObjs& obj);
    // The explorer's selection, every frame before the panes are drawn: the object B's material goes
    // to in A | B (or every object, `same_material_for_all`) and the object outlined. `settled`: no
    // gesture or held widget is changing the scene (the outline's id image is rendered only then).
    void setSelection(std::size_t object, bool same_material_for_all, bool settled);
    // The selection's outline: whether its id images are out of date, and rendering them (when idle;
    // SelectionOutline::refresh). refreshOutline returns whether a frame is needed to show it.
    bool outlinePending(const Scene& a, const ResolvedObjs& obj) const;
    bool refreshOutline(const Scene& a, Renderer& main, const ResolvedObjs& obj);
    // The first instrument that answers `command` runs it. Returns false when none does.
    bool runCommand(Command command);

    // ---- what the explorer draws ---------------------------------------------------------------
    // Whether the panes' renderers draw the wireframe (off under a false-colour view, whose picture
    // covers the drawn scene: the mesh overlays draw it over the picture instead).
    bool rendererWireframe() const;
    // True when pane `pane` shows a false-colour picture this frame (FalseColorInstrument::covers).
    bool falseColorCovers(std::size_t pane) const;
    // The top of the |A - B| heat map's scale for `map` (CompareInstrument::scaleFor).
    double differenceScaleFor(const DifferenceMap& map) const;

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
    // After the first frame: the start-up probe (InstrumentOptions::probe_fraction).
    void afterFirstFrame(const Scene& a, Renderer& main, const ResolvedObjs& obj);
    // One line on the probed point for scripted runs and the window tests (empty when nothing is probed).
    std::string probeSummary(const Scene& a) const;

    // ---- live shaders (LiveShaders) --------------------------------------------------------------
    bool watchingShaders() const;
    void shaderFolderInUse(const std::filesystem::path& folder);
    void shaderFolderRefused(const std::string& message);
    bool pollShaders(Renderer& main);
    static const std::chrono::milliseconds kShaderPollInterval;

    const WidgetRects& widgetRects() const { return rects_; }

private:
    PaneSplit split_;
    WidgetRects rects_;
    std::vector<std::unique_ptr<Instrument>> instruments_;  // window order
    std::vector<Instrument*> menu_;                         // menu order
    // The instruments the explorer asks directly (owned by instruments_).
    ProbeInstrument* probe_ = nullptr;
    CompareInstrument* compare_ = nullptr;
    FalseColorInstrument* false_color_ = nullptr;
    MeshOverlays* overlays_ = nullptr;
    LiveShaders* shaders_ = nullptr;
    WindowInstrument* plots_ = nullptr;
    WindowInstrument* exporter_ = nullptr;
    SelectionOutline* outline_ = nullptr;
};

}  // namespace shadelab::app
