"""The calibration of the force coefficients (flexwing.studies.calibration): validated inputs,
the zero-likelihood rule, the emulator, the chain's convergence, and the predictive verdicts."""

import math
from dataclasses import replace

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402

from flexwing.present import figures, figures_calibration  # noqa: E402
from flexwing.registry import claims  # noqa: E402
from flexwing.studies import calibration as cal  # noqa: E402

figures.apply_style()


# ------------------------------------------------------------------- inputs and bad input
def test_data_are_validated_with_names():
    bad = replace(cal.DATA[0], sigma=-1.0)
    with pytest.raises(ValueError, match="datum beta sigma = -1.0"):
        cal.check_data((bad,))
    box = replace(cal.DATA[1], low=2.0, high=1.0)
    with pytest.raises(ValueError, match="datum V high = 1.0 is outside"):
        cal.check_data((box,))
    with pytest.raises(ValueError, match="datum quantity"):
        cal.check_data((replace(cal.DATA[0], quantity="range"),))
    with pytest.raises(ValueError, match="empty"):
        cal.check_data(())


def test_prior_is_validated_with_names():
    with pytest.raises(ValueError, match="prior factor = 1.0 is outside"):
        cal.check_prior(1.0)
    assert cal.check_prior(2.0) == 2.0


def test_bad_coefficients_raise_naming_them():
    theta = cal.centre().copy()
    theta[3] = 0.7
    with pytest.raises(ValueError, match="e = 0.7"):
        cal.forward(theta)


def test_a_wing_that_does_not_tumble_has_zero_likelihood_not_nan():
    """No lift torque and no rotational lift: the plate does not tumble. The rule gives
    ln L = -inf with the reason, never NaN and never an exception."""
    theta = cal.centre().copy()
    theta[3] = 0.0  # e: no lever arm
    out = cal.forward(theta)
    assert out["status"] != "ok" and ("tumbl" in out["status"] or "periodic" in out["status"])
    ll = cal.log_likelihood({k: out[k] for k in cal.OUTPUTS})
    assert ll == -np.inf and not np.isnan(ll)


def test_likelihood_prefers_the_data():
    near = cal.log_likelihood({"beta": 43.0, "V": 1.7, "Omega": 44.0})
    far = cal.log_likelihood({"beta": 49.0, "V": 1.7, "Omega": 44.0})
    out_of_box = cal.log_likelihood({"beta": 43.0, "V": 2.5, "Omega": 44.0})
    assert near > far + 10 and near > out_of_box + 10


def test_prior_bounds_the_lever_arm_on_the_plate():
    u = np.zeros((2, 5))
    u[1, 3] = math.log(0.51 / 0.18)
    lp = cal.log_prior(u)
    assert np.isfinite(lp[0]) and lp[1] == -np.inf


# ------------------------------------------------------------------------------- emulator
def test_emulator_reproduces_a_cubic_exactly():
    rng = np.random.default_rng(3)
    lo, hi = -np.ones(5), np.ones(5)
    u = rng.uniform(lo, hi, (200, 5))
    y = 1 + u[:, 0] ** 3 - 2 * u[:, 1] * u[:, 2] + 0.5 * u[:, 4]
    tab = pd.DataFrame({"status": "ok", "beta": y, "V": y, "Omega": y})
    em = cal.fit_emulator(u, tab, lo, hi)
    assert em.rms["beta"] < 1e-10
    x = rng.uniform(lo, hi, (5, 5))
    assert em(x)["beta"] == pytest.approx(1 + x[:, 0] ** 3 - 2 * x[:, 1] * x[:, 2] + 0.5 * x[:, 4])
    quad = cal.fit_emulator(u, tab, lo, hi, degree=2)
    assert quad.rms["beta"] > 0.05  # a quadratic cannot: the test can fail


def test_decimals_follow_the_monte_carlo_error():
    assert cal.decimals_for(0.3) == 0
    assert cal.decimals_for(0.02) == 1
    assert cal.decimals_for(0.004) == 2


# ---------------------------------------------------------------------- the calibration
@pytest.fixture(scope="module")
def result():
    return cal.calibrate()


def test_chain_has_converged(result):
    """emcee's rule: a chain at least 50 integrated autocorrelation times long; and enough
    effective samples for the printed medians."""
    s = result["summary"]
    assert np.all(s["steps_per_tau"] >= 50), s["steps_per_tau"]
    assert np.all(s["ess"] >= 1000), s["ess"]
    assert 0.1 < s["acceptance"] < 0.9


def test_importance_weights_keep_most_draws(result):
    assert result["ess_weights"] > cal.N_DRAWS / 2


