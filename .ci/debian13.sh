#!/usr/bin/env bash
# Debian 13 ("trixie") beside the Debian 12 main job: a fresh minbase system in a folder, and inside it
# what a new user there would run (docs/testing.md, "Debian 13").
#
#   .ci/debian13.sh prepare ROOT   debootstrap --variant=minbase trixie into ROOT (an empty or missing
#                                  folder), then the README's install step inside it
#   .ci/debian13.sh test ROOT      copies this working tree (tracked and untracked, not ignored files)
#                                  into ROOT/src and runs there, as steps: the README's first command
#                                  (without a display its headless fallback must write a PNG), a full
#                                  build, the cpu, gl, window and stress tiers (the gl and stress
#                                  tiers again on OSMesa, Mesa 25.0 still has it), and the .deb built,
#                                  installed with `apt install ./shadelab_*.deb` and rendering an example
#   .ci/debian13.sh remove ROOT    unmounts anything left under ROOT and removes it
#
# Each phase mounts /proc, /sys, /dev, /dev/pts and /dev/shm into ROOT and undoes its mounts on every
# exit (a trap). `remove` deletes ROOT only when `mountpoint` and /proc/self/mounts show that nothing is
# mounted under it, and then with `rm --one-file-system`, so a /dev still bound there cannot empty the
# host's. Needs root and Debian's archive. Every step of `test` runs; it exits non-zero if any failed.
set -uo pipefail
cd "$(dirname "$0")/.."
src=$PWD
mirror=${SHADELAB_DEBIAN_MIRROR:-http://deb.debian.org/debian}

if (($# != 2)) || [[ ! $1 =~ ^(prepare|test|remove)$ ]]; then
    echo "usage: $0 prepare|test|remove ROOT" >&2
    exit 2
fi
phase=$1
root=$(realpath -m "$2")
if [[ $root == / || -z $root ]]; then echo "debian13: refusing ROOT=/" >&2; exit 2; fi
if [[ $(id -u) -ne 0 ]]; then echo "debian13: needs root (debootstrap, chroot, mount)" >&2; exit 2; fi

# The mount points under ROOT, deepest first.
mounts_under() { awk -v r="$root/" 'index($2 "/", r) == 1 { print $2 }' /proc/self/mounts | sort -r; }

unmount_all() {
    local m
    for m in $(mounts_under); do umount "$m" 2>/dev/null || umount -l "$m"; done
    for m in proc sys dev/shm dev/pts dev; do
        if mountpoint -q "$root/$m" 2>/dev/null; then
            echo "debian13: $root/$m is still mounted" >&2
            return 1
        fi
    done
    [[ -z $(mounts_under) ]] || { echo "debian13: still mounted under $root: $(mounts_under | tr '\n' ' ')" >&2; return 1; }
}

mount_all() {
    trap 'unmount_all' EXIT
    mount -t proc proc "$root/proc"
    mount -t sysfs sysfs "$root/sys"
    mount --bind /dev "$root/dev"
    mount --bind /dev/pts "$root/dev/pts"
    mkdir -p "$root/dev/shm"
    mount -t tmpfs -o mode=1777 tmpfs "$root/dev/shm"
    cp -L /etc/resolv.conf "$root/etc/resolv.conf"
}

# Runs a command line inside ROOT as root, in the copied tree, with a clean environment like CI's.
inside() {
    chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb CI=true \
        PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
        bash -c "cd /src/shadelab && $1"
}

failed=()
step() {  # NAME COMMAND-LINE (run inside)
    local name=$1 start=$SECONDS
    echo "== debian13: $name"
    if inside "$2"; then
        echo "== debian13: $name: ok ($((SECONDS - start)) s)"
    else
        echo "== debian13: $name: FAILED ($((SECONDS - start)) s)"
        failed+=("$name")
    fi
}

copy_tree() {
    rm -rf "$root/src/shadelab"
    mkdir -p "$root/src/shadelab"
    git -C "$src" ls-files -z --cached --others --exclude-standard |
        tar -C "$src" --null -T - -cf - | tar -C "$root/src/shadelab" -xf -
}

case $phase in
prepare)
    start=$SECONDS
    # A system's / is world-readable (mktemp -d makes 0700, which would lock every user but root out).
    mkdir -p "$root"
    chmod 0755 "$root"
    if [[ ! -x $root/usr/bin/apt-get ]]; then
        command -v debootstrap >/dev/null || { echo "debian13: debootstrap is missing (bash .ci/install-deps.sh)" >&2; exit 2; }
        debootstrap --variant=minbase trixie "$root" "$mirror" >"$root.debootstrap.log" 2>&1 ||
            { tail -n 20 "$root.debootstrap.log"; echo "debian13: debootstrap failed" >&2; exit 1; }
        rm -f "$root.debootstrap.log"
    fi
    echo "debian13: $(cat "$root/etc/debian_version") in $root ($((SECONDS - start)) s)"
    mount_all
    # The new system trusts the certificate authorities the host was given locally (a proxy's, on a CI
    # machine that reaches the package registries through one): without them npm, which the install
    # step runs for the web tests, cannot reach its registry. ca-certificates adds them when installed.
    if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
        mkdir -p "$root/usr/local/share/ca-certificates"
        cp /usr/local/share/ca-certificates/*.crt "$root/usr/local/share/ca-certificates/"
        if [[ -x $root/usr/sbin/update-ca-certificates ]]; then chroot "$root" /usr/sbin/update-ca-certificates >/dev/null; fi
    fi
    mkdir -p "$root/src/shadelab/.ci"
    cp .ci/install-deps.sh "$root/src/shadelab/.ci/"
    inside "bash .ci/install-deps.sh" || { echo "debian13: the install step failed inside Debian 13" >&2; exit 1; }
    echo "debian13: prepared in $((SECONDS - start)) s"
    ;;
test)
    [[ -x $root/usr/bin/apt-get ]] || { echo "debian13: $root holds no system: run '$0 prepare $root' first" >&2; exit 2; }
    total=$SECONDS
    mount_all
    copy_tree
    # The README's first command. There is no display here, so the explorer renders headlessly into
    # the next free shadelab-NNN.png of the current folder.
    step "README first command (bash .ci/explore.sh, headless fallback)" \
        'rm -f shadelab-*.png && bash .ci/explore.sh && ls shadelab-*.png && test -s "$(ls shadelab-*.png | head -n 1)"'
    step "full build" 'bash .ci/build.sh default'
    step "cpu, gl, window and stress tiers" "ctest --preset default -L 'cpu|gl|window|stress'"
    step "gl and stress tiers on OSMesa" "SHADELAB_GL_BACKEND=osmesa ctest --preset default -L 'gl|stress'"
    step ".deb built and installed with apt" \
        'rm -f build/default/packages/shadelab_*.deb && cpack --preset default >build/default/cpack.log &&
         cd build/default/packages && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq ./shadelab_*.deb >/dev/null &&
         rm -f /tmp/installed.png && shadelab-render /usr/share/shadelab/examples/gold-sphere.json -o /tmp/installed.png --size 160x120 &&
         test -s /tmp/installed.png && shadelab-render --version'
    echo "debian13: $((SECONDS - total)) s in all"
    if ((${#failed[@]} > 0)); then
        echo "debian13: FAILED: ${failed[*]}" >&2
        exit 1
    fi
    echo "debian13: every step passed"
    ;;
remove)
    [[ -e $root ]] || exit 0
    unmount_all || exit 1
    rm -rf --one-file-system "$root"
    echo "debian13: removed $root"
    ;;
esac
