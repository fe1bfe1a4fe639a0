#!/usr/bin/env bash
# run_window_tests.sh — the explorer in a real window under Xvfb, checked from its screenshots.
#
#   run_window_tests.sh startup|controls|instruments|instrument-input|live-shaders|false-color|document|presentation|wysiwyg|hall|objects|texture-slots|links|start-modes SHADELAB SCREENSHOT_CHECK DATA_DIR
#
# startup   Without a display, shadelab says so in one line and falls back to the headless render.
#           Under Xvfb, `shadelab --screenshot OUT --frames N` writes the whole window; the picture
#           has the Dear ImGui panel right of the viewport and a lit object in the viewport (default
#           scene and a preset at another window size). A bad preset is refused before a window opens.
# controls  The explorer runs interactively; xdotool presses its keys and clicks its widgets, and the
#           viewport screenshots (S) change as the labels say: Phong vs Blinn-Phong differ (and B twice
#           is the original), more shininess narrows the highlight, flat shading shows facets while
#           Gouraud and Phong are smooth. Also: an idle window uses (almost) no CPU, quitting with
#           unsaved changes asks first, the ImGui layout and the recent files persist; Ctrl+Z undoes the
#           Flat button, a whole slider drag and a whole orbit drag, Ctrl+Shift+Z and Ctrl+Y redo
#           (undo_steps.sh).
# instruments  Each teaching instrument opened from the command line (--open, --probe) and
#           checked in the whole-window screenshot: the probe's legend shows the five vector colours and
#           the vectors sit at the probed point, whose GPU colour matches the reference; the A | B split's
#           halves differ and the |A - B| heat map has its dark-to-bright scale; flat | Gouraud | Phong
#           shows facets, then smooth shading that misses the highlight, then the highlight, and the
#           wireframe overlay adds its lines; the plots draw both lobes; lecture, challenge and export
#           windows open.
# instrument-input  The same instruments driven by xdotool in a running explorer: Ctrl+click and the
#           probe tool (V) probe the clicked point, the term-view keys 4-7 and buttons show one term
#           each and the three add up to the sum, C splits the viewport, lecture mode steps with
#           PageDown / PageUp.
# live-shaders  A copy of shaders/ is watched (--shader-dir, --watch-shaders): a syntax error put into
#           it is shown in red in the Live shaders window while the object is still drawn with the last
#           good program; a valid edit then reloads and changes the picture.
# false-color  The false-colour term views (--view): n·l is warm on the lit side, blue on the unlit side
#           and the map's zero colour (black) along the terminator, with its -1..0..1 bar; normals show
#           -x, +x, +y and +z as their colours; the spot factor is 1 in a narrow cone and 0 outside; the
#           attenuation factor is largest nearest the light; a directional light's attenuation and the
#           background are the no-data grey. Needs SHADELAB_FALSE_COLOR_CHECK (the mean-colour tool,
#           set by CTest); the keys 8 and 8 again switch the view on and back off in a running explorer.
# document  The user's files: a preset whose OBJ does not load, a read-only example (document_mode.sh).
# presentation  Tab leaves only the scene, Ctrl+= / Ctrl+0 scale the UI, F11 fills the screen and back
#           (presentation_mode.sh).
# wysiwyg   The viewport of a linear and of an sRGB preset matches shadelab-render's PNG within 1/255
#           (wysiwyg.sh).
# hall      The light theme is light and remembered; "Animate this field" and "Record viewport" write
#           GIFs; the window's size and place and the open instruments come back after a restart, a
#           place off the screen is brought onto it, a bad or newer display.json is kept (lecture_hall.sh).
# objects   A scene of two objects: the normal glyphs cover both; a click selects the object under the cursor
#           and outlines it; the background and an orbit drag keep the selection; the outline shows in
#           the window, not in the viewport screenshot (objects_select.sh).
# texture-slots  The crate's diffuse slot: Clear and Ctrl+Z, and a file that cannot be read changes
#           nothing (texture_slots.sh).
# links     File > Copy link puts shadelab-render's --link in the clipboard, and the explorer opened on
#           that link shows the preset's viewport (links.sh).
# start-modes  --lecture-step N and --challenge NAME open lecture mode at a step and challenge mode
#           with a challenge started; bad values are refused with the valid ones (start_modes.sh).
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

title_of() { xdotool getwindowname "$wid"; }  # the window's title: the document's name and state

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

