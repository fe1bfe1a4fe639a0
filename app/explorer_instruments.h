// explorer_instruments.h — the teaching instruments inside the explorer: the vector probe,
// the A/B comparison and its |A − B| heat map, flat/Gouraud/Phong side by side with a tessellation
// slider and a wireframe overlay, normal glyphs, the live shader folder, the false-colour term views
// (n·l, 1/A(d), the spot factor and normals as colours; shadelab/false_color.h), and the instruments'
// own windows (plots, export, lecture mode, challenge mode; app/instruments/).
//
// One ExplorerInstruments lives in the ExplorerApp and holds all of their state (no globals). Each
// frame the explorer asks it how to divide the viewport (panes()), which scene each pane shows
// (paneScenes()) and which renderer draws it (paneRenderer()), then lets it draw its windows and its
// overlays. It makes no GL calls of its own beyond the heat map's and the false-colour views'
// textures (imgui_texture.h); every picture comes from the core's Renderer and every number from the
// core's reference (probe.h, false_color.h).
#pragma once

#include "compare_scenes.h"
#include "difference_map.h"
#include "imgui_texture.h"
#include "overlay_geometry.h"
#include "shader_watch.h"
#include "shortcuts.h"
#include "widget_rects.h"

#include "instruments/challenge_window.h"
#include "instruments/export_window.h"
#include "instruments/lecture_window.h"
#include "instruments/plots_window.h"
#include "instruments/probe_window.h"

#include "shadelab/false_color.h"
#include "shadelab/renderer.h"
#include "shadelab/scene.h"

#include <imgui.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

enum class ViewLayout {
    Single,           // scene A fills the viewport
    CompareAB,        // A left, B right (B = A with overrides)
    ShadingTriptych,  // flat | Gouraud | Phong of A
};

// Start-up choices (command line; the window tests use them to open an instrument directly).
struct InstrumentOptions {
    // Any of: probe, compare, shading, difference, plots, export, shaders, lecture, challenge,
    // wireframe, normals. Unknown names are refused by the command line, not here.
    std::vector<std::string> open;
    // Probe the point at this fraction of pane A (x right, y down, 0..1) after the first frame.
    std::optional<std::array<double, 2>> probe_fraction;
    std::filesystem::path shader_dir;  // the folder "watch shaders" reads (default: shaderSourceDir())
    bool watch_shaders = false;
    int plots_tab = -1;                // 0 lobe, 1 polar, 2 alpha <-> beta, 3 attenuation
    int lecture_step = 1;              // with "lecture": the step to open first (1-based; past the end: the last) table
    // A false-colour view to show from the start (explorer --view), and its light (0-based; unset:
    // the first light that suits the view, see preferredLight in term_views.h).
    std::optional<FalseColorView> false_color_view;
    std::optional<int> false_color_light;
};

// The instrument names InstrumentOptions::open accepts.
const std::vector<std::string>& instrumentNames();

// What the explorer has to do for the instruments after the frame.
struct InstrumentRequests {
    std::optional<std::filesystem::path> open_preset;  // lecture mode moved to another step
    bool lecture_step = false;                         // open_preset is a lecture step (no "discard?" question)
    bool scene_replaced = false;                       // challenge mode started: a new, unsaved scene
    // Switch the renderers to this shader folder (empty path: back to the embedded shaders).
    std::optional<std::filesystem::path> use_shader_folder;
};

class ExplorerInstruments {
public:
    explicit ExplorerInstruments(const InstrumentOptions& options);

    // ---- layout --------------------------------------------------------------------------------
    // The panes of this frame for the viewport rectangle (window units), and the framebuffer's size
    // and scale (pixels per window unit), used to map clicks to pixels.
    void layout(const PaneRect& viewport, int framebuffer_width, int framebuffer_height, float scale_x, float scale_y);
    const std::vector<PaneRect>& panes() const { return panes_; }
    const PanePixels& panePixels(int pane) const { return pane_pixels_.at(static_cast<std::size_t>(pane)); }
    ViewLayout viewLayout() const { return layout_; }
    // The scene each pane shows (A, B, or the three shadings of A).
    std::vector<Scene> paneScenes(const Scene& a) const;
    // Pane 0 draws with the explorer's renderer; the others have their own, so that each keeps its
    // program and uniforms instead of re-uploading them for every pane of every frame. With the heat
    // map on, A | B has a third pane that shows |A - B| and no scene (paneScenes has two entries).
    Renderer& paneRenderer(int pane, Renderer& main);

