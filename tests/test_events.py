"""Exact events and named failures."""

import math
import pickle

import numpy as np
import pytest

from flexwing.base import errors
from flexwing.flight import integration, simulate
from flexwing.paper import designs

ctrl = designs.control()


@pytest.mark.parametrize("dt_out", [1e-3, 0.05, 0.2, 0.5])
def test_landing_is_exact_whatever_the_output_grid(dt_out):
    f = simulate.fly(ctrl, H=1.0, dt_out=dt_out)
    assert abs(f.df["z"].iloc[-1] + 1.0) < 1e-9
    ref = simulate.fly(ctrl, H=1.0)
    # the landing is located exactly, so the range does not move with the output grid
    assert f.range == pytest.approx(ref.range, abs=2e-6)
    assert f.duration == pytest.approx(ref.duration, abs=1e-6)


def test_landing_on_a_straight_fall_is_exact():
    """Free fall with no air: z = -g t^2 / 2, the landing time is known in closed form."""
    g = 9.81

    def fall(t, y, p):
        return [y[2], y[3], 0.0, -g, 0.0, 0.0]

    t, Y, landed = integration.integrate(fall, [0.0] * 6, None, H=1.0, dt_out=0.3)
    assert landed and abs(Y[-1, 1] + 1.0) < 1e-9
    assert t[-1] == pytest.approx(math.sqrt(2 / g), abs=1e-9)


def test_hinge_fold_is_named_and_located():
    with pytest.raises(errors.HingeFolded, match=r"the hinge folded: \|gamma\| reached 90 deg "
                                                 r"at t = [0-9.]+ s") as info:
        simulate.fly(designs.flexible_base(0.3), hinge_terms="derived")  # the variant folds
    exc = info.value
    assert isinstance(exc, errors.FlightError)
    assert abs(abs(exc.state_dict["gamma"]) - math.pi / 2) < 1e-8
    assert exc.t > 0 and exc.state_names[-2:] == ("gamma", "gammadot")
    assert "state: x = " in str(exc)  # the state is named, not a bare vector


def test_runaway_is_left_physical_range_with_data():
    def runaway(t, y, p):
        return [y[2], y[3], 50 * y[2] + 1, 0.0, 0.0, 0.0]

    with pytest.raises(errors.LeftPhysicalRange, match=r"speed reached .* at t = [0-9.]+ s") \
            as info:
        integration.integrate(runaway, [0.0] * 6, None, H=1.0, t_max=5.0)
    assert info.value.quantity == "speed" and info.value.limit == integration.SPEED_LIMIT
    assert np.hypot(info.value.state[2], info.value.state[3]) > integration.SPEED_LIMIT


def test_non_finite_state_is_named():
    def blow(t, y, p):
        return [y[2], y[3], 0.0, -9.81, 0.0, math.nan if t > 0.2 else 0.0]

    with pytest.raises(errors.FlightError, match="non-finite|gave up"):
        integration.integrate(blow, [0.0] * 6, None, H=1.0, t_max=2.0)


def test_no_landing_is_did_not_land():
    with pytest.raises(errors.DidNotLand, match="had not fallen") as info:
        simulate.fly(ctrl, H=50.0, t_max=0.5)
    assert info.value.t == pytest.approx(0.5)


def test_errors_survive_pickling_with_their_data():
    exc = errors.HingeFolded.at(1.25, [0, -0.1, 0.2, -1, 3, 30, math.pi / 2, 4],
                                simulate.articulated.STATE)
    back = pickle.loads(pickle.dumps(exc))
    assert type(back) is errors.HingeFolded and str(back) == str(exc)
    assert back.t == 1.25 and back.state_dict["gamma"] == pytest.approx(math.pi / 2)


@pytest.mark.parametrize("H", [3.0, 6.0])
def test_landing_guess_changes_no_bit(monkeypatch, H):
    """A chunk integrated first up to the guessed landing gives the rows of the whole chunk bit
    for bit (LSODA's steps do not depend on where its output grid ends), and a guess that falls
    short (forced here) integrates the whole chunk again: the same flight either way. The guess
    is LSODA's (``FLEXWING_PERTURB=lsoda``; the compiled method flies each flight in one call)."""
    monkeypatch.setenv("FLEXWING_PERTURB", "lsoda")
    wing = designs.Wing("flexible_tips", 0.5)
    guessed = simulate.fly(wing, H=H).df.to_numpy()
    monkeypatch.setattr(integration, "_landing_guess", lambda t0, y, H, ts: len(ts))
    whole = simulate.fly(wing, H=H).df.to_numpy()
    monkeypatch.setattr(integration, "_landing_guess", lambda t0, y, H, ts: min(len(ts), 3))
    short = simulate.fly(wing, H=H).df.to_numpy()
    assert np.array_equal(guessed, whole) and np.array_equal(short, whole)


def test_landing_guess_skips_the_rest_of_the_last_chunk():
    """The guess cuts a chunk that ends well after the landing, and never the release chunk."""
    ts = np.arange(0.0, 1.001, 1e-3) + 2.0
    y = np.array([0.0, -2.8, 0.0, -1.4, 0.0, 0.0])  # 2.8 m fallen in 2 s, 0.2 m to go
    n = integration._landing_guess(2.0, y, 3.0, ts)
    assert 100 < n < 300  # about 0.23 s of the chunk's 1 s
    assert integration._landing_guess(0.0, np.zeros(6), 3.0, ts - 2.0) == len(ts)