# Waits up to 10 s for the interactive explorer to exit; it must exit with status 0.
wait_for_exit() {  # message when it does not
    for _ in $(seq 100); do
        kill -0 "$app_pid" 2>/dev/null || break
        sleep 0.1
    done
    if kill -0 "$app_pid" 2>/dev/null; then fail "$1"; fi
    wait "$app_pid" || fail "the explorer exited with status $?"
    app_pid=""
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
    completed=1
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
    # Right after start-up the explorer builds the programs next to the scene's variant while idle
    # (bounded work: a dozen compiles, about 0.3 s here, several seconds under sanitizers). Once they
    # are built it must sleep: some 3-s window within the first 40 s uses at most 0.15 s of CPU.
    local clk before after tries=0 settled=0
    clk=$(getconf CLK_TCK)
    sleep 1
    while ((tries < 12)); do
        tries=$((tries + 1))
        before=$(awk '{ print $14 + $15 }' "/proc/$app_pid/stat")
        sleep 3
        after=$(awk '{ print $14 + $15 }' "/proc/$app_pid/stat")
        echo "CPU over 3 s idle (window $tries): $(awk -v t=$((after - before)) -v c="$clk" 'BEGIN { printf "%.2f s", t / c }')"
        if (((after - before) * 100 <= 15 * clk)); then settled=1; break; fi
    done
    ((settled == 1)) || fail "the idle explorer used more than 0.15 s of CPU in every 3 s for 36 s"

    step "keys: B steps Phong -> Blinn-Phong -> Cook-Torrance -> GGX -> Phong"
    shot phong_s8
    keys b
    shot blinn_s8
    expect "Phong and Blinn-Phong differ at the same shininess" differ "$work/phong_s8.png" "$work/blinn_s8.png" 0.01
    expect "Blinn-Phong's highlight is wider than Phong's at the same exponent" narrower "$work/blinn_s8.png" "$work/phong_s8.png"
    keys b
    shot cook_torrance
    expect "B then gives Cook-Torrance, a picture of its own" differ "$work/blinn_s8.png" "$work/cook_torrance.png" 0.005
    keys b b
    shot phong_again
    expect "B through every model gives back the Phong picture" same "$work/phong_s8.png" "$work/phong_again.png"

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

    run_undo_steps "$x" "$y" "$w" "$h" "$grab"

    step "quitting with unsaved changes asks first"
    keys ctrl+q
    sleep 1
    kill -0 "$app_pid" 2>/dev/null || fail "the explorer quit without asking about unsaved changes"
    grep -q "^quit.discard " "$work/layout.txt" || fail "no 'unsaved changes' question"
    click_widget quit.discard
    wait_for_exit "'Quit without saving' did not quit"
    cmp -s "$data/red_plastic_coarse.json" "$work/scene.json" || fail "quitting without saving changed the preset"

    step "settings persist: ImGui layout and recent files"
    grep -q "^\[Window\]\[Controls\]" "$work/config/shadelab/imgui.ini" || fail "no ImGui layout in imgui.ini"
    grep -q "scene.json" "$work/config/shadelab/recent.json" || fail "the preset is not in recent.json"
    completed=1
}

# ---- instruments -----------------------------------------------------------------------

# "x y w h" of a widget as whole numbers, from the given layout file (default: the interactive one).
irect() {  # name [layout_file]
    local file=${2:-$work/layout.txt} line
    line=$(grep -E "^$1 " "$file" || true)
    [[ -n "$line" ]] || fail "widget '$1' is not in $file"
    awk '{ printf "%d %d %d %d", $2, $3, $4, $5 }' <<<"$line"
}

# A band of a pane, from TOP to BOTTOM (fractions of its height), as a FILE@X,Y,W,H crop. The default
# band leaves out the captions at the top and the Compare and Difference windows, which the explorer
# puts in the bottom corners. Every pane's crop has the first pane's size, so they compare pixel for
# pixel.
pane_crop() {  # png layout_file pane_index [top bottom]
    local x y w h x0 y0 w0 h0
    read -r x0 y0 w0 h0 <<<"$(irect pane.0 "$2")"
    read -r x y w h <<<"$(irect "pane.$3" "$2")"
    awk -v f="$1" -v x="$x" -v y="$y0" -v w="$w0" -v h="$h0" -v t="${4:-0.06}" -v b="${5:-0.68}" \
        'BEGIN { printf "%s@%d,%d,%d,%d", f, x, y + t * h, w - 2, (b - t) * h }'
}

