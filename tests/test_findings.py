"""The front page's findings and the scorecard's presentation, on a scorecard fixture: the
sentences are built from the values and verdicts (a changed value or verdict rewrites them), a
missing row is an error, and only claim rows count as reproduced / differs / needs data."""

import json
import math
import re

import pandas as pd
import pytest

from flexwing.present import findings, scorecard
from flexwing.registry import claims

# A test fixture in the shape of claims.evaluate(): the numbers are arbitrary (not flexwing's
# and not the paper's); they only exercise the sentence building.
FIXTURE = {
    "flight.control.beta": (49.1, "differs", "43", "deg"),
    "flight.V": (1.8, "reproduced", "1.5-1.9", "m/s"),
    "flight.Omega": (33.0, "reproduced", "25-50", "rad/s"),
    "flight.control.range": (0.78, "differs", "1", "m"),
    "flight.tips075.range": (0.78, "differs", "1.15", "m"),
    "span.no_outperform_tips": (0.999, "reproduced", "< 1", "max range / control range"),
    "span.no_outperform": (1.08, "differs", "< 1", "max range / control range"),
    "span.tips_up_sim": (0.0002, "reproduced", "> 0", "min tip displacement (mm)"),
    "span.base_down_sim": (11.0, "differs", "< 0", "max tip displacement (mm)"),
    "coupled.tips_up": (4.0, "reproduced", "> 2", "min tip displacement (mm)"),
    "coupled.base_down": (-9.0, "reproduced", "< -2", "max tip displacement (mm)"),
    "flight.all_tumble": (0.9, "differs", "1", "fraction"),
    "coupled.all_tumble": (0.8, "differs", "1", "fraction"),
    "coupled.significant_decrease": (0.7, "reproduced", "< 0.9", "1"),
    "coupled.improvement": (0.0, "differs", "15", "%"),
    "coupled.optimum": (1.0, "differs", "0.75", "L_r/L"),
    "coupled.window": (0.0, "differs", "1", "fraction"),
    "scaling.tips_ratio": (1.5, "reproduced", "1.5", "1"),
    "scaling.buckling": (2.9, "reproduced", "< 4.73", "1"),
    "table1.I_star": (0.42, "differs", "3.60", "1"),
    "design.Cy_formula": (1 / 23.8, "differs", "1", "derived / printed"),
    "table1.Cy": (0.006, "differs", "0.02", "1"),
    "chord.beta_equal": (1.2, "reproduced", "0-2", "deg"),
    "chord.beta_value": (48.0, "differs", "43", "deg"),
    "chord.monotonic_edges": (-0.99, "reproduced", "< -0.9", "1"),
    "s_chord.transition": (3.87, "reproduced", "4.0", "1"),
    "main.transition": (12.2, "differs", "4.0", "1"),
    "s_stiff.K_h": (1 / 27.0, "differs", "1", "derived / printed"),
    "design.h_f": (0.1, "input", "0.1", "mm"),
    "coupled.no_outperform": (0.9999, "reproduced", "< 1", "max range / control range"),
    "tunnel.flutter_faster": (2.0, "reproduced", "> 1", "1"),
    "ext.added_mass.control.beta": (43.0, "reproduced", "43", "deg"),
    "ext.added_mass.tau_linear": (1.0, "differs", "0.16", "s"),
    "ext.added_mass.chordwise_tumble": (0.75, "differs", "1", "1"),
    "flight.tips075.gain": (15.0, "reproduced", "≈ 15", "%"),
    "flight.tips075.dbeta": (4.0, "differs", "≈ 5", "deg"),
    "span.significant_decrease": (0.2, "reproduced", "< 0.9", "1"),
    "table1.m": (1.3, "input", "1.30", "g"),
    "ext.central.flutter_in_flight": (0.25, "differs", "> 1", "1"),
    "ext.central.flexibility_coupled": (-0.5, "differs", "15", "%"),
    "ext.central.flexibility_calibrated": (-0.1, "differs", "15", "%"),
    "ext.central.extension_top": (3.0, "differs", "15", "%"),
    "ext.central.resolution": (6.0, "reproduced", "< 15", "%"),
    "ext.central.layout_alone": (0.0, "reproduced", "0", "%"),
}


def _factor(val, paper):
    ref = float(re.match(r"[<>≈ ]*(-?[0-9.]+)", paper).group(1))
    return None if val is None or ref == 0 else val / ref


