"""A finished run folder, read back: summary.json as a dict, every CSV as a
dict of numpy arrays (crater.tables.read_table)."""

import json
import pathlib

from . import tables


class Result:
    """The run folder `folder` of a finished run (crater.run returns one;
    Result(path) opens any run folder on disk).

    ``summary``: summary.json as a dict (every key the runner wrote).
    ``track``, ``energy``: an impact's track.csv and energy.csv as dicts of
    numpy arrays, one per column (None if the run wrote no such file, e.g.
    output.energy = false). ``table(name)``: any CSV of the folder by name
    ("preparation", "packing_profile", "control", "result").
    """

    def __init__(self, folder):
        self.folder = pathlib.Path(folder)
        summary = self.folder / "summary.json"
        if not summary.is_file():
            raise FileNotFoundError(f"{self.folder}: no summary.json: not a finished run folder")
        with open(summary, encoding="utf-8") as f:
            self.summary = json.load(f)

    def tables(self):
        """The names of the CSV files in the folder (without .csv), sorted."""
        return sorted(p.stem for p in self.folder.glob("*.csv"))

    def table(self, name):
        """The CSV file NAME.csv of the folder as {column: numpy array}."""
        path = self.folder / (name if name.endswith(".csv") else name + ".csv")
        if not path.is_file():
            raise KeyError(f"{self.folder} has no {path.name} (it has: {', '.join(self.tables()) or 'no CSV'})")
        return tables.read_table(path)

    def _optional_table(self, name):
        return self.table(name) if (self.folder / f"{name}.csv").is_file() else None

    @property
    def track(self):
        """track.csv: t, s, s_dot, s_ddot (None if absent)."""
        return self._optional_table("track")

    @property
    def energy(self):
        """energy.csv: t and every Fig. 2 channel, also over E0 (None if absent)."""
        return self._optional_table("energy")

    @property
    def resolved_recipe(self):
        """The text of recipe.resolved.toml."""
        return (self.folder / "recipe.resolved.toml").read_text(encoding="utf-8")

    def final_bed(self):
        """final.bed (an impact's final state) read by crater.read_bed."""
        from . import _core

        return _core.read_bed(self.folder / "final.bed")

    def __repr__(self):
        return f"Result(folder='{self.folder}', kind='{self.summary.get('kind')}', status='{self.summary.get('status')}')"
