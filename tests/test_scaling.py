"""Scaling laws: each derivation against an independent check and its units."""

import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad
from sympy.physics import units as u

from flexwing.base import notation
from flexwing.derive import scaling as S
from flexwing.paper import designs, quoted
from flexwing.paper.constants import PAPER


def test_velocity_scale_balances_weight():
    V = S.evaluate(S.velocity_scale())
    mat, pl = PAPER.materials, PAPER.planform
    weight = mat.rho_s * mat.h * pl.L * pl.W * mat.g
    assert 0.5 * mat.rho * V**2 * pl.L * pl.W == pytest.approx(weight)
    assert V == pytest.approx(designs.control().V_g)


@pytest.mark.parametrize("expr, unit", [
    (lambda: S.velocity_scale(), u.m / u.s),
    (lambda: S.cauchy_number(), 1),
    (lambda: S.derive_cauchy_number().result, 1),
    (lambda: S.moment_ratio("flexible_tips"), 1),
    (lambda: S.moment_ratio("flexible_base"), 1),
    (lambda: S.derive_moment_ratio("flexible_base").m_aero, u.N * u.m),
    (lambda: S.derive_moment_ratio("flexible_base").m_inertia, u.N * u.m),
    (lambda: S.buckling_number(), 1),
    (lambda: S.derive_tau_linear().result, u.s),
    (lambda: S.derive_tau_angular().result, u.s),
    (lambda: S.derive_transition().result, 1),
    (lambda: S.derive_hinge_stiffness().result, u.N * u.m),
])
def test_derived_units(expr, unit):
    assert S.same_units(expr(), unit)


def test_units_check_can_fail():
    """The printed Cy and base M_aero are caught with the wrong units."""
    assert S.units_of(S.PRINTED["Cy"]) == 1 / u.m
    assert not S.same_units(S.PRINTED["base_M_aero"], u.N * u.m)
    assert not S.is_dimensionless(S.velocity_scale())


@pytest.mark.parametrize("family", ["flexible_tips", "flexible_base"])
@pytest.mark.parametrize("lam", [0.1, 0.5, 0.9])
def test_moments_by_quadrature(family, lam):
    """The symbolic moments equal a numerical integral of the loads (no sympy)."""
    mat, pl = PAPER.materials, PAPER.planform
    V_g = designs.control().V_g
    L, W, h_f, n = pl.L, pl.W, mat.h_f, mat.n
    a = mat.g
    L_f = L * (1 - lam)
    if family == "flexible_tips":
        span, thick = L_f / 2, (lambda s: h_f)
    else:
        span, thick = L / 2, (lambda s: h_f if s < L_f / 2 else h_f * (1 + n / lam))
    m_aero = quad(lambda s: 0.5 * mat.rho * V_g**2 * W * s, 0, span)[0]
    m_in = quad(lambda s: mat.rho_s * (a + mat.g) * W * thick(s) * s, 0, span,
                points=[L_f / 2] if family == "flexible_base" else None)[0]
    d = S.derive_moment_ratio(family)
    vals = {"lambda": lam, "L_f": L_f}
    assert S.evaluate(d.m_aero, **vals) == pytest.approx(m_aero, rel=1e-9)
    assert S.evaluate(d.m_inertia, **vals) == pytest.approx(m_in, rel=1e-9)
    assert S.evaluate(d.result, **vals) == pytest.approx(m_aero / m_in, rel=1e-9)


def test_moment_ratio_limits():
    tips, base = S.moment_ratio("flexible_tips"), S.moment_ratio("flexible_base")
    # a = g, n = 2: the paper's 3/2 for any lambda
    assert sp.simplify(tips.subs({S.a: S.g, S.n: 2}) - sp.Rational(3, 2)) == 0
    # lambda = 1: a flexible base with no flexible part still carries the uniform wing's load,
    # so its ratio is that of a uniform three-sheet half-wing, (n+1)/((1+a/g)(1+n))
    assert sp.simplify(base.subs(S.lam, 1) - S.g / (S.a + S.g)) == 0
    # no extra sheets (n -> 0): a single sheet, both families give g/(a+g)
    assert sp.simplify(base.subs(S.n, 0) - S.g / (S.a + S.g)) == 0
    assert S.evaluate(S.bending_flip_ratio()) == pytest.approx(7 / 4)