def fixture(**changes) -> pd.DataFrame:
    rows = []
    for cid, (val, verdict, paper, unit) in FIXTURE.items():
        val, verdict = changes.get(cid, (val, verdict))
        rows.append({"id": cid, "section": "Exp. design, Wing design" if cid.startswith("design")
                     else "S-chord", "quote": f"quote of {cid}", "paper": paper, "unit": unit,
                     "flexwing": val, "verdict": verdict,
                     "factor": _factor(val, paper),
                     "computed by": "scaling.printed_ratio(...)", "note": ""})
    return pd.DataFrame(rows)


def test_there_are_eight_to_twelve_findings_each_one_linked_sentence():
    fs = findings.findings(fixture())
    assert 8 <= len(fs) <= 12
    for f in fs:
        assert f.text.endswith(".")
        assert f.target.startswith(("fig-", "tbl-"))
    md = findings.markdown(fixture())
    assert md.count("{numref}`") == len(fs)


def test_the_coupled_finding_reports_the_consistent_models_rows():
    text = findings.coupled_model(findings.Rows(fixture())).text
    assert "reproduces the losses" in text and "0.70 times" in text
    assert "(the rigid wing)" in text and "0 % of the tip wings" in text
    moved = findings.coupled_model(findings.Rows(fixture(**{
        "coupled.significant_decrease": (0.95, "differs"), "coupled.optimum": (0.75,
                                                                               "reproduced"),
        "coupled.window": (0.5, "differs")}))).text
    assert "does not reproduce the losses" in moved and "(the rigid wing)" not in moved
    assert "50 % of the tip wings" in moved


def test_a_changed_value_or_verdict_rewrites_the_sentence():
    base = findings.control_wing(findings.Rows(fixture())).text
    assert "49.1" in base and "**differs**" in base and "steeper" in base
    moved = findings.control_wing(findings.Rows(fixture(
        **{"flight.control.beta": (42.0, "differs")}))).text
    assert "42.0" in moved and "shallower" in moved
    gain = findings.tip_gain(findings.Rows(fixture())).text
    assert "not reproduced" in gain
    gain2 = findings.tip_gain(findings.Rows(fixture(
        **{"flight.tips075.range": (1.15, "reproduced")}))).text
    assert "not reproduced" not in gain2 and "+47.4 %" in gain2
    out = findings.control_wing(findings.Rows(fixture(**{"flight.V": (2.5, "differs")}))).text
    assert "speed fall outside" in out
    bend = findings.bending_direction(findings.Rows(fixture())).text
    assert "+11 mm" in bend and "bend up" in bend
    bend = findings.bending_direction(findings.Rows(fixture(
        **{"span.tips_up_sim": (-0.5, "differs")}))).text
    assert "do not bend up" in bend and "-0.5 mm" in bend


def test_the_central_claim_finding_follows_its_rows():
    text = findings.central_claim(findings.Rows(fixture())).text
    assert "stay 4.0 times below" in text and "-0.50 %" in text and "+3.0 %" in text
    assert "above 6.0 %" in text and "ambiguous" not in text
    assert text.startswith("If flutter onset is set by the reduced velocity")
    assert "not tested" in text
    moved = findings.central_claim(findings.Rows(fixture(**{
        "ext.central.flutter_in_flight": (1.5, "reproduced"),
        "ext.central.resolution": (6.0, "ambiguous reading")}))).text
    assert "tips at $L_r/L$ = 0.75 reach the reduced velocity" in moved
    assert "spread of the seven-flight means (**ambiguous reading**)" in moved


def test_a_ratio_within_the_noise_of_one_is_printed_as_a_bound():
    assert findings._sig4(1.0000001) == "1 (within 10⁻⁵)"
    assert findings._sig4(0.99999993) == "1 (within 10⁻⁵)"
    assert findings._sig4(1.324) == "1.324"
    assert findings._sig4(1.0002) != "1 (within 10⁻⁵)"


def test_tips_that_bend_up_too_little_to_see_are_said_to_bend_up():
    text = findings.bending_direction(findings.Rows(fixture(
        **{"span.tips_up_sim": (0.06, "differs")}))).text
    assert "bend up in every Table 1 design, but by less than the wing's own thickness" in text
    assert "+0.06 mm" in text


def test_a_missing_row_is_an_error_naming_it():
    df = fixture().query("id != 'table1.I_star'")
    with pytest.raises(KeyError, match="table1.I_star"):
        findings.findings(df)
    df = fixture(**{"table1.I_star": (None, "error")})
    with pytest.raises(ValueError, match="table1.I_star"):
        findings.findings(df)


