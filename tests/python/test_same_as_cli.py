"""A run from Python is the command line's run: the same run.h5, bit for bit, the same summary
and kinematics.csv, on another thread count; and the Result shows run.h5's arrays as they are."""
import numpy as np

import drumroll
from conftest import QUICK, TINY, assert_same_run, datasets, summary


def test_python_run_equals_the_command_line_bit_for_bit(cli_run, tmp_path):
    s = drumroll.Scenario.load(QUICK, set=TINY)
    r = drumroll.run(s, out=tmp_path / "py", threads=2)
    assert r.status == "completed"
    assert_same_run(cli_run, r.dir)


def test_result_arrays_are_run_h5s(cli_run):
    r = drumroll.open(cli_run)
    raw = datasets(cli_run)
    assert r.status == "completed" and r.summary == summary(cli_run)
    assert set(r.series) == {k.split("/")[1] for k in raw if k.startswith("series/")}
    for name, column in r.series.items():
        assert isinstance(column, np.ndarray) and column.dtype == np.float64
        assert column.tobytes() == raw["series/" + name].tobytes()
    assert r.container["x"].tobytes() == raw["container/x"].tobytes()
    assert len(r.container["t"]) == r.summary["steps"] + 1  # every step and t = 0
    assert len(r.snapshots) == 4  # t = 0, 0.1, 0.2, 0.3
    np.testing.assert_allclose(r.snapshots.times, [0, 0.1, 0.2, 0.3], atol=1e-4)
    nearest = [r.snapshots.at(t).name[-1] for t in (-1, 0.04, 0.11, 0.19, 5)]
    assert nearest == ["0", "0", "1", "2", "3"]  # the snapshot nearest in time
    snap = r.snapshots.at(0.19)
    assert snap.name == "/snapshots/000002" and snap.count == 150
    assert snap["position"].shape == (150, 3) and snap["speed"].shape == (150,)
    assert snap["position"].tobytes() == raw["snapshots/000002/position"].tobytes()
    assert r.snapshots[-1].time == r.snapshots.times[-1]
    assert r.final["velocity"].tobytes() == raw["final/velocity"].tobytes()
    frame = r.series_frame()
    assert frame.index.name == "t" and np.array_equal(frame.index.to_numpy(), r.series["t"])
    assert np.array_equal(frame["container_x"].to_numpy(), r.series["container_x"])
