#!/usr/bin/python3
"""Plot a sweep's stopping distance against each varied parameter.

One panel per varied parameter other than the seed. Every case is a dot (so the scatter over
seeds and over the other parameters shows); for each value of the parameter the mean and the
standard deviation of the cases that stopped are drawn as an error bar. A case whose container
never met the stop criterion (it ends rocking about its rest point, or still rolling) is drawn as
an open circle at its position at the end of the run, with the mean of those as a dashed line.

Reads SWEEP_DIR/sweep.json (written by `drumroll sweep`).

Usage:
  /usr/bin/python3 validation/plot_sweep.py SWEEP_DIR [--out PNG]

The default output is SWEEP_DIR/sweep_stopping_distance.png.
"""
import argparse
import json
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def numeric(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_dir")
    ap.add_argument("--out")
    args = ap.parse_args()
    with open(os.path.join(args.sweep_dir, "sweep.json")) as f:
        sweep = json.load(f)
    cases = sweep["cases"]
    for c in cases:  # older tables lack the final position: read it from the case's summary
        if c.get("final_x_m") is None:
            try:
                with open(os.path.join(args.sweep_dir, c["name"], "summary.json")) as f:
                    c["final_x_m"] = json.load(f).get("container", {}).get("final_x")
            except OSError:
                pass
    keys = [k for k in sweep["parameters"] if not k.endswith(".seed")] or sweep["parameters"] or ["case"]
    fig, axes = plt.subplots(1, len(keys), figsize=(4.2 * len(keys), 3.6), squeeze=False)
    for ax, key in zip(axes[0], keys):
        by_value = defaultdict(list)
        unstopped = defaultdict(list)
        labels = {}
        for c in cases:
            v = c.get(key, c["case"])
            x = v if numeric(v) else labels.setdefault(json.dumps(v), len(labels))
            d = c.get("stopping_distance_m")
            if numeric(d):
                by_value[x].append(d)
                ax.plot(x, d, "o", color="0.6", ms=4, zorder=1)
            elif c.get("status") in ("completed", "stopped") and numeric(c.get("final_x_m")):
                unstopped[x].append(c["final_x_m"])
                ax.plot(x, c["final_x_m"], "o", mfc="none", color="C1", ms=6, zorder=2)
        xs = sorted(by_value)
        means = [np.mean(by_value[x]) for x in xs]
        stds = [np.std(by_value[x], ddof=1) if len(by_value[x]) > 1 else 0.0 for x in xs]
        if xs:
            ax.errorbar(xs, means, yerr=stds, fmt="s-", color="C0", capsize=4, zorder=3, label="mean ± sd")
        if unstopped:
            us = sorted(unstopped)
            ax.plot(us, [np.mean(unstopped[x]) for x in us], "--", color="C1", zorder=2,
                    label="position at the end (no stop)")
        if labels:
            ax.set_xticks(list(labels.values()))
            ax.set_xticklabels([json.loads(k) if isinstance(json.loads(k), str) else k for k in labels], rotation=20)
        ax.set_xlabel(key)
        ax.set_ylabel("distance along the floor [m]")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
    axes[0][0].legend(loc="best", fontsize=8)
    fig.suptitle(f"sweep {os.path.basename(os.path.normpath(args.sweep_dir))}: {len(cases)} cases "
                 "(filled: stopped; open: position at the end of the run)", fontsize=9)
    fig.tight_layout()
    out = args.out or os.path.join(args.sweep_dir, "sweep_stopping_distance.png")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
