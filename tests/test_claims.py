"""The claims registry: every row evaluates, verdicts are computed and can fail, roles and
tolerances follow the written rules, and the committed scorecard matches the computed one."""

import math
import re
import tomllib

import pandas as pd
import pytest

from flexwing.paper import quoted
from flexwing.registry import claims, criteria


@pytest.fixture(scope="module")
def score():
    return claims.evaluate()


def test_every_claim_evaluates(score):
    errors = score[score["verdict"] == "error"]
    assert errors.empty, errors[["id", "note"]].to_string()
    assert len(score) >= 25


def test_no_verdict_is_typed_in_the_registry():
    with open(claims.DATA, "rb") as fh:
        raw = tomllib.load(fh)["claim"]
    for row in raw:
        assert "verdict" not in row and "factor" not in row, row["id"]
        assert row["quote"].strip() and row["section"].strip()


def test_every_override_has_a_reason():
    """tol/rtol override the one tolerance rule; each must say why (and the loader enforces
    it, so a registry without the reason does not load)."""
    for c in claims.load():
        if c.tol is not None or c.rtol is not None:
            assert c.tol_reason.strip(), c.id


def test_override_without_reason_is_rejected(tmp_path):
    p = tmp_path / "c.toml"
    p.write_text('[[claim]]\nid = "a"\nsection = "s"\nquote = "q"\nvalue = 1.0\nunit = "1"\n'
                 'rtol = 0.5\ncompute = "1.2"\nkind = "model"\n')
    with pytest.raises(ValueError, match="tol_reason"):
        claims.load(str(p))


def test_unknown_role_kind_form_and_hedge_are_rejected(tmp_path):
    for field, bad in (("role", "guess"), ("kind", "blog"), ("form", "sideways"),
                       ("hedge", "roughly"), ("compare", "log")):
        p = tmp_path / f"{field}.toml"
        p.write_text(f'[[claim]]\nid = "a"\nsection = "s"\nquote = "q"\nvalue = 1.0\n'
                     f'unit = "1"\n{field} = "{bad}"\ncompute = "1.0"\n'
                     + ('' if field == "kind" else 'kind = "model"\n'))
        with pytest.raises(ValueError, match=f"claim a: {field}"):
            claims.load(str(p))


BASE = '[[claim]]\nid = "a"\nsection = "s"\nquote = "q"\nvalue = 1.0\nunit = "1"\n' \
       'compute = "1.0"\n'


@pytest.mark.parametrize("extra, message", [
    ("", "claim a: kind is missing"),
    ('kind = "upper"\n', "is a form now"),
    ('kind = "model"\norigin = "paper"\n', "'origin' is replaced by kind"),
    ('kind = "measurement"\n', "paper_model"),
    ('kind = "measurement"\npaper_model = "misses"\n', "paper_model_quote"),
    ('kind = "model"\npaper_model = "misses"\n', "for kind 'measurement'"),
    ('kind = "model"\nthreshold_source = "because"\n', "must start 'paper: '"),
    ('kind = "model"\nrequires = "telepathy"\n', "requires"),
    ('kind = "model"\nvalid = "True"\n', "valid_reason"),
    ('kind = "model"\nroot = "nowhere"\n', "root = 'nowhere'"),
])
def test_schema_errors_name_the_row(tmp_path, extra, message):
    """Every malformed row is refused on load, with an error that names the row and field."""
    p = tmp_path / "c.toml"
    p.write_text(BASE + extra)
    with pytest.raises(ValueError, match=message):
        claims.load(str(p))


def test_root_lead_must_be_a_row_of_its_root(tmp_path):
    p = tmp_path / "c.toml"
    p.write_text('[[root]]\nid = "r"\ntitle = "t"\nlead = "a"\nexplain = "e"\n'
                 + BASE + 'kind = "model"\n')
    with pytest.raises(ValueError, match="must carry root"):
        claims.load(str(p))


