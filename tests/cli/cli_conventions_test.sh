#!/usr/bin/env bash
# The command-line conventions of every binary (exit codes, --version) and how shadelab-render writes
# its outputs: to standard output, a FIFO, /dev/null and /dev/full, by extension, refusing what cannot
# work before it renders. Run by CTest (label gl: it renders through the headless GL backend).
#   cli_conventions_test.sh RENDER EXPLORER|- BENCH|- DEMO|- EXAMPLES_DIR
set -uo pipefail
render=$(realpath "$1") explorer=$2 bench=$3 demo=$4 examples=$(realpath "$5")
# A build of some targets only (the egl-only preset builds what the gl tier needs) may lack the others.
for name in explorer bench demo; do
    if [[ ${!name} != - && ! -x ${!name} ]]; then
        echo "note: ${!name} is not built here; its cases are left out"
        printf -v "$name" '%s' -
    elif [[ ${!name} != - ]]; then
        printf -v "$name" '%s' "$(realpath "${!name}")"
    fi
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0
pass() { echo "ok   $*"; }
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
# expect CODE DESCRIPTION -- COMMAND...: runs it, output in $work/out and $work/err.
expect() {
    local want=$1 what=$2
    shift 3
    "$@" >"$work/out" 2>"$work/err"
    local got=$?
    if [[ $got == "$want" ]]; then pass "$what (exit $got)"; else fail "$what: exit $got, expected $want; stderr: $(head -c 400 "$work/err")"; fi
}
stderr_has() {
    if grep -qF -- "$1" "$work/err"; then pass "  message names: $1"; else fail "  message lacks \"$1\": $(head -c 400 "$work/err")"; fi
}
magic_is() {  # FILE HEX
    local got
    got=$(head -c $((${#2} / 2)) "$1" | od -An -tx1 | tr -d ' \n')
    if [[ $got == "$2" ]]; then pass "  $1 starts with $2"; else fail "  $1 starts with $got, expected $2"; fi
}

preset=$examples/gold-sphere.json
small=(--size 32x24)

# --- every binary: --version, --help, usage errors are 2 ---
for binary in "$render" "$explorer" "$bench" "$demo"; do
    [[ $binary == - ]] && continue
    name=$(basename "$binary")
    expect 0 "$name --version" -- "$binary" --version
    if grep -qE "^$name [0-9]+\.[0-9]+\.[0-9]+ \(.+\)$" "$work/out"; then pass "  version line: $(cat "$work/out")"; else fail "  version line: $(cat "$work/out")"; fi
    expect 0 "$name --help" -- "$binary" --help
    if grep -q "Exit status: 0 on success, 1 on a runtime failure" "$work/out"; then pass "  --help states the exit codes"; else fail "  --help lacks the exit codes"; fi
    expect 2 "$name --no-such-option" -- "$binary" --no-such-option
done
expect 2 "shadelab-render without -o" -- "$render" "$preset"
expect 2 "shadelab-render --size 0x5" -- "$render" -o a.png --size 0x5
[[ $bench != - ]] && expect 2 "shadelab-bench grid --passes 99" -- "$bench" grid --passes 99

# --- --info names the filter of texture maps that name none, as GL_RENDERER decides it ---
expect 0 "shadelab-render --info" -- "$render" --info
gl_renderer=$(sed -n 's/^GL_RENDERER: //p' "$work/out")
if [[ ${gl_renderer,,} =~ llvmpipe|softpipe|swiftshader ]]; then wanted="linear (software rasteriser)"; else wanted="trilinear"; fi
if grep -qxF "map filter:  $wanted for texture maps that name none" "$work/out"; then
    pass "  --info on $gl_renderer: map filter $wanted"
else
    fail "  --info on $gl_renderer lacks \"map filter:  $wanted\": $(cat "$work/out")"
fi

# --- formats follow the extension ---
expect 0 "-o out.png" -- "$render" "$preset" "${small[@]}" -o out.png
magic_is out.png 89504e47
expect 0 "-o out.jpg --quality 80" -- "$render" "$preset" "${small[@]}" -o out.jpg --quality 80
magic_is out.jpg ffd8ff
expect 0 "-o out.bmp" -- "$render" "$preset" "${small[@]}" -o out.bmp
magic_is out.bmp 424d
expect 0 "-o out.hdr --raw out.pfm" -- "$render" "$preset" "${small[@]}" -o out.hdr --raw out.pfm
magic_is out.hdr 233f52414449414e4345
magic_is out.pfm 50460a
expect 2 "-o out.gif is refused" -- "$render" "$preset" "${small[@]}" -o out.gif
stderr_has 'unsupported extension ".gif"'
stderr_has "png, jpg, jpeg, bmp, tga, pfm, hdr"
[[ ! -e out.gif ]] && pass "  no out.gif written" || fail "  out.gif was written"
expect 2 "--raw out.png is refused (the raw image is float)" -- "$render" "$preset" "${small[@]}" -o a.png --raw out.png
expect 2 "--quality 0 is refused" -- "$render" "$preset" "${small[@]}" -o a.jpg --quality 0

# --- standard output ---
"$render" "$preset" "${small[@]}" -o - --format png 2>"$work/err" | convert png:- info:- >"$work/info" 2>&1
codes=("${PIPESTATUS[@]}")
if [[ ${codes[0]} == 0 && ${codes[1]} == 0 ]] && grep -q "PNG 32x24" "$work/info"; then
    pass "-o - --format png piped into a PNG decoder: $(cat "$work/info")"
else
    fail "-o - into a decoder: exits ${codes[*]}, $(cat "$work/info") $(cat "$work/err")"
fi
[[ ! -e ./- ]] && pass "  no file named - was created" || fail "  a file named - was created"
expect 2 "-o - without --format" -- "$render" "$preset" "${small[@]}" -o -
stderr_has "--format"
# A reader that leaves early: EPIPE is an error (exit 1), not a death by SIGPIPE.
"$render" "$preset" --size 256x256 -o - --format pfm 2>"$work/err" | head -c 10 >/dev/null
code=${PIPESTATUS[0]}
[[ $code == 1 ]] && pass "-o - into head -c 10 exits 1 ($(head -c 200 "$work/err"))" || fail "-o - into head -c 10 exited $code"

# --- FIFO, /dev/null, /dev/full ---
mkfifo pipe.png
(timeout 60 convert pipe.png info:- >"$work/fifo-info" 2>&1) &
reader=$!
expect 0 "-o FIFO with a reader" -- "$render" "$preset" "${small[@]}" -o pipe.png
wait "$reader"
grep -q "PNG 32x24" "$work/fifo-info" && pass "  the reader decoded the PNG" || fail "  the reader got: $(cat "$work/fifo-info")"
[[ -p pipe.png ]] && pass "  pipe.png is still a FIFO" || fail "  pipe.png was replaced"
expect 0 "-o /dev/null" -- "$render" "$preset" "${small[@]}" -o /dev/null
[[ -c /dev/null ]] && pass "  /dev/null is still a device" || fail "  /dev/null was replaced"
if [[ -e /dev/full ]]; then
    expect 1 "-o /dev/full" -- "$render" "$preset" "${small[@]}" -o /dev/full
    stderr_has "No space left on device"
    [[ -c /dev/full ]] && pass "  /dev/full is still a device" || fail "  /dev/full was replaced"
fi

# --- refused before any work ---
expect 1 "-o missing/x.png" -- "$render" "$preset" "${small[@]}" -o missing/x.png
stderr_has "the folder missing does not exist"
mkdir folder
expect 1 "-o a folder" -- "$render" "$preset" "${small[@]}" -o "$work/folder" --format png
stderr_has "Is a directory"
expect 1 "unreadable preset" -- "$render" no-such.json "${small[@]}" -o a.png
stderr_has "no-such.json"
if [[ $bench != - ]]; then
    expect 1 "shadelab-bench grid --csv /proc/x.csv fails before the grid" -- "$bench" grid --quick --csv /proc/x.csv
    stderr_has "/proc/x.csv"
    grep -q "grid run took" "$work/out" && fail "  the grid ran first" || pass "  nothing was measured"
fi

# A folder the user may not write into. Root ignores permissions, so as root the render runs as
# nobody (setpriv, util-linux); the preset is copied where nobody can read it.
if [[ $(id -u) == 0 ]] && command -v setpriv >/dev/null; then
    mkdir -p readonly && chmod 755 readonly && echo kept >readonly/out.png
    cp "$preset" "$work/preset.json" && chmod 644 "$work/preset.json" && chmod 755 "$work"
    expect 1 "-o into a read-only folder (as nobody)" -- setpriv --reuid=nobody --regid=nogroup --clear-groups \
        "$render" "$work/preset.json" "${small[@]}" -o readonly/out.png
    stderr_has "Permission denied"
    [[ $(cat readonly/out.png) == kept ]] && pass "  the old file is untouched" || fail "  readonly/out.png changed"
elif [[ $(id -u) != 0 ]]; then
    mkdir -p readonly && echo kept >readonly/out.png && chmod 555 readonly
    expect 1 "-o into a read-only folder" -- "$render" "$preset" "${small[@]}" -o readonly/out.png
    stderr_has "Permission denied"
    chmod 755 readonly
fi

# --- symlink: the link stays, its target gets the image ---
echo old >real.png
ln -s real.png link.png
expect 0 "-o link.png (a symlink)" -- "$render" "$preset" "${small[@]}" -o link.png
[[ -L link.png ]] && pass "  link.png is still a link" || fail "  link.png was replaced by a file"
magic_is real.png 89504e47

# --- animations ---
expect 0 "--animate shininess into a GIF" -- "$render" "$preset" "${small[@]}" --animate material.shininess=5:500 --frames 4 -o anim.gif
magic_is anim.gif 474946383961
frames=$(identify anim.gif 2>/dev/null | wc -l)
[[ $frames == 4 ]] && pass "  anim.gif has 4 frames" || fail "  anim.gif has $frames frames"
grep -q "largest difference from the 8-bit frames" "$work/out" && pass "  the palette's error is stated" || fail "  no palette error in: $(cat "$work/out")"
expect 0 "--animate lights[0].orbit into numbered PNGs" -- "$render" "$preset" "${small[@]}" --animate 'lights[0].orbit=0:360' --frames 3 -o 'orbit-%03d.png'
[[ -s orbit-001.png && -s orbit-003.png && ! -e orbit-004.png ]] && pass "  orbit-001..003.png" || fail "  numbered frames: $(ls orbit-* 2>&1)"
expect 2 "--animate into a single .png" -- "$render" "$preset" "${small[@]}" --animate material.shininess=5:500 -o one.png
stderr_has "%d"
expect 2 "--animate with --sweep" -- "$render" "$preset" "${small[@]}" --animate material.shininess=5:500 --sweep model=phong -o a.gif
expect 2 "--frames without --animate" -- "$render" "$preset" "${small[@]}" --frames 3 -o a.png
expect 2 "--animate of a field that is no number" -- "$render" "$preset" "${small[@]}" --animate model=phong:blinn -o a.gif

# --- the explorer's headless fallback never overwrites ---
if [[ $explorer != - ]]; then
    mkdir fallback && cd fallback || exit 1
    echo "mine" >shadelab.png
    for n in 1 2; do
        env -u DISPLAY -u WAYLAND_DISPLAY "$explorer" "$preset" --size 64x64 >"$work/out" 2>"$work/err"
        code=$?
        [[ $code == 0 ]] && pass "explorer fallback run $n" || fail "explorer fallback run $n exited $code: $(cat "$work/err")"
    done
    [[ $(cat shadelab.png) == mine ]] && pass "  shadelab.png untouched" || fail "  shadelab.png was overwritten"
    [[ -s shadelab-001.png && -s shadelab-002.png ]] && pass "  wrote shadelab-001.png and shadelab-002.png" ||
        fail "  numbered files: $(ls)"
    env -u DISPLAY -u WAYLAND_DISPLAY "$explorer" "$preset" --size 64x64 -o chosen.png >/dev/null 2>&1
    [[ -s chosen.png ]] && pass "  -o chosen.png honoured" || fail "  -o chosen.png not written"
    cd "$work" || exit 1
fi

echo "cli conventions: $failures failure(s)"
((failures == 0))
