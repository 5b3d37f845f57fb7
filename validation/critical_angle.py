#!/usr/bin/env python3
"""The coupled statics against a closed form: the critical angle of a partly filled container.

A container of mass M with a fill of mass m, released at rest on an incline of angle theta, turns
until its tilted bed balances the slope, and stays; it rolls away only above

    sin(theta_c) = m / (M + m) * (d / R) * sin(beta)

(Wibowo et al. 2014, arXiv:1401.4304), with d the fill centroid's distance from the axis, R the
rolling radius and beta the bed's angle of repose. For each fill level this script

  1. measures beta with drumroll itself: the same fill in the same cylinder turning slowly about
     a fixed axis (scenarios/repose_drum.toml); the bed's centroid angle from straight down, mean
     over the snapshots from 1.5 s on, is its surface's tilt;
  2. measures d from the settled bed of the incline run at t = 0;
  3. brackets and bisects the critical angle with free-rolling runs (scenarios/critical_angle.toml):
     "rolls" when the container has moved more than 5 cm down the ramp or moves faster than
     5 cm/s at t = 1.5 s. Two protocols:
     - released: the bed settles level and the container is let go at rest, a step load: it
       swings towards its equilibrium tilt and can overshoot it;
     - pre-tilted (the quasi-static limit, as Wibowo tilted slowly): one settled bed per fill,
       rotated rigidly about the axis to the tilt at which the closed form's torques balance on
       this incline, sin(phi) = (M + m) R sin(theta) / (m d), then let go. A rotation about the
       axis keeps every grain's distance to wall and caps, so the bed starts where the static
       problem puts it (its tangential springs start at zero). It rolls away when that tilt
       exceeds what the bed holds.

Writes validation/report/critical_angle/table.md and critical_angle.png.

    /usr/bin/python3 validation/critical_angle.py            # ~40 min on 2 shared cores; reruns reuse finished runs
"""
import concurrent.futures as cf
import json
import math
import os
import subprocess
import sys

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = os.environ.get("DRUMROLL", os.path.join(ROOT, "build", "drumroll"))  # DRUMROLL=path: another binary
WORK = os.path.join(ROOT, "build", "validation", "critical_angle")
REPORT = os.path.join(ROOT, "validation", "report", "critical_angle")
COUNTS = (2000, 4250, 8000)
M, R = 0.06, 0.040  # container mass and rolling radius, as in scenarios/critical_angle.toml
BISECTIONS = 4


