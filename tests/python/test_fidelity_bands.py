"""validation/fidelity_bands.py keeps each finished case of a sweep as three small files beside
its folder, and makes the table from them once the folder is gone (case folders are not
committed; a long sweep finishes over several clones)."""
import importlib.util
import json
import shutil
import sys

import h5py
import numpy as np
import pytest

from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "validation"))
spec = importlib.util.spec_from_file_location("fidelity_bands", SOURCE_DIR / "validation" / "fidelity_bands.py")
fidelity_bands = importlib.util.module_from_spec(spec)
spec.loader.exec_module(fidelity_bands)


def finished_case(root, name, level, seed, distance, dissipated, wall_s=60.0):
    """A case folder as the sweep leaves it: result.json, summary.json, run.h5 with a series whose
    dissipation power peaks at 0.35 s."""
    case = root / name
    case.mkdir()
    params = {"simulation.fidelity": "'%s'" % level, "particles.seed": str(seed)}
    (case / "case.json").write_text(json.dumps({"case": 0, "overrides": params}))
    (case / "result.json").write_text(json.dumps({"name": name, "status": "completed", "parameters": params}))
    summary = {"container": {"final_x": distance}, "stopping_distance_m": distance, "stop_time_s": 0.8,
               "energy": {"dissipated_total": dissipated, "tangential_share": 0.75},
               "particles": 100, "steps": 1000, "settling": {"steps": 200}, "total_wall_time_s": wall_s}
    (case / "summary.json").write_text(json.dumps(summary))
    t = np.linspace(0, 1, 1001)
    with h5py.File(case / "run.h5", "w") as f:
        f["series/t"] = t
        f["series/dissipation_power_normal"] = np.exp(-((t - 0.35) / 0.02) ** 2)
        f["series/dissipation_power_tangential"] = np.zeros_like(t)
        f.create_group("snapshots")  # no snapshot: the sweep sets snapshot_every = 0
        f["container/x"] = t  # what the kept series leaves out


def running_case(root, name, level, seed):
    case = root / name
    case.mkdir()
    (case / "case.json").write_text(json.dumps({"case": 0, "overrides": {
        "simulation.fidelity": "'%s'" % level, "particles.seed": str(seed)}}))
    (case / "checkpoint.h5").write_bytes(b"")


def test_kept_files_hold_the_series_and_stand_in_for_a_removed_folder(tmp_path):
    finished_case(tmp_path, "case_0000", "draft", 1, 0.21, 0.15)
    fidelity_bands.keep(str(tmp_path))
    with h5py.File(tmp_path / "case_0000_series.h5", "r") as f:
        assert sorted(f) == ["series"]  # not the container trace
        assert f["series/t"].shape == (1001,)
    for kept in ("result", "summary"):
        assert (tmp_path / ("case_0000_%s.json" % kept)).exists()
    direct = fidelity_bands.metrics(str(tmp_path), "case_0000")
    shutil.rmtree(tmp_path / "case_0000")
    kept = fidelity_bands.metrics(str(tmp_path), "case_0000")
    assert kept == direct
    assert kept["event_1"] == pytest.approx(350, abs=1)
    assert kept["particle_steps"] == 100 * 1200


def test_the_table_comes_from_kept_cases_and_lists_the_unfinished(tmp_path):
    finished_case(tmp_path, "case_0000", "draft", 1, 0.22, 0.15)
    finished_case(tmp_path, "case_0001", "publication", 1, 0.20, 0.14)
    fidelity_bands.keep(str(tmp_path))
    for name in ("case_0000", "case_0001"):
        shutil.rmtree(tmp_path / name)
    running_case(tmp_path, "case_0002", "publication", 2)
    fidelity_bands.main(str(tmp_path))
    bands = json.loads((tmp_path / "bands.json").read_text())
    assert bands["levels"]["draft"]["expected_error"]["distance"]["mean"] == pytest.approx(10.0)
    assert bands["levels"]["draft"]["expected_error"]["dissipated"]["mean"] == pytest.approx(100 * (0.15 / 0.14 - 1))
    assert bands["missing"] == ["case_0002 (publication, seed 2: not finished)"]
    # one publication seed: its own scatter is not measured (null), never a zero band
    assert bands["levels"]["publication"]["expected_error"]["distance"]["worst"] is None
    assert (tmp_path / "pareto.png").exists()


def test_without_a_finished_publication_case_it_says_so(tmp_path):
    finished_case(tmp_path, "case_0000", "draft", 1, 0.22, 0.15)
    with pytest.raises(SystemExit, match="no publication case"):
        fidelity_bands.main(str(tmp_path))
    assert (tmp_path / "case_0000_series.h5").exists()  # kept all the same


def test_the_cost_in_wall_time_is_the_mean_and_the_fastest_seed(tmp_path):
    # A seed run beside other work takes longer: the table gives the fastest seed beside the mean.
    finished_case(tmp_path, "case_0000", "design", 1, 0.20, 0.14, wall_s=60.0)
    finished_case(tmp_path, "case_0001", "design", 2, 0.20, 0.14, wall_s=180.0)
    finished_case(tmp_path, "case_0002", "publication", 1, 0.20, 0.14)
    fidelity_bands.main(str(tmp_path))
    design = json.loads((tmp_path / "bands.json").read_text())["levels"]["design"]
    assert design["wall_s"] == pytest.approx(120.0)
    assert design["wall_s_fastest"] == pytest.approx(60.0)
    row = [l for l in (tmp_path / "bands.md").read_text().splitlines() if l.startswith("| design |")][0]
    assert row.endswith("| 2.0 (1.0) |")
