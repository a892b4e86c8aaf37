"""The calibrated model's bands of the trend figures (flexwing.studies.bands): a band brackets
the posterior median, is wide where the coefficients matter, keeps failed flights at weight
zero with their reason, and names bad input."""

import math

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402

from flexwing.present import figures, figures_calibration  # noqa: E402
from flexwing.registry import checks  # noqa: E402
from flexwing.studies import bands, calibration  # noqa: E402

figures.apply_style()
KINDS = ("spanwise", "chordwise")


@pytest.mark.parametrize("kind", KINDS)
def test_every_draw_flies_every_design_of_the_grid(kind):
    fl = bands.flights(kind)
    fams, grid = bands._GRIDS[kind]
    n_draws = int((calibration.predictive()["weight"] > 0).sum())
    assert len(fl) == n_draws * len(fams) * len(grid)
    assert fl["draw"].nunique() == n_draws
    bad = fl[fl["status"] != "ok"]
    assert (bad["weight"] == 0).all()          # a failed flight keeps weight 0 ...
    assert bad["status"].str.len().gt(10).all()  # ... and its reason
    assert (fl.loc[fl["status"] == "ok", "weight"] > 0).all()


@pytest.mark.parametrize("kind", KINDS)
def test_band_brackets_its_median_and_is_wide_where_coefficients_matter(kind):
    for col in bands.COLUMNS[kind]:
        b = bands.band(kind, col)
        has = b[np.isfinite(b["low"])]
        assert len(has) >= len(b) // 2
        assert (has["low"] <= has["median"]).all() and (has["median"] <= has["high"]).all()
        # the coefficients change every flight: a band of zero width would be a bug
        assert (has["high"] - has["low"] > 0).all()
        assert ((b["flying"] >= 0) & (b["flying"] <= 1 + 1e-12)).all()
        assert b.loc[b["flying"] < bands.MIN_FLYING, "low"].isna().all()


def test_the_control_band_is_the_calibrations():
    """The wing at ratio 1 is the control from the same H: its range band is the weighted
    model quantiles of the calibration's control range (a prefix reading, to 1 mm)."""
    lo, med, hi = calibration.model_quantiles("range")
    for kind in KINDS:
        b = bands.band(kind, "range")
        c = b[np.isclose(b["ratio"], 1.0)].iloc[0]
        assert c["low"] == pytest.approx(lo, abs=1e-3)
        assert c["median"] == pytest.approx(med, abs=1e-3)
        assert c["high"] == pytest.approx(hi, abs=1e-3)


def test_band_of_names_bad_input():
    fl = bands.flights("chordwise")
    with pytest.raises(ValueError, match="column = 'weight' is not a value column"):
        bands.band_of(fl, "weight")
    with pytest.raises(ValueError, match="min_flying = 2"):
        bands.band_of(fl, "range", min_flying=2)
    with pytest.raises(ValueError, match="kind"):
        bands.band("sideways", "range")
    with pytest.raises(ValueError, match="column of the spanwise band"):
        bands.band("spanwise", "transient")


def test_band_of_drops_a_design_too_few_draws_fly():
    df = pd.DataFrame({"draw": [0, 1, 2, 3], "family": ["f"] * 4, "ratio": [0.5] * 4,
                       "status": ["ok", "ok", "folded", "folded"],
                       "weight": [0.2, 0.2, 0.0, 0.0], "range": [1.0, 2.0, math.nan, math.nan]})
    b = bands.band_of(df, "range")  # draws 2, 3 carry weight 0: total is 0.4, all of it flies
    assert b["flying"].iloc[0] == pytest.approx(1.0)
    assert b["n_failed"].iloc[0] == 2 and b["failure"].iloc[0] == "folded"
    assert 1.0 <= b["low"].iloc[0] <= b["high"].iloc[0] <= 2.0
    b = bands.band_of(df.assign(weight=[0.2, 0.2, 0.3, 0.3]), "range")
    assert b["flying"].iloc[0] == pytest.approx(0.4) and math.isnan(b["low"].iloc[0])


def test_trend_verdicts_are_computed_for_every_statement():
    t = checks.band_trends()
    assert len(t) == len(checks.BAND_TRENDS)
    assert t["outcome"].isin(figures_calibration.OUTCOMES).all()
    assert ((t["share with the same verdict"] >= 0) & (t["share with the same verdict"]
                                                        <= 1 + 1e-12)).all()
    cont = t[np.isfinite(t["low"])]
    assert ((cont["low"] <= cont["median"]) & (cont["median"] <= cont["high"])).all()
    # the outcome follows the share, not a hand-written word
    for _, r in t.iterrows():
        s = r["share with the same verdict"]
        assert (r["outcome"] == "holds across the band") == (s >= checks.BAND_HOLDS)


