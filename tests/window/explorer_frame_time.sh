#!/usr/bin/env bash
# explorer_frame_time.sh — the explorer's frame time for a preset, measured in a real window under Xvfb.
#
#   explorer_frame_time.sh SHADELAB [PRESET] [WxH] [FRAMES]
#
# Starts its own Xvfb, opens PRESET (default: examples/material-chart.json next to this script's
# repository) in a window of WxH screen units (default 1280x720: the whole window, the panel included),
# draws FRAMES frames (default 120) back to back and prints the explorer's own summary line: the median
# frame time (UI, scene draw and buffer swap) and the median scene draw, with the GL renderer that drew
# them. The first frames compile the shader variants; the medians are the steady state. A measurement,
# not a test: it fails only when the explorer does (exit 77 where Xvfb is missing).
set -euo pipefail

shadelab=$(realpath "${1:?path to shadelab}")
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
preset=$(realpath "${2:-$here/../../examples/material-chart.json}")
size=${3:-1280x720}
frames=${4:-120}

command -v Xvfb >/dev/null 2>&1 || { echo "SKIP: Xvfb is not installed (Debian: apt-get install xvfb)"; exit 77; }

work=$(mktemp -d "${TMPDIR:-/tmp}/shadelab-frame-time.XXXXXX")
xvfb_pid=""
cleanup() {
    [[ -n "$xvfb_pid" ]] && kill "$xvfb_pid" 2>/dev/null && wait "$xvfb_pid" 2>/dev/null
    rm -rf "$work"
}
trap cleanup EXIT

Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb_pid=$!
for _ in $(seq 200); do
    [[ -s "$work/display" ]] && break
    sleep 0.05
done
[[ -s "$work/display" ]] || { echo "Xvfb did not start: $(cat "$work/xvfb.log")"; exit 1; }
export DISPLAY=":$(head -n1 "$work/display")"
export XDG_CONFIG_HOME="$work/config"

echo "preset $(basename "$preset"), window $size, $frames frames"
"$shadelab" "$preset" --size "$size" --frames "$frames" | grep -E "^shadelab: [0-9]+ frames, median frame"
