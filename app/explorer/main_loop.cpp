// The explorer's main loop (main_loop.h): when to draw a frame, when to sleep, and what to build
// while idle.
#include "explorer_app.h"
#include "main_loop.h"
#include "platform_files.h"

#include "imgui_compat.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <exception>

namespace shadelab::app {

void FrameTimes::add(double ms) {
    recent_.push_back(ms);
    if (recent_.size() > kWindow) recent_.pop_front();
    all_.push_back(ms);
}

double FrameTimes::recentMedian() const { return median({recent_.begin(), recent_.end()}); }
double FrameTimes::overallMedian() const { return median(all_); }

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void ExplorerApp::precompileWhileIdle() {
    try {
        const PrecompileStats built = renderer_.precompile({scene_, resolvedObjects()}, 1);
        loop_.programs_built_ahead += built.compiled;
        loop_.precompile_pending = built.remaining > 0 && built.compiled > 0;
        if (built.compiled > 0 && !loop_.precompile_pending) requestFrames(1);  // show the count in the status line
    } catch (const std::exception&) {
        // An invalid scene: draw() reports it when the frame is drawn; nothing to build ahead.
        loop_.precompile_pending = false;
    }
}

namespace {

// Sleeps until the next event (at most `timeout_s` seconds, < 0: no limit) where the loop may block;
// in the browser, which calls tick() once per animation frame, it only takes the events there are.
void waitEvents(double timeout_s) {
    if (!kTickMayWait) {
        glfwPollEvents();
    } else if (timeout_s < 0.0) {
        glfwWaitEvents();
    } else {
        glfwWaitEventsTimeout(timeout_s);
    }
}

}  // namespace

void ExplorerApp::start() { requestFrames(kFramesAfterInput); }

bool ExplorerApp::tick() {
    GLFWwindow* handle = window_.handle();
    const bool scripted = options_.frames > 0;
    if (glfwWindowShouldClose(handle)) return false;
    // ImGui applies queued input one change per frame: a burst of typed text needs a frame each.
    if (loop_.frames_pending == 0 && imgui_compat::inputEventsPending()) requestFrames(1);
    if (scripted || loop_.frames_pending > 0) {
        glfwPollEvents();
    } else if (instruments_.idlePending(InstrumentContext{scene_, renderer_, resolvedObjects()})) {
        // Idle with an instrument's work to do (the selection's outline out of date: its id image),
        // done now, after the frames input asked for, so a key pressed meanwhile waits for one
        // render, not a frame.
        glfwPollEvents();
        if (loop_.frames_pending == 0 && !glfwWindowShouldClose(handle) &&
            instruments_.idleWork(InstrumentContext{scene_, renderer_, resolvedObjects()}))
            requestFrames(1);
    } else if (loop_.precompile_pending) {
        // Idle, with programs still to build ahead: one per turn, then look at the events again,
        // so input waits at most one compile (~15 ms on llvmpipe). Scripted runs skip this: their
        // frame times would include the compiles.
        glfwPollEvents();
        if (loop_.frames_pending == 0 && !glfwWindowShouldClose(handle)) precompileWhileIdle();
    } else if (const auto interval = instruments_.pollInterval()) {
        // An instrument watches files (the live shaders): wake a few times a second to look at them.
        waitEvents(std::chrono::duration<double>(*interval).count());
    } else if (ImGui::GetIO().WantTextInput) {
        // Keep the text cursor blinking, at two frames a second. The browser ticks at its display's
        // rate without waiting, so there the half second is counted from the last frame.
        waitEvents(0.5);
        if (kTickMayWait || std::chrono::steady_clock::now() - loop_.last_frame >= std::chrono::milliseconds(500))
            requestFrames(1);
    } else {
        waitEvents(-1.0);  // idle: sleep until the next event
    }
    if (glfwWindowShouldClose(handle)) return false;
    if (std::vector<std::filesystem::path> chosen = platform_files::takeChosenFiles(); !chosen.empty()) {
        filesDropped(chosen);
        requestFrames(kFramesAfterInput);
    }
    for (const std::string& link : platform_files::takeOpenedLinks()) openLink(link);
    if (instruments_.poll(renderer_)) requestFrames(kFramesAfterInput);
    if (!scripted && loop_.frames_pending == 0) return true;
    if (loop_.frames_pending > 0) --loop_.frames_pending;
    loop_.last_frame = std::chrono::steady_clock::now();
    frame();
    return !(scripted && loop_.frames_drawn >= options_.frames);
}

int ExplorerApp::finish() {
    if (options_.frames > 0) {
        // The first frames compile shader variants; the median is the steady state.
        std::printf("shadelab: %d frames, median frame %.2f ms, median scene draw %.2f ms (%s)\n", loop_.frames_drawn,
                    loop_.frame_ms.overallMedian(), loop_.scene_ms.overallMedian(), status_.gl_renderer.c_str());
        for (const std::string& line : instruments_.reports(scene_)) std::printf("shadelab: %s\n", line.c_str());
    }
    return loop_.exit_status;
}

int ExplorerApp::run() {
    start();
    while (tick()) {
    }
    return finish();
}

}  // namespace shadelab::app
