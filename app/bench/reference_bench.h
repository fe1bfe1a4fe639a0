// reference_bench.h — `shadelab-bench reference`: Google Benchmark microbenchmarks of the double
// CPU reference, evaluations per second (items_per_second) for each light kind and lighting model.
#pragma once

namespace shadelab::bench {

// argv[0] is the program name; the rest are Google Benchmark flags (--benchmark_filter=..., ...).
int runReferenceBenchmarks(int argc, char** argv);

}  // namespace shadelab::bench
