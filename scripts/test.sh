#!/usr/bin/env bash
# README command 2: install what is missing, build, and run the whole test suite:
#   1. the release build's CTest suite (core, cli, render, gui, install);
#   2. the same suite built with AddressSanitizer + UndefinedBehaviorSanitizer (preset asan);
#   3. the libFuzzer targets for SKEWLAB_FUZZ_SECONDS (default 30) each, when clang is available,
#      with the fixed seed FUZZ_SEED (default 1; 0 = random), so a run is reproducible.
# Extra arguments go to every ctest call (e.g. -L core). SKEWLAB_QUICK=1 runs step 1 only.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
skewlab_install_packages

skewlab_build release
(cd "$SKEWLAB_ROOT/build/release" && ctest --output-on-failure -j "$(nproc)" "$@")
[ "${SKEWLAB_QUICK:-0}" = 1 ] && exit 0

echo "skewlab: sanitizer suite (preset asan)" >&2
skewlab_build asan
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$SKEWLAB_ROOT/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
(cd "$SKEWLAB_ROOT/build/asan" && ctest --output-on-failure -j "$(nproc)" "$@")

if [ -x "$SKEWLAB_ROOT/tests/fuzz/run_fuzzers.sh" ] && command -v clang++ >/dev/null 2>&1; then
  echo "skewlab: fuzz targets, ${SKEWLAB_FUZZ_SECONDS:-30} s each" >&2
  CC=clang CXX=clang++ cmake -S "$SKEWLAB_ROOT" -B "$SKEWLAB_ROOT/build/fuzz" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSKEWLAB_FUZZ=ON -DSKEWLAB_BUILD_APP=OFF >/dev/null
  cmake --build "$SKEWLAB_ROOT/build/fuzz" -j "$(nproc)" \
    --target skewlab_fuzz_matrix_text skewlab_fuzz_scene_json skewlab_fuzz_decompose
  FUZZ_SEED="${FUZZ_SEED:-1}" FUZZ_JOBS="$(nproc)" "$SKEWLAB_ROOT/tests/fuzz/run_fuzzers.sh" "${SKEWLAB_FUZZ_SECONDS:-30}" "$SKEWLAB_ROOT/build/fuzz/tests/fuzz"
fi