def test_printed_supplement_ratios_agree():
    assert S.printed_ratio("base_ratio", S.moment_ratio("flexible_base")) == pytest.approx(1)
    assert S.printed_ratio("tips_ratio", S.moment_ratio("flexible_tips")) == pytest.approx(1)
    assert S.printed_ratio("base_M_aero", S.derive_moment_ratio("flexible_base").m_aero) == \
        pytest.approx(1 / PAPER.planform.L)


def test_beam_eigenvalues():
    assert S.free_free_eigenvalue() == pytest.approx(4.730040744862704, abs=1e-10)
    assert S.clamped_free_eigenvalue() == pytest.approx(1.8751040687119611, abs=1e-10)


def test_buckling_number_is_beam_frequency_parameter():
    """N_b = beta_1 ell exactly when Omega is the free beam's first bending frequency."""
    ell = 0.1
    mat, W = PAPER.materials, PAPER.planform.W
    B = mat.E * W * mat.h_f**3 / 12
    beta1 = S.free_free_eigenvalue()
    omega1 = (beta1 / ell) ** 2 * math.sqrt(B / (mat.rho_s * mat.h_f * W))
    assert S.evaluate(S.buckling_number(), Omega=omega1, ell=ell) == pytest.approx(beta1)


def test_time_scales_and_crossover():
    tau_l = S.evaluate(S.derive_tau_linear().result)
    assert tau_l == pytest.approx(quoted.value("s_chord.tau_linear"), abs=0.005)
    I_x = S.evaluate(S.derive_transition().result)
    tau_a = S.evaluate(S.derive_tau_angular().result, **{"I^*": I_x})
    assert tau_a == pytest.approx(tau_l, rel=1e-12)
    # tau_linear does not depend on I*, tau_angular is linear in it
    assert S.I_star not in S.derive_tau_linear().result.free_symbols
    assert sp.diff(S.derive_tau_angular().result, S.I_star, 2) == 0
    # the supplement's printed formula (degrees) equals the derivation
    assert S.printed_ratio("transition", S.derive_transition().result) == pytest.approx(1)
    assert S.printed_ratio("transition_main", S.derive_transition().result) == \
        pytest.approx(math.pi)


def test_hinge_stiffness_derivation():
    K = S.derive_hinge_stiffness().result
    assert sp.simplify(K - 4 * S.E * S.J / S.L_hat) == 0


def test_every_derivation_renders_latex():
    for d in (S.derive_velocity_scale(), S.derive_cauchy_number(),
              S.derive_moment_ratio("flexible_tips"), S.derive_moment_ratio("flexible_base"),
              S.derive_buckling_number(), S.derive_tau_linear(), S.derive_tau_angular(),
              S.derive_transition(), S.derive_hinge_stiffness(), S.derive_bending_flip()):
        tex = d.latex()
        assert tex.startswith(r"\begin{array}")
        assert tex.count(r"\text{") >= len(d.steps) >= 1
        # typeset as a textbook would: no ASCII names, words only inside \text{}
        assert notation.ascii_words(tex) == [], (d.title, notation.ascii_words(tex))
        assert notation.ascii_words(d.result_latex()) == []
        assert d.label and d.result_latex() in tex


def test_bad_inputs():
    with pytest.raises(ValueError, match="family"):
        S.derive_moment_ratio("flexible_everything")
    with pytest.raises(ValueError, match="no value for symbol"):
        S.evaluate(S.buckling_number())


