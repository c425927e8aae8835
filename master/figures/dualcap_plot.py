"""Shared pieces of the dualcap figure scripts: the paper's outcome colours, CSV/JSON reading,
the matplotlib check (exit status 3 tells `dualcap` that matplotlib is missing) and the line
that says what was drawn."""

import csv
import json
import os
import sys

# Figs. 12-17 of the paper: green capture, red collision with the base, orange getting away.
OUTCOME_COLOURS = {
    "capture": "#2ca02c",
    "base_collision": "#d62728",
    "escape": "#ff7f0e",
    "failed": "#8c8c8c",
}
OUTCOME_LABELS = {
    "capture": "capture",
    "base_collision": "collision with the base",
    "escape": "getting away / singular",
    "failed": "run failed",
}
OUTCOMES = ["capture", "base_collision", "escape", "failed"]

MATPLOTLIB_MISSING = 3


def require_matplotlib():
    """Imports matplotlib with a file backend, or exits 3 with the Debian package to install."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt  # noqa: F401
    except ImportError as error:
        print(f"{sys.argv[0]}: matplotlib is missing ({error}); install the Debian package "
              "python3-matplotlib", file=sys.stderr)
        sys.exit(MATPLOTLIB_MISSING)
    return matplotlib


def say(text):
    """Prints one line to stdout. A reader that went away (`dualcap sweep | head -1`) is not an
    error of the figures, which are files: the line is dropped, and stdout goes to /dev/null so
    that Python's own flush at exit does not fail either."""
    try:
        print(text, flush=True)
    except BrokenPipeError:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)


def read_csv(path):
    """Rows of a CSV file as dicts (header names unquoted)."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_columns(path):
    """A numeric CSV (trajectory.csv) as {name: [float, ...]}."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        names = next(reader)
        columns = {name: [] for name in names}
        for row in reader:
            for name, value in zip(names, row):
                columns[name].append(float(value))
    return columns


def read_json(path):
    with open(path) as f:
        return json.load(f)


def outcome_of(row):
    """The colour key of a sweep.csv row: its outcome, or failed."""
    return row["outcome"] if row["status"] == "ok" else "failed"
