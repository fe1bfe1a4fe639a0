#!/usr/bin/env bash
# Fetches the C sources the web build compiles itself, from Debian's own source packages, into
# build/web-src/ (ignored, never committed):
#   imgui   Dear ImGui with its backends, the version libimgui-dev has on this release (1.86 on
#           Debian 12, 1.90.1 on Debian 13), so the desktop and the page run the same ImGui;
#   giflib  the GIF encoder behind animated GIFs (libgif-dev ships no sources).
# The deb-src line uses the archive, suite and keyring of the machine's first `Types: deb` entry,
# in a sources list of its own: the system's apt state is left alone. dpkg-source checks the .dsc
# checksums when it unpacks. Run again, it does nothing once both folders are there.
set -euo pipefail
cd "$(dirname "$0")/.."
dest=build/web-src
if [[ -f $dest/imgui/imgui.cpp && -f $dest/giflib/egif_lib.c ]]; then exit 0; fi
mkdir -p "$dest"
work=$(mktemp -d /tmp/shadelab-web-src.XXXXXX)
trap 'rm -rf "$work"' EXIT
sources=/etc/apt/sources.list.d/debian.sources
if [[ -f $sources ]]; then
    uri=$(awk '/^URIs:/ {print $2; exit}' "$sources")
    suite=$(awk '/^Suites:/ {print $2; exit}' "$sources")
    keyring=$(awk '/^Signed-By:/ {print $2; exit}' "$sources")
else
    read -r _ uri suite _ < <(grep -E '^deb ' /etc/apt/sources.list | head -n 1)
    keyring=/usr/share/keyrings/debian-archive-keyring.gpg
fi
echo "deb-src [signed-by=$keyring] $uri $suite main" >"$work/sources.list"
mkdir -p "$work/lists/partial"
apt_opts=(-o "Dir::Etc::sourcelist=$work/sources.list" -o "Dir::Etc::sourceparts=-"
          -o "Dir::State::Lists=$work/lists" -o "Debug::NoLocking=1" -o "APT::Sandbox::User=root")
apt-get "${apt_opts[@]}" -qq update
for package in imgui giflib; do
    (cd "$work" && apt-get "${apt_opts[@]}" -qq source "$package" >/dev/null)
    unpacked=$(find "$work" -maxdepth 1 -type d -name "$package-*" | head -n 1)
    rm -rf "${dest:?}/$package"
    mv "$unpacked" "$dest/$package"
    echo "fetch-web-sources: $package from $(basename "$unpacked") into $dest/$package"
done
