// probe_instrument.h — the vector probe in the explorer: a click on a pane (with the probe tool on,
// V, or with Ctrl held) renders that pane's debug images once and reads the point under the cursor;
// the probe window (probe_window.h) shows the numbers of the lighting there, and the pane shows the
// vectors n, l, v, r and h with their legend (probe_overlay.h). Both read one ProbeReport
// (shadelab/probe.h), the CPU reference at the point the GPU lit.
#pragma once

#include "instrument.h"
#include "pane_split.h"
#include "probe_window.h"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

class ProbeInstrument final : public Instrument {
public:
    // `startup_fraction`: probe this point of pane A (x right, y down, 0..1) after the first frame.
    ProbeInstrument(PaneSplit& split, WidgetRects& rects, std::optional<std::array<double, 2>> startup_fraction);

    void drawMenuItems(Scene& scene) override;
    bool runCommand(Command command) override;
    void drawWindow(InstrumentFrame& frame) override;
    void drawPane(const PaneView& pane, PaneLayer layer) override;

    // "probe" in InstrumentOptions::open: the probe tool and its window on.
    void start(const InstrumentOptions& options) override;
    void appendOpenNames(std::vector<std::string>& names) const override;
    // A left press probes instead of orbiting with the probe tool on, or with Ctrl held.
    bool claimsPress(int mods) const override;
    // Probes window point (x, y) if it lies on a scene pane; `object` is the object the point lies on
    // (read from the object-id buffer). A miss (no scene pane there, or the background) is an error.
    ClickPick press(double x, double y, const InstrumentContext& context) override;
    // After the first frame: the start-up probe, if one was asked for.
    void afterFirstFrame(const InstrumentContext& context) override;
    // One line on the probed point for scripted runs and the window tests: the pixel, the reference
    // colour, the GPU colour and the largest difference, then for a textured point its uv and diffuse
    // texel. Empty when nothing is probed.
    std::string report(const Scene& a) const override;

private:
    // A probed pixel belongs to a pane that changed size with the layout: the point would no longer
    // be under it, so it is dropped (and a new layout starts on pane A).
    void followLayout();
    // Probes window point (x, y) if it lies on a scene pane. Returns false when it does not (or shows
    // the background there, which the probe window then says).
    bool probeAt(double x, double y, const InstrumentContext& context);

    PaneSplit& split_;
    WidgetRects& rects_;
    bool tool_ = false;
    bool window_open_ = false;
    int pane_ = 0;
    instruments::ProbeTool probe_;
    std::optional<std::array<double, 2>> startup_;
    ViewLayout seen_layout_ = ViewLayout::Single;
    std::size_t seen_panes_ = 0;
};

}  // namespace shadelab::app
