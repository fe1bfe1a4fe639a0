// shadelab — the lighting explorer: a GLFW window with the scene and a Dear ImGui panel.
//
//   shadelab [PRESET.json] [--screenshot OUT.png] [--frames N] [--size WxH] [--screenshot-dir DIR]
//
// Where no display is available it says so in one line and renders the preset headlessly with the
// sibling shadelab-render instead.
#include "explorer_app.h"
#include "glfw_window.h"
#include "headless_fallback.h"

#include "shadelab/preset.h"
#include "shadelab/scene.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

namespace {

struct WindowSize {
    int width = 1280;
    int height = 720;
};

// "WxH" with both in [64, 16384]; an empty optional (and `error`) otherwise.
std::optional<WindowSize> parseSize(const std::string& text, std::string& error) {
    const auto x = text.find('x');
    if (x == std::string::npos || x == 0 || x + 1 >= text.size()) {
        error = "--size: expected WxH, e.g. 1280x720, got \"" + text + "\"";
        return std::nullopt;
    }
    try {
        std::size_t used_w = 0, used_h = 0;
        const int w = std::stoi(text.substr(0, x), &used_w);
        const int h = std::stoi(text.substr(x + 1), &used_h);
        if (used_w != x || used_h != text.size() - x - 1) throw std::invalid_argument("trailing characters");
        if (w < 64 || h < 64 || w > 16384 || h > 16384) {
            error = "--size: width and height must be in [64, 16384], got " + text;
            return std::nullopt;
        }
        return WindowSize{w, h};
    } catch (const std::exception&) {
        error = "--size: expected WxH with whole numbers, got \"" + text + "\"";
        return std::nullopt;
    }
}

}  // namespace

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    using namespace shadelab;

    CLI::App cli{"shadelab: explore the Phong and Blinn-Phong lighting models with flat, Gouraud and Phong "
                 "shading. Opens a window with the scene and a control panel (press H in the window for the "
                 "shortcuts). Without a display it renders the preset headlessly with shadelab-render."};
    std::string preset;
    std::string screenshot;
    int frames = 0;
    std::string size_text;
    std::string screenshot_dir;
    std::string layout_file;
    cli.add_option("preset", preset, "Preset to open (JSON, docs/presets.md); default: the built-in scene")
        ->check(CLI::ExistingFile);
    cli.add_option("--screenshot", screenshot,
                   "Draw --frames frames (default 5), write the whole window (panel included) to this PNG, exit");
    cli.add_option("--frames", frames, "Draw this many frames, then exit (prints the median frame time)")
        ->check(CLI::Range(1, 1000000));
    cli.add_option("--size", size_text, "Window size in screen coordinates, WxH (default 1280x720)");
    cli.add_option("--screenshot-dir", screenshot_dir,
                   "Folder for viewport screenshots taken with S (default: the current directory)")
        ->check(CLI::ExistingDirectory);
    // Hidden: the window tests read widget positions from here to click the real controls.
    cli.add_option("--layout-file", layout_file, "")->group("");
    CLI11_PARSE(cli, argc, argv);

    WindowSize size;
    if (!size_text.empty()) {
        std::string error;
        const std::optional<WindowSize> parsed = parseSize(size_text, error);
        if (!parsed) {
            std::cerr << "shadelab: " << error << "\n";
            return 2;
        }
        size = *parsed;
    }

    // Load the preset before anything else, so a bad file is reported the same way with or without a
    // display, and before a window flashes up.
    Scene scene = defaultScene();
    if (!preset.empty()) {
        try {
            const LoadedPreset loaded = loadPreset(preset);
            for (const std::string& warning : loaded.warnings) std::cerr << "shadelab: " << preset << ": " << warning << "\n";
            scene = loaded.scene;
        } catch (const std::exception& e) {
            std::cerr << "shadelab: " << e.what() << "\n";
            return 2;
        }
    }

    const auto fallBack = [&](const std::string& why) {
        std::cout << "shadelab: no display available (" << why << "); rendering headless with shadelab-render instead"
                  << std::endl;
        app::HeadlessRequest request;
        request.preset = preset;
        request.output = screenshot.empty() ? fs::path("shadelab.png") : fs::path(screenshot);
        if (!size_text.empty()) request.size = size_text;
        return app::renderHeadless(request);
    };

    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
        return fallBack("DISPLAY is not set");
    }
    std::string glfw_error;
    app::GlfwLibrary glfw = app::GlfwLibrary::tryInit(glfw_error);
    if (!glfw.ok()) return fallBack(glfw_error);

    app::ExplorerOptions options;
    options.width = size.width;
    options.height = size.height;
    options.frames = frames;
    if (!screenshot.empty()) {
        options.window_screenshot = fs::path(screenshot);
        if (options.frames == 0) options.frames = 5;
    }
    options.screenshot_folder = screenshot_dir;
    if (!layout_file.empty()) options.layout_file = fs::path(layout_file);

    std::optional<app::GlfwWindow> window;
    try {
        window.emplace(options.width, options.height, "shadelab");
    } catch (const std::exception& e) {
        return fallBack(e.what());
    }
    try {
        app::ExplorerApp explorer(*window, options, scene, preset.empty() ? fs::path() : fs::path(preset));
        return explorer.run();
    } catch (const std::exception& e) {
        std::cerr << "shadelab: " << e.what() << "\n";
        return 1;
    }
}
