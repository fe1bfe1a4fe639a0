#!/usr/bin/env bash
# instruments_window_test.sh — each teaching instrument in a real window under Xvfb, checked from
# screenshots of shadelab-instruments-demo (the instruments without the explorer).
#
#   instruments_window_test.sh DEMO SCREENSHOT_PROBE EXAMPLES_DIR
#
# probe      a probed point on the gold sphere: the white normal arrow and the first light's arrow
#            are drawn at the point, and the Probe window is open beside it
# lobe       the lobe plot shows the Phong (orange), Blinn-Phong (blue) and β = 4α (green) curves
# polar      the polar plot shows the R, G and B reflectance curves
# alpha-beta the converter's Phong and matched Blinn-Phong curves
# attenuation clicking a row's Use in the running window sets the light's attenuation to that row
# lecture    step 1 (ambient only) is a flat disc; step 3 is not; pressing N in the running window
#            moves to step 2, whose viewport matches step 2 drawn directly
# challenge  the target thumbnail and the score bar are drawn; the start scores below 90, and the
#            target's own values (--challenge-attempt) score 100 with a full bar
# export     the Export window shows text; clicking each tab's Copy button in the running window puts
#            the GLSL / C++ / JSON of the preset on the clipboard (read back with --report)
#
# Each run starts its own Xvfb (-displayfd picks a free display). Exit 77 (CTest: skipped) where Xvfb,
# xdotool or ImageMagick's import is missing. Screenshots are kept when a check fails.
set -euo pipefail

demo=$(realpath "${1:?path to shadelab-instruments-demo}")
probe=$(realpath "${2:?path to screenshot_probe}")
examples=$(realpath "${3:?examples folder}")

for tool in Xvfb xdotool import; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "SKIP: $tool is not installed (Debian: apt-get install xvfb xdotool imagemagick)"
        exit 77
    fi
done

work=$(mktemp -d "${TMPDIR:-/tmp}/shadelab-instruments.XXXXXX")
xvfb_pid=""
app_pid=""
failed=1
cleanup() {
    if [[ -n "$app_pid" ]] && kill -0 "$app_pid" 2>/dev/null; then kill "$app_pid" 2>/dev/null || true; wait "$app_pid" 2>/dev/null || true; fi
    if [[ -n "$xvfb_pid" ]]; then kill "$xvfb_pid" 2>/dev/null || true; wait "$xvfb_pid" 2>/dev/null || true; fi
    if [[ $failed -eq 0 && -z "${SHADELAB_WINDOW_TEST_KEEP:-}" ]]; then rm -rf "$work"; else echo "screenshots kept in $work"; fi
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
check() { local what=$1; shift; "$probe" "$@" || fail "$what"; }

exec {display_fd}<> <(:)
Xvfb -displayfd "$display_fd" -screen 0 1400x900x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
xvfb_pid=$!
display=""
for _ in $(seq 100); do
    read -r -t 0.1 display <&"$display_fd" && break || true
done
[[ -n "$display" ]] || fail "Xvfb did not report a display"
export DISPLAY=":$display"

size=1300x820
shot() { local out=$1; shift; "$demo" "$@" --size "$size" --frames 4 --screenshot "$work/$out" >"$work/$out.log" 2>&1 || fail "$out: demo failed ($(cat "$work/$out.log"))"; }
# Starts the demo in the background with --report REPORT (app_pid), waits until the report names the
# button BUTTON (a Python expression over the report `r` giving [x, y, w, h]) and clicks its centre.
click_in_demo() {  # what report button args...
    local what=$1 report=$2 button=$3
    shift 3
    "$demo" "$@" --size "$size" --report "$report" >"$report.log" 2>&1 &
    app_pid=$!
    # The button's centre once two reads 0.2 s apart agree: a window that has just appeared can still
    # move while ImGui fits it to its contents (Dear ImGui 1.90 places it a frame later than 1.86).
    local centre="" seen="" window
    for _ in $(seq 100); do
        seen=$(python3 -c "import json,sys; r=json.load(open(sys.argv[1])); b=$button; assert b[2] > 0; print(int(b[0] + b[2] / 2), int(b[1] + b[3] / 2))" "$report" 2>/dev/null || true)
        [[ -n "$seen" && $seen == "$centre" ]] && break
        centre=$seen
        sleep 0.2
    done
    [[ -n "$centre" && $seen == "$centre" ]] || fail "$what: the report never named the button where it stays ($(cat "$report.log"))"
    read -r bx by <<<"$centre"  # global: the callers name the point in their messages
    window=$(xdotool search --name "shadelab instruments" 2>/dev/null | head -n1 || true)
    [[ -n "$window" ]] || fail "$what: the interactive demo window did not appear"
    xdotool mousemove --window "$window" "$bx" "$by" click 1
}
# The viewport is the left 45% of the window (585 px); the instruments sit right of it.
right="600 0 1300 820"

echo "probe"
shot probe.png "$examples/gold-sphere.json" --show probe --probe 250,330
check "probe: the normal arrow (white) at the point" count "$work/probe.png" 170 250 330 410 255 255 255 8 15
check "probe: light 0's arrows (amber) at the point" count "$work/probe.png" 170 250 330 410 255 200 60 30 15
check "probe: the window's text" count "$work/probe.png" $right 255 255 255 40 300

echo "lobe"
shot lobe.png "$examples/gold-sphere.json" --show plots --plots-tab 0
check "lobe: Phong curve (orange)" count "$work/lobe.png" $right 255 160 60 30 150
check "lobe: Blinn-Phong curve (blue)" count "$work/lobe.png" $right 90 170 255 30 150
check "lobe: beta = 4 alpha curve (green)" count "$work/lobe.png" $right 120 230 140 30 80

echo "polar"
shot polar.png "$examples/gold-sphere.json" --show plots --plots-tab 1
check "polar: R curve" count "$work/polar.png" $right 255 90 90 30 100
check "polar: G curve" count "$work/polar.png" $right 90 255 90 30 100
check "polar: B curve" count "$work/polar.png" $right 100 140 255 30 50

echo "alpha-beta"
shot alphabeta.png "$examples/gold-sphere.json" --show plots --plots-tab 2
check "alpha-beta: Phong alpha curve (orange)" count "$work/alphabeta.png" $right 255 160 60 30 150
check "alpha-beta: the matched Blinn-Phong curves (green)" count "$work/alphabeta.png" $right 120 230 140 30 80

echo "attenuation table"
# Clicking a row's "Use" in the running window gives the selected light that row's triple.
report="$work/attenuation.json"
click_in_demo attenuation "$report" 'r["plots"]["use_buttons"][4]' "$examples/attenuation-falloff.json" \
    --show plots --plots-tab 3 --light 0
applied=""
for _ in $(seq 50); do
    applied=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["lights"][0]["attenuation"])' "$report" 2>/dev/null || true)
    [[ $applied == "[1.0, 0.09, 0.032]" ]] && break
    sleep 0.1