def test_only_claim_rows_count_as_reproduced(tmp_path):
    p = tmp_path / "c.toml"
    rows = [("a", "claim", "1.0"), ("b", "input", "1.0"), ("c", "definition", "1.0"),
            ("d", "calibrated", "1.0"), ("e", "claim", "3.0")]
    text = "".join(f'[[claim]]\nid = "{i}"\nsection = "s"\nquote = "q"\nvalue = 1.0\n'
                   f'printed = "1.0"\nunit = "1"\nrole = "{r}"\ncompute = "{v}"\n'
                   f'kind = "model"\n' for i, r, v in rows)
    text += '[[claim]]\nid = "f"\nsection = "s"\nquote = "q"\nvalue = 1.0\nunit = "1"\n' \
            'role = "setting"\n'
    text += '[[claim]]\nid = "g"\nsection = "s"\nquote = "q"\nvalue = 1.0\nunit = "1"\n' \
            'kind = "extension"\ncompute = "1.0"\n'
    p.write_text(text)
    df = claims.evaluate(claims.load(str(p)))
    assert dict(zip(df["id"], df["verdict"], strict=True)) == {
        "a": "reproduced", "b": "input", "c": "definition", "d": "calibrated", "e": "differs",
        "f": "setting", "g": "reproduced"}
    n = claims.scorecard_counts(df)
    assert n["claims"] == 2 and n["reproduced"] == 1 and n["differs"] == 1
    assert n["input"] == n["definition"] == n["calibrated"] == n["setting"] == 1
    assert n["extension"]["claims"] == 1 and n["extension"]["reproduced"] == 1


def test_roles_of_the_registry(score):
    """Rows that restate an input or a definition are not claims."""
    role = dict(zip(score["id"], score["role"], strict=True))
    for i in ("table1.I_star_same", "span.dof", "span.zeta", "design.h", "s_chord.delta_beta"):
        assert role[i] == "definition", i
    for i in ("s_stiff.E", "design.E"):
        assert role[i] == "input", i
    assert role["tunnel.half_wing"] == "setting"
    for i in ("flight.control.range", "flight.tips075.range"):
        assert role[i] == "calibrated", i
    assert role["flight.loo.control"] == "claim" and role["flight.loo.tips075"] == "claim"
    assert set(score["role"]) <= set(claims.ROLES)
    assert set(score["origin"]) <= set(claims.ORIGINS)
    assert set(score.loc[score["role"] == "claim", "kind"]) <= set(claims.KINDS)


def test_no_claim_reads_back_an_input():
    """A claim's value must come from the model or a derivation, not from the constants it is
    compared with: no claim computes a bare PAPER attribute or its own quoted value."""
    for c in claims.load():
        if c.role != "claim" or c.compute is None:
            continue
        expr = c.compute.replace(" ", "")
        assert not re.fullmatch(r"(studies\.degrees\()?PAPER\.[\w.]+\)?([*/][\de.]+)?", expr), c.id
        assert f"quoted.value('{c.id}')" not in expr, c.id


def test_merged_duplicates_resolve_by_their_old_ids():
    assert claims.get("s_span.Vg").id == "design.Vg_formula"
    assert claims.get("tunnel.flight_speed").id == "flight.V"
    assert quoted.value("tunnel.flight_speed") == quoted.value("flight.V")


def test_verdict_rules():
    c = claims.Claim(id="x", section="s", quote="q", unit="1", value=2.0, printed="2.0")
    assert c.tolerance() == pytest.approx(0.05)
    assert claims.verdict(c, 2.04)[0] == "reproduced"
    v, f = claims.verdict(c, 3.0)
    assert v == "differs" and f == pytest.approx(1.5)
    assert claims.verdict(c, None)[0] == "needs data"
    assert claims.verdict(c, float("nan"))[0] == "error"
    up = claims.Claim(id="u", section="s", quote="q", unit="1", value=1.0, form="upper")
    assert claims.verdict(up, 0.99)[0] == "reproduced"
    assert claims.verdict(up, 1.0)[0] == "differs"  # "below": the bound itself fails
    rng = claims.Claim(id="r", section="s", quote="q", unit="1", form="range", low=1, high=2)
    assert claims.verdict(rng, 1.5)[0] == "reproduced"
    assert claims.verdict(rng, 2.5)[0] == "differs"
    inp = claims.Claim(id="i", section="s", quote="q", unit="1", value=3, role="input",
                       compute="3")
    assert claims.verdict(inp, 3.0)[0] == "input"
    assert claims.verdict(inp, 4.0)[0] == "differs"


