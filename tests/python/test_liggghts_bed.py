"""bench/liggghts_sq/bed_to_liggghts.py, which hands drumroll's settled bed to LIGGGHTS for the
super-quadric anchor: the volume it divides the mass by, the gamma_n it prints for a
restitution, and the commands it writes."""
import importlib.util
import math

import h5py
import numpy as np
import pytest

from conftest import SOURCE_DIR

spec = importlib.util.spec_from_file_location("bed_to_liggghts", SOURCE_DIR / "bench" / "liggghts_sq" / "bed_to_liggghts.py")
bed_to_liggghts = importlib.util.module_from_spec(spec)
spec.loader.exec_module(bed_to_liggghts)


def write_bed(path, half_axes, blockiness, mass, shape=1):
    n = len(mass)
    with h5py.File(path, "w") as f:
        g = f.create_group("particles")
        g["position"] = np.arange(3 * n, dtype=float).reshape(n, 3) * 1e-3
        g["orientation"] = np.tile([0.5, 0.5, -0.5, 0.5], (n, 1))
        g["half_axes"] = np.array(half_axes, dtype=float)
        g["blockiness"] = np.array(blockiness, dtype=float)
        g["mass"] = np.array(mass, dtype=float)
        g["shape"] = np.full(n, float(shape))


def test_volume_is_the_ellipsoid_at_n_2_and_tends_to_the_box():
    assert bed_to_liggghts.volume(1e-3, 2e-3, 3e-3, 2.0) == pytest.approx(4 / 3 * math.pi * 6e-9, rel=1e-12)
    assert bed_to_liggghts.volume(1.0, 1.0, 1.0, 400.0) == pytest.approx(8.0, rel=1e-2)


def test_gamma_n_gives_the_restitution_of_a_linear_spring_dashpot(tmp_path, capsys):
    # Two equal grains: x'' + gamma x' + (k / m_eff) x = 0, whose restitution is
    # exp(-zeta pi / sqrt(1 - zeta^2)) with zeta = gamma / (2 sqrt(k / m_eff)).
    bed = tmp_path / "bed.h5"
    write_bed(bed, [[6e-4, 5e-4, 5e-4]] * 2, [3.5, 3.5], [1.7e-6, 1.7e-6])
    bed_to_liggghts.main(str(bed), str(tmp_path / "bed.in"), 600.0, 0.75)
    n, m_eff, gamma = capsys.readouterr().out.split()
    assert int(n) == 2 and float(m_eff) == pytest.approx(0.85e-6, rel=1e-5)
    zeta = float(gamma) / (2 * math.sqrt(600.0 / float(m_eff)))
    assert math.exp(-zeta * math.pi / math.sqrt(1 - zeta ** 2)) == pytest.approx(0.75, rel=1e-5)


def test_the_commands_carry_each_grain_and_recover_its_density(tmp_path, capsys):
    bed = tmp_path / "bed.h5"
    a, n = [6e-4, 5.4e-4, 5e-4], 3.5
    write_bed(bed, [a, a], [n, n], [1600.0 * bed_to_liggghts.volume(*a, n)] * 2)
    bed_to_liggghts.main(str(bed), str(tmp_path / "bed.in"), 600.0, 0.75)
    lines = (tmp_path / "bed.in").read_text().splitlines()
    assert lines[1] == "create_atoms 1 single 0.003 0.004 0.005 units box"
    assert lines[3].split() == ["set", "atom", "2", "shape", "0.0006", "0.00054", "0.0005", "blockiness", "3.5", "3.5",
                                "density", "1600", "quat_direct", "0.5", "0.5", "-0.5", "0.5"]


def test_a_bed_with_spheres_is_refused(tmp_path):
    bed = tmp_path / "bed.h5"
    write_bed(bed, [[6e-4, 6e-4, 6e-4]], [2.0], [1e-6], shape=0)
    with pytest.raises(SystemExit, match="super-quadrics only"):
        bed_to_liggghts.main(str(bed), str(tmp_path / "bed.in"), 600.0, 0.75)
