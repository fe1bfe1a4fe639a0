// term_views.h — the one-click term views: ambient only, diffuse only, specular only, and the sum
// (no ImGui, no GL). Each is a setting of scene.options.terms, so what the viewport shows is exactly
// what the renderer and the reference compute with those terms switched off; the view is saved in a
// preset like any other option.
#pragma once

#include "shadelab/scene.h"

#include <array>
#include <optional>

namespace shadelab::app {

enum class TermView { AmbientOnly, DiffuseOnly, SpecularOnly, Sum };

inline constexpr std::array<TermView, 4> kTermViews{TermView::AmbientOnly, TermView::DiffuseOnly,
                                                    TermView::SpecularOnly, TermView::Sum};

Terms termsFor(TermView view);
// The view `terms` corresponds to; nullopt for the combinations that are none of the four (e.g.
// ambient + diffuse without specular, or everything off).
std::optional<TermView> termViewOf(const Terms& terms);

const char* label(TermView view);  // "ambient only", "diffuse only", "specular only", "sum"
// The formula the view shows, e.g. "I_a k_a" or "I_a k_a + Σ (I_p/A) spot (k_d n·l + k_s spec)".
const char* formula(TermView view);

}  // namespace shadelab::app
