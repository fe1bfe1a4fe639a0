// compare_instrument.h — the Compare instrument: the split of the viewport (A | B, flat | Gouraud |
// Phong, chosen with C and T or in the Compare window), B's overrides, the tessellation slider of the
// triptych, the panes' captions, and the |A − B| heat map (D), shown as a third pane beside A | B or
// in a window of its own, with its colour bar and its statistics (difference_map.h).
#pragma once

#include "difference_map.h"
#include "imgui_texture.h"
#include "instrument.h"
#include "mesh_overlays.h"
#include "pane_split.h"

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

class CompareInstrument final : public Instrument {
public:
    // `overlays` draws its switches in the Compare window; `rects` receives the widget rectangles.
    CompareInstrument(PaneSplit& split, MeshOverlays& overlays, WidgetRects& rects);

    void drawMenuItems(Scene& scene) override;
    bool runCommand(Command command) override;
    void drawWindow(InstrumentFrame& frame) override;
    void drawPane(const PaneView& pane, PaneLayer layer) override;

    // "compare", "shading" and "difference" in InstrumentOptions::open (of the layouts, the last named).
    void start(const InstrumentOptions& options) override;
    void appendOpenNames(std::vector<std::string>& names) const override;
    // The heat map, while on, takes a pane of its own in A | B.
    void shapePanes(PaneRequests& requests) const override { requests.heat_map_pane = heat_map_open_; }
    // The |A - B| pane: the heat map of A and B rendered at this size, on the scale the pane shows.
    std::optional<Image> screenshotPane(std::size_t pane, int width, int height, const InstrumentContext& context) override;

private:
    // Changes the split (and opens the Compare window for a split layout).
    void setLayout(ViewLayout layout);
    bool heatMapInPane() const;
    // The top of the heat map's scale for `map`: its largest difference, or the fixed value the
    // Compare window sets (so a screenshot of the pane uses the scale the window shows).
    double scaleFor(const DifferenceMap& map) const { return auto_scale_ ? map.max : fixed_scale_; }
    void compareWindow(Scene& scene, float ui_scale);
    void updateHeatMap(const Scene& a, Renderer& main, const ResolvedObjs& obj);
    void heatMapWindow(const Scene& a, float ui_scale);
    void drawHeatMapPane(const PaneView& pane);
    void drawCaption(const PaneView& pane);
    float drawHeatLegend(ImDrawList* list, ImVec2 at, float width);  // returns the height used
    std::string heatMapStats() const;
    void scaleControls();

    PaneSplit& split_;
    MeshOverlays& overlays_;
    WidgetRects& rects_;
    bool window_open_ = false;
    bool heat_map_open_ = false;
    bool auto_scale_ = true;
    double fixed_scale_ = 0.1;
    // The heat map as last rendered: A and B as the panes show them, at width x height pixels.
    struct Rendered {
        std::optional<Scene> a, b;
        int width = 0, height = 0;
        std::chrono::steady_clock::time_point when{};
    } rendered_;
    DifferenceMap map_;
    double shown_scale_ = 0.0;
    ImGuiTexture texture_;
    std::string error_;
};

}  // namespace shadelab::app
