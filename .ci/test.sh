#!/usr/bin/env bash
# The README's second command: install what is missing, build, and run the whole test suite:
#   1. the default build and every CTest tier (cpu, gl, window under Xvfb, stress);
#   2. the benchmark's quick grid (it checks that the benchmark runs; its timings are not asserted);
#   3. the gl and stress tiers on each headless backend, EGL and OSMesa, and a build without OSMesa
#      (.ci/backends.sh);
#   4. the Debian package, extracted and run without the source tree (.ci/package.sh);
#   5. the libFuzzer preset target for FUZZ_SECONDS (default 60) over the examples and the regression
#      corpus (.ci/fuzz.sh);
#   6. the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer (.ci/sanitizers.sh).
# Every step runs even when an earlier one fails, so one CI log shows everything; the exit status is
# non-zero if any failed. About 30 min on 2 cores (docs/testing.md); SHADELAB_QUICK=1 stops after 1-2.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
bash .ci/build.sh default
./build/default/app/shadelab-bench grid --quick --csv build/default/bench-quick.csv
status=0
ctest --preset default || status=$?
if [[ -z ${SHADELAB_QUICK:-} ]]; then
    bash .ci/backends.sh || status=$?
    bash .ci/package.sh || status=$?
    bash .ci/fuzz.sh || status=$?
    bash .ci/sanitizers.sh || status=$?
fi
if ((status != 0)); then echo "test.sh: FAILED (see the steps above)" >&2; fi
exit "$status"
