"""Shared pieces of the dualcap figure scripts: the paper's outcome colours, CSV/JSON reading,
the matplotlib check (exit status 3 tells `dualcap` that matplotlib is missing), the writing of
every output file whole or not at all, and the line that says what was drawn."""

import csv
import json
import os
import signal
import sys
import tempfile

# SIGTERM as SystemExit, so that an ended script still removes its temporary file (save_atomically).
# Not over a handler already installed: figure_server.py's, which tells an ending server from a
# job's own sys.exit().
if not callable(signal.getsignal(signal.SIGTERM)):
    signal.signal(signal.SIGTERM, lambda number, frame: sys.exit(128 + number))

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


def save_atomically(path, write):
    """Calls write(temporary) on a temporary file beside `path` (same extension, so that savefig
    and PIL choose the format by it) and renames it over `path`: a figure or table appears whole,
    or an earlier one is left as it was."""
    directory, name = os.path.split(path)
    handle, temporary = tempfile.mkstemp(prefix=f".{name}.part", suffix=os.path.splitext(name)[1], dir=directory or ".")
    os.close(handle)
    try:
        write(temporary)
        os.chmod(temporary, 0o666 & ~current_umask())
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def save_figure(fig, path, **options):
    save_atomically(path, lambda temporary: fig.savefig(temporary, **options))


def save_text(path, text):
    def write(temporary):
        with open(temporary, "w", newline="") as f:
            f.write(text)
    save_atomically(path, write)


def current_umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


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