def run(scenario, out, sets):
    if os.path.exists(os.path.join(out, "summary.json")):
        return out
    cmd = [EXE, "run", os.path.join(ROOT, "scenarios", scenario), "--out", out, "--quiet", "--threads", "1"]
    for k, v in sets.items():
        cmd += ["--set", "%s=%s" % (k, v)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return out


def centroid(positions, radii, axis_xy):
    w = radii ** 3
    c = (positions[:, :2] * w[:, None]).sum(0) / w.sum()
    return c - np.asarray(axis_xy)


def repose_angle(out):
    """Mean and spread of the bed's tilt over the snapshots from 1.5 s on, and the centroid distance."""
    angles, dists = [], []
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        for name in f["snapshots"]:
            g = f["snapshots"][name]
            if g.attrs["time"] < 1.5:
                continue
            c = centroid(g["position"][()], g["half_axes"][()][:, 0], (0.0, 0.0))
            angles.append(math.degrees(math.atan2(c[0], -c[1])))
            dists.append(float(np.hypot(*c)))
    return float(np.mean(angles)), float(np.std(angles)), float(np.mean(dists))


def incline(count, theta, out=None, sets=None):
    out = out or os.path.join(WORK, "incline_n%d_%.3f" % (count, theta))
    run("critical_angle.toml", out, dict({"particles.count": count, "ramp.angle_deg": "%.4f" % theta}, **(sets or {})))
    s = json.load(open(os.path.join(out, "summary.json")))
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        x = f["container/x"][()]
        y = f["container/y"][()]
        first = sorted(f["snapshots"], key=lambda n: f["snapshots"][n].attrs["time"])[0]
        g = f["snapshots"][first]
        d = float(np.hypot(*centroid(g["position"][()], g["half_axes"][()][:, 0], (x[0], y[0]))))
    travelled = math.hypot(x[-1] - x[0], y[-1] - y[0])
    rolls = travelled > 0.05 or s["container"]["final_speed"] > 0.05
    return {"theta": theta, "rolls": rolls, "travelled": travelled, "d": d, "fill_mass": s.get("population", {}).get("mass")}


def settled_bed(count):
    """The fill settled level in the container (the bed file is in the container's frame)."""
    out = os.path.join(WORK, "bed_n%d" % count)
    bed = os.path.join(WORK, "beds", "n%d.h5" % count)
    os.makedirs(os.path.dirname(bed), exist_ok=True)
    if not os.path.exists(bed):
        run("critical_angle.toml", out, {"particles.count": count, "simulation.t_end": "1e-5",
                                         "particles.save_settled": '"%s"' % bed})
    return bed


def tilted_bed(bed, phi, out):
    """BED rotated about the container axis (z) so that its centroid sits phi [rad] uphill (-x) of
    straight below the axis. Writes OUT and returns the rotation applied [rad]."""
    with h5py.File(bed, "r") as f:
        data = {k: f["particles"][k][()] for k in f["particles"]}
        attrs = dict(f.attrs)
    c = centroid(data["position"], data["half_axes"][:, 0], (0.0, 0.0))
    alpha = -(phi - math.atan2(-c[0], -c[1]))  # counter-clockwise about +z; uphill is -x
    rot = np.array([[math.cos(alpha), -math.sin(alpha), 0], [math.sin(alpha), math.cos(alpha), 0], [0, 0, 1]])
    for k in ("position", "velocity", "angular_velocity"):
        data[k] = data[k] @ rot.T
    # Orientations (w, x, y, z): the rotation about z composed on the left.
    rw, rz = math.cos(alpha / 2), math.sin(alpha / 2)
    w, x, y, z = data["orientation"].T
    data["orientation"] = np.stack([rw * w - rz * z, rw * x - rz * y, rw * y + rz * x, rw * z + rz * w], axis=1)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with h5py.File(out, "w") as f:
        for k, v in attrs.items():
            f.attrs[k] = v
        g = f.create_group("particles")
        for k, v in data.items():
            g[k] = v
    return alpha


def pretilted_incline(count, theta, m, d):
    """A container let go on THETA with its bed at the closed form's equilibrium tilt."""
    out = os.path.join(WORK, "pretilt_n%d_%.3f" % (count, theta))
    bed = os.path.join(WORK, "pretilt_beds", "n%d_%.3f.h5" % (count, theta))
    phi = math.asin(min(1.0, (M + m) * R * math.sin(math.radians(theta)) / (m * d)))
    if not os.path.exists(os.path.join(out, "summary.json")):
        tilted_bed(settled_bed(count), phi, bed)
    r = incline(count, theta, out=out, sets={"particles.from": '"%s"' % bed})
    r["phi"] = math.degrees(phi)
    r["balance"] = com_over_contact(out, theta)
    return r


def com_over_contact(out, theta):
    """Statics at the last snapshot: the horizontal distance of the whole system's centre of mass
    from the container's contact point, the fill's lever m d sin(phi) / (M + m) it balances [m],
    and the bed's tilt phi (its centroid's angle uphill from straight below the axis) [deg]."""
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        t, x, y = f["container/t"][()], f["container/x"][()], f["container/y"][()]
        g = f["snapshots"][sorted(f["snapshots"], key=lambda n: f["snapshots"][n].attrs["time"])[-1]]
        i = int(np.argmin(abs(t - g.attrs["time"])))
        p, r = g["position"][()], g["half_axes"][()][:, 0]
    w = r ** 3 / (r ** 3).sum()  # one density: mass fractions
    s = json.load(open(os.path.join(out, "summary.json")))
    m = s["container"]["mass"]
    fill = float(np.sum(1600.0 * 4.0 / 3.0 * math.pi * r ** 3))  # the density of scenarios/critical_angle.toml
    lever = fill * ((w * p[:, 0]).sum() - x[i])
    com = (m * x[i] + fill * (w * p[:, 0]).sum()) / (m + fill)
    contact = x[i] - R * math.sin(math.radians(theta))
    c = centroid(p, r, (x[i], y[i]))
    return {"offset": com - contact, "lever": lever / (m + fill), "tilt": math.degrees(math.atan2(-c[0], -c[1]))}


def bisect(test, lo, hi, runs):
    """(lo, hi): the highest angle that held and the lowest that rolled, or (None, None)."""
    a, b = test(lo), test(hi)
    runs += [a, b]
    if a["rolls"] or not b["rolls"]:
        return None, None
    for _ in range(BISECTIONS):
        mid = 0.5 * (lo + hi)
        r = test(mid)
        runs.append(r)
        if r["rolls"]:
            hi = mid
        else:
            lo = mid
    return lo, hi


def critical_angle(count, beta):
    """Brackets theta_c around the prediction, then bisects it, released and pre-tilted."""
    first = incline(count, 5.0)
    m, d = first["fill_mass"], first["d"]
    predicted = math.degrees(math.asin(m / (M + m) * d / R * math.sin(math.radians(beta))))
    runs = [first]
    lo, hi = bisect(lambda t: incline(count, t), 0.6 * predicted, 1.4 * predicted, runs)
    tilted = []
    tlo, thi = bisect(lambda t: pretilted_incline(count, t, m, d), 0.7 * predicted, 1.4 * predicted, tilted)
    return predicted, lo, hi, m, d, runs, tlo, thi, tilted


def main():
    os.makedirs(WORK, exist_ok=True)
    os.makedirs(REPORT, exist_ok=True)
    with cf.ThreadPoolExecutor(max_workers=2) as pool:
        drums = dict(zip(COUNTS, pool.map(
            lambda n: repose_angle(run("repose_drum.toml", os.path.join(WORK, "drum_n%d" % n), {"particles.count": n})),
            COUNTS)))
        results = dict(zip(COUNTS, pool.map(lambda n: critical_angle(n, drums[n][0]), COUNTS)))
    lines = ["# The critical angle of a partly filled container (Wibowo et al. 2014)", "",
             "Generated by `validation/critical_angle.py`. Container %.0f g, rolling radius %.0f mm, no rolling "
             "resistance; fill: spheres r = 1.4-1.6 mm, mu = 0.7. beta: the bed's tilt in the same cylinder turning "
             "at 1 rad/s (mean +- standard deviation over 1.5-3 s); d: the settled bed's centroid from the axis; "
             "measured theta_c: the bisection's bracket (highest angle that held, lowest that rolled away), released "
             "level and at rest, and pre-tilted to the closed form's equilibrium tilt." % (1e3 * M, 1e3 * R),
             "", "| grains | fill mass [g] | m/(M+m) | d [mm] | beta [deg] | predicted theta_c [deg] | released [deg] | "
             "released / predicted | pre-tilted [deg] | pre-tilted / predicted |", "|---|---|---|---|---|---|---|---|---|---|"]

    def bracket(lo, hi, predicted):
        if lo is None:
            return "not bracketed", "-"
        return "%.2f-%.2f" % (lo, hi), "%.3f" % (0.5 * (lo + hi) / predicted)

    for n in COUNTS:
        beta, beta_sd, _ = drums[n]
        predicted, lo, hi, m, d, runs, tlo, thi, tilted = results[n]
        lines.append("| %d | %.1f | %.3f | %.2f | %.1f +- %.1f | %.2f | %s | %s | %s | %s |" % (
            (n, 1e3 * m, m / (M + m), 1e3 * d, beta, beta_sd, predicted) + bracket(lo, hi, predicted) + bracket(tlo, thi, predicted)))
    lines += ["", "Runs (angle: travelled along the ramp in 1.5 s; pre-tilted: the bed's starting tilt):", ""]
    for n in COUNTS:
        r = results[n]
        lines.append("- %d grains, released: " % n + ", ".join(
            "%.2f deg %s (%.1f mm)" % (x["theta"], "rolls" if x["rolls"] else "holds", 1e3 * x["travelled"])
            for x in sorted(r[5], key=lambda x: x["theta"])))
        lines.append("- %d grains, pre-tilted: " % n + ", ".join(
            "%.2f deg, tilt %.1f deg, %s (%.1f mm%s)" % (
                x["theta"], x["phi"], "rolls" if x["rolls"] else "holds", 1e3 * x["travelled"],
                "" if x["rolls"] else "; at 1.5 s tilt %.1f deg, the centre of mass %.2f mm from over the contact point, "
                "the fill's lever %.2f mm" % (x["balance"]["tilt"], 1e3 * x["balance"]["offset"], 1e3 * abs(x["balance"]["lever"])))
            for x in sorted(r[8], key=lambda x: x["theta"])))
    open(os.path.join(REPORT, "table.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 4))
    for k, n in enumerate(COUNTS):
        predicted, lo, hi, _, _, _, tlo, thi, _ = results[n]
        for (a, b), marker, how in (((lo, hi), "o", "released"), ((tlo, thi), "s", "pre-tilted")):
            if a is not None:
                ax.errorbar([predicted], [0.5 * (a + b)], yerr=[[0.5 * (b - a)]], fmt=marker, color="C%d" % k,
                            capsize=3, label="%d grains, %s" % (n, how))
    top = max(r[0] for r in results.values()) * 1.3
    ax.plot([0, top], [0, top], "k:", label="closed form")
    ax.set_xlabel("predicted critical angle [deg]")
    ax.set_ylabel("measured critical angle [deg]")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(REPORT, "critical_angle.png"), dpi=120)


if __name__ == "__main__":
    sys.exit(main())
