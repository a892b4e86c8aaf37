"""What flexwing found: the front page's findings, each one sentence built from the computed
scorecard (flexwing's values and the verdicts of :func:`flexwing.registry.claims.evaluate`), so
that a
change of the model rewrites it. Each finding names the book section that shows it.

A finding is a function of the scorecard DataFrame only (columns id, paper, flexwing,
verdict, factor, unit); nothing here computes physics or decides a verdict. A missing row
raises KeyError naming it, so a renamed claim cannot silently drop a finding.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import matplotlib.pyplot as plt
import pandas as pd

from flexwing.base.formatting import fmt
from flexwing.present import figures
from flexwing.registry.claims import PAPER_KINDS, scorecard_counts


@dataclass(frozen=True)
class Finding:
    text: str    # one sentence, MyST markdown
    target: str  # label of the figure or table that shows it
    where: str   # the section, in words, for the link text
    chapter: str = ""  # the chapter (book/<chapter>.md) whose finding box shows it


class Rows:
    """Lookup of scorecard rows by id."""

    def __init__(self, score: pd.DataFrame):
        self.by_id = {r["id"]: r for r in score.to_dict("records")}

    def __call__(self, cid: str) -> dict:
        if cid not in self.by_id:
            raise KeyError(f"the scorecard has no row {cid!r}, which a front-page finding uses")
        return self.by_id[cid]

    def value(self, cid: str) -> float:
        v = self(cid)["flexwing"]
        if v is None or (isinstance(v, float) and not math.isfinite(v)):
            raise ValueError(f"claim {cid!r} has no computed value (verdict "
                             f"{self(cid)['verdict']!r}); a finding needs it")
        return float(v)

    def verdict(self, cid: str) -> str:
        return self(cid)["verdict"]

    def holds(self, cid: str) -> bool:
        return self.verdict(cid) in ("reproduced", "input", "definition", "calibrated")


def verdict_words(v: str) -> str:
    """A verdict as it reads in a sentence, in bold."""
    return {"reproduced": "**reproduced**", "differs": "**differs**",
            "needs data": "**needs data**", "calibrated": "**calibrated** (not an independent "
            "check)", "error": "**could not be computed**"}.get(v, f"**{v}**")


#: A range ratio closer to 1 than this is printed as "1 within 10^-5": equal to the control's
#: range at every precision that matters (the flight ranges' numerical noise floor,
#: checks.range_noise_floor, is about 5e-7 of a range; printing more digits would show noise).
NEAR_ONE = 1e-5


def _sig4(x: float) -> str:
    """A ratio near 1: 4 significant figures, more when x - 1 is smaller than 10^-3 (the book's
    formatter), and within :data:`NEAR_ONE` of 1 the bound "1 (within 10⁻⁵)"."""

    d = abs(x - 1.0)
    if d < NEAR_ONE:
        return "1 (within 10⁻⁵)"
    sig = 4 if d >= 1e-3 else min(8, 2 - math.floor(math.log10(d)))
    return fmt(x, sig=sig, strip=sig > 4)


def _pct(x: float) -> str:
    s = f"{x:+.1f}"
    return "±0.0" if s in ("+0.0", "-0.0") else s


def control_wing(r: Rows) -> Finding:
    b = r.value("flight.control.beta")
    inside = [name for cid, name in (("flight.V", "speed"), ("flight.Omega", "tumbling rate"))
              if r.holds(cid)]
    outside = [name for cid, name in (("flight.V", "speed"), ("flight.Omega", "tumbling rate"))
               if not r.holds(cid)]
    parts = []
    if inside:
        parts.append(f"its {' and '.join(inside)} lie inside the measured ranges")
    if outside:
        parts.append(f"its {' and '.join(outside)} fall outside them")
    side = "steeper than" if b > 43 else "shallower than" if b < 43 else "equal to"
    return Finding(
        f"flexwing's reconstruction of the paper's rigid model, which the paper reports matching "
        f"the control wing's flight quantitatively, descends at β = {b:.1f}°, {abs(b - 43):.1f}° "
        f"{side} the 43° measured ({verdict_words(r.verdict('flight.control.beta'))}); "
        + ", and ".join(parts) + ". The text gives the force coefficients' fitted maxima but "
        "not their curves over the angle of attack, which flexwing had to choose; fitted to the "
        "control's own measurements, the coefficients close the gap.",
        "tbl-rigid-claims", "The rigid control wing", chapter='rigid')


def control_range(r: Rows) -> Finding:
    x = r.value("flight.control.range")
    return Finding(
        f"The text does not give the release height; flexwing takes the glide height "
        f"x tan β of the paper's quoted (β, range) pairs plus the model's own drop before its "
        f"glide sets in, and from there the control lands {x:.2f} m from the release against "
        f"the quoted 1 m ({verdict_words(r.verdict('flight.control.range'))}), shorter because "
        f"its glide is steeper: the same discrepancy as the descent angle, not a second one.",
        "fig-release-setup",
        "The rigid control wing, release height", chapter='rigid')


def tip_gain(r: Rows) -> Finding:
    x075 = r.value("flight.tips075.range")
    x0 = r.value("flight.control.range")
    gain = 100 * (x075 / x0 - 1)
    best = r.value("span.no_outperform_tips")
    v = r.verdict("flight.tips075.range")
    verb = {"reproduced": "is reproduced",
            "calibrated": "is matched only through the calibrated release height"}.get(
        v, "is **not reproduced**")
    own = ("as the paper's own quasi-steady model found"
           if r.holds("span.no_outperform_tips") else "unlike the paper's own model")
    return Finding(
        f"The measured 15 % range gain of tips at $L_r/L$ = 0.75 {verb} "
        f"({verdict_words(v)}): the paper's model flies that wing {x075:.2f} m, {_pct(gain)} % "
        f"against the control, and its best tip-flexible wing reaches {_sig4(best)} times the "
        f"control's range, {own} ({verdict_words(r.verdict('span.no_outperform_tips'))}).",
        "fig-spanwise-performance", "Spanwise flexibility, flight performance", chapter='spanwise')


def flexible_base(r: Rows) -> Finding:
    best_all = r.value("span.no_outperform")
    best_tips = r.value("span.no_outperform_tips")
    best_cpl = r.value("coupled.no_outperform")
    who = ("a base-flexible wing" if best_all > best_tips else "a tip-flexible wing")
    return Finding(
        f"Over both spanwise families the paper's 'no wing outperforms the control' "
        f"{'holds' if r.holds('coupled.no_outperform') else 'fails'} in the coupled multibody "
        f"model, flexwing's mechanics-consistent baseline (best wing {_sig4(best_cpl)} times "
        f"the control's range, {verdict_words(r.verdict('coupled.no_outperform'))}); in the "
        f"paper's one-way model with its printed hinge terms it "
        f"{'holds' if r.holds('span.no_outperform') else 'fails'} "
        f"({verdict_words(r.verdict('span.no_outperform'))}): its best wing, {who}, flies "
        f"{_sig4(best_all)} times the control's range, against {_sig4(best_tips)} for the best "
        f"tip-flexible one. {tumbling(r)}",
        "fig-spanwise-performance", "Spanwise flexibility, flight performance", chapter='spanwise')


def tumbling(r: Rows) -> str:
    """The 'all wings tumble' sentence of :func:`flexible_base`."""
    paper, cpl = r.value("flight.all_tumble"), r.value("coupled.all_tumble")
    return (f"'All wings settled into an auto-rotating (tumbling) motion': of flexwing's Table 1 "
            f"designs, {100 * cpl:.0f} % tumble in the coupled model "
            f"({verdict_words(r.verdict('coupled.all_tumble'))}) and {100 * paper:.0f} % in the "
            f"paper's model with its printed hinge terms "
            f"({verdict_words(r.verdict('flight.all_tumble'))}).")


def _unit_of(row: dict) -> str:
    """The unit of a registry row's value: the bracketed part of a descriptive unit
    ("min tip displacement (mm)" -> "mm"), else the unit itself."""
    u = str(row["unit"])
    m = re.search(r"\(([^()]*)\)\s*$", u)
    return m.group(1) if m else ("" if u == "1" else u)


def _with_unit(x: float, unit: str) -> str:
    return fmt(x, "°" if unit == "deg" else unit, sig=2, signed=True, strip=True)


def bending_direction(r: Rows) -> Finding:
    tips, base = r.value("span.tips_up_sim"), r.value("span.base_down_sim")
    ratio = r.value("scaling.tips_ratio")
    unit = _unit_of(r("span.base_down_sim"))
    base_text = ("and a flexible base bends down" if r.holds("span.base_down_sim") else
                 "while a flexible base, predicted to bend down, reaches a largest tip "
                 f"displacement of {_with_unit(base, unit)}")
    cpl_tips, cpl_base = r.holds("coupled.tips_up"), r.holds("coupled.base_down")
    cpl = (f"tips {'bend up' if cpl_tips else 'do not bend up visibly'} "
           f"({verdict_words(r.verdict('coupled.tips_up'))}) and a flexible base "
           f"{'bends down' if cpl_base else 'does not bend down visibly'} (largest tip "
           f"displacement {_with_unit(r.value('coupled.base_down'), unit)}, "
           f"{verdict_words(r.verdict('coupled.base_down'))})")
    return Finding(
        f"The scaling law's moment ratio for flexible tips is {ratio:.2f}, the paper's 3/2 "
        f"({verdict_words(r.verdict('scaling.tips_ratio'))}); in the coupled model {cpl}; in "
        f"the paper's model with its printed hinge terms the tips "
        + ("bend up" if r.holds("span.tips_up_sim") else
           "bend up in every Table 1 design, but by less than the wing's own thickness, which "
           "flexwing takes as the least visible bending" if tips > 0 else "do not bend up")
        + f" (smallest tip "
        f"displacement {_with_unit(tips, _unit_of(r('span.tips_up_sim')))}, "
        f"{verdict_words(r.verdict('span.tips_up_sim'))}) {base_text} "
        f"({verdict_words(r.verdict('span.base_down_sim'))}).",
        "fig-bending-direction", "Spanwise flexibility, which way do they bend", chapter='spanwise')


#: The models whose flights the buckling finding asks whether a base hinge folds, in the
#: order the finding names them: the paper's model, the consistent ones, then the variant.
FOLD_WORDS = {"printed": "the paper's model (printed hinge terms)",
              "centre-of-mass": "the centre-of-mass variant",
              "coupled": "the coupled model",
              "derived": "flexwing's derived hinge-on-axis variant"}


def join_words(words: list) -> str:
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " or " + words[-1]


def fold_clause(folds: dict) -> str:
    """What the models say of a folding base hinge: ``folds`` = {"flight": {model (a key of
    ``FOLD_WORDS``): largest L_r/L whose hinge folds in flight, 0 when none does},
    "free body": largest L_r/L at which the centre-of-mass (free-body) divergence threshold
    is exceeded at the top of the measured tumbling rate, 0 when none}."""
    flight = folds["flight"]
    none = [FOLD_WORDS[m] for m in FOLD_WORDS if m in flight and flight[m] <= 0]
    some = [(FOLD_WORDS[m], flight[m]) for m in FOLD_WORDS if m in flight and flight[m] > 0]
    parts = []
    if none:
        parts.append(f"in flight no flexible-base hinge folds in {join_words(none)}")
    free = folds.get("free body", 0.0)
    parts.append("about the centre of mass (the free-body threshold) "
                 + (f"only bases below $L_r/L$ ≈ {free:.2g} would fold at the top of the "
                    f"measured tumbling rate" if free > 0 else
                    "no base would fold at the top of the measured tumbling rate"))
    for name, thr in some:
        parts.append(f"{name} folds every base up to $L_r/L$ = {thr:.3g}"
                     + (", which follows from its taking the hinge to sit on the spin axis"
                        if "hinge-on-axis" in name else ""))
    return "; ".join(parts)


def buckling(r: Rows, folds: dict | None = None) -> Finding:
    """The buckling finding; ``folds`` (:func:`fold_clause`), when given, adds what each
    model's flights and the centre-of-mass threshold say of a folding base hinge."""
    nb = r.value("scaling.buckling")
    fold = f"; {fold_clause(folds)}" if folds else ""
    return Finding(
        f"By the paper's measure no wing is near inertial buckling: the largest "
        f"$(F_c/F_e)^{{1/4}}$ is {nb:.2f}, {'below' if nb < 4.73 else 'above'} the threshold "
        f"4.73, which flexwing derives as the first free-free beam eigenvalue "
        f"({verdict_words(r.verdict('scaling.buckling'))}){fold}.",
        "tbl-buckling", "Scaling laws, buckling", chapter='scaling')


