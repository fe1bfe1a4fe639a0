#!/usr/bin/env bash
# run_window_tests.sh — the explorer in a real window under Xvfb, checked from its screenshots.
#
#   run_window_tests.sh startup|controls SHADELAB SCREENSHOT_CHECK DATA_DIR
#
# startup   Without a display, shadelab says so in one line and falls back to the headless render.
#           Under Xvfb, `shadelab --screenshot OUT --frames N` writes the whole window; the picture
#           has the Dear ImGui panel right of the viewport and a lit object in the viewport (default
#           scene and a preset at another window size). A bad preset is refused before a window opens.
# controls  The explorer runs interactively; xdotool presses its keys and clicks its widgets, and the
#           viewport screenshots (S) change as the labels say: Phong vs Blinn-Phong differ (and B twice
#           is the original), more shininess narrows the highlight, flat shading shows facets while
#           Gouraud and Phong are smooth. Also: an idle window uses (almost) no CPU, quitting with
#           unsaved changes asks first, the ImGui layout and the recent files persist.
#
# Each run starts its own Xvfb (-displayfd picks a free display, so parallel runs do not collide) and
# its own settings folder (XDG_CONFIG_HOME). Exit 77 (CTest: skipped) where Xvfb or xdotool is
# missing. Screenshots of a failed run are kept (of every run with SHADELAB_WINDOW_TEST_KEEP=1); the
# path is printed.
set -euo pipefail

mode=${1:?mode: startup or controls}
shadelab=$(realpath "${2:?path to shadelab}")
check=$(realpath "${3:?path to shadelab_screenshot_check}")
data=$(realpath "${4:?path to tests/window/data}")

for tool in Xvfb xdotool; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "SKIP: $tool is not installed (Debian: apt-get install xvfb xdotool)"
        exit 77
    fi
done

work=$(mktemp -d "${TMPDIR:-/tmp}/shadelab-window-$mode.XXXXXX")
mkdir -p "$work/shots" "$work/config"
export XDG_CONFIG_HOME="$work/config"
xvfb_pid=""
app_pid=""
failed=1

cleanup() {
    if [[ -n "$app_pid" ]] && kill -0 "$app_pid" 2>/dev/null; then
        kill "$app_pid" 2>/dev/null || true
        wait "$app_pid" 2>/dev/null || true
    fi
    if [[ -n "$xvfb_pid" ]]; then
        kill "$xvfb_pid" 2>/dev/null || true
        wait "$xvfb_pid" 2>/dev/null || true
    fi
    if [[ $failed -eq 0 && -z "${SHADELAB_WINDOW_TEST_KEEP:-}" ]]; then
        rm -rf "$work"
    else
        echo "window test '$mode': screenshots and logs kept in $work"
    fi
}
trap cleanup EXIT

fail() {
    echo "FAIL: $*"
    exit 1
}
step() { echo "--- $*"; }

start_xvfb() {
    # -displayfd: Xvfb chooses a free display number and writes it to fd 3 once it accepts clients.
    Xvfb -displayfd 3 -screen 0 1600x900x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
    xvfb_pid=$!
    for _ in $(seq 200); do
        [[ -s "$work/display" ]] && break
        kill -0 "$xvfb_pid" 2>/dev/null || fail "Xvfb did not start: $(cat "$work/xvfb.log")"
        sleep 0.05
    done
    [[ -s "$work/display" ]] || fail "Xvfb did not report a display"
    export DISPLAY=":$(head -n1 "$work/display")"
    echo "Xvfb on $DISPLAY"
}

wait_for_file() {  # path, seconds
    local deadline=$((SECONDS + $2))
    while [[ ! -s "$1" ]]; do
        ((SECONDS < deadline)) || return 1
        if [[ -n "$app_pid" ]] && ! kill -0 "$app_pid" 2>/dev/null; then return 1; fi
        sleep 0.1
    done
}

# "x y w h" of a widget from the explorer's --layout-file.
rect() {
    local line
    line=$(grep -E "^$1 " "$work/layout.txt" || true)
    [[ -n "$line" ]] || fail "widget '$1' is not in the layout file"
    echo "${line#* }"
}

click_at() {  # x y (window coordinates)
    xdotool mousemove --window "$wid" "$1" "$2"
    sleep 0.3
    xdotool mousedown 1
    sleep 0.2
    xdotool mouseup 1
    sleep 0.3
}

click_widget() {  # name: clicks the centre of the widget
    local x y w h
    read -r x y w h <<<"$(rect "$1")"
    click_at "$(awk -v a="$x" -v b="$w" 'BEGIN { printf "%d", a + b / 2 }')" \
             "$(awk -v a="$y" -v b="$h" 'BEGIN { printf "%d", a + b / 2 }')"
}