def test_calibrated_control_meets_its_data():
    lo, med, hi = cal.model_quantiles("beta")
    assert 41.0 < med < 45.0
    _, V, _ = cal.model_quantiles("V")
    assert 1.5 < V < 1.9


def test_identifiability_table_names_every_coefficient(result):
    t = cal.posterior_table(result)
    assert list(t["parameter"]) == list(cal.PARAMETERS)
    assert set(t["identified"]) <= {"by the data", "partly", "left to the prior"}
    c = cal.correlations(result)
    assert np.allclose(np.diag(c), 1.0) and np.allclose(c, c.T)


def test_tip_gain_is_the_flown_draws():
    g = cal.tip_gain()
    df = cal.predictive()
    ok = df[df["weight"] > 0]
    assert g["max"] == pytest.approx(ok["gain"].max())
    assert g["low"] <= g["median"] <= g["high"]


# ------------------------------------------------------------------------ verdicts at 95 %
def test_every_banded_row_is_a_measurement_with_a_verdict():
    import re

    from flexwing.registry import checks

    banded = [c for c in claims.load() if c.predictive]
    # a row that restates a measured number carries that number's band: the same compute
    restating = {}
    for c in banded:
        m = re.fullmatch(r"checks\.predictive_95\('([^']+)'\)", c.predictive)
        if m and m.group(1) != c.id:
            restating[c.id] = m.group(1)
    for rid, ref in restating.items():
        assert ref in cal.MEASUREMENT_ROWS and claims.get(ref).compute == claims.get(rid).compute
    assert {c.id for c in banded} == (set(cal.MEASUREMENT_ROWS) | set(checks.DRAW_MEASURES)
                                      | set(restating))
    assert all(c.kind == "measurement" for c in banded)
    df = claims.evaluate(banded)
    assert (df["pi95 low"] <= df["pi95 high"]).all()  # a trend may have one value per draw
    assert df["verdict 95%"].isin(["consistent at 95 %", "inconsistent at 95 %"]).all()
    other = claims.evaluate([claims.get("design.mass")])
    assert other["verdict 95%"].iloc[0] == ""


def test_band_verdict_uses_the_papers_wording():
    c = claims.get("model.acceleration")  # "of the order of g": a factor 3 either way
    assert claims.stated_interval(c) == pytest.approx((1 / 3, 3.0))
    assert claims.verdict_95(c, (2.0, 2.5)) == "consistent at 95 %"
    assert claims.verdict_95(c, (3.5, 4.0)) == "inconsistent at 95 %"


def test_verdict_follows_the_interval():
    lo, hi = cal.predictive_interval("flight.control.beta")
    assert cal.consistent("flight.control.beta", (lo, lo))
    assert not cal.consistent("flight.control.beta", (hi + 1.0, hi + 2.0))
    with pytest.raises(ValueError, match="not a measurement row"):
        cal.predictive_interval("design.mass")


# ------------------------------------------------------------------------------- figures
def test_figures_follow_the_house_style(result):
    from test_figures import check_house_style

    check_house_style(figures_calibration.corner(result))
    check_house_style(figures_calibration.tip_gain_figure())


def test_the_in_sample_rows_are_banded_measurement_rows():
    """IN_SAMPLE names rows that exist, are measurements and carry a 95 % band: a renamed row
    cannot silently move a fitted number into the out-of-sample count."""
    rows = {c.id: c for c in claims.load()}
    for i in cal.IN_SAMPLE:
        assert i in rows, i
        assert rows[i].kind == "measurement" and rows[i].predictive, i


def test_measurement_error_half_double_test_starts_from_the_recorded_verdicts():
    """The chapter's half / double test of the measured numbers' errors: at the errors as
    assumed it gives every such row's recorded band verdict (so it tests the scorecard's
    verdicts, not others), and doubling an error that dominates the interval widens it."""
    from flexwing.present import figures_calibration as fcal
    from flexwing.registry import claims

    sig = fcal.sigma_sensitivity()
    sc = claims.evaluate([claims.get(i) for i in sig["id"]]).set_index("id")
    assert list(sig["verdict x1"]) == [sc.loc[i, "verdict 95%"] for i in sig["id"]]
    for rid in ("flight.beta", "s_chord.St"):  # the error as wide as the model's spread
        widths = [np.subtract(*cal.predictive_interval(rid, sigma_factor=f)[::-1])
                  for f in (0.5, 1.0, 2.0)]
        assert widths[0] < widths[1] < widths[2], (rid, widths)
    with pytest.raises(ValueError, match="sigma_factor"):
        cal.predictive_interval("flight.beta", sigma_factor=0.0)