def test_hedge_rule():
    about = claims.Claim(id="a", section="s", quote="q", unit="1", value=4.0, hedge="about")
    assert about.interval() == pytest.approx((3.6, 4.4))
    order = claims.Claim(id="o", section="s", quote="q", unit="1", value=1.0, hedge="order")
    assert order.interval() == pytest.approx((1 / 3, 3))
    nearly = claims.Claim(id="n", section="s", quote="q", unit="1", value=10, hedge="nearly_order")
    assert nearly.interval() == pytest.approx((10 ** 0.7, 11))
    assert claims.verdict(nearly, 6.3)[0] == "reproduced"
    assert claims.verdict(nearly, 3.7)[0] == "differs"
    exact = claims.Claim(id="e", section="s", quote="q", unit="1", value=1.0, hedge="exact")
    assert claims.verdict(exact, 1.0 + 1e-6)[0] == "differs"


def test_printed_precision_sets_tolerance():
    c = claims.Claim(id="x", section="s", quote="q", unit="1", value=4.73, printed="4.73")
    assert c.tolerance() == pytest.approx(0.005)
    c = claims.Claim(id="x", section="s", quote="q", unit="1", value=400, printed="400")
    assert c.tolerance() == pytest.approx(0.5)


def test_a_wrong_claim_is_flagged(tmp_path):
    p = tmp_path / "c.toml"
    p.write_text('[[claim]]\nid = "a"\nsection = "s"\nquote = "q"\nvalue = 5.0\nunit = "1"\n'
                 'compute = "1 + 1"\nkind = "model"\n')
    (row,) = claims.evaluate(claims.load(str(p))).to_dict("records")
    assert row["verdict"] == "differs" and row["factor"] == pytest.approx(0.4)


def test_registry_rejects_duplicates(tmp_path):
    p = tmp_path / "c.toml"
    block = ('[[claim]]\nid = "a"\nsection = "s"\nquote = "q"\nvalue = 1\nunit = "1"\n'
             'kind = "model"\n')
    p.write_text(block + block)
    with pytest.raises(ValueError, match="twice"):
        claims.load(str(p))


def test_unknown_claim_id():
    with pytest.raises(ValueError, match="no claim"):
        claims.get("not.a.claim")
    with pytest.raises(ValueError, match="no claim"):
        quoted.value("not.a.claim")


def test_known_discrepancies_are_detected(score):
    """The registry finds the printed slips this book documents (computed, not typed)."""
    df = score.set_index("id")
    assert df.loc["s_stiff.K_h", "factor"] == pytest.approx(1 / 27)  # flexwing / paper
    assert df.loc["main.transition_formula", "factor"] == pytest.approx(1 / math.pi)
    assert df.loc["s_span.base_M_aero", "verdict"] == "differs"
    assert df.loc["tunnel.piv_window", "flexwing"] == pytest.approx(0.084)
    assert df.loc["flight.tips075.dbeta", "flexwing"] == pytest.approx(4.0)


def test_qualitative_thresholds_are_the_criteria():
    """The thresholds typed in the registry are the documented ones (flexwing.registry.criteria)."""
    mm = criteria.RESOLVABLE_DEFLECTION * 1e3
    assert claims.get("span.tips_up_sim").value == pytest.approx(mm)
    assert claims.get("span.base_down_sim").value == pytest.approx(-mm)
    for i in ("chord.sharp_drop", "chord.sharp_transient", "chord.gradual_middle"):
        assert claims.get(i).value == pytest.approx(criteria.SHARP_SLOPE_RATIO), i
    assert claims.get("span.significant_decrease").value == pytest.approx(1 - criteria.SIGNIFICANT)
    assert claims.get("chord.transient_edges").value == pytest.approx(1 + criteria.SIGNIFICANT)
    assert claims.get("flight.ic_independent").value == pytest.approx(criteria.SIGNIFICANT)
    assert claims.get("span.no_outperform").tol == pytest.approx(criteria.OUTPERFORM_MARGIN)


def test_optimal_design_tests_both_parts(score):
    """'tips flexible AND moment of inertia minimal': the combined verdict is the AND of the
    two parts, each registered on its own."""
    v = dict(zip(score["id"], score["verdict"], strict=True))
    both = v["chord.optimal_tips"] == "reproduced" and v["chord.optimal_min_I"] == "reproduced"
    assert (v["chord.optimal_design"] == "reproduced") == both


