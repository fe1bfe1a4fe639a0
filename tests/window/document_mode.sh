# document_mode.sh — the "document" mode of run_window_tests.sh (sourced by it; uses its helpers).
#
# (a) A preset whose OBJ is missing (from the command line) or garbage (through File > Open) opens
#     with a red banner naming the file and the reason in the words shadelab-render prints for it (and
#     the same line on stderr), no object drawn, a title without "modified"; Ctrl+S writes the preset
#     back with the mesh reference exactly as it was. In a scene of two objects whose second OBJ is
#     missing, the first is drawn, and the second is marked in the viewport and flagged in the Objects
#     list.
#     A recent list or imgui.ini that cannot be written is reported on stderr.
# (b) An example opens read-only (the title says so); Ctrl+S leaves the example byte for byte as it
#     was and, through Save As, writes the copy into $XDG_DATA_HOME/shadelab/presets; Save As into
#     the examples folder is refused and changes nothing.

# shadelab-render's error for a preset, without its "shadelab-render: " prefix.
render_error() {  # preset
    "$render" "$1" -o "$work/render.png" 2>"$work/render.err" && fail "shadelab-render accepted $1"
    sed -n 's/^shadelab-render: //p' "$work/render.err" | head -n1
}

# The "mesh" object of a preset, and its "obj" string, as JSON text (python3 is in every Debian).
mesh_of() { python3 -c 'import json, sys; print(json.dumps(json.load(open(sys.argv[1]))["mesh"], sort_keys=True))' "$1"; }
obj_of() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["mesh"]["obj"])' "$1"; }

wait_for_line() {  # pattern file seconds
    local deadline=$((SECONDS + $3))
    until grep -qF -- "$1" "$2" 2>/dev/null; do
        ((SECONDS < deadline)) || return 1
        sleep 0.2
    done
}

quit_explorer() {
    keys ctrl+q
    wait_for_exit "Ctrl+Q did not quit an unmodified document"
}

