#include "probe_overlay.h"

#include "shadelab/lighting_models.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <string_view>

namespace shadelab::app {

namespace {

constexpr int kFaintAlpha = 110;

ImU32 withAlpha(ImU32 colour, int alpha) {
    return (colour & ~IM_COL32_A_MASK) | (static_cast<ImU32>(alpha) << IM_COL32_A_SHIFT);
}

void arrow(ImDrawList* list, const ScreenProjector& projector, const Vec3& from, const Vec3& direction, double length,
           ImU32 colour, float thickness, const std::string& label, float ui_scale) {
    if (!(glm::length(direction) > 0.0)) return;
    const auto a = projector.project(from);
    const auto b = projector.project(from + glm::normalize(direction) * length);
    if (!a || !b) return;
    const ImVec2 p(static_cast<float>(a->x), static_cast<float>(a->y));
    const ImVec2 q(static_cast<float>(b->x), static_cast<float>(b->y));
    list->AddLine(p, q, colour, thickness);
    // The head: two strokes back from the tip, in screen space, so it reads at any depth.
    const float dx = q.x - p.x, dy = q.y - p.y;
    const float screen_length = std::sqrt(dx * dx + dy * dy);
    if (screen_length > 4.0f) {
        const float ux = dx / screen_length, uy = dy / screen_length;
        const float head = std::min(11.0f * ui_scale, screen_length * 0.35f);
        list->AddLine(q, ImVec2(q.x - head * (ux - 0.45f * uy), q.y - head * (uy + 0.45f * ux)), colour, thickness);
        list->AddLine(q, ImVec2(q.x - head * (ux + 0.45f * uy), q.y - head * (uy - 0.45f * ux)), colour, thickness);
    }
    list->AddText(ImVec2(q.x + 3.0f * ui_scale, q.y - ImGui::GetFontSize() * 0.55f), colour, label.c_str());
}

}  // namespace

ImU32 probeVectorColour(ProbeVector vector) {
    switch (vector) {
    case ProbeVector::Normal: return IM_COL32(255, 255, 255, 255);
    case ProbeVector::ToLight: return IM_COL32(255, 200, 40, 255);
    case ProbeVector::ToEye: return IM_COL32(80, 190, 255, 255);
    case ProbeVector::Reflected: return IM_COL32(255, 70, 70, 255);
    case ProbeVector::Half: return IM_COL32(80, 230, 100, 255);
    }
    return IM_COL32(255, 0, 255, 255);
}

const char* probeVectorName(ProbeVector vector) {
    switch (vector) {
    case ProbeVector::Normal: return "n";
    case ProbeVector::ToLight: return "l";
    case ProbeVector::ToEye: return "v";
    case ProbeVector::Reflected: return "r";
    case ProbeVector::Half: return "h";
    }
    return "?";
}

const char* probeVectorMeaning(ProbeVector vector) {
    switch (vector) {
    case ProbeVector::Normal: return "surface normal";
    case ProbeVector::ToLight: return "to the light";
    case ProbeVector::ToEye: return "to the eye";
    case ProbeVector::Reflected: return "l mirrored about n (Phong: r·v)";
    case ProbeVector::Half: return "half vector (Blinn-Phong: n·h)";
    }
    return "?";
}

double probeArrowLength(const ProbeReport& report, const Camera& camera) {
    const double distance = glm::length(report.eye - report.position);
    const double view_height = 2.0 * distance * std::tan(camera.fov_deg * std::numbers::pi / 360.0);
    return std::isfinite(view_height) && view_height > 0.0 ? 0.2 * view_height : 0.5;
}

void drawProbeVectors(ImDrawList* list, const ProbeReport& report, const ScreenProjector& projector,
                      double arrow_length, float ui_scale) {
    const PaneRect& pane = projector.pane();
    list->PushClipRect(ImVec2(pane.x, pane.y), ImVec2(pane.x + pane.w, pane.y + pane.h), true);
    const bool phong = std::string_view(info(report.model).lobe_vector) == "r";  // r bold, else h
    const float bold = 2.6f * ui_scale, thin = 1.3f * ui_scale;
    for (const ProbeLight& light : report.lights) {
        if (!light.enabled || !(glm::length(light.l) > 0.0)) continue;
        const std::string number = std::to_string(light.index + 1);
        const int alpha = light.contributes ? 255 : kFaintAlpha;
        arrow(list, projector, report.position, light.l, arrow_length,
              withAlpha(probeVectorColour(ProbeVector::ToLight), alpha), bold, "l" + number, ui_scale);
        arrow(list, projector, report.position, light.r, arrow_length,
              withAlpha(probeVectorColour(ProbeVector::Reflected), phong ? alpha : kFaintAlpha), phong ? bold : thin,
              "r" + number, ui_scale);
        arrow(list, projector, report.position, light.h, arrow_length,
              withAlpha(probeVectorColour(ProbeVector::Half), phong ? kFaintAlpha : alpha), phong ? thin : bold,
              "h" + number, ui_scale);
    }
    arrow(list, projector, report.position, report.v, arrow_length * 0.8,
          probeVectorColour(ProbeVector::ToEye), bold, "v", ui_scale);
    arrow(list, projector, report.position, report.n, arrow_length, probeVectorColour(ProbeVector::Normal),
          3.0f * ui_scale, "n", ui_scale);
    if (const auto at = projector.project(report.position)) {
        const ImVec2 centre(static_cast<float>(at->x), static_cast<float>(at->y));
        list->AddCircleFilled(centre, 4.0f * ui_scale, IM_COL32(0, 0, 0, 255));
        list->AddCircle(centre, 4.0f * ui_scale, IM_COL32(255, 255, 255, 255), 0, 1.5f * ui_scale);
    }
    list->PopClipRect();
}

PaneRect drawProbeLegend(ImDrawList* list, const ProbeReport& report, const PaneRect& pane, float ui_scale) {
    const float line = ImGui::GetTextLineHeightWithSpacing();
    const float pad = 6.0f * ui_scale;
    const float swatch = 22.0f * ui_scale;
    const std::string model_note_text =
        std::string("bold: ") + info(report.model).lobe_vector + ", used by " + info(report.model).name;
    const char* model_note = model_note_text.c_str();
    const std::string lights_note = report.lights.empty() ? std::string("no lights")
                                                          : "l1 r1 h1 = light 1, l2 ... = light 2";
    float text_width = std::max(ImGui::CalcTextSize(model_note).x, ImGui::CalcTextSize(lights_note.c_str()).x);
    for (ProbeVector v : kProbeVectors) {
        text_width = std::max(text_width, swatch + pad + ImGui::CalcTextSize(probeVectorName(v)).x +
                                              ImGui::CalcTextSize("  ").x + ImGui::CalcTextSize(probeVectorMeaning(v)).x);
    }
    const float width = text_width + 2.0f * pad;
    const float height = line * (static_cast<float>(kProbeVectors.size()) + 2.0f) + 2.0f * pad;
    const PaneRect box{pane.x + pane.w - width - pad, pane.y + pad, width, height};
    list->AddRectFilled(ImVec2(box.x, box.y), ImVec2(box.x + box.w, box.y + box.h), IM_COL32(16, 16, 20, 225),
                        4.0f * ui_scale);
    float y = box.y + pad;
    for (ProbeVector v : kProbeVectors) {
        const ImU32 colour = probeVectorColour(v);
        const float mid = y + line * 0.45f;
        // A thick swatch line, so the colour reads (and the window test can find it).
        list->AddRectFilled(ImVec2(box.x + pad, mid - 2.5f * ui_scale), ImVec2(box.x + pad + swatch, mid + 2.5f * ui_scale),
                            colour);
        const std::string text = std::string(probeVectorName(v)) + "  " + probeVectorMeaning(v);
        list->AddText(ImVec2(box.x + 2.0f * pad + swatch, y), colour, text.c_str());
        y += line;
    }
    list->AddText(ImVec2(box.x + pad, y), IM_COL32(200, 200, 200, 255), model_note);
    y += line;
    list->AddText(ImVec2(box.x + pad, y), IM_COL32(200, 200, 200, 255), lights_note.c_str());
    return box;
}

}  // namespace shadelab::app
