#!/usr/bin/env python3
"""Reads what test_vtk_image wrote with VTK's own XML reader (Debian's
python3-vtk9) and checks it against the reference the test wrote beside it
(fields.txt: the grid, then one line per field, every double in hex): the
dimensions, origin and spacing, the set of arrays, and every value bit for
bit (raw Float64). Exit 0 when all holds."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "support"))
from vtk_read import read_imagedata  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402


def main(folder):
    folder = Path(folder)
    lines = (folder / "fields.txt").read_text().split("\n")
    nx, ny = (int(v) for v in lines[0].split())
    origin_x, origin_y, hx, hy = (float.fromhex(v) for v in lines[1].split())
    image = read_imagedata(folder / "fields.vti")
    assert image.GetDimensions() == (nx, ny, 1), (image.GetDimensions(), nx, ny)
    assert image.GetOrigin() == (origin_x, origin_y, 0.0), image.GetOrigin()
    assert image.GetSpacing() == (hx, hy, 1.0), image.GetSpacing()
    data = image.GetPointData()
    names = {data.GetArrayName(k) for k in range(data.GetNumberOfArrays())}
    checked = 0
    for line in lines[2:]:
        if not line:
            continue
        name, *values = line.split(",")
        assert name in names, (name, names)
        got = vtk_to_numpy(data.GetArray(name))
        assert len(got) == nx * ny == len(values), (name, len(got), len(values))
        for k, v in enumerate(values):
            assert got[k] == float.fromhex(v), (name, k, got[k], v)
        checked += 1
    assert checked == len(names), (checked, names)
    print(f"ok: {nx} x {ny} cells, {checked} fields")


if __name__ == "__main__":
    main(sys.argv[1])
