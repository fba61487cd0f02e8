#!/usr/bin/env bash
# What a capture of the paper's 20,000-grain bed costs: the Fig. 2 impact for
# one time unit, with nothing captured, with VTK captures, with LAMMPS dumps
# and with rendered frames (each every 0.1: 11 of them), ROUNDS rounds in
# alternation; the cost of one capture is the difference of mean wall times
# over 11, with its standard error; the size is that of one capture's files.
#   tests/bench/capture_cost.sh [ROUNDS] [OUT]     (default 3, out/capture_cost)
# Run it on an idle machine: the differences are a few tenths of a second.
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS="${1:-3}"
OUT="${2:-out/capture_cost}"
mkdir -p "$OUT"
COMMON=(--set run.max_time=1 --set frames.every=0 --set frames.snapshot_early=-1 --set frames.snapshot_late=-1
        --set checkpoint_every=0)
declare -A EXTRA=(
  [none]=""
  [vtk]="--set output.vtk_every=0.1"
  [dump]="--set output.dump_every=0.1"
  [frames]="--set frames.every=0.1"
)
# The bed is prepared and cached once, outside the timing.
./build/crater run recipes/fig2_energy_partition.toml "${COMMON[@]}" --out "$OUT/warm" --overwrite > "$OUT/warm.log" 2>&1
for round in $(seq 1 "$ROUNDS"); do
  for v in none vtk dump frames; do
    # shellcheck disable=SC2086
    ./build/crater run recipes/fig2_energy_partition.toml "${COMMON[@]}" ${EXTRA[$v]} --out "$OUT/$v-$round" \
        --overwrite > "$OUT/$v-$round.log" 2>&1
  done
done
/usr/bin/python3 - "$OUT" "$ROUNDS" <<'PY'
import json, math, os, sys
out, rounds = sys.argv[1], int(sys.argv[2])
def walls(v):
    return [json.load(open(f"{out}/{v}-{k}/summary.json"))["wall_seconds"] for k in range(1, rounds + 1)]
def mean_se(xs):
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else float("nan")
    return m, sd / math.sqrt(len(xs))
def size(v, sub):
    d = f"{out}/{v}-1/{sub}"
    files = [os.path.join(d, f) for f in os.listdir(d)]
    return sum(os.path.getsize(f) for f in files), len(files)
base, base_se = mean_se(walls("none"))
print(f"| capture, every 0.1 of 1 time unit (11) | wall s, mean ± se of {rounds} | per capture, ms | per capture, MB |")
print("| --- | --- | --- | --- |")
print(f"| none | {base:.2f} ± {base_se:.2f} | – | – |")
for v, sub, parts in [("vtk", "vtk", 2), ("dump", "dump", 1), ("frames", "frames", 1)]:
    m, se = mean_se(walls(v))
    per = (m - base) / 11 * 1000
    per_se = math.hypot(se, base_se) / 11 * 1000
    total, n = size(v, sub)
    print(f"| {v} | {m:.2f} ± {se:.2f} | {per:.0f} ± {per_se:.0f} | {total / (n / parts) / 1e6:.2f} |")
PY
