# undo_steps.sh — the undo and redo part of run_window_tests.sh's "controls" mode (sourced by it; uses
# its helpers). Each step is checked in the viewport screenshots: an undone edit gives back the
# picture from before it, byte for byte, and one slider drag or one orbit drag is one step however
# many frames it took.

# The x of shininess value $1 on the slider at x, w with grab size g (log scale 1..1000).
slider_x() {  # value x w g
    awk -v v="$1" -v x="$2" -v w="$3" -v g="$4" \
        'BEGIN { t = log(v) / log(1000); printf "%d", x + 2 + g / 2 + t * (w - 4 - g) + 0.5 }'
}

run_undo_steps() {  # x y w h grab of the shininess slider
    local x=$1 y=$2 w=$3 h=$4 grab=$5 row vx vy vw vh
    row=$(awk -v y="$y" -v h="$h" 'BEGIN { printf "%d", y + h / 2 }')

    step "undo: Ctrl+Z takes back the Flat button, Ctrl+Shift+Z and Ctrl+Y redo it"
    keys ctrl+z
    shot undo_flat
    expect "Ctrl+Z after the Flat button gives back the smooth picture" same "$work/blinn_slider_s8.png" "$work/undo_flat.png"
    keys ctrl+shift+z
    shot redo_flat
    expect "Ctrl+Shift+Z redoes the Flat button" same "$work/blinn_flat.png" "$work/redo_flat.png"
    keys ctrl+z ctrl+y
    shot redo_flat_y
    expect "Ctrl+Y redoes too" same "$work/blinn_flat.png" "$work/redo_flat_y.png"
    keys ctrl+z
    shot smooth_again
    expect "and Ctrl+Z takes it back again" same "$work/blinn_slider_s8.png" "$work/smooth_again.png"

    step "undo: one slider drag over many frames is one step"
    xdotool mousemove --window "$wid" "$(slider_x 8 "$x" "$w" "$grab")" "$row"
    sleep 0.3
    xdotool mousedown 1
    for value in 12 20 35 60 100 160 200; do
        xdotool mousemove --window "$wid" "$(slider_x "$value" "$x" "$w" "$grab")" "$row"
        sleep 0.15
    done
    xdotool mouseup 1
    sleep 0.3
    pointer_to_viewport
    shot dragged
    expect "the drag raised the shininess" narrower "$work/smooth_again.png" "$work/dragged.png"
    keys ctrl+z
    shot drag_undone
    expect "one Ctrl+Z undoes the whole drag" same "$work/smooth_again.png" "$work/drag_undone.png"
    keys ctrl+shift+z
    shot drag_redone
    expect "Ctrl+Shift+Z redoes the whole drag" same "$work/dragged.png" "$work/drag_redone.png"

    step "undo: an orbit drag in the viewport is one step"
    read -r vx vy vw vh <<<"$(rect viewport)"
    local cx cy
    cx=$(awk -v a="$vx" -v b="$vw" 'BEGIN { printf "%d", a + b / 2 }')
    cy=$(awk -v a="$vy" -v b="$vh" 'BEGIN { printf "%d", a + b / 2 }')
    xdotool mousemove --window "$wid" "$cx" "$cy"
    sleep 0.3
    xdotool mousedown 1
    for dx in 20 40 60 80 100; do
        xdotool mousemove --window "$wid" "$((cx + dx))" "$cy"
        sleep 0.15
    done
    xdotool mouseup 1
    sleep 0.3
    pointer_to_viewport
    shot orbited
    expect "the orbit moved the camera" differ "$work/dragged.png" "$work/orbited.png" 0.005
    keys ctrl+z
    shot orbit_undone
    expect "one Ctrl+Z undoes the whole orbit" same "$work/dragged.png" "$work/orbit_undone.png"
}
