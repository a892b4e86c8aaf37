"""The added-mass plate: derivation, limits, APW's units, errors."""

import dataclasses
import math

import numpy as np
import pytest

from flexwing.derive import kirchhoff
from flexwing.flight import integration, simulate
from flexwing.models import added_mass as am
from flexwing.models import rigid
from flexwing.paper import designs
from flexwing.paper.constants import APW, PAPER

ctrl = designs.control()
rng = np.random.default_rng(16)


def with_rho(rho):
    return dataclasses.replace(PAPER, materials=dataclasses.replace(PAPER.materials, rho=rho))


def random_states(n=20):
    for _ in range(n):
        yield [0.0, 0.0, *rng.normal(0, 1.5, size=2), rng.uniform(-4, 4), rng.normal(0, 30)]


def test_added_masses_from_fluid_kinetic_energy():
    import sympy as sp

    d = kirchhoff.derive_added_masses()
    a, rho = kirchhoff.a, kirchhoff.rho
    assert sp_equal(d["m_n"], rho * sp.pi * a**2)
    assert sp_equal(d["I_a"], rho * sp.pi * a**4 / 8)
    got = am.added_masses(ctrl)
    L, W = ctrl.L, ctrl.W
    assert got["m_n"] == pytest.approx(PAPER.materials.rho * math.pi * W**2 * L / 4, rel=1e-12)
    assert got["I_a"] == pytest.approx(PAPER.materials.rho * math.pi * W**4 * L / 128, rel=1e-3)


def sp_equal(x, y):
    import sympy as sp

    return sp.simplify(x - y) == 0


def test_kirchhoff_form_has_munk_moment_and_couplings():
    import sympy as sp

    k = kirchhoff
    eqs = k.derive_equations()["kirchhoff"]
    assert sp.simplify(eqs[0].rhs - (k.F_u - k.m * k.g * sp.sin(k.theta)
                                     + (k.m + k.m_n) * k.omega * k.w)) == 0
    assert sp.simplify(eqs[1].rhs - (k.F_w - k.m * k.g * sp.cos(k.theta)
                                     - (k.m + k.m_t) * k.omega * k.u)) == 0
    assert sp.simplify(eqs[2].rhs - (k.M + (k.m_t - k.m_n) * k.u * k.w)) == 0


def test_rhs_matches_the_sympy_derivation():
    """The hand-written rhs equals the lambdified Euler-Lagrange solution at random states."""
    f = kirchhoff.lab_accelerations()
    p = am.params(ctrl)
    p_aero = p._replace(m_t=0.0, m_n=0.0, I_a=0.0, weight=0.0)  # aerodynamic loads alone
    for y in random_states():
        d_aero = am.rhs(0.0, np.asarray(y, float), p_aero)
        Fx, Fz = p.m * d_aero[2], p.m * d_aero[3]
        M = p.I * d_aero[5]
        c, s = math.cos(y[4]), math.sin(y[4])
        u, w = y[2] * c + y[3] * s, -y[2] * s + y[3] * c
        F_u, F_w = Fx * c + Fz * s, -Fx * s + Fz * c
        xdd, zdd, thdd = f(u, w, y[5], y[4], F_u, F_w, M, p.m, p.I, p.m_t, p.m_n, p.I_a,
                           p.weight / p.m)
        d = am.rhs(0.0, np.asarray(y, float), p)
        assert np.allclose(d[2:4], [xdd, zdd], rtol=1e-10, atol=1e-12)
        assert d[5] == pytest.approx(thdd, rel=1e-10, abs=1e-10)


def test_without_added_mass_it_is_the_paper_model():
    p0 = am.params(ctrl, k_normal=0, k_tangential=0, k_rotary=0)
    pr = rigid.params(ctrl)
    for y in random_states():
        y = np.asarray(y, float)
        assert np.allclose(am.rhs(0.0, y, p0), rigid.rhs(0.0, y, pr), rtol=1e-12, atol=1e-12)
    a = simulate.fly(ctrl, H=1.0, model="added_mass",
                     model_options={"k_normal": 0, "k_tangential": 0, "k_rotary": 0})
    b = simulate.fly(ctrl, H=1.0, model="rigid")
    assert a.range == pytest.approx(b.range, abs=1e-9)


