// shortcuts.h — the explorer's keyboard shortcuts: one table that both the key handler and the help
// window read, so the two cannot disagree. No ImGui; GLFW only for its key codes.
//
// Shortcuts are ignored while an ImGui text field has the keyboard (the explorer checks
// io.WantTextInput before calling commandForKey).
#pragma once

#include "shadelab/false_color.h"
#include "shadelab/scene.h"

#include <cstddef>
#include <optional>
#include <span>

namespace shadelab::app {

enum class Command {
    NextLightingModel,  // the next lighting model (nextModel), wrapping
    ShadingFlat,
    ShadingGouraud,
    ShadingPhong,
    ShininessUp,          // x2, up to the slider's 1000
    ShininessDown,        // /2, down to the slider's 1
    ToggleEnergyNormalized,
    ToggleLightMarkers,
    ResetCamera,
    FrameSelection,       // the camera framed on the selected object (scene_objects.h)
    Screenshot,           // the viewport alone, as a PNG
    ToggleHelp,
    Open,
    Save,
    SaveAs,
    Quit,
    Undo,                 // the last step of the edit history (edit_history.h)
    Redo,
    // Term views: one term alone, or the sum (scene.options.terms).
    TermsAmbientOnly,
    TermsDiffuseOnly,
    TermsSpecularOnly,
    TermsSum,
    // Teaching instruments (instrument_host.h).
    ToggleProbeTool,        // left click probes the point under the cursor
    ToggleCompare,          // A | B split
    ToggleShadingTriptych,  // flat | Gouraud | Phong
    ToggleDifference,       // |A - B| heat map
    ToggleWireframe,
    TogglePlots,
    // False-colour term views (shadelab/false_color.h): each key shows its view in every pane, and
    // pressed again goes back to the shaded picture. A display mode, not a scene edit.
    FalseColorNDotL,
    FalseColorAttenuation,
    FalseColorSpot,
    FalseColorNormal,
    // Presentation: the window and the UI for a lecture hall.
    ToggleFullscreen,     // on the monitor the window is on, and back to its size and position
    TogglePresentation,   // hide the menu bar, the panel, the status line and every instrument window
    UiScaleUp,            // fonts and widgets x1.25, up to x3
    UiScaleDown,          // /1.25, down to x0.5
    UiScaleReset,         // x1
};

// Modifier bits, the same values as GLFW's GLFW_MOD_* (checked in shortcuts.cpp).
inline constexpr int kModShift = 0x0001;
inline constexpr int kModControl = 0x0002;
inline constexpr int kModAlt = 0x0004;

struct Shortcut {
    int key;                  // GLFW_KEY_*
    int mods;                 // exact combination of kModShift/kModControl/kModAlt
    const char* keys;         // as the help window shows it, e.g. "Ctrl+S"
    Command command;
    const char* description;  // e.g. "Phong / Blinn-Phong"
};

// Every shortcut, in the order the help window lists them.
std::span<const Shortcut> shortcutTable();

// The first shortcut of `command` in the table (its keys and description); nullptr when it has none.
const Shortcut* shortcutFor(Command command);

// The command bound to a key press, if any. Only Shift, Ctrl and Alt count: Caps Lock, Num Lock and
// Super are ignored, so "B" works with Caps Lock on.
std::optional<Command> commandForKey(int key, int mods);

// Which objects a material command (ShininessUp, ShininessDown) edits: scene.objects[selected] (an
// index past the end is brought to the last object), and with `all` ("same material for all") every
// object then gets that object's whole material, as the panel's toggle does.
struct MaterialTarget {
    std::size_t selected = 0;
    bool all = false;
};

// Applies a command that only edits the scene (model, shading, shininess, energy normalisation, term views).
// Returns true when `scene` changed; false for commands the explorer itself handles (files, help,
// screenshot, camera reset, markers) and for no-ops such as ShininessUp at the top of the range.
bool applySceneCommand(Command command, Scene& scene, MaterialTarget target = {});

// The false-colour view a command toggles; nullopt for every other command.
std::optional<FalseColorView> falseColorViewFor(Command command);

}  // namespace shadelab::app
