#!/usr/bin/python3
"""Outcome probability maps of a per-cell sweep (dualcap sweep --per-cell N --dist FILE): for each
(theta_h, K_h, V_h) cell, the fraction of its N draws that ended in capture, base collision and
escape, as maps with a colour scale (one row per outcome, one column per V_h), and the same
numbers in probabilities.csv.

    probability_maps.py SWEEP.csv [--out DIR]

The cell is given by theta_h, K_h and V_h; every other design column is a draw."""

import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dualcap_plot as dp  # noqa: E402

THETA = "controller.control.tracking_angle"
GAIN = "controller.control.speed_ratio"
SPEED = "V_h"
SHOWN = ["capture", "base_collision", "escape"]


def cells_of(rows):
    cells = {}
    for r in rows:
        cells.setdefault((float(r[THETA]), float(r[GAIN]), float(r[SPEED])), []).append(dp.outcome_of(r))
    return cells


def write_table(cells, path):
    dp.save_atomically(path, lambda temporary: write_table_to(cells, temporary))


def write_table_to(cells, path):
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow([THETA, GAIN, SPEED, "draws"] + [f"p_{o}" for o in SHOWN] + ["failed"])
        for (theta, gain, speed), outcomes in sorted(cells.items()):
            n = len(outcomes)
            w.writerow([f"{theta:g}", f"{gain:g}", f"{speed:g}", n] +
                       [f"{outcomes.count(o) / n:.4f}" for o in SHOWN] + [outcomes.count("failed")])


def main(argv=None):
    """Draws from the command line's arguments (argv, without the script's name; None: sys.argv);
    returns the exit status. figure_server.py calls it for each job."""
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep_csv")
    parser.add_argument("--out", default=None, help="directory for the PNG and CSV (default: beside the sweep)")
    args = parser.parse_args(argv)
    out = args.out or os.path.dirname(os.path.abspath(args.sweep_csv))
    os.makedirs(out, exist_ok=True)
    rows = dp.read_csv(args.sweep_csv)
    if not rows or any(k not in rows[0] for k in (THETA, GAIN, SPEED)):
        dp.say(f"probability maps: not drawn ({args.sweep_csv} does not vary {THETA}, {GAIN} and {SPEED})")
        return 0
    cells = cells_of(rows)
    write_table(cells, os.path.join(out, "probabilities.csv"))

    dp.require_matplotlib()
    import matplotlib.pyplot as plt
    import numpy as np

    thetas = sorted({c[0] for c in cells})
    gains = sorted({c[1] for c in cells})
    speeds = sorted({c[2] for c in cells})
    fig, axes = plt.subplots(len(SHOWN), len(speeds), figsize=(2.9 * len(speeds) + 1.2, 2.9 * len(SHOWN) + 0.8),
                             constrained_layout=True, squeeze=False)
    colour_maps = {"capture": "Greens", "base_collision": "Reds", "escape": "Oranges"}
    draws = {len(v) for v in cells.values()}
    for row, outcome in enumerate(SHOWN):
        image = None
        for col, speed in enumerate(speeds):
            grid = np.full((len(gains), len(thetas)), np.nan)
            for (theta, gain, v), outcomes in cells.items():
                if v == speed:
                    grid[gains.index(gain), thetas.index(theta)] = outcomes.count(outcome) / len(outcomes)
            ax = axes[row][col]
            image = ax.pcolormesh(np.arange(len(thetas) + 1), np.arange(len(gains) + 1), np.ma.masked_invalid(grid),
                                  cmap=colour_maps[outcome], vmin=0.0, vmax=1.0, edgecolors="white", linewidth=0.3)
            ax.set_xticks(np.arange(len(thetas)) + 0.5, [f"{t:g}" for t in thetas], fontsize=6)
            ax.set_yticks(np.arange(len(gains)) + 0.5, [f"{k:g}" for k in gains], fontsize=6)
            ax.set_aspect("equal")
            if row == 0:
                ax.set_title(f"$V_h$ = {speed:g} m/s", fontsize=9)
            if row == len(SHOWN) - 1:
                ax.set_xlabel(r"$\theta_h$ [deg]", fontsize=8)
            if col == 0:
                ax.set_ylabel(f"{dp.OUTCOME_LABELS[outcome]}\n$K_h$", fontsize=8)
        fig.colorbar(image, ax=list(axes[row]), shrink=0.85, label=f"P({outcome})")
    fig.suptitle("Outcome probability per cell over " + "/".join(str(d) for d in sorted(draws)) +
                 " draws of the start's uncertainty")
    name = os.path.join(out, "probability_maps.png")
    dp.save_figure(fig, name, dpi=110, bbox_inches="tight")
    plt.close(fig)
    dp.say(f"probability maps: {name}; per-cell probabilities in {os.path.join(out, 'probabilities.csv')}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
