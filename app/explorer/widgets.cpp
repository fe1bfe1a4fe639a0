// The panel's widget kit (widgets.h).
#include "widgets.h"

#include "shadelab/validity.h"
#include "slider_mappings.h"

#include "shadelab/lighting_models.h"
#include "shadelab/materials.h"
#include "shadelab/number_format.h"
#include "shadelab/reference.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

namespace shadelab::app {

namespace {
constexpr double kZero = 0.0;
}  // namespace

ImVec4 refusedColour() { return {1.0f, 0.72f, 0.25f, 1.0f}; }
ImVec4 modifiedColour() { return {1.0f, 0.85f, 0.3f, 1.0f}; }
ImVec4 errorTextColour() { return {1.0f, 0.4f, 0.35f, 1.0f}; }
ImVec4 okTextColour() { return {0.55f, 0.85f, 0.55f, 1.0f}; }

void recordItem(WidgetRects& rects, const char* name) {
    const ImVec2 min = ImGui::GetItemRectMin();
    const ImVec2 size = ImGui::GetItemRectSize();
    rects[name] = WidgetRect{min.x, min.y, size.x, size.y};
}

void recordWindow(WidgetRects& rects, const char* name) {
    const ImVec2 pos = ImGui::GetWindowPos();
    const ImVec2 size = ImGui::GetWindowSize();
    rects[name] = WidgetRect{pos.x, pos.y, size.x, size.y};
}

// ---- refused edits -------------------------------------------------------------------------------

// Applies an edit only when its check passed; otherwise remembers the message for the widget.
bool accept(PanelState& state, ImGuiID id, bool edited, const std::string& problem) {
    if (!edited) return false;
    if (!problem.empty()) {
        state.refused[id] = problem;
        return false;
    }
    state.refused.erase(id);
    return true;
}

void showRefusal(const PanelState& state, ImGuiID id) {
    const auto it = state.refused.find(id);
    if (it == state.refused.end()) return;
    ImGui::PushStyleColor(ImGuiCol_Text, refusedColour());
    ImGui::TextWrapped("Not applied: %s", it->second.c_str());
    ImGui::PopStyleColor();
}

void helpMarker(const char* text) {
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
        ImGui::TextUnformatted(text);
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
    }
}

bool colorStrength(const char* label, Vec3& color, double max_strength, PanelState& state, const char* tooltip) {
    ImGui::PushID(label);
    bool changed = false;
    const ColorStrength split = splitColor(color);
    float base[3] = {static_cast<float>(split.base.x), static_cast<float>(split.base.y),
                     static_cast<float>(split.base.z)};
    const ImGuiID base_id = ImGui::GetID("##base");
    const bool base_edited =
        ImGui::ColorEdit3("##base", base, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_Float);
    const Vec3 next_from_base = withBase(color, Vec3{base[0], base[1], base[2]});
    if (accept(state, base_id, base_edited, base_edited ? checkColor(next_from_base) : std::string())) {
        color = next_from_base;
        changed = true;
    }
    ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    double strength = splitColor(color).strength;
    const ImGuiID strength_id = ImGui::GetID("##strength");
    ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - ImGui::GetFrameHeight() - ImGui::GetStyle().ItemInnerSpacing.x);
    const bool strength_edited = ImGui::DragScalar("##strength", ImGuiDataType_Double, &strength, 0.005f, &kZero,
                                                   &max_strength, "strength %.3f");
    const std::string strength_problem =
        !std::isfinite(strength) || strength < 0.0 ? "strength must be a finite number >= 0" : std::string();
    if (accept(state, strength_id, strength_edited, strength_problem)) {
        color = withStrength(color, strength);
        changed = true;
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%s\nRGB = (%.4g, %.4g, %.4g)\nThe swatch picks the colour; the strength scales it.",
                          tooltip, color.x, color.y, color.z);
    }
    ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextUnformatted(label);
    showRefusal(state, base_id);
    showRefusal(state, strength_id);
    ImGui::PopID();
    return changed;
}

// ---- shininess -----------------------------------------------------------------------------------

