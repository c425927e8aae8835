#!/usr/bin/python3
"""Figures of one case (the analogues of the paper's Figs. 6-11) from the outputs of
`dualcap case` in DIR (trajectory.csv, summary.json, case.json):

    snapshots.png         robot and target at several instants (Figs. 6, 8, 10)
    angular_velocity.png  target and base angular velocity over time (Figs. 7, 9, 11)
    animation.gif         the whole run

    case_figures.py DIR [--snapshots N] [--frames N] [--fps F] [--no-gif]"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dualcap_plot as dp  # noqa: E402

POINTS = ("shoulder", "elbow", "wrist", "tip")
ARM_COLOURS = ("#1f77b4", "#9467bd")
TARGET_COLOUR = "#7f7f7f"


class Trajectory:
    def __init__(self, directory):
        self.c = dp.read_columns(os.path.join(directory, "trajectory.csv"))
        self.summary = dp.read_json(os.path.join(directory, "summary.json"))
        self.case = dp.read_json(os.path.join(directory, "case.json"))
        parameters = self.case["parameters"]
        self.tip_radius = parameters["plant.tip.radius"]
        self.target_radius = parameters["plant.target.radius"]
        self.time = self.c["time"]

    def __len__(self):
        return len(self.time)

    def arm(self, k, i):
        return ([self.c[f"arm{k}.{p}.x"][i] for p in POINTS], [self.c[f"arm{k}.{p}.y"][i] for p in POINTS])

    def base(self, i):
        xs = [self.c[f"base.corner{n}.x"][i] for n in range(1, 5)]
        ys = [self.c[f"base.corner{n}.y"][i] for n in range(1, 5)]
        return list(zip(xs, ys))

    def limits(self):
        """One frame for every instant: all drawn points with the discs' radii around them."""
        xs, ys = [], []
        for name, values in self.c.items():
            if name.endswith(".x") and (name.startswith("arm") or name.startswith("base.corner")):
                xs += values
            if name.endswith(".y") and (name.startswith("arm") or name.startswith("base.corner")):
                ys += values
        r = max(self.tip_radius, self.target_radius)
        xs += [x + s * r for x in self.c["target.x"] for s in (-1, 1)]
        ys += [y + s * r for y in self.c["target.y"] for s in (-1, 1)]
        xs += [x + s * self.tip_radius for k in (1, 2) for x in self.c[f"arm{k}.tip.x"] for s in (-1, 1)]
        ys += [y + s * self.tip_radius for k in (1, 2) for y in self.c[f"arm{k}.tip.y"] for s in (-1, 1)]
        margin = 0.03
        return (min(xs) - margin, max(xs) + margin), (min(ys) - margin, max(ys) + margin)

    def index_at(self, t):
        return min(range(len(self.time)), key=lambda i: abs(self.time[i] - t))


def title_of(tr):
    s, case = tr.summary, tr.case
    p = case["parameters"]
    return (f"Case {case['case']}: $\\theta_h$ = {p['controller.control.tracking_angle']:g} deg, $K_h$ = {p['controller.control.speed_ratio']:g}, "
            f"$V_h$ = {p['V_h']:g} m/s -- {s['outcome']} at t = {s['decided_time']:.3f} s "
            f"(engine {case['engine']})")


class Scene:
    """The drawn robot and target at one instant; update() moves it to another."""

    def __init__(self, ax, tr):
        from matplotlib.patches import Circle, Polygon
        self.tr = tr
        self.base = Polygon(tr.base(0), closed=True, facecolor="#d9d9d9", edgecolor="k", linewidth=1.0)
        ax.add_patch(self.base)
        self.links, self.tips = [], []
        for k in (1, 2):
            (line,) = ax.plot(*tr.arm(k, 0), "-o", color=ARM_COLOURS[k - 1], linewidth=2.5, markersize=3)
            self.links.append(line)
            tip = Circle((0, 0), tr.tip_radius, facecolor="none", edgecolor=ARM_COLOURS[k - 1], linewidth=1.5)
            ax.add_patch(tip)
            self.tips.append(tip)
        self.target = Circle((0, 0), tr.target_radius, facecolor="#f0f0f0", edgecolor=TARGET_COLOUR, linewidth=1.5)
        ax.add_patch(self.target)
        (self.spoke,) = ax.plot([], [], color=TARGET_COLOUR, linewidth=1.5)  # shows the target's spin
        self.label = ax.text(0.02, 0.96, "", transform=ax.transAxes, va="top", fontsize=9)
        xlim, ylim = tr.limits()
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")

    def update(self, i):
        tr, c = self.tr, self.tr.c
        self.base.set_xy(tr.base(i))
        for k in (1, 2):
            self.links[k - 1].set_data(*tr.arm(k, i))
            self.tips[k - 1].center = (c[f"arm{k}.tip.x"][i], c[f"arm{k}.tip.y"][i])
            touching = c[f"contact{k}"][i] > 0.5
            self.tips[k - 1].set_edgecolor("#d62728" if touching else ARM_COLOURS[k - 1])
            self.tips[k - 1].set_linewidth(2.5 if touching else 1.5)
        x, y, a = c["target.x"][i], c["target.y"][i], c["target.theta"][i]
        self.target.center = (x, y)
        self.spoke.set_data([x, x + tr.target_radius * math.cos(a)], [y, y + tr.target_radius * math.sin(a)])
        self.label.set_text(f"t = {tr.time[i]:.3f} s")
        return [self.base, *self.links, *self.tips, self.target, self.spoke, self.label]


