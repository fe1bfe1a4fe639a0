// probe_overlay.h — the vector probe drawn over the viewport: n, l, v, r and h at the probed point,
// one colour per kind of vector and one labelled set (l1 r1 h1, l2 r2 h2, ...) per light, with a
// legend in the pane's corner. Drawn with a Dear ImGui draw list (UI drawing, no GL); the points are
// projected with the camera's own matrices (overlay_geometry.h), so they sit on the rendered object.
//
// The numbers beside them (n·l, r·v, n·h, A(d), spot, the terms, the GPU colour and the difference)
// are the instruments' probe window (app/instruments/probe_window.h); both read one ProbeReport
// (shadelab/probe.h), i.e. the CPU reference at the point the GPU lit.
#pragma once

#include "compare_scenes.h"
#include "overlay_geometry.h"

#include "shadelab/probe.h"

#include <imgui.h>

#include <array>

namespace shadelab::app {

enum class ProbeVector { Normal, ToLight, ToEye, Reflected, Half };
inline constexpr std::array<ProbeVector, 5> kProbeVectors{ProbeVector::Normal, ProbeVector::ToLight, ProbeVector::ToEye,
                                                          ProbeVector::Reflected, ProbeVector::Half};

// The colour of each kind of vector (opaque), shared by the arrows and the legend. The window tests
// look for exactly these colours in the legend.
ImU32 probeVectorColour(ProbeVector vector);
const char* probeVectorName(ProbeVector vector);   // "n", "l", "v", "r", "h"
const char* probeVectorMeaning(ProbeVector vector);  // "normal", "to the light", ...

// Arrows from the probed point, `arrow_length` scene units long, clipped to the projector's pane.
// Per light: l, then r and h with the one the lighting model uses drawn bold and the other faint;
// a light that adds nothing at this point (outside its cone, facing away, ...) is drawn faint.
// Disabled lights are left out.
void drawProbeVectors(ImDrawList* list, const ProbeReport& report, const ScreenProjector& projector,
                      double arrow_length, float ui_scale);

// The legend box in the pane's top-right corner: one row per kind of vector with its colour and
// meaning, and a line on the light numbers. Returns where it was drawn (window coordinates).
PaneRect drawProbeLegend(ImDrawList* list, const ProbeReport& report, const PaneRect& pane, float ui_scale);

// A sensible arrow length at the probed point: a fixed share of the view's height at its depth, so
// the arrows keep their size on screen while zooming.
double probeArrowLength(const ProbeReport& report, const Camera& camera);

}  // namespace shadelab::app
