"""crater: the 2D DEM impact workbench from Python (docs/python.md).

    import crater
    r = crater.load_recipe("recipes/small_impact.toml", set={"impact.v0": 3.0})
    result = crater.run(r, out="out/py_run")          # the run folder `crater run` writes
    result.summary["depth"], result.track["s"], result.energy["gg_tangential_over_E0"]

    w = crater.World.from_recipe(r)                    # the same world, at release
    w.step(1000)
    w.positions, w.velocities, w.contacts(), w.energy()   # copies ordered by particle id

    bed = crater.read_bed("tests/data/quick_bed.bed")  # a .bed file's arrays

Every array a World or read_bed hands out is a copy ordered by particle id
(row k is the particle of id k): the world reorders its particles internally
whenever it rebuilds its neighbour lists, so indices are meaningless across
steps; ids never change.
"""

from ._core import CONTACT_CLASSES, KINDS, Recipe, World, read_bed
from .errors import BedFileError, HealthError, OutputError, RecipeError, RunInterrupted
from .result import Result
from .running import load_recipe, run
from .tables import read_table

__all__ = [
    "BedFileError",
    "CONTACT_CLASSES",
    "HealthError",
    "KINDS",
    "OutputError",
    "Recipe",
    "RecipeError",
    "Result",
    "RunInterrupted",
    "World",
    "load_recipe",
    "read_bed",
    "read_table",
    "run",
]
