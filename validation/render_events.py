#!/usr/bin/python3
"""Snapshots coloured by normal and by tangential dissipation rate around each event (the paper's
Figs. 5-7), for one run of validation/timeline.sh.

Two sets: at the seed's event times (340, 540, 780 ms: the snapshots nearest them, every 20 ms)
and at this run's own dissipation peaks (timeline_report.peaks), which need not coincide with the
seed's. The normal and the tangential image of one event share a colour scale (the 99th
percentile of both rates together), so their colours compare directly, as in the seed's figures.

    /usr/bin/python3 validation/render_events.py RUN_DIR [--out DIR]

Writes event_<ms>ms_<color>_<mode>.png (seed times) and peak_<ms>ms_<color>_<mode>.png (this
run's peaks) into DIR (default: RUN_DIR's parent), <mode> being RUN_DIR's name.
"""
import argparse
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import timeline_report  # noqa: E402

sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))  # unless PYTHONPATH has it
import drumroll  # noqa: E402

SEED_EVENTS = (0.34, 0.54, 0.78)  # the seed's 790 ms event: the nearest 20 ms snapshot
COLORS = ("dissipation_normal", "dissipation_tangential")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run_dir")
    parser.add_argument("--out", help="output folder (default: the run folder's parent)")
    args = parser.parse_args()
    run = os.path.normpath(args.run_dir)
    out = args.out or os.path.dirname(run)
    mode = os.path.basename(run)
    results = drumroll.open(run)
    series = results.series
    times = results.snapshots.times
    wanted = [("event", t) for t in SEED_EVENTS] + [("peak", t) for t in timeline_report.peaks(series)]
    jobs = []
    for kind, when in wanted:
        k = int(np.argmin(np.abs(times - when)))
        if abs(times[k] - when) > 0.011:  # a run still going, or snapshots not every 20 ms
            print("%s: no snapshot within 11 ms of %.3f s; skipped" % (run, when))
            continue
        g = results.snapshots[k]
        rates = np.concatenate([g["dissipation_rate_normal"], g["dissipation_rate_tangential"]])
        vmax = float(np.percentile(rates, 99))
        if vmax <= 0:
            vmax = float(rates.max()) if rates.max() > 0 else 1.0
        jobs.append((kind, when, k, vmax))
    render = os.path.join(os.path.dirname(os.path.abspath(__file__)), "render_snapshot.py")
    for kind, when, k, vmax in jobs:
        for color in COLORS:
            png = os.path.join(out, "%s_%dms_%s_%s.png" % (kind, round(1000 * when), color, mode))
            subprocess.run([sys.executable, render, run, "--snapshot", str(k), "--color", color,
                            "--vmax", "%.6g" % vmax, "--out", png], check=True)


if __name__ == "__main__":
    main()
