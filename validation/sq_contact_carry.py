#!/usr/bin/python3
"""Table of the contact-carry sweep (validation/sweeps/sq_contact_carry.toml): each case against
the publication step with the carry off, in the container's position at the end, the first
near-halt, the dissipated energy, its tangential share, the dissipation peaks, the ledger's
closure and the cost; the smaller steps with the carry off show how large the step's own effect is.

Usage: /usr/bin/python3 validation/sq_contact_carry.py SWEEP_DIR   (prints a markdown table)
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from timeline_report import load, peaks, rest_time  # noqa: E402


def main():
    root = sys.argv[1]
    with open(os.path.join(root, "sweep.json")) as f:
        cases = json.load(f)["cases"]
    rows = []
    for c in cases:
        s, _, summary = load(root, c["name"])
        e = summary["energy"]
        rows.append({"fraction": c["simulation.dt_fraction"], "carry": c["simulation.contact_carry_steps"],
                     "motion": c["simulation.contact_carry_motion"],
                     "x": summary["container"]["final_x"], "rest": rest_time(s),
                     "dissipated": e["dissipated_total"], "share": e["tangential_share"],
                     "peaks": peaks(s), "balance": e["balance_error"],
                     "steps": summary["steps"], "wall": summary["wall_time_s"]})
    ref = next(r for r in rows if r["fraction"] == 0.15 and r["carry"] == 0)
    print("| dt / critical | carry steps | carry motion | steps | wall [s] | x at 1.2 s [m] | vs ref | "
          "first near-halt [s] | dissipated [J] | vs ref | tangential share | dissipation peaks [ms] | ledger error |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        rel = lambda k: "(ref)" if r is ref else "%+.2f %%" % (100 * (r[k] / ref[k] - 1))
        carry = "off" if r["carry"] == 0 else str(r["carry"])
        motion = "-" if r["carry"] == 0 else "%g" % r["motion"]
        print("| %.2f | %s | %s | %d | %.0f | %.4f | %s | %s | %.5f | %s | %.4f | %s | %.2g |" % (
            r["fraction"], carry, motion, r["steps"], r["wall"], r["x"], rel("x"), "-" if r["rest"] is None else "%.3f" % r["rest"], r["dissipated"],
            rel("dissipated"), r["share"], ", ".join("%.0f" % (1000 * t) for t in r["peaks"]), r["balance"]))


if __name__ == "__main__":
    main()
