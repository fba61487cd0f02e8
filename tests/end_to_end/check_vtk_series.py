#!/usr/bin/env python3
"""Opens a run folder's particles.pvd and contacts.pvd as ParaView would:
every dataset they name is read by VTK's own XML reader (Debian's
python3-vtk9); checks the number of captures, the particle count of each,
that every contact line has its cell data, that the last capture's network
has more contacts than particles, and that its positions are the final
state's (final.csv: x, y in hex, by index)."""
import csv
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
from vtk_read import collection, read_polydata as read  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402


def main(run, captures):
    run = Path(run)
    parts, lines = collection(run / "particles.pvd"), collection(run / "contacts.pvd")
    assert len(parts) == captures and len(lines) == captures, (len(parts), len(lines), captures)
    times = [t for t, _ in parts]
    assert times == sorted(times) and len(set(times)) == len(times), times
    final = list(csv.DictReader(open(run / "final.csv")))
    for (t, p), (_, c) in zip(parts, lines):
        pd = read(p)
        # A preparation's rough wall is there until it is removed: the count is the last capture's only.
        assert pd.GetNumberOfPoints() >= len(final), (p, pd.GetNumberOfPoints())
        for name in ("radius", "velocity", "id", "kind", "x_initial"):
            assert pd.GetPointData().GetArray(name).GetNumberOfTuples() == pd.GetNumberOfPoints(), (p, name)
        cd = read(c)
        for name in ("normal_force", "tangential_force", "overlap", "class"):
            assert cd.GetCellData().GetArray(name).GetNumberOfTuples() == cd.GetNumberOfLines(), (c, name)
    # The end state is a packed bed: a contact network, not a few touching pairs.
    assert read(lines[-1][1]).GetNumberOfLines() > len(final), (lines[-1][1], len(final))
    assert read(parts[-1][1]).GetNumberOfPoints() == len(final)
    xyz = vtk_to_numpy(read(parts[-1][1]).GetPoints().GetData())
    for k, row in enumerate(final):
        assert xyz[k][0] == float.fromhex(row["x"]) and xyz[k][1] == float.fromhex(row["y"]), k
    print(f"ok: {captures} captures at t = {times[0]:g} .. {times[-1]:g}, {len(final)} particles at the end")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