def test_every_row_the_findings_use_is_in_the_registry():
    for cid in findings.USED_IDS:
        claims.get(cid)
    assert set(findings.USED_IDS) <= set(FIXTURE)


def test_summary_counts_only_claim_rows_as_verdicts():
    s = scorecard.summary(fixture())
    total = s[s["section of the paper"] == "**all sections**"].iloc[0]
    df = scorecard.normalise(fixture())
    cl = df[df["role"] == "claim"]
    assert total["reproduced"] == (cl["verdict"] == "reproduced").sum()
    assert total["differs"] == (cl["verdict"] == "differs").sum()
    assert total["input"] == 2  # design.h_f, table1.m: inputs, not counted as reproduced
    assert total["reproduced"] + total["differs"] + total["needs data"] == len(cl)


def test_the_full_table_has_a_badge_a_link_and_the_id_not_leading():
    md = scorecard.table_markdown(fixture())
    lines = md.splitlines()[2:]
    assert len(lines) == len(FIXTURE) - 2  # the input rows are shown apart
    for line in lines:
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert not cells[0].startswith("`")  # the claim in words comes first
        assert "{bdg-" in cells[3]
        assert "{numref}" in cells[4] or "{doc}" in cells[4]
    # formula checks say in words what is compared
    row = next(line for line in lines if "design.Cy_formula" in line)
    assert "flexwing's derivation over the printed expression" in row
    assert "differs ×" in row


def test_every_registry_row_has_a_place_in_the_book():
    where = scorecard.explained_in()
    for c in claims.load():
        assert scorecard.link_for(c.id, where)


def test_export_writes_csv_and_json(tmp_path):
    csv, js = scorecard.export(fixture(), tmp_path)
    back = pd.read_csv(csv)
    assert list(back["id"]) == list(FIXTURE)
    records = json.loads(js.read_text())
    assert records[0]["verdict"] == FIXTURE["flight.control.beta"][1]
    assert {"role", "origin", "where"} <= set(records[0])


def test_the_thesis_and_the_boxes_read_the_paper_numbers_from_the_rows():
    df = fixture()
    assert "15 % farther" in findings.thesis(df) and "1.15 m against 1 m" in findings.thesis(df)
    df.loc[df["id"] == "flight.tips075.gain", "paper"] = "≈ 12"
    assert "12 % farther" in findings.thesis(df)
    counts = {"by_kind": {"model": {"reproduced": 2, "differs": 1},
                          "erratum": {"differs": 1}}, "claims": 4, "restatements": 1}
    for chapter in findings.CHAPTERS:
        box = findings.box_markdown(fixture(), chapter, counts)
        assert box.startswith("**The paper claims.**") and "**How sure.**" in box
        assert ("Of the 4 claims this chapter tests (1 row restating a root discrepancy "
                "counted with its root), by kind: checks of the paper's text for slips (1): "
                "1 differs; the paper's model and derivations (3): 2 are reproduced and "
                "1 differs.") in box
    with pytest.raises(KeyError, match="no finding box"):
        findings.box_markdown(fixture(), "no_such_chapter")


def test_chapter_counts_fold_a_root_and_split_by_kind():
    """A chapter's counts: by kind, the rows of one root counted once with the lead's verdict
    (the first row's when the lead is not in the chapter)."""
    root = next(iter(claims.roots().values()))
    other = next(c.id for c in claims.load() if c.root == root.id and c.id != root.lead)
    df = pd.DataFrame({"id": [root.lead, other, "x.a", "x.b"], "role": ["claim"] * 4,
                       "kind": ["measurement", "measurement", "model", "erratum"],
                       "root": [root.id, root.id, "", ""],
                       "verdict": ["differs", "reproduced", "reproduced", "differs"]})
    c = claims.chapter_counts(df)
    assert c["claims"] == 3 and c["restatements"] == 1
    assert c["by_kind"]["measurement"] == {"differs": 1}
    c = claims.chapter_counts(df.iloc[1:])  # the lead is elsewhere: the first row stands
    assert c["by_kind"]["measurement"] == {"reproduced": 1} and c["restatements"] == 0
    c = claims.chapter_counts(df.iloc[[0, 1, 0]].assign(id=[root.lead, other, "dup"]))
    assert c["claims"] == 1 and c["restatements"] == 2