# "x y w h" of a widget in a layout file (window units = PNG pixels under Xvfb), as FILE@X,Y,W,H crop.
crop_of() {  # png layout_file widget
    local line
    line=$(grep -E "^$3 " "$2" || true)
    [[ -n "$line" ]] || fail "widget '$3' is not in $2"
    awk -v f="$1" '{ printf "%s@%d,%d,%d,%d", f, $2, $3, $4, $5 }' <<<"$line"
}

# A scripted run: shadelab ARGS... --screenshot NAME.png --frames N --layout-file NAME.txt
scripted() {  # name frames args...
    local name=$1 frames=$2
    shift 2
    "$shadelab" "$@" --size 1400x800 --screenshot "$work/$name.png" --frames "$frames" --layout-file "$work/$name.txt" \
        >"$work/$name.out" 2>&1 || fail "shadelab $* failed: $(cat "$work/$name.out")"
    [[ -s "$work/$name.png" ]] || fail "no screenshot for $name"
    echo "screenshot $name ($*)"
}

# The vector colours of app/explorer/instruments/probe_overlay.cpp (probeVectorColour): n, l, v, r, h.
probe_colours="255,255,255 255,200,40 80,190,255 255,70,70 80,230,100"

run_instruments() {
    start_xvfb
    local shot

    step "probe: --probe puts the probe on the object; legend, vectors and numbers"
    scripted probe 8 "$data/red_plastic_coarse.json" --open probe --probe 0.58,0.42
    grep -q "^probe.legend " "$work/probe.txt" || fail "no probe legend"
    # shellcheck disable=SC2086
    expect "the legend shows the five vector colours (n, l, v, r, h)" colours "$(crop_of "$work/probe.png" "$work/probe.txt" probe.legend)" $probe_colours
    local px py vx vy vw vh
    read -r vx vy vw vh <<<"$(irect pane.0 "$work/probe.txt")"
    px=$(awk -v x="$vx" -v w="$vw" 'BEGIN { printf "%d", x + 0.58 * (w - 1) - 90 }')
    py=$(awk -v y="$vy" -v h="$vh" 'BEGIN { printf "%d", y + 0.42 * (h - 1) - 90 }')
    expect "n (white), l (yellow) and r (red, Phong's vector in bold) are drawn at the probed point" \
        colours "$work/probe.png@$px,$py,180,180" 255,255,255 255,200,40 255,70,70
    local summary
    summary=$(grep "^shadelab: probe " "$work/probe.out" || true)
    echo "$summary"
    [[ -n "$summary" ]] || fail "the probe reported no point"
    awk -v s="$summary" 'BEGIN { n = split(s, f, "max_difference="); exit !(n == 2 && f[2] + 0 < 1e-3) }' ||
        fail "the GPU colour of the probed pixel is not within 1e-3 of the reference (Phong shading)"

    step "compare: A | B split with the |A - B| heat map"
    # The heat map's window is opened in a run of its own, since it floats over the right pane.
    scripted split 8 "$data/red_plastic_coarse.json" --open compare
    local a b
    a=$(pane_crop "$work/split.png" "$work/split.txt" 0)
    b=$(pane_crop "$work/split.png" "$work/split.txt" 1)
    expect "the halves differ (A: Phong, B: Blinn-Phong)" differ "$a" "$b" 0.005
    expect "B's wider Blinn-Phong highlight is on the right" narrower "$b" "$a"
    scripted compare 8 "$data/red_plastic_coarse.json" --open compare,difference
    expect "the heat map legend runs from dark to bright" heat-legend "$(crop_of "$work/compare.png" "$work/compare.txt" difference.legend)"
    expect "the heat map shows the difference (bright pixels where the highlights differ)" \
        greyish "$(crop_of "$work/compare.png" "$work/compare.txt" difference.image)" 4
    grep -qE "^difference.image " "$work/compare.txt" || fail "no heat map image"

    step "flat | Gouraud | Phong on a coarse sphere"
    scripted triptych 6 "$data/coarse_highlight.json" --open shading
    local p0 p1 p2
    p0=$(pane_crop "$work/triptych.png" "$work/triptych.txt" 0)
    p1=$(pane_crop "$work/triptych.png" "$work/triptych.txt" 1)
    p2=$(pane_crop "$work/triptych.png" "$work/triptych.txt" 2)
    expect "the left pane is flat shaded" faceted "$p0"
    expect "the middle pane (Gouraud) is smooth" smooth "$p1"
    expect "the right pane (Phong) is smooth" smooth "$p2"
    expect "Gouraud misses the highlight that Phong shows" less-highlight "$p1" "$p2"
    scripted triptych_wire 6 "$data/coarse_highlight.json" --open shading,wireframe
    expect "the wireframe overlay draws the polygon edges over the Gouraud pane" differ "$p1" \
        "$(pane_crop "$work/triptych_wire.png" "$work/triptych_wire.txt" 1)" 0.01
    expect "... and over the flat pane" differ "$p0" "$(pane_crop "$work/triptych_wire.png" "$work/triptych_wire.txt" 0)" 0.01

    step "plots: the lobe plot draws Phong and Blinn-Phong"
    scripted plots 6 "$data/red_plastic_coarse.json" --open plots --plots-tab 0
    expect "both lobes are drawn (Phong orange, Blinn-Phong blue)" colours \
        "$(crop_of "$work/plots.png" "$work/plots.txt" viewport)" 255,160,60 90,170,255

    step "lecture, challenge and export windows open"
    scripted plain 5 "$data/red_plastic_coarse.json"
    scripted lecture 6 --open lecture
    expect "lecture mode opens its first step (a different scene)" differ "$work/plain.png" "$work/lecture.png" 0.05
    scripted challenge 6 "$data/red_plastic_coarse.json" --open challenge
    expect "the challenge window is drawn" differ "$work/plain.png" "$work/challenge.png" 0.02
    scripted export 6 "$data/red_plastic_coarse.json" --open export
    expect "the export window is drawn" differ "$work/plain.png" "$work/export.png" 0.02
    completed=1
}

