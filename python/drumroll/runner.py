"""drumroll.run: a scenario run in this process by the C++ library (run_scenario, the same code
as `drumroll run`), with the GIL released while it steps."""
import os

from . import _core
from .errors import RunInterrupted
from .results import Result
from .scenario import Scenario


def run(scenario, out=None, *, threads=None, progress=None, progress_every=1.0, resume=False,
        accept_other_build=False, quiet=True, flush_seconds=5.0):
    """Run a scenario; returns its `Result` (summary, series, container, snapshots, final).

    Parameters
    ----------
    scenario : Scenario or path
        A `Scenario` (``Scenario.load(path, set={...})``), or a scenario file's path.
    out : path, optional
        Output folder (default: the scenario's [output] dir, else out/<scenario name>). It
        receives run.h5, run.xdmf, summary.json, kinematics.csv and checkpoint.h5, exactly as
        `drumroll run --out` writes them.
    threads : int, optional
        OpenMP threads (default: all cores). The results do not depend on it, bit for bit; the
        process's thread setting is restored afterwards.
    progress : callable, optional
        ``progress(p)`` is called about every ``progress_every`` seconds of wall time (0: every
        64 steps) with a `drumroll.Progress`: ``p.t`` and ``p.t_end`` [s] simulated, ``p.step``,
        ``p.total_steps``, ``p.fraction``, ``p.particles``, and ``p.settling`` while the bed settles
        before t = 0. It runs with the GIL held while the run waits. An exception it raises ends
        the run cleanly (a checkpoint is written if the time loop had begun) and is then raised
        from here.
    resume : bool
        Continue the run in ``out`` from its checkpoint.h5 (``drumroll run --resume out``): the
        same scenario and overrides, but simulation.t_end and [output] may change. A resumed run
        ends bit for bit where an uninterrupted one ends.
    accept_other_build : bool
        With ``resume``: continue a checkpoint written by another build (the result may then
        differ from an uninterrupted run).
    quiet : bool
        False prints the command line's lines (set-up, progress, the summary) on stderr.
    flush_seconds : float
        run.h5 reaches the operating system at least this often [s of wall time], so
        `drumroll.open` from another process sees the run that recently.

    Returns
    -------
    Result
        ``status`` is "completed" (t_end reached), "stopped" (the container stopped, or rolled
        off the floor: see ``message``) or "unstable" (numerical trouble: ``message`` says why).

    Raises
    ------
    drumroll.RunInterrupted
        Ctrl-C (a KeyboardInterrupt, which it is): the run ended cleanly with a checkpoint, as
        SIGINT ends the command line's; ``.result`` is the interrupted run's Result, and
        ``run(scenario, out=..., resume=True)`` continues it. Other signals keep Python's
        behaviour (SIGTERM ends the process without a checkpoint, unless a Python handler
        raises an exception for it, which then ends the run as Ctrl-C does).
    drumroll.InputError
        Bad input (a ValueError): the message names the file, the key and the value.
    drumroll.CheckpointError
        ``resume`` with a checkpoint that is missing, corrupt, or of another scenario or build.
    drumroll.WriteError
        An output could not be written (an OSError): the run stopped there.
    """
    if not isinstance(scenario, Scenario):
        scenario = Scenario.load(scenario)
    if resume and out is None:
        raise ValueError("resume=True needs out=, the folder of the run to continue")
    folder = os.fspath(out) if out is not None else ""
    r = _core.run(scenario._core, folder, bool(resume), threads or 0, bool(quiet), bool(accept_other_build),
                  progress, float(progress_every), float(flush_seconds))
    error = r["error"]
    if r["status"] != "interrupted" and error is None:
        return Result(r["out_dir"], r["status"], r["message"])
    written = os.path.exists(os.path.join(r["out_dir"], "run.h5"))
    result = Result(r["out_dir"], r["status"], r["message"]) if written else None
    resumable = os.path.exists(os.path.join(r["out_dir"], "checkpoint.h5"))
    where = f"; resume with drumroll.run(..., out={r['out_dir']!r}, resume=True)" if resumable else ""
    if error is None or isinstance(error, KeyboardInterrupt):
        raise RunInterrupted(f"{r['message']}{where}", result) from error
    # The progress callback's own exception, raised after the clean stop it caused.
    error.add_note(f"drumroll: the run stopped cleanly: {r['message']}{where}")
    raise error
