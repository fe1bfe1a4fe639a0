// targets.h — `shadelab-bench targets`: the ratio targets of docs/performance.md, measured as ratios in one run.
//
//   1. one point light, no attenuation, k_s = 0: the specialised program >= 3x faster than the generic
//   2. 64 point lights of which 4 can reach the object: within 1.2x of the scene holding only those 4
//   3. Phong shading, 1 light, 800x600: within 2x of the same geometry in constant colour (the floor)
//   4. a program-cache hit compiles nothing; the first use of a new key is measured (and how much of
//      it Renderer::precompile takes off the first frame)
// The contenders of each ratio are timed frame by frame in turn (timeInterleaved), so load from other
// processes on the machine hits both alike; `repeats` runs the whole set again and reports the range.
#pragma once

namespace shadelab::bench {

// Renders with the GL context current on the calling thread. Returns 0 when every target is met by
// the median over the repeats, 3 otherwise.
int runTargets(int width, int height, int repeats);

}  // namespace shadelab::bench
