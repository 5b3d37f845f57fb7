#!/usr/bin/python3
"""Plot the time histories of one solver run (one PNG, panels sharing the time axis).

Panels, top to bottom:
  (a) container axis position x, y vs t            (only if the run has a container)
  (b) container speed hypot(vx, vy) and rim speed |omega| * R_outer, so slip shows
      (only if the run has a container; R_outer from summary.json
      container.outer_radius, else 0.04 m)
  (c) dissipation power: normal, tangential and total (cf. the paper's Fig. 4),
      with optional vertical event markers (--events)
  (d) cumulative dissipated energy: normal, tangential and, if present, rigid

Reads RUN_DIR/run.h5 (group /series) and, if present, RUN_DIR/summary.json, with
drumroll.open (a run still going is plotted as far as it has got).

Usage:
  /usr/bin/python3 validation/plot_run.py RUN_DIR [--out PNG] [--events 0.34 0.54 0.79]

The default output is RUN_DIR/run.png.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))  # unless PYTHONPATH has it
import drumroll  # noqa: E402


def title_for(summary, run_dir):
    title = summary.get("scenario") or os.path.basename(os.path.normpath(run_dir))
    extras = []
    if summary.get("stop_time_s") is not None:
        extras.append(f"stop time {summary['stop_time_s']:.3f} s")
    if summary.get("stopping_distance_m") is not None:
        extras.append(f"stopping distance {summary['stopping_distance_m']:.3f} m")
    return title + (" — " + ", ".join(extras) if extras else "")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run_dir", help="results folder containing run.h5")
    parser.add_argument("--out", help="output PNG (default RUN_DIR/run.png)")
    parser.add_argument("--events", type=float, nargs="*", default=[],
                        help="times [s] to mark with vertical lines")
    args = parser.parse_args()

    run = drumroll.open(args.run_dir)
    s = run.series
    summary = run.summary or {}
    t = s["t"]
    has_container = "container_x" in s
    r_outer = (summary.get("container") or {}).get("outer_radius", 0.04)

    n_panels = 4 if has_container else 2
    fig, axes = plt.subplots(n_panels, 1, sharex=True,
                             figsize=(9, 2.4 * n_panels + 0.6))
    axes = list(axes)

    if has_container:
        ax = axes.pop(0)
        ax.plot(t, s["container_x"], label="x")
        ax.plot(t, s["container_y"], label="y")
        ax.set_ylabel("container axis [m]")
        ax.legend(loc="best")

        ax = axes.pop(0)
        ax.plot(t, np.hypot(s["container_vx"], s["container_vy"]),
                label="axis speed |v|")
        ax.plot(t, np.abs(s["container_omega"]) * r_outer, "--",
                label=f"rim speed |ω|·R ({r_outer:g} m)")
        ax.set_ylabel("container speed [m/s]")
        ax.legend(loc="best")

    # Power values are averages over the preceding sample interval: draw as steps.
    ax_power = axes.pop(0)
    p_n = s["dissipation_power_normal"]
    p_t = s["dissipation_power_tangential"]
    ax_power.plot(t, p_n + p_t, "k", lw=1.0, drawstyle="steps-pre", label="total")
    ax_power.plot(t, p_n, lw=1.0, drawstyle="steps-pre", label="normal")
    ax_power.plot(t, p_t, lw=1.0, drawstyle="steps-pre", label="tangential")
    ax_power.set_ylabel("dissipation power [W]")
    ax_power.legend(loc="best")

    ax = axes.pop(0)
    ax.plot(t, s["dissipated_normal"], label="normal")
    ax.plot(t, s["dissipated_tangential"], label="tangential")
    if "dissipated_rigid" in s:
        ax.plot(t, s["dissipated_rigid"], label="rigid (container)")
    ax.set_ylabel("dissipated [J]")
    ax.set_xlabel("t [s]")
    ax.legend(loc="best")

    for ax in fig.axes:
        ax.grid(True, alpha=0.3)
        for te in args.events:
            ax.axvline(te, color="grey", ls=":", lw=1)
    for te in args.events:
        ax_power.annotate(f"{te:g} s", xy=(te, 1.0), xycoords=("data", "axes fraction"),
                          xytext=(2, -2), textcoords="offset points",
                          ha="left", va="top", fontsize=8, color="dimgrey")

    fig.axes[0].set_xlim(t[0], t[-1])
    fig.suptitle(title_for(summary, args.run_dir))
    fig.tight_layout()
    out = args.out or os.path.join(args.run_dir, "run.png")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
