#!/usr/bin/env bash
# The web tests against build/web/site/, in headless Chromium: renders every example with the
# desktop shadelab-render --backend egl at 320x240 as the references, serves the site on 127.0.0.1
# (a free port; the server is stopped by its PID on every exit), and runs
#   web_test.mjs       every example against its reference, embed mode, bad parameters, and the link
#                      reader's damaged links pasted into an open page;
#   touch_test.mjs     an emulated tablet: orbit, pinch, tap, long press, the panel by touch, the wheel;
#   interact_test.mjs  slider, undo and redo, Save and Open, random input, screenshots; then the
#                      downloaded preset is rendered with the desktop shadelab-render and compared
#                      with the page's picture of it, within web_test's bound;
#   start_page_test.mjs  the start page: every step, challenge and example with its thumbnail, the
#                      links followed, bad steps and challenges, its screenshots.
#   tests/web/run.sh [DESKTOP_BUILD_DIR [SCREENSHOT_DIR]]   (defaults: build/default, docs/screenshots)
set -euo pipefail
cd "$(dirname "$0")/../.."
desktop=${1:-build/default}
shots=${2:-docs/screenshots}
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
    # Its link (File > Copy link's), which the page must draw exactly as it draws the preset.
    "$desktop/app/shadelab-render" "$preset" --link >"$work/ref/${name//\//__}.link"
done < <(find examples -name '*.json' -not -path '*/models/*' | sort)
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
python3 -m http.server --bind 127.0.0.1 --directory build/web/site "$port" >"$work/server.log" 2>&1 &
server=$!
# Wait for the server to answer rather than for a fixed time.
for _ in $(seq 1 100); do
    if python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/')" 2>/dev/null; then break; fi
    sleep 0.1
done
status=0
# The link reader's damaged and forged links (tests/model/test_scene_link.cpp), for the page to refuse.
SHADELAB_WRITE_DAMAGED_LINKS="$work/damaged-links.jsonl" "$desktop/tests/shadelab_model_tests" \
    --gtest_filter=SceneLink.DamagedLinksAreWrittenForThePage >/dev/null
node tests/web/web_test.mjs "http://127.0.0.1:$port" "$work/ref" "$work/damaged-links.jsonl" || status=1
mkdir -p "$work/interact" "$shots"
node tests/web/touch_test.mjs "http://127.0.0.1:$port" "$shots" || status=1
node tests/web/start_page_test.mjs "http://127.0.0.1:$port" "$shots" || status=1
if node tests/web/interact_test.mjs "http://127.0.0.1:$port" "$work/interact" "$shots"; then
    # The downloaded preset, rendered on the desktop, against the page's picture of the same scene.
    mkdir -p "$work/roundtrip"
    "$desktop/app/shadelab-render" --backend egl --size "$(cat "$work/interact/viewport-size.txt")" \
        "$work/interact/downloaded.json" -o "$work/roundtrip/downloaded.png" >/dev/null
    cp "$work/interact/page-viewport.png" "$work/roundtrip/page.png"
    node tests/web/compare_png.mjs "$work/roundtrip/page.png" "$work/roundtrip/downloaded.png" || status=1
else
    status=1
fi
exit "$status"