@pytest.mark.parametrize("kind", KINDS)
def test_summary_counts_add_up(kind):
    s = figures_calibration.band_summary(kind)
    assert sum(s[o] for o in figures_calibration.OUTCOMES) == s["n_trends"]
    for col in bands.COLUMNS[kind]:
        c = s[col]
        assert c["inside"] + c["above"] + c["below"] == c["n"] > 0


def test_band_figures_follow_the_house_style():
    from test_figures import check_house_style

    from flexwing import studies
    from flexwing.paper import designs

    sw = {f: studies.paper.spanwise_sweep(f) for f in designs.SPANWISE}
    check_house_style(figures.spanwise_performance(sw, band=bands.bands("spanwise")))
    df = studies.paper.chordwise_all()
    b = bands.bands("chordwise")
    check_house_style(figures.range_vs_inertia(df, band=b["range"]))
    check_house_style(figures.transient_vs_inertia(df, checks.transient_fit(),
                                                   band=b["transient"]))
    with pytest.raises(ValueError, match="band is missing the columns"):
        figures.range_vs_inertia(df, band=b["range"].drop(columns=["low"]))


# ------------------------------------------- the 95 % band of every measurement row's measure
def _committed():
    from flexwing.registry import claims

    return pd.read_csv(claims.SCORECARD, dtype=str, keep_default_na=False)


def test_every_measurement_row_has_a_band_or_says_why():
    from flexwing.registry import claims

    sc = _committed()
    assert claims.missing_bands(sc) == []
    meas = sc[sc["kind"] == "measurement"]
    assert len(meas) >= 40
    banded = meas[meas["pi95 low"] != ""]
    assert banded["verdict 95%"].isin(["consistent at 95 %", "inconsistent at 95 %"]).all()
    assert (meas.loc[meas["pi95 low"] == "", "no band (why)"].str.len() > 20).all()
    # the rows of other kinds carry neither
    other = sc[sc["kind"] != "measurement"]
    assert (other["pi95 low"] == "").all() and (other["no band (why)"] == "").all()


def test_missing_band_test_can_fail():
    from flexwing.registry import claims

    sc = _committed()
    i = sc.index[(sc["kind"] == "measurement") & (sc["pi95 low"] == "")][0]
    j = sc.index[(sc["kind"] == "measurement") & (sc["pi95 low"] != "")][0]
    bad = sc.copy()
    bad.loc[i, "no band (why)"] = ""            # neither a band nor a reason
    bad.loc[j, "no band (why)"] = "a reason"    # both
    found = dict(claims.missing_bands(bad))
    assert set(found) == {sc.loc[i, "id"], sc.loc[j, "id"]}
    assert claims.missing_bands(sc.drop(columns="no band (why)")) == [
        ("(table)", "no column 'no band (why)'")]


def test_a_row_with_a_band_cannot_also_give_a_reason():
    from dataclasses import replace

    from flexwing.registry import claims

    c = replace(claims.get("chord.edges_worse"), no_band="a reason")
    with pytest.raises(ValueError, match="gives no no_band reason"):
        claims._check(c)
    with pytest.raises(ValueError, match="for kind 'measurement' rows"):
        claims._check(replace(claims.get("design.mass"), no_band="a reason"))


