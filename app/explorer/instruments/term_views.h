// term_views.h — the one-click term views (no ImGui, no GL).
//
// Two kinds:
//  * ambient only, diffuse only, specular only, and the sum. Each is a setting of scene.options.terms,
//    so what the viewport shows is exactly what the renderer and the reference compute with those
//    terms switched off; the view is saved in a preset like any other option.
//  * the false-colour views of one light's n·l, attenuation factor 1/A(d) and spot factor, and the
//    normal as a colour (shadelab/false_color.h). They are a display mode of the panes, held by the
//    explorer and never part of the Scene, so they are not saved in presets.
#pragma once

#include "shadelab/false_color.h"
#include "shadelab/scene.h"

#include <array>
#include <optional>
#include <string>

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

// ---- false-colour views --------------------------------------------------------------------------

// The key that toggles each false-colour view (after the term views' 4 to 7): "8", "9", "0", "-".
const char* falseColorKey(FalseColorView view);
// What the view shows, for a menu or a tooltip, e.g. "n·l of one light, -1 (unlit) .. 1".
const char* falseColorDescription(FalseColorView view);

// The light a view should show when it is switched on: `current` (0-based) when it suits the view,
// otherwise the first light that does (a spot light for the spot factor, a point or spot light for the
// attenuation), otherwise `current` again (the view then says why it shows nothing). `current` outside
// the scene's lights is brought to 0 first. Returns 0 for a scene without lights.
int preferredLight(const Scene& scene, FalseColorView view, int current);

// "light 1 (point)", "light 2 (spot, off)": 1-based, as the panel numbers lights.
std::string lightChoiceLabel(const Scene& scene, int index);

}  // namespace shadelab::app
