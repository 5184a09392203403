#!/usr/bin/env bash
# README command 1: install what is missing, build, and run skewlab's main job.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
skewlab_install_packages
skewlab_build
exe="$SKEWLAB_BUILD_DIR/app/skewlab"
echo "skewlab: $exe world --scene abc --mode chain" >&2
"$exe" world --scene abc --mode chain
