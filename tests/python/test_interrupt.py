"""Ctrl-C in Python ends a run cleanly with a checkpoint, as SIGINT ends the command line's, and
the run resumed from it ends bit for bit where the uninterrupted run (the command line's) ends:
whether the KeyboardInterrupt is raised in the progress callback or a real SIGINT arrives while
the run steps with the GIL released. Another exception from the callback also stops it cleanly
and is raised as itself; the command line resumes what the module checkpointed."""
import os
import signal
import threading
import time

import pytest

import drumroll
from conftest import QUICK, TINY, assert_same_run, cli_sets, run_cli


def scenario():
    return drumroll.Scenario.load(QUICK, set=TINY)


def interrupt_at(t_stop, exception=KeyboardInterrupt):
    def progress(p):
        if not p.settling and p.t >= t_stop:
            raise exception("stop here")
    return progress


def test_a_keyboard_interrupt_from_the_callback_stops_with_a_checkpoint_and_resumes(cli_run, tmp_path):
    out = tmp_path / "run"
    with pytest.raises(drumroll.RunInterrupted) as e:
        drumroll.run(scenario(), out=out, threads=1, progress=interrupt_at(0.1), progress_every=0)
    assert isinstance(e.value, KeyboardInterrupt)
    r = e.value.result
    assert r is not None and r.status == "interrupted"
    assert 0.1 <= r.summary["t_end"] < 0.11  # stopped within 64 steps of the request
    assert (out / "checkpoint.h5").exists()
    resumed = drumroll.run(scenario(), out=out, resume=True, threads=1)
    assert resumed.status == "completed"
    assert resumed.summary["resumed_at_s"] == [r.summary["t_end"]]
    assert_same_run(cli_run, out)


def test_sigint_while_the_run_steps_stops_it_with_a_checkpoint_and_it_resumes(cli_run, tmp_path):
    out = tmp_path / "run"

    # run.h5 appears when the time loop begins (after settling): then Ctrl-C, from another
    # thread, while the main thread is inside the C++ loop without the GIL.
    def press_ctrl_c():
        while not (out / "run.h5").exists():
            time.sleep(0.005)
        time.sleep(0.05)
        os.kill(os.getpid(), signal.SIGINT)

    presser = threading.Thread(target=press_ctrl_c)
    presser.start()
    try:
        drumroll.run(scenario(), out=out, threads=2)
        pytest.fail("the run ended without seeing Ctrl-C")
    except drumroll.RunInterrupted as interrupted:
        e = interrupted
    except KeyboardInterrupt:
        pytest.fail("Ctrl-C was not seen while the run stepped: Python raised it once the run had ended")
    finally:
        presser.join()
    r = e.result
    assert r.status == "interrupted" and r.summary["t_end"] < 0.3
    assert "resume=True" in str(e)
    resumed = drumroll.run(scenario(), out=out, resume=True, threads=1)
    assert resumed.summary["resumed_at_s"] == [r.summary["t_end"]]
    assert_same_run(cli_run, out)


def test_another_exception_from_the_callback_stops_cleanly_and_the_command_line_resumes_it(cli_run, tmp_path):
    out = tmp_path / "run"
    with pytest.raises(ZeroDivisionError) as e:
        drumroll.run(scenario(), out=out, threads=1, progress=interrupt_at(0.05, ZeroDivisionError),
                     progress_every=0)
    assert any("stopped cleanly" in n for n in e.value.__notes__)
    assert (out / "checkpoint.h5").exists() and drumroll.open(out).status == "interrupted"
    # One build identity: the command line continues a checkpoint the module wrote.
    run_cli(["run", QUICK, *cli_sets(TINY), "--resume", str(out), "--quiet", "--threads", "1"])
    assert_same_run(cli_run, out)


def test_an_interrupt_while_the_bed_settles_writes_nothing(tmp_path):
    def during_settling(p):
        if p.settling:
            raise KeyboardInterrupt
    with pytest.raises(drumroll.RunInterrupted) as e:
        drumroll.run(scenario(), out=tmp_path / "run", threads=1, progress=during_settling, progress_every=0)
    assert e.value.result is None and "settling" in str(e.value)
    assert not (tmp_path / "run" / "run.h5").exists()
