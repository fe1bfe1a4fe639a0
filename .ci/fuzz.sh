#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, "fuzz" preset) and runs the preset fuzzer for a fixed time
# (FUZZ_SECONDS, default 60), seeded with the examples and the regression corpus. A crash leaves its
# input in build/fuzz/findings/; copy it into tests/fuzz/corpus_regressions/ with the fix.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-60}
bash .ci/build.sh fuzz
work=build/fuzz/corpus
mkdir -p "$work" build/fuzz/findings
cp examples/*.json tests/fuzz/corpus_regressions/* "$work"/ 2>/dev/null || true
./build/fuzz/tests/fuzz/shadelab_fuzz_preset "$work" -max_total_time="$seconds" -max_len=8192 \
    -artifact_prefix=build/fuzz/findings/ -print_final_stats=1 2>&1 | tail -n 25
