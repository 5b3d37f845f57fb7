#!/usr/bin/python3
"""Calibrate one unknown against a measurement: the ramp angle at which the container comes to
rest at a target time, found with scipy.optimize.brentq.

The scene is the stopping-distance regression scene (scenarios/stop_regression.toml) made cheap:
100 grains of 2 mm in the 60 g container, released 5 cm up the ramp, with 1.5 mm of rolling
resistance, at twice the regression's step (0.1 of the critical step), so each run takes a couple
of seconds. A steeper ramp releases the container higher, so it rolls longer: the stop time rises
with the angle (1.24 s at 10 deg, 1.36 s at 15 deg, 1.54 s at 20 deg), and brentq finds the angle
where stop time - target changes sign. Each evaluation is a full run into its own folder under
--out, printed as it ends.

    /usr/bin/python3 examples/calibrate_ramp_angle.py [--target 1.45] [--lo 10] [--hi 20] [--xtol 0.05]

The stop time is a DEM result, not a smooth function of the angle: where the fill's last slosh
ends moves in jumps (with the defaults it jumps from 1.426 s to 1.466 s between 17.12 and
17.16 deg), and brentq then ends at the jump, meeting the target to within it (8 runs, half a
minute on 2 cores). A tighter --xtol buys nothing there.
"""
import argparse
import os
import sys

import scipy.optimize

sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))  # unless PYTHONPATH has it
import drumroll  # noqa: E402

SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenarios", "stop_regression.toml")
CHEAP = {"particles.count": 100, "simulation.dt_fraction": 0.1, "container.start_distance": 0.05,
         "container.rolling_resistance": 1.5e-3}


def stop_time(angle_deg, out, threads, runs):
    """The container's stop time [s] on a ramp of `angle_deg` [deg] (one run, remembered)."""
    if angle_deg not in runs:
        scenario = drumroll.Scenario.load(SCENE, set={**CHEAP, "ramp.angle_deg": float(angle_deg)})
        r = drumroll.run(scenario, out=os.path.join(out, f"angle_{angle_deg:.4f}"), threads=threads)
        if r.summary["stop_time_s"] is None:
            sys.exit(f"at {angle_deg} deg the container did not stop: {r.message or r.status}")
        runs[angle_deg] = r.summary["stop_time_s"]
        print(f"  ramp {angle_deg:8.4f} deg: at rest at {runs[angle_deg]:.4f} s, "
              f"{r.summary['stopping_distance_m']:.4f} m along the floor", flush=True)
    return runs[angle_deg]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--target", type=float, default=1.45, help="stop time to meet [s]")
    ap.add_argument("--lo", type=float, default=10.0, help="lowest ramp angle tried [deg]")
    ap.add_argument("--hi", type=float, default=20.0, help="highest ramp angle tried [deg]")
    ap.add_argument("--xtol", type=float, default=0.05, help="tolerance on the angle [deg]")
    ap.add_argument("--out", default="out/calibrate_ramp_angle", help="folder for the runs")
    ap.add_argument("--threads", type=int, default=None, help="OpenMP threads per run (default: all cores)")
    args = ap.parse_args()

    runs = {}  # angle [deg] -> stop time [s]
    miss = lambda angle: stop_time(angle, args.out, args.threads, runs) - args.target  # noqa: E731
    lo, hi = miss(args.lo), miss(args.hi)
    if lo * hi > 0:
        sys.exit(f"the target {args.target} s is outside the stop times {lo + args.target:.4f}-{hi + args.target:.4f} s "
                 f"of {args.lo}-{args.hi} deg: widen --lo/--hi")
    angle = scipy.optimize.brentq(miss, args.lo, args.hi, xtol=args.xtol)
    print(f"ramp angle {angle:.3f} deg: at rest at {stop_time(angle, args.out, args.threads, runs):.4f} s "
          f"(target {args.target} s), {len(runs)} runs")


if __name__ == "__main__":
    main()
