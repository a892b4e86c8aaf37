"""The claims registry: every number the paper states, next to what flexwing computes.

The rows live in ``data/claims.toml``, one ``[[claim]]`` table each::

    id         unique, dotted ("scaling.tau_linear"); ``aliases`` lists former ids of merged rows
    section    where the paper states it (abbreviations are spelled out by ``section_words``)
    quote      a short quote that locates it
    value      the paper's number, in ``unit``  (or ``low``/``high`` for a stated range)
    printed    the number as the paper prints it (sets the default tolerance)
    unit       the unit of value ("1" when dimensionless)
    kind       what the row is about (required on rows of role claim and calibrated):
               "erratum"     a typesetting, unit or arithmetic slip in the paper's text;
               "judgement"   a judgement of the paper's that its own numbers can be set
                             against ("this ratio agrees with ..."), or a tension between two
                             of its statements that no slip need explain: "differs" says the
                             numbers do not bear it out, not that a slip is confirmed;
               "model"       a result of the paper's own model or derivation;
               "measurement" a measured number set against a model (needs ``paper_model``);
               "extension"   a statement about flexwing's own models beyond the paper;
               "peer"        a comparison with a published peer model or code.
               Only rows of the first four kinds are the paper's scorecard.
    form       "value" (default), "upper" (paper: below value), "lower" (above value),
               "range" (between low and high)
    hedge      the paper's wording, which sets the tolerance by the one rule below
    tol, rtol  an override of that rule (absolute, relative); needs ``tol_reason``
    ref        for a bound (form upper/lower): the neutral value the bound is measured from
               (default 0; 1 for a ratio to the control); the threshold is |value - ref|
    side       for a range whose question is one-sided: "low" (the claim is that the value
               reaches the range's lower end) or "high" (that it stays below the upper end).
               That end is the threshold, halved and doubled as a bound (its distance from
               ``ref``, default 0), the other end held; a two-sided range (default) halves
               and doubles its half-width about its midpoint. Needs ``threshold_source``
               saying why the question is one-sided
    tie        optional: the name of a physical insignificance of ``criteria.TIES`` (relative):
               a value short of the interval by less than that fraction of the edge it misses
               is a tie and satisfies the row (the tie is not scaled with the threshold)
    threshold_source  where the threshold comes from: "paper: '<quote>'" (the paper states it)
               or "flexwing: <reason>" (flexwing's choice). Rows whose threshold is the
               paper's printed digits, its stated range or an equation get it from the rule.
    compare    how flexwing's value is set against the paper's: "ratio" (flexwing / paper, the
               default), "difference" (flexwing - paper, in ``unit``), "none" (a sign or a
               yes/no: no factor is shown)
    measure    optional expression: the continuous number a sign or yes/no verdict rests on
               (default: the value itself)
    root       optional: the id of a ``[[root]]`` discrepancy this row restates; rows of one
               root are counted once, by the root's ``lead`` row
    paper_model  for kind measurement: what the paper says its own model gave for this
               measurement, "matches", "misses" or "not stated"; ``paper_model_quote`` quotes it
    readings   optional expression returning {reading: value}: the text admits these readings;
               when they disagree the verdict is "ambiguous reading" (all are shown)
    requires   optional: a mechanism of ``criteria.MECHANISMS`` the claim is about; when no
               flexwing model represents it the verdict is "not testable with this model"
    valid      optional expression: True when the claim lies inside the model's validity
               (``valid_reason`` says what is checked); else "outside the model's validity"
    predictive optional expression returning (low, high): the calibrated model's 95 % band for a
               measurement row (written to the scorecard's pi95 columns): the predictive
               interval of a measured number (``checks.predictive_95``), or the band
               of a trend or comparison over the posterior draws' flights
               (``checks.band_95``); judged by the one rule of :func:`verdict_95`, under the
               validity rule (:func:`band_validity`)
    predictive_claim  optional expression returning (low, high): the values the paper's
               statement allows in the band's quantity, for a row whose band is of its
               ``measure`` rather than its value (a sign claim banded by its counter-step)
    no_band    for a measurement row without ``predictive``: why it has no band (the scorecard's
               "no band (why)" column; a test fails on a measurement row with neither)
    role       what the row is (below)
    compute    a Python expression, evaluated in a namespace holding flexwing's modules, whose
               value is flexwing's number in ``unit``; absent when the text alone cannot give it
    sensitivity  optional expression returning {choice: value}: the verdict's dependence on a
               choice the text or the model leaves open (shown next to the verdict)
    posterior  optional expression returning {quantile: value}: the row's value under the
               calibrated posterior (shown as such, not as a choice)
    formula    optional (true/false): the row checks a printed formula (or flexwing's
               transcription of one) against flexwing's derivation, not a result; default: its
               unit starts "derived / printed". The counts show these checks apart
    audit      optional: the row records a place where the paper disagrees with itself
    note       optional: what the comparison means

A registry file may also hold ``[[root]]`` tables: ``id``, ``title`` (one line), ``lead`` (the
row that states the discrepancy and is counted), ``explain`` (what the one discrepancy is).

Roles
-----
What each row is::

    claim           a statement the model or a derivation can test. Only these rows are counted as
                    reproduced / differs / needs data.
    input           a number flexwing uses as given (its verdict says it is used as printed).
    setting         apparatus and procedure (frame rates, lenses, windows): stated, not testable.
    definition      an identity of flexwing's own choices (h = 3 h_f, four degrees of freedom),
                    shown for completeness and never counted as reproduced.
    calibrated      a number used to fix a free parameter (the ranges that fix the release height
                    H): agreement with it is not an independent check.

The tolerance rule (one rule, applied everywhere)
--------------------------------------------------
The paper's wording sets the tolerance (``hedge``)::

    printed           (default) a bare number: half a unit of its last printed digit
                      (43 -> +-0.5; 0.16 -> +-0.005).
    about             "~", "≈", "≃", "about", "approximately": +-10 % of the value.
    order             "of the order of": within a factor 3 either way.
    nearly_order      "nearly (one) an order of magnitude": a ratio between 10^0.7 = 5.01 and
                      11 (ten, plus the 10 % of about).
    exact             an equation, a formula or an integer count: relative 1e-9.
    bound             "below", "above", "less than", "up to": the stated bound itself, no margin
                      (kinds upper/lower). Where "up to" reports the largest value observed
                      ("showing up to 15% improvement") the row reads it as that value
                      (``flight.improvement`` says why).

A stated range ("25-50 rad/s", "43 ± 1°") is its own tolerance: the value must lie inside.

Any ``tol``/``rtol`` overrides the rule and must carry ``tol_reason``; the scorecard shows it.

Verdicts are never typed. :func:`evaluate` computes them, in this order:

* ``setting``     an apparatus number, stated only;
* ``not testable with this model``  (role claim) the row ``requires`` a mechanism no flexwing
  model represents (``criteria.MECHANISMS``);
* ``needs data``  (role claim) no ``compute``: the measurement cannot be recomputed from the text;
* ``outside the model's validity``  (role claim) the row's ``valid`` expression is False, or
  the validity rule fails (``criteria.OUTSIDE_RULE``, :func:`tumbling_validity`): the row reads
  spanwise flights, and its verdict changes (or cannot be judged) once the flights that do not
  tumble in its model are taken out. No row names it: the rule is applied to every claim row
  that reads flights (``checks.reading_flights`` records which). The same rule gives a
  measurement row's "verdict 95%" when its band verdict changes once the posterior draws'
  non-tumbling flights are taken out (:func:`band_validity`);
* ``ambiguous reading``  (role claim) the ``readings`` disagree: one satisfies the claim,
  another does not (all readings agreeing give reproduced or differs);
* ``reproduced``  (role claim) flexwing's value satisfies the claim within the tolerance; a
  value with its numerical uncertainty (an ``Estimate``, printed ``mean ± U``) satisfies it
  when its printed interval overlaps the claim's;
* ``differs``     it does not (for any role); the factor flexwing/paper (or the difference
  flexwing - paper, ``compare``) is reported;
* ``input`` / ``definition`` / ``calibrated``  the row agrees, and is counted under its role;
* ``error``       the computation failed (the test suite fails on it).

Every row is also judged with its threshold halved and doubled (``verdict_at``): a verdict that
flips there rests on the threshold's choice, and the scorecard shows it.
"""