def test_air_off_is_the_ballistic_fall():
    f = simulate.fly(ctrl, H=1.0, paper=with_rho(0.0), model="added_mass")
    g = PAPER.materials.g
    assert np.allclose(f.df["z"], -0.5 * g * f.df["t"] ** 2, atol=1e-9)
    assert np.allclose(f.df["x"], 0.0, atol=1e-12)
    assert np.allclose(f.df["theta"], PAPER.release.theta0, atol=1e-12)
    p = am.params(ctrl, with_rho(0.0), forces="apw")
    assert p.m_n == p.m_t == p.I_a == p.kF == p.kD1 == p.kD2 == 0.0


@pytest.mark.parametrize("forces", ["paper", "apw"])
def test_added_mass_terms_vanish_linearly_as_rho_goes_to_zero(forces):
    """Added masses are proportional to rho; the added-mass part of the rhs (with/without)
    shrinks in proportion to rho."""
    y = [0.0, 0.0, 1.1, -0.8, 0.6, 25.0]
    diffs = []
    for rho in (1e-2, 1e-3, 1e-4):
        paper = with_rho(rho)
        full = am.rhs(0.0, np.asarray(y, float), am.params(ctrl, paper, forces=forces))
        none = am.rhs(0.0, np.asarray(y, float),
                      am.params(ctrl, paper, forces=forces, k_normal=0, k_tangential=0,
                                k_rotary=0))
        diffs.append(np.max(np.abs(np.subtract(full, none))))
        assert am.added_masses(ctrl, paper)["m_n"] == pytest.approx(
            rho * math.pi * ctrl.W**2 * ctrl.L / 4)
    assert diffs[0] > 0
    assert diffs[1] / diffs[0] == pytest.approx(0.1, rel=0.02)
    assert diffs[2] / diffs[1] == pytest.approx(0.1, rel=0.02)


def test_added_mass_only_conserves_plate_plus_fluid_energy():
    """No lift, drag or damping: kinetic energy of plate + fluid + m g z is constant, while
    the Munk moment makes the plate turn and the two kinetic energies exchange."""
    p = am.params(ctrl, forces="none")
    y0 = [0.0, 0.0, 1.0, -0.5, 0.3, 5.0]
    t, Y, _ = integration.integrate(am.rhs, y0, p, H=100.0, t_max=2.0, rtol=1e-11,
                                 atol=np.full(6, 1e-13))
    E = np.array([am.energy(y, p) for y in Y])
    scale = p.weight * np.ptp(Y[:, 1])  # the energy exchanged with gravity
    assert np.max(np.abs(E - E[0])) < 1e-9 * scale
    # not trivially conserved: the plate's own kinetic energy alone is not
    plate = [0.5 * p.m * (y[2] ** 2 + y[3] ** 2) + 0.5 * p.I * y[5] ** 2 + p.weight * y[1]
             for y in Y]
    assert np.ptp(plate) > 1e-3 * abs(E[0])


def test_munk_moment_turns_plate_broadside():
    """Moving along +x at a small incidence, no rotation: the added-mass moment increases the
    incidence (turns the plate broadside)."""
    p = am.params(ctrl, forces="none")
    for alpha in (math.radians(10), math.radians(-20)):
        y = [0, 0, 1.5, 0.0, -alpha, 0.0]  # alpha = -theta for velocity along +x
        d_alpha = -am.rhs(0.0, np.asarray(y, float), p)[5]
        assert d_alpha * alpha > 0


def test_apw_units():
    """In APW's variables the plate's mass is I*, the normal added mass 1, the rotary inertia
    (I* + 1/2)/4 for an ellipse, the weight 1, and the forms read as APW's."""
    Is = 1.7
    p = am.apw_dimensionless(Is)
    assert (p.m, p.m_n, p.m_t, p.weight) == (Is, 1.0, 0.0, 1.0)
    assert p.I + p.I_a == pytest.approx((Is + 0.5) / 4)
    assert am.apw_dimensionless(Is, inertia="rectangle").I == pytest.approx(Is / 3)
    u, v, om, th = 0.7, -0.4, 0.3, 0.2
    y = am.apw_state(u, v, om, th)
    uu, vv = am.body_velocity(y)
    assert (uu[0], vv[0]) == pytest.approx((u, v))
    q = math.hypot(u, v)
    Gamma = 2 / math.pi * (-APW.C_T * u * v / q + APW.C_R * om)
    Fu = 1 / math.pi * (APW.A - APW.B * (u * u - v * v) / q**2) * q * u
    tau = (APW.mu_1 + APW.mu_2 * abs(om)) * om
    d = am.rhs(0.0, np.asarray(y, float), p)
    c, s = math.cos(th), math.sin(th)
    a_u = d[2] * c + d[3] * s  # body-frame acceleration; du/dt = a_u + omega v
    assert a_u + om * v == pytest.approx(((Is + 1) * om * v - Gamma * v - math.sin(th) - Fu)
                                         / Is, rel=1e-12)
    assert d[5] == pytest.approx(4 / (Is + 0.5) * (-u * v - tau), rel=1e-12)


