"""A sweep's folder (`drumroll sweep`): its table, sweep.json, and each case's run folder."""
import json
import os

from .results import Result


class Sweep:
    """A sweep's results folder, read-only.

    ``cases`` is sweep.json's table, a list of dicts (one per case: "name", "case", the varied
    keys with their values, "status", "stopping_distance_m", "stop_time_s", "final_x_m", the
    dissipation [J], "wall_time_s", "message"); ``parameters`` the varied keys; ``base`` the base
    scenario. ``result(case)`` opens one case's run folder (a `Result`); iterating gives
    ``(case, Result or None)`` pairs, None for a case whose folder has no run.h5 (it failed
    before writing, or its folder was deleted).
    """

    def __init__(self, sweep_dir):
        self.dir = os.fspath(sweep_dir)
        with open(os.path.join(self.dir, "sweep.json")) as f:
            table = json.load(f)
        self.cases = table["cases"]
        self.parameters = table.get("parameters", [])
        self.base = table.get("base")

    def result(self, case):
        """The `Result` of a case: a row of ``cases``, its name ("case_0003") or its number."""
        if isinstance(case, dict):
            name = case["name"]
        elif isinstance(case, int):
            name = next(c["name"] for c in self.cases if c["case"] == case)
        else:
            name = str(case)
        return Result(os.path.join(self.dir, name))

    def __iter__(self):
        for c in self.cases:
            try:
                yield c, self.result(c)
            except FileNotFoundError:
                yield c, None

    def __len__(self):
        return len(self.cases)

    def frame(self):
        """``cases`` as a pandas DataFrame (needs pandas), one row per case."""
        import pandas as pd
        return pd.DataFrame(self.cases)

    def __repr__(self):
        return f"<drumroll.Sweep {self.dir!r}: {len(self.cases)} cases over {', '.join(self.parameters) or 'nothing'}>"


def open_sweep(sweep_dir):
    """Read a sweep's folder (sweep.json and the case folders) as a `Sweep`."""
    return Sweep(sweep_dir)
