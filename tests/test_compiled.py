"""Compiled right-hand sides against their plain-Python reference (one source, two forms)."""

import math

import numba
import numpy as np
import pytest

from flexwing import models
from flexwing.base import compiled
from flexwing.flight import integration, simulate
from flexwing.models import aero, articulated, one_hinge, rigid
from flexwing.paper import designs

RNG = np.random.default_rng(20261214)


def random_states(n_state, count=200):
    """Random but physical states: speeds to 3 m/s, any pitch, spins to 60 rad/s, hinge
    angles to 70 deg and hinge rates to 50 rad/s."""
    y = np.zeros((count, n_state))
    if n_state == 2:  # one hinge: [gamma, gammadot]
        y[:, 0] = RNG.uniform(-1.2, 1.2, count)
        y[:, 1] = RNG.uniform(-50, 50, count)
        return y
    y[:, :2] = RNG.uniform(-1, 1, (count, 2))
    y[:, 2:4] = RNG.uniform(-3, 3, (count, 2))
    if n_state >= 6:
        y[:, 4] = RNG.uniform(-math.pi, math.pi, count)
        y[:, 5] = RNG.uniform(-60, 60, count)
    if n_state == 8:
        y[:, 6] = RNG.uniform(-1.2, 1.2, count)
        y[:, 7] = RNG.uniform(-50, 50, count)
    return y


def cases():
    """(name, rhs, params) for every model, over forms and options."""
    out = []
    for form in aero.FORMS:
        out.append((f"rigid-{form}", rigid.rhs, rigid.params(designs.control(), form=form)))
        out.append((f"rigid-thick-edges-{form}", rigid.rhs,
                    rigid.params(designs.thick_edges(0.3), form=form)))
    for fam in designs.SPANWISE:
        for r in (0.05, 0.5, 0.9):
            w = designs.Wing(fam, r)
            out.append((f"{fam}-{r}", articulated.rhs, articulated.params(w)))
        w = designs.Wing(fam, 0.6)
        out.append((f"{fam}-printed", articulated.rhs,
                    articulated.params(w, hinge_terms="printed")))
        out.append((f"{fam}-early-stall-cut", articulated.rhs,
                    articulated.params(w, form="early-stall", induced_drag_cut=0.5, n_quad=5)))
    out.append(("one-hinge", one_hinge.rhs, one_hinge.params(30e-3)))
    for mod in models.COMPILED:
        if mod not in (rigid, articulated, one_hinge):
            out.append((mod.__name__, mod.rhs, mod.example_params()))
    return out


@pytest.mark.parametrize("name, rhs, p", cases(), ids=[c[0] for c in cases()])
def test_compiled_equals_reference_on_random_states(name, rhs, p):
    ref = compiled.reference(rhs)
    n = next(len(m.STATE) for m in models.COMPILED if m.rhs is rhs)
    fast = compiled.entry(rhs, 0.0, np.zeros(n), p)
    for t, y in zip(RNG.uniform(0, 2, 200), random_states(n), strict=True):
        a, b = rhs(t, y, p), ref(t, y, p)
        c = fast(t, y, p)
        assert isinstance(a, np.ndarray) and a.shape == (n,)
        scale = np.max(np.abs(b)) + 1e-300
        assert np.allclose(a, b, rtol=1e-12, atol=1e-12 * scale), (name, y)
        assert np.array_equal(a, c)


def test_reference_is_plain_python():
    """The reference form calls no compiled code (it is the pure-Python baseline)."""
    for mod in models.COMPILED:
        ref = compiled.reference(mod.rhs)
        assert not compiled.is_compiled(ref)
        for name in ref.__code__.co_names:
            assert not isinstance(ref.__globals__.get(name), numba.core.dispatcher.Dispatcher)