def test_apw_forms_dimensional_and_dimensionless_agree():
    """The SI plate with APW forms, expressed in APW's units, equals apw_dimensionless."""
    p = am.params(ctrl, forces="apw", k_tangential=0.0)
    a = ctrl.W / 2
    M0 = math.pi * PAPER.materials.rho * a**2 * ctrl.L  # mass unit
    U = math.sqrt(p.weight / (math.pi * PAPER.materials.rho * a * ctrl.L))
    q = am.apw_dimensionless(p.m / M0, inertia="rectangle", beta=0.0)
    y_nd = am.apw_state(0.8, -0.5, 0.4, 0.3)
    y_si = [y_nd[0] * a, y_nd[1] * a, y_nd[2] * U, y_nd[3] * U, y_nd[4], y_nd[5] * U / a]
    d_si = am.rhs(0.0, np.asarray(y_si, float), p)
    d_nd = am.rhs(0.0, np.asarray(y_nd, float), q)
    scale = [U, U, U**2 / a, U**2 / a, U / a, U**2 / a**2]
    I_rect = p.m * ctrl.W**2 / 12
    assert p.I == pytest.approx(I_rect)
    assert np.allclose(np.array(d_si) / scale, d_nd, rtol=2e-3)  # a^2 - b^2 vs a^2 in I_a


# Bad input: ValueError naming the parameter, the value given and the allowed range (each
# message is matched whole, so a check that names the wrong range or value fails the test).
@pytest.mark.parametrize("kw,message", [
    ({"k_normal": -0.1}, r"k_normal = -0\.1 is outside the allowed range \[0, 10\]"),
    ({"k_tangential": 11.0}, r"k_tangential = 11\.0 is outside the allowed range \[0, 10\]"),
    ({"k_rotary": float("nan")}, r"k_rotary = nan is not finite; the allowed range is \[0, 10\]"),
    ({"k_normal": "1"}, r"k_normal must be a real number, got '1'; the allowed range is \[0, 10\]"),
    ({"forces": "magic"}, r"forces = 'magic'; the allowed values are \('paper', 'apw', 'none'\)"),
])
def test_bad_model_options_raise(kw, message):
    with pytest.raises(ValueError, match=message):
        simulate.fly(ctrl, H=0.5, model="added_mass", model_options=kw)


@pytest.mark.parametrize("field,value,message", [
    ("C_T", -1.0, r"C_T = -1\.0 is outside the allowed range \[0, inf\)"),
    ("C_R", -0.5, r"C_R = -0\.5 is outside the allowed range \[0, inf\)"),
    ("A", float("inf"), r"A = inf is not finite; the allowed range is \[0, inf\)"),
    ("B", 2.0, r"B = 2\.0 is outside the allowed range \[0, 1\.4\]"),
    ("B", -0.1, r"B = -0\.1 is outside the allowed range \[0, 1\.4\]"),
    ("mu_1", -0.1, r"mu_1 = -0\.1 is outside the allowed range \[0, inf\)"),
    ("mu_2", float("nan"), r"mu_2 = nan is not finite; the allowed range is \[0, inf\)"),
])
def test_bad_apw_coefficients_raise(field, value, message):
    with pytest.raises(ValueError, match=message):
        dataclasses.replace(APW, **{field: value})


def test_apw_forms_must_be_apwforms():
    with pytest.raises(ValueError, match=r"apw = \{'C_T': 1\.2\}; the allowed values are APWForms"):
        am.params(ctrl, forces="apw", apw={"C_T": 1.2})


def test_apw_forces_need_a_plate_heavier_than_air():
    heavy_air = with_rho(ctrl.mass / (ctrl.h * ctrl.W * ctrl.L) * 1.01)
    with pytest.raises(ValueError, match=r"weight less buoyancy = -[0-9.e-]+ is outside the "
                                         r"allowed range \(0, inf\) N"):
        am.params(ctrl, heavy_air, forces="apw")
    assert am.params(ctrl, forces="apw").weight > 0  # the real wing passes


def test_bad_wing_inertia_raises():
    with pytest.raises(ValueError,
                       match=r"I = -1\.0 is outside the allowed range \(0, inf\) kg m\^2"):
        am.params(ctrl, I=-1.0)