# --- a referee's questions ------------------------------------------------------------------
def test_self_consistent_moment_ratio():
    """With a = (pLW - mg)/m the ratio is n+1 for tips, (n+1)/(1+n(2-lambda)) for a base,
    1 for a uniform plate, at any speed; the paper's closure gives the uniform plate 1/2."""
    import sympy as sp

    tips = S.moment_ratio_consistent("flexible_tips")
    base = S.moment_ratio_consistent("flexible_base")
    assert sp.simplify(tips - (S.n + 1)) == 0
    assert sp.simplify(base - (S.n + 1) / (1 + S.n * (2 - S.lam))) == 0
    assert S.moment_ratio_consistent("control") == 1
    assert S.moment_ratio_uniform_paper_closure() == sp.Rational(1, 2)
    for expr in (tips, base):
        assert S.V not in expr.free_symbols and S.a not in expr.free_symbols
    # at n = 2: 3 and 3/(5 - 2 lambda); the base's margin vanishes at lambda = 1
    assert S.evaluate(tips) == pytest.approx(3.0)
    for lam in (0.05, 0.5, 0.9, 1.0):
        assert S.evaluate(base, **{"lambda": lam}) == pytest.approx(3 / (5 - 2 * lam))
    # the paper's a = g closure is the same expression divided by 1 + a/g = 2
    paper = S.moment_ratio("flexible_base").subs(S.a, S.g)
    assert sp.simplify(base / paper - 2) == 0
    with pytest.raises(ValueError, match="family"):
        S.derive_moment_ratio_consistent("thick_edges")


def test_divergence_thresholds():
    """The hinge model folds at K = I_x Omega^2: N_c = 12^(1/4) for a tip, near the cantilever's
    1.875 and far below the free-free 4.730; a base's N_c falls with lambda, and doubling K
    raises it by 2^(1/4)."""
    tips = S.divergence_threshold("flexible_tips")
    assert tips == pytest.approx(12 ** 0.25, rel=1e-12)
    assert abs(tips - S.clamped_free_eigenvalue()) < 0.02
    assert S.free_free_eigenvalue() == pytest.approx(4.730040745, rel=1e-9)
    base = [S.divergence_threshold("flexible_base", lam) for lam in (0.05, 0.25, 0.5, 0.75)]
    assert all(b1 > b2 for b1, b2 in zip(base, base[1:], strict=False))
    # a vanishing rigid part: I_x -> sigma W (1 + 3n) L^3/24, N_c^4 -> 96/(1 + 3n)
    assert S.divergence_threshold("flexible_base", 1e-9) == pytest.approx((96 / 7) ** 0.25,
                                                                          rel=1e-6)
    assert S.divergence_threshold("flexible_base", 0.5, 2) == pytest.approx(
        2 ** 0.25 * S.divergence_threshold("flexible_base", 0.5), rel=1e-12)


def test_divergence_threshold_matches_the_wing_designs():
    """N_c from the closed form equals the buckling number at Omega = sqrt(K / I_x) of the
    designs' own K and I_x (at the paper's sheet density)."""
    import math

    from flexwing.paper import designs
    from flexwing.paper.constants import PAPER

    for fam in designs.SPANWISE:
        for lam in (0.1, 0.4, 0.7):
            w = designs.FACTORIES[fam](lam)
            I_x = w.I_x * PAPER.materials.rho_s / w.rho_eff
            Om = math.sqrt(w.K / I_x)
            nb = S.evaluate(S.buckling_number(), Omega=Om, ell=w.L_hat)
            nc = S.divergence_threshold(fam, lam if fam == "flexible_base" else None)
            assert nb == pytest.approx(nc, rel=1e-9), (fam, lam)