from __future__ import annotations

import functools
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from flexwing import models, studies
from flexwing.base import formatting, validate
from flexwing.base.cache import persistent
from flexwing.derive import panes, scaling
from flexwing.flight import metrics, simulate
from flexwing.models import aero, stiffness
from flexwing.paper import designs, quoted
from flexwing.paper.constants import PAPER
from flexwing.registry import checks, criteria
from flexwing.registry.vocabulary import (
    AMBIGUOUS,
    CLAIM_VERDICTS,
    COMPARES,
    FORMS,
    HEDGES,
    KINDS,
    ORIGINS,
    OUTSIDE,
    PAPER_KINDS,
    PAPER_MODEL,
    ROLES,
    THRESHOLD_SCALES,
    UNTESTABLE,
)

DATA = Path(__file__).resolve().parents[2] / "data" / "claims.toml"
NUMBERS = DATA.parent / "paper_numbers.toml"
SCORECARD = DATA.parent / "scorecard.csv"


ABOUT = 0.10  # "about": +-10 %
ORDER = 3.0  # "of the order of": a factor 3
NEARLY_ORDER = (10 ** 0.7, 11.0)  # "nearly an order of magnitude"
EXACT = 1e-9  # relative, equations and counts

#: The tolerance rule in words (for the scorecard and the notes page).
RULE = {
    "printed": "half a unit of the last printed digit",
    "about": f"±{ABOUT:.0%} ('≈', 'about')",
    "order": f"within a factor {ORDER:g} ('of the order of')",
    "nearly_order": (f"a ratio between {NEARLY_ORDER[0]:.2f} and {NEARLY_ORDER[1]:g} "
                     "('nearly an order of magnitude')"),
    "exact": f"relative {EXACT:g} (an equation, formula or count)",
    "bound": "the stated bound, no margin ('below', 'above', 'up to')",
    "range": "inside the stated range",
}

#: Abbreviations used in the registry's ``section`` fields, spelled out for readers.
SECTION_WORDS = {
    "Exp. design": "Main text, Experimental Design",
    "Flight perf.": "Main text, Results: Flight performance",
    "Scaling": "Main text, Results: Scaling analysis",
    "S-span model": "Supplement, Spanwise non-uniform wings: blade-element models",
    "S-span": "Supplement, Scaling analysis: spanwise non-uniform wings",
    "S-chord": "Supplement, Scaling analysis: chordwise non-uniform wings",
    "S-model": "Supplement, Control wing: quasi-steady force model",
    "S-stiff": "Supplement, Measuring wing's stiffness and damping parameters",
    "S-tunnel": "Supplement, Low-speed wind tunnel",
    "Model table": "Supplement, table 'Model parameters'",
    "Table 1 caption": "Table 1, caption",
}


def section_words(section: str) -> str:
    """``section`` with the registry's abbreviations spelled out."""
    parts = []
    for part in section.split(";"):
        part = part.strip()
        for short in sorted(SECTION_WORDS, key=len, reverse=True):
            if part == short or part.startswith(short + ",") or part.startswith(short + " "):
                part = SECTION_WORDS[short] + part[len(short):]
                break
        parts.append(part)
    return "; ".join(parts)


def _digits_tolerance(text: str) -> float:
    mant = text.lower().split("e")[0]
    exp = int(text.lower().split("e")[1]) if "e" in text.lower() else 0
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    return 0.5 * 10.0 ** (exp - decimals)


@dataclass(frozen=True)
class Root:
    """One discrepancy that several registry rows restate; counted once, by its ``lead`` row."""
    id: str
    title: str
    lead: str
    explain: str


