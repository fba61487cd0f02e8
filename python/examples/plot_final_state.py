#!/usr/bin/env python3
"""A run's final state drawn with matplotlib: every disk a circle, coloured by
its initial x in bands (as the paper's Fig. 1) or by its speed.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/plot_final_state.py out/RUN --out final.png
    PYTHONPATH=build/python /usr/bin/python3 python/examples/plot_final_state.py tests/data/quick_bed.bed \\
        --colour speed --out bed.png

The argument is a run folder (its final.bed, or a bed run's bed.bed) or a .bed file.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

import crater  # noqa: E402


def bed_path(given):
    path = pathlib.Path(given)
    if path.is_dir():
        for name in ("final.bed", "bed.bed"):
            if (path / name).is_file():
                return path / name
        raise SystemExit(f"{path}: no final.bed or bed.bed")
    return path


def colours(bed, mode, band_width):
    """An RGBA row per particle: the floor grey, the ball dark red, grains by mode."""
    if mode == "speed":
        speed = np.hypot(bed["velocities"][:, 0], bed["velocities"][:, 1])
        rgba = plt.cm.viridis(speed / max(speed.max(), 1e-12))
    else:  # alternating bands of initial x, two shades each as Fig. 1
        band = np.floor((bed["x_initial"] - bed["box"]["x_min"]) / band_width).astype(int)
        palette = np.array([[0.85, 0.65, 0.25, 1.0], [0.30, 0.45, 0.70, 1.0]])
        rgba = palette[band % 2]
    kinds = {name: value for value, name in crater.KINDS.items()}
    rgba[bed["kinds"] == kinds["fixed"]] = [0.5, 0.5, 0.5, 1.0]
    rgba[bed["kinds"] == kinds["projectile"]] = [0.55, 0.05, 0.05, 1.0]
    return rgba


def plot(bed, mode="initial_x", band_width=10.0, out="final_state.png", title=None):
    xy = bed["positions"].copy()
    box = bed["box"]
    if box["periodic_x"]:  # a disk is drawn where it is in the box
        xy[:, 0] = box["x_min"] + np.mod(xy[:, 0] - box["x_min"], box["width"])
    diameters = 2 * bed["radii"]
    bottom, top = (xy[:, 1] - bed["radii"]).min(), (xy[:, 1] + bed["radii"]).max()
    height = top - bottom
    fig, ax = plt.subplots(figsize=(10, 10 * max(0.2, min(2.0, height / box["width"]))), dpi=120)
    ax.add_collection(EllipseCollection(diameters, diameters, np.zeros_like(diameters), units="x", offsets=xy,
                                        offset_transform=ax.transData, facecolors=colours(bed, mode, band_width),
                                        edgecolors="none"))
    if mode == "speed":
        speed = np.hypot(bed["velocities"][:, 0], bed["velocities"][:, 1])
        scale = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(0.0, max(speed.max(), 1e-12)))
        fig.colorbar(scale, ax=ax, shrink=0.6, label="speed [sqrt(g d_g)]")
    ax.set_xlim(box["x_min"], box["x_min"] + box["width"])
    ax.set_ylim(bottom, top)
    ax.set_aspect("equal")
    ax.set_xlabel("x [d_g]")
    ax.set_ylabel("y [d_g]")
    ax.set_title(title or f"t = {bed['time']:.2f}, coloured by {mode.replace('_', ' ')}")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("source", help="a run folder or a .bed file")
    parser.add_argument("--colour", choices=["initial_x", "speed"], default="initial_x")
    parser.add_argument("--band-width", type=float, default=10.0, help="width of the initial-x bands [d_g]")
    parser.add_argument("--out", default="final_state.png")
    args = parser.parse_args()
    print(plot(crater.read_bed(bed_path(args.source)), args.colour, args.band_width, args.out))


if __name__ == "__main__":
    main()