def test_draw_measures_are_the_rows_own_measures():
    """Each trend row's measure of one draw's flights is the registry row's own computation:
    applied to the paper-coefficient sweeps (the book's lines), it gives the row's point value."""
    from flexwing import studies
    from flexwing.paper import designs

    span = pd.concat([studies.paper.spanwise_sweep(f) for f in designs.SPANWISE],
                     ignore_index=True)
    chord = pd.concat([studies.paper.chordwise_sweep(f) for f in designs.CHORDWISE],
                      ignore_index=True)
    point = {"flight.improvement": checks.best_tip_gain(), "flight.window":
             checks.window_fraction(), "flight.optimum": checks.optimum_ratio(),
             "span.base_worse": checks.base_best_range_ratio(),
             "span.widest_steeper": checks.widest_beta_excess(),
             "chord.beta_equal": checks.chordwise_beta_spread(),
             "chord.beta_value": checks.chordwise_beta_mean(),
             "chord.monotonic_edges": checks.chordwise_counter_step("thick_edges"),
             "chord.monotonic_middle": checks.chordwise_counter_step("thick_middle"),
             "chord.edges_worse": checks.chordwise_range_vs_control("thick_edges", "max"),
             "chord.middle_better": checks.chordwise_range_vs_control("thick_middle", "min"),
             "chord.transient_edges": checks.chordwise_transient_vs_control("thick_edges", "min"),
             "chord.transient_middle": checks.chordwise_transient_vs_control("thick_middle",
                                                                             "max"),
             "chord.sharp_drop": checks.chordwise_slope_ratio("thick_edges"),
             "chord.sharp_transient": checks.chordwise_slope_ratio("thick_edges", "transient"),
             "chord.gradual_middle": checks.chordwise_slope_ratio("thick_middle",
                                                                  symmetric=True),
             "flight.ic_independent": checks.initial_condition_change(),
             "flight.half_weight": checks.mass_factor_for_gain(),
             "chord.optimal_design": checks.optimal_design_holds(),
             "chord.optimal_tips": checks.best_has_flexible_tips(),
             "chord.optimal_min_I": checks.best_inertia_over_minimum(),
             "flight.all_tumble": checks.tumbling_fraction(),
             "flight.ranges_all": checks.measured_ranges_fraction(),
             "span.tips_up_sim": checks.bend_extreme("flexible_tips"),
             "span.base_down_sim": checks.bend_extreme("flexible_base"),
             "span.flapping": checks.flapping_amplitude_min()}
    release = pd.DataFrame([{"epsilon": e, **checks.terminal_with_release_angle(e)}
                            for e in checks.INITIAL_CONDITION_VARIANTS])
    tables = {"spanwise": span, "chordwise": chord, "table1": checks._table1_rows(),
              "release": release,
              "mass": pd.DataFrame({"factor": [checks.mass_factor_for_gain()]}),
              "map": studies.paper.design_map()}
    assert set(point) == set(checks.DRAW_MEASURES)
    for row, (kind, measure) in checks.DRAW_MEASURES.items():
        v = measure(tables[kind])
        assert v == pytest.approx(point[row], rel=1e-3, abs=1e-3), row
    # a release table that lacks an angle (a fall that failed) gives no value, not a crash
    assert math.isnan(checks._release_measure(release.iloc[:2]))


def test_draw_flights_are_the_rows_own_flights():
    """Each task of studies.draw_flights, given the paper's coefficients and the paper's H,
    flies what the row's own computation flies: the same terminal state, mass factor and
    map range, to the band flights' looser tolerance."""
    from flexwing import studies
    from flexwing.flight import release, sweeps
    from flexwing.studies import draw_flights as dfl

    theta, H = list(calibration.centre()), release.release_height()
    t = dfl._release_one(0, theta, H, 10.0)
    ref = checks.terminal_with_release_angle(10.0)
    for k in ("beta", "V", "Omega"):
        assert t[k] == pytest.approx(ref[k], rel=1e-5), k
    m = dfl._mass_one(0, theta, H)
    assert m["status"] == "ok" and 5 <= m["flights"] <= 15
    assert m["factor"] == pytest.approx(checks.mass_factor_for_gain(), abs=2e-4)  # its xtol 1e-4
    for lam, wr in ((1.0, 0.6142857142857143), (0.8714285714285716, 0.4857142857142858)):
        r = dfl._map_one(0, theta, H, lam, wr)
        ref = sweeps.map_row(lam, wr)
        assert r["I_star"] == pytest.approx(ref["I_star"], rel=1e-12)
        assert r["range"] == pytest.approx(ref["range"], rel=1e-5)
    # the band map: values of the book's map, 1 (rigid tips) and the least moment of inertia
    # of the built range among them; flown under every MAP_STRIDE-th draw
    from flexwing.registry import criteria

    grid = studies.paper.MAP_GRID
    lams, wrs = dfl.MAP_BAND_LAMBDAS, dfl.MAP_BAND_WIDTHS
    assert set(lams) | set(wrs) <= set(grid) and 1.0 in lams and 1.0 in wrs
    assert min(wrs) == min(x for x in grid if criteria.built(x))
    assert all(criteria.built(x) for x in lams + wrs)
    fl = dfl.flights()
    draws = sorted(bands._draws()["draw"])
    assert sorted(fl["map"]["draw"].unique()) == draws[::dfl.MAP_STRIDE]
    assert len(fl["map"]) == len(draws[::dfl.MAP_STRIDE]) * len(lams) * len(wrs)
    assert sorted(fl["release"]["draw"].unique()) == draws[::dfl.RELEASE_STRIDE]
    assert len(fl["release"]) == len(draws[::dfl.RELEASE_STRIDE]) * len(dfl.RELEASE_ANGLES)
    assert len(fl["mass"]) == len(draws)
    for kind, df in fl.items():
        bad = df[df["status"] != "ok"]
        assert (bad["weight"] == 0).all() and bad["status"].str.len().gt(10).all(), kind
        assert (df.loc[df["status"] == "ok", "weight"] > 0).all(), kind