def test_criteria_definitions():
    assert criteria.bends(3e-3, "up") and not criteria.bends(0.2e-3, "up")
    assert criteria.bends(-3e-3, "down") and not criteria.bends(3e-3, "down")
    with pytest.raises(ValueError, match="direction"):
        criteria.bends(1.0, "sideways")
    x = [0.1, 0.2, 0.3, 0.5, 0.7, 0.9]
    kink = [0.0, 1.0, 2.0, 2.2, 2.4, 2.6]  # slope 10 below 0.4, 1 above
    assert criteria.slope_ratio(x, kink, 0.4) == pytest.approx(10 / 1, rel=0.2)
    assert criteria.is_sharp(criteria.slope_ratio(x, kink, 0.4))
    assert not criteria.is_sharp(criteria.slope_ratio(x, x, 0.4))
    assert criteria.monotonic_sign([1, 2, 3], [3, 2, 1]) == -1
    assert criteria.monotonic_sign([1, 2, 3], [1, 3, 2]) == 0


def test_paper_numbers_are_counted_from_the_list():
    nums = claims.paper_numbers()
    cov = claims.number_coverage()
    assert cov["stated"] == len(nums)
    assert cov["registered"] >= 115
    ids = {k for c in claims.load() for k in (c.id, *c.aliases)}
    for _, r in nums.iterrows():
        assert (r["claim"] in ids) if r["claim"] else r["why_not"].strip(), r.to_dict()


def test_scorecard_csv_is_current(score):
    """data/scorecard.csv is the reviewed scorecard: a verdict or value that changes must be
    re-committed deliberately with `make scorecard`."""
    changes = claims.scorecard_changes(score)
    assert changes.empty, ("the computed scorecard differs from data/scorecard.csv; review and "
                           "run `make scorecard`:\n" + changes.to_string())


def test_front_page_counts_agree_with_scorecard_csv(score):
    """The counts by kind, a root counted once, are those of the committed scorecard."""
    committed = pd.read_csv(claims.SCORECARD, dtype=str, keep_default_na=False)
    cl = committed[committed["role"] == "claim"]
    leads = {r.lead for r in claims.roots().values()}
    once = cl[(cl["root"] == "") | cl["id"].isin(leads)]
    counts = claims.scorecard_counts(score)
    for kind in claims.KINDS:
        sub = once[once["kind"] == kind]
        for v in claims.CLAIM_VERDICTS:
            assert int((sub["verdict"] == v).sum()) == counts["by_kind"][kind][v], (kind, v)
    paper = once[once["kind"].isin(claims.PAPER_KINDS)]
    for v in claims.CLAIM_VERDICTS:
        assert int((paper["verdict"] == v).sum()) == counts[v], v
    assert counts["restatements"] == int((~cl.index.isin(once.index)).sum()) > 0


def test_every_claim_row_carries_the_referee_columns():
    """Each claim row of the committed scorecard has a kind, the continuous measure its
    verdict rests on (unless it needs data or is untestable), a threshold, the threshold's
    source (quoted from the paper or flexwing's choice with its reason) and the verdicts at
    half and double the threshold."""
    committed = pd.read_csv(claims.SCORECARD, dtype=str, keep_default_na=False)
    assert set(claims.REQUIRED_COLUMNS) <= set(committed.columns)
    assert not claims.missing_fields(committed), claims.missing_fields(committed)


@pytest.mark.parametrize("col", ["kind", "measure", "threshold", "threshold source",
                                 "verdict at half", "verdict at double"])
def test_a_claim_row_without_a_required_field_is_caught(col):
    """The check above can fail: blank one field of one claim row and it names the row."""
    committed = pd.read_csv(claims.SCORECARD, dtype=str, keep_default_na=False)
    i = committed.index[(committed["role"] == "claim")
                        & (committed["verdict"] == "differs")][0]
    broken = committed.copy()
    broken.loc[i, col] = ""
    assert (committed.loc[i, "id"], col) in claims.missing_fields(broken)
    assert claims.missing_fields(broken.drop(columns=[col])) == [("(table)", f"no column {col!r}")]
    odd = committed.copy()
    odd.loc[i, "threshold source"] = "borrowed from the wind tunnel"
    assert any(w.startswith("threshold source") for _, w in claims.missing_fields(odd))


