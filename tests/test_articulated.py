"""Articulated models: rigid limit, quadrature convergence, derived hinge terms, invariants."""

import math

import numpy as np
import pytest
import sympy as sp

from flexwing import studies
from flexwing.derive import panes
from flexwing.flight import integration, release, simulate, sweeps
from flexwing.models import articulated, rigid
from flexwing.paper import designs


@pytest.mark.parametrize("family, ratio", [("flexible_tips", 0.25), ("flexible_base", 0.75)])
def test_converges_to_rigid_as_stiffness_grows(family, ratio):
    """Distance to the rigid trajectory falls like 1/K (first order)."""
    df = studies.paper.stiffness_convergence(family, ratio, factors=(10, 100, 1000))
    d = df["max distance to rigid (m)"].to_numpy()
    assert d[-1] < 1e-3
    rates = d[:-1] / d[1:]
    assert np.all(rates > 5) and np.all(rates < 20)


def test_undeformed_wing_has_rigid_forces():
    """At gamma = gammadot = 0 the blade elements add up to the rigid plate's forces."""
    for fam in designs.SPANWISE:
        w = designs.Wing(fam, 0.4)
        p_a, p_r = articulated.params(w), rigid.params(w)
        for y in ([0, 0, 1.2, -0.8, 0.3, 20.0], [0, 0, -0.5, -1.7, 2.0, -35.0]):
            da = articulated.rhs(0.0, np.array(y + [0.0, 0.0]), p_a)
            dr = rigid.rhs(0.0, np.array(y), p_r)
            assert np.allclose(da[:6], dr, rtol=1e-12, atol=1e-12)


def test_quadrature_converges():
    df = studies.paper.quadrature_convergence("flexible_base", 0.85, nodes=(2, 4, 8, 16))
    ch = df["change from finest (mm)"].abs().to_numpy()
    assert ch[2] < 0.01  # the default 8 nodes: within 0.01 mm of 16
    assert ch[0] > ch[2]


@pytest.mark.parametrize("family", panes.FAMILIES)
def test_hinge_derivation_is_complete_and_matches_designs(family):
    d = panes.derive_hinge_equation(family)
    assert d["remainder"] == 0  # no theta-ddot or Coriolis terms left over
    w = designs.Wing(family, 0.4)
    vals = {panes.sigma: w.sigma_f, panes.W: w.W, panes.L: w.L, panes.L_f: w.L_f,
            panes.lam: w.ratio, panes.n: w.paper.materials.n}
    assert float(d["I_x"].subs(vals)) == pytest.approx(w.I_x, rel=1e-12)
    assert float(d["S"].subs(vals)) == pytest.approx(w.S_x, rel=1e-12)


def test_printed_terms_agree_to_leading_order_for_tips():
    """At gamma -> 0 and theta = 0 (horizontal) the printed tip moments equal the derived."""
    state = {"gamma": 1e-8, "theta": 0.0, "a_x": 0.0}
    for term in ("I_x", "M_inertia", "M_centrif"):
        assert panes.printed_over_derived("flexible_tips", term, state) == pytest.approx(1.0)
    # but the flexible middle's centrifugal mass factor does not
    r = panes.printed_over_derived("flexible_base", "M_centrif", state)
    lam = panes.REFERENCE_STATE["lambda"]
    assert r == pytest.approx((5 * lam**2 - 3 * lam + 1) / (7 - 6 * lam + 2 * lam**2))


def test_centrifugal_moment_destabilises():
    """A raised pane on a spinning wing is pushed further out (no gravity, no air)."""
    w = designs.flexible_tips(0.3)
    for terms, factor in (("derived", math.cos(0.1)), ("printed", 1.0)):
        p = articulated.params(w, hinge_terms=terms)._replace(kf=0.0, kR=0.0, kD=0.0, g=0.0,
                                                              K=1e-12)  # no air, K ~ 0
        d = articulated.rhs(0.0, np.array([0, 0, 0, 0, 0, 30.0, 0.1, 0.0]), p)
        assert d[7] > 0
        assert d[7] == pytest.approx(900.0 * math.sin(0.1) * factor, rel=1e-6)


def test_section_velocity_derivation():
    vx_b, vn_b = panes.section_velocity()
    expect_x = (sp.Symbol("v_x") * sp.cos(panes.th) + sp.Symbol("v_z") * sp.sin(panes.th)
                - panes.thd * panes.s * sp.sin(panes.ga))
    assert sp.simplify(vx_b - expect_x) == 0
    assert sp.simplify(vn_b.subs(panes.ga, 0) - (panes.gad * panes.s - sp.Symbol("v_x")
                       * sp.sin(panes.th) + sp.Symbol("v_z") * sp.cos(panes.th))) == 0