def test_band_is_the_quantiles_of_the_draws():
    m = checks.draw_measures("chord.edges_worse")
    assert len(m) == int((calibration.predictive()["weight"] > 0).sum())
    lo, hi = checks.band_95("chord.edges_worse")
    ok = m[np.isfinite(m["value"])]
    assert ok["value"].min() - 1e-3 <= lo <= hi <= ok["value"].max() + 1e-3
    with pytest.raises(ValueError, match="row_id"):
        checks.draw_measures("design.mass")


def test_band_verdict_of_the_best_wings_tips():
    """'< 1' for a ratio on a grid: the band meets it when some draw's best wing has one of the
    band map's flexible ratios, not when every draw's best wing is rigid (the band [1, 1])."""
    from flexwing.registry import claims
    from flexwing.studies import draw_flights

    c = claims.get("chord.optimal_tips")
    lo, hi = claims.stated_interval(c)
    assert lo == -math.inf and hi == max(draw_flights.MAP_BAND_LAMBDAS[:-1]) < 1
    assert claims.verdict_95(c, (1.0, 1.0)) == "inconsistent at 95 %"
    assert claims.verdict_95(c, (hi, 1.0)) == "consistent at 95 %"


def test_band_verdict_of_a_bound_is_its_side():
    from flexwing.registry import claims

    c = claims.get("chord.edges_worse")  # "< 1": thick edges fly no farther than the control
    lo, hi = claims.stated_interval(c)
    assert lo == -math.inf and hi == pytest.approx(c.interval()[1]) and 1.0 <= hi < 1.05
    assert claims.verdict_95(c, (0.9, 0.99)) == "consistent at 95 %"
    assert claims.verdict_95(c, (hi + 0.01, 1.2)) == "inconsistent at 95 %"
    s = claims.get("chord.monotonic_edges")  # a sign, banded by its counter-step
    assert claims.stated_interval(s)[1] == pytest.approx(checks.range_noise_floor())
    assert claims.verdict_95(s, (0.0, 0.01)) == "consistent at 95 %"
    assert claims.verdict_95(s, (0.01, 0.02)) == "inconsistent at 95 %"


def test_table1_band_flights_fly_the_registrys_designs(monkeypatch):
    """The Table 1 band flights fly the spanwise designs the registry's Table 1 rows read, and
    the draws' tables hold every Table 1 design once (6 spanwise, 8 chordwise with the control
    in each family, as ``checks._table1_rows``); a flight list that misses one is an error."""
    from flexwing.studies import bands

    assert bands.TABLE1_SPANWISE == checks.SPANWISE_TABLE1
    n = len(checks._table1_rows())
    tables = checks._draw_tables("table1")
    assert {len(t) for _, _, t in tables} == {n}
    assert len(tables) == len(bands._draws().iloc[::bands.TABLE1_STRIDE])
    real = bands.table1_flights()
    monkeypatch.setattr(bands, "table1_flights", lambda: real[real["ratio"] != 0.25])
    with pytest.raises(ValueError, match="Table 1 rows read"):
        checks._table1_band_flights()


def test_prefix_of_a_long_fall_is_the_flight_from_H():
    """A Table 1 band flight reads the flight from H off the prefix of its long fall: under the
    paper's coefficients, its half-turns, range and hinge summaries are the flight from H's."""
    from flexwing.flight import metrics, simulate, sweeps
    from flexwing.paper import designs
    from flexwing.paper.constants import PAPER
    from flexwing.studies import bands

    H = float(bands._draws()["H"].iloc[0])
    theta = [getattr(PAPER.aero, n) for n in calibration.RIGID.parameters]
    row = bands._table1_one((0, theta, H, "flexible_tips", 0.25, None))
    paper = calibration.paper_for(theta)
    f = simulate.fly(designs.Wing("flexible_tips", 0.25, paper), H=H, paper=paper,
                     rtol=calibration.RTOL)
    direct = sweeps.hinge_columns(f.df)
    assert row["status"] == "ok" and row["terminal_status"] == "ok"
    assert row["range"] == pytest.approx(f.range, abs=1e-5)
    assert row["half_turns"] == pytest.approx(metrics.half_turns_turned(f.df), abs=2e-3)
    assert row["deflection"] == pytest.approx(direct["deflection"], abs=1e-3)
    assert row["deflection_amplitude"] == pytest.approx(direct["deflection_amplitude"],
                                                        abs=1e-3)


