"""drumroll: a DEM solver for tumbling granular-flow dampers, from Python.

The same C++ library as the `drumroll` command line, in this process::

    import drumroll
    s = drumroll.Scenario.load("scenarios/ramp_release_quick.toml", set={"contact.friction": 0.3})
    print(s.check())                              # grains, step, critical step, cost
    r = drumroll.run(s, out="out/mu03", threads=2)
    r.summary["stop_time_s"]                      # summary.json as a dict [s]
    r.series["t"], r.series["dissipation_power_tangential"]   # NumPy arrays [s], [W]
    r.series_frame()                              # the same as a pandas DataFrame
    r.container["x"]                              # the container at every step [m]
    r.snapshots.at(0.4)["velocity"]               # grains nearest t = 0.4 s, (N, 3) [m/s]
    r.final["position"]                           # grains at the end, (N, 3) [m]
    drumroll.open("out/mu03")                     # a finished or running run's folder

Units are SI throughout (m, s, kg, J, W, rad; angles of scenario keys *_deg in degrees).
Ctrl-C during `run` ends the run cleanly with a checkpoint and raises `RunInterrupted` (a
KeyboardInterrupt); `run(..., resume=True)` continues it bit for bit.
"""
from . import _core
from .errors import CheckpointError, Error, InputError, RunInterrupted, WriteError
from .results import Result, Snapshot, Snapshots, open_run as open  # noqa: A001 (drumroll.open reads a folder)
from .runner import run
from .scenario import Scenario, ScenarioWarning
from .sweeps import Sweep, open_sweep

__version__ = _core.__version__
build = _core.build  # the build identity, as `drumroll --version` prints it and checkpoints record
CheckReport = _core.CheckReport
CheckForecast = _core.CheckForecast
Progress = _core.Progress

__all__ = [
    "CheckForecast", "CheckReport", "CheckpointError", "Error", "InputError", "Progress", "Result",
    "RunInterrupted", "Scenario", "ScenarioWarning", "Snapshot", "Snapshots", "Sweep", "WriteError",
    "build", "open", "open_sweep", "run",
]