bool shininessSlider(const char* id, double& shininess) {
    const double t_min = 0.0, t_max = 1.0;
    double t = std::clamp(shininessToSlider(shininess), t_min, t_max);
    // The slider moves t in [0,1]; its label shows the shininess itself. The text has no '%', so
    // ImGui prints it as is (and NoRoundToFormat keeps t unrounded).
    char text[64];
    std::snprintf(text, sizeof text, "shininess %.1f", shininess);
    const bool moved = ImGui::SliderScalar(id, ImGuiDataType_Double, &t, &t_min, &t_max, text,
                                           ImGuiSliderFlags_NoInput | ImGuiSliderFlags_NoRoundToFormat);
    if (moved) shininess = sliderToShininess(t);
    return moved;
}

// The lecture's plastic (5-10) and metal (100-200) ranges as bands under the slider, with decade ticks.
void shininessBands(ImVec2 frame_min, float frame_width) {
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float grab = ImGui::GetStyle().GrabMinSize;
    const auto x = [&](double s) { return sliderPixelX(shininessToSlider(s), frame_min.x, frame_width, grab); };
    const ImVec2 top = ImGui::GetCursorScreenPos();
    const float bar = std::max(4.0f, ImGui::GetFontSize() * 0.35f);
    const float line = ImGui::GetTextLineHeight();
    const ImU32 plastic = IM_COL32(90, 170, 255, 255);
    const ImU32 metal = IM_COL32(255, 170, 60, 255);
    const ImU32 tick = ImGui::GetColorU32(ImGuiCol_TextDisabled);

    draw->AddRectFilled(ImVec2(frame_min.x, top.y), ImVec2(frame_min.x + frame_width, top.y + bar),
                        ImGui::GetColorU32(ImGuiCol_FrameBg));
    draw->AddRectFilled(ImVec2(x(kPlasticShininessMin), top.y), ImVec2(x(kPlasticShininessMax), top.y + bar), plastic);
    draw->AddRectFilled(ImVec2(x(kMetalShininessMin), top.y), ImVec2(x(kMetalShininessMax), top.y + bar), metal);

    const std::array<std::pair<double, const char*>, 4> decades{{{1, "1"}, {10, "10"}, {100, "100"}, {1000, "1000"}}};
    for (const auto& [value, text] : decades) {
        const float tx = x(value);
        draw->AddLine(ImVec2(tx, top.y), ImVec2(tx, top.y + bar + 2.0f), tick);
        const float w = ImGui::CalcTextSize(text).x;
        const float left = std::clamp(tx - 0.5f * w, frame_min.x, frame_min.x + frame_width - w);
        draw->AddText(ImVec2(left, top.y + bar + 2.0f), tick, text);
    }
    // Each band's name centred under it; on a slider too narrow for both on one row, the metal label
    // moves down a row instead of overlapping.
    const auto place = [&](double lo, double hi, const char* text) {
        const float w = ImGui::CalcTextSize(text).x;
        const float centre = 0.5f * (x(lo) + x(hi));
        return std::clamp(centre - 0.5f * w, frame_min.x, frame_min.x + frame_width - w);
    };
    const char* plastic_text = "plastic 5-10";
    const char* metal_text = "metal 100-200";
    const float plastic_left = place(kPlasticShininessMin, kPlasticShininessMax, plastic_text);
    const float metal_left = place(kMetalShininessMin, kMetalShininessMax, metal_text);
    const bool two_rows = plastic_left + ImGui::CalcTextSize(plastic_text).x + ImGui::GetFontSize() * 0.5f > metal_left;
    const float label_y = top.y + bar + 2.0f + line;
    draw->AddText(ImVec2(plastic_left, label_y), plastic, plastic_text);
    draw->AddText(ImVec2(metal_left, two_rows ? label_y + line : label_y), metal, metal_text);
    ImGui::Dummy(ImVec2(frame_width, bar + 2.0f + (two_rows ? 3.0f : 2.0f) * line));
}

