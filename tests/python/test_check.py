"""Scenario.check() is `drumroll check`: the same report, printed the same, and its derived
quantities as numbers."""
import math

import pytest

import drumroll
from conftest import QUICK, TINY, cli_sets, run_cli


def test_the_report_prints_what_the_command_line_prints():
    report = drumroll.Scenario.load(QUICK, set=TINY).check(threads=1, forecast=False)
    cli = run_cli(["check", QUICK, *cli_sets(TINY), "--no-forecast"])
    assert str(report) == cli.stdout


def test_the_report_gives_grains_step_container_and_cost():
    r = drumroll.Scenario.load(QUICK, set=TINY).check(threads=1, burst_seconds=0.1)
    assert (r.grains, r.spheres, r.superquadrics, r.stepped_grains) == (150, 150, 0, 150)
    assert 0 < r.fill_mass < 0.01  # [kg]
    assert r.container and r.motion == "free"
    assert (r.container_mass, r.container_inertia) == (0.045, pytest.approx(7.2e-5))
    assert r.fraction_of_critical == pytest.approx(0.1, rel=1e-9)  # the scene's dt_fraction
    assert r.steps == round(0.3 / r.dt)
    assert r.settle_steps >= round(0.15 / r.dt) and r.settle_time == 0.15
    assert r.particle_steps == 150 * (r.steps + r.settle_steps)
    f = r.forecast
    assert f.threads == 1 and f.steps >= 3 and f.steps_per_second > 0 and f.packed_steps_per_second > 0
    # Settling at the loose rate while the bed falls and at the settled rate after; the time loop
    # at the settled rate. The sample is a settled bed: each grain touches a few others.
    loose, packed = 1 / f.steps_per_second, 1 / f.packed_steps_per_second
    assert packed >= loose
    assert 0 < f.fall_time < 0.15 and f.sample_grains == 150 and 0 < f.sample_settle_time <= 0.3
    assert 1.0 < f.pairs_per_grain < 4.0
    falling = min(r.settle_steps, math.ceil(f.fall_time / r.dt))
    assert f.run_seconds == pytest.approx(falling * loose + (r.steps + r.settle_steps - falling) * packed)
    assert r.exit_code == 0 and not r.unstable
    assert "time step" in r.log