@pytest.mark.parametrize("form", aero.FORMS)
def test_compiled_coefficients_equal_the_curves(form):
    al = np.linspace(-math.pi, math.pi, 73)
    k = aero.coefficient_constants(form=form, induced_cut=0.3)
    c_L, c_D = aero.vector_coefficient_function(form=form, induced_cut=0.3)(al)
    got = np.array([aero.lift_drag(a, *k) for a in al])
    assert np.allclose(got[:, 0], c_L, rtol=1e-14, atol=1e-15)
    assert np.allclose(got[:, 1], c_D, rtol=1e-14, atol=1e-15)


def test_rows_equal_single_calls():
    for mod in models.COMPILED:
        p = mod.example_params()
        Y = random_states(len(mod.STATE), 20)
        t = np.linspace(0, 1, 20)
        rows = compiled.derivatives(mod.rhs, t, Y, p)
        single = [mod.rhs(ti, yi, p) for ti, yi in zip(t, Y, strict=True)]
        assert np.array_equal(rows, np.array(single))


@pytest.mark.parametrize("wing", [designs.control(), designs.thick_middle(0.4),
                                  designs.flexible_base(0.8), designs.flexible_tips(0.3)],
                         ids=lambda w: w.name)
def test_flights_agree_with_the_reference(wing, monkeypatch):
    """The same flight on the compiled and the plain-Python path agrees to the integration
    tolerance (rtol = 1e-8): range to 1e-6 m and every state to 1e-6 of its scale."""
    H = 0.6
    a = simulate.fly(wing, H=H)
    monkeypatch.setenv("FLEXWING_COMPILED", "0")
    b = simulate.fly(wing, H=H)
    assert abs(a.range - b.range) < 1e-6
    assert len(a.df) == len(b.df)
    for col in a.df.columns:
        x, y = a.df[col].to_numpy(), b.df[col].to_numpy()
        assert np.allclose(x, y, rtol=1e-6, atol=1e-6 * (np.max(np.abs(y)) + 1e-12)), col


def test_environment_switch_is_checked(monkeypatch):
    monkeypatch.setenv("FLEXWING_COMPILED", "maybe")
    with pytest.raises(ValueError, match="FLEXWING_COMPILED"):
        compiled.use_compiled()


def test_plain_python_rhs_still_integrates():
    """integrate() takes any rhs(t, y, p); unregistered functions are called as they are."""
    def fall(t, y, p):
        return [y[2], y[3], 0.0, -p, 0.0, 0.0]

    t, Y, landed = integration.integrate(fall, [0.0] * 6, 9.81, H=1.0)
    assert landed and Y[-1, 1] == pytest.approx(-1.0, abs=1e-6)
    assert t[-1] == pytest.approx(math.sqrt(2 / 9.81), rel=1e-6)


def test_register_rejects_plain_functions():
    with pytest.raises(TypeError, match="compiled"):
        compiled.register(lambda t, y, p: y)


def test_jacobians_match_their_reference_and_the_derivative():
    """The compiled forward-difference Jacobian equals its reference form and, to the
    accuracy of a forward difference, a central difference of the rhs."""
    for mod in models.COMPILED:
        rows, jac = compiled.REGISTRY[mod.rhs]
        if jac is None:
            continue
        p = mod.example_params()
        ref = compiled.reference(jac)
        for y in random_states(len(mod.STATE), 10):
            J, Jr = jac(0.3, y, p), ref(0.3, y, p)
            assert J.shape == (len(y), len(y))
            assert np.allclose(J, Jr, rtol=1e-6, atol=1e-6 * (np.abs(Jr).max() + 1e-12))
            h = 1e-6 * np.maximum(np.abs(y), 1.0)
            for j in range(len(y)):
                e = np.zeros(len(y))
                e[j] = h[j]
                central = (mod.rhs(0.3, y + e, p) - mod.rhs(0.3, y - e, p)) / (2 * h[j])
                assert np.allclose(J[:, j], central, rtol=1e-4,
                                   atol=1e-4 * (np.abs(central).max() + 1.0))
