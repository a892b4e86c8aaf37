"""No verdict rests on wings the model fails to tumble.

The paper saw every wing it built tumble ("All wings settled into an auto-rotating (tumbling)
motion"). A registry verdict that changes once the flights that do not tumble in its model are
taken out of the sweeps it reads rests on wings outside the model's validity, and must be scored
so (``criteria.OUTSIDE_RULE``), never "reproduced" or "differs". This test recomputes every
sweep-reading row with the non-tumbling flights removed by its own means (the studies' sweeps
replaced, not the registry's switch), and checks the scorecard against it.
"""

import math

import numpy as np
import pandas as pd
import pytest

from flexwing import studies
from flexwing.registry import checks, claims, criteria

#: Registry rows that read the spanwise sweeps (prefixes), as tests/test_artefacts.py.
SWEEP_ROWS = ("span.", "coupled.", "flight.all_tumble", "flight.ranges_all", "flight.window",
              "flight.improvement", "flight.optimum")


def _drop_non_tumbling(monkeypatch, min_half_turns=criteria.MIN_HALF_TURNS):
    """Replace the studies' spanwise sweeps by copies whose flights that land with fewer than
    ``min_half_turns`` half-turns are marked as not flying."""
    real_paper, real_coupled = studies.paper.spanwise_sweep, studies.coupled.sweep

    def mark(df):
        df = df.copy()
        off = (df["status"] == "ok") & (df["half_turns"].fillna(np.inf) < min_half_turns)
        df.loc[off, "status"] = "does not tumble (removed by tests/test_validity.py)"
        return df

    monkeypatch.setattr(studies.paper, "spanwise_sweep",
                        lambda family, hinge_terms=studies.paper.articulated.PAPER_MODEL:
                        mark(real_paper(family, hinge_terms)))
    monkeypatch.setattr(studies.coupled, "sweep", lambda family: mark(real_coupled(family)))


def _plain_verdict(c, value):
    return claims.verdict(c, value, 1.0, claims.readings(c), claims.is_valid(c))[0]


def resting_on_non_tumbling(monkeypatch, min_half_turns=criteria.MIN_HALF_TURNS) -> dict:
    """{id: (verdict over all flights, verdict over the tumbling ones)} of the sweep-reading
    claim rows whose verdict moves when the non-tumbling flights are removed ("not
    computable" when nothing is left)."""
    rows = [c for c in claims.load() if c.id.startswith(SWEEP_ROWS) and c.role == "claim"
            and c.compute]
    before = {c.id: _plain_verdict(c, claims.compute(c)) for c in rows}
    _drop_non_tumbling(monkeypatch, min_half_turns)
    moved = {}
    for c in rows:
        try:
            value = claims.compute(c)
            after = (_plain_verdict(c, value) if value is not None and math.isfinite(value)
                     else "not computable")
        except ValueError:
            after = "not computable"
        if after != before[c.id]:
            moved[c.id] = (before[c.id], after)
    monkeypatch.undo()
    return moved


def misjudged(score: pd.DataFrame, moved: dict) -> list:
    """Ids of ``moved`` rows that the scorecard ``score`` still scores 'reproduced' or
    'differs'."""
    v = score.set_index("id")["verdict"]
    return sorted(cid for cid in moved if v[cid] in ("reproduced", "differs"))


@pytest.fixture(scope="module")
def score():
    return claims.evaluate()


@pytest.fixture
def moved(score, monkeypatch):
    return resting_on_non_tumbling(monkeypatch)


def test_no_verdict_rests_on_non_tumbling_flights(score, moved):
    assert moved, "no verdict rests on non-tumbling flights: the rule is moot"
    assert misjudged(score, moved) == []
    outside = set(score.loc[score["verdict"] == claims.OUTSIDE, "id"])
    sweep_outside = {i for i in outside if i.startswith(SWEEP_ROWS)}
    assert sweep_outside == set(moved), "a row is outside the model's validity without cause"


def test_the_rule_can_fail(score, moved):
    """The guard sees a row resting on non-tumbling flights that is scored as a finding."""
    wrong = score.copy()
    wrong.loc[wrong["id"].isin(list(moved)), "verdict"] = "differs"
    assert misjudged(wrong, moved) == sorted(moved)


def test_the_rule_moves_with_the_tumbling_test(monkeypatch):
    """A laxer tumbling test (half a turn suffices) takes fewer flights out, so it moves no
    more rows than flexwing's: the rule depends on the test, as it should."""
    strict = resting_on_non_tumbling(monkeypatch)
    lax = resting_on_non_tumbling(monkeypatch, min_half_turns=1.0)
    assert set(lax) <= set(strict)