    // ---- input ---------------------------------------------------------------------------------
    // True when a left press with these GLFW modifier bits probes instead of orbiting: with the probe
    // tool on, or with Ctrl held.
    bool probesOnClick(int mods) const;
    // Probes window point (x, y) if it lies on a pane. Returns false when it does not (or shows the
    // background there, which the probe window then says).
    bool probeAt(double x, double y, const Scene& a, Renderer& main, const std::filesystem::path& obj);
    // The object the probe's point lies on (read from the object-id buffer), once a point is probed.
    std::optional<std::size_t> probedObject() const {
        return probe_.hasPoint() ? std::optional<std::size_t>(probe_.point()->object) : std::nullopt;
    }
    // Instrument commands (probe tool, compare, triptych, difference, wireframe, plots, false-colour
    // views). Returns false for commands that are not the instruments'.
    bool runCommand(Command command);

    // ---- false-colour views ----------------------------------------------------------------------
    // The view every scene pane shows instead of the shaded picture (nullopt: the shaded picture),
    // and its light (0-based). A display mode: never part of the Scene or a preset.
    std::optional<FalseColorView> falseColorView() const { return false_color_.view; }
    // Whether the panes' renderers draw the wireframe (RenderOptions::wireframe, depth-tested). Off
    // under a false-colour view, whose picture covers the drawn scene: drawOverlays then draws the
    // wireframe over it instead (without a depth buffer).
    bool rendererWireframe() const { return overlays_.wireframe && !false_color_.view; }
    // True when pane `pane` shows a false-colour picture this frame (a view is on, and its texture has
    // the pane's size, without an error): the picture covers the whole pane, so the explorer need not
    // draw the shaded scene under it. False otherwise, also when the view failed: the shaded scene
    // stays visible behind the error message.
    bool falseColorCovers(std::size_t pane) const {
        if (!false_color_.view || pane >= false_color_.panes.size() || pane >= pane_pixels_.size()) return false;
        const FalseColorPane& p = false_color_.panes[pane];
        return p.error.empty() && p.texture.valid() && p.texture.width() == p.width && p.texture.height() == p.height &&
               p.width == pane_pixels_[pane].width && p.height == pane_pixels_[pane].height;
    }
    // The top of the |A - B| heat map's scale for `map`: its largest difference, or the fixed value the
    // Compare window sets (so a screenshot of the pane uses the scale the window shows).
    double differenceScaleFor(const DifferenceMap& map) const {
        return difference_.auto_scale ? map.max : difference_.fixed_scale;
    }
    int falseColorLight() const { return false_color_.light; }

    // ---- each frame ----------------------------------------------------------------------------
    void drawMenu(Scene& scene);
    // The instruments' windows. `selected_light` is the panel's selection (the plots' attenuation
    // table applies to it). May edit `scene` (plots, term views, tessellation, challenge start).
    InstrumentRequests drawWindows(Scene& scene, Renderer& main, const std::filesystem::path& obj, int selected_light,
                                   float ui_scale);
    // Pane labels, wireframes, normal glyphs and the probe's vectors and legend, under every window.
    void drawOverlays(const Scene& scene, const std::filesystem::path& obj, float ui_scale);
    // After the first frame: the start-up probe (InstrumentOptions::probe_fraction).
    void afterFirstFrame(const Scene& a, Renderer& main, const std::filesystem::path& obj);
    // One line on the probed point for scripted runs and the window tests: the pixel, the reference
    // colour, the GPU colour and the largest difference. Empty when nothing is probed.
    std::string probeSummary(const Scene& a) const;

    // ---- live shaders --------------------------------------------------------------------------
    bool watchingShaders() const { return shaders_.watch.has_value(); }
    // Called by the explorer once it switched its renderer (folder empty: embedded), or failed to.
    void shaderFolderInUse(const std::filesystem::path& folder);
    void shaderFolderRefused(const std::string& message);
    // Polls the watched folder (at most every kShaderPollInterval) and reloads every renderer when a
    // file changed. Returns true when it reloaded (the explorer then draws a frame).
    bool pollShaders(Renderer& main);
    static constexpr std::chrono::milliseconds kShaderPollInterval{300};

