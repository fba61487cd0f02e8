"""crater.World: stepped by hand, the command line's run bit for bit; its readouts by id."""

import numpy as np
import pytest

import crater
from conftest import QUICK_BED, SOURCE_DIR, quick_impact_text, raw_bed, run_cli

FIXED = 1  # crater.KINDS: the floor


@pytest.fixture(scope="module")
def strike(tmp_path_factory):
    """A fast ball (v0 = 5, so the lists are rebuilt often and the particles reordered) on the quick
    bed, run by `crater run` to max_time = 1: its recipe and run folder."""
    folder = tmp_path_factory.mktemp("strike")
    recipe = folder / "fast.toml"
    recipe.write_text(quick_impact_text("fast", 1.0).replace("v0 = 1.0", "v0 = 5.0"))
    done = run_cli("run", recipe, "--out", folder / "cli", cwd=folder)
    assert done.returncode == 0, done.stderr
    return recipe, folder / "cli"


def test_stepping_by_hand_gives_the_command_lines_final_state_bit_for_bit(strike):
    recipe, cli = strike
    final = crater.read_bed(cli / "final.bed")
    w = crater.World.from_recipe(recipe)
    # The CLI's run ended at max_time after a whole number of samples; final.bed's clock says how many
    # steps it took since the release, which is where from_recipe leaves the world.
    n = final["steps"] - w.steps
    assert n > 4000
    for chunk in (1, 999, n - 1000):  # any cut of the steps gives the same run
        w.step(chunk)
    assert (w.steps, w.time) == (final["steps"], final["time"])
    for name in ("positions", "velocities", "angles", "spins", "radii", "masses", "kinds", "ids"):
        assert np.array_equal(getattr(w, name), final[name]), name
    assert w.kinds[w.ball_id] == 2 and w.radii[w.ball_id] == 3.0
    # The ledger's channels are energy.csv's last row (the sample at this very step).
    energy = crater.Result(cli).energy
    e = w.energy()
    assert e["ledger"]
    expected = {
        "D_gg_n": e["normal_dissipation"]["grain_grain"],
        "D_gg_t": e["tangential_dissipation"]["grain_grain"],
        "D_bg_n": e["normal_dissipation"]["projectile_grain"],
        "D_bg_t": e["tangential_dissipation"]["projectile_grain"],
        "K_g_trans": e["kinetic_grain_translational"],
        "K_g_rot": e["kinetic_grain_rotational"],
        "K_b": e["kinetic_projectile_translational"] + e["kinetic_projectile_rotational"],
        "dU_g": e["delta_potential_grain"],
        "residual": e["residual"],
    }
    for column, value in expected.items():
        assert energy[column][-1] == value, column


def test_arrays_stay_ordered_by_id_while_the_world_reorders_its_particles(strike):
    recipe, cli = strike
    w = crater.World.from_recipe(recipe)
    before = w.arrays()
    # The run reordered its particles (final.bed is stored in the world's own order, which is no
    # longer the bed's with the ball after it): otherwise what follows would pass in index order too.
    stored_at_release = np.append(raw_bed(QUICK_BED)["id"], w.ball_id)
    assert not np.array_equal(raw_bed(cli / "final.bed")["id"], stored_at_release)
    w.step(crater.read_bed(cli / "final.bed")["steps"] - w.steps)
    after = w.arrays()
    fixed = before["kinds"] == FIXED
    assert fixed.sum() > 20
    # The floor does not move: by id, its grains are where they were, bit for bit.
    assert np.array_equal(after["positions"][fixed], before["positions"][fixed])
    assert np.array_equal(after["ids"], np.arange(len(after["ids"])))
    assert np.array_equal(after["radii"], before["radii"]) and np.array_equal(after["kinds"], before["kinds"])
    assert np.array_equal(after["x_initial"], before["x_initial"])


def brute_force_contacts(w):
    """Every touching pair found by testing all pairs (periodic in x), independently of the lists."""
    x, y = w.positions[:, 0], w.positions[:, 1]
    r = w.radii
    dx = x[None, :] - x[:, None]
    if w.box["periodic_x"]:
        dx -= w.box["width"] * np.round(dx / w.box["width"])
    dy = y[None, :] - y[:, None]
    overlap = r[:, None] + r[None, :] - np.hypot(dx, dy)
    i, j = np.nonzero(np.triu(overlap > 0, k=1))
    both_immobile = (w.kinds[i] == FIXED) & (w.kinds[j] == FIXED)
    return i[~both_immobile], j[~both_immobile], overlap[i, j][~both_immobile]


