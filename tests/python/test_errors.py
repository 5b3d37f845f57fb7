"""The library's errors arrive as Python exceptions with the command line's message: the file,
the key and the value."""
import os

import pytest

import drumroll
from conftest import QUICK, TINY, cli_sets, run_cli


def cli_error(args):
    p = run_cli(args, check=False)
    assert p.returncode == 2, p.stderr
    line = next(l for l in p.stderr.splitlines() if l.startswith("drumroll: error: "))
    return line[len("drumroll: error: "):]


def test_a_bad_value_is_an_input_error_naming_file_key_and_value():
    with pytest.raises(drumroll.InputError) as e:
        drumroll.Scenario.load(QUICK, set={"contact.k_n": -5})
    assert isinstance(e.value, ValueError) and isinstance(e.value, drumroll.Error)
    message = str(e.value)
    assert "ramp_release_quick.toml" in message and "contact.k_n" in message and "-5" in message
    assert message == cli_error(["check", QUICK, "--set", "contact.k_n=-5"])


def test_an_unknown_key_is_named():
    with pytest.raises(drumroll.InputError, match="contact.frictoin"):
        drumroll.Scenario.load(QUICK, set={"contact.frictoin": 0.3})


def test_a_scene_refused_before_its_first_step_raises_from_check_and_run(tmp_path):
    bad = {**TINY, "container.start_distance": 0.6}  # beyond the ramp
    s = drumroll.Scenario.load(QUICK, set=bad)
    with pytest.raises(drumroll.InputError) as checked:
        s.check(forecast=False)
    with pytest.raises(drumroll.InputError) as ran:
        drumroll.run(s, out=tmp_path / "refused", threads=1)
    assert "container.start_distance" in str(checked.value)
    assert str(checked.value) == str(ran.value) == cli_error(["run", QUICK, *cli_sets(bad), "--out", str(tmp_path / "c")])
    assert not (tmp_path / "refused" / "run.h5").exists()


def test_resuming_without_a_checkpoint_is_a_checkpoint_error(tmp_path):
    s = drumroll.Scenario.load(QUICK, set=TINY)
    with pytest.raises(drumroll.CheckpointError, match="checkpoint.h5") as e:
        drumroll.run(s, out=tmp_path, resume=True, threads=1)
    assert isinstance(e.value, RuntimeError) and isinstance(e.value, drumroll.Error)


def test_an_output_folder_that_cannot_be_made_is_a_write_error():
    s = drumroll.Scenario.load(QUICK, set=TINY)
    with pytest.raises(drumroll.WriteError) as e:
        drumroll.run(s, out="/proc/drumroll_cannot_write_here", threads=1)
    assert isinstance(e.value, OSError) and "/proc/drumroll_cannot_write_here" in str(e.value)


def test_a_value_python_cannot_write_as_toml_is_a_type_error():
    with pytest.raises(TypeError, match="contact.friction|object"):
        drumroll.Scenario.load(QUICK, set={"contact.friction": object()})


def test_set_values_are_the_command_lines_toml():
    given = {"contact.friction": 0.3, "particles.count": 150, "motion.substeps": 2, "stop.end_run": False,
             "simulation.gravity": [0.0, -9.81, 0], "motion.mode": "free", "stop.speed": 5e-05,
             "particles.save_settled": "2009"}  # a string that would read as a number unquoted
    as_typed = [("contact.friction", "0.3"), ("particles.count", "150"), ("motion.substeps", "2"),
                ("stop.end_run", "false"), ("simulation.gravity", "[0.0, -9.81, 0]"), ("motion.mode", '"free"'),
                ("stop.speed", "5e-5"), ("particles.save_settled", '"2009"')]
    s = drumroll.Scenario.load(QUICK, set=given)
    assert s.keys == dict(drumroll._core.load_scenario(QUICK, as_typed).state_keys)
    assert s.keys["particles.count"] == "150" and s.set == given
    assert os.path.samefile(s.file, QUICK) and s.name == "ramp_release_quick"
