#!/usr/bin/python3
"""Markdown table of a fill x friction sweep: stopping distance and time, mean and standard
deviation over seeds, and how many seeds stopped. A container whose fill has locked ends rocking
about a rest point without meeting the speed criterion, so for a case that did not stop the table
gives the centre of its motion over the last second (mean x) and the rocking amplitude there (half
the range of x); with stop.amplitude set such a run stops by the rocking criterion (counted apart)
and its stopping distance is the centre of the swing. A container that rolled off the end of the
floor ends where it left it (floor.length), with no amplitude.

The sweep is read with drumroll.open_sweep; a case without its folder's results is counted
without them.

Usage: /usr/bin/python3 validation/fill_table.py SWEEP_DIR   (prints the table)
"""
import os
import sys
from collections import defaultdict

import numpy as np

sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))  # unless PYTHONPATH has it
import drumroll  # noqa: E402


def main():
    groups = defaultdict(list)
    for c, run in drumroll.open_sweep(sys.argv[1]):
        summary = run.summary if run is not None else None
        if summary is not None:
            box = summary.get("container", {})
            c["stop_kind"] = summary.get("stop_kind")
            c["final_x_m"], c["final_speed"] = box.get("final_x"), box.get("final_speed")
            if "rolled off" in summary.get("message", ""):
                # Left the floor: where it left, still moving; no rest point to rock about.
                c["centre_m"], c["amplitude_m"] = box.get("final_x"), None
            elif summary.get("stopping_distance_m") is not None:
                # Stopped (by speed or rocking): where and how much it still swings there.
                c["centre_m"] = summary["stopping_distance_m"]
                c["amplitude_m"] = summary.get("rocking_amplitude_m") or 0.0
            else:
                t, x = run.series["t"], run.series["container_x"]
                last = t > t[-1] - 1.0
                c["centre_m"], c["amplitude_m"] = float(np.mean(x[last])), float(np.ptp(x[last]) / 2)
        groups[(c["particles.count"], c["contact.friction"])].append(c)
    print("| grains | friction | stopped | stopping distance [m] | stop time [s] | where it ends [m] | "
          "rocking amplitude [m] | dissipated [J] | tangential share | wall time [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (n, mu), cs in sorted(groups.items()):
        stopped = [c for c in cs if isinstance(c.get("stopping_distance_m"), (int, float))]

        def ms(key, rows, fmt):
            v = [c[key] for c in rows if isinstance(c.get(key), (int, float))]
            if not v:
                return "-"
            return f"{np.mean(v):{fmt}} ± {np.std(v, ddof=1):{fmt}}" if len(v) > 1 else f"{v[0]:{fmt}}"

        rocking = sum(c.get("stop_kind") == "rocking" for c in stopped)
        print(f"| {n} | {mu} | {len(stopped)}/{len(cs)}{f' ({rocking} rocking)' if rocking else ''} | {ms('stopping_distance_m', stopped, '.3f')} | "
              f"{ms('stop_time_s', stopped, '.2f')} | {ms('centre_m', cs, '.3f')} | {ms('amplitude_m', cs, '.4f')} | "
              f"{ms('dissipated_total', cs, '.4f')} | "
              f"{ms('tangential_share', cs, '.3f')} | {ms('wall_time_s', cs, '.0f')} |")


if __name__ == "__main__":
    main()
