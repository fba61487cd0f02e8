"""crater.load_recipe: the command line's loader, its refusals word for word."""

import pathlib

import pytest

import crater
from conftest import SOURCE_DIR, run_cli

BAD_RECIPES = sorted(p for p in (SOURCE_DIR / "tests" / "recipes").glob("*.toml") if not p.name.startswith("small_"))


def test_a_recipe_loads_with_its_name_kind_path_and_resolved_text(quick_recipe, workdir):
    path = quick_recipe("loaded", max_time=0.05)
    r = crater.load_recipe(path)
    assert (r.name, r.kind, pathlib.Path(r.path)) == ("loaded", "impact", path)
    assert "loaded" in repr(r) and "impact" in repr(r)
    # The resolved text is the run folder's recipe.resolved.toml, byte for byte.
    done = run_cli("run", path, "--out", workdir / "cli")
    assert done.returncode == 0, done.stderr
    assert r.resolved == (workdir / "cli" / "recipe.resolved.toml").read_text()


def test_overrides_as_a_dict_or_a_list_are_the_command_lines(quick_recipe, workdir):
    path = quick_recipe("overridden", max_time=0.05)
    as_dict = crater.load_recipe(path, set={"impact.v0": 2.5, "impact.diameter": 8, "output.energy": False})
    as_list = crater.load_recipe(path, set=["impact.v0=2.5", "impact.diameter=8", "output.energy=false"])
    assert as_dict.resolved == as_list.resolved
    assert "v0 = 2.5" in as_dict.resolved and "diameter = 8.0" in as_dict.resolved
    done = run_cli("run", path, "--out", workdir / "cli", "--set", "impact.v0=2.5", "--set", "impact.diameter=8",
                   "--set", "output.energy=false")
    assert done.returncode == 0, done.stderr
    assert as_dict.resolved == (workdir / "cli" / "recipe.resolved.toml").read_text()
    # A Recipe given back to load_recipe keeps its own overrides and adds these.
    again = crater.load_recipe(as_list, set={"impact.v0": 3.0})
    assert again.overrides == ["impact.v0=2.5", "impact.diameter=8", "output.energy=false", "impact.v0=3.0"]
    assert "v0 = 3.0" in again.resolved


@pytest.mark.parametrize("bad", BAD_RECIPES, ids=lambda p: p.stem)
def test_a_refusal_carries_the_command_lines_message_exactly(bad, workdir):
    with pytest.raises(crater.RecipeError) as refused:
        crater.load_recipe(bad)
    assert isinstance(refused.value, ValueError)
    done = run_cli("run", bad, "--out", workdir / "never")
    assert done.returncode == 2
    # `crater run` prints the message and a newline, and nothing else, before it makes anything.
    assert done.stderr == str(refused.value) + "\n"
    assert refused.value.messages == str(refused.value).split("\n")
    assert not (workdir / "never").exists()


def test_a_refused_override_names_it_as_set_does(quick_recipe, workdir):
    path = quick_recipe("bad_override", max_time=0.05)
    with pytest.raises(crater.RecipeError) as refused:
        crater.load_recipe(path, set={"impact.diameter": -1})
    done = run_cli("check", path, "--set", "impact.diameter=-1")
    assert done.returncode == 2
    assert done.stderr == str(refused.value) + "\n"
    assert "--set impact.diameter=-1" in str(refused.value)
