#!/usr/bin/python3
"""Markdown table of a fill x friction sweep: stopping distance and time, mean and standard
deviation over seeds, and how many seeds stopped; for every case also where the container is at
the end of the run and how fast it still moves (a container that ends rocking about its rest
point never meets the stop criterion, but its final position is where it comes to rest).

Usage: /usr/bin/python3 validation/fill_table.py SWEEP_DIR   (prints the table)
"""
import json
import os
import sys
from collections import defaultdict

import numpy as np


def main():
    with open(os.path.join(sys.argv[1], "sweep.json")) as f:
        cases = json.load(f)["cases"]
    groups = defaultdict(list)
    for c in cases:
        try:
            with open(os.path.join(sys.argv[1], c["name"], "summary.json")) as f:
                box = json.load(f).get("container", {})
            c["final_x_m"], c["final_speed"] = box.get("final_x"), box.get("final_speed")
        except OSError:
            pass
        groups[(c["particles.count"], c["contact.friction"])].append(c)
    print("| grains | friction | stopped | stopping distance [m] | stop time [s] | position at the end [m] | "
          "speed at the end [m/s] | dissipated [J] | tangential share | wall time [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (n, mu), cs in sorted(groups.items()):
        stopped = [c for c in cs if isinstance(c.get("stopping_distance_m"), (int, float))]

        def ms(key, rows, fmt):
            v = [c[key] for c in rows if isinstance(c.get(key), (int, float))]
            if not v:
                return "-"
            return f"{np.mean(v):{fmt}} ± {np.std(v, ddof=1):{fmt}}" if len(v) > 1 else f"{v[0]:{fmt}}"

        print(f"| {n} | {mu} | {len(stopped)}/{len(cs)} | {ms('stopping_distance_m', stopped, '.3f')} | "
              f"{ms('stop_time_s', stopped, '.2f')} | {ms('final_x_m', cs, '.3f')} | {ms('final_speed', cs, '.4f')} | "
              f"{ms('dissipated_total', cs, '.4f')} | "
              f"{ms('tangential_share', cs, '.3f')} | {ms('wall_time_s', cs, '.0f')} |")


if __name__ == "__main__":
    main()
