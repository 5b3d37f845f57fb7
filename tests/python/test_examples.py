"""The examples and the ported validation scripts run on results the module reads: the
stopping curve and the fill table of a tiny fill x friction sweep, and the calibration of the
ramp angle against a stop time (a loose tolerance: three or four runs of about a second)."""
import os
import re
import subprocess
import sys

import drumroll
from conftest import BINARY, QUICK, SOURCE_DIR

SWEEP = """[sweep]
base = "{base}"
out = "{out}"
[set]
"particles.settle_time" = 0.15
"simulation.t_end" = 0.2
"output.snapshot_every" = 0.0
[vary]
"particles.count" = [60, 120]
"contact.friction" = [0.3, 0.7]
"""


def script(path, *args):
    env = dict(os.environ)
    return subprocess.run([sys.executable, str(SOURCE_DIR / path), *map(str, args)], capture_output=True, text=True,
                          check=True, env=env)


def test_the_stopping_curve_and_the_fill_table_of_a_sweep(tmp_path):
    out = tmp_path / "sweep"
    spec = tmp_path / "fill.toml"
    spec.write_text(SWEEP.format(base=QUICK, out=out))
    subprocess.run([BINARY, "sweep", str(spec)], capture_output=True, check=True)
    sweep = drumroll.open_sweep(out)
    assert len(sweep) == 4 and sweep.parameters == ["contact.friction", "particles.count"]
    assert all(r is not None and r.summary["population"]["count"] == c["particles.count"] for c, r in sweep)
    script("examples/stopping_curve.py", out)
    assert (out / "stopping_curve.png").stat().st_size > 10000
    table = script("validation/fill_table.py", out).stdout.splitlines()
    rows = [l for l in table if re.match(r"\| (60|120) \| 0\.[37] \|", l)]
    assert len(rows) == 4 and all("| 0/1 |" in l for l in rows)  # 0.2 s: none has stopped yet


def test_the_ramp_angle_calibration_meets_its_target(tmp_path):
    p = script("examples/calibrate_ramp_angle.py", "--target", 1.3, "--lo", 11, "--hi", 14, "--xtol", 1,
               "--out", tmp_path, "--threads", 1)
    m = re.search(r"ramp angle ([0-9.]+) deg: at rest at ([0-9.]+) s \(target 1.3 s\), (\d+) runs", p.stdout)
    assert m, p.stdout
    angle, stop = float(m[1]), float(m[2])
    assert 11 < angle < 14 and abs(stop - 1.3) < 0.03
