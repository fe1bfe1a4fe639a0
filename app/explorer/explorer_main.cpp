// shadelab — the lighting explorer: a GLFW window with the scene and a Dear ImGui panel.
//
//   shadelab [PRESET.json] [--screenshot OUT.png] [--frames N] [--size WxH] [--screenshot-dir DIR]
//            [--open INSTRUMENT,...] [--probe FX,FY] [--shader-dir DIR] [--watch-shaders] [--plots-tab N]
//            [--lecture-step N] [--challenge NAME] [--view VIEW [--view-light N]]
//   shadelab --print-data-dir
//
// Where no display is available it says so in one line and renders the preset headlessly with the
// sibling shadelab-render instead.
#include "common/data_dir.h"
#include "challenge_window.h"
#include "copy_link.h"
#include "explorer_app.h"
#include "instrument_host.h"
#include "lecture_window.h"
#include "glfw_window.h"
#include "platform_files.h"
#if !defined(__EMSCRIPTEN__)
#include "headless_fallback.h"
#else
#include <emscripten.h>
#endif

#include "shadelab/false_color.h"
#include "shadelab/image_size.h"
#include "shadelab/headless_context.h"
#include "shadelab/link_loader.h"
#include "shadelab/preset.h"
#include "shadelab/scene_link.h"
#include "shadelab/scene.h"

#include "cli/cli.h"
#include "shadelab/file_writer.h"

#include <cstdlib>
#include <iostream>
#include <memory>
#include <algorithm>
#include <array>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

// "a,b,c" -> {"a", "b", "c"}, each a known instrument name; sets `error` otherwise.
std::optional<std::vector<std::string>> parseInstruments(const std::string& text, std::string& error) {
    std::vector<std::string> names;
    std::stringstream list(text);
    const auto& known = shadelab::app::instrumentNames();
    for (std::string item; std::getline(list, item, ',');) {
        if (std::find(known.begin(), known.end(), item) == known.end()) {
            std::string all;
            for (const std::string& k : known) all += (all.empty() ? "" : ", ") + k;
            error = "--open: unknown instrument \"" + item + "\"; known: " + all;
            return std::nullopt;
        }
        names.push_back(item);
    }
    return names;
}

