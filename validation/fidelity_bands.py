#!/usr/bin/python3
"""Error bands of the fidelity levels (validation/sweeps/fidelity_bands.toml): each level's
seeds against the mean of the publication level's seeds, in stopping distance, stop time,
dissipated energy, tangential share and the times of the seed's three events, with each level's
cost. Writes bands.md (the table) and bands.json (the bands by level and quantity) into the
sweep folder; cases that have not finished are listed and left out.

Usage: /usr/bin/python3 validation/fidelity_bands.py SWEEP_DIR
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from timeline_report import EVENTS, load, peaks, rest_time  # noqa: E402

LEVELS = ["draft", "design", "publication"]
# quantity: (unit, relative?) -- relative errors in per cent, the others in their unit
QUANTITIES = {"distance": ("%", True), "stop_time": ("ms", False), "dissipated": ("%", True),
              "tangential_share": ("", False), "event_1": ("ms", False), "event_2": ("ms", False),
              "event_3": ("ms", False)}


def metrics(root, name):
    s, _, summary = load(root, name)
    c, e = summary["container"], summary["energy"]
    stop = summary.get("stop_time_s")
    found = peaks(s)
    m = {"distance": summary.get("stopping_distance_m") or c["final_x"],
         "stop_time": 1000 * (stop if stop is not None else (rest_time(s) or float("nan"))),
         "dissipated": e["dissipated_total"], "tangential_share": e["tangential_share"],
         "particle_steps": summary["particles"] * (summary["steps"] + summary["settling"]["steps"]),
         "wall_s": summary["total_wall_time_s"]}
    for k, (when, _) in enumerate(EVENTS):  # the peak nearest each of the seed's events
        m["event_%d" % (k + 1)] = 1000 * min(found, key=lambda t: abs(t - when)) if found else float("nan")
    return m


def nanmean(v):
    v = [x for x in v if not math.isnan(x)]
    return sum(v) / len(v) if v else float("nan")


def worst(v):
    v = [abs(x) for x in v if not math.isnan(x)]
    return max(v) if v else float("nan")


def finite(x):
    """None for NaN (JSON has no NaN): a quantity no run of the level showed (no stop, no event)."""
    return None if isinstance(x, float) and math.isnan(x) else x


def error(q, value, ref):
    unit, relative = QUANTITIES[q]
    return 100 * (value / ref - 1) if relative else value - ref


def main(root):
    with open(os.path.join(root, "sweep.json")) as f:
        cases = json.load(f)["cases"]
    runs, missing = {lvl: [] for lvl in LEVELS}, []
    for c in cases:
        c["simulation.fidelity"] = str(c["simulation.fidelity"]).strip("'\"")  # the table keeps the TOML literal
        if c.get("status") not in ("completed", "stopped"):
            missing.append("%s (%s, seed %s: %s)" % (c["name"], c["simulation.fidelity"], c["particles.seed"], c.get("status")))
            continue
        runs[c["simulation.fidelity"]].append(dict(metrics(root, c["name"]), seed=c["particles.seed"]))
    if not runs["publication"]:
        sys.exit("no publication case has finished: nothing to measure the levels against")
    ref = {q: nanmean([r[q] for r in runs["publication"]]) for q in QUANTITIES}
    bands = {}
    lines = ["| level | seeds | " + " | ".join("%s error%s" % (q.replace("_", " "), " [%s]" % QUANTITIES[q][0] if QUANTITIES[q][0] else "")
                                                  for q in QUANTITIES) + " | particle-steps | wall [min] |",
             "|---|---|" + "---|" * (len(QUANTITIES) + 2)]
    for lvl in LEVELS:
        if not runs[lvl]:
            continue
        errs = {q: [error(q, r[q], ref[q]) for r in runs[lvl]] for q in QUANTITIES}
        bands[lvl] = {"seeds": [r["seed"] for r in runs[lvl]],
                      "expected_error": {q: {"mean": finite(nanmean(v)), "worst": finite(worst(v)),
                                             "unit": QUANTITIES[q][0] or "absolute"} for q, v in errs.items()},
                      "particle_steps": nanmean([r["particle_steps"] for r in runs[lvl]]),
                      "wall_s": nanmean([r["wall_s"] for r in runs[lvl]])}
        def cell(q):
            e = bands[lvl]["expected_error"][q]
            return "-" if e["mean"] is None else "%+.2f (worst %.2f)" % (e["mean"], e["worst"])
        lines.append("| %s | %d | %s | %.3g | %.1f |" % (lvl, len(runs[lvl]), " | ".join(cell(q) for q in QUANTITIES),
                                                          bands[lvl]["particle_steps"], bands[lvl]["wall_s"] / 60))
    reference = ", ".join("%s %.4g" % (q, v) for q, v in ref.items() if not math.isnan(v))
    text = ["# Fidelity levels against the publication level", "",
            "Each level's seeds against the mean of the %d publication seeds (%s). Errors: mean over the "
            "level's seeds (the publication row: each seed against the mean, its scatter), worst seed "
            "in brackets; distance and dissipated energy in per cent, times in ms, the share absolute." %
            (len(runs["publication"]), reference), ""] + lines
    if missing:
        text += ["", "Not finished: " + "; ".join(missing)]
    with open(os.path.join(root, "bands.md"), "w") as f:
        f.write("\n".join(text) + "\n")
    with open(os.path.join(root, "bands.json"), "w") as f:
        json.dump({"reference": {q: finite(v) for q, v in ref.items()}, "levels": bands, "missing": missing}, f, indent=1)
    print("\n".join(text))


if __name__ == "__main__":
    main(sys.argv[1])
