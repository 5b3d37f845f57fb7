#!/usr/bin/python3
"""Table of the super-quadric time-step sweep: each step against the smallest (dt_fraction 0.05)
in the container's position at the end, the first near-halt, the dissipated energy, its
tangential share, the dissipation peaks, the energy ledger's closure, and the cost.

Usage: /usr/bin/python3 validation/sq_time_step.py SWEEP_DIR   (prints a markdown table)
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from timeline_report import load, peaks, rest_time  # noqa: E402


def main():
    root = sys.argv[1]
    with open(os.path.join(root, "sweep.json")) as f:
        cases = sorted(json.load(f)["cases"], key=lambda c: c["simulation.dt_fraction"])
    rows = []
    for c in cases:
        s, _, summary = load(root, c["name"])
        e = summary["energy"]
        rows.append({"fraction": c["simulation.dt_fraction"], "dt": summary["dt"],
                     "x": summary["container"]["final_x"], "rest": rest_time(s),
                     "dissipated": e["dissipated_total"], "share": e["tangential_share"],
                     "peaks": peaks(s), "balance": e["balance_error"],
                     "steps": summary["steps"], "wall": summary["wall_time_s"],
                     "pss": summary["particle_steps_per_second"]})
    ref = rows[0]
    print("| dt / critical | dt [s] | steps | wall [s] | x at 1.2 s [m] | vs ref | first near-halt [s] | "
          "dissipated [J] | vs ref | tangential share | dissipation peaks [ms] | ledger error |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        rel = lambda k: "-" if r is ref else "%+.2f %%" % (100 * (r[k] / ref[k] - 1))
        print("| %.2f | %.3g | %d | %.0f | %.4f | %s | %s | %.5f | %s | %.4f | %s | %.2g |" % (
            r["fraction"], r["dt"], r["steps"], r["wall"], r["x"], rel("x"), "-" if r["rest"] is None else "%.3f" % r["rest"], r["dissipated"],
            rel("dissipated"), r["share"], ", ".join("%.0f" % (1000 * t) for t in r["peaks"]), r["balance"]))


if __name__ == "__main__":
    main()
