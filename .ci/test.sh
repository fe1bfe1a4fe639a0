#!/usr/bin/env bash
# The README's second command: install what is missing, build, and run the whole test suite:
#   1. the default build and every CTest tier (cpu, gl, window under Xvfb, stress);
#   2. the benchmark's quick grid (it checks that the benchmark runs; its timings are not asserted);
#   3. the gl and stress tiers on each headless backend, EGL and OSMesa, and a build without OSMesa
#      (.ci/backends.sh);
#   4. the Debian package, extracted and run without the source tree (.ci/package.sh);
#   5. the libFuzzer preset target for FUZZ_SECONDS (default 60) over the examples and the regression
#      corpus (.ci/fuzz.sh);
#   6. the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer (.ci/sanitizers.sh);
#   then, after 1-2 and with SHADELAB_QUICK too: the web site (cmake --preset web, .ci/web.sh
#      --build-only) and its tests in headless Chromium (tests/web/run.sh, docs/web.md);
#   7. Debian 13 in a fresh debootstrap'd system (.ci/debian13.sh): the README's first command, a full
#      build, the cpu, gl, window and stress tiers, and the .deb installed with apt. Its system is made
#      and its packages installed in the background while steps 1-6 run (that part waits on the
#      network, not the processor), and the folder is removed on every exit.
# Every step runs even when an earlier one fails, so one CI log shows everything; the exit status is
# non-zero if any failed. About 30 min on 2 cores (docs/testing.md); SHADELAB_QUICK=1 stops after 1-2,
# SHADELAB_SKIP_DEBIAN13=1 leaves step 7 out (it needs root and Debian's archive); on Debian 13 itself
# step 7 is left out, as steps 1-6 already run there.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh

debian13=""
codename=$(. /etc/os-release 2>/dev/null && echo "${VERSION_CODENAME:-}")
if [[ $codename == trixie ]]; then
    echo "test.sh: this system is Debian 13 already: the Debian 13 step (.ci/debian13.sh) is left out"
elif [[ -z ${SHADELAB_QUICK:-} && -z ${SHADELAB_SKIP_DEBIAN13:-} ]]; then
    debian13=$(mktemp -d /tmp/shadelab-debian13.XXXXXX)
    prepare_log=$debian13.prepare.log
    bash .ci/debian13.sh prepare "$debian13" >"$prepare_log" 2>&1 &
    prepare_pid=$!
    cleanup() {
        if kill -0 "$prepare_pid" 2>/dev/null; then kill "$prepare_pid"; fi
        wait "$prepare_pid" 2>/dev/null || true
        bash .ci/debian13.sh remove "$debian13"
        rm -f "$prepare_log"
    }
    trap cleanup EXIT
fi

bash .ci/build.sh default
./build/default/app/shadelab-bench grid --quick --csv build/default/bench-quick.csv
status=0
ctest --preset default || status=$?
echo "== test.sh: the web site and its browser tests"
web_start=$SECONDS
{ bash .ci/web.sh --build-only && bash tests/web/run.sh build/default build/web/screenshots; } || status=$?
echo "test.sh: web step took $((SECONDS - web_start)) s"
if [[ -z ${SHADELAB_QUICK:-} ]]; then
    bash .ci/backends.sh || status=$?
    bash .ci/package.sh || status=$?
    bash .ci/fuzz.sh || status=$?
    bash .ci/sanitizers.sh || status=$?
fi
if [[ -n $debian13 ]]; then
    echo "== test.sh: Debian 13 (its system was prepared in the background)"
    prepared=0
    wait "$prepare_pid" && prepared=1
    if ((prepared)); then
        grep -E '^(debian13|install-deps):' "$prepare_log"  # not dpkg's lines
        bash .ci/debian13.sh test "$debian13" || status=$?
    else
        tail -n 40 "$prepare_log"
        echo "test.sh: preparing Debian 13 failed (above)" >&2
        status=1
    fi
fi
if ((status != 0)); then echo "test.sh: FAILED (see the steps above)" >&2; fi
exit "$status"
