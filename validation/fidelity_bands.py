#!/usr/bin/python3
"""Error bands of the fidelity levels (validation/sweeps/fidelity_bands.toml): each level's
seeds against the mean of the publication level's seeds, in stopping distance, stop time,
dissipated energy, tangential share and the times of the seed's three events, with each level's
cost. Writes into the sweep folder bands.md (the table), bands.json (the bands by level and
quantity, with the scene they were measured on: drumroll applies a band only to runs of that
scene, the folder's name) and pareto.png (each quantity's error against the cost, the levels
marked); cases that have not finished are listed and left out.

A finished case is also kept beside its folder as CASE_result.json, CASE_summary.json and
CASE_series.h5 (the time series alone, a few hundred kB), which the repository holds: the case
folders (checkpoints, full outputs) are not committed, so the table is made from the kept files
and the sweep's remaining cases can run in another clone (`drumroll sweep ... --case N`, for the
cases the table lists as not finished).

Usage: /usr/bin/python3 validation/fidelity_bands.py SWEEP_DIR
"""
import glob
import json
import math
import os
import shutil
import sys

import h5py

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


def pareto(root, bands):
    """Each quantity's error (mean over the level's seeds, worst seed as the bar) against the level's
    cost in particle-steps (settling included; wall time depends on the host and its load); the
    publication row's scatter is the seed-to-seed noise."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    qs = list(QUANTITIES)
    cols = 4
    fig, axes = plt.subplots((len(qs) + cols - 1) // cols, cols, figsize=(3.2 * cols, 5.6), squeeze=False)
    for ax, q in zip(axes.flat, qs):
        for k, lvl in enumerate(LEVELS):
            if lvl not in bands:
                continue
            e = bands[lvl]["expected_error"][q]
            if e["mean"] is None:
                continue
            cost = bands[lvl]["particle_steps"]
            mean = abs(e["mean"])
            ax.errorbar([cost], [mean], yerr=[[0], [max(0.0, e["worst"] - mean)]], fmt="o", color="C%d" % k, capsize=3)
            ax.annotate(lvl, (cost, mean), textcoords="offset points", xytext=(4, 4), fontsize=7)
        unit = QUANTITIES[q][0]
        ax.set_title(q.replace("_", " "), fontsize=9)
        ax.set_xscale("log")
        ax.set_xlabel("particle-steps per run", fontsize=8)
        ax.set_ylabel("|error| [%s]" % unit if unit else "|error|", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(qs):]:
        ax.axis("off")
    fig.suptitle("%s: error against the publication level (mean of seeds; bar to the worst seed)" % os.path.basename(os.path.abspath(root)), fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(root, "pareto.png"), dpi=110)


FINISHED = ("completed", "stopped")


def keep(root):
    """Writes the kept files of every finished case folder (see the module's doc)."""
    for result in sorted(glob.glob(os.path.join(root, "case_*", "result.json"))):
        case = os.path.dirname(result)
        with open(result) as f:
            status = json.load(f).get("status")
        if status not in FINISHED or not os.path.exists(os.path.join(case, "summary.json")):
            continue
        shutil.copyfile(result, case + "_result.json")
        shutil.copyfile(os.path.join(case, "summary.json"), case + "_summary.json")
        with h5py.File(os.path.join(case, "run.h5"), "r") as src, h5py.File(case + "_series.h5", "w") as dst:
            src.copy("series", dst)


def cases_of(root):
    """Every case the folder knows of, finished or not: the kept results, then the case folders
    (a folder's result.json over a kept one of the same case; a folder without one is running or
    was stopped)."""
    found = {}
    for kept in glob.glob(os.path.join(root, "case_*_result.json")):
        with open(kept) as f:
            r = json.load(f)
        found[r["name"]] = r
    for case in glob.glob(os.path.join(root, "case_*" + os.sep)):
        name = os.path.basename(os.path.dirname(case))
        result = os.path.join(case, "result.json")
        if os.path.exists(result):
            with open(result) as f:
                found[name] = json.load(f)
        elif name not in found:
            with open(os.path.join(case, "case.json")) as f:
                c = json.load(f)
            found[name] = {"name": name, "parameters": c["overrides"], "status": "not finished"}
    sweep = os.path.join(root, "sweep.json")  # the sweep's table names the cases not started
    if os.path.exists(sweep):
        with open(sweep) as f:
            for c in json.load(f)["cases"]:
                if c["name"] not in found:
                    found[c["name"]] = {"name": c["name"], "status": "not run", "parameters": {
                        k: c[k] for k in ("simulation.fidelity", "particles.seed")}}
    return [found[k] for k in sorted(found)]


def main(root):
    keep(root)
    scene = os.path.basename(os.path.abspath(root))
    runs, missing = {lvl: [] for lvl in LEVELS}, []
    for c in cases_of(root):
        p = c["parameters"]
        level, seed = str(p["simulation.fidelity"]).strip("'\""), p["particles.seed"]  # TOML literals
        if c.get("status") not in FINISHED:
            missing.append("%s (%s, seed %s: %s)" % (c["name"], level, seed, c.get("status")))
            continue
        runs[level].append(dict(metrics(root, c["name"]), seed=seed))
    if not runs["publication"]:
        done = ", ".join("%s seed %s" % (lvl, r["seed"]) for lvl in LEVELS for r in runs[lvl])
        sys.exit("no publication case has finished: nothing to measure the levels against (finished: %s; "
                 "not finished: %s)" % (done or "none", "; ".join(missing) or "none"))
    ref = {q: nanmean([r[q] for r in runs["publication"]]) for q in QUANTITIES}
    bands = {}
    lines = ["| level | seeds | " + " | ".join("%s error%s" % (q.replace("_", " "), " [%s]" % QUANTITIES[q][0] if QUANTITIES[q][0] else "")
                                                  for q in QUANTITIES) + " | particle-steps | wall [min] (fastest seed) |",
             "|---|---|" + "---|" * (len(QUANTITIES) + 2)]
    for lvl in LEVELS:
        if not runs[lvl]:
            continue
        errs = {q: [error(q, r[q], ref[q]) for r in runs[lvl]] for q in QUANTITIES}
        if lvl == "publication" and len(runs[lvl]) < 2:
            # One seed against itself says nothing of the seed-to-seed scatter, the publication
            # level's band: not measured until a second seed is in.
            errs = {q: [float("nan")] for q in QUANTITIES}
        bands[lvl] = {"seeds": [r["seed"] for r in runs[lvl]],
                      "expected_error": {q: {"mean": finite(nanmean(v)), "worst": finite(worst(v)),
                                             "unit": QUANTITIES[q][0] or "absolute"} for q, v in errs.items()},
                      "particle_steps": nanmean([r["particle_steps"] for r in runs[lvl]]),
                      "wall_s": nanmean([r["wall_s"] for r in runs[lvl]]),
                      # A seed run beside other work takes longer: the fastest is the cost alone.
                      "wall_s_fastest": min(r["wall_s"] for r in runs[lvl])}
        def cell(q):
            e = bands[lvl]["expected_error"][q]
            if e["mean"] is None:
                return "-"
            digits = 3 if QUANTITIES[q][0] == "" else 2  # the share is a fraction
            return "%+.*f (worst %.*f)" % (digits, e["mean"], digits, e["worst"])
        lines.append("| %s | %d | %s | %.3g | %.1f (%.1f) |" % (lvl, len(runs[lvl]), " | ".join(cell(q) for q in QUANTITIES),
                                                                bands[lvl]["particle_steps"], bands[lvl]["wall_s"] / 60,
                                                                bands[lvl]["wall_s_fastest"] / 60))
    reference = ", ".join("%s %.4g" % (q, v) for q, v in ref.items() if not math.isnan(v))
    text = ["# Fidelity levels against the publication level: %s" % scene, "",
            "Each level's seeds against the mean of the %d publication seeds (%s). Errors: mean over the "
            "level's seeds (the publication row: each seed against the mean, its scatter), worst seed "
            "in brackets; distance and dissipated energy in per cent, times in ms, the share absolute." %
            (len(runs["publication"]), reference)
            + (" With one publication seed its scatter (the publication row) is not measured, and the other "
               "levels' errors leave out how far that seed is from the mean of many." if len(runs["publication"]) < 2 else ""),
            ""] + lines
    if missing:
        text += ["", "Not finished: " + "; ".join(missing)]
    with open(os.path.join(root, "bands.md"), "w") as f:
        f.write("\n".join(text) + "\n")
    with open(os.path.join(root, "bands.json"), "w") as f:
        json.dump({"scene": scene, "reference": {q: finite(v) for q, v in ref.items()}, "levels": bands,
                   "missing": missing}, f, indent=1)
    pareto(root, bands)
    print("\n".join(text))


if __name__ == "__main__":
    main(sys.argv[1])