def test_every_row_meets_the_standard_of_its_quantity():
    """Item 5 of the referee's issue, for every row of the registry: a difference of angles is
    a signed difference in degrees (never a ratio of angles), a gain in percent a difference
    in percentage points; a sign or yes/no claim shows no
    factor and says why it has no threshold to vary; a formula check is derived over printed
    (every factor flexwing / paper); a bound row names its threshold's source."""
    bad = []
    for c in claims.load():
        if c.role != "claim":
            continue
        if c.unit == "deg" and c.comparison != "difference":
            bad.append((c.id, "an angle compared as a ratio"))
        if c.unit == "%" and c.form == "value" and c.comparison != "difference":
            bad.append((c.id, "a percentage gain compared as a ratio of percentages"))
        sign = c.unit.startswith("sign") or "(1) or not (0)" in c.unit or \
            "both parts hold" in c.unit or c.unit == "regime code"
        if sign and c.comparison != "none":
            bad.append((c.id, "a sign or yes/no claim with a factor"))
        if c.unit.startswith("sign") and not (c.threshold_source and c.measure):
            bad.append((c.id, "a sign without its continuous measure or threshold source"))
        if c.unit.startswith("printed /"):
            bad.append((c.id, "printed / derived: the factor would be paper / flexwing"))
        if c.form in ("upper", "lower") and not c.threshold_source and c.tol is None:
            bad.append((c.id, "a bound without threshold_source"))
    assert not bad, bad


def test_measurement_rows_record_the_papers_own_model():
    for c in claims.load():
        if c.kind == "measurement":
            assert c.paper_model in claims.PAPER_MODEL, c.id


def test_threshold_scaling():
    """Half and double the threshold, for each form of claim."""
    c = claims.Claim(id="x", section="s", quote="q", unit="1", value=2.0, printed="2.0")
    assert c.interval(0.5) == pytest.approx((1.975, 2.025))
    rng = claims.Claim(id="r", section="s", quote="q", unit="1", form="range", low=1, high=3)
    assert rng.interval(2.0) == pytest.approx((0, 4))
    up = claims.Claim(id="u", section="s", quote="q", unit="mm", value=2.0, form="lower")
    assert up.interval(0.5)[0] == pytest.approx(1.0) and up.interval(2.0)[0] == pytest.approx(4)
    ratio = claims.Claim(id="v", section="s", quote="q", unit="1", value=0.9, form="upper",
                         ref=1.0)
    assert ratio.interval(2.0)[1] == pytest.approx(0.8)
    assert claims.verdict(ratio, 0.85)[0] == "reproduced"
    assert claims.verdict(ratio, 0.85, scale=2.0)[0] == "differs"
    order = claims.Claim(id="o", section="s", quote="q", unit="1", value=1.0, hedge="order")
    assert order.interval(0.5) == pytest.approx((1 / 2, 2))


def test_one_sided_range_scales_its_bound_not_the_midpoint():
    """A range whose question is one-sided halves and doubles the bound itself (from ref 0),
    the other end held; about the midpoint, doubling 2-30 mm would admit 0.1 mm."""
    two = claims.Claim(id="r", section="s", quote="q", unit="mm", form="range", low=2, high=30)
    one = claims.Claim(id="r", section="s", quote="q", unit="mm", form="range", low=2, high=30,
                       side="low", threshold_source="flexwing: one-sided")
    assert two.holds(0.1, 2.0)  # the midpoint rule's odd answer
    assert one.interval(0.5) == pytest.approx((1, 30)) and one.interval(2.0) == (4, 30)
    assert not any(one.holds(0.1, s) for s in (0.5, 1.0, 2.0))
    assert one.holds(1.5, 0.5) and not one.holds(1.5)
    high = claims.Claim(id="h", section="s", quote="q", unit="mm", form="range", low=2,
                        high=30, side="high", threshold_source="flexwing: one-sided")
    assert high.interval(0.5) == (2, 15) and high.interval(2.0) == (2, 60)
    assert "one-sided: >= 2 (halved 1, doubled 4)" in one.threshold()
    for c in claims.load():
        if c.side:
            assert c.form == "range" and c.threshold_source, c.id
    with pytest.raises(ValueError, match="side needs threshold_source"):
        claims._check(claims.Claim(id="b", section="s", quote="q", unit="1", form="range",
                                   low=1, high=2, side="low", kind="model"))


def test_a_tie_is_a_stated_physical_insignificance_and_is_not_scaled():
    c = claims.Claim(id="t", section="s", quote="q", unit="ratio", value=10,
                     hedge="nearly_order", tie="SAME_INERTIA")
    bare = claims.Claim(id="t", section="s", quote="q", unit="ratio", value=10,
                        hedge="nearly_order")
    assert not bare.holds(5.0) and c.holds(5.0)  # 0.24 % short of 10^0.7: a tie
    assert not c.holds(5.0 * (1 - 2 * criteria.SAME_INERTIA))
    assert not c.holds(5.0, 0.5)  # the halved threshold (a ratio above 7.1) is not tied
    mass = claims.get("design.mass")  # the insignificance is the paper's mass tolerance
    assert criteria.SAME_INERTIA == pytest.approx(
        (mass.high - mass.low) / (mass.high + mass.low))
    with pytest.raises(ValueError, match="tie"):
        claims._check(claims.Claim(id="b", section="s", quote="q", unit="1", value=1,
                                   tie="NO_SUCH", kind="model"))


