// main_loop.h — the explorer's main loop state (ExplorerApp::run, main_loop.cpp): which frames are
// still to draw, the frame times for the status line, and the idle precompiles.
//
// Frames are drawn only when something happened — input, a resize, a changed Scene — and the loop
// otherwise sleeps in glfwWaitEvents, so an idle explorer uses no CPU. While idle it builds, one
// program per turn, the shader variants next to the scene's (Renderer::precompile).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <deque>
#include <vector>

namespace shadelab::app {

// Frame and scene-draw times in milliseconds: the last kWindow for the status line, and all of them
// for the scripted runs' summary.
class FrameTimes {
public:
    static constexpr std::size_t kWindow = 60;
    void add(double ms);
    double recentMedian() const;
    double overallMedian() const;

private:
    std::deque<double> recent_;
    std::vector<double> all_;
};

// The median of `values` (0 for none): the frame that compiles a new shader variant would dominate a
// mean for a minute.
double median(std::vector<double> values);

// Whether tick() may block waiting for events. The browser calls tick() once per animation frame
// (emscripten_set_main_loop) and must get control back at once, so there the loop only polls.
#if defined(__EMSCRIPTEN__)
inline constexpr bool kTickMayWait = false;
#else
inline constexpr bool kTickMayWait = true;
#endif

struct FrameLoop {
    int frames_pending = 0;
    int frames_drawn = 0;
    bool precompile_pending = false;  // a frame was drawn since the neighbours were last all built
    int programs_built_ahead = 0;     // by precompiles while idle, since start-up
    int exit_status = 0;
    std::chrono::steady_clock::time_point last_frame;  // when tick() last drew a frame
    FrameTimes frame_ms;
    FrameTimes scene_ms;

    void request(int count) { frames_pending = std::max(frames_pending, count); }
};

}  // namespace shadelab::app