def test_added_mass_and_broadside_speed_scales():
    """Context numbers: normal added mass about 15 % of m; V_g is the C_D = 1 speed."""
    from flexwing.paper.constants import PAPER

    ma = S.evaluate(S.ADDED_MASS_NORMAL)
    assert 0.10 < ma / PAPER.planform.m < 0.20
    assert S.evaluate(S.broadside_speed(1)) == pytest.approx(PAPER.materials.V_g, rel=1e-12)


# --- centre-of-mass-consistent thresholds -----------------------------------------------------
def test_free_body_thresholds_reduce_to_the_hinge_on_axis_forms_for_a_heavy_body():
    """Limit: as the rigid middle's mass grows without bound (n -> oo for the tips) the spin
    axis stays on the hinge line and the free-body threshold is the hinge-on-axis 12^(1/4)."""
    nb4 = S.derive_divergence_threshold_free("flexible_tips").result ** 4
    assert sp.limit(nb4, S.n, sp.oo) == 12
    d = S.derive_divergence_threshold_free("flexible_base")
    lhs, moment = d.steps[3][1].lhs, d.steps[3][1].rhs
    assert str(lhs) == "M_centrif"
    m_ = sp.Symbol("m")
    on_axis = sp.limit(moment, m_, sp.oo)
    assert sp.simplify(on_axis - sp.Symbol("I_x") * S.Omega**2 * sp.sin(S.gamma)
                       * sp.cos(S.gamma)) == 0


def test_free_base_inertia_is_each_halfs_central_inertia_without_a_rigid_part():
    """Closed form: at L_r/L = 1 a base half is a uniform bar of length L/2 and mass m/2, whose
    inertia about its own centre is (m/2)(L/2)^2/12."""
    i_eff = S.derive_divergence_threshold_free("flexible_base").equation("inertia-free-base")[1]
    m = S.rho_s * (S.n + 1) * S.h_f * S.L * S.W
    assert sp.simplify(i_eff.subs(S.lam, 1) - (m / 2) * (S.L / 2) ** 2 / 12) == 0


def test_free_body_centrifugal_moment_numerically():
    """Independent check: point masses along a deflected base half at a finite gamma, the spin
    axis through the numerically found centre of mass, the moment about the hinge summed."""
    lam, gam, Om = 0.4, 0.35, 40.0
    vals = S.symbol_values()
    L, W, sigma, n = vals[S.L], vals[S.W], vals[S.rho_s] * vals[S.h_f], vals[S.n]
    N = 200000
    s = (np.arange(N) + 0.5) * (L / 2) / N
    dm = np.where(s < (1 - lam) * L / 2, sigma, sigma * (1 + n / lam)) * W * (L / 2) / N
    z = s * np.sin(gam)
    z_G = 2 * np.sum(dm * z) / (2 * np.sum(dm))  # two mirror halves, nothing else
    moment = np.sum(dm * Om**2 * (z - z_G) * s * np.cos(gam))
    i_eff = S.derive_divergence_threshold_free("flexible_base").equation("inertia-free-base")[1]
    expect = Om**2 * np.sin(gam) * np.cos(gam) * S.evaluate(i_eff, **{"lambda": lam})
    assert moment == pytest.approx(expect, rel=1e-4)


def test_end_load_stiffness_limits_and_the_base_form():
    k = S.derive_end_load_stiffness().result
    a_r, ell = sp.Symbol("a_r", positive=True), sp.Symbol("ell", positive=True)
    assert sp.simplify(k.subs(a_r, 0) - 3 * S.E * S.J / ell) == 0  # end shear alone
    assert sp.simplify(sp.limit(k, a_r, sp.oo) - S.E * S.J / ell) == 0  # end moment alone
    kb = S.derive_end_load_stiffness_base().result * (1 - S.lam) * S.L / (S.E * S.J)
    assert sp.limit(kb, S.lam, 0) == 6 and sp.limit(kb, S.lam, 1) == 2
    assert 0 < S.end_load_stiffness_matches_paper() < 1