@dataclass(frozen=True)
class Claim:
    id: str
    section: str
    quote: str
    unit: str
    value: float | None = None
    low: float | None = None
    high: float | None = None
    kind: str | None = None
    form: str = "value"
    hedge: str | None = None
    tol: float | None = None
    rtol: float | None = None
    tol_reason: str = ""
    ref: float | None = None
    side: str = ""
    tie: str = ""
    threshold_source: str = ""
    compare: str | None = None
    measure: str | None = None
    root: str = ""
    paper_model: str = ""
    paper_model_quote: str = ""
    readings: str | None = None
    requires: str = ""
    valid: str | None = None
    valid_reason: str = ""
    predictive: str | None = None
    predictive_claim: str | None = None
    no_band: str = ""
    role: str = "claim"
    compute: str | None = None
    sensitivity: str | None = None
    posterior: str | None = None
    audit: str = ""
    formula: bool | None = None
    note: str = ""
    printed: str | None = None  # the value as the paper prints it (for the implied tolerance)
    aliases: tuple = field(default_factory=tuple)

    def __post_init__(self):
        object.__setattr__(self, "aliases", tuple(self.aliases))

    @property
    def origin(self) -> str:
        """"paper", "extension" or "peer": whose statement the row tests (from ``kind``)."""
        return self.kind if self.kind in ("extension", "peer") else "paper"

    @property
    def is_formula(self) -> bool:
        """True when the row checks a printed formula (or flexwing's transcription of one)
        against a derivation (``formula``, default: a unit "derived / printed ...")."""
        if self.formula is not None:
            return bool(self.formula)
        return self.unit.startswith("derived / printed")

    @property
    def comparison(self) -> str:
        """``compare``, or its default: a ratio for a value or a range (to its midpoint),
        none for a bound."""
        if self.compare:
            return self.compare
        return "none" if self.form in ("upper", "lower") else "ratio"

    @property
    def rule(self) -> str:
        """The hedge that sets this row's tolerance (``hedge`` or the default for its form)."""
        if self.form == "range":
            return "range"
        if self.hedge:
            return self.hedge
        return "bound" if self.form in ("upper", "lower") else "printed"

    @property
    def stated(self) -> str:
        if self.form == "range":
            return f"{self.low:g}-{self.high:g}"
        sym = {"upper": "< ", "lower": "> "}.get(self.form, "")
        sym += {"about": "≈ ", "order": "of the order of ", "nearly_order": "nearly "}.get(
            self.rule, "")
        return sym + (self.printed or f"{self.value:g}")

    def tolerance(self) -> float:
        """Absolute tolerance in the claim's unit (form value; the margin of a bound)."""
        if self.tol is not None:
            return self.tol
        if self.rtol is not None:
            return self.rtol * abs(self.value)
        rule = self.rule
        if rule == "about":
            return ABOUT * abs(self.value)
        if rule == "exact":
            return EXACT * max(abs(self.value), 1.0)
        if rule == "bound":
            return 0.0
        if rule == "printed":
            return _digits_tolerance(self.printed or repr(self.value))
        raise ValueError(f"claim {self.id}: hedge {rule!r} has no absolute tolerance")

    def _bound(self, scale: float) -> float:
        """The bound of form upper/lower with its threshold scaled by ``scale``."""
        if self.tol is not None or self.rtol is not None:
            sign = 1.0 if self.form == "upper" else -1.0
            return self.value + sign * scale * self.tolerance()
        ref = 0.0 if self.ref is None else self.ref
        return ref + scale * (self.value - ref)

    def interval(self, scale: float = 1.0) -> tuple[float, float]:
        """(low, high): flexwing's value satisfies the row when it lies inside. ``scale``
        multiplies the threshold: the half-width of a tolerance or range, the distance of a
        bound from its ``ref``, the factor of 'of the order of', the margins of 'nearly'."""
        if self.form == "range":
            ref = 0.0 if self.ref is None else self.ref
            if self.side == "low":
                return ref + scale * (self.low - ref), self.high
            if self.side == "high":
                return self.low, ref + scale * (self.high - ref)
            mid, half = 0.5 * (self.low + self.high), 0.5 * (self.high - self.low)
            return mid - scale * half, mid + scale * half
        if self.form == "upper":
            return -math.inf, self._bound(scale)
        if self.form == "lower":
            return self._bound(scale), math.inf
        if self.tol is None and self.rtol is None:
            if self.rule == "order":
                f = 1.0 + scale * (ORDER - 1.0)
                return self.value / f, self.value * f
            if self.rule == "nearly_order":
                lo, hi = NEARLY_ORDER
                return (10 ** (1 - scale * (1 - math.log10(lo))),
                        10 * (1 + scale * (hi / 10 - 1)))
        t = scale * self.tolerance()
        return self.value - t, self.value + t

    def threshold(self) -> str:
        """The threshold the verdict rests on, in words with its number and unit."""
        u = "" if self.unit in ("1", "") else f" {self.unit}"
        if self.role == "setting":
            return ""
        if self.form == "range":
            if self.side:
                end = self.low if self.side == "low" else self.high
                op = ">=" if self.side == "low" else "<="
                return (f"inside {self.low:g}-{self.high:g}{u}, one-sided: {op} {end:g} "
                        f"(halved {self.interval(0.5)[0 if self.side == 'low' else 1]:g}, "
                        f"doubled {self.interval(2.0)[0 if self.side == 'low' else 1]:g})")
            return f"inside {self.low:g}-{self.high:g}{u}"
        if self.form in ("upper", "lower"):
            op = "<" if self.form == "upper" else ">"
            b = self._bound(1.0)
            ref = "" if self.tol is not None or self.rtol is not None or not self.ref else \
                f" (threshold {abs(self.value - self.ref):g} from {self.ref:g})"
            return f"{op} {b:.6g}{ref}"
        if self.tol is None and self.rtol is None and self.rule == "order":
            return f"within a factor {ORDER:g}"
        if self.tol is None and self.rtol is None and self.rule == "nearly_order":
            lo, hi = NEARLY_ORDER
            return f"ratio {lo:.4g}-{hi:g}" + self._tie_text()
        if self.rule == "exact" and self.tol is None and self.rtol is None:
            return f"relative {EXACT:g}"
        return f"±{self.tolerance():.3g}{u}"

    def _tie_text(self) -> str:
        if not self.tie:
            return ""
        return f"; a value within {criteria.TIES[self.tie]:.1%} of an edge is a tie ({self.tie})"

    def threshold_origin(self) -> str:
        """Where the threshold comes from: ``threshold_source``, or the tolerance rule's own
        source for the rows it covers."""
        if self.threshold_source:
            return self.threshold_source
        if self.role == "setting":
            return ""
        if self.tol is not None or self.rtol is not None:
            return f"flexwing: {self.tol_reason}"
        return {
            "range": "paper: the stated range",
            "printed": "paper: its printed digits (half a unit of the last one)",
            "exact": "flexwing: an equation or count holds to rounding (relative 1e-9)",
            "about": "flexwing: the tolerance rule reads the paper's '≈'/'about' as ±10 %, "
                     "one convention for every '≈' of the paper, not a margin set row by row",
            "order": "flexwing: the tolerance rule reads 'of the order of' as a factor 3 "
                     "(about √10: half a decade either way, the rounding of an order of "
                     "magnitude)",
            "nearly_order": "flexwing: the tolerance rule reads 'nearly an order of "
                            "magnitude' as a ratio 10^0.7 = 5.01 to 11",
        }.get(self.rule, "")

    def tolerance_text(self) -> str:
        """The tolerance in words, as the scorecard shows it."""
        if self.tol is not None or self.rtol is not None:
            t = f"±{self.rtol:.0%}" if self.rtol is not None else f"±{self.tol:g} {self.unit}"
            return f"{t} (override)"
        return RULE[self.rule]

    def holds(self, value: float, scale: float = 1.0) -> bool:
        lo, hi = self.interval(scale)
        if self.tie:  # a physical insignificance: a value that short of an edge is a tie
            t = criteria.TIES[self.tie]
            lo, hi = lo - t * abs(lo), hi + t * abs(hi)
        if isinstance(value, formatting.Estimate):  # its printed interval against the claim's
            e_lo, e_hi = value.interval()
            # printed decimals: intervals that touch (0.137 - 0.002 and 0.13 + 0.005) overlap,
            # whatever the last bit of the two float sums says
            eps = 1e-9 * max(abs(x) for x in (lo, hi, e_lo, e_hi, 1.0) if math.isfinite(x))
            return e_hi >= lo - eps and e_lo <= hi + eps
        bare = self.rule == "bound" and self.tol is None and self.rtol is None
        if self.form == "upper" and bare:
            return value < hi
        if self.form == "lower" and bare:
            return value > lo
        return lo <= value <= hi


_RENAMED = {"origin": "kind (\"extension\" or \"peer\"; paper rows say what they are: "
                      "\"erratum\", \"model\" or \"measurement\")"}


def _check(c: Claim, roots: dict | None = None) -> None:
    def bad(msg):
        raise ValueError(f"claim {c.id}: {msg}")

    if c.kind in FORMS:
        bad(f"kind = {c.kind!r} is a form now: write form = {c.kind!r} and give kind one of "
            f"{KINDS}")
    if c.kind is not None and c.kind not in KINDS:
        bad(f"kind = {c.kind!r} is not one of {KINDS}")
    if c.kind is None and c.role in ("claim", "calibrated"):
        bad(f"kind is missing; a row of role {c.role!r} needs one of {KINDS}")
    if c.form not in FORMS:
        bad(f"form = {c.form!r} is not one of {FORMS}")
    if c.role not in ROLES:
        bad(f"role = {c.role!r} is not one of {ROLES}")
    if c.hedge is not None and c.hedge not in HEDGES:
        bad(f"hedge = {c.hedge!r} is not one of {HEDGES}")
    if c.compare is not None and c.compare not in COMPARES:
        bad(f"compare = {c.compare!r} is not one of {COMPARES}")
    if c.form == "range" and (c.low is None or c.high is None):
        bad("a range needs low and high")
    if c.form != "range" and c.value is None:
        bad("value is missing")
    if (c.tol is not None or c.rtol is not None) and not c.tol_reason.strip():
        bad("tol/rtol overrides the tolerance rule and needs a tol_reason")
    if c.threshold_source and not c.threshold_source.startswith(("paper: ", "flexwing: ")):
        bad(f"threshold_source = {c.threshold_source!r} must start 'paper: ' (quoting it) "
            "or 'flexwing: ' (with the reason)")
    if c.role == "setting" and c.compute is not None:
        bad("a setting is stated, not computed (drop compute)")
    if c.role in ("input", "definition") and c.compute is None:
        bad(f"role {c.role!r} needs the compute that uses it")
    if c.kind == "measurement":
        if c.paper_model not in PAPER_MODEL:
            bad(f"paper_model = {c.paper_model!r}: a measurement row records what the "
                f"paper's own model gave for it, one of {PAPER_MODEL}")
        if c.paper_model != "not stated" and not c.paper_model_quote.strip():
            bad(f"paper_model = {c.paper_model!r} needs paper_model_quote")
        if c.predictive is not None and c.no_band.strip():
            bad("a row with a band (predictive) gives no no_band reason")
    elif c.paper_model:
        bad(f"paper_model is for kind 'measurement' rows, not kind {c.kind!r}")
    if c.kind != "measurement" and (c.predictive is not None or c.no_band):
        bad(f"predictive and no_band are for kind 'measurement' rows, not kind {c.kind!r}")
    if c.predictive_claim is not None and (c.predictive is None or c.measure is None):
        bad("predictive_claim is for a row whose band (predictive) is of its measure")
    if c.valid is not None and not c.valid_reason.strip():
        bad("valid needs valid_reason (what the check tests)")
    if c.requires:
        if c.requires not in criteria.MECHANISMS:
            bad(f"requires = {c.requires!r} is not one of {tuple(criteria.MECHANISMS)}")
    if c.side:
        if c.side not in ("low", "high"):
            bad(f"side = {c.side!r} is not 'low' or 'high'")
        if c.form != "range":
            bad(f"side is for a range (form 'range'), not form {c.form!r}")
        if not c.threshold_source:
            bad("side needs threshold_source: why the question is one-sided")
    if c.role == "claim" and c.is_formula and c.kind not in ("erratum", "model"):
        bad(f"a formula check (formula, or a unit 'derived / printed') is kind 'erratum' or "
            f"'model', not {c.kind!r}")
    if c.tie and c.tie not in criteria.TIES:
        bad(f"tie = {c.tie!r} is not one of {tuple(criteria.TIES)}")
    if c.root and roots is not None and c.root not in roots:
        bad(f"root = {c.root!r} is not a [[root]] of the registry ({tuple(roots)})")


