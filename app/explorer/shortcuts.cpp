#include "shortcuts.h"

#include "scene_objects.h"
#include "slider_mappings.h"
#include "term_views.h"

#include "shadelab/lighting_models.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>

namespace shadelab::app {

static_assert(kModShift == GLFW_MOD_SHIFT && kModControl == GLFW_MOD_CONTROL && kModAlt == GLFW_MOD_ALT,
              "shortcut modifier bits must match GLFW's");

namespace {
constexpr std::array kShortcuts{
    Shortcut{GLFW_KEY_B, 0, "B", Command::NextLightingModel, "next lighting model"},
    Shortcut{GLFW_KEY_1, 0, "1", Command::ShadingFlat, "Flat shading"},
    Shortcut{GLFW_KEY_2, 0, "2", Command::ShadingGouraud, "Gouraud shading"},
    Shortcut{GLFW_KEY_3, 0, "3", Command::ShadingPhong, "Phong shading"},
    Shortcut{GLFW_KEY_RIGHT_BRACKET, 0, "]", Command::ShininessUp, "Shininess x2 (narrower highlight)"},
    Shortcut{GLFW_KEY_LEFT_BRACKET, 0, "[", Command::ShininessDown, "Shininess /2 (wider highlight)"},
    Shortcut{GLFW_KEY_E, 0, "E", Command::ToggleEnergyNormalized, "Energy-normalised specular on/off"},
    Shortcut{GLFW_KEY_4, 0, "4", Command::TermsAmbientOnly, "Ambient term only"},
    Shortcut{GLFW_KEY_5, 0, "5", Command::TermsDiffuseOnly, "Diffuse term only"},
    Shortcut{GLFW_KEY_6, 0, "6", Command::TermsSpecularOnly, "Specular term only"},
    Shortcut{GLFW_KEY_7, 0, "7", Command::TermsSum, "All terms: the sum"},
    Shortcut{GLFW_KEY_8, 0, "8", Command::FalseColorNDotL, "False colour: n·l of the chosen light (again: off)"},
    Shortcut{GLFW_KEY_9, 0, "9", Command::FalseColorAttenuation, "False colour: attenuation 1/A(d) (again: off)"},
    Shortcut{GLFW_KEY_0, 0, "0", Command::FalseColorSpot, "False colour: spot factor (again: off)"},
    Shortcut{GLFW_KEY_MINUS, 0, "-", Command::FalseColorNormal, "False colour: normals as colours (again: off)"},
    Shortcut{GLFW_KEY_V, 0, "V", Command::ToggleProbeTool, "Vector probe: click a point (Ctrl+click always probes)"},
    Shortcut{GLFW_KEY_C, 0, "C", Command::ToggleCompare, "Compare A | B side by side"},
    Shortcut{GLFW_KEY_T, 0, "T", Command::ToggleShadingTriptych, "Flat, Gouraud and Phong side by side"},
    Shortcut{GLFW_KEY_D, 0, "D", Command::ToggleDifference, "Difference |A - B| as a heat map"},
    Shortcut{GLFW_KEY_W, 0, "W", Command::ToggleWireframe, "Wireframe overlay"},
    Shortcut{GLFW_KEY_G, 0, "G", Command::TogglePlots, "Plots: lobes, polar plot, alpha <-> beta, attenuation"},
    Shortcut{GLFW_KEY_L, 0, "L", Command::ToggleLightMarkers, "Light markers on/off"},
    Shortcut{GLFW_KEY_R, 0, "R", Command::ResetCamera, "Reset the camera"},
    Shortcut{GLFW_KEY_F, 0, "F", Command::FrameSelection, "Frame the selected object"},
    Shortcut{GLFW_KEY_S, 0, "S", Command::Screenshot, "Screenshot of the viewport (PNG)"},
    Shortcut{GLFW_KEY_H, 0, "H", Command::ToggleHelp, "This help window"},
    Shortcut{GLFW_KEY_F1, 0, "F1", Command::ToggleHelp, "This help window"},
    Shortcut{GLFW_KEY_O, kModControl, "Ctrl+O", Command::Open, "Open a preset"},
    Shortcut{GLFW_KEY_S, kModControl, "Ctrl+S", Command::Save, "Save the preset"},
    Shortcut{GLFW_KEY_S, kModControl | kModShift, "Ctrl+Shift+S", Command::SaveAs, "Save the preset as..."},
    Shortcut{GLFW_KEY_Q, kModControl, "Ctrl+Q", Command::Quit, "Quit (asks when there are unsaved changes)"},
    Shortcut{GLFW_KEY_Z, kModControl, "Ctrl+Z", Command::Undo, "Undo the last edit (a whole drag is one step)"},
    Shortcut{GLFW_KEY_Z, kModControl | kModShift, "Ctrl+Shift+Z", Command::Redo, "Redo"},
    Shortcut{GLFW_KEY_Y, kModControl, "Ctrl+Y", Command::Redo, "Redo"},
    Shortcut{GLFW_KEY_F11, 0, "F11", Command::ToggleFullscreen, "Fullscreen on this monitor, and back"},
    Shortcut{GLFW_KEY_TAB, 0, "Tab", Command::TogglePresentation, "Presentation: only the scene (again: everything)"},
    Shortcut{GLFW_KEY_EQUAL, kModControl, "Ctrl+=", Command::UiScaleUp, "Larger text and widgets"},
    Shortcut{GLFW_KEY_KP_ADD, kModControl, "Ctrl+Keypad +", Command::UiScaleUp, "Larger text and widgets"},
    Shortcut{GLFW_KEY_MINUS, kModControl, "Ctrl+-", Command::UiScaleDown, "Smaller text and widgets"},
    Shortcut{GLFW_KEY_KP_SUBTRACT, kModControl, "Ctrl+Keypad -", Command::UiScaleDown, "Smaller text and widgets"},
    Shortcut{GLFW_KEY_0, kModControl, "Ctrl+0", Command::UiScaleReset, "Text and widgets at their usual size"},
};
}  // namespace

std::span<const Shortcut> shortcutTable() { return kShortcuts; }

const Shortcut* shortcutFor(Command command) {
    const auto found = std::find_if(kShortcuts.begin(), kShortcuts.end(), [&](const Shortcut& s) { return s.command == command; });
    return found == kShortcuts.end() ? nullptr : &*found;
}

std::optional<Command> commandForKey(int key, int mods) {
    const int relevant = mods & (kModShift | kModControl | kModAlt);
    for (const Shortcut& s : kShortcuts) {
        if (s.key == key && s.mods == relevant) return s.command;
    }
    return std::nullopt;
}

bool applySceneCommand(Command command, Scene& scene, MaterialTarget target) {
    switch (command) {
    case Command::NextLightingModel:
        scene.model = nextModel(scene.model);
        return true;
    case Command::ShadingFlat:
    case Command::ShadingGouraud:
    case Command::ShadingPhong: {
        const ShadingModel wanted = command == Command::ShadingFlat      ? ShadingModel::Flat
                                    : command == Command::ShadingGouraud ? ShadingModel::Gouraud
                                                                         : ShadingModel::Phong;
        if (scene.shading == wanted) return false;
        scene.shading = wanted;
        return true;
    }
    case Command::ShininessUp:
    case Command::ShininessDown: {
        // Steps stay inside the slider's range; a value a preset put outside it is brought to the
        // nearest end by the first step (an explicit user action, so not a silent clamp).
        if (scene.objects.empty()) return false;
        Material& material = scene.objects[clampSelection(scene, target.selected)].material;
        const double s = material.shininess;
        const double stepped = command == Command::ShininessUp ? s * 2.0 : s / 2.0;
        const double next = std::clamp(stepped, kShininessSliderMin, kShininessSliderMax);
        const bool stepped_selected = next != s;
        material.shininess = next;
        // The shared material: every object follows the selected one (even when only they differed).
        const bool shared = target.all && shareMaterial(scene, clampSelection(scene, target.selected));
        return stepped_selected || shared;
    }
    case Command::ToggleEnergyNormalized:
        scene.options.energy_normalized = !scene.options.energy_normalized;
        return true;
    case Command::TermsAmbientOnly:
    case Command::TermsDiffuseOnly:
    case Command::TermsSpecularOnly:
    case Command::TermsSum: {
        const TermView view = command == Command::TermsAmbientOnly   ? TermView::AmbientOnly
                              : command == Command::TermsDiffuseOnly ? TermView::DiffuseOnly
                              : command == Command::TermsSpecularOnly ? TermView::SpecularOnly
                                                                      : TermView::Sum;
        if (scene.options.terms == termsFor(view)) return false;
        scene.options.terms = termsFor(view);
        return true;
    }
    case Command::ToggleLightMarkers:
    case Command::ResetCamera:
    case Command::FrameSelection:
    case Command::Screenshot:
    case Command::ToggleHelp:
    case Command::Open:
    case Command::Save:
    case Command::SaveAs:
    case Command::Quit:
    case Command::Undo:
    case Command::Redo:
    case Command::ToggleProbeTool:
    case Command::ToggleCompare:
    case Command::ToggleShadingTriptych:
    case Command::ToggleDifference:
    case Command::ToggleWireframe:
    case Command::TogglePlots:
    case Command::FalseColorNDotL:
    case Command::FalseColorAttenuation:
    case Command::FalseColorSpot:
    case Command::FalseColorNormal:
    case Command::ToggleFullscreen:
    case Command::TogglePresentation:
    case Command::UiScaleUp:
    case Command::UiScaleDown:
    case Command::UiScaleReset:
        return false;
    }
    return false;
}

std::optional<FalseColorView> falseColorViewFor(Command command) {
    switch (command) {
    case Command::FalseColorNDotL: return FalseColorView::NDotL;
    case Command::FalseColorAttenuation: return FalseColorView::Attenuation;
    case Command::FalseColorSpot: return FalseColorView::Spot;
    case Command::FalseColorNormal: return FalseColorView::Normal;
    default: return std::nullopt;
    }
}

}  // namespace shadelab::app
