#!/usr/bin/python3
"""Tiles a settled bed along the cylinder axis (z): N copies, each shifted by LENGTH, centred on
the origin, for a scene N times as long with the same packing everywhere (the million-grain
benchmark). Every dataset of the bed's particles group is repeated; positions get the shift.

Usage: /usr/bin/python3 bench/tile_bed.py BED.h5 N LENGTH_M OUT.h5
"""
import sys

import h5py
import numpy as np


def main(src, n, length, dst):
    with h5py.File(src, "r") as f, h5py.File(dst, "w") as g:
        p, q = f["particles"], g.create_group("particles")
        for k, v in f.attrs.items():
            g.attrs[k] = v
        for k, v in p.attrs.items():
            q.attrs[k] = v
        for name in p:
            a = p[name][()]
            tiled = np.concatenate([a] * n)
            if name == "position":
                shifts = (np.arange(n) - (n - 1) / 2.0) * length
                tiled[:, 2] += np.repeat(shifts, len(a))
            q.create_dataset(name, data=tiled)
    print("%s: %d x %d grains over %.3f m" % (dst, n, len(a), n * length))


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4])
