#!/usr/bin/env bash
# Runs betti_benchmark for every size and tool and prints a markdown table.
#   benchmarks/run_betti_benchmarks.sh BUILD_DIR [SIZES...]     (default sizes: 20000 200000 1000000)
set -euo pipefail
build=${1:?usage: run_betti_benchmarks.sh BUILD_DIR [SIZES...]}
shift
[ $# -gt 0 ] && sizes=("$@") || sizes=(20000 200000 1000000)
bin=$build/benchmarks/betti_benchmark
field() { sed -n "s/.*$1=\([^ ]*\).*/\1/p" <<<"$2"; }
echo "| points | holes3d total s (order / neighbourhood / Rips / persistence) | holes3d peak MB | GUDHI s | GUDHI MB | GUDHI+collapse s | GUDHI+collapse MB | speed-up vs collapse | beta0, beta1 |"
echo "|---|---|---|---|---|---|---|---|---|"
for n in "${sizes[@]}"; do
  ours=$("$bin" --points "$n" --tool holes3d)
  plain=$("$bin" --points "$n" --tool gudhi 2>/dev/null || echo "")
  col=$("$bin" --points "$n" --tool gudhi-collapse 2>/dev/null || echo "")
  t=$(field total_s "$ours")
  tc=$(field total_s "$col")
  ratio=$(awk -v a="$tc" -v b="$t" 'BEGIN { if (a != "" && b > 0) printf "%.1fx", a / b; else print "n/a" }')
  printf "| %s | %s (%s / %s / %s / %s) | %s | %s | %s | %s | %s | %s | %s, %s (GUDHI %s, %s) |\n" \
    "$(field points "$ours")" "$t" "$(field order_s "$ours")" "$(field neighborhood_s "$ours")" "$(field rips_s "$ours")" \
    "$(field persistence_s "$ours")" "$(field peak_mb "$ours")" \
    "$(field total_s "$plain")" "$(field peak_mb "$plain")" "$tc" "$(field peak_mb "$col")" "$ratio" \
    "$(field beta0 "$ours")" "$(field beta1 "$ours")" "$(field beta0 "$col")" "$(field beta1 "$col")"
done
