#include "plot_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shadelab::instruments {

PlotCanvas::PlotCanvas(const char* id, ImVec2 size, double x_min, double x_max, double y_min, double y_max)
    : x_min_(x_min), x_max_(x_max > x_min ? x_max : x_min + 1.0), y_min_(y_min),
      y_max_(y_max > y_min ? y_max : y_min + 1.0) {
    min_ = ImGui::GetCursorScreenPos();
    size.x = std::max(size.x, 32.0f);
    size.y = std::max(size.y, 32.0f);
    ImGui::InvisibleButton(id, size);
    hovered_ = ImGui::IsItemHovered();
    max_ = ImVec2(min_.x + size.x, min_.y + size.y);
    draw_list_ = ImGui::GetWindowDrawList();
    draw_list_->AddRectFilled(min_, max_, IM_COL32(20, 22, 28, 255));
    draw_list_->AddRect(min_, max_, IM_COL32(255, 255, 255, 90));
}

ImVec2 PlotCanvas::toScreen(double x, double y) const {
    const double u = (x - x_min_) / (x_max_ - x_min_);
    const double v = (y - y_min_) / (y_max_ - y_min_);
    return ImVec2(min_.x + static_cast<float>(u) * (max_.x - min_.x), max_.y - static_cast<float>(v) * (max_.y - min_.y));
}

double PlotCanvas::mouseX() const {
    const ImVec2 m = ImGui::GetIO().MousePos;
    return x_min_ + (m.x - min_.x) / (max_.x - min_.x) * (x_max_ - x_min_);
}

double PlotCanvas::mouseY() const {
    const ImVec2 m = ImGui::GetIO().MousePos;
    return y_min_ + (max_.y - m.y) / (max_.y - min_.y) * (y_max_ - y_min_);
}

void PlotCanvas::gridX(double step, const char* format) const {
    if (!(step > 0.0)) return;
    char label[32];
    // Start at the first multiple of step inside the range so the labels are round numbers.
    for (double x = std::ceil(x_min_ / step) * step; x <= x_max_ + 1e-9 * step; x += step) {
        const ImVec2 top = toScreen(x, y_max_), bottom = toScreen(x, y_min_);
        draw_list_->AddLine(top, bottom, gridColour());
        std::snprintf(label, sizeof label, format, x);
        draw_list_->AddText(ImVec2(bottom.x + 2.0f, bottom.y - ImGui::GetFontSize() - 1.0f), axisTextColour(), label);
    }
}

void PlotCanvas::gridY(double step, const char* format) const {
    if (!(step > 0.0)) return;
    char label[32];
    for (double y = std::ceil(y_min_ / step) * step; y <= y_max_ + 1e-9 * step; y += step) {
        const ImVec2 left = toScreen(x_min_, y), right = toScreen(x_max_, y);
        draw_list_->AddLine(left, right, gridColour());
        // The bottom line's label would sit on the x axis's first label, in the same corner.
        if (std::abs(y - y_min_) <= 1e-9 * step) continue;
        std::snprintf(label, sizeof label, format, y);
        draw_list_->AddText(ImVec2(left.x + 2.0f, left.y - ImGui::GetFontSize()), axisTextColour(), label);
    }
}

void PlotCanvas::curve(const std::vector<double>& xs, const std::vector<double>& ys, ImU32 color, float thickness) const {
    const std::size_t n = std::min(xs.size(), ys.size());
    if (n < 2) return;
    std::vector<ImVec2> points;
    points.reserve(n);
    for (std::size_t i = 0; i < n; ++i) points.push_back(toScreen(xs[i], ys[i]));
    draw_list_->PushClipRect(min_, max_, true);
    draw_list_->AddPolyline(points.data(), static_cast<int>(points.size()), color, ImDrawFlags_None, thickness);
    draw_list_->PopClipRect();
}

void PlotCanvas::line(double x0, double y0, double x1, double y1, ImU32 color, float thickness) const {
    draw_list_->PushClipRect(min_, max_, true);
    draw_list_->AddLine(toScreen(x0, y0), toScreen(x1, y1), color, thickness);
    draw_list_->PopClipRect();
}

void PlotCanvas::text(double x, double y, ImU32 color, const std::string& label) const {
    draw_list_->AddText(toScreen(x, y), color, label.c_str());
}

void PlotCanvas::legend(const std::vector<std::pair<ImU32, std::string>>& entries) const {
    const float row = ImGui::GetTextLineHeightWithSpacing();
    float width = 0.0f;
    for (const auto& [colour, label] : entries) width = std::max(width, ImGui::CalcTextSize(label.c_str()).x);
    const float swatch = ImGui::GetFontSize();
    ImVec2 at(max_.x - width - swatch - 14.0f, min_.y + 6.0f);
    for (const auto& [colour, label] : entries) {
        draw_list_->AddRectFilled(ImVec2(at.x, at.y + swatch * 0.4f), ImVec2(at.x + swatch, at.y + swatch * 0.6f), colour);
        draw_list_->AddText(ImVec2(at.x + swatch + 4.0f, at.y), axisTextColour(), label.c_str());
        at.y += row;
    }
}

}  // namespace shadelab::instruments
