#!/usr/bin/env bash
# Installs the Debian 12 packages shadelab builds, runs and tests with. Safe to re-run: it asks apt only
# for what is missing. Needs root (or sudo).
set -euo pipefail

packages=(
    cmake ninja-build g++ clang pkg-config
    libglm-dev nlohmann-json3-dev libtinyobjloader-dev libstb-dev libcli11-dev libgif-dev
    libosmesa6-dev libgl-dev libopengl-dev libglfw3-dev libimgui-dev
    libegl-dev libegl-mesa0 python3-glad   # EGL headless backend; glad generates the GL loader
    libgtest-dev libgmock-dev libbenchmark-dev
    libclang-rt-14-dev              # sanitizer and libFuzzer runtimes for clang
    xvfb xauth xdotool x11-utils    # window tests
    imagemagick                     # window-test screenshots (import) and checks
    fonts-dejavu-core libfontconfig-dev  # the one typeface, found through fontconfig
    gnuplot-nox                     # .ci/bench-plot.sh
    python3
    help2man dpkg-dev file desktop-file-utils  # man pages; the .deb and its Depends; .ci/package.sh
)

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
    echo "install-deps: all ${#packages[@]} packages present"
    exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
