// plot_canvas.h — a small 2D plotting area drawn with ImGui's ImDrawList (curves, grid, labels),
// shared by the instruments' plots. Dear ImGui 1.86 has no multi-curve plot widget, and the plots
// need overlaid curves in data coordinates.
//
// Contract: construct between ImGui::Begin and ImGui::End. The canvas reserves `size` pixels at the
// cursor (an invisible button, so the window scrolls and lays out around it), draws a frame, and maps
// data coordinates [x_min, x_max] × [y_min, y_max] onto it with y up. Nothing here edits a Scene.
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

namespace shadelab::instruments {

class PlotCanvas {
public:
    // x_max > x_min and y_max > y_min (a degenerate range is widened by 1 so nothing divides by 0).
    PlotCanvas(const char* id, ImVec2 size, double x_min, double x_max, double y_min, double y_max);

    ImVec2 toScreen(double x, double y) const;
    ImDrawList* drawList() const { return draw_list_; }
    ImVec2 min() const { return min_; }
    ImVec2 max() const { return max_; }
    bool hovered() const { return hovered_; }
    // The data coordinates under the mouse (valid when hovered()).
    double mouseX() const;
    double mouseY() const;

    // Grid lines every `step` data units along x (vertical lines) or y (horizontal lines), each labelled
    // with printf `format` (one double argument).
    void gridX(double step, const char* format) const;
    void gridY(double step, const char* format) const;
    // A curve through (xs[i], ys[i]); points outside the y range are clipped by the canvas rectangle.
    void curve(const std::vector<double>& xs, const std::vector<double>& ys, ImU32 color, float thickness = 2.0f) const;
    void line(double x0, double y0, double x1, double y1, ImU32 color, float thickness = 1.0f) const;
    void text(double x, double y, ImU32 color, const std::string& label) const;
    // Legend rows drawn top-right inside the frame, one coloured swatch + label each.
    void legend(const std::vector<std::pair<ImU32, std::string>>& entries) const;

private:
    ImDrawList* draw_list_ = nullptr;
    ImVec2 min_{0, 0}, max_{0, 0};
    double x_min_, x_max_, y_min_, y_max_;
    bool hovered_ = false;
};

// Colours shared by the instruments (ImU32, as ImDrawList takes them).
inline ImU32 phongColour() { return IM_COL32(255, 160, 60, 255); }
inline ImU32 blinnColour() { return IM_COL32(90, 170, 255, 255); }
inline ImU32 matchedColour() { return IM_COL32(120, 230, 140, 255); }
inline ImU32 gridColour() { return IM_COL32(255, 255, 255, 40); }
inline ImU32 axisTextColour() { return IM_COL32(200, 200, 200, 255); }

}  // namespace shadelab::instruments
