"""A run's folder read back as NumPy arrays: summary.json, and run.h5's /series, /container,
/snapshots and /final (what src/io/run_output.cpp writes; README "Outputs").

run.h5 is read with h5py, never held open between reads, and opened without HDF5's file locking:
the writing run holds an exclusive lock on it, which a locking reader would wait on or fail
against, and a locking reader would in turn make a resumed run fail to reopen the file. The
writer is not in HDF5's SWMR mode (it adds a group per snapshot, which SWMR forbids), so a read
of a running run's file sees it as of the writer's last flush (every snapshot and checkpoint, at
least every 5 s of wall time) and may meet a flush half done: such a read is retried, and the
series' columns, flushed one after another, are cut to their common length.
"""
import bisect
import json
import os
import time
from collections.abc import Mapping, Sequence

import h5py
import numpy as np

# A read that meets the writer mid-flush fails (a truncated B-tree, a group not yet linked);
# a flush takes milliseconds, so a few tries a tenth of a second apart get past it.
_READ_TRIES = 5
_READ_PAUSE_S = 0.1


def _read_h5(path, read):
    """read(h5py.File) on run.h5 opened read-only without locking, retried past a writer's flush."""
    for attempt in range(_READ_TRIES):
        try:
            with h5py.File(path, "r", locking=False) as f:
                return read(f)
        except (OSError, KeyError, RuntimeError):
            if attempt == _READ_TRIES - 1 or not os.path.exists(path):
                raise
            time.sleep(_READ_PAUSE_S)


def _table(group):
    """A group of equal-length 1-D datasets (/series, /container) as a dict of float64 arrays,
    cut to the shortest column: a running writer flushes the columns one after another."""
    columns = {name: np.asarray(ds[()], dtype=np.float64).reshape(-1) for name, ds in group.items()}
    n = min((len(c) for c in columns.values()), default=0)
    return {name: c[:n] for name, c in columns.items()}


def _frame(table, what):
    try:
        import pandas as pd
    except ImportError as e:  # pandas is optional: the arrays need only NumPy
        raise ImportError(f"{what} needs pandas (Debian: python3-pandas); the arrays are in .series / .container") from e
    return pd.DataFrame(table).set_index("t")


class Snapshot(Mapping):
    """The grains at one time: a read-only mapping of field name to NumPy array, rows in the
    grains' creation order (their id). Fields (SI units):

    position, velocity, angular_velocity (N, 3) [m, m/s, rad/s]; orientation (N, 4) unit
    quaternion (w, x, y, z); speed (N,) [m/s]; half_axes (N, 3) [m] (a sphere: its radius three
    times); blockiness (N,) super-quadric exponent n (2 for a sphere); shape (N,) 0 sphere,
    1 super-quadric; dissipation_rate_normal, dissipation_rate_tangential (N,) [W], each grain's
    mean loss rate over the last complete series interval.

    `time` is the simulated time [s]; `name` its group in run.h5 ("/snapshots/000003", "/final").
    """

    def __init__(self, name, time, fields):
        self.name, self.time, self._fields = name, time, fields

    def __getitem__(self, key):
        return self._fields[key]

    def __iter__(self):
        return iter(self._fields)

    def __len__(self):
        return len(self._fields)

    @property
    def count(self):
        """The number of grains."""
        return len(self._fields["speed"]) if "speed" in self._fields else 0

    def __repr__(self):
        return f"<drumroll.Snapshot {self.name} t = {self.time:.6g} s, {self.count} grains>"


def _snapshot(group, name):
    fields = {}
    for key, ds in group.items():
        a = np.asarray(ds[()], dtype=np.float64)
        fields[key] = a.reshape(-1) if a.ndim == 2 and a.shape[1] == 1 else a
    return Snapshot(name, float(group.attrs["time"]), fields)


class Snapshots(Sequence):
    """The run's snapshots (every output.snapshot_every), read lazily: indexing reads one
    snapshot from run.h5 (`snapshots[3]`, `snapshots[-1]`; a slice gives a list), `at(t)` the one
    nearest a simulated time, `times` all their times [s] without reading any grains."""

    def __init__(self, h5_path):
        self._path = h5_path
        names_times = _read_h5(h5_path, lambda f: [(n, float(g.attrs["time"])) for n, g in f["snapshots"].items()]
                               if "snapshots" in f else [])
        names_times.sort()
        self._names = [n for n, _ in names_times]
        self.times = np.array([t for _, t in names_times], dtype=np.float64)

    def __len__(self):
        return len(self._names)

    @property
    def names(self):
        """The snapshots' groups in run.h5, in order ("/snapshots/000000", ...)."""
        return ["/snapshots/" + n for n in self._names]

    def __getitem__(self, index):
        if isinstance(index, slice):
            return [self[i] for i in range(*index.indices(len(self)))]
        i = int(index)
        if i < 0:
            i += len(self)
        if not 0 <= i < len(self):
            raise IndexError(f"snapshot {index} of {len(self)} in {self._path}")
        name = "/snapshots/" + self._names[i]
        return _read_h5(self._path, lambda f: _snapshot(f[name], name))

    def at(self, t):
        """The snapshot nearest simulated time `t` [s] (the earlier one of two equally near)."""
        if len(self) == 0:
            raise IndexError(f"{self._path} has no snapshots (output.snapshot_every = 0 writes only /final)")
        k = bisect.bisect_left(self.times, t)
        if k == len(self) or (k > 0 and t - self.times[k - 1] <= self.times[k] - t):
            k -= 1
        return self[k]

    def __repr__(self):
        span = f", t = {self.times[0]:.6g} .. {self.times[-1]:.6g} s" if len(self) else ""
        return f"<drumroll.Snapshots {len(self)}{span}>"