def _load(path: str | None = None) -> tuple[tuple[Claim, ...], dict[str, Root]]:
    with open(path or DATA, "rb") as fh:
        doc = tomllib.load(fh)
    roots = {}
    for row in doc.get("root", []):
        try:
            r = Root(**row)
        except TypeError as exc:
            raise ValueError(f"root {row.get('id')!r}: {exc}") from None
        if r.id in roots:
            raise ValueError(f"root id {r.id!r} appears twice in the registry")
        roots[r.id] = r
    out, seen = [], set()
    for row in doc["claim"]:
        for old, new in _RENAMED.items():
            if old in row:
                raise ValueError(f"claim {row.get('id')!r}: the field {old!r} is replaced by "
                                 f"{new}")
        try:
            c = Claim(**row)
        except TypeError as exc:
            raise ValueError(f"claim {row.get('id')!r}: {exc}") from None
        for key in (c.id, *c.aliases):
            if key in seen:
                raise ValueError(f"claim id {key!r} appears twice in the registry")
            seen.add(key)
        _check(c, roots)
        out.append(c)
    ids = {c.id: c for c in out}
    for r in roots.values():
        if r.lead not in ids:
            raise ValueError(f"root {r.id!r}: lead = {r.lead!r} is not a claim of the registry")
        if ids[r.lead].root != r.id:
            raise ValueError(f"root {r.id!r}: its lead {r.lead!r} must carry root = {r.id!r}")
    return tuple(out), roots


@functools.cache
def load(path: str | None = None) -> tuple[Claim, ...]:
    """All rows, in file order. Raises ValueError on a malformed registry."""
    return _load(path)[0]


@functools.cache
def roots(path: str | None = None) -> dict[str, Root]:
    """{id: Root}: the discrepancies that several rows restate (``[[root]]`` tables)."""
    return _load(path)[1]


def get(claim_id: str) -> Claim:
    for c in load():
        if c.id == claim_id or claim_id in c.aliases:
            return c
    raise ValueError(f"no claim with id {claim_id!r} in {DATA.name}")


def _namespace():
    return {"np": np, "math": math, "aero": aero, "designs": designs, "scaling": scaling,
            "simulate": simulate, "metrics": metrics, "studies": studies, "panes": panes,
            "models": models, "stiffness": stiffness, "PAPER": PAPER, "quoted": quoted,
            "criteria": criteria, "checks": checks}


def _eval(expr: str):
    return eval(expr, _namespace())  # noqa: S307 - the registry is ours


def compute(c: Claim) -> float | None:
    """flexwing's value for claim ``c`` (None if it needs data); an estimate with its
    numerical uncertainty (:class:`flexwing.base.formatting.Estimate`) is kept as one."""
    if c.compute is None:
        return None
    value = _eval(c.compute)
    return value if isinstance(value, formatting.Estimate) else float(value)


def sensitivity(c: Claim) -> dict | None:
    """{choice: flexwing's value} for a row whose verdict depends on a choice of the text."""
    if c.sensitivity is None:
        return None
    return {k: float(v) for k, v in _eval(c.sensitivity).items()}


def posterior(c: Claim) -> dict | None:
    """{quantile: flexwing's value} under the calibrated posterior, for a row that gives them (a
    text, such as an interval printed with its error, is kept as it is)."""
    if c.posterior is None:
        return None
    return {k: v if isinstance(v, str) else float(v) for k, v in _eval(c.posterior).items()}


def readings(c: Claim) -> dict | None:
    """{reading: flexwing's value} for a row whose text admits several readings."""
    if c.readings is None:
        return None
    return {k: float(v) for k, v in _eval(c.readings).items()}


def measure(c: Claim, value: float | None) -> float | None:
    """The continuous number the verdict rests on: ``measure`` when the row gives one (a sign
    or yes/no verdict), else flexwing's value."""
    return float(_eval(c.measure)) if c.measure is not None else value


def is_valid(c: Claim) -> bool | None:
    """The row's ``valid`` check (None when it has none)."""
    return None if c.valid is None else bool(_eval(c.valid))


def predictive(c: Claim) -> tuple[float, float] | None:
    """The calibrated model's 95 % band (low, high) for a measurement row, when given."""
    band = predictive_with_error(c)
    return None if band is None else band[:2]


def predictive_with_error(c: Claim) -> tuple | None:
    """:func:`predictive`, then the bootstrap error of the band's ends and the ends before
    rounding (``error`` and ``unrounded`` of a ``checks.Band``; None when the expression gives
    none), or None for a row without a band."""
    if c.predictive is None:
        return None
    band = _eval(c.predictive)
    lo, hi = band
    return (_band_end(c, float(lo)), _band_end(c, float(hi)), getattr(band, "error", None),
            getattr(band, "unrounded", None))


def _band_end(c: Claim, v: float) -> float:
    """A band's end as recorded: already rounded to the digits its bootstrap error supports
    (``studies.calibration.rounded_quantiles``, ``predictive_95``), and rounded to the row's
    resolution (:func:`_on_quantum`) only where those digits are finer than it. An end as
    coarse as the resolution or coarser stays as it is: the resolution's multiples need not
    hold it (0.1 on a row of quantum 0.0003 would become 0.0999, and 1 on an exact row of
    quantum 2e-12 0.999999999999, which no longer meets the paper's 1)."""
    if not math.isfinite(v):
        return v
    k = next((k for k in range(13) if round(v, k) == v), 12)
    return v if 10.0 ** -k >= _quantum(c) else _on_quantum(c, v)


def _on_quantum(c: Claim, v: float) -> float:
    """``v`` rounded to the resolution at which the row's own value is recorded
    (:func:`_quantum`): a band's end is a quantile of flights, each carrying the integration's
    noise, and is printed no finer than the value (a tip gain of -0.0025 % from flights that
    agree to 1e-5 is 0 at the row's resolution; perturbed numerics moved its third decimal)."""
    q = _quantum(c)
    if not (q > 0 and math.isfinite(v)):
        return v
    return float(f"{round(v / q) * q:.12g}") + 0.0  # 5000 * 0.0002 is 1.0000000000000002


def no_band(c: Claim) -> str:
    """Why a measurement row has no 95 % band ("" for a row with one, or not a measurement)."""
    if c.kind != "measurement" or c.predictive is not None:
        return ""
    return c.no_band.strip()


def testable(c: Claim) -> bool:
    """False when the row is about a mechanism no flexwing model represents."""
    if not c.requires:
        return True

    return bool(criteria.MECHANISMS[c.requires]["models"])


def factor(c: Claim, value: float | None) -> float | None:
    """flexwing / paper (one direction everywhere; a range's midpoint stands for the paper),
    for rows compared by ratio; None otherwise."""
    if value is None or not math.isfinite(value) or c.comparison != "ratio":
        return None
    ref = 0.5 * (c.low + c.high) if c.form == "range" else c.value
    return value / ref if ref else None


def difference(c: Claim, value: float | None) -> float | None:
    """flexwing - paper in the row's unit, for rows compared by difference; None otherwise."""
    if value is None or not math.isfinite(value) or c.comparison != "difference":
        return None
    ref = 0.5 * (c.low + c.high) if c.form == "range" else c.value
    return value - ref


