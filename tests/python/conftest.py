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
