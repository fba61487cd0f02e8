"""The example scripts of python/examples, run as a user runs them, on a small impact."""

import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import crater  # noqa: E402
from conftest import QUICK_BED, SOURCE_DIR  # noqa: E402

EXAMPLES = SOURCE_DIR / "python" / "examples"
# The Fig. 2 recipe made small: the quick bed instead of the paper's, a smaller, slower ball.
SMALL_FIG2 = ["--set", "impact.bed_recipe=", "--set", f"impact.bed_file={QUICK_BED}", "--set", "impact.diameter=8",
              "--set", "impact.v0=3", "--set", "run.max_time=6", "--set", "settle.enabled=false"]


@pytest.fixture(scope="module")
def small_fig2(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fig2")
    done = subprocess.run([sys.executable, str(EXAMPLES / "fig2_energy_shares.py"),
                           str(SOURCE_DIR / "recipes" / "fig2_energy_partition.toml"), *SMALL_FIG2,
                           "--out", str(folder / "run")], cwd=folder, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return folder / "run", done.stdout


def test_the_fig2_script_prints_the_summarys_shares(small_fig2):
    folder, printed = small_fig2
    summary = crater.Result(folder).summary
    rows = {line[:28].strip(): line[28:].split() for line in printed.splitlines()[2:8]}
    # Each printed share (two decimals of a percent) is summary.json's, which the C++ runner computed.
    pairs = {"D_gg^t  grain friction": ["D_gg_t"], "D_gg^n  grain collisions": ["D_gg_n"],
             "dU_g    lifting grains": ["dU_g"], "K_g     grain kinetic": ["K_g_trans", "K_g_rot"],
             "D_bg    ball-grain": ["D_bg_n", "D_bg_t"]}
    for label, keys in pairs.items():
        at_stop = float(rows[label][0].rstrip("%"))
        at_end = float(rows[label][1].rstrip("%"))
        assert at_stop == pytest.approx(100 * sum(summary["shares_at_stop"][k] for k in keys), abs=0.006), label
        assert at_end == pytest.approx(100 * sum(summary["final_shares"][k] for k in keys), abs=0.006), label
    assert summary["stopping_time"] < 6.0  # the ball stopped before max_time, so "at stop" is not "at end"


def test_the_plot_script_draws_every_disk_into_a_png(small_fig2, tmp_path):
    folder, _ = small_fig2
    for colour in ("initial_x", "speed"):
        png = tmp_path / f"{colour}.png"
        done = subprocess.run([sys.executable, str(EXAMPLES / "plot_final_state.py"), str(folder), "--colour", colour,
                               "--out", str(png)], capture_output=True, text=True, timeout=120)
        assert done.returncode == 0, done.stderr
        image = matplotlib.image.imread(png)
        assert image.shape[0] > 500 and image.shape[1] > 500
        rgb = image[:, :, :3]
        # The ball's dark red (0.55, 0.05, 0.05) covers a disk of diameter 8 among ~1,000 grains.
        ball = (np.abs(rgb - [0.55, 0.05, 0.05]).max(axis=2) < 0.02).mean()
        assert 0.005 < ball < 0.2, colour
        # The floor's grey and, in the initial-x mode, both band colours are there.
        assert (np.abs(rgb - 0.5).max(axis=2) < 0.02).mean() > 0.001, colour
        if colour == "initial_x":
            for band in ([0.85, 0.65, 0.25], [0.30, 0.45, 0.70]):
                assert (np.abs(rgb - band).max(axis=2) < 0.02).mean() > 0.05, band