def verdict(c: Claim, value: float | None, scale: float = 1.0, reading_values=None,
            valid: bool | None = None) -> tuple[str, float | None]:
    """(verdict, factor flexwing/paper) for claim ``c`` given flexwing's ``value``; ``scale``
    multiplies the threshold (the half / double columns), ``reading_values`` are the values
    under the text's readings (``readings``), ``valid`` the row's validity check."""
    if c.role == "setting":
        return "setting", None
    f = factor(c, value)
    if c.role == "claim" and not testable(c):
        return UNTESTABLE, f
    if value is None:
        return ("needs data" if c.role in ("claim", "calibrated") else "error"), None
    if not math.isfinite(value):
        return "error", None
    if c.role == "claim" and valid is False:
        return OUTSIDE, f
    if c.role == "claim" and reading_values:
        held = {c.holds(v, scale) for v in reading_values.values()}
        if len(held) > 1:
            return AMBIGUOUS, f
        return ("reproduced" if held.pop() else "differs"), f
    if not c.holds(value, scale):
        return "differs", f
    return ("reproduced" if c.role == "claim" else c.role), f


def _sig(x: float | None, digits: int = 3) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return ""
    if x == 0:
        return "0"
    return f"{x:.{digits}g}"


def _choices_text(sens: dict | None, c: Claim) -> str:
    if not sens:
        return ""
    return "; ".join(f"{k}: {_held(c, v)}" for k, v in sens.items())


def _held(c: Claim, v) -> str:
    """A value beside the row's own, rounded as the row's value is, and whether the claim
    holds at it: "0.877 (fails)"."""
    return f"{scorecard_value(c, v)} ({'holds' if c.holds(v) else 'fails'})"


def evaluate(claims=None) -> pd.DataFrame:
    """The scorecard (a copy; the full registry is evaluated once per version of the source,
    see ``_evaluated_rows``). ``claims``: the rows to evaluate (default: all)."""
    if claims is None:
        return _evaluate_all().copy()
    return _evaluate(claims)


def _frame(rows) -> pd.DataFrame:
    """The rows as a DataFrame; a column holding an estimate with its uncertainty keeps its
    objects (pandas would turn them into bare floats)."""
    rows = [dict(r) for r in rows]
    df = pd.DataFrame(rows)
    for col in ("flexwing", "measure"):
        if any(isinstance(r.get(col), formatting.Estimate) for r in rows):
            df[col] = pd.Series([r[col] for r in rows], index=df.index, dtype=object)
    return df


@functools.cache
def _evaluate_all() -> pd.DataFrame:
    return _frame(_registry_rows().values())


@functools.cache
def _registry_rows() -> dict:
    return _evaluated_rows()


#: The registry is evaluated in ``PARTS`` interleaved parts (row i in part i % PARTS), each a
#: cache entry of its own, so that ``make prefill`` evaluates them side by side, one per core.
#: A row's evaluation reads only the studies and its own row, so the parts' rows are those of
#: one pass (the committed scorecard is the check).
PARTS = 2


@persistent
def _evaluated_part(part: int, parts: int = PARTS) -> dict:
    """{id: scorecard row} of the rows i of the registry with i % ``parts`` == ``part``."""
    part = validate.integer("part", part, 0, parts - 1, why="a part of the registry")
    return {c.id: _row(c) for i, c in enumerate(load()) if i % parts == part}


def _evaluated_rows() -> dict:
    """{id: scorecard row} of the whole registry, in file order, from its parts
    (:func:`_evaluated_part`, kept in the study cache): seven chapters, the command line and
    the tests read the same rows, computed once per version of the source and data
    (``make prefill`` computes them after the studies they read)."""
    rows = {}
    for part in range(PARTS):
        rows.update(_evaluated_part(part))
    return {c.id: rows[c.id] for c in load()}


def _evaluate(claims) -> pd.DataFrame:
    """The scorecard: one row per registry row with flexwing's value and the computed verdict.

    Columns: id, role, kind, origin, root, section (as in the registry), where (the section in
    words), quote, paper, unit, flexwing, measure, verdict, factor (flexwing / paper),
    difference (flexwing - paper), threshold, threshold source, verdict at half / double the
    threshold, tumbling only (the value over the tumbling flights, :func:`_tumbling_cell`),
    valid / valid reason (the validity rule's finding), paper's model (measurement rows),
    readings, pi95 low / high, tolerance (the rule in words), tol_reason, sensitivity (the
    verdict under another choice of the text or the model), posterior (the value's quantiles
    under the calibrated posterior), audit, computed by, note, verdict 95% and no band (why)
    (measurement rows).

    A row exactly as the registry holds it is read from the evaluated registry; any other
    (a changed or new row, as the tests make) is evaluated here."""
    registry = {c.id: c for c in load()}
    rows = [_registry_rows()[c.id] if registry.get(c.id) == c else _row(c) for c in claims]
    return _frame(rows)


def _finite_value(v) -> bool:
    return v is not None and (isinstance(v, formatting.Estimate) or math.isfinite(v))


def tumbling_validity(c: Claim, value, reads, read: set) -> dict | None:
    """The validity rule (``criteria.OUTSIDE_RULE``) for claim row ``c``, whose value (and
    readings ``reads``) came from the spanwise sweeps ``read`` ({(family, model)}, recorded by
    ``checks.reading_flights``): the row is judged again inside ``criteria.tumbling_only``,
    and at each threshold scale (1, then ``THRESHOLD_SCALES``) its verdict stands only where
    both judgements agree. None when the row reads no flights (or is not a claim).

    Returns {"value": the value over the tumbling flights (None when nothing is left to
    judge), "moved": whether the non-tumbling flights move the value, "valid": {scale name
    ("verdict", "half", "double"): bool}, "text": the rule's finding in words}."""
    if c.role != "claim" or not read or not _finite_value(value):
        return None
    with criteria.tumbling_only():
        try:
            tval, treads = compute(c), readings(c)
        except ValueError:  # nothing left to judge
            tval, treads = None, None
    ok = _finite_value(tval)
    valid = {}
    for name, scale in (("verdict", 1.0), *THRESHOLD_SCALES.items()):
        valid[name] = ok and (verdict(c, value, scale, reads)[0]
                              == verdict(c, tval, scale, treads)[0])
    moved = not ok or tval != value
    off = []
    for fam, model in sorted(read):
        nt = checks.non_tumbling(fam, model)
        if len(nt):
            lo, hi = nt["ratio"].min(), nt["ratio"].max()
            span = f"{lo:g}" if lo == hi else f"{lo:g}-{hi:g}"
            off.append(f"{len(nt)} {fam.replace('_', '-')} design{'s' if len(nt) > 1 else ''} "
                       f"({checks.model_words(model)}, ratio {span})")
    if not off:
        text = "tumbling test: every flight it reads tumbles"
    elif not moved:
        text = (f"tumbling test: of the flights it reads, {', '.join(off)} land without "
                f"tumbling; they do not move its value")
    else:
        shown = (f"{scorecard_value(c, tval)} ({verdict(c, tval, 1.0, treads)[0]})" if ok
                 else "nothing left to judge")
        text = (f"tumbling test: of the flights it reads, {', '.join(off)} land without "
                f"tumbling; over the tumbling flights only: {shown}"
                + ("" if valid["verdict"] else
                   f"; the verdict rests on wings the model fails to tumble ({OUTSIDE})"))
    return {"value": tval if ok else None, "moved": moved, "valid": valid, "text": text}


def judge(c: Claim) -> dict:
    """Everything the scorecard computes for row ``c``: {"value", "readings", "valid" (the
    row's ``valid`` expression), "tumbling" (:func:`tumbling_validity`), "verdict", "factor",
    "at" ({scale name: verdict})}. Raises what the row's computation raises."""
    with checks.reading_flights() as read:
        val = compute(c)
        reads = readings(c)
    valid = is_valid(c) if val is not None else None
    tumb = tumbling_validity(c, val, reads, read)

    def ok(name):
        if tumb is not None and not tumb["valid"][name]:
            return False
        return valid

    v, f = verdict(c, val, 1.0, reads, ok("verdict"))
    at = {k: verdict(c, val, s, reads, ok(k))[0] for k, s in THRESHOLD_SCALES.items()}
    return {"value": val, "readings": reads, "valid": valid, "tumbling": tumb, "verdict": v,
            "factor": f, "at": at}


