// grid_run.h — `shadelab-bench grid`: time and error of every configuration of a grid.
#pragma once

#include "bench/bench_grid.h"
#include "bench/frame_timing.h"
#include "bench/image_metrics.h"

#include <string>
#include <vector>

namespace shadelab::bench {

struct GridResult {
    GridConfig config;
    FrameTiming timing;
    ImageMetrics error;   // against the analytic truth image (exact pow, every light)
    std::string variant;  // the program drawn (DrawStats::variant)
    int lights_drawn = 0;
    // On its scene's Pareto front: no configuration with the same lighting model and lights is at least
    // as fast and as accurate (RMSE), and better in one.
    bool pareto = false;
};

// Marks the Pareto fronts of time per frame against RMSE, one per scene (lighting model, lights).
void markParetoFront(std::vector<GridResult>& results);

// Renders every configuration of `grid` at width x height, `passes` times over (the lowest median time
// of each configuration is kept: load from other processes only adds time), prints one table row per
// configuration during the last pass, then the Pareto fronts and the summary tables, and writes
// `csv_path` when given (columns in docs/performance.md). Returns the process exit code. Like
// writeComparisonImage and runTargets, it renders with the GL context current on the calling thread.
int runGrid(const std::vector<GridConfig>& grid, const std::string& grid_name, int width, int height, int passes,
            const std::string& csv_path);

// `shadelab-bench images`: one PNG with three panels side by side — the GL render, the truth image and
// |GL - truth| scaled by `error_gain` (coverage that differs is magenta) — to check by eye that the
// truth is aligned with the render.
int writeComparisonImage(const GridConfig& config, int width, int height, double error_gain,
                         const std::string& png_path);

}  // namespace shadelab::bench
