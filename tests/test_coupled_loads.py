"""The coupled model's two open choices: where the whole-wing rotational lift acts
(``coupled.LOAD_POINTS``) and air added mass on the moving panes (``coupled.ADDED_MASS``), and
the sensitivity table of the coupled rows to them (``claims.load_sensitivity``)."""

import math

import numpy as np
import pytest
import sympy as sp

from flexwing import studies
from flexwing.derive import multibody as mb
from flexwing.flight import simulate
from flexwing.models import _coupled_generated as gen
from flexwing.models import coupled
from flexwing.paper import designs
from flexwing.paper.constants import PAPER

CASES = [("flexible_tips", 0.4), ("flexible_base", 0.6)]


def _states(n=6, seed=3):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield np.array([0.0, 0.0, *rng.uniform(-2, 2, 2), rng.uniform(-3, 3),
                        rng.uniform(-40, 40), rng.uniform(-0.6, 0.6), rng.uniform(-20, 20)])


def _Q(y, p):
    return np.array(coupled.generalized_force(y, p))


def _rotational_lift(p, om, v):
    return np.array([-p.kR * om * v[1], p.kR * om * v[0]])


@pytest.fixture(scope="module")
def com_jacobian():
    """d(x_G, z_G)/d(x, z, theta, gamma) from the Kane derivation, lambdified."""
    d = mb.derive()
    q = (mb.x_s, mb.z_s, mb.theta, mb.gamma)
    J = sp.Matrix(d["com"]).jacobian(q)
    return sp.lambdify((mb.theta, mb.gamma) + mb.MASS_PARAMETERS, J, "numpy")


