"""crater.run: the run folder `crater run` writes, and its files read back."""

import csv
import json
import math
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import crater
from conftest import run_cli


def csv_columns(path):
    """The CSV parsed here, independently of crater.tables: comment lines skipped, every cell a float."""
    with open(path, newline="") as f:
        rows = [row for row in csv.reader(f) if row and not row[0].startswith("#")]
    header, body = rows[0], rows[1:]
    return {name: [float(row[k]) for row in body] for k, name in enumerate(header)}


def same_floats(a, b):
    """Equal bit for bit as doubles, NaN equal to NaN."""
    return len(a) == len(b) and all(x == y or (math.isnan(x) and math.isnan(y)) for x, y in zip(a, b))


def test_a_runs_arrays_are_its_csv_files_exactly(quick_recipe, workdir):
    result = crater.run(quick_recipe("arrays", max_time=0.5), out="out/arrays")
    assert result.folder.resolve() == workdir / "out" / "arrays"
    for name, table in (("track", result.track), ("energy", result.energy)):
        expected = csv_columns(result.folder / f"{name}.csv")
        assert list(table) == list(expected), name
        for column, values in expected.items():
            assert table[column].dtype == np.float64
            assert same_floats(table[column].tolist(), values), f"{name}.csv {column}"
    assert len(result.track["t"]) == 51  # a row every 0.01 from 0 to 0.5
    with open(result.folder / "summary.json") as f:
        assert result.summary == json.load(f)
    assert result.summary["kind"] == "impact" and result.summary["status"] == "completed"
    # Other CSVs by name: the run's row of a sweep's results.
    row = result.table("result")
    assert row["depth"][0] == pytest.approx(result.summary["depth"], rel=1e-12)


def test_a_run_is_the_command_lines_run(quick_recipe, workdir):
    path = quick_recipe("same", max_time=0.3)
    result = crater.run(path, out="out/py")
    done = run_cli("run", path, "--out", workdir / "out" / "cli")
    assert done.returncode == 0, done.stderr
    files = sorted(p.name for p in (workdir / "out" / "cli").iterdir())
    assert sorted(p.name for p in result.folder.iterdir()) == files
    for name in ("track.csv", "energy.csv", "final.bed", "recipe.resolved.toml"):
        assert (result.folder / name).read_bytes() == (workdir / "out" / "cli" / name).read_bytes(), name
    assert not list((workdir / "out").glob("*.part"))


def test_an_existing_run_folder_is_refused_without_overwrite(quick_recipe, workdir):
    path = quick_recipe("twice", max_time=0.05)
    first = crater.run(path, out="out/twice")
    before = (first.folder / "summary.json").read_bytes()
    with pytest.raises(crater.OutputError) as refused:
        crater.run(path, out="out/twice", set={"impact.v0": 2.0})
    cli = run_cli("run", path, "--out", "out/twice", cwd=workdir)
    assert cli.returncode == 2
    assert cli.stderr == f"error: {refused.value}\n"
    assert (first.folder / "summary.json").read_bytes() == before
    second = crater.run(path, out="out/twice", overwrite=True, set={"impact.v0": 2.0})
    assert second.summary["depth"] != first.summary["depth"]
    assert "v0 = 2.0" in second.resolved_recipe


def test_tables_skip_comment_lines(workdir):
    (workdir / "t.csv").write_text("# schema: crater/track 1\nt,s,label\n# a note\n0,1.5,a\n\n0.25,nan,b\n")
    table = crater.read_table(workdir / "t.csv")
    assert list(table) == ["t", "s", "label"]
    assert table["t"].tolist() == [0.0, 0.25]
    assert table["s"][0] == 1.5 and math.isnan(table["s"][1])
    assert table["label"].tolist() == ["a", "b"]


INTERRUPTED_RUN = textwrap.dedent(
    """
    import sys, crater
    try:
        crater.run(sys.argv[1], out="out/stopped")
        print("finished")
    except crater.RunInterrupted as e:
        print("interrupted", e.folder, isinstance(e, KeyboardInterrupt))
    """
)


def test_ctrl_c_keeps_the_run_as_interrupted_with_its_checkpoint(quick_recipe, workdir):
    # As test_cli's InterruptStopsARunWithinASecondWhateverItsStep: at dt = 1e-7 with a sample
    # every time unit, 10^7 steps lie between samples, so only the stepping loop's own look at
    # the stop request can end the run soon.
    path = quick_recipe("stopped", max_time=30.0, run_keys="dt = 1e-7\nsample_interval = 1.0\n")
    child = subprocess.Popen([sys.executable, "-c", INTERRUPTED_RUN, str(path)], cwd=workdir, env=dict(os.environ),
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    # Wait until the run is stepping (its staging folder exists), then Ctrl-C.
    deadline = time.monotonic() + 30
    while not list((workdir / "out").glob("stopped.*.part")) and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.5)
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=60)
    took = time.monotonic() - sent
    assert child.returncode == 0, err
    kept = workdir / "out" / "stopped.interrupted"
    assert out.split() == ["interrupted", "out/stopped.interrupted", "True"], err
    assert (kept / "checkpoint.bin").is_file() and (kept / "recipe.resolved.toml").is_file()
    assert not (workdir / "out" / "stopped").exists()
    assert not list((workdir / "out").glob("*.part"))
    assert "run: interrupted;" in err and "crater run --resume out/stopped.interrupted" in err
    # Within 3 s of the signal (test_cli asks 1 s of the command line; Python's start and exit add to it).
    assert took < 3.0