# Captures the explorer's X window (the whole window, as a user sees it).
capture() {  # name
    import -window "$wid" "$work/$1.png" || fail "cannot capture the window"
    echo "capture $1"
}

start_interactive() {  # args...
    "$shadelab" "$@" --screenshot-dir "$work/shots" --layout-file "$work/layout.txt" >"$work/app.out" 2>&1 &
    app_pid=$!
    wait_for_file "$work/layout.txt" 60 || fail "the explorer did not start: $(cat "$work/app.out")"
    wid=$(xdotool search --sync --onlyvisible --name "shadelab" | head -n1)
    [[ -n "$wid" ]] || fail "no explorer window"
    xdotool windowfocus --sync "$wid" 2>/dev/null || true
    sleep 0.5
}

# Waits until the layout file has (or, with "!", no longer has) a widget.
wait_for_widget() {  # [!] name seconds
    local negate=0
    if [[ $1 == "!" ]]; then negate=1; shift; fi
    local deadline=$((SECONDS + $2))
    while ((SECONDS < deadline)); do
        if grep -qE "^$1 " "$work/layout.txt" 2>/dev/null; then
            ((negate == 0)) && return 0
        else
            ((negate == 1)) && return 0
        fi
        sleep 0.2
    done
    return 1
}

point_of() {  # widget fx fy -> "x y" inside it
    local x y w h
    read -r x y w h <<<"$(rect "$1")"
    awk -v x="$x" -v y="$y" -v w="$w" -v h="$h" -v fx="$2" -v fy="$3" 'BEGIN { printf "%d %d", x + fx * w, y + fy * h }'
}