// "FX,FY" with both in [0, 1].
std::optional<std::array<double, 2>> parseFraction(const std::string& text, std::string& error) {
    double x = 0.0, y = 0.0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%lf,%lf%c", &x, &y, &tail) != 2 || !(x >= 0.0 && x <= 1.0 && y >= 0.0 && y <= 1.0)) {
        error = "--probe: expected FX,FY with both in [0, 1] (fractions of the viewport), got \"" + text + "\"";
        return std::nullopt;
    }
    return std::array<double, 2>{x, y};
}

}  // namespace

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    using namespace shadelab;

    CLI::App cli{"shadelab: explore the Phong and Blinn-Phong lighting models with flat, Gouraud and Phong "
                 "shading. Opens a window with the scene and a control panel (press H in the window for the "
                 "shortcuts). Without a display it renders the preset headlessly with shadelab-render."};
    shadelab::cli::addConventions(cli, "shadelab");
    std::string preset;
    std::string screenshot;
    std::string headless_output;
    int frames = 0;
    std::string size_text;
    std::string screenshot_dir;
    std::string layout_file;
    cli.add_option("preset", preset,
                   "Preset to open (JSON, docs/presets.md), or a link (#scene=..., ?preset=NAME&FIELD=VALUE, "
                   "docs/links.md); default: the built-in scene")
        ->check(CLI::Validator(
            [](std::string& text) { return looksLikeLink(text) ? std::string() : CLI::ExistingFile(text); }, "FILE|LINK"));
    cli.add_option("--screenshot", screenshot,
                   "Draw --frames frames (default 5), write the whole window (panel included) to this PNG, exit");
    cli.add_option("-o,--output", headless_output,
                   "Without a display: the image the headless render writes (default: the next free shadelab-NNN.png "
                   "in the current folder, never over an existing file)");
    cli.add_option("--frames", frames, "Draw this many frames, then exit (prints the median frame time)")
        ->check(CLI::Range(1, 1000000));
    cli.add_option("--size", size_text,
                   "Window size in screen coordinates, WxH (default: the size and place it had when last closed, else "
                   "1280x720)");
    cli.add_option("--screenshot-dir", screenshot_dir,
                   "Folder for viewport screenshots taken with S (default: the current directory)")
        ->check(CLI::ExistingDirectory);
    // Hidden: the window tests read widget positions from here to click the real controls.
    cli.add_option("--layout-file", layout_file, "")->group("");
    std::string open_instruments;
    std::string probe_fraction;
    std::string shader_dir;
    bool watch_shaders = false;
    int plots_tab = -1;
    cli.add_option("--open", open_instruments,
                   "Open these teaching instruments at start-up, comma-separated: probe, compare, shading, difference, "
                   "plots, export, shaders, lecture, challenge, wireframe, normals (default: those open when the "
                   "explorer was last closed, but lecture and challenge)");
    cli.add_option("--probe", probe_fraction,
                   "Probe the point at this fraction of the (left) viewport after the first frame, FX,FY in [0, 1]");
    cli.add_option("--shader-dir", shader_dir,
                   "Shader folder for live editing (default: the installed shaders, PREFIX/share/shadelab/shaders; "
                   "the source tree's shaders/ when run from the build tree)")
        ->check(CLI::ExistingDirectory);
    cli.add_flag("--watch-shaders", watch_shaders,
                 "Draw with the shader files of --shader-dir and reload them when they change on disk");
    cli.add_option("--plots-tab", plots_tab, "With --open plots: 0 lobe, 1 polar, 2 alpha <-> beta, 3 attenuation table")
        ->check(CLI::Range(0, 3));
    // Text, checked against the lecture below (a bad value from the page must not stop the explorer).
    std::string lecture_step;
    cli.add_option("--lecture-step", lecture_step,
                   "Start lecture mode at this step, 1 (the first) to the lecture's last; opens the Lecture window "
                   "(--open lecture alone starts at the first)");
    std::string challenge;
    cli.add_option("--challenge", challenge,
                   "Start challenge mode with this challenge, named by its file in the examples' challenges folder "
                   "without .json, e.g. gold (an unknown name gets the list); opens the Challenge window");
    std::string view_name;
    int view_light = 0;
    cli.add_option("--view", view_name,
                   "Show a false-colour term view from the start: n-dot-l, attenuation, spot or normal (keys 8 9 0 -), uv, "
                   "texture, distribution (a microfacet model's D) or fresnel (its Schlick F)");
    auto* view_light_option =
        cli.add_option("--view-light", view_light, "With --view: the light it shows, numbered from 1 as in the panel");
    bool presentation = false;
    cli.add_flag("--presentation", presentation, "Start in presentation mode: only the scene (Tab shows everything)");
    bool touch = false;
    cli.add_flag("--touch", touch,
                 "For a touch screen: larger hit areas around every widget (the web page sets it where the pointer is a "
                 "finger)");
    std::string backend;
    cli.add_option("--backend", backend, "Without a display: the backend shadelab-render renders with (egl, osmesa or auto)");
    bool print_data_dir = false;
    cli.add_flag("--print-data-dir", print_data_dir,
                 "Print the folders the examples and the shaders for live editing are read from, then exit");
    if (const auto exit_code = shadelab::cli::parse(cli, argc, argv)) return *exit_code;
    if (print_data_dir) {
        const app::DataLayout& data = app::dataLayout();
        std::cout << "examples: " << data.examples.string() << "\nshaders: " << data.shaders.string() << "\n"
                  << (data.build_tree ? "(the source tree: run from the build tree)\n" : "");
        return 0;
    }
    if (!backend.empty() && !parseGlBackend(backend)) {
        std::cerr << "shadelab: " << badGlBackendMessage("--backend", backend) << "\n";
        return 2;
    }

    shadelab::ImageSize size{1280, 720};
    if (!size_text.empty()) {
        std::string error;
        const std::optional<shadelab::ImageSize> parsed = shadelab::parseImageSize(size_text, &error);
        if (!parsed) {
            std::cerr << "shadelab: --size: " << error << "\n";
            return 2;
        }
        size = *parsed;
    }

    // Load the preset before anything else, so a bad file is reported the same way with or without a
    // display, and before a window flashes up.
    // A missing OBJ file is no reason to refuse the preset in the window: it opens with the reference
    // kept and the viewport names the problem (the headless fallback still refuses it, as
    // shadelab-render does).
    Scene scene = defaultScene();
    std::string obj_error;
    // A link opens as an untitled scene whose files are named by their full paths (the examples').
    const bool link = looksLikeLink(preset);
    if (link) {
        try {
            const LoadedLink loaded = loadLink(preset, app::examplesDir());
            for (const std::string& warning : loaded.warnings) std::cerr << "shadelab: link: " << warning << "\n";
            scene = app::withFullFilePaths(loaded.scene, loaded.files);
        } catch (const std::exception& e) {
            std::cerr << "shadelab: " << e.what() << "\n";
            if (!app::platform_files::kBadStartSceneOpensDefault) return shadelab::cli::kExitFailure;
            preset.clear();
        }
    } else if (!preset.empty()) {
        try {
            const LoadedPreset loaded = loadPreset(preset, ObjFileCheck::Report);
            for (const std::string& warning : loaded.warnings) std::cerr << "shadelab: " << preset << ": " << warning << "\n";
            scene = loaded.scene;
            obj_error = loaded.obj_error;
        } catch (const std::exception& e) {
            std::cerr << "shadelab: " << e.what() << "\n";
            return shadelab::cli::kExitFailure;
        }
    }

    // --lecture-step and --challenge are checked against the built-in lecture and challenges; the page,
    // whose reader sees no terminal, names a bad one over the scene and goes on without it.
    std::optional<int> start_step;
    std::optional<std::size_t> start_challenge;
    {
        std::string error;
        if (!lecture_step.empty()) start_step = instruments::parseLectureStep(lecture_step, error);
        if (!challenge.empty() && error.empty()) start_challenge = instruments::findChallenge(challenge, error);
        if (!error.empty()) {
            std::cerr << "shadelab: " << error << "\n";
            if (!app::platform_files::kBadStartSceneOpensDefault) return shadelab::cli::kExitUsage;
        }
    }

    // --view and --view-light are checked against the scene, with or without a display.
    std::optional<FalseColorView> start_view;
    std::optional<int> start_light;
    if (!view_name.empty()) {
        FalseColorView view = FalseColorView::NDotL;
        if (!parse(view_name, view)) {
            std::cerr << "shadelab: --view: expected " << falseColorViewNames(", ", " or ") << ", got \"" << view_name
                      << "\"\n";
            return 2;
        }
        start_view = view;
    }
    if (view_light_option->count() > 0) {
        if (view_name.empty() || view_light < 1 || static_cast<std::size_t>(view_light) > scene.lights.size()) {
            std::cerr << "shadelab: --view-light " << view_light << ": needs --view and a light of the scene (it has "
                      << scene.lights.size() << ", numbered from 1)\n";
            return 2;
        }
        start_light = view_light - 1;
    }