done
kill "$app_pid"; wait "$app_pid" 2>/dev/null || true; app_pid=""
echo "attenuation: light 1 after clicking the range-50 row: $applied"
[[ $applied == "[1.0, 0.09, 0.032]" ]] || fail "attenuation: Use on the range-50 row did not apply (1, 0.09, 0.032)"

echo "lecture"
shot lecture1.png --show lecture --lecture-step 1
shot lecture2.png --show lecture --lecture-step 2
shot lecture3.png --show lecture --lecture-step 3
disc="240 360 340 460"   # inside the sphere's disc in the viewport
check "lecture step 1 (ambient only) is a flat disc" uniform "$work/lecture1.png" $disc 1
"$probe" uniform "$work/lecture3.png" $disc 1 >/dev/null && fail "lecture step 3 should be shaded, not flat"
check "lecture: step 1 and step 3 differ" differ "$work/lecture1.png" "$work/lecture3.png" 0 0 585 820 1.0
# Drive the running window: N moves to the next step.
"$demo" --show lecture --lecture-step 1 --size "$size" --report "$work/lecture.json" >"$work/interactive.log" 2>&1 &
app_pid=$!
window=""
for _ in $(seq 100); do
    window=$(xdotool search --name "shadelab instruments" 2>/dev/null | head -n1 || true)
    [[ -n "$window" ]] && break
    sleep 0.1
done
[[ -n "$window" ]] || fail "the interactive demo window did not appear"
# The report is written from the first frame on: by then ImGui takes the window's keys.
for _ in $(seq 150); do [[ -s "$work/lecture.json" ]] && break; sleep 0.1; done
[[ -s "$work/lecture.json" ]] || fail "the interactive demo drew no frame ($(cat "$work/interactive.log"))"
sleep 0.5
xdotool mousemove --window "$window" 300 400
xdotool windowfocus --sync "$window" 2>/dev/null || true
# Down and up 0.2 s apart: the demo hands keys to ImGui directly, and Dear ImGui 1.86 samples them
# once per frame, so a press and release between two frames would go unseen.
xdotool keydown --window "$window" n
sleep 0.2
xdotool keyup --window "$window" n
# Poll: the next step renders within a frame or two, but a sanitizer build is several times slower.
for _ in $(seq 20); do
    sleep 0.5
    import -window root -crop 1300x820+0+0 "$work/lecture-after-n.png"
    "$probe" same "$work/lecture-after-n.png" "$work/lecture2.png" 0 0 585 820 1.0 >/dev/null 2>&1 && break
