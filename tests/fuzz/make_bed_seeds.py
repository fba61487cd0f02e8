#!/usr/bin/env python3
"""Writes the small bed files of corpus/bed_file/ (the committed test beds
are 70-175 kB, far past what a fuzzer mutates well): a few grains on a floor
row, a ball, springs, both texts, in format versions 2 and 1, laid out as
sim/io/bed_file.hpp says. Rerun after a change of the format:
    python3 tests/fuzz/make_bed_seeds.py tests/fuzz/corpus/bed_file
"""
import math
import struct
import sys
from pathlib import Path


def fnv1a(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def bed(version, particles, springs, periodic=1, x_min=0.0, width=8.0, prep=b"", summary=b""):
    n, m = len(particles), len(springs)
    header = 96 if version >= 2 else 88
    out = bytearray(b"CRATRBED")
    out += struct.pack("<IIQQB7x", version, header, n, m, periodic)
    out += struct.pack("<dddQQQ", x_min, width, 0.25, 100, len(prep), len(summary))
    if version >= 2:
        out += struct.pack("<Q", 3)  # builds since the last sort
    fields = ["x", "y", "vx", "vy", "theta", "omega", "fx", "fy", "torque", "radius", "mass", "inv_mass",
              "inertia", "inv_inertia", "x_initial"]
    if version >= 2:
        fields += ["x_at_build", "y_at_build"]
    for f in fields:
        out += b"".join(struct.pack("<d", p[f]) for p in particles)
    out += b"".join(struct.pack("<I", p["id"]) for p in particles)
    out += bytes(p["kind"] for p in particles)
    for a, b, xi in springs:
        out += struct.pack("<IId", a, b, xi)
    out += prep + summary
    out += struct.pack("<Q", fnv1a(bytes(out)))
    return bytes(out)


def particle(i, x, y, r=0.5, kind=0, v=(0.0, 0.0)):
    fixed = kind == 1
    mass = math.pi * r * r / (math.pi * 0.25)  # a grain of diameter 1 has mass 1
    inertia = 0.5 * mass * r * r
    return dict(id=i, kind=kind, x=x, y=y, vx=v[0], vy=v[1], theta=0.1 * i, omega=0.0, fx=0.0, fy=-mass,
                torque=0.0, radius=r, mass=mass, inv_mass=0.0 if fixed else 1 / mass, inertia=inertia,
                inv_inertia=0.0 if fixed else 1 / inertia, x_initial=x, x_at_build=x + 0.01, y_at_build=y)


def main(folder):
    folder = Path(folder)
    floor = [particle(i, 0.5 + i, 0.5, kind=1) for i in range(8)]
    grains = [particle(8 + i, 0.5 + i + 0.5 * (i % 2), 1.36 + 0.87 * (i // 8), r=0.45 + 0.01 * (i % 5))
              for i in range(8)]
    prep = b'kind = "bed"\nname = "fuzz_seed"\n[bed]\nn_grains = 8\n'
    summary = b'{"packing": 0.8, "grains": 8}'
    springs = [(0, 8, 0.001), (1, 9, -0.002), (8, 9, 0.0)]
    seeds = {
        "v2_floor_and_grains.bed": bed(2, floor + grains, springs, prep=prep, summary=summary),
        "v2_ball.bed": bed(2, floor + [particle(8, 4.0, 3.0, r=1.5, kind=2, v=(0.0, -2.0))], [], prep=prep),
        "v2_wall_open_box.bed": bed(2, [particle(0, 1.0, 1.0, kind=3), particle(1, 2.2, 1.0)], [(0, 1, 0.5)],
                                    periodic=0, x_min=-1.0, width=5.0),
        "v2_one_grain.bed": bed(2, [particle(0, 0.5, 0.5)], []),
        "v2_empty.bed": bed(2, [], [], summary=b"{}"),
        "v1_floor_and_grains.bed": bed(1, floor + grains, springs, prep=prep, summary=summary),
    }
    for name, data in seeds.items():
        (folder / name).write_bytes(data)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).parent / "corpus" / "bed_file")
