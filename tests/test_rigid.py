"""The rigid quasi-steady model: limits with closed forms, symmetry, convergence, errors."""

import math

import numpy as np
import pytest

from flexwing import studies
from flexwing.base import errors
from flexwing.flight import integration, release, simulate
from flexwing.models import aero, rigid
from flexwing.paper import designs, quoted
from flexwing.paper.constants import PAPER

ctrl = designs.control()


def air_off():
    import dataclasses

    return dataclasses.replace(PAPER, materials=dataclasses.replace(PAPER.materials, rho=0.0))


def test_ballistic_fall_without_air():
    """rho = 0: free fall z = -g t^2/2, no drift, no rotation."""
    f = simulate.fly(ctrl, H=1.0, paper=air_off())
    df = f.df
    g = PAPER.materials.g
    assert np.allclose(df["z"], -0.5 * g * df["t"] ** 2, atol=1e-9)
    assert np.allclose(df["x"], 0.0, atol=1e-12)
    assert np.allclose(df["theta"], PAPER.release.theta0, atol=1e-12)
    assert f.duration == pytest.approx(math.sqrt(2 * 1.0 / g), rel=1e-9)


def test_broadside_fall_reaches_drag_terminal_speed():
    """Released flat (theta = 0) and not spinning: alpha = -90 deg, no lift, no torque, so
    v(t) = V_t tanh(g t / V_t) with V_t = sqrt(2 m g / (rho L W C_D))."""
    p = rigid.params(ctrl)
    y0 = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    t, Y, _ = integration.integrate(rigid.rhs, y0, p, H=3.0)
    mat, ae = PAPER.materials, PAPER.aero
    V_t = math.sqrt(2 * ctrl.mass * mat.g / (mat.rho * ctrl.L * ctrl.W * ae.C_D))
    assert np.allclose(-Y[:, 3], V_t * np.tanh(mat.g * t / V_t), rtol=1e-6, atol=1e-8)
    # flat is an unstable equilibrium: rounding errors of 1e-25 rad grow (to 2e-9 rad by the
    # landing with DOP853), not a torque
    assert np.allclose(Y[:, 4], 0.0, atol=1e-8)


def test_spin_down_in_still_air():
    """No gravity, no translation: I thetaddot = -mu rho L W^4 thetadot|thetadot| gives
    thetadot(t) = w0 / (1 + kD w0 t / I)."""
    p = rigid.params(ctrl)._replace(g=0.0)
    w0 = 40.0
    y0 = [0.0, 0.0, 0.0, 0.0, 0.0, w0]
    t, Y, landed = integration.integrate(rigid.rhs, y0, p, H=1.0, t_max=0.5)
    assert not landed
    I, kD = p.I, p.kD
    assert np.allclose(Y[:, 5], w0 / (1 + kD * w0 * t / I), rtol=1e-7)


def test_lift_torque_turns_plate_broadside():
    """Small positive alpha gives a negative torque, which increases alpha (and vice versa)."""
    p = rigid.params(ctrl)
    for alpha in (math.radians(10), math.radians(-10), math.radians(170)):
        theta = -alpha  # velocity along +x
        d = rigid.rhs(0.0, np.array([0, 0, 1.5, 0, theta, 0.0]), p)
        dalpha_dt = -d[5]  # alpha = -theta for a fixed velocity along +x
        target = math.pi / 2 if 0 < alpha < math.pi else -math.pi / 2
        assert dalpha_dt * (target - alpha) > 0


def test_rotational_lift_is_magnus_up():
    """Moving to +x, flat, spinning counter-clockwise (backspin): rotational lift is up."""
    p = rigid.params(ctrl, form="sinusoidal")
    spin = rigid.rhs(0.0, np.array([0, 0, 1.5, 0, 0.0, 30.0]), p)[3]
    still = rigid.rhs(0.0, np.array([0, 0, 1.5, 0, 0.0, 0.0]), p)[3]
    assert spin > still


