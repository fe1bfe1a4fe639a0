// widgets.h — the explorer's widget kit: the Dear ImGui pieces the panel and the instruments share,
// each written once. An edit that fails its check (shadelab/validity.h) is refused and its message shown
// under the widget until a valid value arrives (PanelState::refused); a refused edit changes nothing.
#pragma once

#include "panel.h"
#include "widget_rects.h"

#include "shadelab/materials.h"
#include "shadelab/scene.h"

#include <imgui.h>

#include <glm/vec3.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace shadelab::app {

// Text colours (ImVec4 is not a literal type, so these are functions rather than constants).
ImVec4 refusedColour();    // a refused edit's message
ImVec4 modifiedColour();   // "(modified)"
ImVec4 errorTextColour();  // an error
ImVec4 okTextColour();     // a success ("Watching 3 files")

// Records the last item's (or the current window's) rectangle, window coordinates, as `name`.
void recordItem(WidgetRects& rects, const char* name);
void recordWindow(WidgetRects& rects, const char* name);
inline void recordRect(PanelState& state, const char* name) { recordItem(state.widget_rects, name); }

// A "(?)" after the last item with `text` as its tooltip.
void helpMarker(const char* text);

// ---- refused edits ----
// Applies an edit only when its check passed (`problem` empty); otherwise remembers the message for
// the widget `id`. Returns whether the edit is to be applied.
bool accept(PanelState& state, ImGuiID id, bool edited, const std::string& problem);
// The refusal message of widget `id`, if there is one.
void showRefusal(const PanelState& state, ImGuiID id);

// A double drag whose result is applied only when `check` accepts it. Mouse drags stay inside
// [drag_min, drag_max]; a value typed with Ctrl+click may leave that range and is then checked.
// `check` returns the problem ("" when the value is valid).
template <typename Check>
bool checkedDouble(const char* label, double& value, float speed, double drag_min, double drag_max,
                   const char* format, PanelState& state, Check&& check) {
    double edited_value = value;
    const ImGuiID id = ImGui::GetID(label);
    const bool edited =
        ImGui::DragScalar(label, ImGuiDataType_Double, &edited_value, speed, &drag_min, &drag_max, format);
    const bool ok = accept(state, id, edited, edited ? check(edited_value) : std::string());
    if (ok) value = edited_value;
    showRefusal(state, id);
    return ok;
}

// Three doubles dragged together, applied only when `check` accepts them.
template <typename Check>
bool checkedVec3(const char* label, Vec3& value, float speed, const char* format, PanelState& state, Check&& check) {
    Vec3 edited_value = value;
    const ImGuiID id = ImGui::GetID(label);
    const bool edited = ImGui::DragScalarN(label, ImGuiDataType_Double, &edited_value.x, 3, speed, nullptr,
                                           nullptr, format);
    const bool ok = accept(state, id, edited, edited ? check(edited_value) : std::string());
    if (ok) value = edited_value;
    showRefusal(state, id);
    return ok;
}

// A colour that may exceed 1 (the project's convention for light and material colours), edited as a
// base colour (swatch with a picker) plus a strength drag up to `max_strength`. Returns whether it changed.
bool colorStrength(const char* label, Vec3& color, double max_strength, PanelState& state, const char* tooltip);

// ---- animation ----
// A right-click on the last item opens its context menu: "Animate this field..." asks for the Animate
// window on `field` (a --animate field path) from `from` to `to` (JSON values); with `orbit_field`
// ("lights[0].orbit", "camera.orbit") a second entry asks for a full turn of that orbit.
void animateFieldMenu(PanelState& state, const std::string& field, const std::string& from, const std::string& to,
                      const char* orbit_field = nullptr);

// ---- shininess ----
// The logarithmic shininess slider (slider_mappings.h: 1 at the left end, 1000 at the right), its
// label the shininess itself; the width is the next item's. A shininess off the slider's range
// stays as it is until the slider moves. Returns whether it moved.
bool shininessSlider(const char* id, double& shininess);
// The lecture's plastic (5-10) and metal (100-200) ranges as bands under a shininess slider whose
// frame starts at `frame_min` and is `frame_width` wide, with decade ticks.
void shininessBands(ImVec2 frame_min, float frame_width);
// The panel's shininess editor: the slider, its bands and an exact field checked by checkShininess.
void shininessEditor(Material& material, PanelState& state);
// The microfacet roughness: a linear slider over validity.h's range and the "match the Blinn-Phong
// highlight" buttons, r from the shininess (beta) and beta from r.
void roughnessEditor(Material& material, PanelState& state);

// ---- attenuation ----
// The curve 1/A(d) of `light` from d = 0 to attenuationPlotRange(the light's distance to the object)
// (slider_mappings.h: at least 10 scene units and twice the object's distance), the object's
// distance marked; a tooltip reads the curve under the mouse. The object is scene.objects[object]
// (the selection; past the end: the last).
void attenuationCurve(const Light& light, const Scene& scene, float ui_scale, std::size_t object = 0);

// ---- draw-list pieces ----
// A horizontal colour bar at `min`, `width` x `height`: `colours` evenly spaced from its left edge to
// its right edge, blended between neighbours (at least 2 colours; fewer draw nothing).
void drawColourBar(ImDrawList* list, ImVec2 min, float width, float height, const std::vector<glm::vec3>& colours);
// `text` at `at` on a dark translucent box (the panes' captions).
WidgetRect drawCaptionBox(ImDrawList* list, ImVec2 at, const char* text);  // returns the box it drew

}  // namespace shadelab::app