def moment_of_inertia(r: Rows) -> Finding:
    v, paper = r.value("table1.I_star"), r("table1.I_star")["paper"]
    return Finding(
        f"The control's dimensionless moment of inertia $I/(\\rho L W^4)$ is {v:.3f} for a thin "
        f"plate, {float(paper) / v:.1f} times below the paper's tabulated {paper} "
        f"({verdict_words(r.verdict('table1.I_star'))}); the text does not say how that value "
        f"was obtained.", "tbl-designs", "Wing designs", chapter='designs')


def cauchy(r: Rows) -> Finding:
    f = 1 / r.value("design.Cy_formula")  # the row records derived / printed
    cy = r.value("table1.Cy")
    form = ("agrees with the derivation" if r.holds("design.Cy_formula") else
            "lacks the width W, so it carries units of 1/m")
    return Finding(
        f"The printed Cauchy number {form} "
        f"({verdict_words(r.verdict('design.Cy_formula'))}, printed/derived = {f:.3g} at the "
        f"paper's numbers), and the control's Cy is {cy:.3f} against the tabulated 0.02 "
        f"({verdict_words(r.verdict('table1.Cy'))}).", "tbl-scaling-claims",
        "Scaling laws, printed against derived", chapter='scaling')


def chordwise(r: Rows) -> Finding:
    spread, mean = r.value("chord.beta_equal"), r.value("chord.beta_value")
    trend = ("shorten the flight steadily as the moment of inertia grows"
             if r.holds("chord.monotonic_edges") else
             "do not shorten the flight steadily as the moment of inertia grows")
    v_eq = r.verdict("chord.beta_equal")
    near = ("; **reproduced** at twice that" if v_eq == "differs"
            and r("chord.beta_equal").get("verdict at double") == "reproduced" else "")
    return Finding(
        f"Moving mass along the chord leaves the terminal descent angle nearly unchanged (spread "
        f"{spread:.1f}° against the 2° the paper's '43 ± 1°' allows, {verdict_words(v_eq)}"
        f"{near}) but at {mean:.1f}° "
        f"rather than 43 ± 1° ({verdict_words(r.verdict('chord.beta_value'))}); thick edges "
        f"{trend} ({verdict_words(r.verdict('chord.monotonic_edges'))}).", "tbl-chord-claims",
        "Chordwise mass layout", chapter='chordwise')