def band_validity(c: Claim, pi: tuple[float, float] | None) -> tuple[str, str]:
    """The second verdict (:func:`verdict_95` of the band ``pi``) under the validity rule
    (``criteria.OUTSIDE_RULE``, the point verdict's: :func:`tumbling_validity`). Every band
    that reads articulated flights (``checks.band_reads_articulated``) is computed again
    inside ``criteria.tumbling_only``, where the posterior draws' articulated flights that do
    not tumble are left out: the band grids' spanwise flights (``checks.draw_measures``) and
    the tip wing of the measured numbers' (``checks.predictive_95``); a band verdict that
    changes there, or that has nothing left to judge, is "outside the model's validity".
    Returns (verdict 95%, the finding in words: "" when the non-tumbling flights do not move
    the band)."""
    if pi is None:
        return "", ""
    v = verdict_95(c, pi)
    if not checks.band_reads_articulated(c.id):  # the switch cannot move it
        return v, ""
    with criteria.tumbling_only():
        try:
            pt = predictive(c)
        except ValueError:  # too few draws give the measure a value without them
            pt = None
    if pt == pi:
        return v, ""
    if pt is None:
        return OUTSIDE, ("95 % band over the posterior draws' tumbling flights: nothing left "
                         f"to judge; the band verdict rests on wings the model fails to tumble "
                         f"({OUTSIDE})")
    vt = verdict_95(c, pt)
    text = (f"95 % band over the posterior draws' tumbling flights: {pt[0]:g} to {pt[1]:g} "
            f"({vt})")
    if vt != v:
        return OUTSIDE, (f"{text}; the band verdict rests on wings the model fails to tumble "
                         f"({OUTSIDE})")
    return v, text


def _row(c: Claim) -> dict:
    sens_text = read_text = post_text = ""
    v95 = band_text = ""
    val = meas = valid = None
    pi = pi_err = None
    tumb = None
    at = {}
    try:
        j = judge(c)
        val, reads, tumb = j["value"], j["readings"], j["tumbling"]
        valid = j["valid"]
        if tumb is not None:  # the validity rule: the row read flights
            valid = valid is not False and tumb["valid"]["verdict"]
        v, f, at = j["verdict"], j["factor"], j["at"]
        meas = measure(c, val) if val is not None else None
        sens_text = _choices_text(sensitivity(c), c)
        post_text = "; ".join(f"{k}: {v if isinstance(v, str) else _sig(v)}"
                              for k, v in (posterior(c) or {}).items())
        read_text = _choices_text(reads, c)
        band = predictive_with_error(c)
        pi, pi_err = (None, None) if band is None else (band[:2], band[2:])
        v95, band_text = band_validity(c, pi)
        err = ""
    except Exception as exc:  # reported in the table; the test suite fails on it
        val, v, f, err = None, "error", None, f"{type(exc).__name__}: {exc}"
        at = dict.fromkeys(THRESHOLD_SCALES, "error")
    return {
        "id": c.id, "role": c.role, "kind": c.kind or "", "origin": c.origin, "root": c.root,
        "formula": c.is_formula,
        "section": c.section, "where": section_words(c.section), "quote": c.quote,
        "paper": c.stated, "unit": c.unit, "flexwing": val, "measure": meas, "verdict": v,
        "factor": f, "difference": difference(c, val), "compare": c.comparison,
        "threshold": c.threshold(), "threshold source": c.threshold_origin(),
        "verdict at half": at.get("half", v), "verdict at double": at.get("double", v),
        "paper's model": c.paper_model, "paper's model quote": c.paper_model_quote,
        "readings": read_text, "valid": "" if valid is None else ("yes" if valid else "no"),
        "valid reason": "; ".join(t for t in (c.valid_reason, tumb and tumb["text"], band_text)
                                  if t),
        "tumbling only": _tumbling_cell(c, tumb), "requires": c.requires,
        "pi95 low": None if pi is None else pi[0], "pi95 high": None if pi is None else pi[1],
        # the band's bootstrap error and its ends before rounding (the chapters print them)
        "pi95 error": None if pi_err is None else pi_err[0],
        "pi95 unrounded": None if pi_err is None else pi_err[1],
        "tolerance": c.tolerance_text() if c.role != "setting" else "",
        "tol_reason": c.tol_reason, "sensitivity": sens_text, "posterior": post_text,
        "audit": c.audit, "computed by": c.compute or "", "note": err or c.note,
        "verdict 95%": v95,
        "no band (why)": no_band(c),
    }


def _tumbling_cell(c: Claim, tumb: dict | None) -> str:
    """The scorecard's "tumbling only" cell: empty for a row that reads no flights; "same"
    when its flights all tumble or the others do not move its value; else its value over the
    tumbling flights and the verdict there ("none left" when nothing is left to judge)."""
    if tumb is None:
        return ""
    if not tumb["moved"]:
        return "same"
    if tumb["value"] is None:
        return "none left"
    return _held(c, tumb["value"])


def stated_interval(c: Claim) -> tuple[float, float]:
    """The values the paper's statement allows, as an interval: its range; the band its wording
    gives ("of the order of": a factor 3 either way); a bound (form upper / lower): the
    half-line up to or from the bound as stated (``Claim.interval``); else (≈ a value, a
    printed number, a count or a yes/no) the point value twice. A row whose band is of its
    ``measure`` gives the measure's allowed values in ``predictive_claim`` instead."""
    if c.predictive_claim is not None:
        lo, hi = _eval(c.predictive_claim)
        return float(lo), float(hi)
    if c.form in ("range", "upper", "lower") or c.rule in ("order", "nearly_order"):
        return c.interval()
    return (c.value, c.value)


def verdict_95(c: Claim, pi: tuple[float, float]) -> str:
    """The one rule of the second verdict of a measurement row: "consistent at 95 %" when the
    calibrated model's 95 % band ``pi`` (the predictive interval of a measured number, or the
    2.5-97.5 % quantiles over the posterior draws of the trend or comparison the row rests on)
    meets the values the paper's statement allows (:func:`stated_interval`: its value, range,
    or the side of its bound), else "inconsistent at 95 %"."""
    lo, hi = stated_interval(c)
    return "consistent at 95 %" if (pi[0] <= hi and lo <= pi[1]) else "inconsistent at 95 %"


def missing_bands(df: pd.DataFrame) -> list[tuple[str, str]]:
    """(id, what) for each measurement row of a scorecard table (the committed CSV read as text,
    or :func:`scorecard_table`) that has neither a 95 % band with its verdict nor a reason in
    "no band (why)", or has both, or a band without its verdict."""
    cols = ("pi95 low", "pi95 high", "verdict 95%", "no band (why)")
    absent = [col for col in cols if col not in df]
    if absent:
        return [("(table)", f"no column {col!r}") for col in absent]

    def filled(v):
        return not (v is None or (isinstance(v, float) and not math.isfinite(v))
                    or not str(v).strip())

    out = []
    for _, r in df[df["kind"] == "measurement"].iterrows():
        band = filled(r["pi95 low"]) and filled(r["pi95 high"])
        why = filled(r["no band (why)"])
        if not band and not why:
            out.append((r["id"], "neither a 95 % band nor a reason for none"))
        elif band and why:
            out.append((r["id"], "a 95 % band and a reason for none"))
        elif band and not filled(r["verdict 95%"]):
            out.append((r["id"], "a 95 % band without its verdict"))
    return out


# ------------------------------------------------------------------ the paper's numbers
@functools.cache
def paper_numbers(path: str | None = None) -> pd.DataFrame:
    """The explicit list of the numbers the paper states (``data/paper_numbers.toml``): one row
    per number as printed, where it is printed, and the registry row that holds it (empty when
    none does, with the reason). Formula coefficients (the 1/2 of a dynamic pressure) and
    bibliographic numbers are not listed."""
    p = Path(path) if path else NUMBERS
    if not p.exists():
        return pd.DataFrame(columns=["number", "where", "text", "claim", "why_not"])
    with open(p, "rb") as fh:
        raw = tomllib.load(fh)["number"]
    rows = []
    for r in raw:
        rows.append({"number": str(r["number"]), "where": r["where"], "text": r["text"],
                     "claim": r.get("claim", ""), "why_not": r.get("why_not", "")})
    return pd.DataFrame(rows)


