#!/usr/bin/python3
"""Outcome maps of a sweep (the analogues of the paper's Figs. 12-17): for each V_h, the outcome
of every run over theta_h x K_h in the paper's colours, one PNG per V_h and one figure of all of
them; outcome counts per V_h, theta_h and K_h in outcome_counts.md.

    outcome_maps.py SWEEP.csv [--out DIR]

Parameters varied besides theta_h, K_h and V_h give one set of maps per combination of their
values. Without theta_h and K_h columns only the counts are written."""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dualcap_plot as dp  # noqa: E402

THETA = "controller.control.tracking_angle"
GAIN = "controller.control.speed_ratio"
SPEED = "V_h"


def parameter_columns(header):
    """The design's parameters: the columns between run_id and outcome."""
    return header[1:header.index("outcome")]


def number_text(value):
    return f"{float(value):g}"


def counts_table(rows, key, title, label):
    values = sorted({float(r[key]) for r in rows})
    lines = [f"### {title}", "", f"| {label} | " + " | ".join(dp.OUTCOMES) + " | runs |",
             "|---|" + "---|" * (len(dp.OUTCOMES) + 1)]
    for v in values:
        subset = [r for r in rows if float(r[key]) == v]
        counts = [sum(1 for r in subset if dp.outcome_of(r) == o) for o in dp.OUTCOMES]
        lines.append(f"| {v:g} | " + " | ".join(str(c) for c in counts) + f" | {len(subset)} |")
    return lines + [""]


def totals_line(rows):
    counts = {o: sum(1 for r in rows if dp.outcome_of(r) == o) for o in dp.OUTCOMES}
    return ", ".join(f"{o} {counts[o]}" for o in dp.OUTCOMES if counts[o] or o != "failed")


def draw_map(ax, rows, thetas, gains, title):
    import numpy as np
    from matplotlib.colors import ListedColormap
    index = {o: i for i, o in enumerate(dp.OUTCOMES)}
    grid = [[math.nan] * len(thetas) for _ in gains]
    for r in rows:
        i = gains.index(float(r[GAIN]))
        j = thetas.index(float(r[THETA]))
        grid[i][j] = index[dp.outcome_of(r)]
    cmap = ListedColormap([dp.OUTCOME_COLOURS[o] for o in dp.OUTCOMES])
    cmap.set_bad("white")  # a cell without a run
    data = np.ma.masked_invalid(np.array(grid, dtype=float))
    ax.pcolormesh(np.arange(len(thetas) + 1), np.arange(len(gains) + 1), data, cmap=cmap, vmin=-0.5,
                  vmax=len(dp.OUTCOMES) - 0.5, edgecolors="white", linewidth=0.5)
    ax.set_xticks(np.arange(len(thetas)) + 0.5, [f"{t:g}" for t in thetas])
    ax.set_yticks(np.arange(len(gains)) + 0.5, [f"{k:g}" for k in gains])
    ax.set_xlabel(r"$\theta_h$ [deg]")
    ax.set_ylabel(r"$K_h$")
    ax.set_title(title, fontsize=10)
    ax.set_aspect("equal")


def legend_handles():
    from matplotlib.patches import Patch
    return [Patch(facecolor=dp.OUTCOME_COLOURS[o], label=dp.OUTCOME_LABELS[o]) for o in dp.OUTCOMES]


def main(argv=None):
    """Draws from the command line's arguments (argv, without the script's name; None: sys.argv);
    returns the exit status. figure_server.py calls it for each job."""
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep_csv")
    parser.add_argument("--out", default=None, help="directory for the PNGs (default: beside the CSV)")
    args = parser.parse_args(argv)
    out = args.out or os.path.dirname(os.path.abspath(args.sweep_csv))
    os.makedirs(out, exist_ok=True)

    rows = dp.read_csv(args.sweep_csv)
    with open(args.sweep_csv, newline="") as f:
        header = f.readline().strip().split(",")
    parameters = parameter_columns(header)

    report = ["# Outcome counts", "", f"From `{args.sweep_csv}`: {len(rows)} runs; {totals_line(rows)}.", ""]
    for key, title, label in ((SPEED, "Per V_h", "V_h [m/s]"), (THETA, "Per theta_h", "theta_h [deg]"),
                              (GAIN, "Per K_h", "K_h")):
        if key in parameters:
            report += counts_table(rows, key, title, label)

    if THETA not in parameters or GAIN not in parameters:
        dp.save_text(os.path.join(out, "outcome_counts.md"), "\n".join(report))
        dp.say(f"outcome maps: not drawn ({args.sweep_csv} does not vary {THETA} and {GAIN}); "
               f"counts in {os.path.join(out, 'outcome_counts.md')}")
        return 0

    dp.require_matplotlib()
    import matplotlib.pyplot as plt

    others = [p for p in parameters if p not in (THETA, GAIN, SPEED) and len({r[p] for r in rows}) > 1]
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[p] for p in others), []).append(r)
    written = []
    for key, group in sorted(groups.items(), key=lambda kv: [float(v) for v in kv[0]]):
        suffix = "".join(f"_{p}={number_text(v)}" for p, v in zip(others, key))
        note = ", ".join(f"{p} = {number_text(v)}" for p, v in zip(others, key))
        thetas = sorted({float(r[THETA]) for r in group})
        gains = sorted({float(r[GAIN]) for r in group})
        speeds = sorted({float(r[SPEED]) for r in group}) if SPEED in parameters else [None]
        per_speed = [(v, [r for r in group if v is None or float(r[SPEED]) == v]) for v in speeds]

        for v, subset in per_speed:
            fig, ax = plt.subplots(figsize=(5.2, 5.0), constrained_layout=True)
            title = (f"$V_h$ = {v:g} m/s" if v is not None else "") + (f" ({note})" if note else "")
            draw_map(ax, subset, thetas, gains, f"{title}\n{totals_line(subset)}")
            fig.legend(handles=legend_handles(), loc="lower center", ncol=2, fontsize=8, bbox_to_anchor=(0.5, -0.12))
            name = f"outcome_map_V{v:g}{suffix}.png" if v is not None else f"outcome_map{suffix}.png"
            dp.save_figure(fig, os.path.join(out, name), dpi=120, bbox_inches="tight")
            plt.close(fig)
            written.append(name)

        columns = min(3, len(per_speed))
        lines = math.ceil(len(per_speed) / columns)
        fig, axes = plt.subplots(lines, columns, figsize=(4.6 * columns, 4.4 * lines + 0.6), constrained_layout=True,
                                 squeeze=False)
        for ax, (v, subset) in zip(axes.flat, per_speed):
            draw_map(ax, subset, thetas, gains,
                     (f"$V_h$ = {v:g} m/s" if v is not None else "") + f"\n{totals_line(subset)}")
        for ax in list(axes.flat)[len(per_speed):]:
            ax.set_visible(False)
        fig.suptitle("Outcome over $\\theta_h \\times K_h$" + (f" ({note})" if note else ""))
        fig.legend(handles=legend_handles(), loc="lower center", ncol=4, fontsize=9, bbox_to_anchor=(0.5, -0.04))
        name = f"outcome_maps{suffix}.png"
        dp.save_figure(fig, os.path.join(out, name), dpi=120, bbox_inches="tight")
        plt.close(fig)
        written.append(name)

    dp.save_text(os.path.join(out, "outcome_counts.md"), "\n".join(report))
    dp.say(f"outcome maps: {len(written)} figures in {out} ({', '.join(written[-1:])} combines them); "
           f"counts in outcome_counts.md")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
