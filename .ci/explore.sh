#!/usr/bin/env bash
# The README's first command: install what is missing, build, and run the main job — the explorer
# window on the built-in default scene (or the preset given as $1). Without a display the explorer says
# so and renders the scene headlessly instead, printing where the PNG went.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
bash .ci/build.sh default
exec ./build/default/app/shadelab "$@"
