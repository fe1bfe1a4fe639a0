#!/usr/bin/env bash
# Builds the Debian package and checks that it works on its own, without the source tree:
#   1. builds every target of the default preset and runs `cpack --preset default` (.deb in
#      build/default/packages/);
#   2. checks its control fields and contents (Depends computed, no test binaries, no build paths in the
#      data files) and extracts it with `dpkg-deb -x` into a temporary prefix;
#   3. in a private mount namespace, hides the source tree under an empty tmpfs (and checks that it is
#      hidden), then runs each extracted binary's --help, checks that the man pages, the .desktop file
#      and the icon are there, that the explorer reports the extracted share folder as its data, and
#      renders every example preset (recursively) with the extracted shadelab-render at 64x48; the
#      lecture and challenge indexes are checked to name files that exist.
# Fails on the first error. Prints how long it took. Needs root for the mount namespace (unshare -m).
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
start=$(date +%s)

if [[ $(id -u) -ne 0 ]]; then
    echo "package: needs root (unshare -m and mount hide the source tree from the extracted binaries)" >&2
    exit 2
fi

bash .ci/build.sh default
rm -f build/default/packages/shadelab_*.deb
cpack --preset default >build/default/cpack.log || { cat build/default/cpack.log; exit 1; }
debs=(build/default/packages/shadelab_*.deb)
if ((${#debs[@]} != 1)) || [[ ! -f ${debs[0]} ]]; then
    echo "package: expected one build/default/packages/shadelab_*.deb, found: ${debs[*]}" >&2
    exit 1
fi
deb=$PWD/${debs[0]}
built=$(date +%s)
echo "package: built $deb"
for field in Package Version Section Maintainer Depends; do
    echo "  $field: $(dpkg-deb -f "$deb" "$field")"
done
[[ -n $(dpkg-deb -f "$deb" Depends) ]] || { echo "package: no Depends (dpkg-shlibdeps did not run?)" >&2; exit 1; }

work=$(mktemp -d /tmp/shadelab-package.XXXXXX)
trap 'rm -rf "$work"' EXIT
dpkg-deb -c "$deb" >"$work/contents.txt"
if grep -E '_tests$|/tests/|_check$|instruments-demo' "$work/contents.txt"; then
    echo "package: test binaries in the package (above)" >&2
    exit 1
fi
root=$work/root
dpkg-deb -x "$deb" "$root"
# Data files must not point into this machine's build or source tree (the binaries compile in the build
# folder to recognise it, by design; they never read from it when installed).
if grep -rlI --exclude-dir=bin -e "$src" "$root"; then
    echo "package: the files above name the source tree $src" >&2
    exit 1
fi

# The checks that run with the source tree hidden. Arguments: source tree, extracted root, work folder.
checks='
set -euo pipefail
src=$1 root=$2 work=$3
mount -t tmpfs -o size=1m,mode=0755 shadelab-hidden "$src"
if [[ -n $(ls -A "$src") ]]; then echo "package: the source tree is still visible" >&2; exit 1; fi
echo "package: source tree hidden ($src is an empty tmpfs)"
bin=$root/usr/bin share=$root/usr/share
for program in shadelab shadelab-render shadelab-bench; do
    [[ -x $bin/$program ]] || { echo "package: $bin/$program missing" >&2; exit 1; }
    "$bin/$program" --help >"$work/$program.help" || { echo "package: $program --help failed" >&2; exit 1; }
    [[ -s $share/man/man1/$program.1.gz ]] || { echo "package: no man page for $program" >&2; exit 1; }
    zcat "$share/man/man1/$program.1.gz" | grep -q "^\.TH" || { echo "package: $program.1.gz is not a man page" >&2; exit 1; }
done
[[ -s $share/applications/shadelab.desktop ]] || { echo "package: no shadelab.desktop" >&2; exit 1; }
if command -v desktop-file-validate >/dev/null; then desktop-file-validate "$share/applications/shadelab.desktop"; fi
[[ -s $share/icons/hicolor/scalable/apps/shadelab.svg ]] || { echo "package: no icon" >&2; exit 1; }
[[ -s $share/doc/shadelab/README.md && -s $share/doc/shadelab/docs/install.md ]] || { echo "package: no docs" >&2; exit 1; }
expected="examples: $share/shadelab/examples"
reported=$("$bin/shadelab" --print-data-dir | head -n 1)
[[ $reported == "$expected" ]] || { echo "package: shadelab --print-data-dir: \"$reported\", expected \"$expected\"" >&2; exit 1; }
rendered=0
while IFS= read -r -d "" json; do
    if grep -qE "\"shadelab_(lecture|challenges)\"" "$json"; then
        # An index of presets: every file it names must be there.
        while IFS= read -r name; do
            [[ -f $(dirname "$json")/$name ]] || { echo "package: $json names missing $name" >&2; exit 1; }
        done < <(grep -oE "\"file\" *: *\"[^\"]+\"" "$json" | sed -E "s/.*: *\"(.*)\"/\\1/")
        continue
    fi
    if ! "$bin/shadelab-render" "$json" -o "$work/render.png" --size 64x48 >"$work/render.log" 2>&1; then
        cat "$work/render.log" >&2
        echo "package: rendering $json failed" >&2
        exit 1
    fi
    [[ -s $work/render.png ]] || { echo "package: $json wrote no PNG" >&2; exit 1; }
    rm -f "$work/render.png"
    rendered=$((rendered + 1))
done < <(find "$share/shadelab/examples" -name "*.json" -print0 | sort -z)
((rendered > 0)) || { echo "package: no presets found in $share/shadelab/examples" >&2; exit 1; }
# The explorer without a display renders through its sibling shadelab-render.
env -u DISPLAY -u WAYLAND_DISPLAY "$bin/shadelab" "$share/shadelab/examples/gold-sphere.json" \
    --screenshot "$work/explorer.png" --size 96x72 >/dev/null
[[ -s $work/explorer.png ]] || { echo "package: the explorer headless fallback wrote no PNG" >&2; exit 1; }
echo "package: $rendered presets rendered from $share/shadelab/examples; --help, man pages, .desktop, icon, docs present"
'
unshare -m --propagation private bash -c "$checks" package-checks "$src" "$root" "$work"
done_at=$(date +%s)
echo "package: OK — build and cpack $((built - start)) s, checks $((done_at - built)) s, total $((done_at - start)) s"
