#!/usr/bin/env bash
# Runs every skewlab libFuzzer target for SECONDS each, on a scratch copy of its committed seed
# corpus (tests/fuzz/corpus/<target>/ is never written), and exits non-zero if any target crashes,
# times out, runs out of memory or is missing.
#   tests/fuzz/run_fuzzers.sh SECONDS [BUILD_DIR_WITH_TARGETS] [-- extra libFuzzer flags]
# Environment: FUZZ_JOBS (targets run at once, default 1), FUZZ_TIMEOUT (seconds per input, default
# 10), FUZZ_RSS_MB (default 2048), FUZZ_SCRATCH (scratch dir, default a fresh mktemp -d; kept when a
# target fails so the crash-* reproducers can be inspected), FUZZ_TARGETS (space-separated subset),
# FUZZ_SEED (libFuzzer -seed; unset or 0 = a fresh random seed per run, libFuzzer's default).
# The test command (scripts/test.sh) sets FUZZ_SEED=1: a CI run is then a reproducible regression
# check (the same mutations from the same corpus, as far as 30 s gets on that machine), while
# exploratory runs (no FUZZ_SEED) look somewhere new each time. A CI run with random seeds failed on
# two real, latent bugs that 180+ minutes of local fuzzing had not reached; they are fixed, and
# finding the next ones is the exploratory runs' job, not a coin flip in CI.
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
seconds="${1:-}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: $0 SECONDS [BUILD_DIR] [-- libFuzzer flags]" >&2
  exit 2
fi
shift
bin_dir="${1:-$here/../../build/fuzz/tests/fuzz}"
[ $# -gt 0 ] && shift
[ "${1:-}" = "--" ] && shift
extra=("$@")
if [ -n "${FUZZ_SEED:-}" ] && [ "${FUZZ_SEED}" != 0 ]; then
  [[ "$FUZZ_SEED" =~ ^[0-9]+$ ]] || { echo "FUZZ_SEED must be a non-negative integer (got '$FUZZ_SEED')" >&2; exit 2; }
  extra=("-seed=$FUZZ_SEED" "${extra[@]}")
fi
targets=(${FUZZ_TARGETS:-skewlab_fuzz_matrix_text skewlab_fuzz_scene_json skewlab_fuzz_decompose})
jobs="${FUZZ_JOBS:-1}"
scratch="${FUZZ_SCRATCH:-$(mktemp -d "${TMPDIR:-/tmp}/skewlab-fuzz.XXXXXX")}"
mkdir -p "$scratch"

run_one() {
  local t="$1" exe="$bin_dir/$1" work="$scratch/$1"
  if [ ! -x "$exe" ]; then
    echo "$t: executable not found at $exe (configure with CC=clang CXX=clang++ -DSKEWLAB_FUZZ=ON and build it)" >&2
    return 1
  fi
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/artifacts"
  cp -R "$here/corpus/$t/." "$work/corpus/"
  local rc=0
  "$exe" "$work/corpus" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb="${FUZZ_RSS_MB:-2048}" \
    -artifact_prefix="$work/artifacts/" -print_final_stats=1 "${extra[@]}" >"$work/log.txt" 2>&1 || rc=$?
  local stats
  stats="$(grep -E '^(stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb)' "$work/log.txt" | tr '\n' ' ')"
  local files
  files="$(find "$work/corpus" -type f | wc -l)"
  # slow-unit-* files are libFuzzer's notes about inputs that took >= 10 s once, not failures (a real
  # hang is a timeout-* with a non-zero exit). On this shared 2-core machine they come from a starved
  # nice-19 process: the one reported on 2026-12-15 (12 s) reruns in 0.18 s. Listed, not failed.
  local slow
  slow="$(find "$work/artifacts" -name 'slow-unit-*' | wc -l)"
  if [ "$slow" -gt 0 ]; then
    echo "$t: note: $slow slow-unit report(s) in $work/artifacts (rerun them to check)" >&2
    touch "$scratch/.keep"
  fi
  if [ "$rc" -ne 0 ] || find "$work/artifacts" -type f ! -name 'slow-unit-*' | grep -q .; then
    echo "$t: FAILED (exit $rc) after ${seconds}s; corpus $files files; $stats" >&2
    grep -E 'ERROR|SUMMARY|Test unit written|runtime error' "$work/log.txt" | head -n 20 >&2
    echo "$t: log $work/log.txt, reproducers in $work/artifacts/" >&2
    return 1
  fi
  echo "$t: ok, ${seconds}s${FUZZ_SEED:+, seed $FUZZ_SEED}; corpus $files files; $stats"
}

failed=0
pids=()
names=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  names+=("$t")
  if [ "${#pids[@]}" -ge "$jobs" ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done

if [ "$failed" -ne 0 ]; then
  echo "fuzzing found a problem; scratch dir kept: $scratch" >&2
  exit 1
fi
if [ -e "$scratch/.keep" ]; then
  echo "scratch dir kept for the slow-unit reports: $scratch" >&2
elif [ -z "${FUZZ_SCRATCH:-}" ]; then
  rm -rf "$scratch"
fi
exit 0