run_instrument_input() {
    command -v import >/dev/null 2>&1 || { echo "SKIP: imagemagick's import is not installed"; exit 77; }
    start_xvfb
    cp "$data/red_plastic_coarse.json" "$work/scene.json"
    start_interactive "$work/scene.json" --size 1400x800
    local x y

    step "C splits the viewport into A | B"
    keys c
    wait_for_widget pane.1 10 || fail "C did not split the viewport"
    sleep 0.5
    capture split
    expect "the two halves differ" differ "$(pane_crop "$work/split.png" "$work/layout.txt" 0)" \
        "$(pane_crop "$work/split.png" "$work/layout.txt" 1)" 0.005
    expect "B (Blinn-Phong) has the wider highlight" narrower "$(pane_crop "$work/split.png" "$work/layout.txt" 1)" \
        "$(pane_crop "$work/split.png" "$work/layout.txt" 0)"
    step "S in A | B saves both panes, side by side"
    pointer_to_viewport
    shot split_viewport
    convert "$work/split_viewport.png" -crop 50%x100% +repage "$work/split_viewport_%d.png"
    expect "the screenshot's halves differ as the panes do" differ "$work/split_viewport_0.png" \
        "$work/split_viewport_1.png" 0.005
    expect "its right half (B, Blinn-Phong) has the wider highlight" narrower "$work/split_viewport_1.png" \
        "$work/split_viewport_0.png"
    keys d
    wait_for_widget pane.2 10 || fail "D did not add the |A - B| pane"
    wait_for_widget difference.legend 10 || fail "no heat map legend"
    sleep 0.5
    capture split_difference
    expect "D adds the heat map with its dark-to-bright scale" heat-legend \
        "$(crop_of "$work/split_difference.png" "$work/layout.txt" difference.legend)"
    keys d c
    wait_for_widget ! pane.1 10 || fail "C again did not join the halves"
    step "Ctrl+click probes the point under the cursor"
    read -r x y <<<"$(point_of pane.0 0.58 0.42)"
    xdotool mousemove --window "$wid" "$x" "$y"
    sleep 0.3
    xdotool keydown ctrl mousedown 1
    sleep 0.2
    xdotool mouseup 1 keyup ctrl
    wait_for_widget probe.legend 15 || fail "Ctrl+click did not probe"
    sleep 0.5
    capture ctrl_probe
    # shellcheck disable=SC2086
    expect "the probe legend shows the five vector colours" colours \
        "$(crop_of "$work/ctrl_probe.png" "$work/layout.txt" probe.legend)" $probe_colours

    step "the probe tool (V): a plain click probes another point"
    keys v
    read -r x y <<<"$(point_of pane.0 0.66 0.30)"  # clear of the probe window (lower left)
    click_at "$x" "$y"
    sleep 0.5
    capture tool_probe
    expect "the vectors moved to the new point" differ "$(crop_of "$work/ctrl_probe.png" "$work/layout.txt" pane.0)" \
        "$(crop_of "$work/tool_probe.png" "$work/layout.txt" pane.0)" 0.001
    keys v
    pointer_to_viewport

    step "term views: keys 4, 5, 6 show one term each and 7 the sum"
    keys 4
    shot ambient
    keys 5
    shot diffuse
    keys 6
    shot specular
    keys 7
    shot sum
    expect "ambient + diffuse + specular = the sum, pixel by pixel" sum "$work/ambient.png" "$work/diffuse.png" \
        "$work/specular.png" "$work/sum.png"
    expect "the ambient term alone is one flat colour" faceted "$work/ambient.png"
    expect "the diffuse term alone differs from the sum" differ "$work/diffuse.png" "$work/sum.png" 0.01
    click_widget terms.diffuse
    pointer_to_viewport
    shot diffuse_button
    expect "the panel's 'diffuse' button shows the same as key 5" same "$work/diffuse.png" "$work/diffuse_button.png"
    keys 7

    kill "$app_pid" 2>/dev/null || true
    wait "$app_pid" 2>/dev/null || true
    app_pid=""

    step "lecture mode: PageDown and PageUp step through the lecture"
    rm -f "$work/layout.txt"
    start_interactive --size 1400x800 --open lecture
    sleep 1
    local first second back
    first=$(xdotool getwindowname "$wid")
    pointer_to_viewport
    xdotool key --clearmodifiers Next
    sleep 1.5
    second=$(xdotool getwindowname "$wid")
    xdotool key --clearmodifiers Prior
    sleep 1.5
    back=$(xdotool getwindowname "$wid")
    echo "titles: '$first' -> '$second' -> '$back'"
    [[ "$first" == *01-* ]] || fail "lecture mode did not open its first step"
    [[ "$second" == *02-* ]] || fail "PageDown did not move to the second step"
    [[ "$back" == "$first" ]] || fail "PageUp did not return to the first step"
    completed=1
}

