#!/usr/bin/env bash
# The workbench against `crater run` on the paper's Fig. 2 impact (20,000
# grains, the bed from the cache), ROUNDS rounds in alternation on an idle
# machine: `crater run` with run.max_time = 3 (its summary's steps over wall
# seconds, the cached bed's loading included), then the window under xvfb-run
# for FRAMES frames at its defaults (30 frames/s at most, 50 steps a frame)
# and with 1000 steps a frame (it opens the recipe and plays it; its line
# "during the impact" gives frames/s and steps/s from the first frame that
# shows the impact stepping, the UI and the scene's renderer sharing the cores).
#   tests/bench/workbench_rate.sh [ROUNDS] [FRAMES] [OUT]   (default 2, 600, out/workbench_rate)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS="${1:-2}"
FRAMES="${2:-600}"
OUT="${3:-out/workbench_rate}"
mkdir -p "$OUT"
for round in $(seq 1 "$ROUNDS"); do
  ./build/crater run recipes/fig2_energy_partition.toml --set run.max_time=3 --set frames.every=0 \
      --set frames.snapshot_early=-1 --set frames.snapshot_late=-1 --out "$OUT/run-$round" --overwrite \
      > "$OUT/run-$round.log" 2>&1
  /usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); \
print(f\"crater run  round $round: {j['steps']} steps in {j['wall_seconds']:.2f} s: {j['steps_per_second']:.0f} steps/s, \
{j['particle_steps_per_second']:.3g} particle-steps/s\")" "$OUT/run-$round/summary.json"
  for spf in 50 1000; do
    xvfb-run -a -s "-screen 0 1600x900x24" ./build/crater workbench recipes/fig2_energy_partition.toml \
        --frames "$FRAMES" --steps-per-frame "$spf" > "$OUT/window-$round-$spf.log" 2>&1
    sed -n "s/^workbench: during/window      round $round, $spf steps\/frame: during/p" "$OUT/window-$round-$spf.log"
  done
done
