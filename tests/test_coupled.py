"""The coupled articulated wing: checked as mechanics, not only as code.

Each check can fail: dropping one coupling term from the generated equations (for instance
the Coriolis term -4 I_x sin(gamma) cos(gamma) gammadot thetadot of the theta row) breaks the
angular-momentum test by orders of magnitude (see the chapter's "Verification" section).
"""

import math

import numpy as np
import pytest
import sympy as sp

from flexwing import studies
from flexwing.base import errors
from flexwing.derive import multibody, panes
from flexwing.flight import integration, release, simulate
from flexwing.models import articulated, coupled, rigid
from flexwing.paper import designs
from flexwing.paper.constants import PAPER

CASES = [("flexible_tips", 0.3), ("flexible_base", 0.6)]


def test_generated_code_equals_a_fresh_derivation():
    path = multibody.GENERATED_PATH
    assert path.read_text() == multibody.generate_source()


def test_mass_matrix_has_the_coupled_structure():
    d = multibody.derive()
    M = d["M"]
    th, ga = multibody.theta, multibody.gamma
    I0 = multibody.J_0 + 2 * multibody.J_p
    assert sp.simplify(M[2, 2] - (I0 + 2 * multibody.I_x * sp.sin(ga) ** 2)) == 0
    assert sp.simplify(M[3, 3] - 2 * multibody.I_x) == 0
    assert M == M.T
    # the centre of mass moves by 2 S sin(gamma)/m along z_hat: the x-theta coupling
    assert sp.simplify(M[0, 2] + 2 * multibody.S * sp.sin(ga) * sp.cos(th)) == 0
    assert sp.simplify(M[1, 3] - 2 * multibody.S * sp.cos(ga) * sp.cos(th)) == 0
    assert M[2, 3] == 0  # no theta-gamma inertia product (the panes are symmetric in xi)
    assert d["mirror_wind"] == (0, 0)  # the left pane sees the mirror image of the right's wind


def test_hinge_row_with_prescribed_body_motion_is_todays_hinge_equation():
    h = multibody.hinge_row_prescribed()
    assert sp.simplify(h["coupled"] - h["today"]) == 0
    assert h["thetaddot_coefficient"] == 0
    assert sp.simplify(h["lhs"] - multibody.I_x * sp.Symbol("gammaddot", real=True)) == 0


@pytest.mark.parametrize("family", panes.FAMILIES)
def test_pane_moments_from_the_layout_match_the_designs(family):
    mom = multibody.pane_moments(family)
    for lam in (0.2, 0.7):
        w = designs.Wing(family, lam)
        vals = {panes.sigma: w.sigma_f, panes.W: w.W, panes.L: w.L, panes.L_f: w.L_f,
                panes.lam: w.ratio, panes.n: w.paper.materials.n}
        p = coupled.params(w)
        for sym, num in ((multibody.m_p, p.m_p), (multibody.S, p.S), (multibody.I_x, p.I_x),
                         (multibody.J_p, p.J_p), (multibody.m_0, p.m_0),
                         (multibody.J_0, p.J_0), (multibody.y_0, p.y_0)):
            assert float(sp.sympify(mom[sym]).subs(vals)) == pytest.approx(num, rel=1e-12,
                                                                           abs=1e-15)
        assert p.mass == pytest.approx(w.mass, rel=1e-12)
        assert p.I == pytest.approx(w.I, rel=1e-12)


@pytest.mark.parametrize("family, ratio", CASES)
def test_energy_is_conserved_with_air_off_and_no_damper(family, ratio):
    c = studies.coupled.conservation(family, ratio)
    assert c["γ amplitude (deg)"] > 10 and c["θ̇ change (%)"] > 5  # coupling active
    assert c["energy drift"] < 1e-7


@pytest.mark.parametrize("family, ratio", CASES)
def test_angular_momentum_about_the_centre_of_mass_is_conserved(family, ratio):
    c = studies.coupled.conservation(family, ratio)
    assert c["angular momentum drift"] < 1e-7


@pytest.mark.parametrize("family, ratio", CASES)
def test_centre_of_mass_falls_at_g(family, ratio):
    c = studies.coupled.conservation(family, ratio)
    assert c["z̈_G (m/s²)"] == pytest.approx(-PAPER.materials.g, rel=1e-8)
    assert abs(c["ẍ_G (m/s²)"]) < 1e-7


def test_energy_drift_follows_the_tolerance():
    """The drift is the integrator's: it falls when the tolerance is tightened."""
    loose = studies.coupled.conservation("flexible_base", 0.6, 1e-7)["energy drift"]
    tight = studies.coupled.conservation("flexible_base", 0.6, 1e-11)["energy drift"]
    assert tight < loose / 100


def test_the_decoupled_model_does_not_conserve_angular_momentum():
    """The paper's model keeps thetadot constant with the air off while gamma swings."""
    w = designs.Wing("flexible_base", 0.6, studies.coupled.no_damping_paper())
    p = articulated.params(w)._replace(kf=0.0, kR=0.0, kD=0.0)  # air off
    d = articulated.rhs(0.0, np.array(studies.coupled.MECHANICS_STATE), p)
    assert d[5] == 0.0
    assert abs(d[7]) > 0


