#!/usr/bin/env bash
# README command 1: install what is missing, build, and run skewlab's main job: the interactive app
# where a display is present, else the default lesson rendered headlessly into a folder it names.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
skewlab_install_packages
skewlab_build
exe="$SKEWLAB_BUILD_DIR/app/skewlab"
"$exe" world --scene abc --mode chain
if [ -n "${DISPLAY:-}" ] && [ -z "${CI:-}" ]; then
  echo "skewlab: opening the app ($exe app --scene abc)" >&2
  exec "$exe" app --scene abc
fi
out="$SKEWLAB_ROOT/build/lesson-frames"
echo "skewlab: no display: rendering the abc lesson headlessly into $out" >&2
"$exe" render --scene abc --mode chain --ghost trs --output "$out/abc-chain.png"
"$exe" render --scene abc --compare chain,trs,decompose --output "$out/abc-compare.png"
"$exe" render --scene abc --lesson factor-chain --out "$out/factor-chain" --quiet
echo "skewlab: wrote $out/abc-chain.png, $out/abc-compare.png and $out/factor-chain/frame_*.png" >&2