def _mirror_flights(hinge_terms):
    w = designs.flexible_tips(0.3)
    p = articulated.params(w, hinge_terms=hinge_terms)
    y0 = articulated.initial_state(w.paper)
    y0m = list(y0)
    y0m[4] = -math.pi / 2 - w.paper.release.epsilon
    H = release.release_height()
    _, Y1, _ = integration.integrate(articulated.rhs, y0, p, H=H, atol=np.array(articulated.ATOL))
    _, Y2, _ = integration.integrate(articulated.rhs, y0m, p, H=H, atol=np.array(articulated.ATOL))
    return Y1, Y2


def test_the_printed_inertial_moment_breaks_the_mirror_symmetry():
    """The printed a . e_z does not turn with the wing: a printed flight and its mirror image
    land apart (by millimetres for these tips); with the acceleration along the wing's normal
    (the sign variant) they are mirror images."""
    Y1, Y2 = _mirror_flights("printed")
    assert abs(Y1[-1, 0] + Y2[-1, 0]) > 1e-3
    Y1, Y2 = _mirror_flights("printed-normal")
    n = min(len(Y1), len(Y2)) - 1
    assert np.allclose(Y1[:n, 0], -Y2[:n, 0], atol=1e-5)


def test_mirror_symmetry_of_flexible_flight():
    Y1, Y2 = _mirror_flights("derived")
    n = min(len(Y1), len(Y2)) - 1
    assert np.allclose(Y1[:n, 0], -Y2[:n, 0], atol=1e-5)
    # the mirror flips the body normal (theta -> -pi - theta), so gamma -> -gamma and the lab
    # deflection gamma cos(theta) is unchanged
    assert np.allclose(Y1[:n, 6], -Y2[:n, 6], atol=1e-5)
    assert np.allclose(Y1[:n, 6] * np.cos(Y1[:n, 4]), Y2[:n, 6] * np.cos(Y2[:n, 4]), atol=1e-5)


def test_parallel_sweep_equals_serial():
    ratios = [0.3, 0.6, 0.9]
    a = sweeps.sweep("flexible_tips", ratios, processes=2)
    b = sweeps.sweep("flexible_tips", ratios, processes=1)
    assert a.equals(b)


def test_folding_is_reported_not_hidden():
    row = sweeps.flight_row("flexible_base", 0.3, {"hinge_terms": "derived"})  # the variant folds
    assert row["status"].startswith("the hinge folded: |gamma| reached 90 deg at t = ")
    assert "gamma = " in row["status"]
    assert math.isnan(row["range"])


@pytest.mark.parametrize("kw, name", [({"n_quad": 0}, "n_quad"),
                                      ({"stiffness_factor": -1.0}, "stiffness_factor"),
                                      ({"hinge_terms": "guessed"}, "hinge_terms")])
def test_bad_articulated_parameters(kw, name):
    with pytest.raises(ValueError, match=name):
        simulate.fly(designs.flexible_tips(0.5), **kw)


def test_articulated_rejects_rigid_designs():
    with pytest.raises(ValueError, match="family"):
        articulated.params(designs.thick_edges(0.5))
    with pytest.raises(ValueError, match="no hinge"):
        articulated.params(designs.flexible_tips(1.0))
    with pytest.raises(ValueError, match="model"):
        simulate.fly(designs.control(), model="floppy")


def test_transient_grows_with_inertia_in_the_angular_regime():
    """Thick-edge wings (mass moved away from the axis): the transient lengthens with I."""
    from scipy.stats import spearmanr

    df = studies.paper.chordwise_sweep("thick_edges")
    ok = df[df["status"] == "ok"]
    assert len(ok) >= 15
    assert spearmanr(ok["I_star"], ok["transient"]).statistic > 0.9
    assert ok.sort_values("I_star")["transient"].iloc[-1] > ok.sort_values(
        "I_star")["transient"].iloc[0]


def test_design_map_and_chordwise_bad_inputs():
    with pytest.raises(ValueError, match="W_r/W"):
        designs.tips_with_thick_middle_I(0.5, 0.0)
    with pytest.raises(ValueError, match="kind"):
        sweeps.sweep("thick_edges", [0.5], kind="guess")
    with pytest.raises(ValueError, match="processes"):
        sweeps.sweep("thick_edges", [0.5], processes=0)
    # the combined layout reduces to each family at its edges
    assert designs.tips_with_thick_middle_I(0.4, 1.0) == pytest.approx(designs.flexible_tips(0.4).I)
    assert designs.tips_with_thick_middle_I(1.0, 0.3) == pytest.approx(designs.thick_middle(0.3).I)
