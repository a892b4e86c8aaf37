"""The central-claim study: the budget's beam formulas against closed forms and the stiffness
chapter, the reduced-velocity scaling that the go/no-go bound rests on, the resolution formula
against a simulated t test, the meandering-vortex averages against direct quadrature, and bad
input."""

import math

import numpy as np
import pytest

from flexwing import studies
from flexwing.models import stiffness
from flexwing.paper import designs
from flexwing.paper.constants import PAPER

cc = studies.central_claim


def test_vacuum_frequency_is_the_stiffness_chapters_beam_at_the_flown_density():
    L = 0.03
    wing = designs.flexible_tips(0.5)
    assert cc.frequency(L, air=False) == pytest.approx(
        stiffness.beam_frequency(L, rho_s=wing.rho_eff), rel=1e-12)


def test_added_mass_lowers_every_frequency_by_the_strip_theory_factor():
    mu = PAPER.materials.rho * math.pi * PAPER.planform.W / (4 * designs.flexible_tips(0.5).sigma_f)
    assert cc.added_mass_ratio() == pytest.approx(mu, rel=1e-12)
    for L in (0.01, 0.03, 0.057):
        assert cc.frequency(L) / cc.frequency(L, air=False) == pytest.approx(
            1 / math.sqrt(1 + mu), rel=1e-12)


def test_static_deflection_is_the_uniform_load_cantilever():
    U, L = 1.7, 0.02
    q = 0.5 * PAPER.materials.rho * U**2 * PAPER.aero.C_D * PAPER.planform.W
    EJ = PAPER.materials.E * PAPER.planform.W * PAPER.materials.h_f**3 / 12
    assert cc.static_deflection(U, L) == pytest.approx(q * L**4 / (8 * EJ), rel=1e-12)
    assert cc.static_deflection(2 * U, L) == pytest.approx(4 * cc.static_deflection(U, L))


def test_reduced_velocity_scales_as_U_L_squared_so_the_bound_needs_no_frequency():
    a = cc.reduced_velocity(1.0, 0.02)
    assert cc.reduced_velocity(2.0, 0.04) == pytest.approx(8 * a, rel=1e-12)
    lam = cc.excluded_above()
    L_hat = cc.tip_length(lam)
    # at the bound the tip in flight has exactly the quiet anchor's reduced velocity
    assert cc.reduced_velocity(cc.flight_speed(), L_hat) == pytest.approx(
        cc.anchor_reduced_velocities()["quiet"], rel=1e-9)
    assert cc.reading(cc.reduced_velocity(cc.flight_speed(), cc.tip_length(lam + 0.05))) == \
        "excluded"
    assert cc.reading(cc.anchor_reduced_velocities()["flutter"]) == "possible"


def test_quiet_speed_puts_the_tip_at_the_anchor():
    lam = 0.75
    U = cc.quiet_speed_of(lam)
    assert cc.reduced_velocity(U, cc.tip_length(lam)) == pytest.approx(
        cc.anchor_reduced_velocities()["quiet"], rel=1e-9)


def test_detectable_difference_has_the_stated_power_in_a_simulated_t_test():
    """Draw 7 + 7 normal ranges that differ by the detectable difference: a two-sided t test at
    5 % must reject in about 80 % of the experiments."""
    from scipy.stats import ttest_ind

    cv = 0.05
    delta = cc.detectable_difference(cv)
    rng = np.random.default_rng(1)
    n_exp = 4000
    a = rng.normal(1.0, cv, (n_exp, 7))
    b = rng.normal(1.0 + delta, cv, (n_exp, 7))
    power = np.mean(ttest_ind(a, b, axis=1).pvalue < 0.05)
    assert power == pytest.approx(0.80, abs=0.03)


def test_glide_law_spread():
    assert cc.range_spread(1.0, 45.0) == pytest.approx(2 * math.radians(1.0), rel=1e-12)


