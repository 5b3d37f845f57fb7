"""drumroll.Scenario: a scenario file read and validated by the C++ library, as `drumroll run`
and `drumroll check` read it."""
import os
import warnings

from . import _core
from ._toml import overrides


class ScenarioWarning(UserWarning):
    """A key given in a scenario but without effect in it (the command line's "warning:" lines)."""


class Scenario:
    """A validated scenario. Build one with `Scenario.load`; pass it to `drumroll.run`.

    Attributes: ``file`` (the path as given), ``name`` (its stem: the default output folder is
    out/<name>), ``set`` (the overrides, a dict), ``t_end`` (simulation.t_end [s]),
    ``warnings`` (keys given but without effect), ``keys`` (every key that decides the simulated
    state, flattened, with its value as TOML text: what a checkpoint is checked against).
    """

    def __init__(self, core, settings):
        self._core = core
        self.set = dict(settings or {})

    @classmethod
    def load(cls, path, set=None):  # noqa: A002 (the command line's --set)
        """Read and validate a scenario file (TOML) with optional overrides.

        ``set`` maps dotted keys to values, as ``--set`` on the command line:
        ``{"contact.friction": 0.3, "motion.mode": "prescribed", "simulation.gravity": [0, -9.81, 0]}``.
        Values are Python numbers, bools, strings, lists or dicts, in the key's unit
        (docs/scenario_reference.md: lengths in m, times in s, angles in degrees for *_deg keys).

        Raises drumroll.InputError (a ValueError) naming the file, the key and the value for
        anything the command line refuses; keys given without effect are warned about
        (ScenarioWarning).
        """
        core = _core.load_scenario(os.fspath(path), overrides(set))
        for w in core.warnings:
            warnings.warn(w, ScenarioWarning, stacklevel=2)
        return cls(core, set)

    def with_set(self, set):  # noqa: A002
        """The same file loaded again with these overrides added to this scenario's."""
        return Scenario.load(self.file, {**self.set, **dict(set)})

    def check(self, *, threads=None, forecast=True, burst_seconds=0.5):
        """Assemble the scene as `drumroll.run` would before its first step, without running it
        or writing anything (`drumroll check`): grains generated or loaded and checked inside
        their walls, the step against the critical step, the container on its track.

        Returns a CheckReport: grains, spheres, superquadrics, fill_mass [kg], container_mass
        [kg], container_inertia [kg m^2], dt and critical_dt [s], fraction_of_critical, steps,
        settle_steps, particle_steps, and with ``forecast`` a CheckForecast from a timed burst of
        ``burst_seconds`` [s] of wall time (steps_per_second, run_seconds [s]). str() of it is
        the command line's text. Raises drumroll.InputError as the run would. The GIL is
        released meanwhile; a Ctrl-C takes effect once it has returned.
        """
        return _core.check(self._core, threads or 0, burst_seconds if forecast else 0.0)

    @property
    def file(self):
        return self._core.file

    @property
    def name(self):
        return self._core.name

    @property
    def t_end(self):
        return self._core.t_end

    @property
    def warnings(self):
        return list(self._core.warnings)

    @property
    def keys(self):
        return dict(self._core.state_keys)

    @property
    def default_out(self):
        """The folder a run writes to without ``out=``: [output] dir, else out/<name>."""
        return self._core.output_dir or os.path.join("out", self.name)

    def __repr__(self):
        extra = f", set={self.set!r}" if self.set else ""
        return f"drumroll.Scenario.load({self.file!r}{extra})"
