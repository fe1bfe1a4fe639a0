#!/usr/bin/env bash
# make_doc_screenshots.sh — regenerates the explorer's instrument screenshots in docs/screenshots/
# under its own Xvfb, with a fresh settings folder so no saved window layout interferes.
#
#   tests/window/make_doc_screenshots.sh BUILD_DIR
#
# Writes docs/screenshots/explorer-{probe,probe-ggx,compare-heat-map,flat-gouraud-phong,lobe-plot,lecture-step,
# false-color-{n-dot-l,attenuation,spot,normal},live-shader-compiled,live-shader-error}.png, each the
# whole 1280x720 window as `shadelab --screenshot` writes it, and explorer-missing-model.png (960x540).
set -euo pipefail

build=$(realpath "${1:?build directory with app/shadelab}")
root=$(realpath "$(dirname "$0")/../..")
shadelab="$build/app/shadelab"
out="$root/docs/screenshots"
[[ -x "$shadelab" ]] || { echo "no $shadelab: build the explorer first"; exit 1; }
mkdir -p "$out"

work=$(mktemp -d "${TMPDIR:-/tmp}/shadelab-doc-shots.XXXXXX")
export XDG_CONFIG_HOME="$work/config"
Xvfb -displayfd 3 -screen 0 1600x900x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb_pid=$!
trap 'kill $xvfb_pid 2>/dev/null || true; rm -rf "$work"' EXIT
for _ in $(seq 100); do [[ -s "$work/display" ]] && break; sleep 0.05; done
export DISPLAY=":$(head -n1 "$work/display")"

shot() {  # name args...
    local name=$1
    shift
    rm -rf "$XDG_CONFIG_HOME"
    "$shadelab" "$@" --size 1280x720 --screenshot "$out/$name.png" --frames 10 >/dev/null
    echo "wrote $out/$name.png"
}

examples="$root/examples"
data="$root/tests/window/data"
shot explorer-probe "$examples/red-plastic.json" --open probe --probe 0.60,0.40
shot explorer-probe-ggx "$examples/blinn-phong-vs-ggx.json" --open probe --probe 0.62,0.37
shot explorer-compare-heat-map "$examples/gold-sphere.json" --open compare,difference
shot explorer-flat-gouraud-phong "$data/coarse_highlight.json" --open shading,wireframe
shot explorer-lobe-plot "$examples/gold-sphere.json" --open plots --plots-tab 0
shot explorer-lecture-step --open lecture --lecture-step 4
shot explorer-false-color-n-dot-l "$examples/gold-sphere.json" --view n-dot-l --view-light 1
shot explorer-false-color-attenuation "$examples/attenuation-falloff.json" --view attenuation --view-light 2
shot explorer-false-color-spot "$examples/spot-on-plane.json" --view spot
shot explorer-false-color-normal "$examples/coarse-sphere-phong.json" --open shading --view normal
shot explorer-live-shader-compiled "$examples/gold-sphere.json" --open shaders

# A compile error in a watched copy of shaders/, shown while the last good program keeps drawing: the
# explorer starts on the intact copy, then the file breaks and the watch picks it up.
mkdir -p "$work/shaders"
cp "$root"/shaders/*.glsl "$root"/shaders/*.vert "$root"/shaders/*.frag "$work/shaders/"
rm -rf "$XDG_CONFIG_HOME"
"$shadelab" "$examples/red-plastic.json" --size 1280x720 --shader-dir "$work/shaders" --watch-shaders --open shaders \
    --layout-file "$work/layout.txt" >/dev/null 2>&1 &
app=$!
for _ in $(seq 100); do [[ -s "$work/layout.txt" ]] && break; sleep 0.1; done
printf '\nthis line is not GLSL\n' >>"$work/shaders/surface.frag"
for _ in $(seq 100); do grep -q "^shaders.error " "$work/layout.txt" 2>/dev/null && break; sleep 0.1; done
sleep 0.5
wid=$(xdotool search --onlyvisible --name shadelab | head -n1)
import -window "$wid" "$out/explorer-live-shader-error.png"
kill "$app" 2>/dev/null || true
wait "$app" 2>/dev/null || true
echo "wrote $out/explorer-live-shader-error.png"

# A scene of several objects whose knot's model is not an OBJ file (docs/explorer-files.md): the
# banner, the other objects drawn, the knot's ring and label, in a smaller window and 96 colours to keep
# the file small.
mkdir -p "$work/my-scenes/models"
cp "$root/tests/data/obj/garbage.obj" "$work/my-scenes/models/knot.obj"
sed 's|"obj": "models/trefoil-knot.obj"|"obj": "models/knot.obj"|' "$examples/spot-floor-objects.json" >"$work/my-scenes/objects.json"
grep -q '"models/knot.obj"' "$work/my-scenes/objects.json" || { echo "spot-floor-objects.json names no trefoil knot"; exit 1; }
rm -rf "$XDG_CONFIG_HOME"
"$shadelab" "$work/my-scenes/objects.json" --size 960x540 --screenshot "$work/missing-model.png" --frames 5 >/dev/null 2>&1
convert "$work/missing-model.png" -strip -colors 96 "PNG8:$out/explorer-missing-model.png"
echo "wrote $out/explorer-missing-model.png"
