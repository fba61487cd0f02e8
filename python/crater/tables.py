"""The CSV files of a run folder, read as a dict of numpy arrays, one per column.

crater writes plain comma-separated values without quotes: a header line,
then rows. Lines that start with '#' (a schema line, comments) and blank
lines are skipped wherever they are. A column of numbers ("nan" and "inf"
included, an empty cell read as nan) becomes a float64 array, any other
column an array of strings. fmt writes every double in its shortest
round-trip form, so the floats are the run's own bits.
"""

import numpy as np


def read_table(path):
    """{column name: numpy array} of the CSV file at `path`, columns in file order."""
    header = None
    rows = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, start=1):
            line = line.rstrip("\r\n")
            if not line.strip() or line.startswith("#"):
                continue
            fields = line.split(",")
            if header is None:
                header = fields
                continue
            if len(fields) != len(header):
                raise ValueError(f"{path}:{number}: {len(fields)} fields, the header has {len(header)}")
            rows.append(fields)
    if header is None:
        raise ValueError(f"{path}: no header line")
    columns = {}
    for k, name in enumerate(header):
        cells = [row[k] for row in rows]
        try:
            columns[name] = np.array([float(c) if c.strip() else np.nan for c in cells], dtype=np.float64)
        except ValueError:
            columns[name] = np.array(cells, dtype=str)
    return columns