def test_meander_averages_against_direct_quadrature():
    rc, A = 0.3, 0.8  # in units of R
    # direct: average over the phase of the Gaussian's mass inside the unit circle
    r = np.linspace(0, 1, 801)
    th = np.linspace(0, 2 * np.pi, 801)
    Rg, Tg = np.meshgrid(r, th)
    X, Y = Rg * np.cos(Tg), Rg * np.sin(Tg)
    vals = []
    for phi in np.linspace(0, np.pi, 201):
        d = A * abs(math.sin(phi))
        w = np.exp(-((X - d) ** 2 + Y**2) / rc**2) / (math.pi * rc**2) * Rg
        vals.append(np.trapezoid(np.trapezoid(w, r, axis=1), th))
    direct = np.trapezoid(vals, np.linspace(0, np.pi, 201)) / np.pi
    assert cc.meander_circulation(A, rc) == pytest.approx(direct, rel=2e-3)
    assert cc.meander_circulation(0.0, 0.1) == pytest.approx(1 - math.exp(-100), rel=1e-9)
    # the mean field's peak: exp(-k) I_0(k) against the phase average of exp(-(A sin phi)^2/rc^2)
    phi = np.linspace(0, np.pi, 20001)
    assert cc.meander_peak(1.3) == pytest.approx(
        np.trapezoid(np.exp(-(1.3 * np.sin(phi)) ** 2), phi) / np.pi, rel=1e-6)


def test_meander_amplitude_gives_the_deficit():
    a = cc.meander_amplitude_for(0.3, 0.25)
    base = cc.meander_circulation(0.0, 0.25)
    assert cc.meander_circulation(a, 0.25) / base == pytest.approx(0.7, abs=1e-5)


@pytest.mark.parametrize("call, name", [
    (lambda: cc.frequency(-0.01), "L_hat"),
    (lambda: cc.reduced_velocity(0.0, 0.01), "U"),
    (lambda: cc.detectable_difference(0.05, n=1), "n"),
    (lambda: cc.detectable_difference(-0.05), "cv"),
    (lambda: cc.meander_circulation(-1.0, 0.2), "A_over_R"),
    (lambda: cc.flexibility_effect("rigid"), "model"),
    (lambda: cc.budget_row(0.33), "L_r/L"),
    (lambda: cc.calibrated_effect("range (m)"), "column"),
])
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_rigid_tip_control_flies_the_control_in_every_model():
    df = studies.central_claim.rigid_tip_control().set_index("model")
    assert set(df.index) == {"rigid", "added_mass", "articulated", "coupled"}
    assert (df["layout effect (%)"].abs() < 0.01).all()
    # the flexible wing differs from its rigid-tip twin in the hinged models
    assert (df.loc[["articulated", "coupled"], "flexibility effect (%)"].abs() > 0).all()


def test_rigid_tip_twin_in_the_calibrated_model_is_each_draws_control():
    """Under the draws where the stiffened twin is flown, it converges to the rigid plate, which
    with equal mass and I is the control of that draw (to the printed bound, 1e-3 %); the
    flexible column is the calibration's own tip wing, and the weights are the calibration's."""
    df = cc.rigid_tip_calibrated()
    pred = studies.calibration.predictive()
    ok = df["weight"] > 0
    assert ok.sum() >= len(df) // 2
    flown = df["rigid tips, flown (m)"].notna()
    assert flown.sum() == min(cc.TWIN_DRAWS, ok.sum()) and not (flown & ~ok).any()
    assert (df.loc[flown, "layout effect (%)"].abs() < 1e-3).all()
    assert cc.layout_effect_calibrated_max() < 1e-3
    assert df["flexible tips (m)"].equals(pred["tips_range"])
    assert df["weight"].sum() == pytest.approx(1.0)
    lo, med, hi = cc.calibrated_effect()
    assert lo <= med <= hi
    # against the flown twin, the flexible wing's gain is the one against the control
    against_twin = 100 * (df["flexible tips (m)"] / df["rigid tips, flown (m)"] - 1)
    assert (against_twin[flown] - df.loc[flown, "flexibility effect (%)"]).abs().max() < 1e-3
    # the flexible wing's gain over its rigid twin is the calibration's gain over the control
    gain = studies.calibration.tip_gain()
    assert med == pytest.approx(gain["median"], abs=0.01)