def transition(r: Rows) -> Finding:
    sup, main = r.value("s_chord.transition"), r.value("main.transition")
    return Finding(
        f"The crossover of the two transient time scales, derived, sits at $I^*$ = {sup:.2f}, "
        f"the supplement's 4.0 ({verdict_words(r.verdict('s_chord.transition'))}); the main "
        f"text's printed prefactor gives {main:.1f} "
        f"({verdict_words(r.verdict('main.transition'))}).", "fig-time-scales",
        "Scaling laws, two time scales", chapter='scaling')


def stiffness_form(r: Rows) -> Finding:
    k = 1 / r.value("s_stiff.K_h")  # the row records derived / printed
    return Finding(
        f"The hinge stiffness $K = 4EJ/\\hat L$ is derived as printed, but its second printed "
        f"form, $EWh^3/3\\hat L$, is {k:.0f} times too stiff, using the three-sheet h for the "
        f"one sheet that bends ({verdict_words(r.verdict('s_stiff.K_h'))}).",
        "tbl-stiffness-claims", "Wing stiffness", chapter='stiffness')


def coupled_model(r: Rows, load_moved: list | None = None) -> Finding:
    """What the consistent model says of the paper's spanwise sentences (the comparison with
    the paper's printed model is :func:`flexible_base`'s); ``load_moved``, when given, the
    ids of its rows whose verdict moves with the coupled model's load point or added mass
    (``claims.load_sensitivity``), named in the sentence."""
    loss = r.value("coupled.significant_decrease")
    gain, best = r.value("coupled.improvement"), r.value("coupled.optimum")
    window = r.value("coupled.window")
    lost = ("reproduces" if r.holds("coupled.significant_decrease") else "does not reproduce")
    return Finding(
        f"flexwing's mechanics-consistent coupled wing (the physical baseline; an extension, "
        f"not the paper's model) {lost} the losses of the most flexible wings, the better of "
        f"the two flying {loss:.2f} times the control's range "
        f"({verdict_words(r.verdict('coupled.significant_decrease'))}), "
        f"{'but not' if r.holds('coupled.significant_decrease') else 'nor'} the measured "
        f"gain: its longest tip-family flight is at $L_r/L$ = {best:.3g}"
        + (" (the rigid wing)" if best >= 1 else "") +
        f" against the measured optimum 0.75 ({verdict_words(r.verdict('coupled.optimum'))}), "
        f"a range gain of {_pct(gain)} % against the measured 15 % "
        f"({verdict_words(r.verdict('coupled.improvement'))}), and "
        f"{100 * window:.0f} % of the tip wings in the window 0.25 ≲ $L_r/L$ < 1 outperform "
        f"the control ({verdict_words(r.verdict('coupled.window'))})" + _load_clause(load_moved)
        + ".", "tbl-coupled-claims", "The coupled articulated wing", chapter="coupled")