def test_end_load_stiffness_numerically():
    """Independent check: the load point's deflection of a clamped sheet under a load V at a_r
    beyond its end, by integrating the curvature M(x)/EJ twice (trapezoids)."""
    EJ, ell, a_r, V = 2.0e-4, 0.03, 0.02, 0.1
    x = np.linspace(0, ell, 200001)
    curv = V * (ell + a_r - x) / EJ
    slope = np.concatenate([[0], np.cumsum((curv[1:] + curv[:-1]) / 2 * np.diff(x))])
    w = np.concatenate([[0], np.cumsum((slope[1:] + slope[:-1]) / 2 * np.diff(x))])
    zeta = w[-1] + a_r * slope[-1]
    k_num = V * (ell + a_r) ** 2 / zeta
    k = S.derive_end_load_stiffness().result
    sym = {sp.Symbol("a_r", positive=True): a_r, sp.Symbol("ell", positive=True): ell}
    assert float(k.subs(sym).subs(S.E * S.J, EJ).subs({S.E: EJ, S.J: 1})) == pytest.approx(
        k_num, rel=1e-6)


def test_heavy_end_threshold_numerically():
    """Independent check of the pure-couple argument: two degrees of freedom of the sheet's end
    (deflection delta, slope phi), the sheet's end stiffness matrix, the centrifugal stiffness
    of a rigid end of point masses about the free body's centre of mass (finite differences of
    its centrifugal potential); the lowest Omega^2 of the pair against E J/(ell I_G)."""
    EJ, ell, half, m_r = 3.0e-4, 0.03, 0.04, 2.0e-3
    kb = EJ / ell**3 * np.array([[12, -6 * ell], [-6 * ell, 4 * ell**2]])
    r = (np.arange(4000) + 0.5) * half / 4000
    dm = np.full_like(r, m_r / r.size)

    def potential(q):  # -1/2 sum dm (z - z_G)^2 per Omega^2, G of the two mirror ends
        z = q[0] + r * q[1]
        z_G = np.sum(dm * z) / np.sum(dm)
        return -0.5 * np.sum(dm * (z - z_G) ** 2)

    h, hess = 1e-4, np.zeros((2, 2))
    for i in range(2):
        for j in range(2):
            e_i, e_j = np.eye(2)[i] * h, np.eye(2)[j] * h
            hess[i, j] = (potential(e_i + e_j) - potential(e_i - e_j) - potential(e_j - e_i)
                          + potential(-e_i - e_j)) / (4 * h * h)
    # K_b q = Omega^2 C q with C = -hess (destabilising, positive semidefinite)
    C = -hess
    w = np.linalg.eigvals(np.linalg.solve(kb, C))
    om2 = 1 / max(w.real)
    I_G = m_r * half**2 / 12
    assert om2 == pytest.approx(EJ / (ell * I_G), rel=1e-5)


def test_what_the_scaling_page_says_about_the_fold():
    """The scaling chapter's sentences: about G a flexible base folds at 50 rad/s only below a
    ratio far under the smallest built one (0.05), with heavy ends not at all, and every
    free-body threshold lies above the hinge-on-axis one."""
    Om = PAPER.scaling.Omega_max
    free = S.fold_range(lambda x: S.divergence_threshold_free("flexible_base", x), Om)
    assert free is not None and free[0] <= 0.01 and free[1] < min(designs.TABLE1_SPANWISE_RATIOS)
    assert S.fold_range(S.divergence_threshold_end_load, Om) is None
    axis = S.fold_range(lambda x: S.divergence_threshold("flexible_base", x), Om)
    assert axis[1] > 0.5
    for lam in (0.05, 0.25, 0.5, 0.75, 0.95):
        assert S.divergence_threshold_free("flexible_base", lam) > S.divergence_threshold(
            "flexible_base", lam)
        assert S.divergence_threshold_free("flexible_tips", lam) > S.divergence_threshold(
            "flexible_tips", lam)