def test_mirror_symmetry():
    """Releasing at -90 deg - epsilon mirrors the flight: x -> -x, thetadot -> -thetadot."""
    p = rigid.params(ctrl)
    y0 = rigid.initial_state()
    y0m = list(y0)
    y0m[4] = -math.pi / 2 - PAPER.release.epsilon
    H = release.release_height()
    t1, Y1, _ = integration.integrate(rigid.rhs, y0, p, H=H)
    t2, Y2, _ = integration.integrate(rigid.rhs, y0m, p, H=H)
    assert t1[-1] == pytest.approx(t2[-1], rel=1e-6)
    assert np.allclose(Y1[:-1, 0], -Y2[:-1, 0], atol=1e-6)
    assert np.allclose(Y1[:-1, 5], -Y2[:-1, 5], atol=1e-4)


def test_range_converges_as_tolerance_tightens():
    conv = studies.paper.convergence_of_range()
    changes = conv["change from tightest (mm)"].abs().to_numpy()
    default = conv[conv["rtol"] == integration.RTOL]["change from tightest (mm)"].abs()
    assert float(default.iloc[0]) < 1.0  # 1 mm at the book's tolerance
    assert changes[-2] <= changes[0]


def test_two_runs_are_identical():
    a = simulate.fly(ctrl).df
    b = simulate.fly(ctrl).df
    assert a.equals(b)


def test_control_wing_tumbles_inside_quoted_ranges():
    term = studies.paper.terminal_state()
    lo, hi = quoted.value("flight.V")
    assert lo <= term["V"] <= hi
    lo, hi = quoted.value("flight.Omega")
    assert lo <= term["Omega"] <= hi
    assert term["beta_spread"] < 0.1  # periodic: the last half-turns agree


def test_coefficient_forms_peak_at_paper_maxima():
    al = np.linspace(0, math.pi / 2, 20001)
    for form in ("sinusoidal", "early-stall"):
        c_L, c_D = aero.coefficients(al, form=form)
        assert c_L.max() == pytest.approx(PAPER.aero.C_L, rel=1e-6)
        assert c_D.max() == pytest.approx(PAPER.aero.C_D, rel=1e-6)
    c_L, _ = aero.coefficients(al, form="normal-force")
    assert c_L.max() == pytest.approx(PAPER.aero.C_D / 2, rel=1e-6)
    # pi-periodic (a plate has no front or back)
    for form in aero.FORMS:
        a1 = aero.coefficients(0.3, form=form)
        a2 = aero.coefficients(0.3 + math.pi, form=form)
        assert np.allclose(a1, a2)


@pytest.mark.parametrize("name", ["C_L", "C_R", "C_D", "e", "mu"])
@pytest.mark.parametrize("value", [-1.0, float("nan"), float("inf")])
def test_bad_coefficients_raise(name, value):
    with pytest.raises(ValueError, match=name):
        simulate.fly(ctrl, paper=PAPER.with_aero(**{name: value}))


@pytest.mark.parametrize("name", ["C_L", "C_R", "C_D", "e", "mu"])
def test_zero_coefficients_are_physical_edge_cases(name):
    """e = 0 (no lever arm), C_R = 0 (no rotational lift), ...: each flies to the ground."""
    f = simulate.fly(ctrl, H=1.0, paper=PAPER.with_aero(**{name: 0.0}))
    assert f.landed and np.isfinite(f.range)


@pytest.mark.parametrize("kw", [{"H": 0.0}, {"H": -1.0}, {"H": float("inf")},
                                {"rtol": 0.0}, {"t_max": -1.0}])
def test_bad_run_parameters_raise(kw):
    key = next(iter(kw))
    with pytest.raises(ValueError, match=key):
        simulate.fly(ctrl, **kw)


def test_bad_form_raises():
    with pytest.raises(ValueError, match="form = 'magic'; the allowed values"):
        simulate.fly(ctrl, form="magic")


def test_runaway_integration_reports_time_and_state():
    def runaway(t, y, p):
        return [y[2], y[3], 50 * y[2] + 1, 0.0, 0.0, 0.0]

    with pytest.raises(errors.FlightError, match=r"physical range .* at t = [0-9.]+ s"):
        integration.integrate(runaway, [0.0] * 6, None, H=1.0, t_max=5.0)


def test_no_landing_by_t_max_raises():
    with pytest.raises(errors.FlightError, match="had not fallen"):
        simulate.fly(ctrl, H=50.0, t_max=0.5)