def _load_clause(moved: list | None) -> str:
    if moved is None:
        return ""
    if not moved:
        return ("; none of these verdicts moves when the whole-wing rotational lift acts at the "
                "centre of mass or along the blade elements, or when the panes carry the air's "
                "added mass")
    ids = ", ".join(f"`{i}`" for i in moved)
    return (f"; {len(moved)} of the coupled model's verdicts ({ids}) move when the whole-wing "
            f"rotational lift acts at the centre of mass or along the blade elements instead "
            f"of at O, or when the panes carry the air's added mass "
            f"({{numref}}`Table %s <tbl-load-sensitivity>`)")


def tunnel_flutter(r: Rows) -> Finding:
    ratio = r.value("tunnel.flutter_faster")
    return Finding(
        f"The paper's premise that the tips flutter faster than the wing tumbles holds in the "
        f"model: the slowest hinge frequency is {ratio:.2f} times the tumbling frequency "
        f"({verdict_words(r.verdict('tunnel.flutter_faster'))}); the measured circulations "
        f"behind the drag-reduction argument are not in the text and cannot be recomputed.",
        "tbl-tunnel-claims", "Flutter and the wind tunnel", chapter="tunnel")


def added_mass(r: Rows) -> Finding:
    b, tau = r.value("ext.added_mass.control.beta"), r.value("ext.added_mass.tau_linear")
    share = r.value("ext.added_mass.chordwise_tumble")
    return Finding(
        f"Refitted to the control's measurements without counting the lift's moment twice "
        f"(added mass, no separate centre-of-pressure torque; an extension), the plate reaches "
        f"the measured angle (β = {b:.0f}°, fitted), but out of sample its chordwise transients "
        f"level off at τ₀ = {tau:g} s against the scaling law's "
        f"{r('ext.added_mass.tau_linear')['paper']} s "
        f"({verdict_words(r.verdict('ext.added_mass.tau_linear'))}) and "
        f"{100 * share:.0f} % of the chordwise band-grid wings tumble: added mass does not "
        f"close the transient discrepancy.",
        "tbl-am-claims", "Added mass", chapter="added_mass")


def central_claim(r: Rows) -> Finding:
    """The 15 % claim put to a physical test (book/central_claim.md): can the optimal wing's
    tips flutter in flight, does flexibility own any of the gain, what the tunnel's largest
    deficit buys at most, and can seven drops resolve the gain."""
    ratio = r.value("ext.central.flutter_in_flight")
    flutter = ("reach" if r.holds("ext.central.flutter_in_flight") else
               f"stay {1 / ratio:.1f} times below")
    flex = r.value("ext.central.flexibility_coupled")
    res_v = r.verdict("ext.central.resolution")
    res = (f"seven drops per wing resolve differences above "
           f"{r.value('ext.central.resolution'):.1f} % if the quoted ±1° is one flight's "
           f"scatter")
    if res_v == "ambiguous reading":
        res += (", but only differences of about the claim's own size if it is the spread of "
                "the seven-flight means (**ambiguous reading**)")
    return Finding(
        f"If flutter onset is set by the reduced velocity, as flexwing reads the paper's tunnel "
        f"observations, the tips at $L_r/L$ = 0.75 {flutter} the reduced velocity at which "
        f"that tunnel saw no flutter ({verdict_words(r.verdict('ext.central.flutter_in_flight'))}"
        f"); flexibility's own share of the range, against the same wing with rigid tips, is "
        f"{flex:+.2f} % in the coupled model and "
        f"{_pct(r.value('ext.central.flexibility_calibrated'))} % with the coefficients "
        f"calibrated to the control; the tunnel's largest deficit credited as pure drag saving "
        f"buys {_pct(r.value('ext.central.extension_top'))} %; {res}. No flexwing model has a "
        f"tip vortex, so the mechanism the paper proposes is bounded here, not tested.",
        "fig-budget", "The central claim under test", chapter="central_claim")


#: The front page's findings, most important first: the paper's central claim, what its model
#: and flexwing's consistent model say of it, then the control wing, then the scaling arguments
#: and the slips of the text.
FINDINGS = (tip_gain, central_claim, flexible_base, coupled_model, control_wing, control_range,
            bending_direction, chordwise, moment_of_inertia, cauchy, buckling, transition)
#: Findings shown only in their chapter's box, not on the front page.
CHAPTER_ONLY = (stiffness_form, tunnel_flutter, added_mass)
#: The registry rows the findings read (the tests check that each exists).
USED_IDS = ("flight.control.beta", "flight.V", "flight.Omega", "flight.control.range",
            "flight.tips075.range", "span.no_outperform_tips", "span.no_outperform",
            "coupled.no_outperform", "flight.all_tumble", "coupled.all_tumble",
            "coupled.significant_decrease", "coupled.improvement", "coupled.optimum",
            "coupled.window",
            "coupled.tips_up", "coupled.base_down",
            "span.tips_up_sim", "span.base_down_sim", "scaling.tips_ratio", "scaling.buckling",
            "table1.I_star", "design.Cy_formula", "table1.Cy", "chord.beta_equal",
            "chord.beta_value", "chord.monotonic_edges", "s_chord.transition",
            "main.transition", "s_stiff.K_h", "coupled.no_outperform", "tunnel.flutter_faster",
            "ext.added_mass.control.beta", "ext.added_mass.tau_linear",
            "ext.added_mass.chordwise_tumble",
            "flight.tips075.gain", "span.significant_decrease", "ext.central.flutter_in_flight",
            "ext.central.flexibility_coupled", "ext.central.extension_top",
            "ext.central.resolution",
            "ext.central.flexibility_calibrated")


def _call(f, rows: Rows, folds: dict | None, load_moved: list | None = None):
    if f is buckling:
        return f(rows, folds)
    return f(rows, load_moved) if f is coupled_model else f(rows)


def counts(score: pd.DataFrame) -> dict:
    """The front page's counts, split by kind of claim and by root discrepancy (a root counted
    once): :func:`flexwing.registry.claims.scorecard_counts` of ``score``. Layouts read the
    numbers from here; nothing else counts."""

    return scorecard_counts(score)


