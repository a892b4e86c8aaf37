"""Perturbed numerics (flexwing.base.perturb), numbers with their uncertainty
(flexwing.base.formatting.Estimate) and verdicts that compare intervals."""

import math
import pickle

import numpy as np
import pytest

from flexwing.base import cache, formatting, perturb
from flexwing.registry import claims


def test_no_perturbation_by_default(monkeypatch):
    monkeypatch.delenv("FLEXWING_PERTURB", raising=False)
    y = [0.0, 1.5, -2.0]
    assert perturb.state(y).tolist() == y
    assert perturb.rtol(1e-8) == 1e-8 and perturb.steps(100) == 100 and not perturb.lsoda()


def test_state_moves_by_1e13_relative(monkeypatch):
    monkeypatch.setenv("FLEXWING_PERTURB", "state")
    y = np.array([0.0, 1.5, -2.0, 0.25])
    moved = perturb.state(y)
    rel = (moved - y) / np.where(y != 0, np.abs(y), 2.0)
    assert np.all(moved != y)
    assert np.allclose(np.abs(rel), perturb.STATE_SHIFT, rtol=1e-3)
    assert y.tolist() == [0.0, 1.5, -2.0, 0.25]  # the caller's state is not touched


def test_rtol_and_integrator_modes(monkeypatch):
    monkeypatch.setenv("FLEXWING_PERTURB", "rtol")
    assert perturb.rtol(1e-8) == pytest.approx(1.03e-8) and perturb.steps(100) == 103
    assert not perturb.lsoda()
    monkeypatch.setenv("FLEXWING_PERTURB", "lsoda")
    assert perturb.lsoda() and perturb.rtol(1e-8) == 1e-8


def test_unknown_mode_is_named(monkeypatch):
    monkeypatch.setenv("FLEXWING_PERTURB", "bits")
    with pytest.raises(ValueError, match="FLEXWING_PERTURB = 'bits'.*allowed"):
        perturb.state([1.0])


@pytest.mark.parametrize("var", ["FLEXWING_PERTURB", "OPENBLAS_CORETYPE", "NUMBA_CPU_NAME",
                                 "NPY_DISABLE_CPU_FEATURES"])
def test_numerics_variables_key_the_study_cache(monkeypatch, var):
    monkeypatch.delenv(var, raising=False)
    before = cache._environment_tag()
    monkeypatch.setenv(var, "lsoda" if var == "FLEXWING_PERTURB" else "x")
    assert cache._environment_tag() != before


@pytest.mark.parametrize("mean, se, text", [
    (0.13820, 0.0011, "0.138 ± 0.003"),  # U = 0.0022 rounded up
    (0.1382, 0.0015, "0.138 ± 0.003"),
    (0.1382, 0.005, "0.14 ± 0.01"),
    (12.346, 0.04, "12.35 ± 0.08"),
    (-0.0004, 0.002, "0.000 ± 0.004"),
])
def test_digits_the_uncertainty_supports(mean, se, text):
    assert formatting.with_uncertainty(mean, se) == text


def test_estimate_prints_computes_and_pickles():
    e = formatting.Estimate.of([0.13, 0.14, 0.135, 0.138])
    assert e.n == 4 and e.se == pytest.approx(np.std([0.13, 0.14, 0.135, 0.138], ddof=1) / 2)
    assert str(e) == repr(e) == "0.136 ± 0.005"
    assert formatting.fmt(e, "U/a", sig=6) == "0.136 ± 0.005 U/a"  # no more digits on request
    assert formatting.format_spec(e, ".6f") == "0.136 ± 0.005"
    assert e + 1 == pytest.approx(1.13575)
    back = pickle.loads(pickle.dumps(e))
    assert isinstance(back, formatting.Estimate) and back.se == e.se and back.members == e.members
    assert e.interval() == pytest.approx((0.131, 0.141))
    with pytest.raises(ValueError, match="at least 2"):
        formatting.Estimate.of([0.1])


def test_agree_compares_intervals_of_uncertain_texts_only():
    assert formatting.agree("0.138 ± 0.003", "0.143 ± 0.003")  # 0.005 apart, U's add to 0.006
    assert not formatting.agree("0.138 ± 0.003", "0.145 ± 0.003")
    assert not formatting.agree("0.138", "0.139")
    assert formatting.agree("differs", "differs") and not formatting.agree("a", "b")


def _range_claim(low, high):
    return claims.Claim(id="t.range", section="s", quote="q", unit="1", form="range", low=low,
                        high=high)


@pytest.mark.parametrize("low, high, verdict", [
    (0.12, 0.14, "reproduced"),  # inside
    (0.140, 0.16, "reproduced"),  # the interval 0.131-0.141 reaches into it
    (0.142, 0.16, "differs"),  # disjoint, though the point is only 0.006 away
])
def test_verdict_of_an_estimate_compares_the_interval(low, high, verdict):
    e = formatting.Estimate.of([0.13, 0.14, 0.135, 0.138])
    assert claims.verdict(_range_claim(low, high), e)[0] == verdict


def test_lyapunov_exponent_is_an_ensemble_estimate():
    from flexwing import studies

    e = studies.added_mass.lyapunov_max()
    assert isinstance(e, formatting.Estimate)
    assert e.n == studies.added_mass.LYAP_MEMBERS and 0 < e.se < 0.01
    assert all(0.05 < v < 0.3 for v in e.members) and math.isfinite(float(e))
    row = claims.evaluate([claims.get("peer.apw.lyapunov.I2.2")]).iloc[0]
    assert row["flexwing"].text == e.text
    assert claims.scorecard_table(claims.evaluate()).set_index("id").loc[
        "peer.apw.lyapunov.I2.2", "flexwing"] == e.text