@pytest.mark.parametrize(("family", "ratio"), CASES)
def test_the_lift_at_G_acts_through_the_derivations_centre_of_mass(family, ratio, com_jacobian):
    """Q(at G) - Q(at O) = J_G^T F_R(v_G) - (F_R(v_O), 0, 0), J_G the partial velocities of
    the centre of mass of the sympy derivation (q' = u, so they are d(G)/dq)."""
    w = designs.Wing(family, ratio)
    pO, pG = coupled.params(w, load_point="O"), coupled.params(w, load_point="G")
    for y in _states():
        J = np.asarray(com_jacobian(y[4], y[6], pO.m_0, pO.J_0, pO.m_p, pO.S, pO.I_x, pO.J_p),
                       float)
        u = np.array([y[2], y[3], y[5], y[7]])
        vG = J @ u
        expected = J.T @ _rotational_lift(pO, y[5], vG)
        expected[:2] -= _rotational_lift(pO, y[5], y[2:4])
        np.testing.assert_allclose(_Q(y, pG) - _Q(y, pO), expected, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize(("family", "ratio"), CASES)
def test_the_distributed_lift_is_the_sum_over_the_elements(family, ratio):
    """Q(elements) - Q(at O) = sum_k w_k (kR/L) thetadot [x_k (-u_n) + n_k u_x] minus the
    panes' share of the lift at O (the generated element's partial velocities)."""
    w = designs.Wing(family, ratio)
    pO, pE = coupled.params(w, load_point="O"), coupled.params(w, load_point="elements")
    for y in _states():
        exp = np.zeros(4)
        for s, wk in zip(pE.s_k, pE.w_k, strict=True):
            out = gen.element(s, y[4], y[6], y[2], y[3], y[5], y[7], pE.y_0)
            ux, un, x, n = out[0], out[1], np.array(out[2:6]), np.array(out[6:10])
            k = pE.kR / pE.L_total * y[5] * wk
            exp += x * (-k * un) + n * (k * ux)
        exp[:2] -= (1 - pE.L_mid / pE.L_total) * _rotational_lift(pO, y[5], y[2:4])
        np.testing.assert_allclose(_Q(y, pE) - _Q(y, pO), exp, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize(("family", "ratio"), CASES)
def test_the_three_load_points_agree_on_a_flat_wing(family, ratio):
    """Undeformed and not flapping (gamma = gammadot = 0) every element moves with O and G is
    O: the body's rows agree for the three load points; only the hinge row differs."""
    w = designs.Wing(family, ratio)
    y = np.array([0.0, 0.0, 1.1, -1.4, 0.7, 25.0, 0.0, 0.0])
    Qs = [_Q(y, coupled.params(w, load_point=lp)) for lp in coupled.LOAD_POINTS]
    for Q in Qs[1:]:
        np.testing.assert_allclose(Q[:3], Qs[0][:3], rtol=1e-12)
    assert abs(Qs[1][3] - Qs[0][3]) > 1e-9  # the lift at G has a moment about the hinge


def test_the_strip_added_mass_is_about_half_a_sheet():
    """rho pi W / 4 against one sheet's areal mass: 0.46 at the paper's numbers (a missing pi
    or a chord for a half-chord would be off by a factor 3 or 4)."""
    w = designs.Wing("flexible_base", 0.5)
    ratio = coupled.strip_added_mass(PAPER) / (w.rho_eff * w.h_f)
    assert 0.4 < ratio < 0.5


@pytest.mark.parametrize(("family", "ratio"), CASES)
def test_added_mass_enters_the_hinge_inertia_only(family, ratio):
    w = designs.Wing(family, ratio)
    y = np.array([0.0, 0.0, 1.0, -1.0, 0.3, 20.0, 0.2, 3.0])
    M0, Q0 = coupled.accelerations(y, coupled.params(w))
    M1, Q1 = coupled.accelerations(y, coupled.params(w, added_mass=True))
    span = w.L_f / 2 if family == "flexible_tips" else w.L / 2
    I_a = 2 * coupled.strip_added_mass(PAPER) * w.W * span**3 / 3
    dM = M1 - M0
    assert dM[3, 3] == pytest.approx(I_a, rel=1e-12)
    dM[3, 3] = 0.0
    assert np.all(dM == 0) and np.all(Q1 == Q0)
    assert coupled.params(w, added_mass=True, air=False).I_a == 0.0  # no air, no added mass


@pytest.mark.parametrize(("kw", "name"), [({"load_point": "tip"}, "load_point"),
                                          ({"added_mass": 1}, "added_mass")])
def test_bad_options_name_the_parameter(kw, name):
    with pytest.raises(ValueError, match=name):
        coupled.params(designs.Wing("flexible_tips", 0.5), **kw)
    with pytest.raises(ValueError, match=name):  # also where the wing at 1 flies rigid
        simulate.fly(designs.Wing("flexible_tips", 1.0), model="coupled", model_options=kw)
    with pytest.raises(ValueError, match=name):
        studies.coupled.case(**{"load_point": "O", "added_mass": False, **kw})


def test_the_case_context_is_restored():
    before = studies.coupled._CASE[0]
    with studies.coupled.case("G", True):
        assert studies.coupled._CASE[0] == ("G", True)
    assert studies.coupled._CASE[0] == before == studies.coupled.CASES["at O"]


def test_the_sensitivity_tables_first_column_is_the_scorecard():
    from flexwing.registry import claims

    table = claims.load_sensitivity()
    score = claims.evaluate().set_index("id")
    assert set(table["claim"]) == {i for i in score.index if i.startswith("coupled.")
                                   and score.loc[i, "role"] == "claim"}
    first = list(studies.coupled.CASES)[0]
    for cid, cell in zip(table["claim"], table[first], strict=True):
        assert cell.startswith(score.loc[cid, "verdict"] + " ("), (cid, cell)
        assert math.isfinite(float(score.loc[cid, "flexwing"]))


def test_a_step_within_the_range_noise_is_a_tie(monkeypatch):
    """The monotonic rows treat range steps within the measured noise floor
    (checks.range_noise_floor) as ties, so that a counter-step of integration noise cannot
    flip a verdict of the sensitivity table, and a real counter-step still counts."""
    from flexwing.registry import checks

    r = np.array([0.25, 0.5, 0.75, 0.975])
    monkeypatch.setattr(checks, "range_noise_floor", lambda: 1e-6)
    monkeypatch.setattr(checks, "range_ratios",
                        lambda fam, model="paper": (r, np.array([0.6, 0.8, 0.99, 0.99 - 1e-7])))
    assert checks.monotonic_in_ratio("flexible_tips") == 1
    monkeypatch.setattr(checks, "range_ratios",
                        lambda fam, model="paper": (r, np.array([0.6, 0.8, 0.99, 0.97])))
    assert checks.monotonic_in_ratio("flexible_tips") == 0
