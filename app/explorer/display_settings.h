// display_settings.h — what the explorer remembers of its display between runs, in display.json in
// the configuration folder (document.h's configDirectory()):
//
//   {"shadelab_display": 1, "ui_scale": 1.25, "light_theme": false,
//    "window": {"x": 40, "y": 60, "width": 1280, "height": 720},
//    "instruments": ["probe", "wireframe"]}
//
// Every field but the version is optional. Reading is forgiving field by field and never silent:
//  * a field with a bad value keeps its default and the warning names the file and the field; the
//    other fields are still used. The file's text is then set aside (display.json.bad) before the
//    explorer next writes display.json, so the user's text is never lost;
//  * text that is not JSON, not an object, or has no version 1 gives the defaults, set aside the same way;
//  * a file of a NEWER version (shadelab_display > 1) is read for the fields this version knows and is
//    never written over (keep_file): a newer shadelab's settings are not destroyed by an older one;
//  * fields this version does not know are kept and written back unchanged.
// No ImGui, no GL, no GLFW.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

// The window's place on the desktop while not fullscreen, in screen coordinates (GLFW window units):
// the client area's top-left corner and its size.
struct WindowPlacement {
    static constexpr int kMinSide = 200, kMaxSide = 16384;  // a side outside this is refused as a bad field
    static constexpr int kMaxCoordinate = 65536;            // |x|, |y| beyond this: a bad field
    int x = 0, y = 0, width = 1280, height = 720;
    bool operator==(const WindowPlacement&) const = default;
};

// A monitor's work area (the desktop minus panels and docks), screen coordinates.
struct WorkArea {
    int x = 0, y = 0, width = 0, height = 0;
};

// Where the window goes so that it can be reached: unchanged when it lies wholly inside one of
// `areas`; otherwise moved (and shrunk, no smaller than WindowPlacement::kMinSide where the area is that
// large) into the area it overlaps most, or into the first area when it overlaps none (its monitor was
// unplugged). Unchanged when `areas` is empty.
WindowPlacement placeOnWorkArea(const WindowPlacement& window, const std::vector<WorkArea>& areas);

struct DisplaySettings {
    static constexpr int kVersion = 1;
    static constexpr double kMinUiScale = 0.5, kMaxUiScale = 3.0;
    double ui_scale = 1.0;                  // the user's scale of fonts and widgets (Ctrl+= / Ctrl+-)
    bool light_theme = false;               // the high-contrast light theme
    std::optional<WindowPlacement> window;  // unset: the default size, placed by the window manager
    std::vector<std::string> instruments;   // the open instruments, by their --open names
    nlohmann::json unknown = nlohmann::json::object();  // fields this version does not read, written back

    std::string toJson() const;
};

// What reading display.json gave.
struct DisplaySettingsLoad {
    DisplaySettings settings;
    std::vector<std::string> warnings;  // each names the file and the field, and what was done instead
    bool keep_file = false;             // a newer version's file (or one that cannot be read): never written
    std::optional<std::string> set_aside;  // the original text, to keep as display.json.bad before a rewrite
};

// Parses display.json's text; `source` (the file's path) starts every warning.
DisplaySettingsLoad parseDisplaySettings(const std::string& text, const std::string& source);
// Reads `file`: the defaults without a warning when it does not exist.
DisplaySettingsLoad loadDisplaySettings(const std::filesystem::path& file);
// Writes `settings` to `file` through the core's file writer (atomic), after writing
// `load.set_aside` to `file` + ".bad" when there is one (then cleared, so it is kept once). Does nothing
// when `load.keep_file`. Throws WriteError naming the file on failure.
void saveDisplaySettings(const std::filesystem::path& file, const DisplaySettings& settings, DisplaySettingsLoad& load);

}  // namespace shadelab::app