def test_counts_by_kind_count_only_claims_each_row_once():
    df = fixture()
    df["role"] = ["input" if v == "input" else "claim" for v in df["verdict"]]
    df["origin"] = ["extension" if i.startswith(("ext.", "coupled.")) else "paper"
                    for i in df["id"]]
    df["audit"] = ["slip" if i == "design.Cy_formula" else "" for i in df["id"]]
    counts = findings.verdict_counts(df)
    assert counts.values.sum() == (df["role"] == "claim").sum()
    assert counts.loc["erratum", "differs"] == 1
    assert counts.loc["extension"].sum() == ((df["origin"] == "extension")
                                             & (df["role"] == "claim")).sum()
    sentence = findings.verdicts_sentence(counts)
    cl = df[df["role"] == "claim"]
    n_paper = int((cl["origin"] == "paper").sum())
    assert f"Of the paper's {n_paper} claims" in sentence  # never the total with flexwing's
    assert f"{int((cl['origin'] != 'paper').sum())} claims about" in sentence
    assert f"Of {len(cl)} claims" not in sentence
    df["kind"] = "measurement"  # with the registry's kinds, its own counts are used
    df["root"], df["paper's model"] = "", "not stated"
    assert list(findings.verdict_counts(df).index) == ["measurement"]
    assert findings.verdict_counts(df).values.sum() == (df["role"] == "claim").sum()
    fig = findings.verdict_figure(counts)
    assert len(fig.axes[0].patches) >= len(counts)


def test_every_model_chapter_opens_with_its_finding_box():
    from pathlib import Path

    book = Path(__file__).resolve().parents[1] / "book"
    for chapter in findings.CHAPTERS:
        text = (book / f"{chapter}.md").read_text()
        title = re.search(r"^# .*$", text, re.M)
        first_cell = text.index("```{code-cell}", title.end())
        assert f'finding_box("{chapter}")' in text[first_cell:first_cell + 200], chapter


def test_the_front_page_title_says_what_the_verdicts_say():
    """The title states that no quasi-steady model gives the 15 % gain: the registry's verdicts
    must say the same for the paper's model, the calibrated one and the coupled one."""
    from pathlib import Path

    intro = (Path(__file__).resolve().parents[1] / "book" / "intro.md").read_text()
    title = re.search(r"^# (.*)$", intro, re.M).group(1)
    assert "no quasi-steady model gives the 15\u00a0% gain" in title
    ids = ("flight.tips075.range", "flight.improvement", "coupled.improvement",
           "ext.central.flexibility_calibrated")
    score = claims.evaluate([claims.get(i) for i in ids])
    v = dict(zip(score["id"], score["verdict"], strict=True))
    assert all(v[i] == "differs" for i in ids), v


def test_the_coupled_finding_names_the_verdicts_its_open_choices_move():
    table = pd.DataFrame({"claim": ["coupled.a", "coupled.b", "coupled.c"],
                          "at O": ["reproduced (1)", "differs (0)", "differs (0.9)"],
                          "at G": ["reproduced (1)", "reproduced (1)", "differs (0.8)"],
                          "elements": ["reproduced (1)", "differs (0)", "reproduced (0.7)"]})
    moved = findings.moved_by_choice(table)
    assert moved == ["coupled.b", "coupled.c"]
    text = findings.coupled_model(findings.Rows(fixture()), moved).text
    assert "2 of the coupled model's verdicts (`coupled.b`, `coupled.c`) move" in text
    assert "tbl-load-sensitivity" in text and text.endswith(".")
    none = findings.coupled_model(findings.Rows(fixture()), []).text
    assert "none of these verdicts moves" in none
    assert "tbl-load-sensitivity" not in findings.coupled_model(findings.Rows(fixture())).text


def test_the_front_page_counts_fold_the_roots_and_keep_the_paper_apart():
    """The front page's figure and sentence count the registry's claims as the counts table
    does (a root discrepancy once; inputs and settings, which have no kind, do not switch the
    counts to one row each), and the paper's claims apart from flexwing's and the peers'."""
    score = claims.evaluate()
    counts = findings.verdict_counts(score)
    c = claims.scorecard_counts(score)
    paper = [k for k in counts.index if k in claims.PAPER_KINDS]
    assert int(counts.loc[paper].values.sum()) == c["claims"]
    assert c["restatements"] > 0
    sentence = findings.verdicts_sentence(counts)
    assert f"Of the paper's {c['claims']} claims" in sentence
    others = c["extension"]["claims"] + c["peer"]["claims"]
    assert f"{others} claims about" in sentence


