#!/usr/bin/env python3
"""The paper scene's free run at two time steps: what the step changes in the real scene.

The super-quadric step study (sq_time_step.sh) measured the step on a coarse-grained copy of the
scene; this compares the paper scene itself (50 105 grains) at the design-study step 0.3 and the
publication step 0.15 of the critical, over the time both runs cover. Each run is a timeline
folder holding free/ or the kept free_series.h5 and free_summary.json (timeline_report.load).
Writes OUT/step_compare.md (dissipation per phase, tangential share, peaks, container position,
speed and first halt, ledger) and OUT/step_compare.png (dissipation power, container speed).

    /usr/bin/python3 validation/paper_step.py validation/report/timeline_paper validation/report/timeline_paper_dt0.15
(the first folder is the coarser step; OUT is the second).
"""
import os
import sys

import matplotlib
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from timeline_report import WINDOWS, load, peaks, rest_time, smooth  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def at(s, key, t):
    return float(np.interp(t, s["t"], s[key]))


def dissipated(s, t):
    return at(s, "dissipated_normal", t) + at(s, "dissipated_tangential", t)


def speed(s):
    return np.hypot(s["container_vx"], s["container_vy"])


def main(coarse_dir, fine_dir):
    runs = []
    for folder in (coarse_dir, fine_dir):
        r = load(folder, "free")
        if r is None:
            sys.exit("%s: no free run (free/ or free_series.h5 + free_summary.json)" % folder)
        runs.append((r[0], r[2]))
    (sc, mc), (sf, mf) = runs
    end = min(sc["t"][-1], sf["t"][-1])
    label = ["%.2g of critical (%.3g s)" % (m["dt_fraction_of_critical"], m["dt"]) for _, m in runs]

    rows = ["| quantity | %s | %s | difference |" % tuple(label), "|---|---|---|---|"]

    def row(name, a, b, fmt="%.4g", relative=True):
        if relative and a:
            diff = "%+.2f %%" % (100 * (b - a) / a)
        else:
            diff = (fmt % (b - a)) if a is not None and b is not None else "-"
        rows.append("| %s | %s | %s | %s |" % (name, fmt % a if a is not None else "-", fmt % b if b is not None else "-", diff))

    for lo, hi, what in WINDOWS:
        hi_t = end if hi is None else min(hi, end)
        if lo >= end:
            break
        row("dissipated %d-%d ms, %s [mJ]" % (1000 * lo, round(1000 * hi_t), what),
            1000 * (dissipated(sc, hi_t) - dissipated(sc, lo)), 1000 * (dissipated(sf, hi_t) - dissipated(sf, lo)), "%.2f")
    row("dissipated to %d ms [J]" % round(1000 * end), dissipated(sc, end), dissipated(sf, end), "%.4f")
    share = [at(s, "dissipated_tangential", end) / dissipated(s, end) for s in (sc, sf)]
    row("tangential share to %d ms" % round(1000 * end), share[0], share[1], "%.4f", relative=False)
    for t in (0.4, end):
        # x is measured from the foot of the ramp (near 0 at 400 ms): differences in mm, not per cent.
        row("container x at %d ms [mm]" % round(1000 * t), 1000 * at(sc, "container_x", t), 1000 * at(sf, "container_x", t),
            "%.1f", relative=False)
        row("container speed at %d ms [m/s]" % round(1000 * t), float(np.interp(t, sc["t"], speed(sc))),
            float(np.interp(t, sf["t"], speed(sf))), "%.4f")
    rest = [rest_time(s) for s in (sc, sf)]
    row("container first at rest (speed < 2 cm/s) [ms]", *(None if r is None else 1000 * r for r in rest), "%.0f", relative=False)
    pk = [[p for p in peaks(s) if p <= end - 0.03] for s in (sc, sf)]
    rows.append("| dissipation peaks [ms] | %s | %s | - |" % tuple(", ".join("%d" % round(1000 * p) for p in x) for x in pk))
    row("ledger error at %d ms" % round(1000 * end), at(sc, "balance_error", end), at(sf, "balance_error", end), "%.4f", relative=False)
    rows.append("| steps to %d ms | %d | %d | x%.2f |" % (round(1000 * end), end / mc["dt"], end / mf["dt"], mc["dt"] / mf["dt"]))

    out = fine_dir
    with open(os.path.join(out, "step_compare.md"), "w") as f:
        f.write("The paper scene, free rolling, at two steps (validation/paper_step.py), over the %d ms both cover.\n\n"
                % round(1000 * end))
        f.write("\n".join(rows) + "\n")
    print("\n".join(rows))

    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for (s, _), name, style in zip(runs, label, ("-", "--")):
        p = smooth(s["t"], s["dissipation_power_normal"] + s["dissipation_power_tangential"])
        ax[0].plot(s["t"], p, "k" + style, lw=1, label=name)
        ax[1].plot(s["t"], speed(s), "k" + style, lw=1, label=name)
    ax[0].set_ylabel("dissipation power [W] (20 ms mean)")
    ax[1].set_ylabel("container speed [m/s]")
    ax[1].set_xlabel("t [s]")
    ax[0].legend(fontsize=8)
    ax[1].set_xlim(0, end)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "step_compare.png"), dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