void animateFieldMenu(PanelState& state, const std::string& field, const std::string& from, const std::string& to,
                      const char* orbit_field) {
    // A named popup: a group of widgets (a Vec3 drag) leaves no item ID of its own to hang it on.
    if (!ImGui::BeginPopupContextItem(("animate." + field).c_str())) return;
    if (ImGui::MenuItem("Animate this field...")) state.animate_request = AnimateFieldRequest{field, from, to};
    recordRect(state, "animate.menu_item");
    if (orbit_field != nullptr && ImGui::MenuItem("Animate a full orbit...")) {
        state.animate_request = AnimateFieldRequest{orbit_field, "0", "360"};
    }
    ImGui::EndPopup();
}

// What follows a material number's slider: its "animate" menu over the selected object's `field`, its
// rect under `field`'s last part, and its label with a help marker.
void materialSliderTail(PanelState& state, const char* field, double value, const std::string& animate_to,
                        const char* label, const char* help) {
    animateFieldMenu(state, "objects[" + std::to_string(state.selected_object) + "].material." + field,
                     formatRoundTrip(value), animate_to);
    recordRect(state, field);
    ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextUnformatted(label);
    helpMarker(help);
}

void shininessEditor(Material& material, PanelState& state) {
    const float width = ImGui::CalcItemWidth();
    ImGui::SetNextItemWidth(width);
    shininessSlider("##shininess", material.shininess);
    const ImVec2 frame_min = ImGui::GetItemRectMin();
    materialSliderTail(state, "shininess", material.shininess, formatRoundTrip(std::min(1000.0, material.shininess * 8.0)),
                       "Shininess",
                       "Logarithmic from 1 to 1000. Phong uses it as alpha in (r.v)^alpha, Blinn-Phong as beta in "
                       "(n.h)^beta. The lecture: plastics 5-10, metals 100-200.");
    shininessBands(frame_min, width);

    double exact = material.shininess;
    const ImGuiID id = ImGui::GetID("exact##shininess");
    const bool typed = ImGui::InputScalar("exact##shininess", ImGuiDataType_Double, &exact, nullptr, nullptr, "%.4g",
                                          ImGuiInputTextFlags_EnterReturnsTrue);
    if (accept(state, id, typed, typed ? checkShininess(exact) : std::string())) material.shininess = exact;
    showRefusal(state, id);
    if (!shininessOnSlider(material.shininess)) {
        ImGui::TextDisabled("%.4g is outside the slider's 1-1000 range (kept as typed).", material.shininess);
    }
}

void roughnessEditor(Material& material, PanelState& state) {
    double r = material.roughness;
    const double lo = kMinRoughness, hi = kMaxRoughness;
    const ImGuiID id = ImGui::GetID("##roughness");
    const bool moved = ImGui::SliderScalar("##roughness", ImGuiDataType_Double, &r, &lo, &hi, "roughness %.3f");
    if (accept(state, id, moved, moved ? checkRoughness(r) : std::string())) material.roughness = r;
    materialSliderTail(state, "roughness", material.roughness, "1", "Roughness",
                       "r of the microfacet models (Cook-Torrance, GGX), 0.01 to 1; their alpha is r^2. Phong and "
                       "Blinn-Phong ignore it.");
    showRefusal(state, id);
    // Walter et al.'s alpha = sqrt(2 / (beta + 2)) ties the two highlights, both ways.
    if (ImGui::SmallButton("Match the Blinn-Phong highlight: r from beta")) {
        const double matched = std::sqrt(beckmannAlphaForBlinnPhong(material.shininess));
        if (checkRoughness(matched).empty()) material.roughness = matched;
    }
    recordRect(state, "roughness.from_beta");
    ImGui::SameLine();
    if (ImGui::SmallButton("beta from r")) {
        const double alpha = material.roughness * material.roughness;
        material.shininess = blinnPhongExponentForBeckmann(alpha);
    }
    recordRect(state, "roughness.to_beta");
}

// ---- attenuation ---------------------------------------------------------------------------------

