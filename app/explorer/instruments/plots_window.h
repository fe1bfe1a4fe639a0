// plots_window.h — the explorer's plots: the specular lobe with Phong and Blinn-Phong
// overlaid, the polar plot of the reflectance in the plane of incidence, the Phong α ↔ Blinn-Phong β
// converter, and the attenuation range table as a one-click choice for the selected light.
//
// Contract: call between ImGui::NewFrame() and ImGui::Render(). The numbers come from lobe.h (which
// evaluates the reference's own functions), so each plot follows the scene's lighting model,
// shininess, specular approximation, energy normalisation and term toggles live. The window edits
// the Scene only through its explicit buttons (apply a converted exponent, apply a table row) and
// only with values the preset loader accepts; drawPlotsWindow returns true in the frame it did.
#pragma once

#include "instrument.h"
#include "pane_split.h"

#include "shadelab/scene.h"

#include <array>
#include <string>
#include <vector>

namespace shadelab::instruments {

// What the plots window remembers between frames (not part of the Scene).
struct PlotsState {
    // One-shot request to bring a tab to the front (0 lobe, 1 polar, 2 α ↔ β, 3 attenuation), e.g.
    // from a menu or a test; drawPlotsWindow resets it to -1.
    int select_tab = -1;
    // The object whose material the lobe, polar and converter tabs read: the explorer's selection
    // (an index past the end means the last object).
    std::size_t object = 0;
    double lobe_max_angle_deg = 90.0;  // x range of the lobe plot
    bool show_matched = true;          // overlay the other model with the converted exponent
    double incident_deg = 45.0;        // polar plot: angle of incidence
    double converter_alpha = 32.0;     // α ↔ β converter
    bool converter_from_scene = true;  // take α from the scene the first time the tab shows
    // fitBlinnExponent is a search (a few ms); the converter keeps the last result.
    double fitted_for_alpha = -1.0;
    double fitted_beta = 0.0;
    std::string converter_problem;  // a typed value that was refused, shown until a valid one
    // Where the attenuation table's "Use" buttons were drawn last frame, one per row in table order
    // (x, y, width, height in window coordinates; empty until the tab is shown), for scripted clicks in
    // the window tests.
    std::vector<std::array<float, 4>> use_buttons;
};

// Draws the "Plots" window (nothing while *open is false). `selected_light` is the light the
// attenuation table applies to (the panel's selection); an index outside scene.lights, or a
// directional light, leaves the table read-only with a note saying why. Returns true when it
// changed the scene.
bool drawPlotsWindow(Scene& scene, int selected_light, PlotsState& state, bool* open);

}  // namespace shadelab::instruments

namespace shadelab::app {

// The Plots window as an explorer instrument (G): lobes, polar, alpha <-> beta, attenuation.
class PlotsInstrument final : public WindowInstrument {
public:
    // `tab`: the tab to show first (0 lobe, 1 polar, 2 alpha <-> beta, 3 attenuation; -1: ImGui's choice).
    PlotsInstrument(const PaneSplit& split, int tab)
        : WindowInstrument(split, "plots", {"Plots: lobes, polar, alpha <-> beta, attenuation", "G"}, {}) {
        state_.select_tab = tab;
    }
    bool runCommand(Command command) override;

private:
    void drawOpenWindow(InstrumentFrame& frame) override;
    instruments::PlotsState state_;
};

}  // namespace shadelab::app
