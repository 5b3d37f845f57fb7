#!/usr/bin/env python3
"""The seed's timeline against a free and a prescribed run (validation/timeline.sh).

Writes into OUT (which holds free/ and prescribed/): fig4_dissipation_power.png (normal and
tangential dissipation power, 20 ms means, the seed's events marked) and table.md: event times,
the grain speeds the seed quotes, rest time and tangential share, point by point, and how the
prescribed run differs from the free one.

Grain speeds from the snapshots (every 20 ms). "Wall grains": centres within one grain diameter
of the container's inner wall; "free grains": the others, of which the seed's "airborne" ones are
the fastest: their 90th percentile speed is reported.

    /usr/bin/python3 validation/timeline_report.py validation/report/timeline_proxy
"""
import json
import os
import sys

import h5py
import matplotlib
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import calibrate_timeline  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

EVENTS = [(0.34, "collapse of the first centrifuge"), (0.54, "second centrifuge"), (0.79, "cataracting")]


def load(run):
    with h5py.File(os.path.join(run, "run.h5"), "r") as f:
        s = {k: f["series"][k][()] for k in f["series"]}
        snaps = []
        for name in sorted(f["snapshots"]):
            g = f["snapshots"][name]
            snaps.append((float(g.attrs["time"]), g["position"][()], g["speed"][()], g["half_axes"][()].mean(axis=1)))
    summary = json.load(open(os.path.join(run, "summary.json")))
    return s, snaps, summary


def smooth(t, p, width=0.02):
    w = max(1, int(round(width / np.median(np.diff(t)))))
    return np.convolve(p, np.ones(w) / w, mode="same")


def peaks(s):
    """Times of the local maxima of the 20 ms mean dissipation power (each the largest within
    +-30 ms and above 5 % of the overall peak)."""
    t = s["t"]
    p = smooth(t, s["dissipation_power_normal"] + s["dissipation_power_tangential"])
    w = max(1, int(round(0.03 / np.median(np.diff(t)))))
    out = []
    for i in range(len(p)):
        lo, hi = max(0, i - w), min(len(p), i + w + 1)
        if p[i] == p[lo:hi].max() and p[i] > 0.05 * p.max() and 0 < i < len(p) - 1:
            if not out or t[i] - out[-1] > 0.03:
                out.append(float(t[i]))
    return out


def grain_speeds(s, snaps, when, r_inner):
    """(median of all, median of wall grains, 90th percentile of the free grains) at time `when`."""
    t, x, v, r = min(snaps, key=lambda q: abs(q[0] - when))
    cx = np.interp(t, s["t"], s["container_x"])
    cy = np.interp(t, s["t"], s["container_y"])
    rho = np.hypot(x[:, 0] - cx, x[:, 1] - cy)
    wall = rho > r_inner - 3.0 * r  # touching the wall (R - r), or at most one diameter further in
    return float(np.median(v)), float(np.median(v[wall])), float(np.percentile(v[~wall], 90))


REST = "container first at rest (speed < 2 cm/s) [ms]"


def rest_time(s, summary):
    """As in the calibration (calibrate_timeline.rest_time), from the 1 ms series."""
    return calibrate_timeline.rest_time(s["t"], np.hypot(s["container_vx"], s["container_vy"]), summary)


