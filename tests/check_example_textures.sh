#!/bin/sh
# Remakes the example textures into a temporary folder and compares them with the committed ones:
# the PNGs in examples/textures are exactly what make_textures.py writes.
# Usage: check_example_textures.sh EXAMPLES_TEXTURES_DIR
set -eu
dir=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
python3 "$dir/make_textures.py" "$out" >/dev/null
for name in wood-floor crate-diffuse crate-specular checker; do
    cmp "$out/$name.png" "$dir/$name.png"
done
echo "the example textures are what make_textures.py writes"