@pytest.mark.parametrize("kw,message", [
    ({"I_star": 0.0}, r"I_star = 0\.0 is outside the allowed range \(0, 1000\]"),
    ({"I_star": -2}, r"I_star = -2 is outside the allowed range \(0, 1000\]"),
    ({"I_star": 1.0, "beta": 1.5}, r"beta = 1\.5 is outside the allowed range \[0, 1\)"),
    ({"I_star": 1.0, "beta": -0.1}, r"beta = -0\.1 is outside the allowed range \[0, 1\)"),
    ({"I_star": 1.0, "inertia": "disk"},
     r"inertia = 'disk'; the allowed values are \('ellipse', 'rectangle'\)"),
])
def test_bad_apw_dimensionless_raise(kw, message):
    with pytest.raises(ValueError, match=message):
        am.apw_dimensionless(**kw)


def test_edge_values_are_accepted():
    """The ends of each allowed range are physical and must pass."""
    am.params(ctrl, k_normal=0.0, k_tangential=am.K_MAX, k_rotary=0.0)
    am.apw_dimensionless(am.I_STAR_MAX, beta=0.0)
    dataclasses.replace(APW, B=APW.A, mu_1=0.0, mu_2=0.0, C_T=0.0)


def test_model_options_only_for_added_mass():
    with pytest.raises(ValueError, match="model_options"):
        simulate.fly(ctrl, H=0.5, model="rigid", model_options={"k_normal": 1})


@pytest.mark.parametrize("name", ["C_L", "C_R", "C_D", "e", "mu"])
def test_bad_paper_coefficients_raise(name):
    with pytest.raises(ValueError, match=name):
        simulate.fly(ctrl, H=0.5, model="added_mass", paper=PAPER.with_aero(**{name: -1.0}))


# ---------------------------------------------------------------- peer and APW checks
def test_section_period_finds_the_period_or_none():
    from flexwing import studies

    assert studies.added_mass.section_period([6.4] * 20) == 1
    assert studies.added_mass.section_period([5.8, 7.5] * 10) == 2
    assert studies.added_mass.section_period([14.9, 6.1, 5.7] * 8) == 3
    assert studies.added_mass.section_period(rng.uniform(5, 15, size=40)) is None
    assert studies.added_mass.section_period([6.4] * 3) is None  # too few crossings to tell


def test_fixed_points_are_apws_formulas():
    """flexwing's rhs, solved for steady descent, gives APW's V and W (formulas, not fits)."""
    from flexwing import studies

    for I_star in (0.5, 1.2191, 3.0):
        assert studies.added_mass.edge_on_speed(I_star) == pytest.approx(
            math.sqrt(math.pi / (APW.A - APW.B)), rel=1e-10)
        assert studies.added_mass.broadside_speed(I_star) == pytest.approx(
            math.sqrt(math.pi / (APW.A + APW.B)), rel=1e-10)


def test_stable_edge_on_eigenvalue_is_the_decoupled_one():
    """lambda_s = -2 sqrt((A - B)/pi) / I* (the u direction decouples at the edge-on point)."""
    from flexwing import studies

    for I_star in (1.0, 1.2191, 2.0):
        ev = studies.added_mass.edge_on_eigenvalues(I_star)
        assert ev["lambda_s"] == pytest.approx(-2 * math.sqrt((APW.A - APW.B) / math.pi) / I_star,
                                               rel=1e-6)


def test_peer_and_apw_checks_are_reproduced():
    """Every run-the-peer row (peer.run.*) and every APW published-result row (peer.apw.*)
    gets the verdict 'reproduced' (computed by the registry, never typed)."""
    from flexwing.registry import claims

    rows = [c for c in claims.load() if c.id.startswith(("peer.run.", "peer.apw."))]
    assert len(rows) >= 30
    df = claims.evaluate(rows)
    bad = df[df["verdict"] != "reproduced"][["id", "flexwing", "verdict"]]
    assert bad.empty, bad.to_string()


def test_what_if_level_merges_only_the_irregular_regimes():
    from flexwing.studies import added_mass as am_study

    assert am_study.coarse_regime("chaotic") == am_study.coarse_regime("periodic mixture")
    assert {am_study.coarse_regime(r) for r in am_study.FINE_REGIMES} == {
        "fluttering", "tumbling, period one", "tumbling, period two", "irregular", "other"}
    with pytest.raises(ValueError, match="regime"):
        am_study.coarse_regime("tumbling")
