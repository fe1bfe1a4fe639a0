// texture_target.h — the texture target of `shadelab-bench targets` (docs/performance.md): a textured
// Phong frame against the same frame untextured, 800x600, as a ratio measured in one run.
#pragma once

#include "bench/frame_timing.h"
#include "shadelab/renderer.h"

namespace shadelab::bench {

struct TextureTiming {
    Filter default_filter = Filter::Trilinear;  // the renderer's filter for maps that name none
    double textured_ms = 0.0;    // median frame, diffuse + specular maps that name no filter (the default)
    double untextured_ms = 0.0;  // median frame, the same scene without maps
    double ratio = 0.0;          // pairedRatio(textured, untextured): the target
    // Not the target: the same maps naming trilinear at RenderOptions::max_anisotropy 16 (a GPU's
    // default), with its ratio to the untextured frame, in the same interleaved run.
    double trilinear16_ms = 0.0;
    double trilinear16_ratio = 0.0;
    // Not the target: the same maps naming each filter, trilinear at anisotropy 4 and 1 (off).
    double linear_ms = 0.0;
    double nearest_ms = 0.0;
    double anisotropy4_ms = 0.0;
    double anisotropy1_ms = 0.0;
};

// The grid's sphere (Phong shading, one attenuated Blinn-Phong light) with a 256x256 diffuse and
// specular map (benchTextureFile, bench_grid.h).
TextureTiming measureTexturedPhong(Renderer& renderer, const TimingPlan& plan);

}  // namespace shadelab::bench