def number_coverage() -> dict:
    """{"stated": M, "registered": N, "coefficients": K}: of the M numbers the paper states,
    N have a registry row; K of those N are coefficients of a printed formula (held by a
    "derived / printed" row that checks the whole formula)."""
    nums = paper_numbers()
    rows = {k: c for c in load() for k in (c.id, *c.aliases)}
    held = [rows[cid] for cid in nums["claim"] if cid and cid in rows]
    coeff = sum(1 for c in held if c.unit.startswith("derived / printed"))
    return {"stated": len(nums), "registered": len(held), "coefficients": coeff}


def counted(df: pd.DataFrame) -> pd.Series:
    """True for the rows the counts count: every claim row, except that the rows restating one
    root discrepancy count once, through the root's lead row."""
    leads = {r.lead for r in roots().values()}
    root = df["root"] if "root" in df else pd.Series("", index=df.index)
    return (root == "") | df["id"].isin(leads)


def counts_by_kind(df: pd.DataFrame | None = None) -> dict:
    """{kind: {"claims": n, verdict: n, ...}} for the claim rows of each kind (a root counted
    once), plus "paper" (the paper's kinds together), "formula" and "results" (the paper's
    claims that check a printed formula against flexwing's derivation, and all the others,
    counted apart; "formula_by_kind" / "results_by_kind" split each by kind) and
    "restatements" (claim rows folded into their root's lead). The front page and the
    scorecard read this; one place counts."""
    df = evaluate() if df is None else df
    cl = df[df["role"] == "claim"]
    once = cl[counted(cl)]

    def tally(sub):
        out = {"claims": len(sub)}
        out.update({v: int((sub["verdict"] == v).sum()) for v in CLAIM_VERDICTS})
        return out

    out = {k: tally(once[once["kind"] == k]) for k in KINDS}
    out["paper"] = tally(once[once["kind"].isin(PAPER_KINDS)])
    formula = (once["formula"].astype(bool) if "formula" in once
               else pd.Series(False, index=once.index))
    paper = once["kind"].isin(PAPER_KINDS)
    out["formula"] = tally(once[paper & formula])  # printed formulas against derivations
    out["results"] = tally(once[paper & ~formula])  # everything else the paper states
    out["formula_by_kind"] = {k: tally(once[(once["kind"] == k) & formula]) for k in PAPER_KINDS}
    out["results_by_kind"] = {k: tally(once[(once["kind"] == k) & ~formula])
                              for k in PAPER_KINDS}
    out["restatements"] = int((~counted(cl) & cl["kind"].isin(PAPER_KINDS)).sum())
    meas = once[once["kind"] == "measurement"]
    out["measurement_missed_by_paper_model"] = int(
        ((meas["verdict"] == "differs") & (meas["paper's model"] == "misses")).sum())
    return out


def chapter_counts(df: pd.DataFrame) -> dict:
    """The counts of a part of the scorecard (a chapter's rows): {"by_kind": {kind: {verdict:
    n}}, "claims": n, "restatements": k}. The claim rows of ``df`` that restate one root
    discrepancy count once (with the root's lead's verdict when the lead is among them, else
    the first's); "restatements" is how many rows that folds."""
    cl = df[df["role"] == "claim"].reset_index(drop=True)
    root = cl["root"] if "root" in cl else pd.Series("", index=cl.index)
    leads = {r.lead for r in roots().values()}
    keep, seen = [], set()
    for i, rid in zip(cl.index, root, strict=True):
        if not rid:
            keep.append(i)
            continue
        if rid in seen:
            continue
        rows = cl[root == rid]
        lead = rows[rows["id"].isin(leads)]
        keep.append((lead if len(lead) else rows).index[0])
        seen.add(rid)
    once = cl.loc[keep]
    by = {}
    for k, v in zip(once["kind"], once["verdict"], strict=True):
        by.setdefault(k, {}).setdefault(v, 0)
        by[k][v] += 1
    return {"by_kind": by, "claims": len(once), "restatements": len(cl) - len(once)}


def counts_by_root(df: pd.DataFrame | None = None) -> list[dict]:
    """One dict per root discrepancy: id, title, lead, the lead's kind and verdict, and the
    ids of the rows that restate it (the lead first)."""
    df = evaluate() if df is None else df
    by = df.set_index("id")
    out = []
    for r in roots().values():
        ids = [r.lead] + [i for i in df.loc[df["root"] == r.id, "id"] if i != r.lead]
        out.append({"id": r.id, "title": r.title, "lead": r.lead,
                    "kind": by.loc[r.lead, "kind"], "verdict": by.loc[r.lead, "verdict"],
                    "rows": ids, "explain": r.explain})
    return out


def scorecard_counts(df: pd.DataFrame | None = None) -> dict:
    """Counts for the front page, from ``evaluate()`` (computed when ``df`` is None).

    Flat keys: "claims" (claim rows of the paper's kinds, a root discrepancy counted once),
    their verdicts ("reproduced", "differs", "ambiguous reading", ..., "error");
    "restatements" (rows folded into a root); "audit" (of the counted claims, the ones that
    record a disagreement of the paper with itself) and "audit_differs"; role counts (paper
    rows) "input", "setting", "definition", "calibrated"; "calibrated_differs"; "rows" (all
    paper rows); "by_kind": :func:`counts_by_kind`; "roots": the number of root discrepancies;
    "extension" and "peer": dicts with the claim keys for those kinds; "numbers_stated" (M),
    "numbers_registered" (N) and "numbers_coefficients" (of the N, those that are
    coefficients of a printed formula)."""
    df = evaluate() if df is None else df
    by_kind = counts_by_kind(df)
    paper = df[df["origin"] == "paper"]
    out = dict(by_kind["paper"])
    out["rows"] = len(paper)
    out["restatements"] = by_kind["restatements"]
    cl = paper[(paper["role"] == "claim")]
    cl = cl[counted(cl)]
    aud = cl[cl["audit"].astype(bool)]
    out["audit"] = len(aud)
    out["audit_differs"] = int((aud["verdict"] == "differs").sum())
    for role in ROLES[1:]:
        out[role] = int((paper["role"] == role).sum())
    cal = paper[paper["role"] == "calibrated"]
    out["calibrated_differs"] = int((cal["verdict"] == "differs").sum())
    out["role_differs"] = int(((paper["role"] != "claim") & (paper["verdict"] == "differs")).sum())
    out["by_kind"] = by_kind
    out["roots"] = len(roots())
    for origin in ORIGINS[1:]:
        sub = dict(by_kind[origin])
        sub["rows"] = int((df["origin"] == origin).sum())
        out[origin] = sub
    cov = number_coverage()
    out["numbers_stated"], out["numbers_registered"] = cov["stated"], cov["registered"]
    out["numbers_coefficients"] = cov["coefficients"]
    return out


def detector_sensitivity() -> pd.DataFrame:
    """How the chordwise verdicts move with the detectors (``checks.detector_values``): each
    cell "verdict (value)", the verdict judged by that claim's registry row, or "not
    computable" where too few wings tumble for the test."""
    table = checks.detector_values()
    for cid in checks.DETECTED_ROWS:
        c = get(cid)
        reads = checks.DETECTED_READINGS.get(cid, lambda v: None)
        table[cid] = [f"{verdict(c, v, 1.0, reads(v))[0]} ({v:.3g})"
                      if math.isfinite(v) else "not computable (too few tumbling wings)"
                      for v in table[cid]]
    return table


@persistent  # four chapters read it; judging its 108 cells takes about 2 s
def load_sensitivity() -> pd.DataFrame:
    """How the coupled model's answers to the paper's spanwise sentences (every claim row
    ``coupled.*``) move with its two open choices, where the whole-wing rotational lift acts
    and air added mass on the moving panes (``studies.coupled.CASES``): one row per claim, one
    column per case, each cell "verdict (value)" judged by that claim's registry row exactly
    as its scorecard verdict is (the first column is the scorecard's)."""
    rows = [c for c in load() if c.id.startswith("coupled.") and c.role == "claim"]
    table = {"claim": [c.id for c in rows]}
    for name, choice in studies.coupled.CASES.items():
        with studies.coupled.case(*choice):
            cells = []
            for c in rows:
                j = judge(c)
                cells.append(f"{j['verdict']} ({scorecard_value(c, j['value'])})")
            table[name] = cells
    return pd.DataFrame(table)