def counts_sentence(score: pd.DataFrame) -> str:
    """The counts by kind in one paragraph of MyST prose: the checks of printed formulas
    first and apart, then the paper's results by kind."""
    c = counts(score)
    k = c["by_kind"]
    f, r = k["formula"], k["results_by_kind"]
    other = [(k["paper"][v], v) for v in ("ambiguous reading", "not testable with this model",
                                          "outside the model's validity", "needs data")
             if k["paper"][v]]
    tail = "; ".join(f"{n} *{v}*" for n, v in other)
    n_results = k["results"]["claims"]
    parts = [f"{r['erratum']['claims']} check numbers of its text for slips, of which "
             f"{r['erratum']['differs']} are confirmed errata (**differs**) and "
             f"{r['erratum']['reproduced']} turn out right"]
    if r["judgement"]["claims"]:
        parts.append(f"{r['judgement']['claims']} set a judgement of the paper's against its "
                     f"own numbers: {r['judgement']['differs']} not borne out (**differs**), "
                     f"{r['judgement']['reproduced']} borne out")
    parts.append(f"{r['model']['claims']} test results of its own model and derivations: "
                 f"{r['model']['reproduced']} **reproduced**, {r['model']['differs']} "
                 f"**differ**")
    parts.append(f"{r['measurement']['claims']} set a measurement against the model: "
                 f"{r['measurement']['reproduced']} **reproduced**, "
                 f"{r['measurement']['differs']} **differ** "
                 f"({k['measurement_missed_by_paper_model']} of them measurements the paper "
                 f"says its own model misses too)")
    return (
        f"Of the paper's {c['claims']} claims (the {c['restatements']} rows that restate one of "
        f"{c['roots']} root discrepancies counted once, through the root), {f['claims']} check "
        f"a printed formula against flexwing's derivation and are counted apart: "
        f"{f['reproduced']} agree, {f['differs']} differ (**differs**), "
        f"{k['formula_by_kind']['erratum']['differs']} of them slips of the text (errata) and "
        f"{k['formula_by_kind']['model']['differs']} terms of the paper's model that its "
        f"derivation does not give. The other {n_results} test what the paper states and finds: "
        + "; ".join(parts) + (f"; and {tail}" if tail else "") + ".")


def findings(score: pd.DataFrame, folds: dict | None = None,
             load_moved: list | None = None) -> list[Finding]:
    """Every front-page finding, most important first, built from ``score`` (the output of
    ``claims.evaluate()``) and, for the buckling finding, ``folds`` (:func:`fold_clause`;
    ``flexwing.present.book.fold_summary()``), when given: where a flexible base's hinge folds
    in each model's flights, each fold attributed to its model; and, for the coupled model's
    finding, ``load_moved`` (:func:`moved_by_choice` of ``claims.load_sensitivity()``), when
    given."""
    rows = Rows(score)
    return [_call(f, rows, folds, load_moved) for f in FINDINGS]


def moved_by_choice(table: pd.DataFrame) -> list:
    """The claim ids of a sensitivity table (``claims.load_sensitivity()``: a "claim" column,
    then one column per choice, the first the scorecard's, cells "verdict (value)") whose
    verdict differs from the first column's in some other column."""
    verdicts = table.drop(columns="claim").apply(lambda col: col.str.split(" (", regex=False)
                                                 .str[0])
    first = verdicts.iloc[:, 0]
    moved = (verdicts.iloc[:, 1:].ne(first, axis=0)).any(axis=1)
    return [c for c, m in zip(table["claim"], moved, strict=True) if m]


def markdown(score: pd.DataFrame, folds: dict | None = None,
             load_moved: list | None = None) -> str:
    """The findings as a numbered MyST list, each linked to the section that shows it."""
    out = []
    for k, f in enumerate(findings(score, folds, load_moved), 1):
        out.append(f"{k}. {f.text} → {_link(f)}")
    return "\n".join(out)


def _link(f: Finding, where: bool = True) -> str:
    kind = "Fig." if f.target.startswith("fig-") else "Table"
    text = f"{f.where}, {kind} %s" if where else f"{kind} %s"
    return f"{{numref}}`{text} <{f.target}>`"


# ------------------------------------------------------------------ the front page's first screen
def in_short(score: pd.DataFrame) -> str:
    """The front page's three findings in short (a MyST list), above its counts: the 15 % gain,
    the losses, the text's slips; built from the rows, each with its verdict, and each linked to
    the chapter that shows it."""
    r = Rows(score)
    pc = "\u00a0%"  # no line break between a number and its %
    gain = 100 * (r.value("flight.tips075.range") / r.value("flight.control.range") - 1)
    own = ("as the paper found of its own model" if r("flight.improvement")["paper's model"]
           == "misses" else "unlike the paper's own model")
    gain_line = (
        f"**The 15{pc} gain** is in no flexwing model, {own}: {_pct(gain)}{pc} in the paper's "
        f"model ({verdict_words(r.verdict('flight.tips075.range'))}), "
        f"{_pct(r.value('ext.central.flexibility_calibrated'))}{pc} with its coefficients "
        f"calibrated to the control, {_pct(r.value('coupled.improvement'))}{pc} in the "
        f"consistent coupled model; none has the tip vortex the paper credits "
        f"({{doc}}`central_claim`).")
    loss_line = (
        f"**The losses.** The printed model "
        f"{'gives' if r.holds('span.significant_decrease') else 'misses'} the most flexible "
        f"wings' loss ({verdict_words(r.verdict('span.significant_decrease'))}), but its "
        f"flexible-base wings fly erratically, the best {_sig4(r.value('span.no_outperform'))}× "
        f"the control's range ({verdict_words(r.verdict('span.no_outperform'))}); "
        f"flexwing's consistent coupled "
        f"model has {'no wing beat' if r.holds('coupled.no_outperform') else 'a wing beat'} "
        f"the control ({verdict_words(r.verdict('coupled.no_outperform'))}) but its most "
        f"flexible wings lose "
        f"{'as much as' if r.holds('coupled.significant_decrease') else 'less than'} measured "
        f"({_sig4(r.value('coupled.significant_decrease'))}×, "
        f"{verdict_words(r.verdict('coupled.significant_decrease'))}) ({{doc}}`spanwise`).")
    by = scorecard_counts(score)["by_kind"]
    f, k = by["formula"], by["results_by_kind"]["erratum"]
    b = r.value("flight.control.beta")
    text_line = (
        f"**The text and the control.** {f['differs']} of {f['claims']} printed formulas "
        f"differ from their derivation, and {k['differs']} of {k['claims']} checks of the "
        f"paper's numbers confirm a slip; flexwing's rigid model descends at {b:.1f}°, "
        f"not the 43° the paper's matched, until its coefficients are fitted to the control "
        f"({{doc}}`calibration`).")
    return "\n".join(f"- {x}" for x in (gain_line, loss_line, text_line))