@pytest.mark.parametrize("family, ratio", CASES)
def test_undeformed_wing_has_the_rigid_plate_dynamics(family, ratio):
    """At gamma = gammadot = 0 the tumbling and the centre of mass move as the rigid plate."""
    w = designs.Wing(family, ratio)
    p, p_r = coupled.params(w), rigid.params(w)
    for y in ([0, 0, 1.2, -0.8, 0.3, 20.0], [0, 0, -0.5, -1.7, 2.0, -35.0]):
        d = coupled.rhs(0.0, np.array(y + [0.0, 0.0]), p)
        dr = rigid.rhs(0.0, np.array(y, float), p_r)
        assert d[5] == pytest.approx(dr[5], rel=1e-12)
        # a_G = a_O + (2 S / m) gammaddot z_hat at gamma = gammadot = 0
        zh = np.array([-math.sin(y[4]), math.cos(y[4])])
        a_G = np.array(d[2:4]) + 2 * p.S / p.mass * d[7] * zh
        assert np.allclose(a_G, dr[2:4], rtol=1e-12, atol=1e-12)


def test_mirror_symmetry_of_a_coupled_flight():
    w = designs.flexible_base(0.8)
    p = coupled.params(w)
    y0 = coupled.initial_state(w.paper)
    y0m = list(y0)
    y0m[4] = -math.pi / 2 - w.paper.release.epsilon
    H = release.release_height()
    _, Y1, _ = integration.integrate(coupled.rhs, y0, p, H=H, atol=np.array(coupled.ATOL))
    _, Y2, _ = integration.integrate(coupled.rhs, y0m, p, H=H, atol=np.array(coupled.ATOL))
    n = min(len(Y1), len(Y2)) - 1
    assert np.abs(Y1[:n, 6]).max() > 0.05
    assert np.allclose(Y1[:n, 0], -Y2[:n, 0], atol=1e-5)
    assert np.allclose(Y1[:n, 1], Y2[:n, 1], atol=1e-5)
    assert np.allclose(Y1[:n, 6], -Y2[:n, 6], atol=1e-5)


@pytest.mark.parametrize("family, ratio", [("flexible_tips", 0.25), ("flexible_base", 0.75)])
def test_converges_to_the_rigid_model_as_K_grows(family, ratio):
    """Distance to the rigid trajectory of the same m and I falls like 1/K (first order)."""
    df = studies.coupled.stiffness_convergence(family, ratio)
    assert df["max distance to rigid (m)"].iloc[-1] < 1e-4
    order = df["order per decade of K"].dropna().to_numpy()
    assert np.all(np.abs(order - 1.0) < 0.1)


def test_compiled_callers_are_stamped_with_the_generated_code():
    """coupled.GENERATED_SHA names the generated file it was written against (so that numba's
    disk cache of rhs is invalidated when the equations are regenerated)."""
    import hashlib

    path = multibody.GENERATED_PATH
    assert hashlib.sha256(path.read_bytes()).hexdigest()[:12] == coupled.GENERATED_SHA


def test_compiled_and_reference_forms_agree():
    from flexwing.base import compiled

    p = coupled.example_params()
    ref = compiled.reference(coupled.rhs)
    rng = np.random.default_rng(1)
    for _ in range(20):
        y = np.concatenate([[0, 0], rng.normal(0, 2, 2), [rng.uniform(-3, 3)],
                            [rng.normal(0, 30)], [rng.uniform(-1.2, 1.2)], [rng.normal(0, 20)]])
        assert np.allclose(coupled.rhs(0.0, y, p), ref(0.0, y, p), rtol=1e-12, atol=1e-9)


def test_a_fold_is_reported_as_a_fold():
    """Tips on a hinge far too weak for the tumbling (K / 50) fold; the error says so, and
    when."""
    with pytest.raises(errors.HingeFolded,
                       match=r"^the hinge folded: \|gamma\| reached 90 deg at t = [0-9.]+ s"):
        simulate.fly(designs.flexible_tips(0.05), model="coupled", stiffness_factor=0.02)


@pytest.mark.parametrize("kw, name", [({"n_quad": 0}, "n_quad"),
                                      ({"stiffness_factor": -1.0}, "stiffness_factor"),
                                      ({"hinge_terms": "printed"}, "hinge_terms"),
                                      ({"induced_drag_cut": 1.5}, "induced_drag_cut"),
                                      ({"form": "guessed"}, "form"),
                                      ({"I": 1e-7}, "I")])
def test_bad_coupled_parameters(kw, name):
    with pytest.raises(ValueError, match=name):
        simulate.fly(designs.flexible_tips(0.5), model="coupled", **kw)


def test_coupled_rejects_rigid_designs():
    with pytest.raises(ValueError, match="family"):
        coupled.params(designs.thick_edges(0.5))
    with pytest.raises(ValueError, match="no hinge"):
        coupled.params(designs.flexible_tips(1.0))
    with pytest.raises(ValueError, match="air"):
        coupled.params(designs.flexible_tips(0.5), air="off")
    # a wing without a hinge is the rigid plate in the coupled model too
    f = simulate.fly(designs.flexible_base(1.0), model="coupled")
    assert f.meta["model"] == "rigid"
