#!/usr/bin/env bash
# The headless tiers on each GL backend (docs/testing.md):
#   1. on build/default (built first if it is not): the gl and stress tiers with
#      SHADELAB_GL_BACKEND=egl and again with =osmesa; the benchmark's quick grid with --backend egl; a
#      contact sheet rendered with each backend (and whether the two PNGs are identical);
#   2. the egl-only preset (no OSMesa, as on Mesa >= 25.1): configure, build only what the GL and
#      stress tiers run, and run them.
# Every step runs even when an earlier one fails, so one log shows everything; the exit status is
# non-zero if any failed. Each step prints its time.
set -uo pipefail
cd "$(dirname "$0")/.."

failed=()
step() {
    local name=$1
    shift
    local start=$SECONDS
    echo "== backends.sh: $name"
    if "$@"; then
        echo "== backends.sh: $name: ok ($((SECONDS - start)) s)"
    else
        echo "== backends.sh: $name: FAILED ($((SECONDS - start)) s)"
        failed+=("$name")
    fi
}

tiers() {  # BACKEND BUILD_PRESET
    SHADELAB_GL_BACKEND=$1 ctest --preset "$2" -L 'gl|stress'
}

sheet() {  # BACKEND
    ./build/default/app/shadelab-render examples/gold-sphere.json --backend "$1" --size 160x120 \
        --sweep material.shininess=5,20,80 --sweep model=phong,blinn-phong -o "build/default/sheet-$1.png"
}

same_sheets() {
    if cmp -s build/default/sheet-egl.png build/default/sheet-osmesa.png; then
        echo "backends.sh: the EGL and OSMesa contact sheets are identical"
    else
        # Not a failure by itself: the gl tier's GlBackends test holds the two within 1/255.
        echo "backends.sh: the EGL and OSMesa contact sheets differ (GlBackends.EveryExampleRendersTheSameOnEglAndOsMesa bounds the difference)"
    fi
}

# Only what the gl and stress tiers run (the explorer and the cpu tier are not needed there).
egl_only_targets=(shadelab-render shadelab_gl_tests shadelab_backend_tests shadelab_instrument_gl_tests
                  shadelab_gl_perf_tests shadelab_stress_tests shadelab_stress_gpu_tests)
build_egl_only() {
    cmake --preset egl-only >/dev/null && cmake --build --preset egl-only -j"$(nproc)" --target "${egl_only_targets[@]}"
}

total=$SECONDS
if [[ ! -x build/default/app/shadelab-render ]]; then step "build default" bash .ci/build.sh default; fi
step "default: gl + stress on EGL" tiers egl default
step "default: gl + stress on OSMesa" tiers osmesa default
step "default: bench quick grid on EGL" ./build/default/app/shadelab-bench grid --quick --backend egl \
    --csv build/default/bench-quick-egl.csv
step "default: contact sheet on EGL" sheet egl
step "default: contact sheet on OSMesa" sheet osmesa
same_sheets
step "egl-only: configure + build" build_egl_only
step "egl-only: gl + stress" tiers auto egl-only

echo "backends.sh: $((SECONDS - total)) s in all"
if ((${#failed[@]} > 0)); then
    echo "backends.sh: FAILED: ${failed[*]}" >&2
    exit 1
fi
echo "backends.sh: every step passed"
