#!/usr/bin/env bash
# README command 2: install what is missing, build, and run the whole test suite:
#   1. the release build (GCC, warnings are errors) and its CTest suite (core, cli, text, render,
#      gui, install) under strace, then label packages: the package audit on what it opened and
#      ran, and the check that every test's label is its folder;
#   2. preset asan: every target (app, tests, benchmarks, fuzzers) compiled again with clang,
#      warnings are errors, under AddressSanitizer + UndefinedBehaviorSanitizer, and the same CTest
#      suite run under them. That suite includes the libFuzzer targets, each for SKEWLAB_FUZZ_SECONDS
#      (default 30) with the fixed seed FUZZ_SEED (default 1; 0 = random), so a run is reproducible;
#      ctest starts them first, beside the other tests.
#   3. preset web: core and its suite compiled to WebAssembly by Debian's emscripten and run under
#      node (label web), so that core's numbers hold in the browser build too.
# Extra arguments go to every ctest call (e.g. -L core). SKEWLAB_QUICK=1 runs step 1 only.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
skewlab_install_packages

# ctest runs one test more than there are cores: many tests wait on a child process, Xvfb or
# Chromium for part of their time, and the extra one fills that idle core time. The fuzz tests
# take two slots each, and one at a time (tests/fuzz), so a fuzzer always has a core to itself.
test_jobs=$(($(nproc) + 1))

stage_start=$SECONDS
skewlab_build release
# The release suite runs under strace (opens and program starts only, filtered in the kernel), so
# that the package audit can hold scripts/common.sh's list to every system file the tests used.
trace="$SKEWLAB_ROOT/build/release/package-trace.log"
rm -f "$trace"
(cd "$SKEWLAB_ROOT/build/release" &&
  strace --seccomp-bpf -f -qq -e signal=none -e status=successful -e trace=open,openat,execve -o "$trace" \
    ctest --output-on-failure -j "$test_jobs" -LE packages "$@")
if [ "$#" -eq 0 ]; then
  (cd "$SKEWLAB_ROOT/build/release" && ctest --output-on-failure -L packages)
else
  echo "skewlab: package audit skipped: it needs the whole suite's trace (no ctest arguments)" >&2
fi
echo "skewlab: release build and tests: $((SECONDS - stage_start)) s" >&2
[ "${SKEWLAB_QUICK:-0}" = 1 ] && exit 0

if ! command -v clang++ >/dev/null 2>&1; then
  echo "skewlab: clang++ not found (package clang); it builds the sanitizer and fuzz suite" >&2
  exit 1
fi
echo "skewlab: clang + ASan + UBSan suite (preset asan)" >&2
stage_start=$SECONDS
# A build/asan configured by an earlier test.sh (with GCC) cannot switch compilers in place.
asan_cache="$SKEWLAB_ROOT/build/asan/CMakeCache.txt"
if [ -f "$asan_cache" ] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang' "$asan_cache"; then
  echo "skewlab: build/asan was configured with another compiler; configuring it again with clang" >&2
  rm -rf "$SKEWLAB_ROOT/build/asan"
fi
(cd "$SKEWLAB_ROOT" && cmake --preset asan -DSKEWLAB_FUZZ_SECONDS="${SKEWLAB_FUZZ_SECONDS:-30}" >/dev/null)
cmake --build "$SKEWLAB_ROOT/build/asan" -j "$(nproc)"
echo "skewlab: asan build: $((SECONDS - stage_start)) s" >&2
stage_start=$SECONDS
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$SKEWLAB_ROOT/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export FUZZ_SEED="${FUZZ_SEED:-1}" FUZZ_JOBS=1
(cd "$SKEWLAB_ROOT/build/asan" && ctest --output-on-failure -j "$test_jobs" -LE packages "$@")
echo "skewlab: asan tests (fuzzers included): $((SECONDS - stage_start)) s" >&2

echo "skewlab: core's suite as WebAssembly under node (preset web, Debian's emscripten)" >&2
stage_start=$SECONDS
export NODE_PATH=/usr/share/nodejs  # emscripten's own JS tools import acorn from Debian's node modules
(cd "$SKEWLAB_ROOT" && cmake --preset web >/dev/null)
cmake --build "$SKEWLAB_ROOT/build/web" -j "$(nproc)"
(cd "$SKEWLAB_ROOT/build/web" && ctest --output-on-failure -j "$test_jobs" "$@")
echo "skewlab: web build and tests: $((SECONDS - stage_start)) s" >&2
