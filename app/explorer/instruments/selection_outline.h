// selection_outline.h — click to select, and the selected object outlined in the viewport.
//
// A click (object_pick.h: press and release within kClickSlop) on a pane that shows a scene renders
// that pane's object-id image once (Renderer::renderDebug, DebugImages::polygon) and reads the object
// under the cursor; the explorer makes it the selection. A click on the background keeps the
// selection: the panel always edits one object.
//
// A scene of one object is not outlined: the lone object is the selection by itself, and its picture
// (the shading comparison, the term views) stays free of lines.
//
// The outline is an explorer overlay like the probe's arrows: drawn with Dear ImGui's draw list over
// each scene pane, from that pane's id image, so it follows what shows (an object in front hides part
// of it). It never reaches the viewport screenshot (S) or shadelab-render, which render the scene
// alone, and it is hidden in presentation mode (Tab), where the viewport matches the saved PNG. The
// id images are rendered by refresh(), which the explorer calls when it is idle (no frame pending,
// so input is handled first) and only once the scene holds still (setSelection's `settled`): while a
// drag orbits the camera or a slider is held, the stale outline is hidden rather than rendered again
// every frame. A change of selection alone costs no render.
#pragma once

#include "instrument.h"
#include "object_pick.h"

#include "shadelab/image.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

class SelectionOutline final : public Instrument {
public:
    SelectionOutline(PaneSplit& split, WidgetRects& rects) : Instrument("outline", 2), split_(split), rects_(rects) {}

    void drawMenuItems(Scene& scene) override;
    void drawWindow(InstrumentFrame& frame) override;
    void drawPane(const PaneView& pane, PaneLayer layer) override;

    // The object under window point (x, y) of scene A's panes (A, B, the shadings of A); `error`
    // when a mesh does not build.
    std::optional<ClickPick> click(double x, double y, const InstrumentContext& context) override;
    // Whether idleWork() has an id image to render for scene A's panes now.
    bool idlePending(const InstrumentContext& context) const override;
    // Renders the id images that are out of date (each pane's scene at its pixel size). Returns whether
    // one was rendered (the explorer then draws a frame to show the outline). A render that fails is
    // not tried again until the scene changes.
    bool idleWork(const InstrumentContext& context) override;
    // The object to outline, every frame.
    void setSelection(const Selection& selection) override {
        selected_ = selection.object;
        settled_ = selection.settled;
    }

private:
    // One pane's id image and the outline of the selection in it.
    struct PaneIds {
        Scene scene;
        ResolvedObjs obj;
        int width = 0, height = 0;            // the pane's pixels it was rendered for
        Image ids;                            // DebugImages::polygon at that size
        std::optional<std::size_t> outlined;  // the object `runs` outline
        std::vector<PixelRun> runs;
        bool failed = false;                  // the render threw (ids empty)
    };
    bool current(const PaneIds& pane, const Scene& scene, const ResolvedObjs& obj, int width, int height) const;
    // Renders pane `pane`'s id image into panes_[pane]; false when the render failed (error_ says why).
    bool renderIds(std::size_t pane, const Scene& scene, Renderer& main, const ResolvedObjs& obj);
    void updateRuns(PaneIds& pane) const;

    PaneSplit& split_;
    WidgetRects& rects_;
    bool enabled_ = true;
    bool hidden_ = false;  // presentation mode
    std::size_t selected_ = 0;
    bool settled_ = true;
    std::vector<std::optional<PaneIds>> panes_;  // per pane index; empty: not rendered or stale
    std::string error_;
};

}  // namespace shadelab::app
