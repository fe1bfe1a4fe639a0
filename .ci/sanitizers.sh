#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (issue 5): configures and
# builds the "asan" preset (clang, -fsanitize=address,undefined, UB aborts: -fno-sanitize-recover) and
# runs every CTest test with it (ctest --preset asan). Prints how long the build and the tests took.
#
# Leaks: Mesa (llvmpipe, LLVM, OSMesa) is not instrumented, and it keeps some allocations until the
# process exits on purpose (its screen, compiler and JIT caches). LeakSanitizer reports those as leaks;
# tests/lsan.supp suppresses reports whose stacks lie inside Mesa, LLVM and the GL dispatch libraries
# only, never ones in shadelab's code (each entry is explained there). UBSan needs no suppressions.
#
# The window tier (label `window`) is left out here by default: the explorer compiles Dear ImGui 1.86's
# OpenGL backend from the Debian package, whose embedded GL loader writes one function pointer past
# its table (imgui_impl_opengl3_loader.h:751, `imgl3wProcs.ptr[53]` filled from 54 names; upstream
# ocornut/imgui#4830, fixed in 1.87). UBSan aborts the explorer on it before the first frame, so every
# window test fails on third-party code. The explorer's logic still runs here (label `app`, cpu tier).
# Once the app builds the backend with IMGUI_IMPL_OPENGL_LOADER_CUSTOM (GL prototypes from glvnd
# instead of the loader), run them too: SANITIZER_EXCLUDE_LABELS= bash .ci/sanitizers.sh
# SANITIZER_EXCLUDE_LABELS is a CTest label regex (-LE); empty runs every tier.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash .ci/build.sh asan
built=$(date +%s)
# The test preset sets ASAN_OPTIONS and UBSAN_OPTIONS; LSAN_OPTIONS is ours.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
exclude=()
labels=${SANITIZER_EXCLUDE_LABELS-window}
if [[ -n $labels ]]; then exclude=(-LE "$labels"); fi
status=0
ctest --preset asan "${exclude[@]}" || status=$?
done_at=$(date +%s)
echo "sanitizers: build $((built - start)) s, tests $((done_at - built)) s, total $((done_at - start)) s"
exit "$status"
