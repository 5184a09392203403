#!/usr/bin/env bash
# plot.sh JSON PNG: turns skewlab_bench's --json output into one PNG with two panels:
#   left:  ns per item of every decomposition method (regular set, float and double), log scale;
#   right: hierarchy-update throughput (million nodes/s) against N, one line per policy, depth 10
#          (solid) and 1000 (dashed).
# It does NOT run the benchmark. Needs jq and gnuplot (Debian: gnuplot-nox).
set -euo pipefail
if [[ $# -ne 2 ]]; then
  echo "usage: $0 BENCH.json OUT.png" >&2
  exit 2
fi
json=$1
png=$2
for tool in jq gnuplot; do
  command -v "$tool" >/dev/null || { echo "$0: $tool not found (apt-get install jq gnuplot-nox)" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Methods: one row per method name, float and double columns (regular set).
jq -r '[.[] | select(.set == "regular")] | group_by(.name)
       | map({name: .[0].name,
              f: ((map(select(.scalar == "float")) | .[0].ns_per_item) // "NaN"),
              d: ((map(select(.scalar == "double")) | .[0].ns_per_item) // "NaN")})
       | sort_by(.f | tonumber? // 1e9) | .[] | "\(.name)\t\(.f)\t\(.d)"' "$json" > "$work/methods.tsv"
cpu=$(jq -r '.[0].cpu // "unknown CPU"' "$json")

# Hierarchy: one file per (policy, depth) with N and million nodes/s.
for depth in 10 1000; do
  for policy in chain trs decompose decompose-temporal decompose_scalar recursive; do
    jq -r --arg p "$policy" --argjson d "$depth" \
      '.[] | select(.set == "hierarchy" and .depth == $d and (.name | startswith($p + " N="))) | "\(.items)\t\(.nodes_per_s / 1e6)"' \
      "$json" > "$work/h_${policy}_${depth}.tsv"
  done
done

cat > "$work/plot.gp" <<GP
set terminal pngcairo noenhanced size 1600,800 font "DejaVu Sans,11"
set output "$png"
set multiplot layout 1,2 title "skewlab_bench on $cpu (single core, median of repetitions)" font ",13"

set title "Decomposition, regular set: ns per matrix (log scale; lower is better)"
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set boxwidth 0.9
set logscale y
set yrange [10:*]
set ylabel "ns per item"
set xtics rotate by -40 left nomirror font ",10"
set grid ytics
set key top left
set datafile separator "\t"
set datafile missing "NaN"
set bmargin 9
plot "$work/methods.tsv" using 2:xtic(1) title "float" lc rgb "#1f77b4", \
     "" using 3 title "double" lc rgb "#ff7f0e"

unset logscale
unset style
set style data linespoints
set title "Hierarchy update (float): million nodes per second"
set logscale xy
set xrange [700:1.4e6]
set yrange [0.01:*]
set xlabel "N (nodes)"
set ylabel "million nodes / s"
set xtics ("1e3" 1000, "1e4" 10000, "1e5" 100000, "1e6" 1000000) norotate nomirror font ",11"
set bmargin 4
set key outside right top
set grid xtics ytics
plot "$work/h_chain_10.tsv" u 1:2 w lp lw 2 pt 7 lc rgb "#1f77b4" t "chain, depth 10", \
     "$work/h_chain_1000.tsv" u 1:2 w lp lw 2 dt 2 pt 6 lc rgb "#1f77b4" t "chain, depth 1000", \
     "$work/h_trs_10.tsv" u 1:2 w lp lw 2 pt 7 lc rgb "#2ca02c" t "trs, depth 10", \
     "$work/h_trs_1000.tsv" u 1:2 w lp lw 2 dt 2 pt 6 lc rgb "#2ca02c" t "trs, depth 1000", \
     "$work/h_decompose_10.tsv" u 1:2 w lp lw 2 pt 7 lc rgb "#d62728" t "decompose, depth 10", \
     "$work/h_decompose_1000.tsv" u 1:2 w lp lw 2 dt 2 pt 6 lc rgb "#d62728" t "decompose, depth 1000", \
     "$work/h_decompose-temporal_10.tsv" u 1:2 w lp lw 2 pt 7 lc rgb "#9467bd" t "decompose-temporal, depth 10", \
     "$work/h_decompose_scalar_10.tsv" u 1:2 w lp lw 2 pt 7 lc rgb "#ff7f0e" t "decompose, scalar kernel, depth 10", \
     "$work/h_decompose_scalar_1000.tsv" u 1:2 w lp lw 2 dt 2 pt 6 lc rgb "#ff7f0e" t "decompose, scalar kernel, depth 1000", \
     "$work/h_recursive_10.tsv" u 1:2 w lp lw 2 pt 7 lc rgb "#7f7f7f" t "recursive, depth 10", \
     "$work/h_recursive_1000.tsv" u 1:2 w lp lw 2 dt 2 pt 6 lc rgb "#7f7f7f" t "recursive, depth 1000", \
     50 w l lw 1 dt 3 lc rgb "black" t "50 M/s target (chain, trs)", \
     5 w l lw 1 dt 3 lc rgb "#d62728" t "5 M/s target (decompose)"
unset multiplot
GP
gnuplot "$work/plot.gp"
echo "wrote $png"
