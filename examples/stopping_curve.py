#!/usr/bin/python3
"""The damper designer's curve from a fill x friction sweep: stopping distance against the fill's
mass, one line per grain friction, mean and standard deviation over the seeds; containers that did
not stop are drawn where they ended, open and marked (validation/studies/stopping_distance.md).

The sweep's folder is read with drumroll.open_sweep: its table, and each case's run folder (here
its summary: the fill's mass, where it stopped or ended). A case without a run folder is left out.

    ./build/drumroll sweep validation/sweeps/stopping_calibrated.toml   # the study's sweep, ~15 min
    /usr/bin/python3 examples/stopping_curve.py validation/report/stopping_calibrated

Usage: /usr/bin/python3 examples/stopping_curve.py SWEEP_DIR   (writes SWEEP_DIR/stopping_curve.png)
"""
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))  # unless PYTHONPATH has it
import drumroll  # noqa: E402


def main():
    root = sys.argv[1]
    lines = defaultdict(lambda: defaultdict(list))  # friction -> fill mass [g] -> (distance, stopped)
    for c, run in drumroll.open_sweep(root):
        if run is None or run.summary is None:
            print(f"{root}: {c['name']} has no results; left out", file=sys.stderr)
            continue
        s = run.summary
        mass = 1e3 * s.get("population", {}).get("mass", 0.0)
        stopped = s.get("stopping_distance_m") is not None
        where = s["stopping_distance_m"] if stopped else s["container"]["final_x"]
        lines[c["contact.friction"]][round(mass, 1)].append((where, stopped))
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for mu, by_mass in sorted(lines.items()):
        m = sorted(by_mass)
        d = [np.mean([w for w, _ in by_mass[k]]) for k in m]
        sd = [np.std([w for w, _ in by_mass[k]], ddof=1) if len(by_mass[k]) > 1 else 0 for k in m]
        ok = [all(st for _, st in by_mass[k]) for k in m]
        line = ax.errorbar([k for k, o in zip(m, ok) if o], [v for v, o in zip(d, ok) if o],
                           yerr=[e for e, o in zip(sd, ok) if o], marker="o", capsize=3, label=f"friction {mu}")
        off = [(k, v) for k, v, o in zip(m, d, ok) if not o]
        if off:
            ax.plot(*zip(*off), "o", mfc="none", color=line[0].get_color())
            for k, v in off:
                ax.annotate("did not stop\n(end of floor)", (k, v), textcoords="offset points", xytext=(8, -18), fontsize=8)
    ax.set_xlabel("fill mass [g]")
    ax.set_ylabel("stopping distance along the floor [m]")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("mean ± sd over seeds", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(root, "stopping_curve.png"), dpi=110)


if __name__ == "__main__":
    main()
