"""The detectors that read a chordwise flight: flexwing's setting reproduces the sweep's
transient and tumbling status, the variants behave as their definitions say, and the
sensitivity table judges each row by its registry threshold."""

import math

import numpy as np
import pandas as pd
import pytest

from flexwing import studies
from flexwing.flight import metrics
from flexwing.registry import checks, claims, criteria

det = studies.detectors


@pytest.fixture(scope="module")
def edges():
    return det.chordwise_detectors("thick_edges")


def test_flexwings_setting_is_the_sweeps_transient(edges):
    sweep = studies.paper.chordwise_sweep("thick_edges").sort_values("ratio")
    col = edges.sort_values("ratio")[det.column(**det.DEFAULT)].to_numpy()
    ok = (sweep["status"] == "ok").to_numpy()
    assert np.allclose(col[ok], sweep["transient"].to_numpy()[ok], rtol=0, atol=1e-12)
    assert (det.tumbles(edges).to_numpy() == ok).all()


def test_first_entry_is_never_after_the_last_and_a_wider_band_is_entered_sooner(edges):
    for w in det.WINDOWS:
        for b in det.BANDS:
            first, last = edges[det.column(b, w, "first")], edges[det.column(b, w, "last")]
            good = first.notna() & last.notna()
            assert (first[good] <= last[good] + 1e-12).all(), (b, w)
        for lo, hi in zip(det.BANDS, det.BANDS[1:], strict=False):
            a, c = edges[det.column(lo, w, "last")], edges[det.column(hi, w, "last")]
            good = a.notna() & c.notna()
            assert (c[good] <= a[good] + 1e-12).all(), (lo, hi, w)


def test_transient_options_are_checked():
    df = pd.DataFrame({"t": [0.0, 1.0], "theta": [0.0, 0.1], "x": [0.0, 1.0], "z": [0.0, -1.0]})
    with pytest.raises(ValueError, match="entry"):
        metrics.transient_duration(df, 45.0, entry="middle")
    with pytest.raises(ValueError, match="terminal"):
        metrics.transient_duration(df, math.nan)
    with pytest.raises(ValueError, match="test"):
        det.tumbles(pd.DataFrame({"half_turns": [], "beta": [], "settles": []}), "bouncing")


def test_sensitivity_table_has_flexwings_row_first_and_its_verdicts_are_the_registrys():
    table = claims.detector_sensitivity()
    assert table["setting"].iloc[0].startswith("flexwing")
    score = claims.evaluate().set_index("id")
    for cid in checks.DETECTED_ROWS:
        cell = table[cid].iloc[0]
        assert cell.split(" (")[0] == score.loc[cid, "verdict"], (cid, cell)
    assert len(table) == 1 + (len(det.BANDS) - 1) + (len(det.WINDOWS) - 1) + 1 + (
        len(det.TUMBLING_TESTS) - 1)


def test_a_is_read_at_the_horizontal_instants_of_steady_tumbling():
    a = checks.horizontal_accelerations_over_g()
    assert len(a) >= 4
    assert claims.get("s_span.a_approx_g").compute == "checks.horizontal_deceleration_over_g()"
    # the release transient's peak is a different, larger quantity
    assert checks.control_peak_acceleration_over_g() > abs(float(np.mean(a)))


def test_the_same_cauchy_number_has_two_readings():
    r = checks.chordwise_cauchy_readings()
    assert r["printed B"] == pytest.approx(0.0, abs=1e-12)
    assert r["composite section"] > 0.5
    row = claims.evaluate([claims.get("table1.Cy_same")]).iloc[0]
    assert row["verdict"] == claims.AMBIGUOUS and "printed B" in row["readings"]


def test_family_verdicts_use_the_built_range_and_the_grid_only_as_sensitivity():
    assert criteria.built(0.25) and not criteria.built(0.05)
    with criteria.whole_grid():
        assert criteria.built(0.05)
    assert not criteria.built(0.05)
    assert min(checks._spanwise_tested()) >= criteria.BUILT_RANGE[0]
    r, _ = checks.range_ratios("flexible_tips")
    assert r.min() >= criteria.BUILT_RANGE[0] - 1e-9
    assert checks._tumbling("thick_edges")["ratio"].min() >= criteria.BUILT_RANGE[0] - 1e-9
    grid = checks.on_whole_grid("checks.range_ratios('flexible_tips')[0].min()")
    assert list(grid.values())[0] < criteria.BUILT_RANGE[0]