# ------------------------------------------------------------------ the thesis and the counts
def _stated(r: Rows, cid: str) -> str:
    """The paper's number of row ``cid`` as printed, without its hedge ("≈ 1.15" -> "1.15")."""
    return re.sub(r"^[≈~<>= ]+", "", str(r(cid)["paper"])).strip()


def thesis(score: pd.DataFrame) -> str:
    """The paper's thesis in one sentence, its numbers read from the registry rows."""
    r = Rows(score)
    return (
        f"Paper wings of equal mass whose outer edges are flexible, with a rigid centre over "
        f"three quarters of the span, fly about {_stated(r, 'flight.tips075.gain')} % farther "
        f"than a uniform control wing ({_stated(r, 'flight.tips075.range')} m against "
        f"{_stated(r, 'flight.control.range')} m) and descend "
        f"{_stated(r, 'flight.tips075.dbeta')}° shallower, a gain the authors trace to flutter "
        f"of the tips reducing drag and which, they report, their own quasi-steady model does "
        f"not reproduce.")


#: The kinds of claim the front page counts verdicts by (the registry's ``kind``), in order,
#: with their words.
GROUP_WORDS = {
    "erratum": "checks of the paper's text for slips",
    "judgement": "the paper's judgements against its numbers",
    "model": "the paper's model and derivations",
    "measurement": "measurements against the model",
    "extension": "flexwing's extensions",
    "peer": "published peer results",
}
#: The kinds that are the paper's own claims (the others are flexwing's and the peers').
PAPER_GROUPS = PAPER_KINDS
#: The verdicts a claim can have, in the order the counts and the figure show them.
COUNTED = ("reproduced", "differs", "ambiguous reading", "not testable with this model",
           "outside the model's validity", "needs data", "error")
#: Each verdict in a sentence, after its count.
VERDICT_PHRASES = {"reproduced": "are reproduced", "differs": "differ",
                   "ambiguous reading": "are ambiguous readings of the text",
                   "not testable with this model": "cannot be tested with this model",
                   "outside the model's validity": "lie outside the model's validity",
                   "needs data": "need data the text does not give",
                   "error": "could not be computed"}


def kind_of(row: dict) -> str:
    """The kind a claim row is counted under: its registry ``kind`` when it is one of
    :data:`GROUP_WORDS`; for a scorecard without kinds, its origin (extension, peer) or, for
    the paper's rows, "erratum" for a row that records a disagreement of the paper with itself
    and "model" otherwise."""
    k = row.get("kind")
    if isinstance(k, str) and k in GROUP_WORDS:
        return k
    if row.get("origin") in ("extension", "peer"):
        return row["origin"]
    return "erratum" if row.get("audit") else "model"


def verdict_counts(score: pd.DataFrame) -> pd.DataFrame:
    """Claim rows counted by kind (rows, in :data:`GROUP_WORDS` order, empty kinds dropped) and
    verdict (columns, the verdicts of :data:`COUNTED` that occur). With the registry's kinds
    the counts are :func:`flexwing.registry.claims.counts_by_kind` (a root discrepancy counted
    once); inputs, settings, definitions and calibrated numbers are not claims."""
    claim_kinds = set(score.loc[score["role"] == "claim", "kind"]) if "kind" in score and \
        "role" in score else set()
    if claim_kinds and claim_kinds <= set(GROUP_WORDS):  # inputs and settings have no kind
        from flexwing.registry import claims

        by = claims.counts_by_kind(score)
        table = pd.DataFrame([[by[k].get(v, 0) for v in COUNTED] for k in GROUP_WORDS],
                             index=list(GROUP_WORDS), columns=list(COUNTED))
    else:
        df = score[score["role"] == "claim"] if "role" in score else score
        groups = [kind_of(row) for row in df.to_dict("records")]
        table = pd.crosstab(pd.Series(groups, name="kind", dtype=object),
                            pd.Series(list(df["verdict"]), name="verdict", dtype=object))
        table = table.reindex(index=[g for g in GROUP_WORDS if g in table.index],
                              columns=list(COUNTED), fill_value=0)
    table = table.loc[table.sum(axis=1) > 0]
    return table.loc[:, [v for v in COUNTED if table[v].sum() > 0 or v in COUNTED[:2]]]


#: Each verdict after a count of one.
VERDICT_PHRASES_ONE = {"reproduced": "is reproduced", "differs": "differs",
                       "ambiguous reading": "is an ambiguous reading of the text",
                       "not testable with this model": "cannot be tested with this model",
                       "outside the model's validity": "lies outside the model's validity",
                       "needs data": "needs data the text does not give",
                       "error": "could not be computed"}


def _said(tot: pd.Series) -> str:
    said = [f"{int(tot[v])} {(VERDICT_PHRASES_ONE if int(tot[v]) == 1 else VERDICT_PHRASES)[v]}"
            for v in tot.index if tot[v]]
    return ", ".join(said[:-1]) + (" and " if len(said) > 1 else "") + said[-1] if said else ""


def verdict_phrase(counts: dict) -> str:
    """The verdicts of ``counts`` ({verdict: n}, as :func:`counts`) in words: "58 are
    reproduced, 30 differ and 1 is an ambiguous reading of the text"."""
    return _said(pd.Series({v: int(counts.get(v, 0)) for v in COUNTED}))


