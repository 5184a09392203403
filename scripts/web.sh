#!/usr/bin/env bash
# The browser build: installs what is missing, then configures and builds preset web-app:
#   build/web-app/skewlab.html        one self-contained file (script, wasm and fonts inside) that
#                                     opens from file://, for a USB stick or a school laptop;
#   build/web-app/site/index.html     with index.wasm and index.data beside it, for a static host.
# Dear ImGui's sources come from Debian's source package at configure time (cmake/imgui_source.cmake).
# It does NOT run any test: scripts/test.sh runs core's suite under node (preset web).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
skewlab_install_packages

export NODE_PATH=/usr/share/nodejs  # emscripten's linker needs acorn (Debian node-acorn)
started=$SECONDS
(cd "$SKEWLAB_ROOT" && cmake --preset web-app >/dev/null)
cmake --build --preset web-app -j "$(nproc)"
out="$SKEWLAB_ROOT/build/web-app"
size() { stat -c %s "$1"; }
echo "skewlab: browser build in $((SECONDS - started)) s" >&2
echo "skewlab: $out/skewlab.html: $(size "$out/skewlab.html") bytes ($(gzip -9 -c "$out/skewlab.html" | wc -c) gzipped)" >&2
for f in index.html index.js index.wasm index.data; do
  [ -f "$out/site/$f" ] && echo "skewlab: $out/site/$f: $(size "$out/site/$f") bytes" >&2
done
exit 0