def test_notes_say_when_non_tumbling_flights_are_evidence(score):
    """A row whose value non-tumbling flights move, but whose verdict stands, says so in its
    note."""
    part = score[(score["tumbling only"] != "") & (score["tumbling only"] != "same")
                 & (score["verdict"] != claims.OUTSIDE) & (score["role"] == "claim")]
    bare = [r["id"] for _, r in part.iterrows() if "tumbl" not in str(r["note"]).lower()]
    assert bare == []


def test_synthetic_sweep_is_outside(monkeypatch):
    """The registry's own rule on a made-up sweep: a flexible base that beats the control only
    with a wing that lands without tumbling is outside the model's validity; the same wing
    tumbling makes it 'differs'."""
    c = claims.get("span.base_worse")
    ctrl = studies.paper.control_flight().range

    def sweep(half_turns):
        r = [0.3, 0.5, 0.8, 1.0]
        return pd.DataFrame({"family": "flexible_base", "ratio": r, "status": ["ok"] * 4,
                             "range": [1.5 * ctrl, 0.8 * ctrl, 0.9 * ctrl, ctrl],
                             "half_turns": [half_turns, 9.0, 9.0, 9.0]})

    for half_turns, expected in ((1.0, claims.OUTSIDE), (9.0, "differs")):
        monkeypatch.setattr(checks, "_raw_sweep", lambda f, m, h=half_turns: sweep(h))
        assert claims.judge(c)["verdict"] == expected, half_turns


def test_tumbles_definition():
    ok = criteria.tumbles(["ok", "ok", "ok", "folds"], [1.0, 2.0, np.nan, 9.0])
    assert ok.tolist() == [False, True, True, False]


# ------------------------------------------------ the same rule on the 95 % band's verdict
def _band_verdicts_without_non_tumbling(monkeypatch, ids) -> dict:
    """{id: band verdict} of ``ids`` (rows of ``checks.DRAW_MEASURES``) with the posterior
    draws' spanwise flights that land with fewer than ``criteria.MIN_HALF_TURNS`` half-turns
    removed by this test's own means (the band flights replaced, not the registry's switch);
    "not computable" when too few draws give the measure a value."""
    from flexwing.paper import designs
    from flexwing.studies import bands, calibration

    real_fl, real_t1, real_pred = bands.flights, bands.table1_flights, calibration.predictive

    def mark(df):
        df = df.copy()
        off = (df["family"].isin(designs.SPANWISE) & (df["status"] == "ok")
               & (df["half_turns"].fillna(np.inf) < criteria.MIN_HALF_TURNS))
        df.loc[off, "status"] = "does not tumble (removed by tests/test_validity.py)"
        return df

    def pred():
        df = real_pred()
        off = df["tips_half_turns"].fillna(np.inf) < criteria.MIN_HALF_TURNS
        df.loc[off, "tips_range"] = np.nan
        return df

    monkeypatch.setattr(bands, "flights", lambda kind, *a, **k: mark(real_fl(kind, *a, **k)))
    monkeypatch.setattr(bands, "table1_flights", lambda *a, **k: mark(real_t1(*a, **k)))
    monkeypatch.setattr(calibration, "predictive", pred)
    checks._draw_tables.cache_clear()
    out = {}
    try:
        for i in ids:
            c = claims.get(i)
            try:
                out[i] = claims.verdict_95(c, claims.predictive(c))
            except ValueError:
                out[i] = "not computable"
    finally:
        monkeypatch.undo()
        checks._draw_tables.cache_clear()
    return out


def test_no_band_verdict_rests_on_non_tumbling_flights(score, monkeypatch):
    """A band verdict of a row that reads spanwise flights is 'outside the model's validity'
    exactly when it changes once the draws' non-tumbling flights are taken out."""
    s = score.set_index("id")
    ids = [i for i, (kind, _) in checks.DRAW_MEASURES.items()
           if kind in ("spanwise", "table1")]
    assert ids and all(s.loc[i, "tumbling only"] != "" for i in ids)  # they read flights
    after = _band_verdicts_without_non_tumbling(monkeypatch, ids)
    for i in ids:
        c = claims.get(i)
        before = claims.verdict_95(c, (s.loc[i, "pi95 low"], s.loc[i, "pi95 high"]))
        expected = claims.OUTSIDE if after[i] != before else before
        assert s.loc[i, "verdict 95%"] == expected, (i, before, after[i])


