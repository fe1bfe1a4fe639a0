#!/usr/bin/env bash
# The web tests (tests/web/web_test.mjs) against build/web/site/: renders every example with the
# desktop shadelab-render --backend egl at 320x240 as the references, serves the site on 127.0.0.1
# (a free port; the server is stopped by its PID on every exit) and runs the browser tests.
#   tests/web/run.sh [DESKTOP_BUILD_DIR]   (default build/default)
set -euo pipefail
cd "$(dirname "$0")/../.."
desktop=${1:-build/default}
work=$(mktemp -d /tmp/shadelab-web-test.XXXXXX)
server=""
cleanup() {
    if [[ -n $server ]]; then kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; fi
    rm -rf "$work"
}
trap cleanup EXIT
mkdir -p "$work/ref"
while IFS= read -r preset; do
    name=${preset#examples/}
    name=${name%.json}
    # The lecture's and the challenges' own lists are not presets.
    if [[ $name == lecture/lecture || $name == challenges/challenges ]]; then continue; fi
    "$desktop/app/shadelab-render" --backend egl --size 320x240 "$preset" -o "$work/ref/${name//\//__}.png" >/dev/null
done < <(find examples -name '*.json' -not -path '*/models/*' | sort)
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
python3 -m http.server --bind 127.0.0.1 --directory build/web/site "$port" >"$work/server.log" 2>&1 &
server=$!
# Wait for the server to answer rather than for a fixed time.
for _ in $(seq 1 100); do
    if python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/')" 2>/dev/null; then break; fi
    sleep 0.1
done
node tests/web/web_test.mjs "http://127.0.0.1:$port" "$work/ref"
