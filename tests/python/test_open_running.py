"""drumroll.open reads a run's folder while the command line is still writing it, read-only and
without locking: each read sees a consistent prefix of the run, and the writer is never held up
(it ends normally, its run.h5 complete)."""
import subprocess
import time

import numpy as np

import drumroll
from conftest import BINARY, QUICK, TINY, cli_sets


def test_a_running_runs_folder_reads_without_blocking_the_writer(tmp_path):
    out = tmp_path / "run"
    sets = cli_sets({**TINY, "simulation.t_end": 0.5, "output.snapshot_every": 0.02})
    writer = subprocess.Popen([BINARY, "run", QUICK, *sets, "--out", str(out), "--quiet", "--threads", "1"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    reads_while_running, last_rows = 0, 0
    try:
        while writer.poll() is None:
            if (out / "run.h5").exists():
                r = drumroll.open(out)
                t = r.series["t"]
                assert len({len(c) for c in r.series.values()}) == 1  # columns of one length
                assert len(t) >= last_rows and np.all(np.diff(t) > 0)
                if len(r.snapshots):
                    assert r.snapshots[-1]["position"].shape == (150, 3)
                last_rows = len(t)
                if writer.poll() is None:
                    reads_while_running += 1
            time.sleep(0.02)
    finally:
        _, err = writer.communicate(timeout=60)
    assert writer.returncode == 0, err
    assert reads_while_running >= 3
    done = drumroll.open(out)
    assert done.status == "completed" and done.final is not None
    assert len(done.series["t"]) >= last_rows and len(done.snapshots) == 26
