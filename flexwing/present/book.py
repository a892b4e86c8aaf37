"""Helpers the chapters share: glueing numbers into the prose and showing claims rows.

Glueing matters only to the book build (``FLEXWING_BOOK_BUILD`` set), which pastes the values
into the prose. In plain Jupyter the exported notebooks already carry the values in their text
(tools/export_notebooks.py), so the glue functions record the value in :data:`GLUED` and
display nothing: no output a notebook reader cannot render.
"""

from __future__ import annotations

import numbers
import os
import re

import ipywidgets as widgets
import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import Markdown, Math, display

from flexwing.base import formatting, notation
from flexwing.base.cache import persistent
from flexwing.flight import simulate
from flexwing.paper import designs
from flexwing.present import figures, findings, scorecard, tables
from flexwing.registry import claims, derivations

#: name -> value of everything glued in this kernel
GLUED: dict = {}


def _glue(name: str, value) -> None:
    GLUED[name] = value
    if os.environ.get("FLEXWING_BOOK_BUILD"):
        from myst_nb import glue as myst_glue

        myst_glue(name, value, display=False)


def glue(name: str, value, unit: str | None = None, sig: int | None = None, *,
         floor: float | None = None, signed: bool = False, strip: bool = False) -> None:
    """Glue a number (numpy scalars become Python numbers) without displaying it.

    With any of ``unit``, ``sig``, ``floor``, ``signed`` the number is glued already written by
    :func:`flexwing.base.formatting.fmt` (unit included), and the prose shows it with a bare
    ``{glue:text}`name``` (no format spec). Without them the raw number is glued, for
    ``{glue:text}`name:.3f``` as before.
    """
    if isinstance(value, numbers.Integral):
        value = int(value)
    elif isinstance(value, formatting.Estimate):  # printed with its uncertainty, as it is
        _glue(name, value)
        return
    elif isinstance(value, numbers.Real):
        value = float(value)
    if unit is not None or sig is not None or floor is not None or signed:
        value = formatting.Formatted(value, formatting.fmt(
            value, unit or "", 3 if sig is None else sig, floor=floor, signed=signed,
            strip=strip))
    _glue(name, value)


def derivation(d) -> None:
    """Show a derivation: its steps, each numbered result where it arises, then its frame and
    reference point, its assumptions and its validity conditions.

    Every numbered result (:meth:`flexwing.derive.scaling.Derivation.results`) is set as one
    numbered equation with the stable anchor ``eq-<label>``, its label written beside its number
    (the line above it reads "Result ``label``, Eq. (n)"), so a reader can cite it as
    "flexwing <version>, Eq. (n) [label]". The steps between results are displayed without a
    number. In plain Jupyter (no ``FLEXWING_BOOK_BUILD``) the same text is shown with plain
    ``$$`` math and no numbers.
    """

    display(Markdown(derivation_markdown(d, bool(os.environ.get("FLEXWING_BOOK_BUILD")))))


def _math_block(tex: str, label: str | None, book: bool) -> str:
    if not book:
        return f"$$\n{tex}\n$$\n"
    head = f":label: eq-{label}\n" if label else ""
    return f"```{{math}}\n{head}{tex}\n```\n"


def derivation_markdown(d, book: bool = True) -> str:
    """The MyST markdown :func:`derivation` displays."""

    numbered = dict(d.results())
    out, pending = [], []

    def flush():
        if pending:
            out.append(_math_block(r"\begin{array}{l}" + r"\\[6pt]".join(pending)
                                   + r"\end{array}", None, book))
            pending.clear()

    for i, (text, eq) in enumerate(d.steps):
        shown = f"{notation.latex(eq.lhs)} = {notation.latex(eq.rhs)}"
        if i not in numbered:
            pending.append(text + rf"\\ \qquad \displaystyle {shown}")
            continue
        pending.append(text)
        flush()
        label = numbered[i]
        ref = f", Eq. {{eq}}`eq-{label}`" if book else ""
        out.append(f"Result `{label}`{ref}:\n")
        out.append(_math_block(shown, label, book))
    flush()
    if d.frame:
        out.append(f"**Frame and reference point.** {d.frame}\n")
    if d.assumptions:
        out.append("**Assumptions.**\n\n" + "\n".join(f"- {a}" for a in d.assumptions) + "\n")
    if d.validity:
        out.append(f"**Valid when.** {d.validity}\n")
    return "\n".join(out)


class _Text(str):
    """A string that glues as itself (``repr`` without quotes)."""

    def __repr__(self) -> str:
        return str(self)


def glue_text(name: str, text: str) -> None:
    """Glue a piece of text for ``{glue:text}`` (shown without quotes)."""
    _glue(name, _Text(text))


def glue_math(name: str, latex: str) -> None:
    """Glue a LaTeX string for a ``{glue:math}`` directive."""

    _glue(name, Math(latex))


def claims_table(ids, caption: str, name: str):
    """The scorecard rows of ``ids`` as a numbered table (verdicts computed now), laid out as
    the claims scorecard: the claim in words, both values with units, a verdict badge."""

    score = claims.evaluate([claims.get(i) for i in ids])
    body = scorecard.table_markdown(score, roles=None, see=False)
    caption = tables.typeset(caption) + " " + tables.provenance(claims.evaluate)
    if not os.environ.get("FLEXWING_BOOK_BUILD"):  # plain Jupyter: no MyST directive or role
        return Markdown(f"**{tables.plain_roles(caption)}**\n\n{tables.plain_roles(body)}\n")
    return Markdown(f":::{{table}} {caption}\n:name: {name}\n:align: left\n"
                    f":class: flexwing-claims\n\n{body}\n:::\n")