#if defined(__EMSCRIPTEN__)
    // The page: its canvas is the window, and there is always one.
    const auto fallBack = [&](const std::string& why) {
        std::cerr << "shadelab: no WebGL2 canvas (" << why << ")\n";
        return shadelab::cli::kExitFailure;
    };
#else
    const auto fallBack = [&](const std::string& why) {
        std::cout << "shadelab: no display available (" << why << "); rendering headless with shadelab-render instead"
                  << std::endl;
        app::HeadlessRequest request;
        request.preset = preset;
        const bool numbered = headless_output.empty() && screenshot.empty();
        if (!numbered) {
            request.output = fs::path(!headless_output.empty() ? headless_output : screenshot);
        } else {
            // Never over anything already there: the next free shadelab-NNN.png here.
            try {
                request.output = claimNumberedFile(".", "shadelab", ".png");
            } catch (const std::exception& e) {
                std::cerr << "shadelab: " << e.what() << "\n";
                return shadelab::cli::kExitFailure;
            }
        }
        if (!size_text.empty()) request.size = size_text;
        if (!backend.empty()) request.backend = backend;
        const int status = app::renderHeadless(request);
        std::error_code ignored;
        // The claimed name stays empty when the render failed: give it back.
        if (numbered && status != 0 && fs::file_size(request.output, ignored) == 0) fs::remove(request.output, ignored);
        return status;
    };

    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
        return fallBack("DISPLAY is not set");
    }
