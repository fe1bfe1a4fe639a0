// frame_timing.h — how shadelab-bench times a frame on llvmpipe.
//
// Every frame is timed on its own with a steady clock, from the start of the render to glFinish
// (Renderer::renderOffscreen ends with it; no read-back is timed). llvmpipe's GL_TIME_ELAPSED queries
// are wrong (each tile overwrites the timestamps), and queuing N frames before one glFinish lets
// llvmpipe drop draws that a later clear covers. The first frame of a new program pays its compile and
// llvmpipe's JIT, so warm-up frames are excluded and reported apart.
#pragma once

#include "shadelab/renderer.h"
#include "shadelab/scene.h"

#include <string>
#include <vector>

namespace shadelab::bench {

// How many frames to time: at least min_frames and min_seconds (whichever takes longer), at most
// max_frames, after `warmup` untimed frames.
struct TimingPlan {
    int min_frames = 15;
    double min_seconds = 0.3;
    int max_frames = 400;
    int warmup = 2;
};

struct FrameTiming {
    double median_ms = 0.0;
    double p25_ms = 0.0;    // quartiles of the timed frames: their spread shows the machine's noise
    double p75_ms = 0.0;
    double first_ms = 0.0;  // the first frame (compile + link + JIT when the program was new)
    int frames = 0;         // timed frames
    std::vector<double> frame_ms;  // every timed frame, in the order they ran
};

// One configuration to time: a scene and the renderer options to draw it with.
struct Contender {
    Scene scene;
    RenderOptions options;
};

// Times `contender` on its own at width x height.
FrameTiming timeFrames(Renderer& renderer, const Contender& contender, int width, int height,
                       const TimingPlan& plan = {});

// Times several contenders frame by frame in turn (A B C A B C ...), so that a change in the machine's
// load during the run hits all of them alike: the ratios of their medians are what the targets
// compare. The plan applies to each contender (min_seconds to the whole run).
std::vector<FrameTiming> timeInterleaved(Renderer& renderer, const std::vector<Contender>& contenders, int width,
                                         int height, const TimingPlan& plan = {});

// The median over rounds of a.frame_ms[i] / b.frame_ms[i], for two contenders of one timeInterleaved
// call: each ratio compares frames that ran next to each other, so a burst of load from another
// process distorts only the rounds it hits, not the ratio of two medians taken over different moments.
double pairedRatio(const FrameTiming& a, const FrameTiming& b);

// "LP_NUM_THREADS=<value>" or "LP_NUM_THREADS unset (llvmpipe: one thread per CPU)".
std::string llvmpipeThreadsNote();

}  // namespace shadelab::bench
