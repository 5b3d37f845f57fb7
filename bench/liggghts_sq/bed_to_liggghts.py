#!/usr/bin/env python3
"""Writes a drumroll settled bed of super-quadrics as LIGGGHTS input lines (bed.in): one
`create_atoms 1 single` per grain, then `set atom` with its half axes, blockiness (both
exponents n), density and orientation (quat_direct w x y z, body to space as in drumroll).
Prints the pair's effective mass of two grains and the gamma_n that gives restitution E
with stiffness K for it (LIGGGHTS's hooke/stiffness multiplies gamma_n by that mass).

    /usr/bin/python3 bed_to_liggghts.py BED.h5 bed.in K E
"""
import math
import sys

import h5py
import numpy as np


def main(bed, out, k, e):
    with h5py.File(bed, "r") as f:
        p = {name: f["particles"][name][()] for name in f["particles"]}
    if np.any(p["shape"] != 1):
        sys.exit(bed + ": not a bed of super-quadrics only")
    n = len(p["mass"])
    with open(out, "w") as o:
        for x in p["position"]:
            o.write("create_atoms 1 single %.10g %.10g %.10g units box\n" % tuple(x))
        for i in range(n):
            a, b, c = p["half_axes"][i]
            w, x, y, z = p["orientation"][i]
            o.write("set atom %d shape %.10g %.10g %.10g blockiness %.10g %.10g density %.10g quat_direct %.12g %.12g %.12g %.12g\n" % (
                i + 1, a, b, c, p["blockiness"][i], p["blockiness"][i], p["mass"][i] / volume(a, b, c, p["blockiness"][i]), w, x, y, z))
    m = p["mass"]
    if m.max() - m.min() > 1e-9 * m.max():
        print("warning: grains of different masses: gamma_n below is for the mean mass", file=sys.stderr)
    m_eff = 0.5 * float(np.mean(m))
    ln_e = math.log(e)
    zeta = -ln_e / math.sqrt(math.pi ** 2 + ln_e ** 2)
    print("%d %.6g %.6g" % (n, m_eff, 2 * zeta * math.sqrt(k / m_eff)))


def volume(a, b, c, n):
    """Volume of |x/a|^n + |y/b|^n + |z/c|^n <= 1."""
    g = math.gamma
    return 8 * a * b * c * g(1 + 1 / n) ** 3 / g(1 + 3 / n)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]))
