"""Fixtures of the Python module's tests: where the sources and the command line are, a tiny
scene (150 coarse spheres in the quick scene's container, 0.3 s: about a second of wall time),
and its run by the command line, which several tests compare with."""
import json
import os
import subprocess
from pathlib import Path

# Before the module loads OpenMP: the tests share two cores with builds and each other's runs,
# where spinning threads cost several times their work (README, validation/README.md). The
# results do not depend on it.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import h5py  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

SOURCE_DIR = Path(os.environ.get("DRUMROLL_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("DRUMROLL_BINARY", str(SOURCE_DIR / "build" / "drumroll"))
QUICK = str(SOURCE_DIR / "scenarios" / "ramp_release_quick.toml")
# The tiny scene: settled, then 0.3 s of rolling down the ramp with a snapshot every 0.1 s.
TINY = {"particles.count": 150, "particles.settle_time": 0.15, "simulation.t_end": 0.3,
        "output.snapshot_every": 0.1}


def cli_sets(settings):
    """--set arguments for the command line, TOML text as the module writes it."""
    from drumroll._toml import toml_value
    out = []
    for k, v in settings.items():
        out += ["--set", f"{k}={toml_value(v)}"]
    return out


def run_cli(args, check=True):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, check=check)


def datasets(run_dir):
    """Every dataset of run.h5 by path, as float64 arrays."""
    out = {}
    with h5py.File(os.path.join(run_dir, "run.h5"), "r", locking=False) as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return out


def summary(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        return json.load(f)


# The summary's results (not its wall times, throughput, thread count or profile).
RESULT_KEYS = ("status", "message", "steps", "t_end", "dt", "stop_time_s", "stopping_distance_m", "energy",
               "container", "contact_failures", "neighbor_rebuilds", "population", "particles")


def assert_same_run(a, b):
    """Bit for bit: the same datasets of run.h5 with the same bits, the same summary results
    and the same kinematics.csv."""
    da, db = datasets(a), datasets(b)
    assert sorted(da) == sorted(db)
    for path in da:
        x, y = np.asarray(da[path]), np.asarray(db[path])
        assert x.shape == y.shape, path
        assert x.tobytes() == y.tobytes(), f"{path} differs: {np.count_nonzero(x != y)} values"
    sa, sb = summary(a), summary(b)
    for k in RESULT_KEYS:
        assert sa.get(k) == sb.get(k), k
    sa["settling"].pop("wall_time_s"), sb["settling"].pop("wall_time_s")
    assert sa["settling"] == sb["settling"]
    assert Path(a, "kinematics.csv").read_text() == Path(b, "kinematics.csv").read_text()


@pytest.fixture(scope="session")
def cli_run(tmp_path_factory):
    """The tiny scene run by the command line on one thread."""
    out = tmp_path_factory.mktemp("cli") / "run"
    run_cli(["run", QUICK, *cli_sets(TINY), "--out", str(out), "--quiet", "--threads", "1"])
    return str(out)
