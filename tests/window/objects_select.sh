# objects_select.sh — sourced by run_window_tests.sh (mode "objects"): a scene of two objects. The
# normal glyphs are drawn on both. The first object starts selected and outlined; a click on the second selects it (the
# layout file's "selection.<index>.pane0" line moves to it) and moves the outline; a click on the
# background and an orbit drag that starts on the first object keep the selection. A right click opens
# the viewport's context menu (viewport_menu.h), whose entries select and set the model. The outline is an
# explorer overlay: the window shows it, the viewport screenshot (S) does not.

outline_colour="255,160,40"  # selection_outline.cpp: kOutlineColour

# Waits up to 10 s until the layout file's line `name` exists; fails naming `what` otherwise.
expect_selection() {  # index what
    wait_for_widget "selection.$1.pane0" 10 || fail "$2: no outline of object $1 in the layout file ($(grep '^selection' "$work/layout.txt" || echo none))"
    echo "selected: object $1 ($(rect "selection.$1.pane0"))"
}

run_objects() {
    start_xvfb

    step "the normal glyphs are drawn on every object, each with its own transform"
    scripted normals 6 "$data/two_objects.json" --open normals
    local px py pw ph
    read -r px py pw ph <<<"$(irect pane.0 "$work/normals.txt")"
    # The per-face glyphs' colour (mesh_overlays.cpp), in the left half (the ball) and the right (the cube).
    expect "face normals on the ball" colours "$work/normals.png@$px,$py,$((pw / 2)),$ph" 255,170,80
    expect "face normals on the cube" colours "$work/normals.png@$((px + pw / 2)),$py,$((pw / 2)),$ph" 255,170,80

    start_interactive "$data/two_objects.json" --size 1200x700
    pointer_to_viewport

    step "the first object starts selected and outlined"
    expect_selection 0 "at start"
    if command -v import >/dev/null 2>&1; then
        sleep 0.5
        capture start
        expect "the outline of the red ball is drawn in the window" colours \
            "$(crop_of "$work/start.png" "$work/layout.txt" selection.0.pane0)" "$outline_colour"
    fi

    step "a click on the cube selects it"
    local cx cy
    read -r cx cy <<<"$(point_of pane.0 0.74 0.52)"
    click_at "$cx" "$cy"
    expect_selection 1 "after clicking the cube"
    wait_for_widget ! selection.0.pane0 10 || fail "the red ball is still outlined"

    step "the outline is in the window, not in the viewport screenshot (S)"
    pointer_to_viewport
    shot selected
    expect "the viewport screenshot has no outline" no-colour "$work/selected.png" "$outline_colour"
    if command -v import >/dev/null 2>&1; then
        sleep 0.5
        capture selected_window
        expect "the window shows the cube's outline" colours \
            "$(crop_of "$work/selected_window.png" "$work/layout.txt" selection.1.pane0)" "$outline_colour"
    fi

    step "a click on the background keeps the selection"
    read -r cx cy <<<"$(point_of pane.0 0.5 0.12)"
    click_at "$cx" "$cy"
    sleep 1
    expect_selection 1 "after clicking the background"

    step "an orbit drag that starts on the ball does not select it"
    local bx by
    read -r bx by <<<"$(point_of pane.0 0.25 0.5)"
    xdotool mousemove --window "$wid" "$bx" "$by"
    sleep 0.3
    xdotool mousedown 1
    sleep 0.2
    xdotool mousemove --window "$wid" "$((bx + 40))" "$by"
    sleep 0.2
    xdotool mousemove --window "$wid" "$((bx + 80))" "$((by + 10))"
    sleep 0.2
    xdotool mouseup 1
    sleep 1.5
    expect_selection 1 "after the orbit drag"
    grep -qE "^selection\.0\." "$work/layout.txt" && fail "the drag selected the ball"

    step "Ctrl+Z undoes the orbit, not the selection; a click on the ball then selects it"
    pointer_to_viewport
    keys ctrl+z
    sleep 1
    expect_selection 1 "after Ctrl+Z"
    click_at "$bx" "$by"
    expect_selection 0 "after clicking the ball"

    step "a right click on the cube opens the viewport's menu; its Select entry selects the cube, its GGX entry sets the model"
    read -r cx cy <<<"$(point_of pane.0 0.74 0.52)"
    xdotool mousemove --window "$wid" "$cx" "$cy"
    sleep 0.3
    xdotool click 3
    wait_for_widget viewport_menu.select 10 || fail "a right click on the viewport opened no menu"
    click_widget viewport_menu.select
    expect_selection 1 "after the menu's Select on the cube"
    wait_for_widget ! viewport_menu 10 || fail "the menu stayed open after its entry was chosen"
    xdotool mousemove --window "$wid" "$cx" "$cy"
    sleep 0.3
    xdotool click 3
    wait_for_widget viewport_menu.model.ggx 10 || fail "the second right click opened no menu"
    click_widget viewport_menu.model.ggx
    local deadline=$((SECONDS + 10))
    until [[ $(title_of) == *modified* ]]; do
        ((SECONDS < deadline)) || fail "the menu's GGX did not change the scene (title: $(title_of))"
        sleep 0.2
    done
    echo "after the menu's GGX: $(title_of)"
    completed=1
}
