#!/usr/bin/env bash
# The Fig. 2 impact as an ensemble: the same strike landing at x_fraction
# 1/6, 1/2 and 5/6 of the settled paper's bed, then the depth and the energy
# shares (when the ball stops and at rest) as mean ± standard error.
#   tests/bench/fig2_ensemble.sh [OUT]        (default out/fig2_ensemble; runs are reused if there)
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT="${1:-out/fig2_ensemble}"
mkdir -p "$OUT"
for x in 0.16666666666666666 0.5 0.83333333333333337; do
  [ -f "$OUT/x$x/summary.json" ] || ./build/crater run recipes/fig2_energy_partition.toml \
      --set impact.x_fraction=$x --out "$OUT/x$x" > "$OUT/x$x.log" 2>&1
done
python3 - "$OUT" <<'PY'
import glob, json, math, sys
runs = [json.load(open(f)) for f in sorted(glob.glob(sys.argv[1] + "/x*/summary.json"))]
def stat(values):
    n = len(values); m = sum(values) / n
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1)) if n > 1 else float("nan")
    return m, sd / math.sqrt(n), sd
rows = [("depth d", [r["depth"] for r in runs], 1, "d_g"),
        ("stopping time", [r["stopping_time"] for r in runs], 1, ""),
        ("at rest at t", [r["simulated_time"] for r in runs], 1, "(60: max_time)")]
for key, name in [("D_gg_t", "D_gg^tμ friction"), ("D_gg_n", "D_gg^n inelastic"), ("dU_g", "ΔU_g lifting grains")]:
    rows.append((name + ", when the ball stops", [r["shares_at_stop"][key] for r in runs], 100, "% of E0"))
    rows.append((name + ", at rest", [r["final_shares"][key] for r in runs], 100, "% of E0"))
rows.append(("D_bg ball–grain, at rest", [r["final_shares"]["D_bg_n"] + r["final_shares"]["D_bg_t"] for r in runs], 100, "% of E0"))
rows.append(("K_g peak", [r["grain_kinetic_peak"]["value"] for r in runs], 100, "% of E0"))
rows.append(("closure residual", [r["closure_residual_over_E0"] for r in runs], 1, "E0"))
print(f"| Fig. 2, {len(runs)} landing spots | mean ± standard error | sd | runs |")
print("| --- | --- | --- | --- |")
for name, values, scale, unit in rows:
    m, se, sd = stat([v * scale for v in values])
    each = ", ".join(f"{v * scale:.4g}" for v in values)
    print(f"| {name} {unit} | {m:.4g} ± {se:.2g} | {sd:.2g} | {each} |")
PY