def derivations_table(caption: str, name: str):
    """The Derivations page's table: each derived result
    (:data:`flexwing.registry.derivations.RESULTS`) with its one equation number and its label,
    the paper's printed forms and the verdict of each claim that compares them."""

    results = derivations.RESULTS
    ids = [c for r in results for c in r.claims]
    score = claims.evaluate([claims.get(i) for i in dict.fromkeys(ids)])
    verdicts = {c["id"]: c for _, c in score.iterrows()}
    rows = []
    for r in results:
        forms = rf"flexwing: $\small {r.derived_latex()}$"
        found = []
        for printed, claim in r.comparisons:
            c = verdicts[claim]
            tex = r.printed_latex(printed)
            forms += "<br>paper: " + (rf"$\small {tex}$" if tex else f"“{c['quote']}”")
            found.append(f"**{claims.format_verdict(c)}** (`{claim}`)")
        verdict = "<br>".join(found) if found else "flexwing's own result (the paper has none)"
        rows.append({"Eq.": f"{{eq}}`eq-{r.label}`",
                     "label, result and verdict": f"`{r.label}`<br>{r.what}:<br>{verdict}",
                     "derived and printed forms": forms})
    return tables.md_table(pd.DataFrame(rows), caption + " " + tables.provenance(
        derivations_table), name)


def live_slider(family: str = "flexible_tips"):
    """In a live kernel, a slider over L_r/L that reruns one flight and redraws it against the
    control. During the book build (``FLEXWING_BOOK_BUILD`` set) it does nothing, so the static
    page carries no widget and needs no widget JavaScript."""

    if os.environ.get("FLEXWING_BOOK_BUILD"):
        return None

    ctrl = simulate.fly(designs.control())

    def show(ratio):
        wing = designs.Wing(family, ratio) if ratio < 1 else designs.control()
        f = simulate.fly(wing)
        figures.trajectories([f], ctrl)
        plt.show()
        print(f"{wing.name}: range {f.range:.3f} m (control {ctrl.range:.3f} m)")

    slider = widgets.FloatSlider(min=0.05, max=1.0, step=0.025, value=0.5, description="L_r/L",
                                 continuous_update=False)
    return widgets.interact(show, ratio=slider)


def chapter_claims(chapter: str, score=None):
    """The scorecard rows (role claim) that ``chapter``'s own claims tables list (found by
    :func:`flexwing.present.scorecard.explained_in`), and the labels of those tables."""

    score = claims.evaluate() if score is None else score
    labels = set(re.findall(r"tbl-[a-z0-9-]+", (scorecard.BOOK / f"{chapter}.md").read_text()))
    where = scorecard.explained_in()
    prefixes = {k[7:]: v for k, v in where.items() if k.startswith("prefix:")}

    def label(cid):
        if cid in where:
            return where[cid]
        return next((v for p, v in prefixes.items() if cid.startswith(p)), None)

    mine = score[[label(cid) in labels for cid in score["id"]]]
    used = [lab for lab in dict.fromkeys(label(cid) for cid in mine["id"]) if lab]
    return mine[mine["role"] == "claim"], used


@persistent  # the front page and the scaling chapter read it; 105 sympy evaluations (3 s)
def fold_summary() -> dict:
    """Where a flexible base's hinge folds, for the buckling finding
    (:func:`flexwing.present.findings.fold_clause`): the largest L_r/L of the grid that folds
    in the flights of the paper's model, the centre-of-mass variant, the coupled model and the
    derived variant, and the largest L_r/L at which the centre-of-mass (free-body) divergence
    threshold is exceeded at the top of the measured tumbling rate (0 when none)."""
    from flexwing import studies
    from flexwing.derive import scaling
    from flexwing.paper.constants import PAPER

    flight = {m: studies.paper.fold_threshold("flexible_base", m)
              for m in ("printed", "centre-of-mass", "derived")}
    flight["coupled"] = studies.coupled.fold_threshold("flexible_base")
    free = scaling.fold_range(lambda x: scaling.divergence_threshold_free("flexible_base", x),
                              PAPER.scaling.Omega_max)
    return {"flight": flight, "free body": free[1] if free else 0.0}


def finding_box(chapter: str):
    """The box under a chapter's title: what the paper claims there, what flexwing finds (the
    chapter's findings of :mod:`flexwing.present.findings`, with their figures and tables),
    the verdict counts of the chapter's claims, how sure, and links to the evidence. Every
    chapter's box is made here, so all share one form; the words and numbers come from
    :data:`flexwing.present.findings.CHAPTERS` and the computed scorecard."""

    score = claims.evaluate()
    mine, tables = chapter_claims(chapter, score)
    counts = claims.chapter_counts(mine) if len(mine) else None
    links = [f"{{numref}}`Table %s <{lab}>`" for lab in tables]
    links.append("every row with its quote in {doc}`scorecard`")
    fold = fold_summary() if chapter == "scaling" else None
    moved = None
    if chapter == "coupled":  # which of its verdicts the model's open choices move
        moved = findings.moved_by_choice(claims.load_sensitivity())
    body = findings.box_markdown(score, chapter, counts, fold, evidence=", ".join(links) + ".",
                                 load_moved=moved)
    if not os.environ.get("FLEXWING_BOOK_BUILD"):  # plain Jupyter: no MyST directive or role
        return Markdown(tables.plain_roles(body).replace(" %s", ""))
    return Markdown(f":::{{admonition}} The finding\n:class: flexwing-finding\n\n{body}\n:::\n")
