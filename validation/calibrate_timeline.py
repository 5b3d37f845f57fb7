#!/usr/bin/env python3
"""Scores the cases of a calibration sweep against the seed's timeline and picks the best.

Targets (../shared/reference/paper-timeline.md, each about +-30 %): container speed 0.65 m/s at
200 ms (the fill starts to centrifuge), 0.95 m/s at 300 ms, the ramp's foot reached at ~550 ms,
0.2 m/s at 700 ms, rest at ~900 ms. The cost is the sum of squared errors in units of 30 % of each
target. Writes table.md (cases by cost) and speed_vs_time.png (best cases against the targets)
into the sweep folder.

    /usr/bin/python3 validation/calibrate_timeline.py validation/report/calibrate_timeline
"""
import csv
import json
import math
import os
import sys

import h5py
import numpy as np

TARGETS = [  # name, target, description
    ("v200", 0.65, "speed at 200 ms [m/s]"),
    ("v300", 0.95, "speed at 300 ms [m/s]"),
    ("t_foot", 0.55, "foot of the ramp reached [s]"),
    ("v700", 0.20, "speed at 700 ms [m/s]"),
    ("t_rest", 0.90, "at rest [s]"),
]


def speed_at(t, v, when):
    return float(np.interp(when, t, v))


def rest_time(t, v, summary):
    """The stop detector's time, else the first time after the peak the speed stays below 2 cm/s."""
    if summary.get("stop_time_s") is not None:
        return summary["stop_time_s"]
    peak = int(np.argmax(v))
    slow = np.where(v[peak:] < 0.02)[0]
    return float(t[peak + slow[0]]) if len(slow) else float(t[-1])


def dissipation_peaks(run_h5):
    """Times of the largest grain dissipation power in 200-450 ms and in 650-950 ms (20 ms mean)."""
    with h5py.File(run_h5, "r") as f:
        t = f["series/t"][()]
        p = f["series/dissipation_power_normal"][()] + f["series/dissipation_power_tangential"][()]
    dt = np.median(np.diff(t))
    w = max(1, int(round(0.02 / dt)))
    ps = np.convolve(p, np.ones(w) / w, mode="same")
    out = []
    for lo, hi in ((0.2, 0.45), (0.65, 0.95)):
        m = (t >= lo) & (t <= hi)
        out.append(float(t[m][np.argmax(ps[m])]) if m.any() else float("nan"))
    return out


def case_metrics(d):
    summary = json.load(open(os.path.join(d, "summary.json")))
    rows = list(csv.DictReader(open(os.path.join(d, "kinematics.csv"))))
    t = np.array([float(r["t"]) for r in rows])
    v = np.array([math.hypot(float(r["vx"]), float(r["vy"])) for r in rows])
    m = {
        "v200": speed_at(t, v, 0.2),
        "v300": speed_at(t, v, 0.3),
        "t_foot": summary.get("foot_time_s") if summary.get("foot_time_s") is not None else float("nan"),
        "v700": speed_at(t, v, 0.7),
        "t_rest": rest_time(t, v, summary),
    }
    cost = 0.0
    for name, target, _ in TARGETS:
        x = m[name]
        cost += ((x - target) / (0.3 * target)) ** 2 if math.isfinite(x) else 100.0
    m["cost"] = cost
    m["peak1"], m["peak2"] = dissipation_peaks(os.path.join(d, "run.h5"))
    m["stopped"] = summary.get("stop_time_s") is not None
    m["x_end"] = summary["container"]["final_x"]
    m["tangential_share"] = summary["energy"]["tangential_share"]
    m["t"], m["v"] = t, v
    return m


def main(folder):
    cases = []
    for name in sorted(os.listdir(folder)):
        d = os.path.join(folder, name)
        if not name.startswith("case_") or not os.path.exists(os.path.join(d, "summary.json")):
            continue
        params = json.load(open(os.path.join(d, "case.json")))["overrides"]
        m = case_metrics(d)
        m["name"], m["params"] = name, params
        cases.append(m)
    cases.sort(key=lambda c: c["cost"])
    varied = sorted({k for c in cases for k in c["params"] if len({str(x["params"].get(k)) for x in cases}) > 1})
    lines = ["# Calibration against the seed's timeline", "",
             "Targets: " + "; ".join("%s %g (%s)" % (n, t, d) for n, t, d in TARGETS) + ". Cost: sum of squared "
             "errors in units of 30 % of each target. Dissipation peaks: the largest 20 ms mean grain "
             "dissipation power in 200-450 ms and 650-950 ms (seed: 340 ms and 790 ms).", "",
             "| case | " + " | ".join(k.split(".")[-1] for k in varied) +
             " | v200 | v300 | t_foot | v700 | t_rest | stopped | x_end [m] | peak 1 | peak 2 | tangential share | cost |",
             "|" + "---|" * (len(varied) + 12)]
    for c in cases:
        lines.append("| %s | %s | %.2f | %.2f | %.3f | %.2f | %.3f | %s | %.3f | %.3f | %.3f | %.2f | %.1f |" % (
            c["name"], " | ".join(str(c["params"].get(k)) for k in varied), c["v200"], c["v300"], c["t_foot"],
            c["v700"], c["t_rest"], "yes" if c["stopped"] else "no", c["x_end"], c["peak1"], c["peak2"],
            c["tangential_share"], c["cost"]))
    open(os.path.join(folder, "table.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines[:8 + min(len(cases), 8)]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for c in cases[:4]:
        label = ", ".join("%s=%s" % (k.split(".")[-1], c["params"].get(k)) for k in varied)
        ax.plot(c["t"], c["v"], label="%s (cost %.1f)" % (label, c["cost"]))
    for when, v in ((0.2, 0.65), (0.3, 0.95), (0.7, 0.2)):
        ax.errorbar([when], [v], yerr=[0.3 * v], fmt="ks", capsize=3)
    for when, what in ((0.55, "foot"), (0.9, "rest")):
        ax.axvline(when, color="gray", ls=":")
        ax.text(when, ax.get_ylim()[1] * 0.95, what, ha="center", fontsize=8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("container speed [m/s]")
    ax.set_xlim(0, 1.5)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "speed_vs_time.png"), dpi=120)
    print("best:", cases[0]["name"], {k: cases[0]["params"].get(k) for k in varied})


if __name__ == "__main__":
    main(sys.argv[1])
