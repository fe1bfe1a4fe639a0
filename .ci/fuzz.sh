#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, "fuzz" preset: ASan + UBSan + coverage) and runs the preset
# fuzzer for a fixed time (FUZZ_SECONDS, default 60), seeded with examples/*.json and the regression
# corpus tests/fuzz/corpus_regressions/, with the schema's keys as a dictionary (tests/fuzz/preset.dict). UBSan reports abort the run (halt_on_error), so libFuzzer sees
# them as crashes. A crash leaves its input in build/fuzz/findings/ and fails this script: copy the
# input into tests/fuzz/corpus_regressions/ (tests/fuzz/test_fuzz_regressions.cpp replays it on every CI
# run) together with the fix.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-60}
bash .ci/build.sh fuzz
work=build/fuzz/corpus
findings=build/fuzz/findings
mkdir -p "$work" "$findings"
cp examples/*.json "$work"/
cp tests/fuzz/corpus_regressions/* "$work"/ 2>/dev/null || true  # empty folder: nothing to copy
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
echo "fuzz: running shadelab_fuzz_preset for ${seconds} s (corpus $work, findings in $findings)"
status=0
./build/fuzz/tests/fuzz/shadelab_fuzz_preset "$work" -dict=tests/fuzz/preset.dict -max_total_time="$seconds" \
    -max_len=8192 -timeout=10 \
    -rss_limit_mb=2048 -artifact_prefix="$findings"/ -print_final_stats=1 >build/fuzz/last-run.log 2>&1 || status=$?
tail -n 25 build/fuzz/last-run.log
if ((status != 0)); then
    echo "fuzz: FAILED (exit $status); inputs in $findings/ — add them to tests/fuzz/corpus_regressions/ with the fix" >&2
    exit "$status"
fi
echo "fuzz: clean; $(grep -o 'stat::number_of_executed_units: *[0-9]*' build/fuzz/last-run.log | grep -o '[0-9]*$') executions"
