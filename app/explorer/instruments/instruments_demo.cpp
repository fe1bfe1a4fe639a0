// instruments_demo.cpp — shadelab-instruments-demo: the teaching instruments in a window of their
// own, without the explorer. It exists so the instruments can be tried, and screenshotted under Xvfb
// (tests/window/instruments.sh), before and independently of the explorer's menu hooks.
//
//   shadelab-instruments-demo [PRESET.json] [--show probe,plots,lecture,challenge,export] [--probe X,Y]
//                             [--frames N] [--screenshot OUT.png] [--size WxH] [--plots-tab N]
//                             [--light N] [--lecture-step N] [--challenge N] [--export-tab N]
//                             [--challenge-attempt PRESET.json] [--report REPORT.json]
// --report keeps a JSON file with the challenge score, the lights' attenuation, and where the Copy
// and "Use" buttons are, so the window tests can click them and see what changed.
//
// The scene is drawn in the left part of the window (the "viewport"); the instruments float on the
// right. Clicking the viewport probes the pixel under the cursor. With --frames N it draws N frames
// and exits, writing the whole window to --screenshot from the last one.
#include "challenge_window.h"
#include "export_window.h"
#include "lecture_window.h"
#include "plots_window.h"
#include "probe_overlay.h"
#include "glfw_compat.h"
#include "glfw_window.h"
#include "probe_window.h"
#include "ui_font.h"

#include "shadelab/font_lookup.h"
#include "shadelab/gl_loader.h"
#include "shadelab/gl_profile.h"
#include "shadelab/image.h"
#include "shadelab/image_size.h"
#include "shadelab/preset.h"
#include "shadelab/renderer.h"

#include "cli/cli.h"
#include "shadelab/file_writer.h"
#include <GLFW/glfw3.h>
#include <nlohmann/json.hpp>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace shadelab;

