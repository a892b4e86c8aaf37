"""Perturbed numerics (flexwing.base.perturb), numbers with their uncertainty
(flexwing.base.formatting.Estimate) and verdicts that compare intervals."""

import math
import pickle
import re

import numpy as np
import pytest

from flexwing import studies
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
    (0.13826, 0.00043, "0.1383 ± 0.0009"),  # a mean of 10⁻³ or more stays in fixed notation
    (1.2e-5, 3e-6, "(12 ± 6) × 10⁻⁶"),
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


def test_agree_reads_interval_ends_with_their_error():
    a = "1.37 ± 0.03 m (95 % interval 1.3–1.7 m, ends ± 0.3 m)"
    # another realisation: every number within the sum of its two U's, printed at other decimals
    assert formatting.agree(a, "1.40 ± 0.04 m (95 % interval 1.27–2.0 m, ends ± 0.4 m)")
    assert not formatting.agree(a, "1.45 ± 0.04 m (95 % interval 1.3–1.7 m, ends ± 0.3 m)")
    assert not formatting.agree(a, "1.37 ± 0.03 m (95 % interval 1.3–2.4 m, ends ± 0.3 m)")
    # a number without an error (the 95) must be equal, and so must the words
    assert not formatting.agree(a, "1.37 ± 0.03 m (90 % interval 1.3–1.7 m, ends ± 0.3 m)")
    assert not formatting.agree(a, "1.37 ± 0.03 s (95 % interval 1.3–1.7 s, ends ± 0.3 s)")
    assert formatting.agree("0.6 to 1.5 g (ends ± 0.2 g)", "0.7 to 1.4 g (ends ± 0.2 g)")
    assert not formatting.agree("0.6 to 1.5 g (ends ± 0.2 g)", "0.6 to 2.0 g (ends ± 0.2 g)")
    # an uncertain number against an exact one: not alike
    assert not formatting.agree("1.37 ± 0.03 m", "1.37 ± 0 m")
    assert formatting.agreement(a, a) == 0 and formatting.agreement(a, "b") is None
    assert formatting.agreement("0.138 ± 0.003", "0.141 ± 0.003") == pytest.approx(0.5)
    # a power of ten is part of the words: (12 ± 3) × 10⁻⁵ is not (14 ± 3) × 10⁻⁶
    assert formatting.agree("(12 ± 3) × 10⁻⁵", "(14 ± 3) × 10⁻⁵")
    assert not formatting.agree("(12 ± 3) × 10⁻⁵", "(14 ± 3) × 10⁻⁶")


def test_quantiles_are_printed_with_their_monte_carlo_error():
    q, se = (1.271, 1.37, 1.62), (0.01, 0.02, 0.17)
    assert formatting.quantiles_text(q, se, "m") == (
        "1.37 ± 0.04 m (95 % interval 1.3–1.6 m, ends ± 0.4 m)")  # U = 2 se, rounded up
    assert formatting.quantiles_parts(q, se, "°") == ("1.37 ± 0.04°", "1.3–1.6°, ends ± 0.4°")
    # a count: no U below 1; a quantile every resample gives alike prints without ±
    assert formatting.quantiles_text((14, 15, 18), (0, 0.2, 0.9), step=1) == (
        "15 ± 1 (95 % interval 14–18, ends ± 2)")
    assert formatting.quantiles_text((14, 15, 18), (0, 0, 0)) == "15 (95 % interval 14–18)"


def test_refit_numbers_carry_their_monte_carlo_error():
    """The refit's quantiles are one realisation of a chain (another integration method gives
    another): the book prints them with their error, never as bare rounded digits."""
    text = studies.added_mass.refit_text("H", unit="m")
    assert re.fullmatch(r"[0-9.]+ ± [0-9.]+ m \(95 % interval [0-9.]+–[0-9.]+ m, "
                        r"ends ± [0-9.]+ m\)", text), text
    q, se = studies.added_mass.refit_quantiles_with_error("H")
    assert q[0] < q[1] < q[2] and all(e > 0 for e in se)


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


def test_printed_intervals_that_touch_overlap():
    """0.137 ± 0.002 reaches 0.135, the half-width band's end, though 0.137 - 0.002 and
    0.13 + 0.01 / 2 differ in their last bit as floats."""
    c = claims.get("peer.apw.lyapunov.I2.2")
    assert c.interval(0.5) == pytest.approx((0.125, 0.135))
    assert c.holds(formatting.Estimate(0.1372, 0.0009), 0.5)  # prints 0.137 ± 0.002
    assert not c.holds(formatting.Estimate(0.1385, 0.0009), 0.5)  # 0.139 ± 0.002
    # a one-sided row: its infinite end leaves the slack finite
    up = claims.Claim(id="t.up", section="s", quote="q", unit="1", form="upper", value=1.0)
    assert up.holds(formatting.Estimate(0.9, 0.01)) and not up.holds(formatting.Estimate(1.5, 0.01))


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
