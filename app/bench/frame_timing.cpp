// frame_timing.cpp — per-frame steady-clock timing to glFinish (see frame_timing.h for why).
#include "bench/frame_timing.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>

namespace shadelab::bench {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double timeOneFrame(Renderer& renderer, const Contender& contender, int width, int height) {
    renderer.options() = contender.options;
    const auto start = Clock::now();
    renderer.renderOffscreen(contender.scene, width, height);
    return msSince(start);
}

// Nearest-rank quantile of sorted values.
double quantile(const std::vector<double>& sorted, double q) {
    const auto index = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
    return sorted[std::min(index, sorted.size() - 1)];
}

FrameTiming summarise(std::vector<double> ms, double first_ms) {
    FrameTiming timing;
    timing.frame_ms = ms;
    std::sort(ms.begin(), ms.end());
    timing.first_ms = first_ms;
    timing.frames = static_cast<int>(ms.size());
    timing.median_ms = quantile(ms, 0.5);
    timing.p25_ms = quantile(ms, 0.25);
    timing.p75_ms = quantile(ms, 0.75);
    return timing;
}

}  // namespace

FrameTiming timeFrames(Renderer& renderer, const Contender& contender, int width, int height, const TimingPlan& plan) {
    return timeInterleaved(renderer, {contender}, width, height, plan).front();
}

std::vector<FrameTiming> timeInterleaved(Renderer& renderer, const std::vector<Contender>& contenders, int width,
                                         int height, const TimingPlan& plan) {
    const RenderOptions saved = renderer.options();
    std::vector<double> first(contenders.size());
    for (std::size_t i = 0; i < contenders.size(); ++i) first[i] = timeOneFrame(renderer, contenders[i], width, height);
    for (int round = 0; round < plan.warmup; ++round)
        for (const Contender& c : contenders) timeOneFrame(renderer, c, width, height);
    std::vector<std::vector<double>> ms(contenders.size());
    const auto start = Clock::now();
    for (int round = 0; round < plan.max_frames; ++round) {
        const bool enough_frames = round >= plan.min_frames;
        const bool enough_time = msSince(start) >= 1000.0 * plan.min_seconds;
        if (enough_frames && enough_time) break;
        for (std::size_t i = 0; i < contenders.size(); ++i)
            ms[i].push_back(timeOneFrame(renderer, contenders[i], width, height));
    }
    renderer.options() = saved;
    std::vector<FrameTiming> result;
    for (std::size_t i = 0; i < contenders.size(); ++i) result.push_back(summarise(std::move(ms[i]), first[i]));
    return result;
}

double pairedRatio(const FrameTiming& a, const FrameTiming& b) {
    std::vector<double> ratios;
    for (std::size_t i = 0; i < a.frame_ms.size() && i < b.frame_ms.size(); ++i)
        if (b.frame_ms[i] > 0.0) ratios.push_back(a.frame_ms[i] / b.frame_ms[i]);
    if (ratios.empty()) return a.median_ms / b.median_ms;
    std::sort(ratios.begin(), ratios.end());
    return quantile(ratios, 0.5);
}

std::string llvmpipeThreadsNote() {
    const char* threads = std::getenv("LP_NUM_THREADS");
    return threads ? std::string("LP_NUM_THREADS=") + threads
                   : std::string("LP_NUM_THREADS unset (llvmpipe: one thread per CPU)");
}

}  // namespace shadelab::bench