namespace {

// What the window tests read back (--report): the challenge's score as the window shows it, where
// the Export window's Copy button is, and what the last Copy put on the clipboard (read back through
// GLFW, i.e. from the X selection the backend set). Written through the file writer (atomically)
// whenever it changes, so a test polling it never reads half a file.
void writeReport(const fs::path& path, const nlohmann::json& report, std::string& last_written) {
    const std::string text = report.dump(2) + "\n";
    if (text == last_written) return;
    try {
        writeFile(path, text);
        last_written = text;
    } catch (const WriteError& e) {
        std::cerr << "--report: " << e.what() << "\n";
    }
}

struct Demo {
    Scene scene;
    ResolvedObjs resolved_obj;
    Renderer renderer;
    instruments::ProbeTool probe;
    instruments::PlotsState plots;
    instruments::LectureWindowState lecture;
    instruments::ChallengeWindowState challenge;
    instruments::ExportState exporting;
    std::set<std::string> shown;
    bool probe_open = true, plots_open = true, lecture_open = true, challenge_open = true, export_open = true;
    int selected_light = 0;
    std::optional<std::array<int, 2>> pending_pick;
    float viewport_fraction = 0.45f;
};

// The probed point's vectors over the demo's viewport, as the explorer draws them over a pane.
void drawDemoProbeVectors(const Demo& demo, const app::PaneRect& viewport) {
    if (!demo.probe.hasPoint() || viewport.w < 1.0f || viewport.h < 1.0f) return;
    const instruments::ProbePoint& p = *demo.probe.point();
    const ProbeReport report = probeAt(demo.scene, p.position, p.normal, p.gpu_color);
    try {
        const app::ScreenProjector projector(demo.scene.camera, viewport);
        ImDrawList* list = ImGui::GetBackgroundDrawList();
        list->PushClipRect(ImVec2(viewport.x, viewport.y), ImVec2(viewport.x + viewport.w, viewport.y + viewport.h), true);
        app::drawProbeVectors(list, report, projector, app::probeArrowLength(report, demo.scene.camera), 1.0f);
        list->PopClipRect();
    } catch (const std::exception&) {
        // a degenerate camera draws nothing
    }
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{"The shadelab teaching instruments in a window of their own (see docs/instruments.md)."};
    shadelab::cli::addConventions(cli, "shadelab-instruments-demo");
    std::string preset_path;
    std::string show = "probe,plots";
    std::string probe_at;
    std::string size = "1280x800";
    std::string screenshot;
    int frames = 0;
    int plots_tab = -1;
    int light = 0;
    int lecture_step = -1;
    int challenge = -1;
    int export_tab = -1;
    cli.add_option("preset", preset_path, "Preset to show (default: the built-in default scene)");
    cli.add_option("--show", show, "Comma-separated instruments to open: probe, plots, lecture, challenge, export");
    cli.add_option("--probe", probe_at, "Probe this viewport pixel after the first frame, as X,Y (top-left origin)");
    cli.add_option("--frames", frames, "Draw this many frames, then exit (0: run until the window closes)");
    cli.add_option("--screenshot", screenshot, "With --frames: write the whole window to this PNG");
    cli.add_option("--size", size, "Window size WxH");
    cli.add_option("--plots-tab", plots_tab, "Plots tab to show: 0 lobe, 1 polar, 2 alpha-beta, 3 attenuation");
    cli.add_option("--light", light, "The selected light (the attenuation table applies to it)");
    cli.add_option("--lecture-step", lecture_step, "Open the built-in lecture at this step (1-based)");
    cli.add_option("--challenge", challenge, "Start this built-in challenge (1-based)");
    cli.add_option("--export-tab", export_tab, "Export tab to show: 0 GLSL, 1 C++, 2 JSON");
    std::string attempt_path;
    cli.add_option("--challenge-attempt", attempt_path,
                   "With --challenge: once it has started, set the scene to this preset, as a student who moved "
                   "every slider to its values would");
    std::string report_path;
    cli.add_option("--report", report_path,
                   "Keep this JSON file up to date with the challenge score, the Export window's Copy button "
                   "and the text the last Copy put on the clipboard (for the window tests)");
    if (const auto exit_code = shadelab::cli::parse(cli, argc, argv)) return *exit_code;
    std::optional<LoadedPreset> attempt;
    if (!attempt_path.empty()) {
        try {
            attempt = loadPreset(attempt_path);
        } catch (const PresetError& e) {
            std::cerr << "--challenge-attempt: " << e.what() << "\n";
            return 1;
        }
    }

    // The demo lays out its windows side by side, so beyond the one size rule it needs 200 x 200.
    std::string size_error;
    const std::optional<ImageSize> parsed_size = parseImageSize(size, &size_error);
    if (!parsed_size || parsed_size->width < 200 || parsed_size->height < 200) {
        std::cerr << "--size: " << (parsed_size ? "both sides must be at least 200, got \"" + size + "\"" : size_error)
                  << "\n";
        return 2;
    }
    const int width = parsed_size->width, height = parsed_size->height;
    std::optional<std::array<int, 2>> pick;
    if (!probe_at.empty()) {
        int x = 0, y = 0;
        if (std::sscanf(probe_at.c_str(), "%d,%d", &x, &y) != 2) {
            std::cerr << "--probe: expected X,Y, got \"" << probe_at << "\"\n";
            return 2;
        }
        pick = std::array<int, 2>{x, y};
    }

    Scene scene = defaultScene();
    ResolvedObjs resolved_obj;
    if (!preset_path.empty()) {
        try {
            LoadedPreset loaded = loadPreset(preset_path);
            for (const std::string& warning : loaded.warnings) std::cerr << "warning: " << warning << "\n";
            scene = loaded.scene;
            resolved_obj = loaded.resolved();
        } catch (const PresetError& e) {
            std::cerr << e.what() << "\n";
            return 1;
        }
    }

    app::glfw_compat::hintPlatformFromEnvironment();
    if (glfwInit() != GLFW_TRUE) {
        std::cerr << "cannot initialise GLFW (no display?)\n";
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    GLFWwindow* window = glfwCreateWindow(width, height, "shadelab instruments", nullptr, nullptr);
    if (window == nullptr) {
        std::cerr << "cannot open a window with an OpenGL 4.1 core context\n";
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    shadelab::loadGlFunctions(glfwGetProcAddress);  // the core's renderer calls GL through its table
    glfwSwapInterval(1);

    int status = 0;
    {
        Demo demo{scene, resolved_obj, Renderer{}, {}, {}, {}, {}, {}, {}, true, true, true, true, true, light, pick, 0.45f};
        std::stringstream list(show);
        for (std::string item; std::getline(list, item, ',');) demo.shown.insert(item);
        demo.plots.select_tab = plots_tab;
        demo.exporting.select_tab = export_tab;
        if (lecture_step > 0) {
            if (!instruments::openLecture(demo.lecture, instruments::defaultLectureIndex())) {
                std::cerr << demo.lecture.error << "\n";
                status = 1;
            } else if (static_cast<std::size_t>(lecture_step) > demo.lecture.lecture->size()) {
                std::cerr << "--lecture-step: the lecture has " << demo.lecture.lecture->size() << " steps, got "
                          << lecture_step << "\n";
                status = 2;
            } else {
                demo.lecture.lecture->goTo(static_cast<std::size_t>(lecture_step - 1));
            }
        }
        bool start_challenge = challenge > 0;
        std::string last_report, last_copied, clipboard;  // --report state
        if (status != 0) frames = 1;  // report the problem, draw nothing worth keeping

        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init(shadelab::gl_profile::kImGuiGlslVersion);
        if (const fs::path font = uiFontPath(); !font.empty()) {
            io.Fonts->AddFontFromFileTTF(font.c_str(), app::kUiFontPixels, nullptr, app::kUiGlyphRanges.data());
        } else {
            io.Fonts->AddFontDefault();
        }
        ImGui::StyleColorsDark();

        for (int frame = 0; frames == 0 ? !glfwWindowShouldClose(window) : frame < frames; ++frame) {
            if (frames == 0) glfwWaitEventsTimeout(0.1);
            else glfwPollEvents();
            int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
            glfwGetFramebufferSize(window, &fb_w, &fb_h);
            glfwGetWindowSize(window, &win_w, &win_h);
            const int viewport_w = std::max(1, static_cast<int>(fb_w * demo.viewport_fraction));
            const float scale = win_w > 0 ? static_cast<float>(fb_w) / win_w : 1.0f;

            glViewport(0, 0, fb_w, fb_h);
            glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            try {
                demo.renderer.draw({demo.scene, demo.resolved_obj}, Viewport{0, 0, viewport_w, fb_h});
            } catch (const std::exception& e) {
                std::cerr << "draw: " << e.what() << "\n";
                status = 1;
                break;
            }

            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();

            // A click in the viewport (not on an ImGui window) probes the pixel under the cursor.
            if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.WantCaptureMouse &&
                io.MousePos.x < viewport_w / scale)
                demo.pending_pick = std::array<int, 2>{static_cast<int>(io.MousePos.x * scale),
                                                       static_cast<int>(io.MousePos.y * scale)};
            if (demo.pending_pick && frame > 0) {
                const auto [x, y] = *demo.pending_pick;
                if (!demo.probe.pick(demo.renderer, demo.scene, demo.resolved_obj, x, y, viewport_w, fb_h))
                    std::cerr << "probe: pixel (" << x << ", " << y << ") shows the background\n";
                demo.pending_pick.reset();
            }

            // Instruments in a column right of the viewport, one above the other.
            const float column_x = viewport_w / scale + 8.0f;
            const float column_w = win_w - column_x - 8.0f;
            const int count = static_cast<int>(demo.shown.size());
            const float slot_h = (win_h - 8.0f) / std::max(1, count);
            int slot = 0;
            auto place = [&] {
                ImGui::SetNextWindowPos(ImVec2(column_x, 4.0f + slot * slot_h), ImGuiCond_Always);
                ImGui::SetNextWindowSize(ImVec2(column_w, slot_h - 4.0f), ImGuiCond_Always);
                ++slot;
            };
            if (demo.shown.count("probe")) {
                place();
                demo.probe.drawWindow(demo.scene, demo.renderer, demo.resolved_obj, &demo.probe_open);
                drawDemoProbeVectors(demo, app::PaneRect{0.0f, 0.0f, viewport_w / scale, fb_h / scale});
            }
            if (demo.shown.count("plots")) {
                place();
                instruments::drawPlotsWindow(demo.scene, demo.selected_light, demo.plots, &demo.plots_open);
            }
            if (demo.shown.count("lecture")) {
                place();
                // Without documents, the demo takes the step's scene directly.
                if (instruments::drawLectureWindow(demo.lecture, &demo.lecture_open)) {
                    demo.scene = demo.lecture.lecture->current().scene;
                    demo.resolved_obj = demo.lecture.lecture->current().resolved;
                }
            }
            if (demo.shown.count("challenge")) {
                if (start_challenge) {
                    instruments::openChallenges(demo.challenge, instruments::defaultChallengeIndex());
                    if (!instruments::startChallenge(demo.challenge, static_cast<std::size_t>(challenge - 1), demo.scene,
                                                     demo.renderer))
                        std::cerr << "challenge " << challenge << ": " << demo.challenge.error << "\n";
                    else if (demo.challenge.active)
                        demo.resolved_obj = demo.challenge.active->resolved;
                    if (attempt) {
                        demo.scene = attempt->scene;
                        demo.resolved_obj = attempt->resolved();
                    }
                    start_challenge = false;
                }
                place();
                instruments::drawChallengeWindow(demo.challenge, demo.scene, demo.renderer, &demo.challenge_open);
            }
            if (demo.shown.count("export")) {
                place();
                instruments::drawExportWindow(demo.scene, demo.exporting, &demo.export_open);
            }

            ImGui::Render();
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            if (!report_path.empty()) {
                nlohmann::json report;
                report["frame"] = frame;
                if (demo.challenge.active) {
                    report["challenge"] = {{"title", demo.challenge.active->title},
                                           {"score", demo.challenge.score.score},
                                           {"best", demo.challenge.best}};
                }
                if (demo.shown.count("plots")) {
                    nlohmann::json buttons = nlohmann::json::array();
                    for (const auto& b : demo.plots.use_buttons) buttons.push_back({b[0], b[1], b[2], b[3]});
                    report["plots"] = {{"use_buttons", buttons}};
                }
                nlohmann::json lights = nlohmann::json::array();
                for (const Light& l : demo.scene.lights)
                    lights.push_back({{"attenuation", {l.attenuation.constant, l.attenuation.linear, l.attenuation.quadratic}}});
                report["lights"] = lights;
                if (demo.shown.count("export")) {
                    const auto& b = demo.exporting.copy_button;
                    report["export"] = {{"copy_button", {b[0], b[1], b[2], b[3]}},
                                        {"last_copied", demo.exporting.last_copied}};
                    if (demo.exporting.last_copied != last_copied) {
                        // Only after a Copy: with no owner, reading the X clipboard waits for a timeout.
                        const char* text = glfwGetClipboardString(window);
                        clipboard = text != nullptr ? text : "";
                        last_copied = demo.exporting.last_copied;
                    }
                    report["clipboard"] = clipboard;
                }
                writeReport(report_path, report, last_report);
            }
            if (frames > 0 && frame == frames - 1 && !screenshot.empty()) {
                try {
                    writePng(shadelab::app::readBackBuffer(fb_w, fb_h), screenshot);
                    std::cout << "wrote " << screenshot << "\n";
                } catch (const std::exception& e) {
                    std::cerr << e.what() << "\n";
                    status = 1;
                }
            }
            glfwSwapBuffers(window);
        }

        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return status;
}
