// false_color_instrument.h — the false-colour views (keys 8 9 0 -, and uv and texture from the menu and
// the window): n·l, 1/A(d), the spot factor, the normals as colours, the mesh uv and the diffuse
// texel alone in every scene pane instead of the shaded picture, with a legend per pane
// and a small window to switch views and lights (shadelab/false_color.h computes the values from the
// CPU reference at the positions and normals the GPU rendered). Also the term views' menu items
// (one term alone or the sum, keys 4-7), which are scene settings rather than display modes.
//
// A false-colour view is a display mode: never part of the Scene or a preset.
#pragma once

#include "imgui_texture.h"
#include "instrument.h"
#include "pane_split.h"

#include "shadelab/false_color.h"

#include <array>
#include <filesystem>
#include <utility>
#include <vector>
#include <optional>
#include <string>

namespace shadelab::app {

class FalseColorInstrument final : public Instrument {
public:
    FalseColorInstrument(PaneSplit& split, WidgetRects& rects)
        : Instrument("false-colour", 3), split_(split), rects_(rects) {}

    void drawMenuItems(Scene& scene) override;
    bool runCommand(Command command) override;
    void drawWindow(InstrumentFrame& frame) override;
    void drawPane(const PaneView& pane, PaneLayer layer) override;

    // The view every scene pane shows (nullopt: the shaded picture), and its light (0-based; unset:
    // the first light that suits the view, see preferredLight in term_views.h).
    void setView(std::optional<FalseColorView> view, std::optional<int> light = std::nullopt);
    std::optional<FalseColorView> view() const { return view_; }
    int light() const { return light_; }
    // True when pane `pane` shows a false-colour picture this frame (a view is on, and its texture has
    // the pane's size, without an error): the picture covers the whole pane, so the explorer need not
    // draw the shaded scene under it. False otherwise, also when the view failed: the shaded scene
    // stays visible behind the error message.
    bool coversPane(std::size_t pane) const override;
    // InstrumentOptions::false_color_view and its light, shown from the start.
    void start(const InstrumentOptions& options) override {
        if (options.false_color_view) setView(options.false_color_view, options.false_color_light);
    }
    // A chosen view replaces the shaded picture (once computed, see coversPane).
    void shapePanes(PaneRequests& requests) const override { requests.picture_replaced = view_.has_value(); }

private:
    // One scene pane's view. The debug images are rendered again only when the pane's surface changes
    // (sameSurfaceGeometry, its size, the OBJ); a light or material edit only runs the CPU part
    // (computeFalseColor) again.
    struct Pane {
        std::optional<Scene> images_of;  // the pane's scene when `images` were rendered
        ResolvedObjs images_obj;
        int width = 0, height = 0;
        DebugImages images;
        std::optional<Scene> field_of;   // the pane's scene when `field` was computed
        FalseColorView field_view = FalseColorView::Normal;
        int field_light = -1;
        FalseColorField field;
        FalseColorLegend legend;
        // The uv and texture views: each object's loaded maps, for the maps (and folder) they were loaded from.
        std::vector<std::pair<std::optional<TextureMap>, std::optional<TextureMap>>> maps_of;
        std::filesystem::path maps_dir;
        std::vector<MaterialMaps> maps;
        ImGuiTexture texture;
        std::string error;               // renderDebug or computeFalseColor refused (shown in the pane)
        int gpu_renders = 0;             // renderDebug calls, and CPU-only recomputations, for the window
        int cpu_updates = 0;
        double last_cpu_ms = 0.0;        // the last computeFalseColor + colour map
    };

    void update(const Scene& a, Renderer& main, const ResolvedObjs& obj);
    // Loads each object's maps for the uv and texture views when they differ from the ones loaded.
    // Throws TextureError (the file and the reason).
    static void loadMaps(Pane& p, const Scene& s, const ResolvedObjs& obj);
    void window(const Scene& a, float ui_scale);
    void drawPicture(const PaneView& pane);
    // The legend box (title, bar, numbers, swatches, lines) with its bottom-left corner at
    // `bottom_left`; records the bar's rectangle as `bar_rect_name`. Returns the box's height.
    float drawLegend(ImDrawList* list, const FalseColorLegend& legend, ImVec2 bottom_left, float width, float ui_scale,
                     const std::string& bar_rect_name);

    PaneSplit& split_;
    WidgetRects& rects_;
    std::optional<FalseColorView> view_;
    int light_ = 0;
    bool choose_light_ = false;  // the view just changed: move to a light that suits it
    std::array<Pane, 3> panes_;
};

}  // namespace shadelab::app