def test_ranges_all_band_takes_the_designs_as_measured():
    """flight.ranges_all's band judges each Table 1 design's beta, V and Omega as measured, by
    the rule of the flight.beta, flight.V and flight.Omega intervals (calibration.measured):
    a design one measurement error outside a measured range is inside in about 16 % of its
    samples, not never; the model's own fraction (the row's point measure) is unchanged."""
    from scipy.stats import norm

    from flexwing.paper import quoted

    lo_v = quoted.value("flight.V")[0]
    sigma = calibration.ROW_SIGMA[calibration.MEASUREMENT_ROWS["flight.V"]]
    t = pd.DataFrame({"status": ["ok"] * 2, "half_turns": [10.0, 10.0], "beta": [45.0, 45.0],
                      "V": [lo_v - sigma, 1.7], "Omega": [40.0, 40.0]})
    assert checks._ranges_fraction_of(t) == 0.5
    f = np.array([checks.MEASURED["flight.ranges_all"](t, np.random.default_rng(s))
                  for s in range(10)])
    assert f.shape == (10, calibration.N_NOISE)
    share = 2 * float(np.mean(f)) - 1  # the outside design's share of samples inside
    assert share == pytest.approx(norm.cdf(-1.0), abs=0.05)  # 1000 samples: sd 0.012
    # the band is taken over those samples, N_NOISE per draw, and the predictive intervals
    # of the measured numbers draw theirs by the same function
    w, y = checks.band_values("flight.ranges_all")
    assert y.shape == (len(w), calibration.N_NOISE)
    assert set(checks.MEASURED) <= set(checks.DRAW_MEASURES)
    rng = np.random.default_rng(3)
    a = calibration.measured([1.0, 2.0], 0.5, np.random.default_rng(3))
    assert np.allclose(a, np.array([1.0, 2.0])[:, None]
                       + 0.5 * rng.standard_normal((2, calibration.N_NOISE)))


def test_quantiles_of_rows_of_samples_resample_whole_draws():
    """A draw's row of measured values weighs as one draw and a bootstrap resample takes or
    leaves it whole: draws that all hold the same row of samples give ends with no error
    (resampling single samples would give them one); one column is one value per draw."""
    rng = np.random.default_rng(5)
    y, w = rng.normal(size=30), rng.uniform(0.5, 1.0, 30)
    q1, e1 = calibration.quantiles_with_error(y, w)
    q2, e2 = calibration.quantiles_with_error(y[:, None], w)
    assert np.array_equal(q1, q2) and np.array_equal(e1, e2) and (e1 > 0).all()
    same = np.tile(rng.normal(size=calibration.N_NOISE), (30, 1))
    q3, e3 = calibration.quantiles_with_error(same, np.ones(30))
    assert np.allclose(e3, 0.0) and q3[0] < q3[1] < q3[2]
    with pytest.raises(ValueError, match="per draw"):
        calibration.quantiles_with_error(np.ones((3, 2)), [1.0, 1.0])


def test_band_verdicts_by_root_count_a_root_once():
    """Rows that restate one root discrepancy are one statement within a sample (as the
    scorecard counts them); rows of a root on either side of the sample line, or without a
    root, count apart; a root whose rows disagree is 'mixed'; an unknown root is an error."""
    from flexwing.registry import claims

    root = sorted(claims.roots())[0]
    ok, bad = "consistent at 95 %", "inconsistent at 95 %"
    rows = pd.DataFrame({"id": ["a", "b", "c", "d", "e"],
                         "root": [root, root, None, root, ""],
                         "sample": ["out", "out", "out", "in", "out"],
                         "verdict 95%": [bad, bad, ok, ok, ok]})
    g = figures_calibration.band_verdicts_by_root(rows)
    assert len(g) == 4 and sorted(g["sample"]) == ["in", "out", "out", "out"]
    r = g[(g["sample"] == "out") & (g["statement"] == root)].iloc[0]
    assert r["rows"] == ["a", "b"] and r["verdict 95%"] == bad
    assert r["title"] == claims.roots()[root].title
    mixed = rows.assign(**{"verdict 95%": [bad, ok, ok, ok, ok]})
    assert "mixed" in set(figures_calibration.band_verdicts_by_root(mixed)["verdict 95%"])
    with pytest.raises(ValueError, match="not one of"):
        figures_calibration.band_verdicts_by_root(rows.assign(root=["nope"] * 5))