run_live_shaders() {
    command -v import >/dev/null 2>&1 || { echo "SKIP: imagemagick's import is not installed"; exit 77; }
    local shaders_src
    shaders_src=$(realpath "$data/../../../shaders")
    [[ -f "$shaders_src/surface.frag" ]] || fail "no shaders/ next to the tests ($shaders_src)"
    start_xvfb
    mkdir -p "$work/shaders"
    cp "$shaders_src"/*.glsl "$shaders_src"/*.vert "$shaders_src"/*.frag "$work/shaders/"
    cp "$work/shaders/surface.frag" "$work/surface.frag.good"
    start_interactive "$data/red_plastic_coarse.json" --size 1400x800 --shader-dir "$work/shaders" --watch-shaders --open shaders
    pointer_to_viewport
    shot before

    step "a syntax error is shown in red; the last good program keeps drawing"
    printf '\nthis line is not GLSL\n' >>"$work/shaders/surface.frag"
    wait_for_widget shaders.error 20 || fail "the compile error was not shown"
    sleep 0.5
    capture broken
    expect "the error text is red" reddish "$(crop_of "$work/broken.png" "$work/layout.txt" shaders.error)" 40
    expect "the object is still drawn" lit "$(crop_of "$work/broken.png" "$work/layout.txt" viewport)"
    shot broken_viewport
    expect "the viewport shows what it showed before the error" same "$work/before.png" "$work/broken_viewport.png"

    step "a valid edit reloads: red and blue swapped in the fragment shader"
    sed 's/o_color = vec4(color, 1\.0);/o_color = vec4(color.bgr, 1.0);/' "$work/surface.frag.good" >"$work/shaders/surface.frag"
    grep -q "color.bgr" "$work/shaders/surface.frag" || fail "the test's edit did not apply to surface.frag"
    wait_for_widget ! shaders.error 20 || fail "the error stayed after the fix"
    sleep 0.5
    shot swapped
    expect "the reloaded shader changed the picture" differ "$work/before.png" "$work/swapped.png" 0.05
    completed=1
}

# Each run_* ends by setting this, so a run that stops half-way (an expansion error abandons the
# whole command without tripping set -e) can never be reported as passed.
completed=0
# ---- false-colour term views -----------------------------------------------------------

# "R G B" mean of a rectangle (FILE@X,Y,W,H), from shadelab_false_color_check.
mean_of() {
    "$SHADELAB_FALSE_COLOR_CHECK" mean "$1" || fail "cannot measure $1"
}

# Checks an awk condition on the mean colour (r, g, b in 0..255) of a rectangle.
expect_mean() {  # description crop condition
    local m
    m=$(mean_of "$2")
    if awk -v m="$m" 'BEGIN { split(m, c, " "); r = c[1]; g = c[2]; b = c[3]; exit !('"$3"') }'; then
        echo "ok: $1 (mean $m)"
    else
        fail "$1: mean colour $m of $2 does not satisfy $3"
    fi
}

# A square box of side S*R centred at (CX + FX*R, CY + FY*R) of the sphere (centre CX,CY, radius R in
# window pixels) in pane 0 of a layout file, as FILE@X,Y,W,H.
sphere_box() {  # png layout fx fy [side]
    local x y w h
    read -r x y w h <<<"$(irect falsecolor.image.0 "$2")"
    # A unit sphere 4 units from the eye under a 45 degree vertical field of view: its outline's
    # radius is tan(asin(1/4)) / tan(22.5 degrees) of half the pane's height.
    awk -v f="$1" -v x="$x" -v y="$y" -v w="$w" -v h="$h" -v fx="$3" -v fy="$4" -v s="${5:-0.12}" 'BEGIN {
        r = 0.6233 * h / 2; cx = x + w / 2; cy = y + h / 2; side = s * r; if (side < 3) side = 3
        printf "%s@%d,%d,%d,%d", f, cx + fx * r - side / 2, cy + fy * r - side / 2, side, side }'
}

run_false_color() {
    [[ -n "${SHADELAB_FALSE_COLOR_CHECK:-}" && -x "${SHADELAB_FALSE_COLOR_CHECK:-}" ]] ||
        fail "SHADELAB_FALSE_COLOR_CHECK must name shadelab_false_color_check (CTest sets it)"
    start_xvfb
    local scene="$data/false_color_lights.json"

    step "n·l of light 1 (a sun from +x): lit side warm, unlit side blue, the terminator black"
    scripted ndotl 6 "$scene" --view n-dot-l --view-light 1
    grep -qE "^falsecolor.image.0 " "$work/ndotl.txt" || fail "the view's picture is not in pane 0"
    expect_mean "the right half (n·l near 0.6) is bright and warm" "$(sphere_box "$work/ndotl.png" "$work/ndotl.txt" 0.6 0)" \
        "r > 180 && r > b + 80"
    expect_mean "the left half (n·l near -0.6) is blue" "$(sphere_box "$work/ndotl.png" "$work/ndotl.txt" -0.6 0)" \
        "b > 150 && b > r + 60"
    # Just right of the terminator (n·l from 0 to about 0.05): the map's zero colour, black; just left
    # of it the unlit blue starts at once.
    expect_mean "the terminator (n·l = 0+) has the map's zero colour, black" \
        "$(sphere_box "$work/ndotl.png" "$work/ndotl.txt" 0.03 0 0.03)" "r < 45 && g < 45 && b < 45"
    expect_mean "just across the terminator (n·l = 0-) is already clearly blue" \
        "$(sphere_box "$work/ndotl.png" "$work/ndotl.txt" -0.03 0 0.03)" "b > 100 && b > r + 60"
    expect_mean "the background is the no-data grey" "$(sphere_box "$work/ndotl.png" "$work/ndotl.txt" -1.35 -1.3 0.15)" \
        "r > 80 && r < 100 && g > 80 && g < 100 && b > 80 && b < 100"
    # shellcheck disable=SC2046
    expect "the scale bar runs from the map's -1 (light blue) through 0 (black) to 1 (pale yellow)" colours \
        "$(crop_of "$work/ndotl.png" "$work/ndotl.txt" falsecolor.legend.0)" 153,217,255 0,0,0 255,247,179

    step "normals as colours: -x, +x, +y and +z"
    scripted normal 6 "$scene" --view normal
    expect_mean "the left side faces -x (little red)" "$(sphere_box "$work/normal.png" "$work/normal.txt" -0.75 0)" "r < 80"
    expect_mean "the right side faces +x (red)" "$(sphere_box "$work/normal.png" "$work/normal.txt" 0.75 0)" "r > 175"
    expect_mean "the top faces +y (green)" "$(sphere_box "$work/normal.png" "$work/normal.txt" 0 -0.75)" "g > 175"
    expect_mean "the centre faces the eye, +z (blue)" "$(sphere_box "$work/normal.png" "$work/normal.txt" 0 0)" \
        "b > 230 && r > 110 && r < 146 && g > 110 && g < 146"

    step "spot factor of light 2: 1 inside the 6 degree cone, 0 outside"
    scripted spot 6 "$scene" --view spot --view-light 2
    expect_mean "inside the cone: the top of the map (yellow)" "$(sphere_box "$work/spot.png" "$work/spot.txt" 0 0)" \
        "r > 200 && g > 190 && b < 100"
    expect_mean "outside the cone: the bottom of the map (dark violet)" "$(sphere_box "$work/spot.png" "$work/spot.txt" 0.8 0)" \
        "r < 110 && g < 40 && b > 50"

    step "attenuation 1/A(d) of light 2: largest nearest the light; light 1 (directional) has none"
    scripted attenuation 6 "$scene" --view attenuation --view-light 2
    local centre edge
    centre=$(mean_of "$(sphere_box "$work/attenuation.png" "$work/attenuation.txt" 0 0)")
    edge=$(mean_of "$(sphere_box "$work/attenuation.png" "$work/attenuation.txt" 0.85 0)")
    echo "attenuation: centre $centre, edge $edge"
    awk -v c="$centre" -v e="$edge" 'BEGIN { split(c, a, " "); split(e, b, " "); exit !(a[1] > 200 && a[2] > 190 && b[1] < a[1] - 30) }' ||
        fail "the nearest point is not the top of the scale, or the far edge is not darker"
    scripted sun_attenuation 6 "$scene" --view attenuation --view-light 1
    expect_mean "a directional light's attenuation is shown as no data" \
        "$(sphere_box "$work/sun_attenuation.png" "$work/sun_attenuation.txt" 0 0 0.3)" \
        "r > 80 && r < 100 && g > 80 && g < 100 && b > 80 && b < 100"

    step "uv and texture views of a checker-mapped sphere (nearest, 8x8 squares, u = 0 at +z)"
    local textured="$data/false_color_textured.json"
    # Right of the centre u is small (0.06), left of it large (0.94); 0.3 up, v is 0.6.
    scripted uv 6 "$textured" --view uv
    expect_mean "uv right of the centre: little red, v = 0.6 in green" "$(sphere_box "$work/uv.png" "$work/uv.txt" 0.35 -0.3)" \
        "r < 40 && g > 130 && g < 175 && b < 10"
    expect_mean "uv left of the centre: u near 1 in red" "$(sphere_box "$work/uv.png" "$work/uv.txt" -0.35 -0.3)" \
        "r > 215 && g > 130 && g < 175 && b < 10"
    expect_mean "uv: the background is the no-data grey" "$(sphere_box "$work/uv.png" "$work/uv.txt" -1.35 -1.3 0.15)" \
        "r > 80 && r < 100 && g > 80 && g < 100 && b > 80 && b < 100"
    scripted texture 6 "$textured" --view texture
    # The texel unlit, as the file holds it: the dark square (44, 46, 52) and the light one (232, 230, 224).
    expect_mean "texture right of the centre: the checker's dark square, unlit" \
        "$(sphere_box "$work/texture.png" "$work/texture.txt" 0.35 -0.3)" "r > 38 && r < 50 && g > 40 && g < 52 && b > 46 && b < 58"
    expect_mean "texture left of the centre: the light square, though the sun lights the other side" \
        "$(sphere_box "$work/texture.png" "$work/texture.txt" -0.35 -0.3)" "r > 226 && g > 224 && b > 218"

    step "a bad --view or --view-light is refused"
    if "$shadelab" "$scene" --view n-dot-1 --screenshot "$work/bad.png" --frames 2 >"$work/bad.out" 2>&1; then
        fail "--view n-dot-1 was accepted"
    fi
    grep -q "expected n-dot-l, attenuation, spot, normal, uv, texture, distribution or fresnel" "$work/bad.out" || fail "no message: $(cat "$work/bad.out")"
    if "$shadelab" "$scene" --view spot --view-light 3 --screenshot "$work/bad.png" --frames 2 >"$work/bad.out" 2>&1; then
        fail "--view-light 3 was accepted for a scene of 2 lights"
    fi
    grep -q "view-light 3" "$work/bad.out" || fail "no message: $(cat "$work/bad.out")"

    step "keys: 8 shows n·l in a running explorer, 8 again the shaded picture"
    if command -v import >/dev/null 2>&1; then
        start_interactive "$scene" --size 1400x800
        pointer_to_viewport
        capture shaded
        keys 8
        wait_for_widget falsecolor.image.0 10 || fail "8 did not switch the n·l view on"
        sleep 1
        capture keyed_ndotl
        expect "8 replaces the shaded picture" differ "$(pane_crop "$work/shaded.png" "$work/layout.txt" 0)" \
            "$(pane_crop "$work/keyed_ndotl.png" "$work/layout.txt" 0)" 0.1
        keys 8
        wait_for_widget ! falsecolor.image.0 10 || fail "8 again did not switch the view off"
        sleep 1
        capture shaded_again
        expect "8 again gives back the shaded picture" close "$(pane_crop "$work/shaded.png" "$work/layout.txt" 0)" \
            "$(pane_crop "$work/shaded_again.png" "$work/layout.txt" 0)" 0.01
    else
        echo "(imagemagick's import is missing: the key step is left out)"
    fi
    completed=1
}

case "$mode" in
    startup) run_startup ;;
    controls) source "$(dirname "${BASH_SOURCE[0]}")/undo_steps.sh"; run_controls ;;
    instruments) run_instruments ;;
    instrument-input) run_instrument_input ;;
    live-shaders) run_live_shaders ;;
    false-color) run_false_color ;;
    document) source "$(dirname "${BASH_SOURCE[0]}")/document_mode.sh"; run_document ;;
    presentation) source "$(dirname "${BASH_SOURCE[0]}")/presentation_mode.sh"; run_presentation ;;
    wysiwyg) source "$(dirname "${BASH_SOURCE[0]}")/wysiwyg.sh"; run_wysiwyg ;;
    hall) source "$(dirname "${BASH_SOURCE[0]}")/lecture_hall.sh"; run_hall ;;
    objects) source "$(dirname "${BASH_SOURCE[0]}")/objects_select.sh"; run_objects ;;
    texture-slots) source "$(dirname "${BASH_SOURCE[0]}")/texture_slots.sh"; run_texture_slots ;;
    links) source "$(dirname "${BASH_SOURCE[0]}")/links.sh"; run_links ;;
    start-modes) source "$(dirname "${BASH_SOURCE[0]}")/start_modes.sh"; run_start_modes ;;
    *) fail "unknown mode $mode" ;;
esac
[[ $completed -eq 1 ]] || fail "the test stopped before its end"
failed=0
echo "window test '$mode' passed"
