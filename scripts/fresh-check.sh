#!/usr/bin/env bash
# The fresh-machine check: the README's two commands, exactly as written, on a new minimal Debian.
#
# What it does: builds a minimal Debian bookworm root (`mmdebstrap --variant=minbase`, from the apt
# mirror this machine is configured with), clones a commit of this repository into it, and runs
# `./scripts/run.sh` there without a display (it must write its frames; the first must equal its
# golden) and then `./scripts/test.sh`, each as a new user would: as root, with a bare environment,
# nothing installed but what the scripts install. It prints each stage's seconds.
# What it does NOT do: test uncommitted changes (it clones the commit), keep the root (unless
# SKEWLAB_FRESH_KEEP=1), or run on anything but a Debian/Ubuntu host where it is root.
#
# Usage: scripts/fresh-check.sh [COMMIT]        (default HEAD)
#   SKEWLAB_FRESH_DIR=DIR   where the root is built (default: a new folder under /var/tmp)
#   SKEWLAB_FRESH_QUICK=1   run test.sh's release stage only (SKEWLAB_QUICK=1)
#   SKEWLAB_FRESH_KEEP=1    keep the root afterwards (to look inside: chroot DIR/root)
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# --- inside a private mount namespace: the chroot stages ---------------------------------------
if [ "${1:-}" = "--in-namespace" ]; then
  rootfs="$2" quick="$3"
  mount -t proc proc "$rootfs/proc"
  mount -t sysfs sysfs "$rootfs/sys"
  mount --rbind /dev "$rootfs/dev"
  mount -t tmpfs -o mode=1777 tmpfs "$rootfs/dev/shm"
  cp -L /etc/resolv.conf "$rootfs/etc/resolv.conf"
  # A new user's shell: no display, no CI variable, no compiler caches, the default PATH.
  in_root() {
    chroot "$rootfs" /usr/bin/env -i HOME=/root TERM=dumb \
      PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "$@"
  }
  t=$SECONDS
  in_root bash -c 'cd /root/skewlab && ./scripts/run.sh'
  echo "fresh-check: run.sh (install, build, world, headless frames): $((SECONDS - t)) s" >&2
  frames=/root/skewlab/build/lesson-frames
  for f in abc-chain.png abc-compare.png factor-chain/frame_0000.png; do
    [ -s "$rootfs$frames/$f" ] || { echo "fresh-check: run.sh did not write $frames/$f" >&2; exit 1; }
  done
  n=$(find "$rootfs$frames/factor-chain" -name 'frame_*.png' | wc -l)
  # run.sh's first frame is the command of the golden abc-chain-ghost-trs: held to it with the
  # render tests' own comparator and tolerance.
  if ! in_root /root/skewlab/build/release/tests/gui/skewlab_gui_image_compare "$frames/abc-chain.png" \
         /root/skewlab/screenshots/abc-chain-ghost-trs.png "$frames/abc-chain.diff.png"; then
    echo "fresh-check: run.sh's abc-chain.png differs from screenshots/abc-chain-ghost-trs.png" >&2
    exit 1
  fi
  echo "fresh-check: run.sh wrote abc-chain.png (= its golden), abc-compare.png and $n factor-chain frames" >&2
  t=$SECONDS
  if [ "$quick" = 1 ]; then
    in_root SKEWLAB_QUICK=1 bash -c 'cd /root/skewlab && ./scripts/test.sh'
  else
    in_root bash -c 'cd /root/skewlab && ./scripts/test.sh'
  fi
  echo "fresh-check: test.sh: $((SECONDS - t)) s" >&2
  exit 0
fi

# --- outside: preconditions, the root, the clone -----------------------------------------------
commit="$(git -C "$repo" rev-parse --verify "${1:-HEAD}^{commit}")"
if [ "$(id -u)" -ne 0 ]; then
  echo "fresh-check: needs root (mmdebstrap --mode=root, chroot, mounts); run it with sudo" >&2
  exit 1
