# texture_slots.sh — sourced by run_window_tests.sh (mode "texture-slots"): the panel's texture slots
# on the crate. Clear takes the diffuse map off (the wood goes, the picture changes), Ctrl+Z puts it
# back byte for byte, and a file that cannot be read is refused with the loader's message while the
# picture stays as it was.

run_texture_slots() {
    start_xvfb
    local crate
    crate="$(realpath "$data/../../../examples")/crate.json"
    start_interactive "$crate" --size 1400x880
    wait_for_widget texture.diffuse.clear 20 || fail "the diffuse slot's Clear button is not in the panel"
    grep -qE "^texture.diffuse.thumbnail " "$work/layout.txt" || fail "no thumbnail in the diffuse slot"
    pointer_to_viewport
    shot crate

    step "Clear takes the diffuse map off; Ctrl+Z puts it back"
    click_widget texture.diffuse.clear
    # The edit marks the document modified in the frame that applied the click: wait for that, not a
    # fixed time, as a loaded machine draws slowly.
    local waited
    for waited in $(seq 75); do [[ $(title_of) == *modified* ]] && break; sleep 0.2; done
    [[ $(title_of) == *modified* ]] || fail "Clear did not change the document: $(title_of)"
    pointer_to_viewport
    shot cleared
    expect "without the wood the crate looks different" differ "$work/crate.png" "$work/cleared.png" 0.05
    keys ctrl+z
    shot undone
    expect "Ctrl+Z gives back the textured crate" same "$work/crate.png" "$work/undone.png"

    step "Open... with a file that is not there changes nothing"
    click_widget texture.diffuse.open
    wait_for_widget texture.dialog.path 15 || fail "Open... showed no dialog"
    sleep 0.3  # the field takes the keyboard in the frame after the dialog appears
    keys ctrl+a
    xdotool type --delay 30 "textures/no-such-wood.png"
    keys Return
    wait_for_widget texture.dialog.refusal 15 || fail "the dialog showed no refusal for the missing file"
    # The dialog with its message, for a person to look at (kept with SHADELAB_WINDOW_TEST_KEEP=1).
    if command -v import >/dev/null 2>&1; then capture refused_dialog; fi
    keys Escape
    pointer_to_viewport
    shot refused
    expect "the refused file left the crate as it was" same "$work/crate.png" "$work/refused.png"
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"
    completed=1
}