def test_strides_leave_the_trend_verdicts():
    """Flying every 2nd or 4th draw (the strides of the Table 1, release and map bands) leaves
    the band verdict of every trend row where all draws put it, on the bands flown under
    every draw (the calibration chapter's claim)."""
    v = figures_calibration.stride_verdicts()
    assert set(v["stride"]) == {1, *figures_calibration.strides()} and {2, 4} <= set(v["stride"])
    base = v[v["stride"] == 1].set_index("row")["verdict"]
    assert len(base) == sum(k in KINDS for k, _ in checks.DRAW_MEASURES.values())
    for s, g in v[v["stride"] > 1].groupby("stride"):
        changed = g.set_index("row")["verdict"].ne(base)
        assert not changed.any(), (s, list(changed[changed].index))


def test_stride_effect_reads_the_bands_it_strides():
    """The stride check's full band ends are the figures' bands, and a strided end's shift is
    its move in its own bootstrap errors."""
    e = figures_calibration.stride_effect()
    b = bands.band("chordwise", "range").set_index(["family", "ratio"])
    row = e[(e["band"] == "chordwise range, thick_edges 0.5") & (e["stride"] == 2)]
    assert list(row["end"]) == ["low", "high"]
    assert row["full"].tolist() == pytest.approx(
        [b.loc[("thick_edges", 0.5), "low"], b.loc[("thick_edges", 0.5), "high"]], rel=1e-12)
    ok = e[(e["error"] > 0)]
    assert np.allclose(ok["shift"], (ok["strided"] - ok["full"]).abs() / ok["error"])
    t = figures_calibration.stride_table(e)
    assert list(t["band ends"]) == [int((e["stride"] == s).sum())
                                    for s in figures_calibration.strides()]


def test_trend_bands_carry_the_error_of_their_ends():
    """A trend row's band comes with the bootstrap error of its ends (checks.Band), recorded
    as rounded_quantiles rounds them, and the chapters print the figures' and the trend
    tables' bands with that error, at the digits it supports."""
    from flexwing.base.formatting import ends_text

    b = checks.band_95("chord.edges_worse")
    w, y = checks.band_values("chord.edges_worse")
    assert tuple(b) == calibration.rounded_quantiles(y, w, (0.025, 0.975))
    q, e = calibration.quantiles_with_error(y, w, (0.025, 0.975))
    assert b.error == float(np.max(e)) > 0 and b.unrounded == pytest.approx(tuple(q))
    assert ends_text(0.91892, 1.0529, 0.0152, " m") == "0.92 to 1.05 m (ends ± 0.04 m)"  # 2 s
    assert ends_text(0.0, 0.0, 0.0) is None and ends_text(1.0, 2.0, None) is None
    for kind in KINDS:
        s = figures_calibration.band_summary(kind)
        assert s["control_text"].endswith(" m)") and "(ends ± " in s["control_text"]
        t = figures_calibration.band_trend_table(kind)
        col = t["calibrated band of the measure"]
        assert col[col != "(a sign)"].str.contains("ends ±").all()


def test_tie_rule_reading_of_the_optimal_design():
    """The tie-rule reading counts a least-inertia wing with flexible tips among the best
    when it flies within SAME_RANGE of the longest flight, and not beyond it."""
    import pandas as pd

    from flexwing.registry import checks, criteria

    def table(deficit):
        return pd.DataFrame({"L_r/L": [0.5, 1.0], "W_r/W": [0.3, 0.6], "I_star": [1.0, 2.0],
                             "status": ["ok", "ok"], "range": [1.0 - deficit, 1.0]})

    assert checks.optimal_design_holds_with_ties(table(criteria.SAME_RANGE / 2))
    assert not checks.optimal_design_holds_with_ties(table(2 * criteria.SAME_RANGE))
    assert checks.optimal_design_holds(table(criteria.SAME_RANGE / 2)) == 0.0  # strict reading