def test_the_fold_clause_says_which_model_folds_and_which_does_not():
    """The buckling finding's fold clause is built from each model's fold threshold: a model
    that folds no base is named among those that do not, one that folds is named with its
    threshold, and the centre-of-mass threshold is stated either way."""
    folds = {"flight": {"printed": 0.0, "centre-of-mass": 0.0, "coupled": 0.0,
                        "derived": 0.625}, "free body": 0.022}
    text = findings.fold_clause(folds)
    assert "no flexible-base hinge folds in the paper's model (printed hinge terms), the " \
           "centre-of-mass variant or the coupled model" in text
    assert "derived hinge-on-axis variant folds every base up to $L_r/L$ = 0.625" in text
    assert "0.022" in text
    flipped = findings.fold_clause({"flight": {"printed": 0.3, "coupled": 0.0},
                                    "free body": 0.0})
    assert "the paper's model (printed hinge terms) folds every base up to $L_r/L$ = 0.3" \
        in flipped and "no base would fold" in flipped
    r = findings.Rows(fixture())
    assert findings.fold_clause(folds) in findings.buckling(r, folds).text
    assert "fold" not in findings.buckling(r).text


def test_the_front_pages_first_screen_follows_the_verdicts():
    """The three findings in short are built from the rows: a changed verdict rewrites them."""
    score = claims.evaluate()
    text = findings.in_short(score)
    assert text.count("\n- ") == 2 and text.startswith("- **The 15\u00a0% gain**")
    moved = score.copy()
    i = moved.index[moved["id"] == "coupled.no_outperform"][0]
    moved.loc[i, "verdict"] = "differs"
    j = moved.index[moved["id"] == "flight.improvement"][0]
    moved.loc[j, "paper's model"] = "matches"
    out = findings.in_short(moved)
    assert "has a wing beat the control (**differs**)" in out
    assert "unlike the paper's own model" in out and "unlike" not in text


def test_a_verdict_that_turns_at_twice_its_threshold_says_so():
    rows = fixture(**{"chord.beta_equal": (2.2, "differs")})
    rows["verdict at double"] = rows["verdict"]
    text = findings.chordwise(findings.Rows(rows)).text
    assert "spread 2.2° against the 2°" in text and "twice" not in text
    rows.loc[rows["id"] == "chord.beta_equal", "verdict at double"] = "reproduced"
    text = findings.chordwise(findings.Rows(rows)).text
    assert "allows, **differs**; **reproduced** at twice that)" in text


def test_pages_print_values_as_the_committed_scorecard_rounds_them():
    """A value below the row's numerical quantum (a gain of 6e-6 % on a ±1.5 point tolerance)
    is printed as the committed scorecard records it, not with digits of integration noise."""
    row = {"id": "flight.improvement", "flexwing": 5.619e-6}
    assert scorecard.shown_value(row) == 0.0
    assert scorecard.shown_value({"id": "flight.improvement", "flexwing": 12.345}) == 12.3
    assert scorecard.shown_value({"id": "no.such.row", "flexwing": 1.23456}) == 1.23456
    assert scorecard.shown_value({"id": "flight.improvement", "flexwing": math.nan}) is None
    score = claims.evaluate()
    html = scorecard.tool_html(score[score["id"] == "flight.improvement"])
    assert "5.619" not in html and "10⁻⁶" not in html


def test_formula_checks_are_counted_apart_from_results():
    """The paper's claims split into checks of printed formulas and results, each counted
    once, and the front page's sentence names the formula checks apart."""
    score = claims.evaluate()
    k = claims.counts_by_kind(score)
    assert k["formula"]["claims"] + k["results"]["claims"] == k["paper"]["claims"]
    assert k["formula"]["claims"] > 0 and k["results"]["claims"] > 0
    formula_ids = {c.id for c in claims.load() if c.role == "claim" and c.is_formula}
    assert "design.Cy_formula" in formula_ids and "flight.control.beta" not in formula_ids
    text = findings.counts_sentence(score)
    assert f"{k['formula']['claims']} check a printed formula" in text
    assert f"The other {k['results']['claims']} test" in text
    moved = score.copy()
    moved.loc[moved["id"] == "design.Cy_formula", "formula"] = False
    assert claims.counts_by_kind(moved)["formula"]["claims"] == k["formula"]["claims"] - 1