def test_contacts_are_every_touching_pair_by_id(quick_recipe):
    w = crater.World.from_recipe(quick_recipe("contacts", max_time=1.0))
    w.step(800)  # the ball is in the bed
    c = w.contacts()
    i, j, overlap = brute_force_contacts(w)
    assert np.array_equal(c["ids"], np.column_stack([i, j]))  # the same pairs, sorted by (id_a, id_b)
    assert np.allclose(c["overlap"], overlap, rtol=0, atol=1e-12)
    ball = (c["ids"] == w.ball_id).any(axis=1)
    assert ball.sum() >= 1  # the ball touches the bed
    assert set(c["class"][ball]) <= {1, 4} and set(c["class"][~ball]) <= {0, 2}
    # Normal force k_n delta with the default k_n = 2e5 of both laws; tangential within mu k_n delta.
    assert np.allclose(c["normal_force"], 2e5 * c["overlap"], rtol=1e-12, atol=0)
    assert np.all(c["tangential_force"] <= 0.5 * c["normal_force"] * (1 + 1e-12))
    assert c["tangential_force"].max() > 0


def test_a_bed_recipe_gives_its_prepared_bed_and_other_kinds_are_refused(workdir):
    bed_recipe = SOURCE_DIR / "tests" / "data" / "lammps_bed.toml"
    done = run_cli("run", bed_recipe, "--out", workdir / "bed", cwd=workdir)
    assert done.returncode == 0, done.stderr
    w = crater.World.from_recipe(bed_recipe)  # from the cache the run filled
    assert np.array_equal(w.positions, crater.read_bed(workdir / "bed" / "bed.bed")["positions"])
    with pytest.raises(ValueError, match="has no world to step"):
        crater.World.from_recipe(SOURCE_DIR / "recipes" / "fig3_poncelet.toml")


def test_ctrl_c_stops_stepping_at_a_whole_step(quick_recipe):
    import os
    import signal
    import threading

    w = crater.World.from_recipe(quick_recipe("stepping", max_time=1.0))
    start = w.steps
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt, match="stopped by Ctrl-C after"):
        w.step(10**8)
    timer.join()
    assert 0 < w.steps - start < 10**8
    w.step(10)  # the stop request is gone: stepping goes on
    assert w.steps - start > 10


def test_a_grain_pulled_by_hand_follows_and_its_work_closes_the_ledger(quick_recipe):
    # The impact world with its ledger on: the highest free grain lifted 3 d_g
    # by hand and let go. It follows the anchor; the hand's work is booked, so
    # the residual stays a small part of what moved (the C++ suite's bound, 0.5 %).
    w = crater.World.from_recipe(quick_recipe("pull", max_time=1.0))
    grains = np.nonzero(w.kinds == 0)[0]
    held = int(w.ids[grains[np.argmax(w.positions[grains, 1])]])
    x0, y0 = w.positions[held]
    for k in range(1, 11):
        w.pull(held, x0, y0 + 0.3 * k)
        w.step(200)
    lifted = w.positions[held, 1] - y0
    w.release()
    w.step(2000)
    e = w.energy()
    assert lifted > 2.5
    assert e["external_work"] > 5.0
    assert abs(e["residual"]) < 0.005 * (e["external_work"] + e["dissipated"])
    with pytest.raises(ValueError, match="no particle of id"):
        w.pull(10**6, 0.0, 0.0)


def test_an_oblique_ball_leaves_along_impact_angle(quick_recipe):
    """impact.angle through a recipe's --set: at release the ball moves at v0 (sin a, -cos a)."""
    for angle in (-30.0, 0.0, 60.0):
        w = crater.World.from_recipe(quick_recipe(), set={"impact.v0": 2.0, "impact.angle": angle})
        a = np.radians(angle)
        assert np.allclose(w.velocities[w.ball_id], [2.0 * np.sin(a), -2.0 * np.cos(a)], rtol=0, atol=1e-12), angle