run_document() {
    command -v import >/dev/null 2>&1 || { echo "SKIP: imagemagick's import is not installed"; exit 77; }
    command -v python3 >/dev/null 2>&1 || { echo "SKIP: python3 is not installed"; exit 77; }
    local examples mine message title
    render="$(dirname "$shadelab")/shadelab-render"
    examples=$(realpath "$data/../../../examples")
    export XDG_DATA_HOME="$work/data"
    mine="$work/mine"
    mkdir -p "$mine/models"
    start_xvfb

    step "a preset whose OBJ is missing opens from the command line with the banner"
    sed 's|"mesh": { "shape": "sphere", "detail": 10 }|"mesh": { "obj": "models/missing.obj" }|' \
        "$data/red_plastic_coarse.json" >"$mine/missing.json"
    message=$(render_error "$mine/missing.json")
    echo "shadelab-render: $message"
    [[ "$message" == *missing.obj* ]] || fail "shadelab-render's message does not name the OBJ: $message"
    scripted missing 5 "$mine/missing.json"
    grep -q "^model_error.banner " "$work/missing.txt" || fail "no banner for the missing OBJ"
    grep -qxF "shadelab: $message" "$work/missing.out" || fail "stderr differs from shadelab-render: $(cat "$work/missing.out")"

    step "in a scene of two objects whose second OBJ is missing, the first still draws and the second is marked"
    python3 - "$data/two_objects.json" "$mine/two_missing.json" <<'EOF_JSON'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["objects"][1]["mesh"] = {"obj": "models/gone.obj"}
json.dump(scene, open(sys.argv[2], "w"), indent=2)
EOF_JSON
    scripted two_missing 6 "$mine/two_missing.json"
    grep -q "^model_error.banner " "$work/two_missing.txt" || fail "no banner for the missing OBJ"
    local px py pw ph bx by bw bh
    read -r px py pw ph <<<"$(irect pane.0 "$work/two_missing.txt")"
    read -r bx by bw bh <<<"$(irect model_error.banner "$work/two_missing.txt")"
    # The left half of the pane below the banner: the red ball, which does not depend on the OBJ.
    expect "the red ball is drawn although the cube's model did not load" lit \
        "$work/two_missing.png@$px,$((by + bh + 4)),$((pw / 2)),$((py + ph - by - bh - 8))"
    grep -q "^model_error.marker.1 " "$work/two_missing.txt" || fail "the cube's place is not marked in the viewport"
    grep -q "^objects.not_loaded.1 " "$work/two_missing.txt" || fail "the Objects list does not flag the cube"
    grep -q "^objects.not_loaded.0 " "$work/two_missing.txt" && fail "the Objects list flags the ball, whose model loads"
    grep -qF "objects[1].mesh.obj: file not found" "$work/two_missing.out" || fail "stderr does not name the cube's file: $(cat "$work/two_missing.out")"

    step "settings that cannot be written are reported, not ignored"
    local settings=$XDG_CONFIG_HOME
    mkdir -p "$work/blocked/shadelab/recent.json" "$work/blocked/shadelab/imgui.ini"  # folders: no file fits
    export XDG_CONFIG_HOME="$work/blocked"
    scripted blocked 3 "$mine/missing.json"
    export XDG_CONFIG_HOME=$settings
    grep -qF "Recent files not saved: cannot write $work/blocked/shadelab/recent.json" "$work/blocked.out" ||
        fail "an unwritable recent list was not reported: $(cat "$work/blocked.out")"
    grep -qF "Window layout not saved: cannot write $work/blocked/shadelab/imgui.ini" "$work/blocked.out" ||
        fail "an unwritable imgui.ini was not reported: $(cat "$work/blocked.out")"

    step "a preset whose OBJ is garbage, through File > Open: banner, placeholder, not modified"
    printf 'this is not an OBJ file\n\001\002 v v v\nf banana 2 3\n' >"$mine/models/broken.obj"
    sed 's|"mesh": { "shape": "sphere", "detail": 10 }|"mesh": { "obj": "./models/broken.obj" }|' \
        "$data/red_plastic_coarse.json" >"$mine/scene.json"
    grep -q 'broken.obj' "$mine/scene.json" || fail "the test preset has no OBJ reference"
    cp "$mine/scene.json" "$work/scene.original.json"
    message=$(render_error "$mine/scene.json")
    [[ -n "$message" ]] || fail "shadelab-render printed no error for the garbage OBJ: $(cat "$work/render.err")"
    echo "shadelab-render: $message"
    start_interactive --size 1200x720
    pointer_to_viewport
    keys ctrl+o
    sleep 0.5
    xdotool type --delay 20 "$mine/scene.json"
    sleep 0.3
    keys Return
    wait_for_widget model_error.banner 30 || fail "no 'model not loaded' banner: $(cat "$work/app.out")"
    wait_for_line "shadelab: $message" "$work/app.out" 10 ||
        fail "stderr does not carry shadelab-render's words: $(cat "$work/app.out")"
    title=$(title_of)
    echo "title: $title"
    [[ "$title" != *modified* ]] || fail "the document is marked modified after opening: $title"
    pointer_to_viewport
    sleep 0.5
    capture missing_model
    # shellcheck disable=SC2046
    expect "the banner is the error red" colours "$(crop_of "$work/missing_model.png" "$work/layout.txt" model_error.banner)" 110,20,20
    local vx vy vw vh
    read -r vx vy vw vh <<<"$(irect viewport)"
    if "$check" lit "$work/missing_model.png@$vx,$((vy + vh / 3)),$vw,$((vh * 2 / 3 - 4))" >/dev/null 2>&1; then
        fail "an object is drawn although the model did not load"
    fi

    step "Ctrl+S writes the preset back with the same mesh reference"
    keys ctrl+s
    wait_for_line "shadelab: saved $mine/scene.json" "$work/app.out" 10 || fail "Ctrl+S did not save: $(cat "$work/app.out")"
    [[ "$(obj_of "$mine/scene.json")" == "$(obj_of "$work/scene.original.json")" ]] ||
        fail "the saved OBJ reference changed: $(obj_of "$mine/scene.json")"
    [[ "$(mesh_of "$mine/scene.json")" == "$(mesh_of "$work/scene.original.json")" ]] ||
        fail "the saved mesh changed: $(mesh_of "$mine/scene.json")"
    cmp -s "$mine/models/broken.obj" <(printf 'this is not an OBJ file\n\001\002 v v v\nf banana 2 3\n') ||
        fail "the OBJ file itself changed"
    [[ "$(title_of)" != *modified* ]] || fail "modified after saving: $(title_of)"
    quit_explorer
    rm -f "$work/layout.txt"

    step "an example opens read-only; Save writes a copy into the user's presets folder"
    local example="$examples/gold-sphere.json" before presets="$XDG_DATA_HOME/shadelab/presets"
    before=$(sha256sum "$example" | cut -d' ' -f1)
    [[ ! -e "$presets" ]] || fail "$presets exists before the test"
    start_interactive "$example" --size 1200x720
    title=$(title_of)
    echo "title: $title"
    [[ "$title" == *read-only* ]] || fail "the title does not say read-only: $title"
    pointer_to_viewport
    capture read_only
    keys ctrl+s
    sleep 1
    keys Return
    wait_for_file "$presets/gold-sphere.json" 10 || fail "Save did not write $presets/gold-sphere.json: $(cat "$work/app.out")"
    [[ "$(sha256sum "$example" | cut -d' ' -f1)" == "$before" ]] || fail "Save changed the example"
    title=$(title_of)
    echo "title after saving: $title"
    [[ "$title" != *read-only* ]] || fail "the saved copy is still read-only: $title"

    step "Save As into the examples folder is refused"
    keys ctrl+shift+s
    sleep 1
    keys ctrl+a
    xdotool type --delay 20 "$examples/gold-sphere.json"
    sleep 0.3
    keys Return
    wait_for_line "read-only" "$work/app.out" 10 || fail "no refusal for Save As into the examples: $(cat "$work/app.out")"
    [[ "$(sha256sum "$example" | cut -d' ' -f1)" == "$before" ]] || fail "Save As changed the example"
    capture refused
    keys Return  # closes the error message
    sleep 0.5
    quit_explorer
    [[ "$(sha256sum "$example" | cut -d' ' -f1)" == "$before" ]] || fail "the example changed"
    completed=1
}
