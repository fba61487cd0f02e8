"""crater.read_bed: a .bed file through the C++ loader, ordered by id; a corrupt file refused."""

import numpy as np
import pytest

import crater
from conftest import QUICK_BED, raw_bed, run_cli


def by_id(raw, name):
    """A raw block reordered so that row k is the particle of id k."""
    return raw[name][np.argsort(raw["id"], kind="stable")]


def test_read_bed_holds_the_files_values_by_id_bit_for_bit():
    raw = raw_bed(QUICK_BED)
    bed = crater.read_bed(QUICK_BED)
    n = raw["n"]
    # The committed bed is not stored in id order (a preparation reorders its particles),
    # so reading it "as stored" would not pass what follows.
    assert not np.array_equal(raw["id"], np.arange(n))
    assert np.array_equal(bed["ids"], np.arange(n))
    pairs = {"positions": ("x", "y"), "velocities": ("vx", "vy"), "forces": ("fx", "fy")}
    for name, (a, b) in pairs.items():
        assert bed[name].shape == (n, 2)
        assert np.array_equal(bed[name], np.column_stack([by_id(raw, a), by_id(raw, b)])), name
    singles = {"radii": "radius", "angles": "theta", "spins": "omega", "torques": "torque", "masses": "mass",
               "x_initial": "x_initial", "kinds": "kind"}
    for name, block in singles.items():
        assert np.array_equal(bed[name], by_id(raw, block)), name
    assert bed["kinds"].dtype == np.uint8
    assert bed["box"] == {"periodic_x": raw["periodic_x"], "x_min": raw["x_min"], "width": raw["width"]}
    assert (bed["time"], bed["steps"]) == (raw["time"], raw["steps"])
    assert (bed["preparation"], bed["summary"]) == (raw["preparation"], raw["summary"])
    assert np.array_equal(bed["springs"]["ids"], np.column_stack([raw["springs"]["a"], raw["springs"]["b"]]))
    assert np.array_equal(bed["springs"]["xi"], raw["springs"]["xi"])
    assert set(np.unique(bed["kinds"])) <= set(crater.KINDS)


def test_a_world_from_a_bed_holds_what_read_bed_reads(quick_recipe):
    bed = crater.read_bed(QUICK_BED)
    w = crater.World.from_bed(QUICK_BED)
    assert len(w) == len(bed["ids"]) and w.time == bed["time"] and w.steps == bed["steps"]
    for name in ("positions", "velocities", "radii", "angles", "spins", "masses", "x_initial", "kinds", "ids"):
        assert np.array_equal(getattr(w, name), bed[name]), name
    assert w.box == bed["box"] and w.ball_id is None
    # Under an impact recipe's law (not the defaults: dt = t_c/25 instead of t_c/20) the world
    # steps at that recipe's dt with its kernel, as `crater run` does.
    path = quick_recipe("law", max_time=0.02, run_keys="dt_fraction = 0.04\n")
    with_law = crater.World.from_bed(QUICK_BED, recipe=path)
    summary = crater.run(path, out="out/law").summary
    assert (with_law.dt, with_law.kernel) == (summary["dt"], summary["kernel"])
    assert with_law.dt != w.dt
    assert np.array_equal(with_law.positions, bed["positions"])


def corrupt_copies(workdir):
    data = QUICK_BED.read_bytes()
    flipped = bytearray(data)
    flipped[len(data) // 2] ^= 0x01
    (workdir / "flipped.bed").write_bytes(bytes(flipped))
    (workdir / "truncated.bed").write_bytes(data[:-100])
    return [workdir / "flipped.bed", workdir / "truncated.bed"]


def test_a_corrupt_bed_is_refused_with_the_loaders_message(workdir):
    for path in corrupt_copies(workdir):
        with pytest.raises(crater.BedFileError) as refused:
            crater.read_bed(path)
        message = str(refused.value)
        assert message.startswith(str(path) + ": ")
        with pytest.raises(crater.BedFileError) as again:
            crater.World.from_bed(path)
        assert str(again.value) == message
        # The command line refuses a recipe naming the file with the same loader's message.
        recipe = workdir / f"strike_{path.stem}.toml"
        recipe.write_text(f'kind = "impact"\nname = "s"\n[impact]\nbed_file = "{path}"\n[settle]\nenabled = false\n')
        done = run_cli("check", recipe)
        assert done.returncode == 2
        assert message in done.stderr, done.stderr
