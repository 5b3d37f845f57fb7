#!/usr/bin/python3
"""Render grains of a run seen along the container axis (cf. the paper's Fig. 2).

Grains are projected onto the x-y plane (looking down -z), drawn as filled
circles of radius mean(half_axes) in data units, nearer grains (larger z) on
top, coloured with "jet" from 0 (blue) to --vmax (red).  If the run has a
container, its inner circle (summary.json container.inner_radius, else
0.0375 m) is drawn at the axis position interpolated from /series at the
snapshot time, with a spoke across the wall (to container.outer_radius, else
0.04 m) showing the rotation angle, together with the ramp
(y = -x tan(theta), x < 0) and the floor (y = 0, x >= 0).

One snapshot (default: /final), in a window of +-0.06 m around the container:
  /usr/bin/python3 validation/render_snapshot.py RUN_DIR [--snapshot INDEX|final]
      [--color speed|dissipation_normal|dissipation_tangential] [--vmax V] [--out PNG]

A strip of snapshots every EVERY seconds along the whole trajectory, one axes:
  /usr/bin/python3 validation/render_snapshot.py RUN_DIR --all [--every 0.16] [...]

--vmax defaults to 1.5 m/s for speed and to the 99th percentile of the shown
per-grain rates for dissipation_*.  Default output: RUN_DIR/snapshot_<which>_<color>.png
(or RUN_DIR/strip_<color>.png with --all).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402
from mpl_toolkits.axes_grid1 import make_axes_locatable  # noqa: E402

sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))  # unless PYTHONPATH has it
import drumroll  # noqa: E402

COLOR_FIELDS = {
    "speed": ("speed", "speed [m/s]"),
    "dissipation_normal": ("dissipation_rate_normal", "normal dissipation rate [W]"),
    "dissipation_tangential": ("dissipation_rate_tangential",
                               "tangential dissipation rate [W]"),
}
HALF_WINDOW = 0.06  # m, half-width of the single-snapshot view


def load_frames(run):
    """All snapshots (in order) followed by /final, as (label, time, read) with read() giving
    the drumroll.Snapshot; only the frames drawn are read."""
    snaps = run.snapshots
    frames = [(name.rsplit("/", 1)[1], float(t), lambda i=i: snaps[i])
              for i, (name, t) in enumerate(zip(snaps.names, snaps.times))]
    if run.final is not None:
        frames.append(("final", run.final.time, lambda: run.final))
    return frames


def pick_frames(frames, args):
    if args.all:
        snaps = [f for f in frames if f[0] != "final"] or frames
        times = np.array([f[1] for f in snaps])
        targets = np.arange(times[0], times[-1] + 1e-9, args.every)
        chosen = sorted({int(np.argmin(np.abs(times - tt))) for tt in targets})
        return [snaps[i] for i in chosen]
    if args.snapshot == "final":
        return [frames[-1]]
    snaps = [f for f in frames if f[0] != "final"]
    try:
        return [snaps[int(args.snapshot)]]
    except (ValueError, IndexError):
        raise SystemExit(f"--snapshot {args.snapshot}: expected 'final' or an index "
                         f"in [-{len(snaps)}, {len(snaps) - 1}]")


def container_state(series, time):
    """Interpolated (x, y, angle) of the container axis, or None without a container."""
    if "container_x" not in series:
        return None
    return tuple(np.interp(time, series["t"], series[k])
                 for k in ("container_x", "container_y", "container_angle"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run_dir", help="results folder containing run.h5")
    parser.add_argument("--snapshot", default="final",
                        help="snapshot index (0, 1, ..., -1 for the last) or 'final'")
    parser.add_argument("--color", choices=sorted(COLOR_FIELDS), default="speed")
    parser.add_argument("--vmax", type=float,
                        help="top of the colour scale (default 1.5 m/s for speed, "
                             "99th percentile for dissipation)")
    parser.add_argument("--all", action="store_true",
                        help="draw snapshots every --every seconds in one strip")
    parser.add_argument("--every", type=float, default=0.16,
                        help="interval [s] between snapshots with --all")
    parser.add_argument("--out", help="output PNG")
    args = parser.parse_args()

    run = drumroll.open(args.run_dir)
    summary = run.summary or {}
    cont = summary.get("container") or {}
    r_inner = cont.get("inner_radius", 0.0375)
    r_outer = cont.get("outer_radius", 0.04)
    ramp_angle = np.radians(cont.get("ramp_angle_deg", 0.0))
    field, label = COLOR_FIELDS[args.color]

    chosen = pick_frames(load_frames(run), args)
    # Per frame: time, container state, positions, radii, colour values.
    frames = []
    for name, time, read in chosen:
        g = read()
        frames.append((name, time, container_state(run.series, time), g["position"],
                       g["half_axes"].mean(axis=1), g[field]))

    vmax = args.vmax
    if vmax is None:
        if args.color == "speed":
            vmax = 1.5
        else:
            values = np.concatenate([f[5] for f in frames])
            vmax = np.percentile(values, 99) if values.size else 0.0
            if vmax <= 0.0:
                vmax = values.max() if values.size and values.max() > 0 else 1.0
    norm = plt.Normalize(0.0, vmax)
    cmap = plt.get_cmap("jet")

    # View limits: around the container(s), or around the grains without one.
    boxes = []
    for _, _, c, pos, rad, _ in frames:
        if c is not None:
            boxes.append((c[0] - HALF_WINDOW, c[0] + HALF_WINDOW,
                          c[1] - HALF_WINDOW, c[1] + HALF_WINDOW))
        else:
            m = 0.1 * max(np.ptp(pos[:, 0]), np.ptp(pos[:, 1]), 1e-3)
            boxes.append((pos[:, 0].min() - m, pos[:, 0].max() + m,
                          pos[:, 1].min() - m, pos[:, 1].max() + m))
    boxes = np.array(boxes)
    x0, x1 = boxes[:, 0].min(), boxes[:, 1].max()
    y0, y1 = boxes[:, 2].min(), boxes[:, 3].max()

    if args.all:
        width = 16.0
        fig, ax = plt.subplots(figsize=(width, min(max(width * (y1 - y0) / (x1 - x0) + 1.5,
                                                       3.0), 10.0)))
    else:
        fig, ax = plt.subplots(figsize=(6.5, 5.5))

    has_container = any(f[2] is not None for f in frames)
    if has_container:
        # Ground: ramp for x < 0, floor for x >= 0, shaded below.
        gx = np.array([x0, min(0.0, x1), max(0.0, x1)]) if x0 < 0 else np.array([x0, x1])
        gy = np.where(gx < 0, -gx * np.tan(ramp_angle), 0.0)
        ax.fill_between(gx, gy, y0, color="0.85", zorder=0)
        ax.plot(gx, gy, color="0.3", lw=1.2, zorder=1)

    for i, (name, time, c, pos, rad, values) in enumerate(frames):
        z = 10 * (i + 1)  # later snapshots drawn over earlier ones
        if c is not None:
            ax.add_patch(Circle(c[:2], r_inner, facecolor="white", edgecolor="none",
                                zorder=z))
        order = np.argsort(pos[:, 2])  # ascending z: nearer grains drawn last
        d = 2.0 * rad[order]
        ax.add_collection(EllipseCollection(
            d, d, np.zeros_like(d), units="xy", offsets=pos[order, :2],
            offset_transform=ax.transData, cmap=cmap, norm=norm,
            array=values[order], linewidths=0, zorder=z + 1))
        if c is not None:
            ax.add_patch(Circle(c[:2], r_inner, fill=False, edgecolor="k", lw=1.0,
                                zorder=z + 2))
            # Spoke across the wall (inner to outer radius) showing the rotation angle.
            spoke = np.array([r_inner, r_outer])
            ax.plot(c[0] + spoke * np.cos(c[2]), c[1] + spoke * np.sin(c[2]),
                    color="k", lw=2, zorder=z + 2)
            if args.all:
                dy = r_inner + (0.008 if i % 2 == 0 else 0.028)
                ax.text(c[0], c[1] + dy, f"{time:.2f} s", ha="center", va="bottom",
                        fontsize=8, zorder=1000)

    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1 + (0.03 if args.all and has_container else 0.0))
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")

    scenario = summary.get("scenario") or os.path.basename(os.path.normpath(args.run_dir))
    if args.all:
        ax.set_title(f"{scenario}: snapshots every {args.every:g} s (view along -z)")
    else:
        name, time = frames[0][0], frames[0][1]
        ax.set_title(f"{scenario}: snapshot {name}, t = {time:.3f} s (view along -z)")
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    if args.all:
        fig.colorbar(sm, ax=ax, label=label, extend="max", orientation="horizontal",
                     fraction=0.05, pad=0.12)
    else:  # colour bar exactly as tall as the (equal-aspect) axes
        cax = make_axes_locatable(ax).append_axes("right", size="5%", pad=0.1)
        fig.colorbar(sm, cax=cax, label=label, extend="max")

    which = "all" if args.all else frames[0][0]
    out = args.out or os.path.join(
        args.run_dir, f"strip_{args.color}.png" if args.all
        else f"snapshot_{which}_{args.color}.png")
    fig.savefig(out, dpi=150, bbox_inches="tight")
    print(out)


if __name__ == "__main__":
    main()