def test_I_order_rests_on_the_built_range():
    """design.I_order is judged at the narrowest strip of the built range (where the closed
    form (7 - 6w + 2w^2)/(1 + 2w^2) of a three-sheet chordwise wing gives 5), not at the grid's
    extreme, which appears only in its sensitivity."""
    from flexwing.studies import paper

    for w in (0.1, 0.25, 0.5, 1.0):
        assert paper.chordwise_I_range(w) == pytest.approx((7 - 6 * w + 2 * w * w)
                                                           / (1 + 2 * w * w))
    c = claims.get("design.I_order")
    assert claims.compute(c) == pytest.approx(paper.chordwise_I_range(criteria.BUILT_RANGE[0]))
    sens = claims.sensitivity(c)
    assert all("not built" in k or "built range" in k or "limit" in k for k in sens)
    assert c.tie == "SAME_INERTIA" and c.threshold_source.startswith("flexwing: ")


def test_new_verdicts_are_computed():
    """Ambiguous reading, not testable with this model, outside the model's validity."""
    c = claims.Claim(id="x", section="s", quote="q", unit="1", value=2.0, printed="2.0",
                     kind="model")
    assert claims.verdict(c, 2.0, reading_values={"a": 2.0, "b": 3.0})[0] == claims.AMBIGUOUS
    assert claims.verdict(c, 2.0, reading_values={"a": 2.0, "b": 2.01})[0] == "reproduced"
    assert claims.verdict(c, 2.0, reading_values={"a": 5.0, "b": 3.0})[0] == "differs"
    assert claims.verdict(c, 2.0, valid=False)[0] == claims.OUTSIDE
    t = claims.Claim(id="t", section="s", quote="q", unit="1", value=2.0, kind="measurement",
                     paper_model="not stated", requires="tip_vortex")
    assert claims.verdict(t, 2.0)[0] == claims.UNTESTABLE


def test_factor_has_one_direction_and_signs_show_none():
    c = claims.Claim(id="x", section="s", quote="q", unit="1", value=2.0)
    assert claims.factor(c, 3.0) == pytest.approx(1.5)  # flexwing / paper
    d = claims.Claim(id="d", section="s", quote="q", unit="deg", value=5.0, compare="difference")
    assert claims.factor(d, 4.0) is None and claims.difference(d, 4.0) == pytest.approx(-1.0)
    s = claims.Claim(id="s", section="s", quote="q", unit="sign", value=1.0, compare="none")
    assert claims.factor(s, -1.0) is None and claims.verdict(s, -1.0)[1] is None


def test_monotonic_tolerates_the_noise_floor():
    x = [1, 2, 3, 4]
    noisy = [1.0, 0.5, 0.5 + 1e-9, 0.1]  # a flat step with integration noise
    assert criteria.monotonic_sign(x, noisy) == 0
    assert criteria.monotonic_sign(x, noisy, floor=1e-6) == -1
    assert criteria.monotonic_sign(x[:3], [1.0, 1.0 + 1e-9, 1.0], floor=1e-6) == 0  # all ties
    assert criteria.counter_step(x, noisy, -1) == pytest.approx(1e-9)


def test_descent_bias_rows_are_the_ones_calibration_removes():
    """A row restates the descent-angle bias only if the calibration that removes that bias
    (coefficients fitted to the control) leaves it consistent at 95 %; a row that stays
    inconsistent carries another discrepancy (the 0.75 wing's: the missing tip gain) and is
    filed under that one. Rows without a predictive interval are not judged here."""
    score = claims.evaluate()
    banded = score[score["verdict 95%"] != ""]
    bias = banded[banded["root"] == "descent_bias"]
    assert len(bias) >= 2
    assert set(bias["verdict 95%"]) == {"consistent at 95 %"}, bias[["id", "verdict 95%"]]
    tips = banded[banded["id"].isin(["flight.tips075.beta", "flight.tips075.range",
                                     "flight.loo.tips075"])]
    assert set(tips["verdict 95%"]) == {"inconsistent at 95 %"}
    assert set(tips["root"]) == {"no_tip_gain"}