fi
for tool in mmdebstrap unshare chroot; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "fresh-check: installing mmdebstrap (Debian package) for the minimal root" >&2
    DEBIAN_FRONTEND=noninteractive apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends mmdebstrap >/dev/null
    break
  fi
done

# The mirror lines: this machine's own apt sources (deb822 or one-line), the bookworm suites.
mirrors=()
shopt -s nullglob
for f in /etc/apt/sources.list.d/*.sources; do
  while IFS= read -r line; do mirrors+=("$line"); done < <(awk '
    function flush() { if (types ~ /(^| )deb( |$)/ && uris != "")
                         { n = split(suites, s, " "); m = split(uris, u, " ");
                           for (i = 1; i <= m; i++) for (j = 1; j <= n; j++)
                             if (s[j] ~ /^bookworm/) print "deb " u[i] " " s[j] " " (comps == "" ? "main" : comps) }
                       types = uris = suites = comps = "" }
    /^[ \t]*#/ { next }
    /^[ \t]*$/ { flush(); next }
    { key = tolower($1); sub(/:$/, "", key); $1 = ""; sub(/^ +/, "");
      if (key == "types") types = $0; else if (key == "uris") uris = $0;
      else if (key == "suites") suites = $0; else if (key == "components") comps = $0 }
    END { flush() }' "$f")
done
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
  [ -f "$f" ] || continue
  while IFS= read -r line; do mirrors+=("$line"); done < <(grep -E '^deb\s+\S+\s+bookworm' "$f" || true)
done
[ "${#mirrors[@]}" -gt 0 ] || mirrors=("deb http://deb.debian.org/debian bookworm main")

work="${SKEWLAB_FRESH_DIR:-$(mktemp -d /var/tmp/skewlab-fresh.XXXXXX)}"
rootfs="$work/root"
cleanup() {
  local rc=$?
  if [ "${SKEWLAB_FRESH_KEEP:-0}" = 1 ]; then
    echo "fresh-check: kept the root in $rootfs" >&2
  elif [ -d "$rootfs" ]; then
    # Mounts lived in the namespace that ended; --one-file-system guards against any left behind.
    rm -rf --one-file-system "$work"
  fi
  exit "$rc"
}
trap cleanup EXIT
if [ -e "$rootfs" ]; then
  echo "fresh-check: $rootfs exists; remove it or choose another SKEWLAB_FRESH_DIR" >&2
  trap - EXIT
  exit 1
fi
mkdir -p "$work"

total=$SECONDS
t=$SECONDS
echo "fresh-check: commit $commit; minimal bookworm root in $rootfs from: ${mirrors[*]}" >&2
# This machine's apt settings (proxies, snapshot validity) are part of "this machine", so the
# root's apt gets them too; its package set is mmdebstrap's minbase and nothing else.
aptopts=()
for f in /etc/apt/apt.conf.d/*; do
  grep -q 'Acquire::' "$f" 2>/dev/null && aptopts+=("--aptopt=$f")
done
mmdebstrap --quiet --variant=minbase --mode=root "${aptopts[@]}" bookworm "$rootfs" "${mirrors[@]}"
echo "fresh-check: minimal root: $((SECONDS - t)) s, $(du -sm --one-file-system "$rootfs" | cut -f1) MB" >&2

t=$SECONDS
git clone --quiet --no-local --no-checkout "$repo" "$rootfs/root/skewlab"
git -C "$rootfs/root/skewlab" checkout --quiet --detach "$commit"
echo "fresh-check: clone: $((SECONDS - t)) s" >&2

unshare --mount --propagation private bash "${BASH_SOURCE[0]}" --in-namespace "$rootfs" "${SKEWLAB_FRESH_QUICK:-0}"
echo "fresh-check: passed in $((SECONDS - total)) s (commit $commit)" >&2