def snapshots(tr, out, count):
    import matplotlib.pyplot as plt
    # Evenly spaced instants from the start to the end, one of them moved onto the decision.
    t_end = tr.time[-1]
    times = [t_end * n / (count - 1) for n in range(count)] if count > 1 else [0.0]
    decided = tr.summary["decided_time"]
    if count > 2:
        nearest = min(range(1, count), key=lambda n: abs(times[n] - decided))
        times[nearest] = decided
    instants = sorted({tr.index_at(t) for t in times})
    columns = min(3, len(instants))
    lines = math.ceil(len(instants) / columns)
    fig, axes = plt.subplots(lines, columns, figsize=(4.2 * columns, 3.6 * lines + 0.5), constrained_layout=True,
                             squeeze=False)
    for ax, i in zip(axes.flat, instants):
        Scene(ax, tr).update(i)
    for ax in list(axes.flat)[len(instants):]:
        ax.set_visible(False)
    fig.suptitle(title_of(tr), fontsize=10)
    dp.save_figure(fig, os.path.join(out, "snapshots.png"), dpi=110)
    plt.close(fig)


def contact_spans(time, flags):
    spans, start = [], None
    for t, f in zip(time, flags):
        if f > 0.5 and start is None:
            start = t
        elif f <= 0.5 and start is not None:
            spans.append((start, t))
            start = None
    if start is not None:
        spans.append((start, time[-1]))
    return spans


def angular_velocity(tr, out):
    import matplotlib.pyplot as plt
    c = tr.c
    fig, ax = plt.subplots(figsize=(7.5, 4.0), constrained_layout=True)
    for k, colour in ((1, ARM_COLOURS[0]), (2, ARM_COLOURS[1])):
        for n, (a, b) in enumerate(contact_spans(tr.time, c[f"contact{k}"])):
            ax.axvspan(a, b, color=colour, alpha=0.15, linewidth=0, label=f"hand {k} in contact" if n == 0 else None)
    ax.plot(tr.time, c["target.omega"], color="k", label=r"target $\omega_t$")
    ax.plot(tr.time, c["base.omega"], color="#d62728", label=r"base $\omega_b$")
    decided = tr.summary["decided_time"]
    ax.axvline(decided, color="#555555", linestyle="--", linewidth=1, label=f"{tr.summary['outcome']} decided")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("angular velocity [rad/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    ax.set_title(title_of(tr), fontsize=9)
    dp.save_figure(fig, os.path.join(out, "angular_velocity.png"), dpi=110)
    plt.close(fig)


def animation(tr, out, frames, fps):
    """The GIF by blitting: the layout, axes, ticks and title are the same in every frame, so they
    are drawn once; each frame restores them and draws only the moving artists. A full redraw per
    frame (matplotlib's FuncAnimation.save draws each frame about three times, with the layout
    engine each time) made `dualcap case 3`'s figures ten times slower (docs/PERFORMANCE.md)."""
    import matplotlib.pyplot as plt
    from PIL import Image
    n = len(tr)
    chosen = sorted({round(k * (n - 1) / max(1, frames - 1)) for k in range(min(frames, n))})
    fig, ax = plt.subplots(figsize=(5.0, 4.2), dpi=80, constrained_layout=True)
    scene = Scene(ax, tr)
    ax.set_title(title_of(tr).split(" -- ")[0], fontsize=8)
    # The order of a full draw: by z-order, then in the order the artists were added to the axes.
    rank = {a: k for k, a in enumerate(ax.get_children())}
    moving = sorted(scene.update(chosen[0]), key=lambda a: (a.get_zorder(), rank[a]))
    for a in moving:
        a.set_animated(True)  # left out of the background
    fig.canvas.draw()  # lays the figure out once and draws the background
    background = fig.canvas.copy_from_bbox(fig.bbox)
    size = fig.canvas.get_width_height()
    images = []
    for i in chosen:
        fig.canvas.restore_region(background)
        scene.update(i)
        for a in moving:
            ax.draw_artist(a)
        images.append(Image.frombuffer("RGBA", size, fig.canvas.buffer_rgba(), "raw", "RGBA", 0, 1).copy())
    plt.close(fig)
    dp.save_atomically(os.path.join(out, "animation.gif"),
                       lambda temporary: images[0].save(temporary, save_all=True, append_images=images[1:],
                                                        duration=int(1000 / fps), loop=0))


def main(argv=None):
    """Draws from the command line's arguments (argv, without the script's name; None: sys.argv);
    returns the exit status. figure_server.py calls it for each job."""
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory")
    parser.add_argument("--snapshots", type=int, default=6, help="instants in snapshots.png (default 6)")
    parser.add_argument("--frames", type=int, default=150, help="at most this many GIF frames (default 150)")
    parser.add_argument("--fps", type=float, default=15.0)
    parser.add_argument("--no-gif", action="store_true")
    args = parser.parse_args(argv)
    dp.require_matplotlib()
    tr = Trajectory(args.directory)
    if len(tr) == 0:
        print(f"{sys.argv[0]}: {args.directory}/trajectory.csv has no rows", file=sys.stderr)
        return 1
    snapshots(tr, args.directory, max(1, args.snapshots))
    angular_velocity(tr, args.directory)
    made = ["snapshots.png", "angular_velocity.png"]
    if not args.no_gif:
        animation(tr, args.directory, max(2, args.frames), args.fps)
        made.append("animation.gif")
    dp.say(f"case figures: {', '.join(os.path.join(args.directory, m) for m in made)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