def main(out):
    runs = {m: load(os.path.join(out, m)) for m in ("free", "prescribed") if os.path.exists(os.path.join(out, m, "summary.json"))}
    r_inner = runs["free"][2]["container"]["inner_radius"]

    fig, ax = plt.subplots(figsize=(8, 4))
    for mode, style in (("free", "-"), ("prescribed", "--")):
        if mode not in runs:
            continue
        s = runs[mode][0]
        ax.plot(s["t"], smooth(s["t"], s["dissipation_power_normal"]), "C0" + style, label="normal, " + mode)
        ax.plot(s["t"], smooth(s["t"], s["dissipation_power_tangential"]), "C3" + style, label="tangential, " + mode)
    for t, what in EVENTS:
        ax.axvline(t, color="gray", ls=":")
        ax.text(t, ax.get_ylim()[1] * 0.97, "seed %d ms" % round(1000 * t), ha="center", va="top", fontsize=7)
    foot = runs["free"][2]["foot_time_s"]
    ax.axvline(foot, color="k", ls="-.", lw=0.8)
    ax.text(foot, ax.get_ylim()[1] * 0.88, "foot of the ramp", ha="center", va="top", fontsize=7)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("dissipation power [W] (20 ms mean)")
    ax.set_xlim(0, 1.2)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_dissipation_power.png"), dpi=120)

    rows = []  # what, seed, free, prescribed
    res = {}
    for mode, (s, snaps, summary) in runs.items():
        e = summary["energy"]
        pk = peaks(s)
        g300 = grain_speeds(s, snaps, 0.30, r_inner)
        g340 = grain_speeds(s, snaps, 0.34, r_inner)
        g560 = [grain_speeds(s, snaps, t, r_inner)[0] for t in (0.52, 0.54, 0.56, 0.58, 0.60)]
        g700 = grain_speeds(s, snaps, 0.70, r_inner)
        res[mode] = {
            "dissipation peaks [ms]": ", ".join("%.0f" % (1000 * t) for t in pk),
            "foot of the ramp reached [ms]": 1000 * summary["foot_time_s"],
            "300 ms: median grain speed [m/s]": g300[0],
            "340 ms: free (airborne) grains, 90th pct [m/s]": g340[2],
            "340 ms: wall grains, median [m/s]": g340[1],
            "520-600 ms: median grain speed [m/s]": float(np.mean(g560)),
            "700 ms: free (airborne) grains, 90th pct [m/s]": g700[2],
            "700 ms: wall grains, median [m/s]": g700[1],
            REST: 1000 * rest_time(s, summary),
            "tangential share of the dissipation": e["tangential_share"],
            "total dissipated by the grains [J]": e["dissipated_total"],
        }
    seed = {"dissipation peaks [ms]": "340, 540 (weak), 790",
            "foot of the ramp reached [ms]": "~550 (inferred: the second centrifuge starts 'as the container reaches the flat')",
            "300 ms: median grain speed [m/s]": "1.2 (most grains)",
            "340 ms: free (airborne) grains, 90th pct [m/s]": "1.4", "340 ms: wall grains, median [m/s]": "0.7",
            "520-600 ms: median grain speed [m/s]": "0.8", "700 ms: free (airborne) grains, 90th pct [m/s]": "0.7",
            "700 ms: wall grains, median [m/s]": "0.2", REST: "~900",
            "tangential share of the dissipation": "2/3", "total dissipated by the grains [J]": "-"}
    lines = ["| quantity | seed | free | prescribed |", "|---|---|---|---|"]
    for k in seed:
        cells = []
        for mode in ("free", "prescribed"):
            v = res.get(mode, {}).get(k)
            cells.append("-" if v is None else v if isinstance(v, str) else ("%.0f" % v if "[ms]" in k else "%.3g" % v))
        lines.append("| %s | %s | %s | %s |" % (k, seed[k], cells[0], cells[1]))

    if "prescribed" in runs:
        sf, sp = runs["free"][0], runs["prescribed"][0]
        n = min(len(sf["t"]), len(sp["t"]))
        dx = np.max(np.abs(sf["container_x"][:n] - sp["container_x"][:n]))
        pf = smooth(sf["t"][:n], sf["dissipation_power_normal"][:n] + sf["dissipation_power_tangential"][:n])
        pp = smooth(sp["t"][:n], sp["dissipation_power_normal"][:n] + sp["dissipation_power_tangential"][:n])
        rms = np.sqrt(np.mean((pf - pp) ** 2)) / np.max(pf)
        ef, ep = runs["free"][2]["energy"], runs["prescribed"][2]["energy"]
        lines += ["", "Prescribed against free: container position differs by at most %.2g mm (the trace is the "
                  "free run's, sampled every 20 ms); the 20 ms dissipation power differs by %.1f %% of its peak "
                  "(rms); total dissipated %+.1f %%; tangential share %+.3f." % (
                      1e3 * dx, 100 * rms, 100 * (ep["dissipated_total"] / ef["dissipated_total"] - 1),
                      ep["tangential_share"] - ef["tangential_share"])]
    open(os.path.join(out, "table.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1])
