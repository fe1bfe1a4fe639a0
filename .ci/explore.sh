#!/usr/bin/env bash
# The README's first command: install what is missing, build what the main job needs (the explorer and
# the headless renderer its no-display fallback runs; not the tests or the benchmark, which
# .ci/test.sh builds), and run it — the explorer window on the built-in default scene (or the preset
# given as $1). Without a display the explorer says so and renders the scene headlessly instead,
# printing where the PNG went.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j"$(nproc)" --target shadelab shadelab-render
exec ./build/default/app/shadelab "$@"
