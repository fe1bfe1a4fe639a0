#!/usr/bin/env bash
# The explorer in the browser (docs/web.md): installs what is missing, fetches Dear ImGui's and
# giflib's sources from Debian, builds the desktop shadelab-render (the start page's thumbnails are
# rendered with it: the web preset's SHADELAB_HOST_RENDER), builds the static site into
# build/web/site/ and serves it on 127.0.0.1 only, until Ctrl+C. PORT (default 8080) picks the port.
# With --build-only it stops after the build (the test step, .ci/test.sh, serves the site itself).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
bash .ci/fetch-web-sources.sh
cmake --preset default >/dev/null
cmake --build --preset default --target shadelab-render -j"${JOBS:-2}"
export NODE_PATH=/usr/share/nodejs
cmake --preset web >/dev/null
cmake --build --preset web -j"${JOBS:-2}"
if [[ ${1:-} == --build-only ]]; then exit 0; fi
port=${PORT:-8080}
python3 -m http.server --bind 127.0.0.1 --directory build/web/site "$port" >/dev/null 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true' EXIT
echo "web.sh: shadelab's start page is at http://127.0.0.1:$port/ (embed: http://127.0.0.1:$port/?preset=gold-sphere&ui=0&size=320x240); Ctrl+C stops"
wait "$server"
