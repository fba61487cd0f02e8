#!/bin/bash
# Runs benchmark cases one after the other, round after round, and prints
# each case's median over the rounds, in ns per particle-step and in
# particle-steps/s.
#
# Why rounds and not --benchmark_repetitions: this machine has bursts of a
# minute or more when a core runs 20-25 % slower. Repetitions of one case
# follow each other, so a burst lands on every repetition of whichever case
# is running, and a comparison between cases (the cost per grain at 5,000
# against 320,000 grains, the impact against the bed) measures the burst.
# Round after round, a burst lands on one run of every case, and the median
# over the rounds drops it.
#
# Usage: tests/bench/round_robin.sh ROUNDS CASE... (each CASE a benchmark
# name, matched exactly, e.g. DenseBedScaling/5000/1/min_time:3.000; the
# min_time suffix may be left off). Each run lasts its case's own MinTime
# (crater_bench sets one on every case). BENCH names the binary (default
# build/tests/bench/crater_bench). Every run's figure goes to standard
# error as it comes, the medians to standard output at the end.
set -euo pipefail
rounds=${1:?usage: round_robin.sh ROUNDS CASE...}
shift
[ $# -gt 0 ] || { echo "round_robin.sh: no benchmark case given" >&2; exit 2; }
bench=${BENCH:-build/tests/bench/crater_bench}
[ -x "$bench" ] || { echo "round_robin.sh: no benchmark binary at $bench (build first, or set BENCH)" >&2; exit 2; }
results=$(mktemp)
trap 'rm -f "$results"' EXIT

for ((r = 1; r <= rounds; ++r)); do
  for c in "$@"; do
    # Exactly this case: a regex anchored at both ends, the min_time suffix optional.
    filter="^${c%%/min_time:*}(/min_time:[0-9.]+)?\$"
    line=$("$bench" --benchmark_filter="$filter" --benchmark_format=csv 2>/dev/null |
           grep -E '^"' | tail -1)
    [ -n "$line" ] || { echo "round_robin.sh: no benchmark matches $c" >&2; exit 2; }
    # csv: name,iterations,real_time,cpu_time,time_unit,bytes_per_second,items_per_second,...
    rate=$(echo "$line" | awk -F, '{print $7}')
    echo "round $r  ${c%%/min_time:*}  $(awk -v x="$rate" 'BEGIN{printf "%.1f ns  %.3g /s", 1e9/x, x}')" >&2
    echo "${c%%/min_time:*} $rate" >>"$results"
  done
done

echo "median over $rounds rounds (ns per particle-step, particle-steps/s, min-max ns):"
for c in "$@"; do
  name=${c%%/min_time:*}
  awk -v n="$name" '$1 == n {print $2}' "$results" | sort -g |
    awk -v n="$name" '{v[NR] = $1}
      END {m = (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1]);
           printf "%-32s %6.1f ns  %.3g /s  (%.1f-%.1f)\n", n, 1e9 / m, m, 1e9 / v[NR], 1e9 / v[1]}'
done
