#!/usr/bin/env python3
"""Compares the drumroll and LIGGGHTS drums of validation/cross_liggghts/run.sh.

Over the second half of the rotation: mean translational and rotational kinetic energy, the
power the drum puts in (LIGGGHTS: -T_z omega from the grains' torque on the mesh; drumroll: the
rate of the walls' work, and its ledger's dissipation rate) and the dynamic angle of repose (the
slope of the bed's free surface: in 1.5 mm bins across the middle 60 % of the bed's width, the
95th percentile height of the grains within Z_KEEP of the drum's middle (default 0.08 m: away
from the end caps of the 0.2 m drum), fitted with a line; mean over the snapshots). Given the
bed's MASS [kg], also the power from the bed's centroid in both codes: in steady flow the drum's
torque balances the weight's about the axis, so the drum puts in omega M g |x_c| (x_c the
centroid's horizontal offset from the axis; grains of equal mass). Writes table.md and
surface.png into the report folder. bench/sq_anchor.sh uses it for its super-quadric drum slice.

    /usr/bin/python3 validation/cross_liggghts/compare.py validation/report/cross_liggghts OMEGA [Z_KEEP [MASS]]
"""
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def surface_angle(x, y, z, z_keep):
    keep = np.abs(z) < z_keep
    x, y = x[keep], y[keep]
    lo, hi = np.percentile(x, 2), np.percentile(x, 98)
    mid, half = 0.5 * (lo + hi), 0.3 * (hi - lo)
    edges = np.arange(mid - half, mid + half + 1e-12, 1.5e-3)
    xs, ys = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        m = (x >= a) & (x < b)
        if m.sum() >= 5:
            xs.append(0.5 * (a + b))
            ys.append(np.percentile(y[m], 95))
    slope = np.polyfit(xs, ys, 1)[0]
    return float(np.degrees(np.arctan(abs(slope)))), (np.array(xs), np.array(ys))


def block_error(t, v, blocks=5):
    """Standard error of the window mean from the means of `blocks` consecutive blocks (each
    longer than the flow's correlation time, so the block means are nearly independent)."""
    means = [np.mean(b) for b in np.array_split(v, blocks)]
    return float(np.std(means, ddof=1) / np.sqrt(blocks))


def liggghts_frames(path):
    frames = []
    with open(path) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            cols = lines[i + 8].split()[2:]
            data = np.array([[float(v) for v in lines[i + 9 + k].split()] for k in range(n)])
            frames.append((step * 5e-6, {c: data[:, j] for j, c in enumerate(cols)}))
            i += 9 + n
        else:
            i += 1
    return frames


def centroid_power(frames, omega, mass):
    """omega M g |x_c| per frame (x_c: the mean of the grains' x, the axis at x = 0)."""
    return np.array([omega * mass * 9.81 * abs(np.mean(x)) for x in frames])


