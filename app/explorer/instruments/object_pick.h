// object_pick.h — selecting an object by clicking it, and the outline of the selection, from the
// renderer's object-id image (no ImGui, no GL).
//
// The id image is DebugImages::polygon (renderer.h): its y channel holds the object's index in
// scene.objects plus one, 0 where the background shows; top row first, one texel per framebuffer pixel
// of the pane it was rendered for.
#pragma once

#include "shadelab/image.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace shadelab::app {

// How far (window units, per axis) the cursor may move between the press and the release of the left
// button for the two to be a click (which selects) rather than an orbit drag.
inline constexpr double kClickSlop = 4.0;

// Whether a press at (press_x, press_y) and a release at (release_x, release_y) make a click.
bool isClick(double press_x, double press_y, double release_x, double release_y);

// A left press on the viewport that may turn out to be a click: the explorer tells it the press
// (window units) and, when the button goes up, the release; a release within kClickSlop of the press
// leaves the press's point as the click to select at, taken once.
class ClickTracker {
public:
    using Point = std::array<double, 2>;
    void pressed(double x, double y) { press_ = Point{x, y}; }
    void released(double x, double y);
    std::optional<Point> takeClick();

private:
    std::optional<Point> press_;
    std::optional<Point> click_;
};

// The index of the object that covers pixel (x, y) of `ids`; nullopt for the background and for a pixel
// outside the image.
std::optional<std::size_t> objectAtPixel(const Image& ids, int x, int y);

// A row of outline pixels: `length` pixels from (x, y) to the right (top-left origin, the id image's
// pixels).
struct PixelRun {
    int x = 0, y = 0, length = 0;
    bool operator==(const PixelRun&) const = default;
};

// The outline of `object` in `ids`: its pixels that lie within `width` pixels (a square neighbourhood)
// of a pixel it does not cover, the image's border counting as not covered, as runs of whole rows, top
// row first and left to right. Where another object hides part of it, the outline follows what shows.
// Empty when the object covers no pixel. width >= 1 (a smaller width is taken as 1).
std::vector<PixelRun> outlineRuns(const Image& ids, std::size_t object, int width = 2);

}  // namespace shadelab::app