#endif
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
    options.presentation = presentation;
    options.touch = touch;
    if (!open_instruments.empty()) {
        std::string error;
        const auto names = parseInstruments(open_instruments, error);
        if (!names) {
            std::cerr << "shadelab: " << error << "\n";
            return 2;
        }
        options.instruments.open = *names;
    }
    if (start_step) {
        options.instruments.lecture_step = *start_step;
        if (!options.instruments.opens("lecture")) options.instruments.open.emplace_back("lecture");
    }
    if (start_challenge) {
        options.instruments.challenge = start_challenge;
        if (!options.instruments.opens("challenge")) options.instruments.open.emplace_back("challenge");
    }
    if (!probe_fraction.empty()) {
        std::string error;
        options.instruments.probe_fraction = parseFraction(probe_fraction, error);
        if (!options.instruments.probe_fraction) {
            std::cerr << "shadelab: " << error << "\n";
            return 2;
        }
    }
    options.instruments.shader_dir = shader_dir;
    options.instruments.watch_shaders = watch_shaders;
    options.instruments.plots_tab = plots_tab;
    options.instruments.false_color_view = start_view;
    options.instruments.false_color_light = start_light;
    if (!layout_file.empty()) options.layout_file = fs::path(layout_file);

    // display.json: the remembered window and instruments, unless the command line names its own
    // (--size, --open). The explorer reports its warnings once it runs.
    const fs::path display_file = app::configDirectory().empty() ? fs::path() : app::configDirectory() / "display.json";
    if (!display_file.empty()) options.display = app::loadDisplaySettings(display_file);
    const app::DisplaySettings& remembered = options.display.settings;
    const bool place_window = size_text.empty() && remembered.window.has_value();
    if (place_window) {
        options.width = remembered.window->width;
        options.height = remembered.window->height;
    }
    if (open_instruments.empty()) {
        const auto& known = app::instrumentNames();
        for (const std::string& name : remembered.instruments) {
            if (std::find(known.begin(), known.end(), name) != known.end()) {
                options.instruments.open.push_back(name);
            } else {
                options.display.warnings.push_back(display_file.string() + ": \"instruments\": unknown instrument \"" + name +
                                                   "\" (not opened)");
            }
        }
    }

    // On the heap: in the browser they outlive main(), which returns to the page's event loop.
    std::unique_ptr<app::GlfwWindow> window;
    try {
        window = std::make_unique<app::GlfwWindow>(options.width, options.height, "shadelab");
    } catch (const std::exception& e) {
        return fallBack(e.what());
    }
    if (place_window) window->place(*remembered.window);
    try {
        auto explorer = std::make_unique<app::ExplorerApp>(*window, options, scene,
                                                           preset.empty() || link ? fs::path() : fs::path(preset),
                                                           obj_error);
#if defined(__EMSCRIPTEN__)
        // The browser owns the loop: one tick() per animation frame, for as long as the page is open.
        explorer->start();
        static app::GlfwLibrary page_glfw = std::move(glfw);
        static std::unique_ptr<app::GlfwWindow> page_window = std::move(window);
        static std::unique_ptr<app::ExplorerApp> page_explorer = std::move(explorer);
        emscripten_set_main_loop([] {
            try {
                page_explorer->tick();
            } catch (const std::exception& e) {
                std::cerr << "shadelab: " << e.what() << "\n";
            }
            // For the page's readers (its tests wait on it rather than on the clock).
            EM_ASM({ shadelabPage.framesDrawn = $0; }, page_explorer->framesDrawn());
        }, 0, false);
        return 0;
#else
        return explorer->run();
#endif
    } catch (const std::exception& e) {
        std::cerr << "shadelab: " << e.what() << "\n";
        return 1;
    }
}