def verdicts_sentence(counts: pd.DataFrame) -> str:
    """The counts in two sentences: the paper's own claims (kinds erratum, model, measurement)
    by verdict and by kind, then, apart, flexwing's extensions and the peer results (claims
    about flexwing's models and published peer models, not the paper's)."""
    paper = counts.loc[[g for g in counts.index if g in PAPER_GROUPS]]
    other = counts.loc[[g for g in counts.index if g not in PAPER_GROUPS]]
    parts = [f"{GROUP_WORDS[g]}: {int(row['differs'])} slips confirmed, "
             f"{int(row['reproduced'])} right, of {int(row.sum())}" if g == "erratum" else
             f"{GROUP_WORDS[g]}: {int(row['reproduced'])} of {int(row.sum())} reproduced"
             for g, row in paper.iterrows()]
    out = (f"Of the paper's {int(paper.values.sum())} claims that flexwing tests (a discrepancy "
           f"that several rows restate counted once), {_said(paper.sum())} (by kind, "
           + "; ".join(parts) + ").")
    if len(other):
        names = " and ".join(GROUP_WORDS[g] for g in other.index)
        out += (f" Counted apart, not as the paper's: {int(other.values.sum())} claims about "
                f"{names}, of which {_said(other.sum())}.")
    return out


#: Verdict colours of the counts figure (colour-blind safe, Okabe-Ito).
VERDICT_COLORS = {"reproduced": "#009E73", "differs": "#D55E00", "ambiguous reading": "#E69F00",
                  "not testable with this model": "#56B4E9",
                  "outside the model's validity": "#CC79A7", "needs data": "#999999",
                  "error": "#000000"}
_DARK_TEXT = ("ambiguous reading", "not testable with this model", "needs data")


def verdict_figure(counts: pd.DataFrame):
    """The front page's figure: one stacked horizontal bar per group of claims, its segments
    the verdicts, each labelled with its count, the group named above its bar. ``counts`` is
    :func:`verdict_counts`. Narrower than the column, so that a phone shows it at a readable
    size."""

    n = len(counts)
    fig, ax = plt.subplots(figsize=(0.66 * figures.COLUMN_IN, 0.55 + 0.62 * n))
    y = [float(k) for k in range(n)][::-1]
    left = [0] * n
    for v in counts.columns:
        widths = [int(x) for x in counts[v]]
        if not any(widths):
            continue
        bars = ax.barh(y, widths, left=left, color=VERDICT_COLORS[v], label=v, height=0.5)
        for b, w in zip(bars, widths, strict=True):
            if w:
                ax.text(b.get_x() + w / 2, b.get_y() + b.get_height() / 2, str(w),
                        ha="center", va="center", fontsize=9,
                        color="black" if v in _DARK_TEXT else "white")
        left = [a + w for a, w in zip(left, widths, strict=True)]
    for yy, g in zip(y, counts.index, strict=True):
        ax.text(0, yy + 0.3, GROUP_WORDS[g], ha="left", va="bottom", fontsize=9)
    ax.set_yticks([])
    ax.set_ylim(-0.45, n - 0.15)
    ax.set_xlabel("number of claims")
    ax.grid(False)
    ax.spines["left"].set_visible(False)
    figures.legend_below(fig, ax, ncol=min(3, len(counts.columns)))
    return fig


# ------------------------------------------------------------------ the chapters' finding boxes
@dataclass(frozen=True)
class Chapter:
    """What a chapter's finding box says besides its findings: the paper's claim there and how
    sure flexwing's answer is, each a function of the scorecard rows (so numbers are read, not
    typed)."""
    claims: object  # Rows -> str, what the paper claims here (our words)
    sure: object    # Rows -> str, how sure flexwing's answer is and why


def _verdict_of(r: Rows, cid: str) -> str:
    return verdict_words(r.verdict(cid))


