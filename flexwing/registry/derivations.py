"""Every result the book derives: one number and one stable label each, the paper's printed
forms it is compared with and the claims that compare them.

A derived result is a numbered step of a :class:`~flexwing.derive.scaling.Derivation` (in
:mod:`flexwing.derive.scaling` or, for the hinge terms of the articulated models,
:mod:`flexwing.derive.panes`). The book sets each as one numbered equation with the stable
anchor ``eq-<label>``, its label shown beside its number
(:func:`flexwing.present.book.derivation`), so that coursework cites "flexwing 0.1.0, Eq. (n)
[label]". A label names one result and never changes; a result compared with several printed
forms (the main text's and the supplement's) keeps one label and one number and lists every
comparison. Nothing here computes a verdict: the claims registry does, at build time.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from flexwing.base import notation
from flexwing.derive import panes, scaling


@dataclass(frozen=True)
class Result:
    """One derived quantity, with the printed forms of the paper it is set against."""

    label: str  # equation anchor, without the "eq-" prefix; stable across versions
    chapter: str  # the book page that derives it
    what: str  # the quantity in words
    derivation: object  # callable returning the Derivation whose numbered step this is
    #: ((printed form: callable returning sympy, or None for a quoted number; claim id), ...)
    comparisons: tuple = ()

    def derived(self):
        """(lhs, rhs) of the result."""
        return self.derivation().equation(self.label)

    def derived_latex(self) -> str:
        lhs, rhs = self.derived()
        return notation.equation(lhs, rhs)

    def printed_latex(self, printed) -> str:
        if printed is None:
            return ""
        return notation.equation(self.derived()[0], sp.factor_terms(printed()))

    @property
    def claims(self) -> tuple:
        return tuple(c for _, c in self.comparisons)


def _printed(key):
    return lambda: scaling.PRINTED[key]


def _tips():
    return scaling.derive_moment_ratio("flexible_tips")


def _base():
    return scaling.derive_moment_ratio("flexible_base")


def _r(label, chapter, what, derivation, *comparisons):
    return Result(label, chapter, what, derivation, tuple(comparisons))


_sheet_B = {scaling.B: scaling.E * scaling.W * scaling.h_f**3 / 12}

#: The derived results, in the order the book derives them; each label once.
RESULTS: tuple[Result, ...] = (
    _r("vg", "scaling", "velocity scale", scaling.derive_velocity_scale,
       (_printed("V_g"), "design.Vg_formula")),
    _r("cy-general", "scaling", "Cauchy number (any bending rigidity B)",
       scaling.derive_cauchy_number, (_printed("Cy"), "design.Cy_formula")),
    _r("cy-derived", "scaling", "Cauchy number with one sheet's B", scaling.derive_cauchy_number,
       (lambda: scaling.PRINTED["Cy"].subs(_sheet_B), "design.Cy_formula")),
    _r("moment-aero-tips", "scaling", "aerodynamic moment about the hinge, flexible tips", _tips,
       (_printed("tips_M_aero"), "s_span.tips_M_aero"),
       (_printed("tips_M_aero_2"), "s_span.tips_M_aero_2")),
    _r("moment-inertia-tips", "scaling", "weight and inertia moment, flexible tips", _tips,
       (_printed("tips_M_inertia"), "s_span.tips_M_inertia")),
    _r("moment-ratio-tips", "scaling", "bending-moment ratio, flexible tips", _tips,
       (_printed("tips_ratio"), "s_span.tips_ratio"),
       (_printed("tips_ratio_main"), "scaling.tips_ratio_formula")),
    _r("moment-aero-base", "scaling", "aerodynamic moment about midspan, flexible base", _base,
       (_printed("base_M_aero"), "s_span.base_M_aero"),
       (_printed("base_M_aero_2"), "s_span.base_M_aero_2")),
    _r("moment-inertia-base", "scaling", "weight and inertia moment, flexible base", _base,
       (_printed("base_M_inertia"), "s_span.base_M_inertia")),
    _r("moment-ratio-base", "scaling", "bending-moment ratio, flexible base", _base,
       (_printed("base_ratio"), "s_span.base_ratio")),
    _r("bending-flip", "scaling", "flexion ratio where a flexible base's moments balance",
       scaling.derive_bending_flip, (_printed("base_flip"), "s_span.base_flip")),
    _r("moment-ratio-consistent-tips", "scaling",
       "bending-moment ratio, flexible tips, self-consistent acceleration (flexwing's)",
       lambda: scaling.derive_moment_ratio_consistent("flexible_tips")),
    _r("moment-ratio-consistent-base", "scaling",
       "bending-moment ratio, flexible base, self-consistent acceleration (flexwing's)",
       lambda: scaling.derive_moment_ratio_consistent("flexible_base")),
    _r("buckling", "scaling", "buckling number (threshold: first free-free eigenvalue)",
       scaling.derive_buckling_number, (None, "scaling.buckling_threshold")),
    _r("divergence-tips", "scaling",
       "divergence threshold of a tip's hinge, hinge on the spin axis (flexwing's)",
       lambda: scaling.derive_divergence_threshold("flexible_tips")),
    _r("divergence-base", "scaling",
       "divergence threshold of a base's hinge, hinge on the spin axis (flexwing's)",
       lambda: scaling.derive_divergence_threshold("flexible_base")),
    _r("inertia-free-tips", "scaling",
       "destabilising inertia of a tip pane, spin axis through G (flexwing's)",
       lambda: scaling.derive_divergence_threshold_free("flexible_tips")),
    _r("divergence-free-tips", "scaling",
       "divergence threshold of a tip's hinge, free body (flexwing's)",
       lambda: scaling.derive_divergence_threshold_free("flexible_tips")),
    _r("inertia-free-base", "scaling",
       "destabilising inertia of a base half, spin axis through G (flexwing's)",
       lambda: scaling.derive_divergence_threshold_free("flexible_base")),
    _r("divergence-free-base", "scaling",
       "divergence threshold of a base's hinge, free body (flexwing's)",
       lambda: scaling.derive_divergence_threshold_free("flexible_base")),
    _r("hinge-stiffness-end-load", "scaling",
       "equivalent hinge stiffness of a sheet under an end shear and end moment (flexwing's)",
       scaling.derive_end_load_stiffness),
    _r("hinge-stiffness-base-end-load", "scaling",
       "equivalent hinge stiffness of a flexible base under its rigid ends' load (flexwing's)",
       scaling.derive_end_load_stiffness_base),
    _r("divergence-free-base-end-load", "scaling",
       "divergence threshold of a free flexible base with heavy rigid ends (flexwing's)",
       scaling.derive_divergence_threshold_end_load),
    _r("turn-radius", "scaling", "radius of the turn", scaling.derive_tau_linear,
       (_printed("R"), "s_chord.R")),
    _r("tau-linear", "scaling", "linear-momentum time scale (Δβ in degrees when printed)",
       scaling.derive_tau_linear, (_printed("tau_linear"), "s_chord.tau_linear_formula")),
    _r("tau-angular", "scaling", "angular-momentum time scale", scaling.derive_tau_angular,
       (_printed("tau_angular"), "s_chord.tau_angular_formula")),
    _r("transition", "scaling", "crossover inertia (Δβ in degrees when printed)",
       scaling.derive_transition,
       (_printed("transition"), "s_chord.transition_formula"),
       (_printed("transition_main"), "main.transition_formula")),
    _r("hinge-stiffness", "stiffness", "equivalent hinge stiffness (uniform load)",
       scaling.derive_hinge_stiffness, (_printed("K"), "s_stiff.K_formula")),
    _r("hinge-stiffness-sheet", "stiffness",
       "equivalent hinge stiffness with one sheet's J (uniform load)",
       scaling.derive_hinge_stiffness, (_printed("K_2"), "s_stiff.K_h")),
    *(
        _r(f"hinge-{term.replace('_', '-').lower()}-{fam.removeprefix('flexible_')}",
           "derivations", f"{what}, {fam.replace('_', ' ')} pane",
           (lambda fam=fam: panes.hinge_derivation(fam)),
           ((lambda fam=fam, term=term: panes.PRINTED[fam][term]),
            f"span.{fam.removeprefix('flexible_')}_{term}"))
        for fam in panes.FAMILIES
        for term, what in (("I_x", "moment of inertia about the hinge"),
                           ("M_inertia", "weight and inertia moment"),
                           ("M_centrif", "centrifugal moment, hinge on the spin axis"))
    ),
)


def labels() -> list[str]:
    """The equation anchors, in order (each once: :func:`check_unique` holds)."""
    return [r.label for r in RESULTS]


def check_unique(results=RESULTS) -> None:
    """Raise ValueError when a label names two results or a result has no label."""
    seen = set()
    for r in results:
        if not r.label:
            raise ValueError(f"result {r.what!r} has no label")
        if r.label in seen:
            raise ValueError(f"label = {r.label!r} names two results; a label and its number "
                             "belong to one result")
        seen.add(r.label)


def by_chapter(chapter: str) -> list[Result]:
    """The results derived on ``chapter``, in order."""
    return [r for r in RESULTS if r.chapter == chapter]