class Result:
    """A run's results folder: what `drumroll.run` returns and `drumroll.open` reads.

    Attributes (read from the folder on first use, then kept; open the folder again for rows a
    running run has written since):

    - ``dir``: the folder.
    - ``status``: "completed", "stopped" (the container stopped, or rolled off the floor),
      "unstable", "interrupted", or None while summary.json is not yet written (a run in
      progress, or one killed before its end; a resumed run in progress shows the status its
      previous part ended with).
    - ``message``: why the run ended (summary.json), "" if unknown.
    - ``summary``: summary.json as a dict (SI units: keys end in _s, _m; see README "Outputs"),
      or None before it is written.
    - ``series``: dict of 1-D float64 arrays sampled every output.series_every: t [s], energies
      [J], dissipated_* [J], dissipation_power_* [W], contacts, balance error and, for container
      runs, container_x/_y [m], container_vx/_vy [m/s], container_omega [rad/s] and its energies.
    - ``container``: dict of 1-D arrays at every step: t [s], x, y [m] (axis position), angle
      [rad], vx, vy [m/s], omega [rad/s]; None for a run without a container.
    - ``snapshots``: `Snapshots`, lazy, by index or time (``.at(t)``).
    - ``final``: the grains at the end (`Snapshot`), None until the run has ended.
    - ``attributes``: run.h5's attributes (scenario, scenario_file, drumroll_version, build).
    """

    def __init__(self, run_dir, status=None, message=None):
        self.dir = os.fspath(run_dir)
        self.h5_path = os.path.join(self.dir, "run.h5")
        if not os.path.exists(self.h5_path):
            raise FileNotFoundError(f"{self.h5_path}: no such file (a run writes it once its bed has settled)")
        self._status, self._message = status, message
        self._cache = {}

    def _cached(self, key, load):
        if key not in self._cache:
            self._cache[key] = load()
        return self._cache[key]

    @property
    def summary(self):
        def load():
            path = os.path.join(self.dir, "summary.json")
            if not os.path.exists(path):
                return None
            with open(path) as f:  # written to a temporary file and renamed: never half there
                return json.load(f)
        return self._cached("summary", load)

    @property
    def status(self):
        if self._status is not None:
            return self._status
        return None if self.summary is None else self.summary.get("status")

    @property
    def message(self):
        if self._message is not None:
            return self._message
        return "" if self.summary is None else self.summary.get("message", "")

    @property
    def series(self):
        return self._cached("series", lambda: _read_h5(self.h5_path, lambda f: _table(f["series"])))

    @property
    def container(self):
        return self._cached("container", lambda: _read_h5(
            self.h5_path, lambda f: _table(f["container"]) if "container" in f else None))

    @property
    def snapshots(self):
        return self._cached("snapshots", lambda: Snapshots(self.h5_path))

    @property
    def final(self):
        return self._cached("final", lambda: _read_h5(
            self.h5_path, lambda f: _snapshot(f["final"], "/final") if "final" in f else None))

    @property
    def attributes(self):
        return self._cached("attributes", lambda: _read_h5(
            self.h5_path, lambda f: {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}))

    def series_frame(self):
        """`series` as a pandas DataFrame indexed by t [s] (needs pandas)."""
        return _frame(self.series, "series_frame()")

    def container_frame(self):
        """`container` as a pandas DataFrame indexed by t [s] (needs pandas); None without a container."""
        return None if self.container is None else _frame(self.container, "container_frame()")

    def __repr__(self):
        return f"<drumroll.Result {self.dir!r} status={self.status!r}>"


def open_run(run_dir):
    """Read a run's results folder: finished, interrupted, or still being written by a run in
    another process (read-only, without locking: the writer is never blocked, and what it has
    flushed so far is seen). Returns a `Result`; raises FileNotFoundError if the folder has no
    run.h5 yet."""
    return Result(run_dir)
