"""The added-mass refit (issue #24, item 3): the calibration machinery taking another model
(flexwing.studies.calibration.Model), the refit without the centre-of-pressure torque, its
out-of-sample flights and the rounding of what it prints."""

import math

import numpy as np
import pytest

from flexwing.registry import checks, claims
from flexwing.studies import added_mass as am_study
from flexwing.studies import bands
from flexwing.studies import calibration as cal


# ------------------------------------------------------------- the model as an argument
def test_a_model_names_its_bad_fields():
    with pytest.raises(ValueError, match="flight_model = 'articulated'"):
        cal.Model("x", "articulated", ("C_L",))
    with pytest.raises(ValueError, match="calibrated parameter = 'C_X'"):
        cal.Model("x", "rigid", ("C_L", "C_X"))
    with pytest.raises(ValueError, match="distinct"):
        cal.Model("x", "rigid", ("C_L", "C_L"))
    with pytest.raises(ValueError, match="fixed parameter 'e' is also calibrated"):
        cal.Model("x", "rigid", ("C_L", "e"), fixed=(("e", 0.0),))
    with pytest.raises(ValueError, match="model = 'rigid'"):
        cal.calibrate(model="rigid")


def test_the_refit_has_no_lift_torque_and_flies_with_added_mass():
    theta = cal.centre(model=am_study.REFIT)
    paper = cal.paper_for(theta, am_study.REFIT)
    assert paper.aero.e == 0.0
    assert [getattr(paper.aero, n) for n in am_study.REFIT.parameters] == pytest.approx(theta)
    # without the lift torque the paper's rigid plate does not tumble; with added mass the
    # Munk moment turns it (the referee's 37 deg of the issue)
    rigid_e0 = cal.Model("rigid, e = 0", "rigid", am_study.REFIT.parameters, fixed=(("e", 0.0),))
    assert cal.forward(theta, model=rigid_e0)["status"] != "ok"
    out = cal.forward(theta, model=am_study.REFIT)
    assert out["status"] == "ok"
    assert out["beta"] == pytest.approx(am_study.control_summary("no_lift_torque")["beta"],
                                        abs=0.3)


def test_only_the_lever_arm_is_bounded():
    u = np.zeros((1, len(am_study.REFIT.parameters)))
    u[0, 0] = 5.0  # far out, but the prior has no edge there
    assert np.isfinite(cal.log_prior(u, model=am_study.REFIT))[0]
    v = np.zeros((1, 5))
    v[0, 3] = cal.u_max()[3] + 1e-9  # e beyond the plate
    assert cal.log_prior(v)[0] == -np.inf


def test_the_papers_calibration_is_the_default_model():
    r = cal.calibrate()
    assert r["model"] == cal.RIGID and r["flat"].shape[1] == len(cal.PARAMETERS)


# ------------------------------------------------------------------------------ the refit
def test_the_refit_fits_the_control_and_converges():
    r = am_study.refit()
    assert r["model"] == am_study.REFIT and r["flat"].shape[1] == 4
    assert np.min(r["summary"]["steps_per_tau"]) > 50  # emcee's rule of thumb
    lo, med, hi = am_study.refit_quantiles("beta")
    assert lo <= 43.0 <= hi and lo < med < hi
    t = cal.posterior_table(r)
    assert list(t["parameter"]) == list(am_study.REFIT.parameters)


def test_out_of_sample_flights_come_from_every_other_draw_of_the_refit():
    fl = am_study.refit_flights()
    n_draws = int((am_study.refit()["weights"] > 0).sum())
    expected = math.ceil(n_draws / am_study.REFIT_STRIDE)
    assert fl["draw"].nunique() == expected
    assert len(fl) == expected * am_study.N_BAND_DESIGNS
    assert (fl["range"].dropna() >= 0).all()  # |x|: a plate with added mass may glide to -x
    oos = am_study.out_of_sample()
    assert oos["weight"].sum() == pytest.approx(1.0)
    assert (oos["tumbling"] <= am_study.N_BAND_DESIGNS).all()


def test_another_model_flies_only_the_chordwise_grid():
    with pytest.raises(ValueError, match="chordwise grid only"):
        bands.flights("spanwise", am_study.REFIT)
    with pytest.raises(ValueError, match="stride = 0"):
        bands.flights("chordwise", am_study.REFIT, 0)


def test_quantiles_are_rounded_to_their_monte_carlo_error():
    rng = np.random.default_rng(1)
    y = rng.standard_normal(400)
    w = np.ones_like(y)
    lo, med, hi = cal.rounded_quantiles(y, w)
    # the median of 400 unit normals is known to about 0.06: one decimal, not more
    assert med == round(med, 1) and lo < med < hi
    # a last-bit change of the values prints the same
    assert cal.rounded_quantiles(y * (1 + 1e-15), w) == (lo, med, hi)
    with pytest.raises(ValueError, match="only 1 draws"):
        cal.rounded_quantiles([1.0, math.nan], [1.0, 1.0])


def test_refit_quantiles_name_bad_columns():
    with pytest.raises(ValueError, match="column = 'speed'"):
        am_study.refit_quantiles("speed")
    with pytest.raises(ValueError, match="model = 'rigid'"):
        am_study.refit_quantiles("beta", "rigid")


def test_the_refit_trends_are_the_chordwise_ones():
    t = checks.band_trends("refit")
    assert set(t["kind"]) == {"chordwise"}
    assert set(t["row"]) == {row for _, row, kind, _, _ in checks.BAND_TRENDS
                             if kind == "chordwise"}
    with pytest.raises(ValueError, match="model = 'coupled'"):
        checks.band_trends("coupled")


def test_the_registry_rows_read_the_refit_not_the_double_count():
    rows = [c for c in claims.load() if c.id.startswith("ext.added_mass.")]
    assert rows and all("refit" in (c.compute or "") for c in rows)
    assert all("control_summary('added_mass')" not in (c.compute or "") for c in rows)
    peers = [c for c in claims.load() if c.id.startswith("peer.")]
    assert all((c.note or "").startswith("Agreement with") for c in peers)
