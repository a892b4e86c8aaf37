"""Every result the book derives, with its equation anchor, the paper's printed form and the
claim that compares the two.

A derived result lives in :mod:`flexwing.derive.scaling` (a
:class:`~flexwing.derive.scaling.Derivation`)
or :mod:`flexwing.derive.panes` (the hinge terms of the articulated models). The book sets each as a
numbered equation with the stable anchor ``eq-<label>`` (:func:`flexwing.present.book.derivation`
glues it), and the Derivations page lists :data:`RESULTS` with the verdict of each claim, so
that coursework can cite "flexwing, Eq. (n)". Nothing here computes a verdict: the claims
registry does, at build time.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from flexwing.base import notation
from flexwing.derive import panes, scaling


@dataclass(frozen=True)
class Result:
    """One derived quantity set against one printed form of the paper."""

    label: str  # equation anchor, without the "eq-" prefix
    chapter: str  # the book page that derives it
    what: str  # the quantity in words
    derived: object  # callable returning the derived sympy expression (lhs = rhs)
    printed: object  # callable returning the paper's printed sympy expression, or None
    claim: str | None  # id in data/claims.toml comparing the two (None: flexwing's own result)

    def derived_latex(self) -> str:
        lhs, rhs = self.derived()
        return notation.equation(lhs, rhs)

    def printed_latex(self) -> str:
        if self.printed is None:
            return ""
        lhs, rhs = self.derived()[0], self.printed()
        return notation.equation(lhs, sp.factor_terms(rhs))  # -(1/2)(a + b), not (-a/2 - b/2)


def _final(derive):
    def f():
        eq = derive().steps[-1][1]
        return eq.lhs, eq.rhs
    return f


def _attr(derive, name, lhs):
    return lambda: (lhs, getattr(derive(), name))


def _printed(key):
    return lambda: scaling.PRINTED[key]


_tips = lambda: scaling.derive_moment_ratio("flexible_tips")  # noqa: E731
_base = lambda: scaling.derive_moment_ratio("flexible_base")  # noqa: E731


def _hinge(family, term):
    lhs = {"I_x": sp.Symbol("I_x"), "M_inertia": sp.Symbol("M_inertia"),
           "M_centrif": sp.Symbol("M_centrif")}[term]
    return lambda: (lhs, panes.derive_hinge_equation(family)[term])


def _hinge_printed(family, term):
    return lambda: panes.PRINTED[family][term]


def _r(label, chapter, what, derived, printed, claim):
    return Result(label, chapter, what, derived, printed, claim)


#: The derived results, in the order the book derives them. Several printed forms of one
#: result (the main text's and the supplement's) share its label.
RESULTS: tuple[Result, ...] = (
    _r("vg", "scaling", "velocity scale", _final(scaling.derive_velocity_scale),
       _printed("V_g"), "design.Vg_formula"),
    _r("cy-derived", "scaling", "Cauchy number with one sheet's B (paper's form likewise)",
       _final(scaling.derive_cauchy_number),
       lambda: scaling.PRINTED["Cy"].subs(scaling.B, scaling.E * scaling.W * scaling.h_f**3 / 12),
       "design.Cy_formula"),
    _r("cy-derived", "scaling", "Cauchy number (any B)",
       _attr(scaling.derive_cauchy_number, "general", sp.Symbol("Cy")),
       _printed("Cy"), "design.Cy_formula"),
    _r("moment-ratio-tips", "scaling", "aerodynamic moment, flexible tips",
       _attr(_tips, "m_aero", sp.Symbol("M_aero")), _printed("tips_M_aero"), "s_span.tips_M_aero"),
    _r("moment-ratio-tips", "scaling", "aerodynamic moment, flexible tips (second form)",
       _attr(_tips, "m_aero", sp.Symbol("M_aero")), _printed("tips_M_aero_2"),
       "s_span.tips_M_aero_2"),
    _r("moment-ratio-tips", "scaling", "inertial moment, flexible tips",
       _attr(_tips, "m_inertia", sp.Symbol("M_inertia")), _printed("tips_M_inertia"),
       "s_span.tips_M_inertia"),
    _r("moment-ratio-tips", "scaling", "moment ratio, flexible tips (supplement)",
       _final(_tips), _printed("tips_ratio"), "s_span.tips_ratio"),
    _r("moment-ratio-tips", "scaling", "moment ratio, flexible tips (main text, a = g)",
       _final(_tips), _printed("tips_ratio_main"), "scaling.tips_ratio_formula"),
    _r("moment-ratio-base", "scaling", "aerodynamic moment, flexible base",
       _attr(_base, "m_aero", sp.Symbol("M_aero")), _printed("base_M_aero"), "s_span.base_M_aero"),
    _r("moment-ratio-base", "scaling", "aerodynamic moment, flexible base (second form)",
       _attr(_base, "m_aero", sp.Symbol("M_aero")), _printed("base_M_aero_2"),
       "s_span.base_M_aero_2"),
    _r("moment-ratio-base", "scaling", "inertial moment, flexible base",
       _attr(_base, "m_inertia", sp.Symbol("M_inertia")), _printed("base_M_inertia"),
       "s_span.base_M_inertia"),
    _r("moment-ratio-base", "scaling", "moment ratio, flexible base",
       _final(_base), _printed("base_ratio"), "s_span.base_ratio"),
    _r("bending-flip", "scaling", "flexion ratio where a flexible base's moments balance",
       _final(scaling.derive_bending_flip), _printed("base_flip"), "s_span.base_flip"),
    _r("buckling", "scaling", "buckling number (threshold: first free-free eigenvalue)",
       _final(scaling.derive_buckling_number), None, "scaling.buckling_threshold"),
    _r("tau-linear", "scaling", "radius of the turn",
       lambda: (scaling.R, scaling.derive_tau_linear().steps[1][1].rhs), _printed("R"),
       "s_chord.R"),
    _r("tau-linear", "scaling", "linear-momentum time scale (Δβ in degrees when printed)",
       _final(scaling.derive_tau_linear), _printed("tau_linear"), "s_chord.tau_linear_formula"),
    _r("tau-angular", "scaling", "angular-momentum time scale",
       _final(scaling.derive_tau_angular), _printed("tau_angular"),
       "s_chord.tau_angular_formula"),
    _r("transition", "scaling", "crossover inertia (supplement; Δβ in degrees when printed)",
       _final(scaling.derive_transition), _printed("transition"), "s_chord.transition_formula"),
    _r("transition", "scaling", "crossover inertia (main text)",
       _final(scaling.derive_transition), _printed("transition_main"),
       "main.transition_formula"),
    _r("hinge-stiffness", "stiffness", "equivalent hinge stiffness",
       _final(scaling.derive_hinge_stiffness), _printed("K"), "s_stiff.K_formula"),
    _r("hinge-stiffness", "stiffness", "equivalent hinge stiffness (second form)",
       lambda: (scaling.K, scaling.derive_hinge_stiffness().result.subs(
           scaling.J, scaling.W * scaling.h_f**3 / 12)), _printed("K_2"), "s_stiff.K_h"),
    _r("moment-ratio-consistent-tips", "scaling",
       "moment ratio, flexible tips, self-consistent acceleration (flexwing's)",
       _final(lambda: scaling.derive_moment_ratio_consistent("flexible_tips")), None, None),
    _r("moment-ratio-consistent-base", "scaling",
       "moment ratio, flexible base, self-consistent acceleration (flexwing's)",
       _final(lambda: scaling.derive_moment_ratio_consistent("flexible_base")), None, None),
    _r("divergence-tips", "scaling", "divergence threshold of a tip's hinge (flexwing's)",
       _final(lambda: scaling.derive_divergence_threshold("flexible_tips")), None, None),
    _r("divergence-base", "scaling", "divergence threshold of a base's hinge (flexwing's)",
       _final(lambda: scaling.derive_divergence_threshold("flexible_base")), None, None),
    *(
        _r(f"hinge-{term.replace('_', '-').lower()}-{fam.removeprefix('flexible_')}",
           "derivations", f"{what}, {fam.replace('_', ' ')} pane",
           _hinge(fam, term), _hinge_printed(fam, term),
           f"span.{fam.removeprefix('flexible_')}_{term}")
        for fam in panes.FAMILIES
        for term, what in (("I_x", "moment of inertia about the hinge"),
                           ("M_inertia", "weight and inertia moment"),
                           ("M_centrif", "centrifugal moment"))
    ),
)


def labels() -> list[str]:
    """The equation anchors, each once, in order."""
    out = []
    for r in RESULTS:
        if r.label not in out:
            out.append(r.label)
    return out
