# presentation_mode.sh — sourced by run_window_tests.sh (mode "presentation"): the explorer in front
# of a room. Tab leaves only the scene (the viewport fills the window, and Tab again brings the panel
# back), Ctrl+= / Ctrl+0 scale the widgets and back, F11 fills the screen and gives the window back
# its size, and the UI scale is remembered in the settings folder (display.json) for the next start.

# Waits up to 10 s until the layout file's line `name` differs from `old`; prints the new value.
layout_changed_from() {  # name old
    local deadline=$((SECONDS + 10)) now
    while ((SECONDS < deadline)); do
        now=$(grep -E "^$1 " "$work/layout.txt" 2>/dev/null | cut -d' ' -f2-)
        if [[ -n "$now" && "$now" != "$2" ]]; then echo "$now"; return 0; fi
        sleep 0.2
    done
    echo "$2"
}

# Like layout_changed_from, but for keys pressed in a row: once the line has changed, waits until it
# has held still for a second, so that a loaded machine which handles the presses one frame apart
# is not read half-way (up to 10 s more).
layout_settled_from() {  # name old
    local now last deadline=$((SECONDS + 10))
    now=$(layout_changed_from "$1" "$2")
    while ((SECONDS < deadline)); do
        last=$now
        sleep 1
        now=$(grep -E "^$1 " "$work/layout.txt" 2>/dev/null | cut -d' ' -f2-)
        [[ -z "$now" ]] && now=$last
        [[ "$now" == "$last" ]] && break
    done
    echo "$now"
}

window_size() {  # -> "W H" of the explorer's window
    local WIDTH HEIGHT
    eval "$(xdotool getwindowgeometry --shell "$wid" | grep -E '^(WIDTH|HEIGHT)=')"
    echo "$WIDTH $HEIGHT"
}

run_presentation() {
    start_xvfb
    start_interactive "$data/red_plastic_coarse.json" --size 1200x700
    pointer_to_viewport
    local before after vx vy vw vh
    before=$(rect viewport)

    step "Tab leaves only the scene: the viewport fills the whole window"
    keys Tab
    after=$(layout_changed_from viewport "$before")
    echo "viewport: $before -> $after"
    read -r vx vy vw vh <<<"$after"
    awk -v x="$vx" -v y="$vy" -v w="$vw" -v h="$vh" 'BEGIN { exit !(x == 0 && y == 0 && w == 1200 && h == 700) }' ||
        fail "with Tab the viewport should be the whole 1200x700 window, got $after"
    keys Tab
    after=$(layout_changed_from viewport "$after")
    [[ "$after" == "$before" ]] || fail "Tab again should bring the panel back ($before), got $after"

    step "Ctrl+= three times scales the text and the widgets (x1.95), Ctrl+0 gives the usual size back"
    local grab scaled reset text text_scaled
    grab=$(rect grab_min_size)
    text=$(rect text_height)
    keys ctrl+equal ctrl+equal ctrl+equal
    scaled=$(layout_settled_from grab_min_size "$grab")
    text_scaled=$(rect text_height)
    echo "grab_min_size: $grab -> $scaled; text height: $text -> $text_scaled px"
    awk -v a="$grab" -v b="$scaled" 'BEGIN { r = b / a; exit !(r > 1.85 && r < 2.05) }' ||
        fail "Ctrl+= x3 should scale the widgets by 1.95, got $grab -> $scaled"
    # The font is rebuilt at the new size, so its pixel height rounds: about double, not exactly.
    awk -v a="$text" -v b="$text_scaled" 'BEGIN { r = b / a; exit !(r > 1.8 && r < 2.1) }' ||
        fail "Ctrl+= x3 should about double the text height, got $text -> $text_scaled px"
    keys ctrl+0
    reset=$(layout_changed_from grab_min_size "$scaled")
    [[ "$reset" == "$grab" ]] || fail "Ctrl+0 should give back $grab, got $reset"

    step "F11 fills the screen, F11 again gives the window its size back"
    local size full
    size=$(window_size)
    keys F11
    sleep 1.5
    full=$(window_size)
    echo "window: $size -> $full"
    [[ "$full" == "1600 900" ]] || fail "F11 should fill the 1600x900 screen, got $full"
    keys F11
    sleep 1.5
    [[ "$(window_size)" == "$size" ]] || fail "F11 again should give back $size, got $(window_size)"

    step "the UI scale is remembered: Ctrl+= twice, quit, start again"
    keys ctrl+equal ctrl+equal
    scaled=$(layout_settled_from grab_min_size "$grab")
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"
    [[ -s "$XDG_CONFIG_HOME/shadelab/display.json" ]] || fail "no display.json in $XDG_CONFIG_HOME/shadelab"
    grep -q '"ui_scale": 1.5625' "$XDG_CONFIG_HOME/shadelab/display.json" ||
        fail "display.json should hold the scale 1.5625: $(cat "$XDG_CONFIG_HOME/shadelab/display.json")"
    rm -f "$work/layout.txt"
    start_interactive "$data/red_plastic_coarse.json" --size 1200x700
    wait_for_widget grab_min_size 10 || fail "no grab_min_size after the restart"
    sleep 1
    echo "grab_min_size after the restart: $(rect grab_min_size) (before: $scaled)"
    [[ "$(rect grab_min_size)" == "$scaled" ]] || fail "the restarted explorer should have the scale of the last run"
    keys ctrl+0
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"
    completed=1
}
