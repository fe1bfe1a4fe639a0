#!/usr/bin/env bash
# The README's second command: install what is missing, build, and run the whole test suite:
#   1. the default build and every CTest tier (cpu, gl, window under Xvfb, stress);
#   2. the benchmark's quick grid (it checks that the benchmark runs; its timings are not asserted).
# The sanitizer build (.ci/sanitizers.sh) and the fuzzer's short run (.ci/fuzz.sh) are separate
# commands for now: see docs/testing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
bash .ci/build.sh default
./build/default/app/shadelab-bench grid --quick --csv build/default/bench-quick.csv
ctest --preset default