def test_band_rule_can_fail(monkeypatch):
    """The band's validity rule on a made-up band: a band that meets the paper's bound only
    with the draws' non-tumbling flights is outside the model's validity; one the tumbling
    flights leave where it was keeps its verdict."""
    c = claims.get("span.flapping")  # "> 0.3 mm"
    band = (0.2, 0.5)

    def shrinks(row):
        return (0.0, 0.1) if criteria.only_tumbling() else band

    def none_left(row):
        if criteria.only_tumbling():
            raise ValueError("only 0% of the posterior weight gives its measure a value")
        return band

    monkeypatch.setattr(claims, "predictive", shrinks)
    v, text = claims.band_validity(c, band)
    assert v == claims.OUTSIDE and "0 to 0.1 (inconsistent at 95 %)" in text
    monkeypatch.setattr(claims, "predictive", none_left)
    assert claims.band_validity(c, band)[0] == claims.OUTSIDE
    monkeypatch.setattr(claims, "predictive", lambda row: band)
    assert claims.band_validity(c, band) == ("consistent at 95 %", "")


def test_tip_wing_rows_follow_the_band_validity_rule(monkeypatch):
    """The measured numbers of the L_r/L = 0.75 tip wing (its angle and ranges) are under the
    rule of the band flights: inside the tumbling-only switch the draws whose tip wing does not
    tumble leave its interval, the control's rows are untouched, and a made-up posterior on
    which no tip wing tumbles leaves nothing to judge."""
    from flexwing.studies import calibration

    tips, ctrl = "flight.tips075.range", "flight.control.range"
    every = checks.predictive_95(tips), checks.predictive_95(ctrl)
    assert every == (calibration.predictive_95(tips), calibration.predictive_95(ctrl))
    pred = calibration.predictive()
    fake = pred.copy()
    long_ = fake["tips_range"] >= fake.loc[fake["weight"] > 0, "tips_range"].median()
    fake["tips_half_turns"] = np.where(long_, 1.0, fake["tips_half_turns"])  # long ones stop
    monkeypatch.setattr(calibration, "predictive", lambda: fake)
    calibration._column_error.cache_clear()
    try:
        assert not checks.tip_wing_tumbles()[long_.to_numpy()].any()
        assert checks.predictive_95(tips) == every[0]  # outside the switch: as before
        with criteria.tumbling_only():
            lo, hi = checks.predictive_95(tips)
            assert checks.predictive_95(ctrl) == every[1]
        assert hi < every[0][1]  # the longest tip-wing flights left out
        fake["tips_half_turns"] = 0.0
        with criteria.tumbling_only(), pytest.raises(ValueError, match="nothing left"):
            checks.predictive_95(tips)
    finally:
        monkeypatch.undo()
        calibration._column_error.cache_clear()


def test_draw_tables_mark_non_tumbling_flights(monkeypatch):
    """Inside the tumbling-only switch a draw's spanwise flight with too few half-turns stops
    counting: the smallest flapping amplitude moves when the smallest one is made to tumble
    less than the test asks."""
    from flexwing.studies import bands

    real = bands.table1_flights()
    fake = real.copy()
    fake["half_turns"] = np.where(fake["family"] == "flexible_tips", 1.0, fake["half_turns"])
    monkeypatch.setattr(bands, "table1_flights", lambda *a, **k: fake)
    checks._draw_tables.cache_clear()
    try:
        every = checks.draw_measures("span.flapping")
        with criteria.tumbling_only():
            tumbling = checks.draw_measures("span.flapping")
        at_all = checks.draw_measures("flight.all_tumble")
    finally:
        monkeypatch.undo()
        checks._draw_tables.cache_clear()
    base_only = []  # the tumbling base wings alone
    for (_, _, t) in checks._draw_tables("table1"):
        t = t[(t["family"] == "flexible_base") & (t["status"] == "ok")
              & (t["half_turns"] >= criteria.MIN_HALF_TURNS)]
        base_only.append(checks._flapping_min_of(t))
    assert np.allclose(tumbling["value"], base_only, equal_nan=True)
    assert not np.allclose(every["value"], tumbling["value"], equal_nan=True)
    assert (at_all["value"] < 1).all()  # no tip wing tumbles in the made-up table


def test_only_bands_over_articulated_flights_are_judged_again():
    """The validity rule computes again the bands that read articulated flights (the spanwise
    and Table 1 band flights, the tip wing's measured numbers) and no other: the others are
    the same inside the tumbling-only switch (a chordwise, a map and a control row shown)."""
    yes = ["flight.improvement", "span.flapping", "flight.all_tumble", "flight.tips075.range",
           "flight.loo.tips075"]
    no = ["chord.edges_worse", "chord.optimal_min_I", "flight.half_weight",
          "flight.control.range", "flight.V"]
    assert all(checks.band_reads_articulated(i) for i in yes)
    assert not any(checks.band_reads_articulated(i) for i in no)
    for i in ("chord.edges_worse", "chord.optimal_min_I", "flight.control.range"):
        c = claims.get(i)
        before = claims.predictive(c)
        with criteria.tumbling_only():
            assert claims.predictive(c) == before, i
