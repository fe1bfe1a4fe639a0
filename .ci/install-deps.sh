#!/usr/bin/env bash
# Installs the Debian packages shadelab builds, runs and tests with, on Debian 12 (bookworm) or
# Debian 13 (trixie). Safe to re-run: it asks apt only for what is missing. Needs root (or sudo).
#
# A package whose name differs between releases is written "a|b|…": the first name that apt knows
# here is taken (asked with apt-cache, never guessed from the release number). The clang runtime
# follows the clang that `clang` depends on (clang-14 on Debian 12, clang-19 on Debian 13). On a
# release other than those two it says which names it tries; any failure names the package.
set -euo pipefail

packages=(
    cmake ninja-build g++ clang pkg-config
    libglm-dev nlohmann-json3-dev libtinyobjloader-dev libstb-dev libcli11-dev libgif-dev
    libosmesa6-dev libgl-dev libopengl-dev libglfw3-dev libimgui-dev
    libegl-dev libegl-mesa0 python3-glad   # EGL headless backend; glad generates the GL loader
    libgtest-dev libgmock-dev libbenchmark-dev
    @clang-rt                       # sanitizer and libFuzzer runtimes for the clang above
    xvfb xauth xdotool x11-utils    # window tests
    imagemagick                     # window-test screenshots (import) and checks
    fonts-dejavu-core libfontconfig-dev  # the one typeface, found through fontconfig
    gnuplot-nox                     # .ci/bench-plot.sh
    python3
    help2man dpkg-dev file desktop-file-utils  # man pages; the .deb and its Depends; .ci/package.sh
    debootstrap                     # .ci/debian13.sh makes a fresh Debian 13 with it
    emscripten binaryen nodejs      # the web build (cmake --preset web, docs/web.md)
    chromium                        # its tests, in headless Chromium (tests/web)
)

# puppeteer-core, pinned, drives Debian's chromium in the web tests; npm puts it into the ignored
# node_modules/ of the source tree (it downloads no browser). 24.x runs on Node 18 and later.
kPuppeteer=puppeteer-core@24.43.1
install_puppeteer() {
    if [[ -f node_modules/puppeteer-core/package.json ]] &&
        grep -q "\"version\": \"${kPuppeteer#*@}\"" node_modules/puppeteer-core/package.json; then
        return 0
    fi
    # Debian's nodejs comes without npm; a Node from elsewhere (NodeSource) brings its own.
    if ! command -v npm >/dev/null; then $sudo apt-get install -y -qq --no-install-recommends npm; fi
    echo "install-deps: npm: $kPuppeteer into $(pwd)/node_modules"
    npm install --no-save --no-audit --no-fund --loglevel=error --prefix . "$kPuppeteer"
}
cd "$(dirname "$0")/.."

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive

release=unknown
if [[ -r /etc/os-release ]]; then release=$(. /etc/os-release && echo "${ID:-?} ${VERSION_CODENAME:-?}"); fi
case $release in
    "debian bookworm" | "debian trixie") ;;
    *) echo "install-deps: $release is not a tested release (Debian 12 bookworm, Debian 13 trixie);" \
            "trying the same packages, and the first known name of each alternative" >&2 ;;
esac

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
known() { [[ -n $(apt-cache show --no-all-versions "$1" 2>/dev/null | grep -m1 '^Package:') ]]; }

updated=0
update_once() {
    if ((updated == 0)); then
        $sudo apt-get update -qq || { echo "install-deps: apt-get update failed" >&2; exit 1; }
        updated=1
    fi
}
# A fresh system (debootstrap) may have no package lists yet: the names below are asked of them.
known cmake || update_once

# The clang runtime package that matches `clang`: libclang-rt-N-dev, N from clang's dependency.
clang_rt_name() {
    local major
    major=$(apt-cache depends clang 2>/dev/null | grep -m1 -oE 'Depends: clang-[0-9]+' | grep -oE '[0-9]+$' || true)
    if [[ -z $major ]]; then
        echo "install-deps: apt does not say which clang-N the package clang depends on" >&2
        return 1
    fi
    echo "libclang-rt-$major-dev"
}

# Resolves one entry to the name to install: an installed alternative first, else the first one apt
# knows.
resolve() {
    local entry=$1 name
    if [[ $entry == @clang-rt ]]; then entry=$(clang_rt_name) || return 1; fi
    IFS='|' read -r -a names <<<"$entry"
    for name in "${names[@]}"; do if installed "$name"; then echo "$name"; return; fi; done
    for name in "${names[@]}"; do if known "$name"; then echo "$name"; return; fi; done
    echo "install-deps: no package named ${names[*]// / or } is known to apt on $release" >&2
    return 1
}

missing=()
for entry in "${packages[@]}"; do
    name=$(resolve "$entry") || exit 1
    installed "$name" || missing+=("$name")
done
if ((${#missing[@]} == 0)); then
    echo "install-deps: all ${#packages[@]} packages present ($release)"
    install_puppeteer
    exit 0
fi

update_once
echo "install-deps: installing on $release: ${missing[*]}"
if ! $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
    # Name the package that failed: try each one alone.
    for p in "${missing[@]}"; do
        installed "$p" || $sudo apt-get install -y -qq --no-install-recommends "$p" >/dev/null 2>&1 ||
            echo "install-deps: could not install $p" >&2
    done
    exit 1
fi
install_puppeteer
