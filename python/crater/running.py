"""crater.load_recipe and crater.run: the command line's loader and its run of one recipe."""

import os

from . import _core
from .errors import HealthError, RunInterrupted
from .overrides import override_strings
from .result import Result


def load_recipe(path, set=None, force=False):  # noqa: A002 - `set` is the command line's --set
    """Reads and checks a recipe as `crater run` does.

    ``path``: the recipe file (relative to the working folder). ``set``: overrides,
    a dict {"impact.v0": 5.0} or a list ["impact.v0=5.0"], read as --set reads
    them. ``force``: as --force, a run estimated at over a week is not refused.
    If ``path`` is already a Recipe, it is loaded again from its file with its
    own overrides and then these. Raises crater.RecipeError listing every problem,
    the message exactly as the command line prints it.
    """
    if isinstance(path, _core.Recipe):
        return _core.load_recipe(path.path, list(path.overrides) + override_strings(set), force)
    return _core.load_recipe(os.fspath(path), override_strings(set), force)


def run(recipe, out=None, overwrite=False, set=None, cache=None):  # noqa: A002
    """Runs one recipe (a Recipe or a path, with ``set`` overrides) into its run
    folder exactly as `crater run RECIPE --out OUT [--overwrite]` does: staged in
    OUT.<pid>.part, published as OUT when it ends. ``out`` defaults to
    out/NAME-TIMESTAMP, ``cache`` (the bed cache) to $CRATER_CACHE or out/cache.

    Returns a crater.Result. An OUT that holds a run raises crater.OutputError
    unless overwrite (the old run is replaced only once the new one has finished).
    Ctrl-C stops the run at a whole step, keeps it as OUT.interrupted and raises
    crater.RunInterrupted (a KeyboardInterrupt) naming that folder; a failed
    health check keeps OUT.failed and raises crater.HealthError. A sweep recipe
    is refused: `crater run` runs sweeps.
    """
    loaded = load_recipe(recipe, set=set) if set is not None or not isinstance(recipe, _core.Recipe) else recipe
    end, folder, message = _core.run_recipe(
        loaded, None if out is None else os.fspath(out), bool(overwrite), None if cache is None else os.fspath(cache)
    )
    if end == "interrupted":
        raise RunInterrupted(f"run interrupted; what it made is in {folder}", folder)
    if end == "failed":
        report = (folder / "health_failure.txt").read_text(encoding="utf-8")
        raise HealthError(message, report=report, folder=folder)
    return Result(folder)
