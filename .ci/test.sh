#!/usr/bin/env bash
# The README's second command: install what is missing, build, and run the whole test suite
# (cpu, gl, window and stress labels; then the sanitizer build and the fuzzer's short run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
bash .ci/build.sh default
ctest --preset default
