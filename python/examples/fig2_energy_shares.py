#!/usr/bin/env python3
"""The paper's Fig. 2 energy shares of an impact, from Python.

Runs an impact recipe (or reads a finished run folder) and prints where the
released energy E0 went, when the ball stops and at the end, next to the
paper's chart. The full Fig. 2 run takes minutes; try it small first:

    PYTHONPATH=build/python /usr/bin/python3 python/examples/fig2_energy_shares.py \\
        recipes/fig2_energy_partition.toml --set impact.bed_file=tests/data/quick_bed.bed \\
        --set impact.bed_recipe= --set impact.diameter=8 --set impact.v0=3 --set run.max_time=6 \\
        --set settle.enabled=false --out out/fig2_small
    PYTHONPATH=build/python /usr/bin/python3 python/examples/fig2_energy_shares.py --folder out/fig2
"""

import argparse

import numpy as np

import crater

# The Fig. 2 groups: a label, the energy.csv columns summed, and the paper's share.
GROUPS = [
    ("D_gg^t  grain friction", ["D_gg_t"], "~70 %"),
    ("D_gg^n  grain collisions", ["D_gg_n"], "~20 %"),
    ("dU_g    lifting grains", ["dU_g"], "~10 %"),
    ("K_g     grain kinetic", ["K_g_trans", "K_g_rot"], ""),
    ("D_bg    ball-grain", ["D_bg_n", "D_bg_t"], "negligible"),
    ("residual", ["residual"], ""),
]


def fig2_shares(result):
    """{group label: (share when the ball stops, share at the end)} of a run's energy.csv."""
    energy = result.energy
    if energy is None:
        raise SystemExit(f"{result.folder}: no energy.csv (output.energy = false?)")
    stop = int(np.searchsorted(energy["t"], result.summary["stopping_time"]))  # first sample at or after the stop
    stop = min(stop, len(energy["t"]) - 1)
    shares = {}
    for label, columns, _ in GROUPS:
        over_e0 = sum(energy[c + "_over_E0"] for c in columns)
        shares[label] = (over_e0[stop], over_e0[-1])
    return shares


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("recipe", nargs="?", default="recipes/fig2_energy_partition.toml")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a key, as crater run")
    parser.add_argument("--out", help="the run folder (default out/NAME-TIMESTAMP)")
    parser.add_argument("--overwrite", action="store_true")
    parser.add_argument("--folder", help="read this finished run folder instead of running")
    args = parser.parse_args()
    result = crater.Result(args.folder) if args.folder else crater.run(args.recipe, out=args.out, set=args.set,
                                                                        overwrite=args.overwrite)
    s = result.summary
    print(f"{result.folder}: d = {s['depth']:.3f}, E0 = {s['E0']:.4g}, the ball stops at t = {s['stopping_time']:.2f}")
    print(f"{'channel':28} {'at stop':>8} {'at end':>8}   paper")
    for (label, _, paper), (at_stop, at_end) in zip(GROUPS, fig2_shares(result).values()):
        print(f"{label:28} {100 * at_stop:7.2f}% {100 * at_end:7.2f}%   {paper}")
    k_g = result.energy["K_g_trans_over_E0"] + result.energy["K_g_rot_over_E0"]
    peak = int(np.argmax(k_g))
    print(f"K_g peaks at {100 * k_g[peak]:.2f}% at t = {result.energy['t'][peak]:.2f} (paper ~10 %)")


if __name__ == "__main__":
    main()
