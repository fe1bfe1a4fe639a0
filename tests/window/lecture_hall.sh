# lecture_hall.sh — sourced by run_window_tests.sh (mode "hall"): what a lecturer sets up once and
# expects back, and motion for slides.
#  * The high-contrast light theme, switched on from the View menu, makes the panel light (its mean
#    luminance in a whole-window screenshot) and is remembered for the next start.
#  * "Animate this field..." on the shininess slider's context menu writes an animated GIF of the
#    current scene without changing it; View > Record viewport records an orbit drag into a GIF.
#  * The window's size and place and the open instruments are remembered (display.json): moved and
#    resized with xdotool, quit in fullscreen (F11), started again without --size or --open, the window
#    comes back where it was before F11 with the A | B comparison open. A place off the screen is brought back onto it. A bad
#    display.json is named in a warning and kept as display.json.bad; a newer version's is left alone.

gif_size() {  # file -> "W H" from the GIF's logical screen descriptor
    local bytes
    bytes=$(od -An -tu1 -j6 -N4 "$1")
    read -r w0 w1 h0 h1 <<<"$bytes"
    echo "$((w0 + 256 * w1)) $((h0 + 256 * h1))"
}

window_geometry() {  # -> "X Y W H" of the explorer's window
    local X Y WIDTH HEIGHT
    eval "$(xdotool getwindowgeometry --shell "$wid" | grep -E '^(X|Y|WIDTH|HEIGHT)=')"
    echo "$X $Y $WIDTH $HEIGHT"
}

right_click_widget() {  # name
    local x y w h
    read -r x y w h <<<"$(rect "$1")"
    xdotool mousemove --window "$wid" "$(awk -v a="$x" -v b="$w" 'BEGIN { printf "%d", a + b / 2 }')" \
                                       "$(awk -v a="$y" -v b="$h" 'BEGIN { printf "%d", a + b / 2 }')"
    sleep 0.3
    xdotool mousedown 3
    sleep 0.2
    xdotool mouseup 3
    sleep 0.4
}

# A whole-window screenshot of a scripted run at 1000x640; prints the panel's rectangle (PNG pixels).
panel_shot() {  # name
    "$shadelab" "$data/red_plastic_coarse.json" --size 1000x640 --screenshot "$work/$1.png" --frames 5 >"$work/$1.out" 2>&1 ||
        fail "the scripted run for $1 failed: $(cat "$work/$1.out")"
    local vx vy vw vh
    IFS=, read -r vx vy vw vh <<<"$(sed -n 's/^shadelab: layout viewport=\([0-9,]*\) .*/\1/p' "$work/$1.out")"
    [[ -n "$vh" ]] || fail "no layout line for $1"
    echo "$((vx + vw + 4)),$((vy + 4)),$((1000 - vx - vw - 8)),$((vh - 8))"
}