void attenuationCurve(const Light& light, const Scene& scene, float ui_scale, std::size_t object) {
    const Vec3 at = scene.objects.empty() ? Vec3(0.0) : scene.objects[std::min(object, scene.objects.size() - 1)].transform.translate;
    const double distance = glm::length(light.position - at);
    const double range = attenuationPlotRange(distance);
    constexpr int kSamples = 160;
    const AttenuationPlot plot = sampleAttenuation(light.attenuation, range, kSamples);

    const ImVec2 size(ImGui::GetContentRegionAvail().x, 90.0f * ui_scale);
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 p1(p0.x + size.x, p0.y + size.y);
    ImGui::InvisibleButton("##attenuation_plot", size);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(p0, p1, ImGui::GetColorU32(ImGuiCol_FrameBg));
    const float pad = 4.0f * ui_scale;
    const float left = p0.x + pad, right = p1.x - pad, top = p0.y + pad + ImGui::GetTextLineHeight(), bottom = p1.y - pad;
    const float y_max = plot.max_value > 0.0f ? plot.max_value : 1.0f;
    const auto to_x = [&](double d) { return left + static_cast<float>(d / range) * (right - left); };
    const auto to_y = [&](double v) { return bottom - static_cast<float>(v / y_max) * (bottom - top); };

    std::vector<ImVec2> points;
    points.reserve(plot.inverse_attenuation.size());
    for (int i = 0; i < kSamples; ++i) {
        points.emplace_back(to_x(range * i / (kSamples - 1)), to_y(plot.inverse_attenuation[static_cast<std::size_t>(i)]));
    }
    draw->AddPolyline(points.data(), static_cast<int>(points.size()), ImGui::GetColorU32(ImGuiCol_PlotLines), 0,
                      2.0f * ui_scale);

    const double a_object = attenuationAt(light.attenuation, distance);
    const double at_object = a_object > 0.0 ? 1.0 / a_object : 0.0;
    const ImU32 marker = IM_COL32(255, 210, 80, 255);
    draw->AddLine(ImVec2(to_x(distance), top), ImVec2(to_x(distance), bottom), marker, 1.5f * ui_scale);
    draw->AddCircleFilled(ImVec2(to_x(distance), to_y(at_object)), 3.5f * ui_scale, marker);
    char caption[128];
    std::snprintf(caption, sizeof caption, "1/A(d), d = 0..%.3g   object: d = %.3g, 1/A = %.3g", range, distance, at_object);
    draw->AddText(ImVec2(p0.x + pad, p0.y + pad * 0.5f), ImGui::GetColorU32(ImGuiCol_Text), caption);
    if (ImGui::IsItemHovered()) {
        const double d = std::clamp((ImGui::GetIO().MousePos.x - left) / (right - left), 0.0f, 1.0f) * range;
        const double a = attenuationAt(light.attenuation, d);
        ImGui::SetTooltip("d = %.3g\nA(d) = %.4g\n1/A(d) = %.4g", d, a, a > 0.0 ? 1.0 / a : 0.0);
    }
}

// ---- draw-list pieces ----------------------------------------------------------------------------

void drawColourBar(ImDrawList* list, ImVec2 min, float width, float height, const std::vector<glm::vec3>& colours) {
    if (colours.size() < 2) return;
    const std::size_t segments = colours.size() - 1;
    const auto col = [](const glm::vec3& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)); };
    for (std::size_t k = 0; k < segments; ++k) {
        const float x0 = min.x + width * static_cast<float>(k) / static_cast<float>(segments);
        const float x1 = min.x + width * static_cast<float>(k + 1) / static_cast<float>(segments);
        const ImU32 left = col(colours[k]), right = col(colours[k + 1]);
        list->AddRectFilledMultiColor(ImVec2(x0, min.y), ImVec2(x1, min.y + height), left, right, right, left);
    }
}

WidgetRect drawCaptionBox(ImDrawList* list, ImVec2 at, const char* text) {
    const ImVec2 size = ImGui::CalcTextSize(text);
    list->AddRectFilled(ImVec2(at.x - 4.0f, at.y - 2.0f), ImVec2(at.x + size.x + 4.0f, at.y + size.y + 2.0f),
                        IM_COL32(0, 0, 0, 150), 3.0f);
    list->AddText(at, IM_COL32(235, 235, 235, 255), text);
    return WidgetRect{at.x - 4.0f, at.y - 2.0f, size.x + 8.0f, size.y + 4.0f};
}

}  // namespace shadelab::app
