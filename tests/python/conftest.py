"""Shared fixtures of the Python module's tests (tests/python/README in tests/README.md).

ctest runs each file with PYTHONPATH=build/python (the module as built),
CRATER_EXE (the `crater` executable, whose output the tests compare with)
and CRATER_SOURCE_DIR.
"""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("CRATER_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CRATER_EXE = pathlib.Path(os.environ.get("CRATER_EXE", SOURCE_DIR / "build" / "crater"))
QUICK_BED = SOURCE_DIR / "tests" / "data" / "quick_bed.bed"


def quick_impact_text(name, max_time, extra="", run_keys=""):
    """A quick impact on the committed 1,000-grain bed, as tests/support/cli_helpers.hpp's
    quick_impact_recipe writes it: D_b = 6, rho_b/rho_g = 2, v0 = 1, no settling;
    `run_keys` go into [run], `extra` (more sections) at the end."""
    return (
        f'kind = "impact"\nname = "{name}"\n[impact]\nbed_file = "{QUICK_BED}"\n'
        f"diameter = 6.0\ndensity_ratio = 2.0\nv0 = 1.0\n[run]\nmax_time = {max_time}\n{run_keys}"
        f"[settle]\nenabled = false\n{extra}"
    )


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """A scratch working folder: runs' out/ and the bed cache land there."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("CRATER_CACHE", str(tmp_path / "cache"))
    return tmp_path


@pytest.fixture
def quick_recipe(workdir):
    """quick_recipe(name, max_time, extra="", run_keys="") -> path of a quick impact recipe in the scratch folder."""

    def make(name="quick", max_time=1.0, extra="", run_keys=""):
        path = workdir / f"{name}.toml"
        path.write_text(quick_impact_text(name, max_time, extra, run_keys))
        return path

    return make


def run_cli(*args, cwd=None, env=None):
    """Runs `crater ARGS` and returns the CompletedProcess (text output)."""
    return subprocess.run([str(CRATER_EXE), *map(str, args)], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=300)


BED_BLOCKS = ("x", "y", "vx", "vy", "theta", "omega", "fx", "fy", "torque", "radius", "mass", "inv_mass", "inertia",
              "inv_inertia", "x_initial", "x_at_build", "y_at_build")


def raw_bed(path):
    """A .bed file (format version 2) parsed here from sim/io/bed_file.hpp's layout, independently
    of crater's loader: the header's fields and every block, in the file's own particle order."""
    import numpy as np

    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"CRATRBED"
    version, header_size = np.frombuffer(data, "<u4", 2, 8)
    assert (version, header_size) == (2, 96)
    n, m = (int(v) for v in np.frombuffer(data, "<u8", 2, 16))
    x_min, width, time_ = np.frombuffer(data, "<f8", 3, 40)
    steps, text_p, text_s, builds = (int(v) for v in np.frombuffer(data, "<u8", 4, 64))
    bed = {"n": n, "m": m, "periodic_x": bool(data[32]), "x_min": x_min, "width": width, "time": time_,
           "steps": steps, "builds_since_sort": builds}
    at = header_size
    for name in BED_BLOCKS:
        bed[name] = np.frombuffer(data, "<f8", n, at)
        at += 8 * n
    bed["id"] = np.frombuffer(data, "<u4", n, at)
    at += 4 * n
    bed["kind"] = np.frombuffer(data, "u1", n, at)
    at += n
    springs = np.frombuffer(data, np.dtype([("a", "<u4"), ("b", "<u4"), ("xi", "<f8")]), m, at)
    bed["springs"] = springs
    at += 16 * m
    bed["preparation"] = data[at:at + text_p].decode()
    at += text_p
    bed["summary"] = data[at:at + text_s].decode()
    at += text_s
    assert at + 8 == len(data)
    return bed