run_hall() {
    start_xvfb
    local settings="$XDG_CONFIG_HOME/shadelab"

    step "the light theme: a dark panel, View > High-contrast light theme, quit; the next start has a light panel"
    rm -rf "$settings"
    expect "the dark theme's panel is dark" luminance "$work/dark.png@$(panel_shot dark)" 0 0.3
    start_interactive "$data/red_plastic_coarse.json" --size 1000x640
    click_widget menu.view
    wait_for_widget theme.menu_item 10 || fail "the View menu did not open"
    click_widget theme.menu_item
    sleep 0.5
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"
    grep -q '"light_theme": true' "$settings/display.json" || fail "display.json should hold the light theme: $(cat "$settings/display.json")"
    expect "the light theme's panel is light, after a restart" luminance "$work/light.png@$(panel_shot light)" 0.7 1
    rm -rf "$settings"

    step "Animate this field: the shininess slider's context menu writes a GIF of the scene and leaves it as it was"
    pushd "$work" >/dev/null
    start_interactive "$data/red_plastic_coarse.json" --size 1000x640
    popd >/dev/null
    local title_before
    title_before=$(xdotool getwindowname "$wid")
    right_click_widget shininess
    wait_for_widget animate.menu_item 10 || fail "no context menu on the shininess slider"
    click_widget animate.menu_item
    wait_for_widget animate.render 10 || fail "the Animate window did not open"
    click_widget animate.render
    wait_for_file "$work/animation.gif" 120 || fail "Render wrote no animation.gif: $(cat "$work/app.out")"
    for _ in $(seq 100); do grep -q "wrote .*animation.gif" "$work/app.out" && break; sleep 0.2; done
    grep "wrote .*animation.gif" "$work/app.out" || fail "the explorer did not say what it wrote: $(cat "$work/app.out")"
    grep -q "(30 frames at 25 fps" "$work/app.out" || fail "expected 30 frames at 25 fps"
    [[ "$(head -c 6 "$work/animation.gif")" == "GIF89a" ]] || fail "animation.gif is not a GIF89a"
    local vx vy vw vh
    read -r vx vy vw vh <<<"$(rect viewport)"
    echo "animation.gif: $(gif_size "$work/animation.gif") (viewport ${vw}x${vh})"
    [[ "$(gif_size "$work/animation.gif")" == "${vw%.*} ${vh%.*}" ]] || fail "the animation should have the viewport's size"
    grep -q "material.shininess = 8 ... material.shininess = 64" "$work/app.out" ||
        fail "the sweep should run from the scene's shininess 8 to 64"
    [[ "$(xdotool getwindowname "$wid")" == "$title_before" ]] || fail "rendering the animation changed the scene"

    step "Record viewport: an orbit drag between two clicks of View > Record viewport becomes a GIF"
    click_widget menu.view
    wait_for_widget record.menu_item 10 || fail "the View menu did not open"
    click_widget record.menu_item
    pointer_to_viewport
    xdotool mousedown 1
    for _ in $(seq 30); do xdotool mousemove_relative 6 0; sleep 0.05; done
    xdotool mouseup 1
    sleep 0.5
    click_widget menu.view
    click_widget record.menu_item
    wait_for_file "$work/shots/recording-001.gif" 60 || fail "no recording-001.gif: $(cat "$work/app.out")"
    for _ in $(seq 100); do grep -q "wrote .*recording-001.gif" "$work/app.out" && break; sleep 0.2; done
    grep "wrote .*recording-001.gif" "$work/app.out" || fail "the explorer did not say what it recorded"
    [[ "$(head -c 6 "$work/shots/recording-001.gif")" == "GIF89a" ]] || fail "the recording is not a GIF89a"
    [[ "$(gif_size "$work/shots/recording-001.gif")" == "${vw%.*} ${vh%.*}" ]] || fail "the recording should have the viewport's size"
    keys ctrl+z  # the orbit, so that quitting does not ask
    sleep 0.5
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"
    rm -rf "$settings"

    step "the window's size and place and the open instruments are remembered"
    start_interactive "$data/red_plastic_coarse.json" --size 1000x640 --open compare
    xdotool windowmove --sync "$wid" 150 90
    xdotool windowsize --sync "$wid" 1100 660
    sleep 1
    echo "window before quitting: $(window_geometry)"
    keys F11  # quitting in fullscreen keeps the windowed size and place, not the screen's
    sleep 1.5
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"
    cat "$settings/display.json"
    rm -f "$work/layout.txt"
    start_interactive "$data/red_plastic_coarse.json"
    sleep 1
    echo "window after the restart: $(window_geometry)"
    [[ "$(window_geometry)" == "150 90 1100 660" ]] || fail "the window should come back at 150,90 with 1100x660"
    wait_for_widget compare.window 10 || fail "the A | B comparison should be open again"
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"

    step "a remembered place off every monitor is brought back onto the screen"
    sed -i 's/"x": 150/"x": 5000/; s/"y": 90/"y": 3000/' "$settings/display.json"
    start_interactive "$data/red_plastic_coarse.json"
    sleep 1
    local x y w h
    read -r x y w h <<<"$(window_geometry)"
    echo "window: $x $y $w $h"
    ((x >= 0 && y >= 0 && x + w <= 1600 && y + h <= 900)) || fail "the window should lie on the 1600x900 screen"
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"

    step "a bad display.json is named and kept as display.json.bad; a newer version's is left alone"
    local bad='{"shadelab_display": 1, "ui_scale": "big", "light_theme": true}'
    printf '%s' "$bad" >"$settings/display.json"
    start_interactive "$data/red_plastic_coarse.json" --size 1000x640
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"
    grep "display.json: \"ui_scale\": expected a number" "$work/app.out" || fail "no warning naming the file and ui_scale: $(cat "$work/app.out")"
    [[ "$(cat "$settings/display.json.bad")" == "$bad" ]] || fail "display.json.bad should hold the bad text"
    grep -q '"light_theme": true' "$settings/display.json" || fail "the good field should be kept"
    local newer='{"shadelab_display": 2, "ui_scale": 2, "projector": "hall A"}'
    printf '%s' "$newer" >"$settings/display.json"
    start_interactive "$data/red_plastic_coarse.json" --size 1000x640
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"
    grep -q "newer" "$work/app.out" || fail "no warning about the newer version"
    [[ "$(cat "$settings/display.json")" == "$newer" ]] || fail "a newer version's display.json must not be written over"
    completed=1
}
