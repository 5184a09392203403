# Shared by scripts/run.sh and scripts/test.sh: installs what is missing, configures and builds.
# Sourced, not run. Idempotent: a second call installs nothing and rebuilds only what changed.
set -euo pipefail

SKEWLAB_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SKEWLAB_PRESET="${SKEWLAB_PRESET:-release}"
SKEWLAB_BUILD_DIR="$SKEWLAB_ROOT/build/$SKEWLAB_PRESET"

# Debian (bookworm) packages skewlab builds, tests and runs with: everything the app, `render`, the
# handout and the tests open or run. tests/packages/audit.py holds this list to what they really open
# (each file's `dpkg -S` package must be one of these or one of their dependencies).
SKEWLAB_PACKAGES=(
  cmake ninja-build g++ pkg-config
  libglm-dev nlohmann-json3-dev doctest-dev libcli11-dev libtinygltf-dev
  libosmesa6-dev libglfw3-dev libimgui-dev libstb-dev fonts-dejavu-core fonts-wqy-microhei
  xvfb xauth
  libbenchmark-dev libeigen3-dev gnuplot-nox jq python3 strace
  clang libclang-rt-14-dev llvm
  libgif-dev libavcodec-dev libavformat-dev libswscale-dev libx264-dev chromium
  emscripten python3-fonttools
)

skewlab_install_packages() {
  local missing=()
  for p in "${SKEWLAB_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    return 0
  fi
  echo "skewlab: installing missing packages: ${missing[*]}" >&2
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
      sudo=(sudo -n)
    elif command -v sudo >/dev/null 2>&1 && [ -t 0 ]; then
      sudo=(sudo)
    else
      echo "skewlab: these packages are missing and this user is neither root nor allowed to sudo:" >&2
      echo "  ${missing[*]}" >&2
      echo "skewlab: ask an administrator to run: apt-get install ${missing[*]}" >&2
      exit 1
    fi
  fi
  if ! command -v apt-get >/dev/null 2>&1; then
    echo "skewlab: apt-get not found; install these Debian/Ubuntu packages by other means: ${missing[*]}" >&2
    exit 1
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# skewlab_build [PRESET]: configure and build one CMakePresets.json preset (default: release).
skewlab_build() {
  local preset="${1:-$SKEWLAB_PRESET}"
  (cd "$SKEWLAB_ROOT" && cmake --preset "$preset" >/dev/null)
  cmake --build "$SKEWLAB_ROOT/build/$preset" -j "$(nproc)"
}