# Moves the pointer back over the viewport, where key presses reach the camera shortcuts and no ImGui
# widget is hovered.
pointer_to_viewport() {
    local x y w h
    read -r x y w h <<<"$(rect viewport)"
    xdotool mousemove --window "$wid" "$(awk -v a="$x" -v b="$w" 'BEGIN { printf "%d", a + b / 2 }')" \
                                       "$(awk -v a="$y" -v b="$h" 'BEGIN { printf "%d", a + b * 0.9 }')"
    sleep 0.2
}

shot_count=0
# Presses S and waits for the next viewport screenshot; copies it to $work/NAME.png.
shot() {
    shot_count=$((shot_count + 1))
    local file
    file=$(printf "%s/shots/shadelab-%03d.png" "$work" "$shot_count")
    xdotool key --clearmodifiers s
    wait_for_file "$file" 30 || fail "screenshot $shot_count ($1) did not appear"
    cp "$file" "$work/$1.png"
    echo "screenshot $1"
}

keys() {
    for k in "$@"; do
        xdotool key --clearmodifiers "$k"
        sleep 0.15
    done
}

expect() {  # description, then the checker's arguments
    local what=$1
    shift
    echo "check: $what"
    "$check" "$@" || fail "$what"
}

run_startup() {
    step "no display: one line, then the headless render"
    (cd "$work" && env -u DISPLAY -u WAYLAND_DISPLAY "$shadelab" --screenshot "$work/fallback.png" >"$work/fallback.out" 2>&1) ||
        fail "the headless fallback failed: $(cat "$work/fallback.out")"
    cat "$work/fallback.out"
    [[ $(grep -c "no display available" "$work/fallback.out") -eq 1 ]] || fail "expected exactly one 'no display available' line"
    [[ -s "$work/fallback.png" ]] || fail "the fallback wrote no PNG"

    start_xvfb

    step "default scene, 1280x720"
    "$shadelab" --screenshot "$work/default.png" --frames 5 | tee "$work/default.out"
    local layout
    layout=$(sed -n 's/^shadelab: layout viewport=\([0-9,]*\) .*/\1/p' "$work/default.out")
    [[ -n "$layout" ]] || fail "no layout line"
    expect "the panel is there and the object is lit (default scene)" window "$work/default.png" ${layout//,/ }
    grep -q "framebuffer=1280x720" "$work/default.out" || fail "the window is not 1280x720"

    step "a preset at 960x640"
    "$shadelab" "$data/red_plastic_coarse.json" --size 960x640 --screenshot "$work/preset.png" --frames 4 | tee "$work/preset.out"
    layout=$(sed -n 's/^shadelab: layout viewport=\([0-9,]*\) .*/\1/p' "$work/preset.out")
    grep -q "framebuffer=960x640" "$work/preset.out" || fail "--size 960x640 was not honoured"
    expect "the panel is there and the object is lit (preset)" window "$work/preset.png" ${layout//,/ }

    step "a bad preset is refused with a message naming the file"
    printf '{ "shadelab": 1, "material": { "shininess": -3 } }' >"$work/bad.json"
    set +e
    "$shadelab" "$work/bad.json" --screenshot "$work/bad.png" >"$work/bad.out" 2>&1
    local status=$?
    set -e
    cat "$work/bad.out"
    [[ $status -ne 0 ]] || fail "a bad preset exited 0"
    grep -q "bad.json" "$work/bad.out" || fail "the message does not name the file"
    grep -q "shininess" "$work/bad.out" || fail "the message does not name the field"
    [[ ! -e "$work/bad.png" ]] || fail "a screenshot was written for a bad preset"
}

run_controls() {
    start_xvfb
    cp "$data/red_plastic_coarse.json" "$work/scene.json"
    "$shadelab" "$work/scene.json" --screenshot-dir "$work/shots" --layout-file "$work/layout.txt" \
        >"$work/app.out" 2>&1 &
    app_pid=$!
    wait_for_file "$work/layout.txt" 60 || fail "the explorer did not start: $(cat "$work/app.out")"
    wid=$(xdotool search --sync --onlyvisible --name "shadelab" | head -n1)
    [[ -n "$wid" ]] || fail "no explorer window"
    pointer_to_viewport
    xdotool windowfocus --sync "$wid" 2>/dev/null || true
    sleep 0.5

    step "idle: no input, no frames, (almost) no CPU"
    local clk before after
    clk=$(getconf CLK_TCK)
    sleep 1
    before=$(awk '{ print $14 + $15 }' "/proc/$app_pid/stat")
    sleep 3
    after=$(awk '{ print $14 + $15 }' "/proc/$app_pid/stat")
    echo "CPU over 3 s idle: $(awk -v t=$((after - before)) -v c="$clk" 'BEGIN { printf "%.2f s", t / c }')"
    (((after - before) * 100 <= 15 * clk)) || fail "the idle explorer used more than 0.15 s of CPU in 3 s"

    step "keys: B toggles Phong / Blinn-Phong"
    shot phong_s8
    keys b
    shot blinn_s8
    expect "Phong and Blinn-Phong differ at the same shininess" differ "$work/phong_s8.png" "$work/blinn_s8.png" 0.01
    expect "Blinn-Phong's highlight is wider than Phong's at the same exponent" narrower "$work/blinn_s8.png" "$work/phong_s8.png"
    keys b
    shot phong_again
    expect "B twice gives back the Phong picture" same "$work/phong_s8.png" "$work/phong_again.png"

    step "keys: ] raises the shininess (8 -> 64)"
    keys bracketright bracketright bracketright
    shot phong_s64
    expect "higher shininess narrows the highlight" narrower "$work/phong_s8.png" "$work/phong_s64.png"

    step "keys: 1 / 2 / 3 switch flat / Gouraud / Phong shading"
    keys 1
    shot flat
    keys 2
    shot gouraud
    keys 3
    shot phong_shading
    expect "flat shading shows facets" faceted "$work/flat.png"
    expect "Gouraud shading is smooth" smooth "$work/gouraud.png"
    expect "Phong shading is smooth" smooth "$work/phong_shading.png"
    expect "Gouraud differs from flat" differ "$work/flat.png" "$work/gouraud.png" 0.05
    expect "Phong differs from Gouraud on a coarse sphere" differ "$work/gouraud.png" "$work/phong_shading.png" 0.01
    expect "3 gives back the Phong-shaded picture" same "$work/phong_s64.png" "$work/phong_shading.png"

    step "panel: the Blinn-Phong radio button, the shininess slider, the Flat radio button"
    click_widget model.blinn-phong
    pointer_to_viewport
    shot blinn_s64
    expect "the Blinn-Phong button switches the model" differ "$work/phong_s64.png" "$work/blinn_s64.png" 0.005
    expect "the Blinn-Phong button gives Blinn's wider highlight" narrower "$work/blinn_s64.png" "$work/phong_s64.png"
    local x y w h grab
    read -r x y w h <<<"$(rect shininess)"
    grab=$(rect grab_min_size)
    # Click the slider where shininess 8 sits: t = log(8) / log(1000) on ImGui's track (2 px padding,
    # the grab centred on the value).
    click_at "$(awk -v x="$x" -v w="$w" -v g="$grab" 'BEGIN { t = log(8) / log(1000); printf "%d", x + 2 + g / 2 + t * (w - 4 - g) + 0.5 }')" \
             "$(awk -v y="$y" -v h="$h" 'BEGIN { printf "%d", y + h / 2 }')"
    pointer_to_viewport
    shot blinn_slider_s8
    expect "lowering shininess on the slider widens the highlight" narrower "$work/blinn_slider_s8.png" "$work/blinn_s64.png"
    expect "the slider at 8 looks like Blinn-Phong at shininess 8 (within a pixel of slider travel)" \
        close "$work/blinn_s8.png" "$work/blinn_slider_s8.png" 0.02
    click_widget shading.flat
    pointer_to_viewport
    shot blinn_flat
    expect "the Flat button shows facets" faceted "$work/blinn_flat.png"

    step "quitting with unsaved changes asks first"
    keys ctrl+q
    sleep 1
    kill -0 "$app_pid" 2>/dev/null || fail "the explorer quit without asking about unsaved changes"
    grep -q "^quit.discard " "$work/layout.txt" || fail "no 'unsaved changes' question"
    click_widget quit.discard
    for _ in $(seq 100); do
        kill -0 "$app_pid" 2>/dev/null || break
        sleep 0.1
    done
    if kill -0 "$app_pid" 2>/dev/null; then fail "'Quit without saving' did not quit"; fi
    wait "$app_pid" || fail "the explorer exited with status $?"
    app_pid=""
    cmp -s "$data/red_plastic_coarse.json" "$work/scene.json" || fail "quitting without saving changed the preset"

    step "settings persist: ImGui layout and recent files"
    grep -q "^\[Window\]\[Controls\]" "$work/config/shadelab/imgui.ini" || fail "no ImGui layout in imgui.ini"
    grep -q "scene.json" "$work/config/shadelab/recent.json" || fail "the preset is not in recent.json"
}

case "$mode" in
    startup) run_startup ;;
    controls) run_controls ;;
    *) fail "unknown mode $mode" ;;
esac
failed=0
echo "window test '$mode' passed"