#: chapter (book/<chapter>.md) -> what its finding box says besides its findings.
CHAPTERS: dict[str, Chapter] = {
    "designs": Chapter(
        lambda r: (f"A control wing and two families of paper wings, all of mass "
                   f"{_stated(r, 'table1.m')} g, vary their stiffness along the span or the "
                   f"chord; the spanwise ones share $I/(\\rho L W^4)$ = "
                   f"{_stated(r, 'table1.I_star')}, the chordwise ones Cy = "
                   f"{_stated(r, 'table1.Cy')} (the paper's Table 1)."),
        lambda r: ("Certain for the arithmetic, which uses only the paper's stated sheet data; "
                   "the ratios of the family members are flexwing's choice, since the paper "
                   "shows its wings only as pictures.")),
    "scaling": Chapter(
        lambda r: (f"Scaling laws predict the direction of bending (a moment ratio of "
                   f"{_stated(r, 'scaling.tips_ratio')} for flexible tips, below 1 for a "
                   f"flexible base), rule out inertial buckling, and place the crossover of "
                   f"two transient time scales at $I^*$ ≈ {_stated(r, 's_chord.transition')}."),
        lambda r: ("Certain: every result is derived with sympy from the paper's stated "
                   "assumptions and checked for units; a difference is a slip of the printed "
                   "formula, not a matter of tolerance.")),
    "rigid": Chapter(
        lambda r: (f"A quasi-steady model with five fitted coefficients matches the rigid "
                   f"control wing, which descends at β ≈ {_stated(r, 'flight.control.beta')}° "
                   f"and lands about {_stated(r, 'flight.control.range')} m away."),
        lambda r: ("The model and its coefficients are the paper's own; the measured "
                   "trajectory is not in the text, so only the quoted numbers can be compared, "
                   "and the range depends on a release height the text does not state.")),
    "spanwise": Chapter(
        lambda r: (f"Wings with flexible tips and $L_r/L$ = 0.75 fly about "
                   f"{_stated(r, 'flight.tips075.gain')} % farther than the control; the "
                   f"paper's articulated-pane model predicts the losses of the most flexible "
                   f"wings but no wing that outperforms the control."),
        lambda r: ("The verdicts use the paper's printed equations and designs; which way a "
                   "hinge bends and whether a flexible base gains depend on the printed "
                   "inertial terms, which the Coupled chapter replaces by consistent ones.")),
    "chordwise": Chapter(
        lambda r: (f"Moving mass along the chord changes only the moment of inertia: the "
                   f"descent angle stays at {_stated(r, 'chord.beta_value')}°, while range "
                   f"and transient duration change with $I^*$."),
        lambda r: ("The rigid model is the paper's, changed only through $I$ as the paper "
                   "does; trends are judged by a monotonicity measure whose threshold is "
                   "flexwing's (the scorecard gives the verdict at half and twice it).")),
    "stiffness": Chapter(
        lambda r: ("Each flexible part acts as a torsional hinge of stiffness $K = 4EJ/\\hat L$ "
                   "(in a second printed form $EWh^3/3\\hat L$), and clamped-strip oscillograms "
                   "recover Young's modulus from beam theory."),
        lambda r: ("Certain for the formulas, derived with sympy; the measured oscillograms "
                   "are not in the text, so the recovered modulus cannot be checked.")),
    "tunnel": Chapter(
        lambda r: ("Of three candidate mechanisms (planform reduction, streamlining, wing-tip "
                   "vortices), tip flutter weakening the tip vortex reduces drag, as the "
                   "wind-tunnel circulations show."),
        lambda r: ("Weak: the measured circulations are not in the text, and a quasi-steady "
                   "model has no tip vortex; flexwing tests the premises and a labelled model "
                   "extension, not the mechanism itself.")),
    "central_claim": Chapter(
        lambda r: (f"Wings with flexible tips at $L_r/L$ = 0.75 fly about "
                   f"{_stated(r, 'flight.tips075.gain')} % farther than the rigid control; "
                   f"the paper's model cannot explain it, and flutter weakening the tip "
                   f"vortex is the candidate mechanism."),
        lambda r: ("An extension of flexwing's own: beam theory with a 2-D added-mass estimate, "
                   "the paper's own tunnel observations as the flutter anchor (onset read as a "
                   "reduced velocity), a resolution estimate under both readings of the quoted "
                   "±1°, and a "
                   "rigid-tip twin flown in every model flexwing has, the calibrated one "
                   f"included (where flexibility owns "
                   f"{_pct(r.value('ext.central.flexibility_calibrated'))} % of range: "
                   f"{_verdict_of(r, 'ext.central.flexibility_calibrated')} from the claimed "
                   "gain). The models have no tip vortex, so they bound the mechanism; they "
                   "do not test it.")),
    "coupled": Chapter(
        lambda r: ("Nothing directly: this chapter asks whether the paper's spanwise "
                   "statements survive when the articulated wing is made a consistent "
                   "multibody system."),
        lambda r: ("An extension of flexwing's own construction, verified by conservation "
                   "tests; what only it shows is a property of the coupled model, not of the "
                   "paper's.")),
    "added_mass": Chapter(
        lambda r: ("Nothing directly: this chapter asks what the control-wing and chordwise "
                   "results become when the plate carries the air it accelerates, as in the "
                   "Andersen–Pesavento–Wang model."),
        lambda r: ("An extension: the added-mass plate is refitted to the control's "
                   "measurements without the paper's separate centre-of-pressure torque, and "
                   "checked against a public MATLAB implementation of APW's equations and a "
                   "transcription of APW's paper, not against the paper itself; a difference "
                   "here is no verdict on the paper's model.")),
}


def chapter_findings(score: pd.DataFrame, chapter: str,
                     folds: dict | None = None,
                     load_moved: list | None = None) -> list[Finding]:
    """The findings of ``chapter`` (front-page ones first, in their order)."""
    rows = Rows(score)
    return [f for f in (_call(g, rows, folds, load_moved) for g in FINDINGS + CHAPTER_ONLY)
            if f.chapter == chapter]


def tally_sentence(counts: dict) -> str:
    """A chapter's verdict counts in one sentence, by kind of claim, a root discrepancy that
    several of its rows restate counted once. ``counts`` is
    :func:`flexwing.registry.claims.chapter_counts` ({"by_kind": {kind: {verdict: n}},
    "claims": n, "restatements": k})."""
    by = counts["by_kind"]
    parts = []
    for kind, words in GROUP_WORDS.items():
        if not by.get(kind):
            continue
        tot = pd.Series({v: by[kind].get(v, 0) for v in COUNTED})
        parts.append(f"{words} ({int(tot.sum())}): {_said(tot)}")
    n, k = counts["claims"], counts.get("restatements", 0)
    folded = (f" ({k} {'row' if k == 1 else 'rows'} restating a root discrepancy counted "
              f"with {'its' if k == 1 else 'their'} root)" if k else "")
    return (f"Of the {n} {'claim' if n == 1 else 'claims'} this chapter tests{folded}, by "
            f"kind: " + "; ".join(parts) + ".")


def box_markdown(score: pd.DataFrame, chapter: str, counts: dict | None = None,
                 folds: dict | None = None, evidence: str = "",
                 load_moved: list | None = None) -> str:
    """The body of a chapter's finding box (MyST): the paper's claim, what flexwing finds
    (its findings, each linked to its figure or table), the verdict counts of the chapter's
    claims by kind (``counts``: :func:`flexwing.registry.claims.chapter_counts`, see
    :func:`tally_sentence`) and how sure. ``evidence`` is appended (links)."""
    if chapter not in CHAPTERS:
        raise KeyError(f"no finding box for chapter {chapter!r}; chapters with one: "
                       f"{', '.join(CHAPTERS)}")
    spec, rows = CHAPTERS[chapter], Rows(score)
    found = [f"- {f.text} → {_link(f, where=False)}"
             for f in chapter_findings(score, chapter, folds, load_moved)]
    tally = tally_sentence(counts) if counts else ""
    lines = [f"**The paper claims.** {spec.claims(rows)}",
             "**flexwing finds.** " + (tally or "") + ("\n\n" + "\n".join(found) if found
                                                       else "")]
    lines.append(f"**How sure.** {spec.sure(rows)}")
    if evidence:
        lines.append(f"**Evidence.** {evidence}")
    return "\n\n".join(lines)
