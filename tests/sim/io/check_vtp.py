#!/usr/bin/env python3
"""Reads what test_vtk_polydata wrote with VTK's own XML reader (Debian's
python3-vtk9) and checks it against the reference the test wrote beside it:
the numbers of points, cells and arrays, and every position and force equal
to the state's (raw Float64: exactly). Exit 0 when all holds."""
import csv
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "support"))
from vtk_read import collection, read_polydata as read  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402


def main(folder):
    folder = Path(folder)
    ref = list(csv.DictReader(open(folder / "particles.csv")))
    contacts = list(csv.DictReader(open(folder / "contacts.csv")))
    parts = read(folder / "particles_00000.vtp")
    n = len(ref)
    assert parts.GetNumberOfPoints() == n, (parts.GetNumberOfPoints(), n)
    assert parts.GetNumberOfVerts() == n, parts.GetNumberOfVerts()
    data = parts.GetPointData()
    names = {data.GetArrayName(k) for k in range(data.GetNumberOfArrays())}
    wanted = {"radius", "velocity", "spin", "x_initial", "speed", "kind", "id", "coordination", "local_packing", "psi6"}
    assert wanted <= names, wanted - names
    xyz = vtk_to_numpy(parts.GetPoints().GetData())
    radius = vtk_to_numpy(data.GetArray("radius"))
    for k, row in enumerate(ref):
        assert xyz[k][0] == float.fromhex(row["x"]) and xyz[k][1] == float.fromhex(row["y"]) and xyz[k][2] == 0.0, k
        assert radius[k] == float.fromhex(row["radius"]), k
    lines = read(folder / "contacts_00000.vtp")
    assert lines.GetNumberOfLines() == len(contacts), (lines.GetNumberOfLines(), len(contacts))
    assert lines.GetNumberOfPoints() == 2 * len(contacts)
    fn = vtk_to_numpy(lines.GetCellData().GetArray("normal_force"))
    for k, row in enumerate(contacts):
        assert fn[k] == float.fromhex(row["normal_force"]), k
    # The collections: every dataset they name reads, at increasing times.
    for pvd in ("particles.pvd", "contacts.pvd"):
        sets = collection(folder / pvd)
        assert len(sets) == 2, (pvd, len(sets))
        times = [t for t, _ in sets]
        assert times == sorted(times) and times[0] < times[1], times
        for _, f in sets:
            read(f)
    print(f"ok: {n} particles, {len(contacts)} contacts, 2 captures each")


if __name__ == "__main__":
    main(sys.argv[1])