@persistent
def validity_sensitivity() -> pd.DataFrame:
    """The validity rule (``criteria.OUTSIDE_RULE``) under each tumbling test of
    ``criteria.TUMBLING_TESTS``: one row per test (half-turns before landing), with the claim
    rows it puts outside the model's validity and those whose value the non-tumbling flights
    move while their verdict stands. Only the rows that read flights are judged again."""
    df = _evaluate_all()
    reading = [get(i) for i in df.loc[(df["tumbling only"] != "") & (df["role"] == "claim"),
                                       "id"]]
    own = df[df["id"].isin([c.id for c in reading])]
    rows = []
    for n in criteria.TUMBLING_TESTS:
        if n == criteria.MIN_HALF_TURNS:  # flexwing's own test: the scorecard's verdicts
            outside = list(own.loc[own["verdict"] == OUTSIDE, "id"])
            part = list(own.loc[(own["verdict"] != OUTSIDE)
                                & ~own["tumbling only"].isin(["", "same"]), "id"])
        else:
            outside, part = [], []
            with criteria.tumbling_test(n):
                for c in reading:
                    j = judge(c)
                    if j["verdict"] == OUTSIDE:
                        outside.append(c.id)
                    elif j["tumbling"] is not None and j["tumbling"]["moved"]:
                        part.append(c.id)
        rows.append({"tumbling test (half-turns)": n,
                     "flexwing's": n == criteria.MIN_HALF_TURNS,
                     "outside the model's validity": ", ".join(outside) or "none",
                     "evidence in part, verdict stands": ", ".join(part) or "none"})
    return pd.DataFrame(rows)


def format_verdict(row) -> str:
    v = row["verdict"]
    if v == "differs" and row.get("difference") is not None and \
            isinstance(row["difference"], float) and math.isfinite(row["difference"]):
        return f"differs ({row['difference']:+.3g} {row['unit']})"
    if v == "differs" and row["factor"] is not None and math.isfinite(row["factor"]):
        return f"differs (x{row['factor']:.3g})"
    return v


def holds(claim_id: str) -> bool:
    """True when the row's verdict is reproduced (or agrees, for the other roles): for prose
    that must flip when the model does."""
    c = get(claim_id)
    df = _evaluate_all()
    verdict_ = df.loc[df["id"] == c.id, "verdict"].iloc[0]
    return verdict_ in ("reproduced", "input", "definition", "calibrated")


def phrase(claim_id: str, if_true: str, if_false: str) -> str:
    """``if_true`` when the claim holds in flexwing, else ``if_false`` (to glue into prose)."""
    return if_true if holds(claim_id) else if_false


# ------------------------------------------------------------------ the reviewed scorecard
#: The committed scorecard's columns. The ones a claim row must fill (a test checks): kind,
#: measure (unless it needs data), threshold, threshold source, the verdicts at half and
#: double the threshold. pi95 low/high are filled for measurement rows with ``predictive``,
#: "verdict 95%" says whether the paper's statement meets that band (:func:`verdict_95`), and
#: every other measurement row says in "no band (why)" why it has none (:func:`missing_bands`).
SCORECARD_COLUMNS = ("id", "role", "kind", "root", "paper", "unit", "flexwing", "measure",
                     "compare", "threshold", "threshold source", "verdict", "verdict at half",
                     "verdict at double", "tumbling only", "paper's model", "pi95 low",
                     "pi95 high", "verdict 95%", "no band (why)")
REQUIRED_COLUMNS = ("kind", "measure", "threshold", "threshold source", "verdict at half",
                    "verdict at double")


def missing_fields(df: pd.DataFrame) -> list[tuple[str, str]]:
    """(id, what) for each claim row of a scorecard table (the committed CSV read as text, or
    :func:`scorecard_table`) that lacks a field of ``REQUIRED_COLUMNS`` (the measure may be
    empty only when the row needs data or is untestable), or whose threshold source neither
    quotes the paper ("paper: ...") nor gives flexwing's reason ("flexwing: ...")."""
    absent = [col for col in REQUIRED_COLUMNS if col not in df]
    if absent:
        return [("(table)", f"no column {col!r}") for col in absent]
    out = []
    for _, r in df[df["role"] == "claim"].iterrows():
        for col in REQUIRED_COLUMNS:
            if col == "measure" and r["verdict"] in ("needs data", UNTESTABLE):
                continue
            v = r[col]
            if v is None or (isinstance(v, float) and not math.isfinite(v)) or not str(v).strip():
                out.append((r["id"], col))
        src = str(r["threshold source"] or "")
        if src.strip() and not src.startswith(("paper: ", "flexwing: ")):
            out.append((r["id"], "threshold source: " + src))
    return out


def _quantum(c: Claim) -> float:
    """The resolution at which flexwing's value is recorded for claim ``c``: a thousandth of
    the claim's tolerance band (or of its value's size, for a bare bound)."""
    lo, hi = c.interval() if c.role != "setting" else (-math.inf, math.inf)
    width = hi - lo
    if not math.isfinite(width) or width <= 0:
        ref = abs(c.value) if c.value else 1.0
        width = ref
    return width / 1000


def scorecard_value(c: Claim, value) -> str:
    """flexwing's value as the committed scorecard records it: three significant digits, after
    rounding to a thousandth of the claim's tolerance band, so that numerical noise far below
    the tolerance (a range equal to the control's to 1e-6) does not show as a change."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return ""
    if isinstance(value, formatting.Estimate):
        return value.text
    return _sig(_on_quantum(c, value))


def scorecard_table(df: pd.DataFrame | None = None) -> pd.DataFrame:
    """The scorecard as committed in ``data/scorecard.csv``: flexwing's value and the measure
    (see :func:`scorecard_value`), the threshold and its source, and the verdicts."""
    df = evaluate() if df is None else df
    out = df[[c for c in SCORECARD_COLUMNS if c in df]].copy()
    rows = {c.id: c for c in load()}
    def value(i, v, col):
        own = col in ("pi95 low", "pi95 high") or (col == "measure" and rows[i].measure)
        return _sig(v) if i not in rows or own else scorecard_value(rows[i], v)

    for col in ("flexwing", "measure", "pi95 low", "pi95 high"):
        out[col] = [value(i, v, col) for i, v in zip(df["id"], df[col], strict=True)]
    return out[list(SCORECARD_COLUMNS)].reset_index(drop=True)


def write_scorecard(path: str | Path | None = None) -> Path:
    """Write ``data/scorecard.csv`` (``make scorecard``); review its diff before committing."""
    path = Path(path or SCORECARD)
    scorecard_table().to_csv(path, index=False)
    return path


def scorecard_changes(df: pd.DataFrame | None = None, path: str | Path | None = None):
    """Rows whose computed scorecard differs from the committed one (empty when none). A value
    printed with its uncertainty (``mean ± U``) counts as unchanged while the two printed
    intervals overlap (:func:`flexwing.base.formatting.agree`): a rerun of a chaotic estimate
    on other hardware moves its last digit by about its standard error."""
    committed = pd.read_csv(path or SCORECARD, dtype=str, keep_default_na=False)
    now = scorecard_table(df).astype(str)
    merged = committed.merge(now, on="id", how="outer", suffixes=(" (committed)", " (now)"),
                             indicator=True)
    changed = merged["_merge"] != "both"
    for col in SCORECARD_COLUMNS[1:]:
        pairs = zip(merged[f"{col} (committed)"], merged[f"{col} (now)"], strict=True)
        changed |= pd.Series([not formatting.agree(a, b) for a, b in pairs], index=merged.index)
    return merged[changed].drop(columns="_merge")


if __name__ == "__main__":  # python -m flexwing.registry.claims  (make scorecard)
    import sys

    target = write_scorecard(sys.argv[1] if len(sys.argv) > 1 else None)
    print(f"wrote {target}")
