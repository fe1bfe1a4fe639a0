# wysiwyg.sh — the "wysiwyg" mode of run_window_tests.sh (sourced by it; uses its helpers).
#
# What the window shows is what shadelab-render saves: for a preset with linear output and for the
# same preset with "output": {"srgb": true}, the viewport's pixels in a whole-window screenshot agree
# with shadelab-render's PNG of the preset at the viewport's size within 1/255 per channel, and the
# explorer names the encoding it displays. The two encodings' windows differ (the sRGB one is
# brighter), so the check cannot pass by showing the same picture twice.

run_wysiwyg() {
    local render preset encoding layout x y w h
    render="$(dirname "$shadelab")/shadelab-render"
    start_xvfb
    for encoding in linear srgb; do
        step "the window shows what shadelab-render writes ($encoding output)"
        preset="$work/$encoding.json"
        if [[ $encoding == srgb ]]; then
            sed 's/"background": \[\([^]]*\)\]/"background": [\1], "output": { "srgb": true }/' \
                "$data/red_plastic_coarse.json" >"$preset"
            grep -q '"srgb": true' "$preset" || fail "could not make the sRGB preset"
        else
            cp "$data/red_plastic_coarse.json" "$preset"
        fi
        "$shadelab" "$preset" --size 960x640 --screenshot "$work/$encoding-window.png" --frames 4 |
            tee "$work/$encoding.out"
        layout=$(sed -n 's/^shadelab: layout viewport=\([0-9,]*\) .*/\1/p' "$work/$encoding.out")
        [[ -n "$layout" ]] || fail "no layout line"
        grep -q "display=$encoding" "$work/$encoding.out" || fail "the explorer does not say it displays $encoding values"
        IFS=, read -r x y w h <<<"$layout"
        "$render" "$preset" --size "${w}x${h}" -o "$work/$encoding-render.png" >/dev/null
        expect "the viewport matches shadelab-render's PNG within 1/255 ($encoding)" within \
            "$work/$encoding-window.png@$x,$y,$w,$h" "$work/$encoding-render.png" 1
    done
    expect "the sRGB window is not the linear one" differ "$work/srgb-render.png" "$work/linear-render.png" 0.5
    completed=1
}
