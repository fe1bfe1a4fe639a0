#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer: configures and
# builds the "asan" preset (clang, -fsanitize=address,undefined, UB aborts: -fno-sanitize-recover) and
# runs every CTest test with it (ctest --preset asan). Prints how long the build and the tests took.
#
# Leaks: Mesa (llvmpipe, LLVM, OSMesa) is not instrumented, and it keeps some allocations until the
# process exits on purpose (its screen, compiler and JIT caches). LeakSanitizer reports those as leaks;
# tests/lsan.supp suppresses reports whose stacks lie inside Mesa, LLVM and the GL dispatch libraries
# only, never ones in shadelab's code (each entry is explained there). UBSan needs no suppressions.
#
# The window tier (label `window`) runs too, as a second pass with leak detection off (ASan's memory
# errors and UBSan still abort the explorer there). The X11 GL stack (glvnd, libGLX_mesa, the DRI
# driver) leaves some 5 KB of strdup'd strings at exit from a driver it has already unloaded, so
# LeakSanitizer sees an "<unknown module>" stack that no suppression can name. Every other tier,
# which includes the explorer's logic (label `app`) and all of core/, keeps leak detection on.
# (Before the app built ImGui's OpenGL3 backend against libOpenGL, app/imgui_backend_gl.h, UBSan also
# stopped the explorer at start-up on the 1.86 loader's table overflow, ocornut/imgui#4830.)
# SANITIZER_SKIP_WINDOW=1 leaves the window pass out (e.g. on a machine without Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash .ci/build.sh asan
built=$(date +%s)
# The test preset sets ASAN_OPTIONS and UBSAN_OPTIONS; LSAN_OPTIONS is ours.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
status=0
# Leak detection runs on OSMesa. On EGL, glvnd unloads the Mesa vendor library before LeakSanitizer
# looks, so what the driver keeps until exit shows as "<unknown module>" stacks that no suppression
# can name; the GL tiers therefore run a second time on EGL with ASan and UBSan but without leak
# detection (GlBackends.*, which make EGL contexts on purpose, run only there). shadelab's own code is
# the same on both backends but for the context.
SHADELAB_GL_BACKEND=osmesa ctest --preset asan -LE window -E '^GlBackends[.]' || status=$?
ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 SHADELAB_GL_BACKEND=egl \
    ctest --test-dir build/asan -L 'gl|stress' -j2 --output-on-failure || status=$?
if [[ -z ${SANITIZER_SKIP_WINDOW:-} ]]; then
    # Not through the preset, whose environment would set ASAN_OPTIONS back to detect_leaks=1.
    ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
        ctest --test-dir build/asan -L window -j2 --output-on-failure || status=$?
fi
done_at=$(date +%s)
echo "sanitizers: build $((built - start)) s, tests $((done_at - built)) s, total $((done_at - start)) s"
exit "$status"