done
kill "$app_pid"; wait "$app_pid" 2>/dev/null || true; app_pid=""
check "lecture: N moved to step 2" same "$work/lecture-after-n.png" "$work/lecture2.png" 0 0 585 820 1.0
check "lecture: N changed the viewport" differ "$work/lecture-after-n.png" "$work/lecture1.png" 0 0 585 820 1.0

echo "challenge"
shot challenge.png --show challenge --challenge 1 --report "$work/challenge.json"
check "challenge: the score bar" count "$work/challenge.png" $right 230 179 0 20 500
check "challenge: the target thumbnail holds the gold sphere" count "$work/challenge.png" 600 120 890 360 190 150 60 40 200
# The start hides the material: the score the window shows is well below the full 100.
python3 - "$work/challenge.json" <<'PY' || fail "challenge: the starting score"
import json, sys
c = json.load(open(sys.argv[1]))["challenge"]
print(f"challenge: '{c['title']}' starts at {c['score']:.1f}")
assert 0.0 <= c["score"] < 90.0, c
PY
# A student who sets every slider to the target's values (the target is an ordinary preset) scores 100,
# and the bar is full: its amber fill reaches the bar's right end.
shot challenge-solved.png --show challenge --challenge 1 --challenge-attempt "$examples/challenges/gold.json" \
    --report "$work/challenge-solved.json"
python3 - "$work/challenge-solved.json" <<'PY' || fail "challenge: matching the target scores 100"
import json, sys
c = json.load(open(sys.argv[1]))["challenge"]
print(f"challenge: the target's own values score {c['score']:.4f} (best {c['best']:.4f})")
assert c["score"] > 99.999 and c["best"] > 99.999, c
PY
check "challenge: the full bar's right end is amber" count "$work/challenge-solved.png" 1100 370 1190 410 230 179 0 20 300
"$probe" count "$work/challenge.png" 1100 370 1190 410 230 179 0 20 300 >/dev/null &&
    fail "challenge: the starting bar should not be full"

echo "export"
shot export.png "$examples/gold-sphere.json" --show export
check "export: the code text" count "$work/export.png" $right 255 255 255 40 500
# Each tab's Copy button, clicked in the running window, puts that tab's text on the clipboard; the
# demo reads the clipboard back through GLFW (--report). The text holds the preset's values.
for tab in 0 1 2; do
    report="$work/export-$tab.json"
    click_in_demo "export tab $tab" "$report" 'r["export"]["copy_button"]' "$examples/gold-sphere.json" \
        --show export --export-tab "$tab"
    copied=""
    for _ in $(seq 50); do
        copied=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["export"]["last_copied"])' "$report" 2>/dev/null || true)
        [[ -n "$copied" ]] && break
        sleep 0.1
    done
    sleep 0.3  # the clipboard is read back in the frame after the click
    kill "$app_pid"; wait "$app_pid" 2>/dev/null || true; app_pid=""
    [[ -n "$copied" ]] || fail "export tab $tab: clicking Copy at $bx,$by did nothing"
    python3 - "$report" "$tab" "$examples/gold-sphere.json" <<'PY' || fail "export tab $tab: the clipboard text"
import json, re, sys
report, tab, preset = json.load(open(sys.argv[1])), int(sys.argv[2]), json.load(open(sys.argv[3]))
text = report["clipboard"]
print(f"export tab {tab}: {report['export']['last_copied']}; {len(text)} characters")
shininess = preset["material"]["shininess"]
if tab == 0:
    assert re.search(r"^uniform vec3 u_ka = vec3\(0\.24725, 0\.1995, 0\.0745\);", text, re.M), "k_a declaration"
    assert f"{shininess}" in text and "u_lighting_model = SHADELAB_PHONG" in text, "shininess and model"
elif tab == 1:
    assert "shadelab::Scene" in text and "0.24725" in text and f"{shininess}" in text, "C++ statement"
else:
    copied = json.loads(text)
    assert copied["material"]["shininess"] == shininess and copied["name"] == preset["name"], "JSON preset"
PY
done

failed=0
echo "PASS: every instrument drew what it must show"
