# links.sh — sourced by run_window_tests.sh (mode "links"): File > Copy link puts in the clipboard the
# link that `shadelab-render PRESET --link` prints, and the explorer opened on that link shows the
# preset's viewport, pixel for pixel. A scene with an OBJ of its own gets the Copy link dialog, whose
# Download opens Save as. The clipboard is read through Tk (python3-tk); without it that
# check is skipped and said so.

# The CLIPBOARD selection, as another X client sees it (empty when it cannot be read).
clipboard_text() {
    python3 - <<'PY' 2>/dev/null || true
import tkinter
root = tkinter.Tk()
root.withdraw()
try:
    print(root.clipboard_get(), end="")
except tkinter.TclError:
    pass
PY
}

run_links() {
    start_xvfb
    local preset url
    preset="$(realpath "$data/../../../examples")/spot-floor-objects.json"
    url=$("$(dirname "$shadelab")/shadelab-render" "$preset" --link) || fail "shadelab-render --link failed: $url"
    [[ $url == http*/index.html#scene=z* ]] || fail "unexpected link: $url"

    step "File > Copy link puts the preset's link in the clipboard"
    start_interactive "$preset" --size 1000x640
    pointer_to_viewport
    shot from_file
    click_widget menu.file
    wait_for_widget file.copy_link 10 || fail "the File menu did not open"
    click_widget file.copy_link
    if python3 -c "import tkinter" 2>/dev/null; then
        local copied="" waited
        # The explorer owns the selection once it has drawn the frame that handled the click.
        for waited in $(seq 50); do
            copied=$(clipboard_text)
            [[ -n $copied ]] && break
            sleep 0.2
        done
        [[ $copied == "$url" ]] || fail "the clipboard holds \"${copied:0:80}...\", not shadelab-render's link"
        echo "check: the clipboard holds the link (${#copied} characters)"
    else
        echo "skip: python3-tk is missing, so the clipboard is not read"
    fi
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"

    step "The explorer opened on the link shows the same viewport"
    start_interactive "$url" --size 1000x640
    # Untitled: the title names the scene but no file (a document's title ends its name with "(FILE)").
    [[ $(title_of) != *spot-floor-objects.json* ]] || fail "a link should open as an untitled scene: $(title_of)"
    pointer_to_viewport
    shot from_link
    expect "the link's viewport is the preset's" same "$work/from_file.png" "$work/from_link.png"
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"

    step "A scene with a model of its own: Copy link offers Download, which opens Save as"
    cp "$(dirname "$preset")/models/trefoil-knot.obj" "$work/mine.obj"
    sed 's|models/trefoil-knot.obj|mine.obj|' "$(dirname "$preset")/obj-nonuniform-scale.json" >"$work/mine.json"
    start_interactive "$work/mine.json" --size 1000x640
    click_widget menu.file
    wait_for_widget file.copy_link 10 || fail "the File menu did not open"
    click_widget file.copy_link
    wait_for_widget copy_link.download 10 || fail "Copy link did not offer Download for a scene with its own OBJ"
    if command -v import >/dev/null 2>&1; then capture copy_link_dialog; fi
    click_widget copy_link.download
    wait_for_widget save_as.path 10 || fail "Download did not open Save as"
    keys Escape
    wait_for_widget ! save_as.path 10 || fail "Escape did not close Save as"
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit"
    completed=1
}