def main(out, omega, z_keep=0.08, mass=None):
    omega, z_keep = float(omega), float(z_keep)
    lg = np.loadtxt(os.path.join(out, "liggghts", "series.txt"), skiprows=1)
    t_l, ket_l, ker_l, tq_l = lg.T
    t_end = t_l[-1]
    win_l = t_l >= 0.5 * t_end
    with h5py.File(os.path.join(out, "drumroll", "run.h5"), "r") as f:
        s = {k: f["series"][k][()] for k in f["series"]}
        snaps = [(float(f["snapshots"][n].attrs["time"]), f["snapshots"][n]["position"][()]) for n in sorted(f["snapshots"])]
    t_d = s["t"]
    win_d = t_d >= 0.5 * t_end
    ker_d = s["kinetic_energy_rotational"]
    ket_d = s["kinetic_energy"] - ker_d
    # Power in: slope of the cumulative wall work over the window (the sampled series is exact
    # for it, no differencing noise); dissipation: slope of the cumulative losses likewise.
    p_in_d = np.polyfit(t_d[win_d], s["work_walls"][win_d], 1)[0]
    lost = s["dissipated_normal"] + s["dissipated_tangential"]
    p_loss_d = np.polyfit(t_d[win_d], lost[win_d], 1)[0]
    p_in_l = float(np.mean(-tq_l[win_l] * omega))

    ang_d = [surface_angle(p[:, 0], p[:, 1], p[:, 2], z_keep) for t, p in snaps if t >= 0.5 * t_end]
    frames = liggghts_frames(os.path.join(out, "liggghts", "dump.positions"))
    ang_l = [surface_angle(fr["x"], fr["y"], fr["z"], z_keep) for t, fr in frames if t >= 0.5 * t_end - 1e-9]

    slope_error = lambda t, c: block_error(t, np.gradient(c, t))
    centroid_rows = []
    if mass is not None:
        pc_d = centroid_power([p[:, 0] for t, p in snaps if t >= 0.5 * t_end], omega, float(mass))
        pc_l = centroid_power([fr["x"] for t, fr in frames if t >= 0.5 * t_end - 1e-9], omega, float(mass))
        centroid_rows = [("power from the bed's centroid, omega M g x_c [W]", np.mean(pc_d), np.mean(pc_l),
                          np.std(pc_d, ddof=1) / np.sqrt(len(pc_d)), np.std(pc_l, ddof=1) / np.sqrt(len(pc_l)))]
    rows = [  # name, drumroll, LIGGGHTS, their standard errors
        ("mean translational kinetic energy [J]", np.mean(ket_d[win_d]), np.mean(ket_l[win_l]),
         block_error(t_d[win_d], ket_d[win_d]), block_error(t_l[win_l], ket_l[win_l])),
        ("mean rotational kinetic energy [J]", np.mean(ker_d[win_d]), np.mean(ker_l[win_l]),
         block_error(t_d[win_d], ker_d[win_d]), block_error(t_l[win_l], ker_l[win_l])),
        ("power put in by the drum [W]", p_in_d, p_in_l,
         slope_error(t_d[win_d], s["work_walls"][win_d]), block_error(t_l[win_l], -tq_l[win_l] * omega)),
        ("dissipation rate (drumroll ledger) [W]", p_loss_d, float("nan"), slope_error(t_d[win_d], lost[win_d]), float("nan")),
        *centroid_rows,
        ("dynamic angle of repose [deg]", np.mean([a for a, _ in ang_d]), np.mean([a for a, _ in ang_l]),
         np.std([a for a, _ in ang_d], ddof=1) / np.sqrt(len(ang_d)), np.std([a for a, _ in ang_l], ddof=1) / np.sqrt(len(ang_l))),
    ]
    lines = ["Averages over t = %.2f-%.2f s of rotation at %g rad/s (%d drumroll, %d LIGGGHTS snapshots for the angle); "
             "+- the standard error of the mean (5 blocks; snapshots for the angle)." % (
                 0.5 * t_end, t_end, omega, len(ang_d), len(ang_l)), "",
             "| quantity | drumroll | LIGGGHTS | drumroll / LIGGGHTS - 1 | difference / combined error |", "|---|---|---|---|---|"]
    for name, d, l, ed, el in rows:
        has_l = np.isfinite(l)
        rel = "%+.1f %%" % (100 * (d / l - 1)) if has_l and l != 0 else "-"
        sig = "%.1f" % (abs(d - l) / np.hypot(ed, el)) if has_l else "-"
        lines.append("| %s | %.4g +- %.2g | %s | %s | %s |" % (name, d, ed, "%.4g +- %.2g" % (l, el) if has_l else "-", rel, sig))
    text = "\n".join(lines) + "\n"
    open(os.path.join(out, "table.md"), "w").write(text)
    print(text)

    fig, ax = plt.subplots(1, 2, figsize=(9, 4))
    ax[0].plot(t_d, ket_d + ker_d, label="drumroll")
    ax[0].plot(t_l, ket_l + ker_l, label="LIGGGHTS")
    ax[0].set_xlabel("t [s]"), ax[0].set_ylabel("kinetic energy [J]"), ax[0].legend()
    (xs, ys), (xl, yl) = ang_d[-1][1], ang_l[-1][1]
    ax[1].plot(1e3 * xs, 1e3 * ys, "o-", label="drumroll %.1f deg" % ang_d[-1][0])
    ax[1].plot(1e3 * xl, 1e3 * yl, "s-", label="LIGGGHTS %.1f deg" % ang_l[-1][0])
    ax[1].set_xlabel("x [mm]"), ax[1].set_ylabel("surface height [mm]"), ax[1].legend()
    ax[1].set_title("free surface, last snapshot", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "surface.png"), dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:5])
