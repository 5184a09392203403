#!/usr/bin/env bash
# README command 2: install what is missing, build, and run the whole test suite with CTest.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
skewlab_install_packages
skewlab_build
cd "$SKEWLAB_BUILD_DIR"
ctest --output-on-failure -j "$(nproc)" "$@"
