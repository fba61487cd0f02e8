#!/usr/bin/env bash
# Fuzzes crater's parsers with libFuzzer (tests/README.md, "Fuzzing"): builds
# build-fuzz/ (clang-14, CRATER_FUZZ=ON) if needed, then runs each target for
# a bounded time on a working copy of its seed corpus and prints, per target,
# the executions, wall time and executions per second. A crash, sanitizer
# report, hang (-timeout) or allocation past -rss_limit_mb leaves its input in
# build-fuzz/artifacts/TARGET/ and makes the script exit 1; keep such an input
# as tests/fuzz/regressions/SEEDS/ once the parser is fixed.
#
#   tests/fuzz/run_fuzzers.sh                         every target, 300 s each
#   FUZZ_SECONDS=60 tests/fuzz/run_fuzzers.sh recipe  one target, 60 s
#   FUZZ_RUNS=1000000 tests/fuzz/run_fuzzers.sh       a number of executions instead of a time
#
# Targets: bed_file, bed_file_checksummed (mends each mutant's size field and
# checksum, to reach the checks behind them), lammps_data, lammps_dump, recipe.
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD
BUILD=${FUZZ_BUILD:-$ROOT/build-fuzz}
SECONDS_EACH=${FUZZ_SECONDS:-300}
RUNS=${FUZZ_RUNS:--1}
RSS_MB=${FUZZ_RSS_MB:-2048}
CXX_FUZZ=${FUZZ_CXX:-/usr/bin/clang++-14}
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(bed_file bed_file_checksummed lammps_data lammps_dump recipe)

# Seeds (corpus/ and regressions/ share a folder name per parser) and the
# largest input worth mutating: a little over the largest seed.
seeds_of() { case $1 in bed_file*) echo bed_file ;; *) echo "$1" ;; esac; }
max_len_of() { case $1 in bed_file*) echo 8192 ;; lammps_data) echo 4096 ;; lammps_dump) echo 4096 ;; recipe) echo 8192 ;; esac; }

if [ ! -f "$BUILD/build.ninja" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$CXX_FUZZ" \
    -DCRATER_FUZZ=ON -DCRATER_BUILD_TESTS=OFF -DCRATER_BUILD_BENCH=OFF
fi
cmake --build "$BUILD" -j2 --target "${TARGETS[@]/#/fuzz_}"

status=0
summary=()
for target in "${TARGETS[@]}"; do
  seeds=$(seeds_of "$target")
  work="$BUILD/corpus/$target" artifacts="$BUILD/artifacts/$target/" log="$BUILD/logs/$target.log"
  mkdir -p "$work" "$artifacts" "$(dirname "$log")"
  cp -n "$ROOT/tests/fuzz/corpus/$seeds"/* "$work"/ 2>/dev/null || true
  cp -n "$ROOT/tests/fuzz/regressions/$seeds"/* "$work"/ 2>/dev/null || true
  rm -f "$work/README.md"
  # In a scratch folder: a name a fuzzed recipe gives is not found in the sources.
  scratch=$(mktemp -d)
  start=$(date +%s.%N)
  set +e
  (cd "$scratch" && "$BUILD/fuzz/fuzz_$target" "$work" -max_total_time="$SECONDS_EACH" -runs="$RUNS" \
     -max_len="$(max_len_of "$target")" -rss_limit_mb="$RSS_MB" -malloc_limit_mb="$RSS_MB" -timeout=10 \
     -artifact_prefix="$artifacts" -print_final_stats=1 >"$log" 2>&1)
  rc=$?
  set -e
  wall=$(echo "$(date +%s.%N) - $start" | bc)
  rm -rf "$scratch"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  execs=${execs:-0}
  rate=$(echo "$execs / $wall" | bc)
  line=$(printf '%-22s %12s executions %8.1f s %8s exec/s' "$target" "$execs" "$wall" "$rate")
  if [ $rc -ne 0 ]; then
    line="$line   FOUND: $(grep -m1 -E 'ERROR|SUMMARY|deadly signal|timeout|out-of-memory|uncaught' "$log" || echo "exit $rc")"
    line="$line (input in $artifacts, log $log)"
    status=1
  fi
  echo "$line"
  summary+=("$line")
done
echo
printf '%s\n' "${summary[@]}"
exit $status
