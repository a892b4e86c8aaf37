"""The compiled integrator (flexwing.flight.dop853): its copies, its accuracy on a problem with a
known solution, and its agreement with LSODA on real flights."""

import math

import numpy as np
import pytest

from flexwing import models
from flexwing.base import compiled, errors
from flexwing.flight import dop853, integration, simulate
from flexwing.paper import designs

G, OMEGA2 = 9.81, 40.0  # the test problem: free fall, and an angle on a spring
P = np.array([OMEGA2, G])
Y0 = np.array([0.0, 0.0, 1.5, 0.0, 0.3, 0.0])


def exact(t):
    w = math.sqrt(OMEGA2)
    return np.column_stack([1.5 * t, -G * t**2 / 2, 1.5 + 0 * t, -G * t,
                            0.3 * np.cos(w * t), -0.3 * w * np.sin(w * t)])


def grid(rtol, dt_out=1e-3, H=math.inf, t_max=1.0, fn=dop853.flight_grid):
    return fn(0.0, Y0, P, dt_out, t_max, H, rtol, np.full(6, 1e-12), 10**6, math.inf, math.inf)


@pytest.mark.parametrize("model", list(models.FLIGHT))
def test_every_flight_model_has_a_current_copy(model):
    """Every flight model has its copy, current."""
    mod = models.FLIGHT[model].module
    path = dop853.copy_path(mod.__name__)
    assert path.exists() and path.read_text() == dop853.copy_text(mod.__name__), (
        f"{path.name} is stale: run `python -m flexwing.flight.dop853`")
    assert dop853.solver(mod.rhs) is not None


def test_method_picks_the_integrator(monkeypatch):
    a = simulate.fly(designs.control(), method="dop853")
    b = simulate.fly(designs.control(), method="lsoda")
    assert a.range != b.range and a.range == pytest.approx(b.range, abs=1e-6)
    assert simulate.fly(designs.control()).range == a.range  # the default
    monkeypatch.setenv("FLEXWING_PERTURB", "lsoda")
    assert simulate.fly(designs.control()).range == b.range
    with pytest.raises(ValueError, match="method = 'rk4'.*allowed"):
        simulate.fly(designs.control(), method="rk4")


def test_accuracy_follows_the_tolerance():
    errs = []
    for rtol in (1e-5, 1e-8, 1e-11):
        T, Y, status, _, _ = grid(rtol)
        assert status == 0 and T[-1] == 1.0 and len(T) == 1001
        errs.append(np.abs(Y - exact(T)).max())
    assert errs[0] > 30 * errs[1] and errs[1] > 3 * errs[2]  # tighter tolerance, smaller error
    assert errs[1] < 1e-7


def test_output_grid_changes_no_step():
    """The steps do not depend on the output grid: a coarser grid's points are the finer grid's,
    bit for bit (the dense output is evaluated between the same steps)."""
    T1, Y1, *_ = grid(1e-8, dt_out=1e-3)
    T5, Y5, *_ = grid(1e-8, dt_out=5e-3)
    assert np.array_equal(Y1[::5], Y5) and np.allclose(T1[::5], T5, rtol=0, atol=1e-15)


def test_stops_at_the_first_grid_point_below_ground():
    T, Y, status, *_ = grid(1e-8, H=1.0)
    t_land = math.sqrt(2 / G)
    assert status == 0 and Y[-1, 1] <= -1.0 < Y[-2, 1] and T[-2] < t_land <= T[-1]


def test_too_few_steps_is_reported():
    T, Y, status, t, y = dop853.flight_grid(0.0, Y0, P, 1e-3, 1.0, math.inf, 1e-8,
                                            np.full(6, 1e-12), 5, math.inf, math.inf)
    assert status == 2 and 0 < t < 1.0


def test_reference_form_runs_the_same_method():
    T, Y, *_ = grid(1e-8, t_max=0.2)
    Tr, Yr, *_ = grid(1e-8, t_max=0.2, fn=compiled.reference(dop853.flight_grid))
    assert np.allclose(Y, Yr, rtol=1e-12, atol=1e-14) and np.array_equal(T, Tr)


@pytest.mark.parametrize("wing", [designs.control(), designs.flexible_tips(0.75),
                                  designs.flexible_base(0.5)], ids=lambda w: w.name)
def test_agrees_with_lsoda_on_flights(monkeypatch, wing):
    """Two methods at the same tolerance: the range and the landing agree far below the book's
    printed millimetre."""
    ours = simulate.fly(wing)
    monkeypatch.setenv("FLEXWING_PERTURB", "lsoda")
    theirs = simulate.fly(wing)
    assert ours.range == pytest.approx(theirs.range, abs=1e-6)
    assert ours.duration == pytest.approx(theirs.duration, abs=1e-6)
    assert len(ours.df) == len(theirs.df)


def test_gave_up_is_named(monkeypatch):
    monkeypatch.setattr(integration, "MAX_STEPS", 3)
    with pytest.raises(errors.IntegratorGaveUp, match=r"\(DOP853\) gave up at t = .* took 3 "
                                                      r"steps.*state there: x = "):
        simulate.fly(designs.flexible_tips(0.5))