    const WidgetRects& widgetRects() const { return rects_; }

private:
    struct CompareState {
        SceneOverrides overrides;
        bool overrides_set = false;  // taken from contrastingOverrides() the first time the split opens
    };
    struct DifferenceState {
        bool open = false;
        bool auto_scale = true;
        double fixed_scale = 0.1;
        int width = 0, height = 0;  // render size
        std::optional<Scene> rendered_a, rendered_b;
        DifferenceMap map;
        double shown_scale = 0.0;
        ImGuiTexture texture;
        std::string error;
        std::chrono::steady_clock::time_point last_render{};
    };
    struct OverlayState {
        bool wireframe = false;
        bool normals_per_vertex = false;
        bool normals_per_face = false;
        // The CPU mesh the overlays are drawn from, rebuilt when the scene's mesh changes.
        std::optional<MeshDesc> built_for;
        std::filesystem::path built_obj;
        std::optional<MeshData> mesh;
        WireframeEdges edges;
        std::string error;
    };
    // One scene pane's false-colour view. The debug images are rendered again only when the pane's
    // surface changes (sameSurfaceGeometry, its size, the OBJ); a light or material edit only runs the
    // CPU part (computeFalseColor) again.
    struct FalseColorPane {
        std::optional<Scene> images_of;  // the pane's scene when `images` were rendered
        std::filesystem::path images_obj;
        int width = 0, height = 0;
        DebugImages images;
        std::optional<Scene> field_of;   // the pane's scene when `field` was computed
        FalseColorView field_view = FalseColorView::Normal;
        int field_light = -1;
        FalseColorField field;
        FalseColorLegend legend;
        ImGuiTexture texture;
        std::string error;               // renderDebug or computeFalseColor refused (shown in the pane)
        int gpu_renders = 0;             // renderDebug calls, and CPU-only recomputations, for the window
        int cpu_updates = 0;
        double last_cpu_ms = 0.0;        // the last computeFalseColor + colour map
    };
    struct FalseColorState {
        std::optional<FalseColorView> view;
        int light = 0;
        bool choose_light = false;  // the view just changed: move to a light that suits it
        std::array<FalseColorPane, 3> panes;
    };
    struct ShaderState {
        bool window_open = false;
        std::string folder_input;
        std::filesystem::path folder_in_use;  // empty: embedded
        std::optional<ShaderFolderWatch> watch;
        std::chrono::steady_clock::time_point last_poll{};
        bool last_reload_ok = true;
        std::string error;  // the last reload's (or the folder switch's) message
        int reloads = 0;
        std::vector<std::string> last_changed;
        std::string viewed_file;
        std::string viewed_text;
        // The active program exactly as compiled (Renderer::activeShaderSources), refreshed when the
        // variant changes: 0 vertex, 1 fragment stage.
        int compiled_stage = 1;
        std::string compiled_variant;
        std::string compiled_text;
    };

    void setLayout(ViewLayout layout);
    Scene sceneB(const Scene& a) const;
    void compareWindow(Scene& scene, float ui_scale);
    // |A - B|: rendered when A or B changed; shown as a third pane beside A | B, or in a window.
    bool differenceInPane() const;
    void updateDifference(const Scene& a, Renderer& main, const std::filesystem::path& obj);
    void differenceWindow(const Scene& a, float ui_scale);
    void drawDifferencePane(ImDrawList* list, const PaneRect& pane, float ui_scale);
    float drawHeatLegend(ImDrawList* list, ImVec2 at, float width);  // returns the height used
    std::string differenceStats() const;
    void differenceScaleControls();
    void shadersWindow(Renderer& main, InstrumentRequests& requests, float ui_scale);
    void ensureOverlayMesh(const Scene& scene, const std::filesystem::path& obj);
    void setFalseColorView(std::optional<FalseColorView> view);
    void updateFalseColor(const Scene& a, Renderer& main, const std::filesystem::path& obj);
    void falseColorWindow(const Scene& a, float ui_scale);
    void drawFalseColorPane(ImDrawList* list, std::size_t pane, float ui_scale);
    // The legend box (title, bar, numbers, swatches, lines) with its bottom-left corner at
    // `bottom_left`; records the bar's rectangle as `bar_rect_name`. Returns the box's height.
    float drawFalseColorLegend(ImDrawList* list, const FalseColorLegend& legend, ImVec2 bottom_left, float width,
                               float ui_scale, const std::string& bar_rect_name);
    void recordRect(const char* name, const PaneRect& rect) { rects_[name] = WidgetRect{rect.x, rect.y, rect.w, rect.h}; }
    void recordItem(const char* name);

    ViewLayout layout_ = ViewLayout::Single;
    PaneRect viewport_{};
    std::vector<PaneRect> panes_;
    std::vector<PanePixels> pane_pixels_;
    std::array<std::optional<Renderer>, 3> pane_renderers_;  // [0] unused: pane 0 is the explorer's

    CompareState compare_;
    bool compare_window_open_ = false;
    DifferenceState difference_;
    FalseColorState false_color_;
    OverlayState overlays_;
    ShaderState shaders_;

    bool probe_tool_ = false;
    bool probe_window_open_ = false;
    int probe_pane_ = 0;
    instruments::ProbeTool probe_;
    std::optional<std::array<double, 2>> startup_probe_;

    bool plots_open_ = false;
    instruments::PlotsState plots_;
    bool export_open_ = false;
    instruments::ExportState export_;
    bool lecture_open_ = false;
    instruments::LectureWindowState lecture_;
    bool challenge_open_ = false;
    instruments::ChallengeWindowState challenge_;

    WidgetRects rects_;
};

}  // namespace shadelab::app
