#!/usr/bin/env bash
# The web site's budgets (docs/web.md), measured and reported, never asserted:
#   - the site gzipped (every file of build/web/site/, gzip -9), budget 3 MB, and the thumbnails' part;
#   - navigation to the first frame in headless Chromium, budget 3 s;
#   - the default scene's frame time in the page against the desktop explorer (under Xvfb, the same
#     1280x720 window), as a ratio measured in this one run.
# Needs the web build (.ci/web.sh --build-only) and the default build.
set -euo pipefail
cd "$(dirname "$0")/.."
site=build/web/site
total=0
thumbnails=0
count=0
while IFS= read -r f; do
    size=$(gzip -9 -c "$f" | wc -c)
    total=$((total + size))
    if [[ $f == "$site"/thumbnails/* ]]; then
        thumbnails=$((thumbnails + size))
        count=$((count + 1))
    else
        printf 'web-bench: %-16s %8d bytes, gzipped %8d\n' "${f#"$site"/}" "$(stat -c %s "$f")" "$size"
    fi
done < <(find "$site" -type f | sort)
echo "web-bench: thumbnails/ ($count files) gzipped $thumbnails bytes"
echo "web-bench: the site gzipped: $total bytes ($(awk "BEGIN {printf \"%.2f\", $total / 1048576}") MiB; budget 3 MB)"
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
python3 -m http.server --bind 127.0.0.1 --directory "$site" "$port" >/dev/null 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do
    python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/')" 2>/dev/null && break
    sleep 0.1
done
page=$(node tests/web/bench.mjs "http://127.0.0.1:$port")
echo "$page" | sed 's/^/web-bench: /'
desktop=$(HOME=$(mktemp -d) xvfb-run -a -s "-screen 0 1400x900x24" build/default/app/shadelab --frames 60 --size 1280x720)
echo "web-bench: desktop: $desktop"
page_ms=$(echo "$page" | sed -n 's/^page frame: \([0-9.]*\) ms/\1/p')
desktop_ms=$(echo "$desktop" | sed -n 's/.*median frame \([0-9.]*\) ms.*/\1/p')
echo "web-bench: frame time, page / desktop: $page_ms / $desktop_ms ms = $(awk "BEGIN {printf \"%.2f\", $page_ms / $desktop_ms}")"
