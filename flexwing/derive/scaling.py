r"""Scaling laws of the paper, derived with sympy from the assumptions it states.

Each ``derive_*`` function starts from the physical statement (a force balance, a distributed
load, a definition) and returns a :class:`Derivation`: the ordered steps as sympy equations and
the final result. Nothing here types a result in; the printed forms the paper gives are kept
separately in ``PRINTED`` so that the book can show both and the claims registry can compare
them. Numbers come out only through :func:`evaluate`, which lambdifies with a
``{Symbol: value}`` map built from :data:`flexwing.paper.constants.PAPER`.

Assumptions (as the paper states them):

* velocity scale: the weight of a plate of thickness h is held by a pressure :math:`\rho V^2/2` on
  its planform, so  :math:`V_g = \sqrt{2 \rho_s g h / \rho}`  (Experimental Design);
* bending: at the horizontal instant the pressure :math:`\rho V_g^2 / 2` acts upward, uniformly over
  the span, and weight plus inertia :math:`\rho_s t (a + g)` per unit area act downward, with
  :math:`a \sim g` (supplement, "Scaling analysis: spanwise non-uniform wings"); moments are taken
  about the hinge of the flexible part;
* buckling: the ratio of centrifugal to elastic force on a flexible part of length l spinning
  at :math:`\Omega`, :math:`F_c / F_e = (\rho_s h_f W l \Omega^2 l) / (B / l^2)`; its fourth root
  equals the free-free beam eigenvalue :math:`\beta_1 l = 4.730` when :math:`\Omega` reaches the
  first bending frequency;
* transient: (linear) a lift :math:`\rho L W V_g^2 / 2` turns the path by :math:`\Delta \beta` on a
  circle of radius :math:`m V_g^2 / F_L` at speed :math:`V_g`; (angular) a lift torque :math:`W F_L`
  spins the wing up to the terminal tumbling rate :math:`\Omega = 2 \pi \operatorname{St} V_g / W`
  (supplement, chordwise scaling analysis).

Sign conventions: forces and moments that bend a flexible part *upward* (cup shape) are
positive. Units: SI throughout, checked with ``sympy.physics.units`` by :func:`units_of`.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import sympy as sp
from scipy.optimize import brentq
from sympy.physics import units as u

from flexwing.base import notation
from flexwing.paper.constants import PAPER, Paper

# --- symbols, named as in the paper ---------------------------------------------------------
rho, rho_s, g, a = sp.symbols("rho rho_s g a", positive=True)
h, h_f, h_r, E = sp.symbols("h h_f h_r E", positive=True)
L, W, L_f, L_r = sp.symbols("L W L_f L_r", positive=True)
lam = sp.Symbol("lambda", positive=True)
n = sp.Symbol("n", positive=True, integer=True)
V, V_g, B, B_sheet = sp.symbols("V V_g B B_f", positive=True)
s, l, Omega, m = sp.symbols("s ell Omega m", positive=True)
St, I_star, I = sp.symbols("St I^* I", positive=True)
beta, beta0, Delta_beta = sp.symbols("beta beta_0 Delta_beta", positive=True)
R, F_L, tau_lin, tau_ang = sp.symbols("R F_L tau_linear tau_angular", positive=True)
q, K, J, zeta, gamma, L_hat = sp.symbols("q K J zeta gamma Lhat", positive=True)

#: The unit of every symbol, for dimensional checks.
UNITS = {
    rho: u.kg / u.m**3, rho_s: u.kg / u.m**3, g: u.m / u.s**2, a: u.m / u.s**2,
    h: u.m, h_f: u.m, h_r: u.m, E: u.Pa, L: u.m, W: u.m, L_f: u.m, L_r: u.m, lam: 1, n: 1,
    V: u.m / u.s, V_g: u.m / u.s, B: u.N * u.m**2, B_sheet: u.N * u.m**2, s: u.m, l: u.m,
    Omega: 1 / u.s, m: u.kg, St: 1, I_star: 1, I: u.kg * u.m**2, beta: 1, beta0: 1,
    Delta_beta: 1, R: u.m, F_L: u.N, tau_lin: u.s, tau_ang: u.s, q: u.N / u.m,
    K: u.N * u.m, J: u.m**4, zeta: u.m, gamma: 1, L_hat: u.m,
}


@dataclass(frozen=True)
class _Shown:
    """A step whose right-hand side is only shown (LaTeX, e.g. a vector integral)."""

    lhs: object
    rhs: notation.Tex


@dataclass
class Derivation:
    """Steps of a derivation and its result.

    ``steps`` holds (description, sympy equation) pairs; the description is LaTeX made by
    :func:`flexwing.base.notation.phrase` (words in ``\\text{}``, symbols through the notation
    map). ``label`` is the stable anchor of the result's numbered equation in the book
    (``eq-<label>``).
    """

    title: str
    label: str = ""
    steps: list = field(default_factory=list)
    result: sp.Expr | None = None
    #: intermediate results some derivations expose (None where they do not apply)
    general: sp.Expr | None = None  # Cy before one sheet's B is substituted
    f_aero: sp.Expr | None = None  # force of the pressure on the flexible part
    f_inertia: sp.Expr | None = None  # weight and inertia force on one sheet
    m_aero: sp.Expr | None = None  # moments about the hinge
    m_inertia: sp.Expr | None = None
    #: what a reader needs to use the result: the frame and reference point it is written in,
    #: the assumptions it rests on and where it holds (markdown, math between $ signs)
    frame: str = ""
    assumptions: tuple = ()
    validity: str = ""

    def context(self, frame: str, assumptions, validity: str) -> Derivation:
        """Set the frame and reference point, the assumptions and the validity conditions."""
        self.frame, self.assumptions, self.validity = frame, tuple(assumptions), validity
        return self

    #: {step index: label} of the intermediate steps that are results of their own (numbered
    #: and citable like the final one, whose label is ``label``)
    numbered: dict = field(default_factory=dict)

    def step(self, text: str, lhs, rhs, *given, label: str | None = None):
        """Append a step; ``text`` is words with a ``{}`` for each of ``given`` (sympy).

        ``label`` makes the step a result of its own, numbered in the book as ``eq-<label>``."""
        if label is not None:
            self.numbered[len(self.steps)] = label
        eq = (_Shown(lhs, rhs) if isinstance(rhs, notation.Tex)
              else sp.Eq(lhs, rhs, evaluate=False))
        self.steps.append((notation.phrase(text, *given), eq))
        return rhs

    def equation(self, label: str) -> tuple:
        """(lhs, rhs) of the numbered result ``label``."""
        index = {lab: i for i, lab in self.results()}
        if label not in index:
            raise ValueError(f"label = {label!r} is not a result of {self.title!r}; its results "
                             f"are {sorted(index)}")
        eq = self.steps[index[label]][1]
        return eq.lhs, eq.rhs

    def results(self) -> list[tuple[int, str]]:
        """(step index, label) of every numbered result, in order; the last step is the
        derivation's own result (``label``) unless an intermediate label was given to it."""
        out = dict(self.numbered)
        if self.label and len(self.steps) - 1 not in out:
            out[len(self.steps) - 1] = self.label
        return sorted(out.items())

    def latex(self, result: bool = True) -> str:
        """The steps as one LaTeX block (for ``display(Math(...))``): each step's words, then
        its equation indented below them.

        With ``result=False`` the last step's equation is left out (only its words are kept),
        so that the book can set the result as a numbered equation right below
        (:meth:`result_latex`)."""
        rows = []
        for i, (text, eq) in enumerate(self.steps):
            row = text  # the words flush left, each step's equation indented below them
            if result or i < len(self.steps) - 1:
                row += (rf"\\ \qquad \displaystyle {notation.latex(eq.lhs)} = "
                        rf"{notation.latex(eq.rhs)}")
            rows.append(row)
        return r"\begin{array}{l}" + r"\\[6pt]".join(rows) + r"\end{array}"

    def result_latex(self) -> str:
        """The result, ``lhs = rhs`` of the last step, as LaTeX."""
        eq = self.steps[-1][1]
        return f"{notation.latex(eq.lhs)} = {notation.latex(eq.rhs)}"


# --- velocity scale and Cauchy number ------------------------------------------------------
@functools.cache
def derive_velocity_scale() -> Derivation:
    r""":math:`V_g` from weight = pressure :math:`\rho V^2/2` times the planform."""
    d = Derivation("Velocity scale", "vg")
    d.context(
        "Lab frame, vertical force balance on the whole wing (a plate of thickness $h$, planform "
        "$L W$) falling broadside, flat.",
        ["steady fall: no acceleration, the weight is held by the pressure alone",
         "the pressure on the planform is $\\rho V^2/2$ (a pressure coefficient of 1), uniform",
         "the wing is flat and horizontal (broadside)"],
        "A scale, not a prediction: a plate falling flat with drag coefficient $C_D$ settles at "
        "$V_g/\\sqrt{C_D}$; a tumbling wing does not fall broadside.")
    weight = d.step("weight of the wing", m * g, rho_s * h * L * W * g)
    lift = d.step("pressure {} on the planform", sp.Symbol("F"), rho * V**2 / 2 * L * W,
                  rho * V**2 / 2)
    sol = sp.solve(sp.Eq(weight, lift), V)[0]
    d.result = d.step("weight and pressure load balance at", V_g, sol)
    return d


def velocity_scale() -> sp.Expr:
    return derive_velocity_scale().result


@functools.cache
def derive_cauchy_number() -> Derivation:
    r"""Cy = (pressure force on a flexible part :math:`L_f/2`) x (its length)^2 / B."""
    d = Derivation("Cauchy number", "cy-derived")
    d.context(
        "Body frame of the wing, one flexible part of length $L_f/2$ loaded by the pressure at "
        "the velocity scale.",
        ["the pressure $\\rho V_g^2/2$ acts uniformly over the part",
         "the elastic force scales as $B/(L_f/2)^2$ (one bending mode, order of magnitude)",
         "one sheet bends: $B = E W h_f^3/12$ (plate bending of the sheet, Poisson effect "
         "ignored)"],
        "An order-of-magnitude ratio: large deflection (shape change) when it is of order one "
        "or more; its prefactor is a convention.")
    ell = L_f / 2
    force = d.step("pressure force on a flexible part of length {}",
                   sp.Symbol("F_p"), rho * V_g**2 / 2 * W * ell, ell)
    cy = d.step("ratio to the elastic force {}", sp.Symbol("Cy"),
                sp.simplify(force * ell**2 / B), B / ell**2, label="cy-general")
    d.result = d.step("with one sheet bending, {}", sp.Symbol("Cy"),
                      sp.simplify(cy.subs(B, E * W * h_f**3 / 12)),
                      sp.Eq(B, E * W * h_f**3 / 12, evaluate=False))
    d.general = cy
    return d


def cauchy_number() -> sp.Expr:
    """Cy in terms of the bending rigidity B (before substituting one sheet)."""
    return derive_cauchy_number().general


# --- bending direction: moment ratios --------------------------------------------------------
@functools.cache
def derive_moment_ratio(family: str) -> Derivation:
    r""":math:`M_{\text{aero}} / M_{\text{inertia}}` about the hinge of the flexible part, at the
    horizontal instant.

    family : "flexible_tips" (one tip of length :math:`L_f/2`, about its hinge at :math:`L_r/2`) or
    "flexible_base" (one half-wing of length L/2, about midspan).
    """
    if family not in ("flexible_tips", "flexible_base"):
        raise ValueError(f"family = {family!r}; the allowed values are flexible_tips, "
                         "flexible_base")
    d = Derivation(f"Bending moment ratio, {family}",
                   "moment-ratio-" + family.removeprefix("flexible_"))
    d.context(
        "Body frame of the wing at the horizontal instant; moments about the hinge of the "
        "flexible part (tips: the hinge at $L_r/2$; base: midspan), positive when they bend the "
        "part up.",
        ["small deflection: the part is flat when the loads are taken",
         "the pressure is $\\rho V_g^2/2$ (a pressure coefficient of 1), uniform over the span",
         "weight and inertia act as $\\rho_s t (a + g)$ per unit area, $a$ the wing's upward "
         "acceleration, uniform along the span (no rotation terms)",
         "the paper's closure $a \\approx g$ for the numbers (it contradicts $V = V_g$, "
         "which gives $a = 0$: see the self-consistent form)"],
        "The sign of $M_\\text{aero}/M_\\text{inertia} - 1$ gives the bending direction of a "
        "part at that instant only; the centrifugal moment of the tumbling is left out.")
    p = rho * V_g**2 / 2  # pressure
    load = rho_s * (a + g) * W * s  # per unit thickness
    if family == "flexible_tips":
        span = L_f / 2
        m_in = sp.integrate(load * h_f, (s, 0, span))
    else:  # base sheet over the flexible part L_f/2, h_r = h_f (1 + n/lambda) outside it
        span, half_flex = L / 2, L * (1 - lam) / 2
        m_in = sp.integrate(load * h_f, (s, 0, half_flex)) + sp.integrate(
            load * h_f * (1 + n / lam), (s, half_flex, span))
    d.f_aero = sp.integrate(p * W, (s, 0, span))
    d.f_inertia = sp.integrate(rho_s * (a + g) * W * h_f, (s, 0, span))  # tips: one sheet
    tag = family.removeprefix("flexible_")
    m_aero = d.step("moment of the uniform pressure {} about the hinge",
                    sp.Symbol("M_aero"), sp.integrate(p * W * s, (s, 0, span)), p,
                    label=f"moment-aero-{tag}")
    m_in = d.step("moment of weight and inertia, {} per unit area",
                  sp.Symbol("M_inertia"), sp.factor(sp.simplify(m_in)),
                  rho_s * sp.Symbol("t") * (a + g), label=f"moment-inertia-{tag}")
    vg = velocity_scale().subs(h, (n + 1) * h_f)
    ratio = d.step("their ratio, with {}", sp.Symbol("M_aero") / sp.Symbol("M_inertia"),
                   sp.factor(sp.simplify((m_aero / m_in).subs(V_g, vg))),
                   sp.Eq(V_g**2, vg**2, evaluate=False))
    d.result = sp.factor(ratio)
    d.m_aero, d.m_inertia = m_aero, m_in
    return d


def moment_ratio(family: str) -> sp.Expr:
    return derive_moment_ratio(family).result


def printed_ratio(key: str, derived, *, a_equals_g: bool = False, **point) -> float:
    r"""(printed expression) / (derived expression), simplified.

    Both sides are written with :math:`V_g = \sqrt{2 \rho_s g (n+1) h_f / \rho}` and
    :math:`h = (n+1) h_f` (and a = g when ``a_equals_g``). If the ratio is a pure number it is
    returned; otherwise (the two differ by a dimensional factor) it is evaluated at the paper's
    numbers and ``point``.
    """
    sub = {V_g: sp.sqrt(2 * rho_s * g * (n + 1) * h_f / rho)}
    sub2 = {h: (n + 1) * h_f}
    if a_equals_g:
        sub2[a] = g
    expr_p = PRINTED[key]
    if key in PRINTED_DEGREES:
        expr_p = expr_p.subs(Delta_beta, Delta_beta * 180 / sp.pi)
    ratio = sp.simplify((expr_p.subs(sub).subs(sub2)) / (sp.sympify(derived).subs(sub).subs(sub2)))
    if ratio.free_symbols:
        return evaluate(ratio, **point)
    return float(ratio)


@functools.cache
def derive_bending_flip() -> Derivation:
    r"""The flexion ratio :math:`\lambda` at which a flexible base's
    :math:`M_{\text{aero}}/M_{\text{inertia}}` reaches 1 (a = g)."""
    d = Derivation("Flexion ratio of the bending flip", "bending-flip")
    d.context(
        "As the flexible base's moment ratio (moments about midspan).",
        ["the assumptions of the moment ratio, with $a = g$"],
        "Only $0 < \\lambda \\le 1$ is a wing; a root outside it means no flip.")
    r = d.step("the flexible base's moment ratio with {}",
               sp.Symbol("M_aero") / sp.Symbol("M_inertia"),
               moment_ratio("flexible_base").subs(a, g), sp.Eq(a, g, evaluate=False))
    d.result = d.step("it reaches 1 at", sp.Symbol("lambda_flip"), sp.solve(sp.Eq(r, 1), lam)[0])
    return d


def bending_flip_ratio() -> sp.Expr:
    r"""The :math:`\lambda` at which :math:`M_{\text{aero}}/M_{\text{inertia}} = 1` for a flexible
    base (with a = g)."""
    return derive_bending_flip().result


# --- buckling -------------------------------------------------------------------------------
@functools.cache
def derive_buckling_number() -> Derivation:
    r"""(F_centrifugal / F_elastic)^(1/4) for a flexible part of length :math:`\ell`."""
    d = Derivation("Buckling number", "buckling")
    d.context(
        "Body frame of the tumbling wing; a flexible part of length $\\ell$ at distance of "
        "order $\\ell$ from the spin axis.",
        ["centrifugal force of order $\\rho_s h_f W \\ell \\, \\Omega^2 \\ell$ "
         "(mass times $\\Omega^2$ times a lever of order $\\ell$)",
         "elastic force of order $B/\\ell^2$ of one bent sheet"],
        "An order-of-magnitude ratio; its threshold depends on the supports of the part "
        "(free-free 4.730, clamped-free 1.875) and, for the hinge models, on where the spin "
        "axis passes (the divergence thresholds).")
    fc = d.step("centrifugal force on a part of length {} spinning at {}", sp.Symbol("F_c"),
                rho_s * h_f * W * l * Omega**2 * l, l, Omega)
    fe = d.step("elastic force of one bent sheet", sp.Symbol("F_e"), E * W * h_f**3 / 12 / l**2)
    d.result = d.step("fourth root of their ratio", sp.Symbol("N_b"),
                      sp.simplify((fc / fe) ** sp.Rational(1, 4)))
    return d


def buckling_number() -> sp.Expr:
    return derive_buckling_number().result


def free_free_eigenvalue() -> float:
    """First non-zero root of cos(x) cosh(x) = 1 (free-free beam), the paper's 4.73."""

    return brentq(lambda x: math.cos(x) * math.cosh(x) - 1.0, 4.0, 5.5, xtol=1e-14)


def clamped_free_eigenvalue() -> float:
    """First root of cos(x) cosh(x) = -1 (cantilever), the 1.875 of the stiffness section."""

    return brentq(lambda x: math.cos(x) * math.cosh(x) + 1.0, 1.0, 2.5, xtol=1e-14)


# --- transient time scales -------------------------------------------------------------------
@functools.cache
def derive_tau_linear() -> Derivation:
    r"""Time to turn the path by :math:`\Delta \beta` under the lift alone."""
    d = Derivation("Linear-momentum time scale", "tau-linear")
    d.context(
        "Lab frame, the path of the wing's centre of mass.",
        ["the speed stays $V_g$ while the path turns",
         "the lift $\\rho L W V_g^2/2$ (a lift coefficient of 1) acts normal to the path",
         "the path turns by $\\Delta\\beta$ on a circle (constant lift)"],
        "A time scale: it sets the order of the transient when turning the path is the slower "
        "process ($I^*$ below the crossover).")
    fl = d.step("lift at the velocity scale", F_L, rho * L * W * V_g**2 / 2)
    radius = d.step("radius of the turn, {}, with {}", R,
                    sp.simplify((rho_s * h * L * W) * V_g**2 / fl),
                    m * V_g**2 / F_L, sp.Eq(m, rho_s * h * L * W, evaluate=False),
                    label="turn-radius")
    arc = d.step("arc length to turn the path by {} (in radians)", l, radius * Delta_beta,
                 Delta_beta)
    vg = velocity_scale()
    d.result = d.step("travelled at the constant speed {}", tau_lin,
                      sp.simplify((arc / V_g).subs(V_g, vg)), V_g)
    return d


@functools.cache
def derive_tau_angular() -> Derivation:
    r"""Time to spin up to :math:`\Omega = 2 \pi \operatorname{St} V_g / W` under a lift torque
    :math:`W F_L`."""
    d = Derivation("Angular-momentum time scale", "tau-angular")
    d.context(
        "Body frame, rotation about the spanwise axis through the centre of mass.",
        ["a lift torque with arm $W$ (the chord) and a lift coefficient of 1",
         "the terminal rate is $\\Omega = 2 \\pi \\operatorname{St} V_g/W$ with the measured "
         "Strouhal number",
         "constant torque until that rate is reached"],
        "A time scale: the order of the transient when spinning up is the slower process "
        "($I^*$ above the crossover).")
    om = d.step("terminal tumbling rate, from {}", Omega, 2 * sp.pi * St * V_g / W,
                sp.Eq(St, Omega * W / (2 * sp.pi * V_g), evaluate=False))
    torque = d.step("lift torque with arm {}", sp.Symbol("T"), W * rho * L * W * V_g**2 / 2, W)
    tau = d.step("spin-up time, from {}", tau_ang, sp.simplify(I * om / torque),
                 sp.Eq(I * Omega / tau_ang, sp.Symbol("T"), evaluate=False))
    d.result = d.step("with {}", tau_ang, sp.simplify(tau.subs(I, I_star * rho * L * W**4)),
                      sp.Eq(I, I_star * rho * L * W**4, evaluate=False))
    return d


@functools.cache
def derive_transition() -> Derivation:
    r"""I* at which :math:`\tau_{\text{linear}} = \tau_{\text{angular}}`."""
    d = Derivation("Crossover of the two time scales", "transition")
    d.context(
        "As the two time scales.",
        ["the assumptions of both time scales"],
        "A crossover of two order-of-magnitude estimates: below it the linear time scale is "
        "the longer; it is not a sharp threshold.")
    tl, ta = derive_tau_linear().result, derive_tau_angular().result
    ta = ta.subs(V_g, velocity_scale())
    sol = sp.solve(sp.Eq(tl, ta), I_star)[0]
    d.result = d.step("the two time scales are equal, {}, at", I_star, sp.simplify(sol),
                      sp.Eq(tau_lin, tau_ang, evaluate=False))
    return d


# --- hinge stiffness (stiffness section) ----------------------------------------------------
@functools.cache
def derive_hinge_stiffness() -> Derivation:
    """K such that a hinge with a torsional spring matches a cantilever's tip deflection."""
    d = Derivation("Equivalent hinge stiffness", "hinge-stiffness")
    d.context(
        "Body frame of the wing; a flexible part of length $\\hat{L}$ clamped at its root, "
        "the hinge at the root.",
        ["uniform load $q$ per unit length on the part (its own weight and pressure)",
         "small deflection, linear Euler-Bernoulli bending with $J = W h_f^3/12$",
         "equivalence: the hinged rigid pane's tip deflection $\\hat{L} \\gamma$ equals the "
         "cantilever's tip deflection under the same load"],
        "Small $\\gamma$; the uniform-load case only. A part that carries a heavy rigid end "
        "(the flexible base) is loaded at its end instead, and its equivalent spring differs "
        "(the end-load equivalence).")
    z_beam = d.step("tip deflection of a cantilever of length {} under a uniform load {}", zeta,
                    q * L_hat**4 / (8 * E * J), L_hat, q)
    qs = d.step("torque balance on the hinged pane, {}", q, 2 * K * gamma / L_hat**2,
                sp.Eq(K * gamma, q * L_hat**2 / 2, evaluate=False))
    sol = sp.solve(sp.Eq(z_beam.subs(q, qs), L_hat * gamma), K)[0]
    d.result = d.step("equal tip deflections, {} (small {}), give", K, sol,
                      sp.Eq(zeta, L_hat * gamma, evaluate=False), gamma, label="hinge-stiffness")
    sheet = sp.Eq(J, W * h_f**3 / 12, evaluate=False)
    d.step("with the one sheet that bends, {}", K, sp.simplify(sol.subs(J, W * h_f**3 / 12)),
           sheet, label="hinge-stiffness-sheet")
    return d


# --- the paper's printed forms ---------------------------------------------------------------
PRINTED = {
    # main text, Experimental Design
    "V_g": sp.sqrt(2 * rho_s * g * h / rho),
    "Cy": rho * L_f**3 * V_g**2 / (16 * B),
    # main text, Scaling analysis
    "tips_force_aero": rho * W * L_f * V_g**2 / 4,
    "tips_force_inertia": g * rho_s * h_f * W * L_f,
    "tips_ratio_main": h / (2 * h_f),
    # supplement, spanwise scaling
    "tips_M_aero": sp.Rational(1, 2) * rho * W * L_f**2 / 8 * V_g**2,
    "tips_M_aero_2": rho_s * g * W * L_f**2 / 8 * (n + 1) * h_f,
    "tips_M_inertia": rho_s * (a + g) * W * L_f**2 / 8 * h_f,
    "tips_ratio": (n + 1) / (1 + a / g),
    "base_M_aero": sp.Rational(1, 2) * rho * W * L / 8 * V_g**2,
    "base_M_aero_2": rho_s * g * W * L**2 / 8 * (n + 1) * h_f,
    "base_M_inertia": rho_s * (a + g) * L**2 / 8 * W * h_f * (1 + n * (2 - lam)),
    "base_ratio": (n + 1) / ((1 + a / g) * (1 + n * (2 - lam))),
    "base_flip": sp.Rational(7, 4),
    # supplement, chordwise scaling
    "R": 2 * (rho_s / rho) * h,
    "tau_linear": (sp.pi * Delta_beta / 180) * sp.sqrt(rho_s / rho) * sp.sqrt(2 * h / g),
    "tau_angular": 4 * sp.pi * St * I_star * W / V_g,
    "transition": (Delta_beta / 360) * (rho_s / rho) * (h / W) / St,
    "transition_main": sp.pi * rho_s * h / (8 * rho * W) / St,
    # stiffness section
    "K": 4 * E * J / L_hat,
    "K_2": E * W * h**3 / (3 * L_hat),
}

#: Which printed expressions take :math:`\Delta \beta` in degrees (the rest use radians).
PRINTED_DEGREES = {"tau_linear", "transition"}


# --- numbers ---------------------------------------------------------------------------------
def symbol_values(paper: Paper = PAPER, **extra) -> dict:
    """``{Symbol: value}`` for the paper's constants (SI; angles in radians)."""
    mat, pl, sc = paper.materials, paper.planform, paper.scaling
    vals = {
        rho: mat.rho, rho_s: mat.rho_s, g: mat.g, h_f: mat.h_f, h: mat.h, n: mat.n, E: mat.E,
        L: pl.L, W: pl.W, m: pl.m, St: sc.St, beta: sc.beta, beta0: sc.beta0,
        Delta_beta: abs(sc.beta - sc.beta0), a: sc.a_over_g * mat.g, J: pl.W * mat.h_f**3 / 12,
    }
    vals[V_g] = mat.V_g
    vals.update(extra)
    return vals


def evaluate(expr, paper: Paper = PAPER, **extra) -> float:
    """Numeric value of ``expr`` with the paper's constants (and ``extra`` {Symbol: value}).

    Keyword names are symbol names, e.g. ``evaluate(expr, **{"lambda": 0.5})``.
    """
    vals = symbol_values(paper)
    by_name = {str(k): k for k in list(vals) + list(sp.sympify(expr).free_symbols)}
    for k, v in extra.items():
        vals[by_name.get(k, sp.Symbol(k))] = v
    free, f = _compiled(sp.sympify(expr))
    missing = [str(x) for x in free if x not in vals]
    if missing:
        raise ValueError(f"no value for symbol(s) {missing} in evaluate()")
    return float(f(*[vals[x] for x in free]))


@functools.cache
def _compiled(expr):
    free = tuple(sorted(expr.free_symbols, key=str))
    return free, sp.lambdify(free, expr, "math")


def evaluate_printed(key: str, paper: Paper = PAPER, **extra) -> float:
    r"""A printed expression's value, with :math:`\Delta \beta` in the unit the paper uses for
    it."""
    if key in PRINTED_DEGREES:
        sc = paper.scaling
        extra.setdefault("Delta_beta", math.degrees(abs(sc.beta - sc.beta0)))
    return evaluate(PRINTED[key], paper, **extra)


def units_of(expr) -> sp.Expr:
    """Units of ``expr`` in kg, m, s (1 when dimensionless)."""
    expr = sp.sympify(expr)
    sub = {k: v for k, v in UNITS.items() if k in expr.free_symbols}
    unknown = expr.free_symbols - set(UNITS)
    if unknown:
        raise ValueError(f"no unit known for symbol(s) {sorted(map(str, unknown))}")
    val = u.convert_to(expr.subs(sub), [u.kg, u.m, u.s])
    quantities = [x for x in val.atoms(u.Quantity)]
    if not quantities:
        return sp.Integer(1)
    # Drop the numerical factor: keep only the product of base units with their powers.
    unit = sp.Integer(1)
    for qty, power in val.as_powers_dict().items():
        if isinstance(qty, u.Quantity):
            unit *= qty**power
    return unit


def is_dimensionless(expr) -> bool:
    return units_of(expr) == 1


def same_units(expr, unit) -> bool:
    """True when expr has the units of ``unit`` (a sympy.physics.units expression)."""
    return sp.simplify(units_of(expr) / units_of_quantity(unit)) == 1


def units_of_quantity(unit) -> sp.Expr:
    val = u.convert_to(sp.sympify(unit), [u.kg, u.m, u.s])
    out = sp.Integer(1)
    for qty, power in val.as_powers_dict().items():
        if isinstance(qty, u.Quantity):
            out *= qty**power
    return out


# --- a referee's questions: a self-consistent bending argument, buckling thresholds ---
#: Families of the self-consistent moment ratio: the two spanwise ones and the uniform control
#: (the check that a uniform plate is not bent by a uniform load it is in balance with).
CONSISTENT_FAMILIES = ("flexible_tips", "flexible_base", "control")


@functools.cache
def derive_moment_ratio_consistent(family: str) -> Derivation:
    r""":math:`M_{\text{aero}}/M_{\text{inertia}}` with the wing's acceleration taken from its own
    force balance.

    The paper's closure takes the wing's deceleration :math:`a \sim g` while its pressure is
    :math:`\rho V_g^2/2`, the pressure that *balances* the weight (a = 0). Here the pressure is
    :math:`p = \rho V^2/2` at any speed V, and the upward acceleration of the whole wing at the
    horizontal instant follows from Newton's law on the wing of mass :math:`m = \rho_s h L W`,

        a = (p L W - m g) / m,

    so that the inertial load :math:`\rho_s t (a + g) = t p / h` per unit area. The ratio then no
    longer depends on V: n + 1 = 3 for flexible tips,
    :math:`(n + 1)/(1 + n (2 - \lambda)) = 3/(5 - 2 \lambda)` for a flexible base, and exactly 1 for
    the uniform control (a uniform plate under the load that accelerates it is not bent), where the
    paper's closure (a = g) would give 1/2.
    """
    if family not in CONSISTENT_FAMILIES:
        raise ValueError(f"family = {family!r}; the allowed values are {CONSISTENT_FAMILIES}")
    d = Derivation(f"Self-consistent bending moment ratio, {family}",
                   "moment-ratio-consistent-" + family.removeprefix("flexible_"))
    d.context(
        "Lab frame for the force balance of the whole wing (its centre of mass, upward "
        "positive); body frame at the horizontal instant for the moments about the hinge.",
        ["the pressure $\\rho V^2/2$ at the wing's speed $V$ (a pressure coefficient of 1), "
         "uniform over the planform",
         "the wing's upward acceleration $a$ follows from Newton's law, $m a = p L W - m g$, "
         "and is the same at every point (no rotation terms)",
         "small deflection: the part is flat when the loads are taken"],
        "The bending direction of a part at the horizontal instant of a flat, non-rotating "
        "wing; the centrifugal moment of the tumbling is left out.")
    p = rho * V**2 / 2
    mass = rho_s * (n + 1) * h_f * L * W
    acc = d.step("upward acceleration of the wing, Newton's law at the horizontal instant", a,
                 sp.simplify((p * L * W - mass * g) / mass))
    if family == "control":
        span = L / 2
        m_in = sp.integrate(rho_s * (a + g) * W * s * (n + 1) * h_f, (s, 0, span))
        m_ae = sp.integrate(p * W * s, (s, 0, span))
    else:
        base = derive_moment_ratio(family)
        m_ae, m_in = base.m_aero.subs(V_g, V), base.m_inertia
    m_ae = d.step("aerodynamic moment about the hinge", sp.Symbol("M_aero"), sp.factor(m_ae))
    m_in = sp.factor(sp.simplify(m_in.subs(a, acc)))
    ratio = sp.factor(sp.simplify(m_ae / m_in))
    if family == "flexible_base":  # show the paper's layout of the same expressions
        m_in = _tidy(m_in, m_ae * (1 + n * (2 - lam)) / (n + 1))
        ratio = _tidy(ratio, (n + 1) / (1 + n * (2 - lam)))
    d.step("weight and inertia with that acceleration", sp.Symbol("M_inertia"), m_in)
    d.result = d.step("their ratio, independent of {}",
                      sp.Symbol("M_aero") / sp.Symbol("M_inertia"), ratio, V)
    d.m_aero, d.m_inertia = m_ae, m_in
    return d


def _tidy(expr, form):
    """``form`` if it equals ``expr`` identically (a clearer layout for display), else expr."""
    return form if sp.simplify(expr - form) == 0 else expr


def moment_ratio_consistent(family: str) -> sp.Expr:
    r"""The self-consistent :math:`M_{\text{aero}}/M_{\text{inertia}}` of
    :func:`derive_moment_ratio_consistent`."""
    return derive_moment_ratio_consistent(family).result


def moment_ratio_uniform_paper_closure() -> sp.Expr:
    r"""The paper's closure (:math:`V = V_g` and :math:`a = g`) applied to the uniform control:
    1/2."""
    p = rho * V_g**2 / 2
    ratio = p / (rho_s * (n + 1) * h_f * (a + g))
    return sp.simplify(ratio.subs(V_g, velocity_scale().subs(h, (n + 1) * h_f)).subs(a, g))


@functools.cache
def derive_divergence_threshold(family: str, stiffness_factor=1) -> Derivation:
    r"""Buckling number :math:`N_b = \ell (\rho_s h_f W \Omega^2 / B)^{1/4}` at which the hinge
    model of ``family`` diverges :math:`(K = I_x \Omega^2)`, with :math:`\ell = \hat L`.

    The net stiffness of a pane spinning at :math:`\Omega` is :math:`K - I_x \Omega^2` (the
    centrifugal moment :math:`I_x \Omega^2 \sin(\gamma) \cos(\gamma)` of the hinge equation), so the
    pane folds at :math:`\Omega^2 = K / I_x`. With
    K = ``stiffness_factor`` :math:`\times 4 E J / \hat L` and :math:`I_x` of the pane about its
    hinge (one sheet of the sheet density :math:`\rho_s`; for
    a flexible base the rigid parts it carries as well), the threshold is a pure number:
    :math:`12^{1/4} = 1.861` for flexible tips (a clamped-free part; the continuous cantilever's own
    value is 1.875) and a falling function of :math:`\lambda` for a flexible base, far below the
    free-free 4.730 that the paper uses.
    """
    if family not in ("flexible_tips", "flexible_base"):
        raise ValueError(f"family = {family!r}; the allowed values are flexible_tips, "
                         "flexible_base")
    d = Derivation(f"Divergence threshold of the hinge model, hinge on the spin axis, {family}",
                   "divergence-" + family.removeprefix("flexible_"))
    d.context(
        "Body frame of the wing spinning steadily at $\\Omega$ about its spanwise axis; "
        "moments about the pane's hinge. **The hinge is taken to sit on the spin axis** (the "
        "centrifugal moment $I_x \\Omega^2 \\sin\\gamma\\cos\\gamma$ of the hinge equation "
        "with $I_x$ about the hinge), as in a hinge fixed to an infinitely heavy body.",
        ["steady spin $\\Omega$, no aerodynamic moment on the pane",
         "small deflection: $\\sin\\gamma\\cos\\gamma \\approx \\gamma$",
         "a rigid pane on a linear spring $K = 4 E J/\\hat{L}$ (the uniform-load "
         "equivalence), $J = W h_f^3/12$; tips: $\\hat{L} = L_f/2$; base: $\\hat{L} = L_f$",
         "the buckling number is formed with $\\ell = \\hat{L}$"],
        "A wing is a free body: its spin axis passes through its centre of mass $G$, which "
        "moves off the hinge line as the panes deflect. These forms hold only for the "
        "hinge-on-axis reading; the free-body thresholds below replace $I_x$ by "
        "$I_x - 2 S^2/m$.")
    sigma = rho_s * h_f
    if family == "flexible_tips":
        ell = L_f / 2
        I_x = sigma * W * ell**3 / 3
    else:
        ell = L_f
        I_x = sigma * W * (L**3 + (n / lam) * (L**3 - L_f**3)) / 24
    k = stiffness_factor * 4 * E * (W * h_f**3 / 12) / ell
    om2 = d.step("the pane folds when its centrifugal stiffness reaches the spring's, {}",
                 Omega**2, sp.simplify(k / I_x),
                 sp.Eq(sp.Symbol("I_x") * Omega**2, K, evaluate=False))
    nb4 = (ell**4 * rho_s * h_f * W * Omega**2 / (E * W * h_f**3 / 12)).subs(Omega**2, om2)
    nb4 = sp.simplify(nb4)
    if family == "flexible_base":
        nb4 = sp.simplify(nb4.subs(L_f, (1 - lam) * L))
        nice = (96 * stiffness_factor * (1 - lam)**3
                / (1 + (n / lam) * (1 - (1 - lam)**3)))
        nb4 = _tidy(nb4, nice)
    d.result = d.step("buckling number at that rate", sp.Symbol("N_c"), sp.root(nb4, 4))
    return d


# --- centre-of-mass-consistent thresholds (issue 22): a free body and a heavy rigid end -----
def _pane(family: str):
    r"""[(s0, s1, areal density)] of one moving pane, s from its hinge, and its spring length
    :math:`\hat L` (tips: :math:`L_f/2`; base: the paper's :math:`L_f`), with
    :math:`L_f = (1 - \lambda) L` and the rigid parts :math:`h_r = h_f (1 + n/\lambda)` thick (Eq.
    eq-h-r)."""
    sigma = rho_s * h_f
    if family == "flexible_tips":
        return [(0, L_f / 2, sigma)], L_f / 2
    if family == "flexible_base":
        return [(0, L_f / 2, sigma), (L_f / 2, L / 2, sigma * (1 + n / lam))], L_f
    raise ValueError(f"family = {family!r}; the allowed values are flexible_tips, flexible_base")


def _nb4(ell, om2):
    r""":math:`N^4 = \ell^4 \rho_s h_f W \Omega^2 / B_f` at :math:`\Omega^2` = ``om2``, in
    :math:`\lambda` (:math:`L_f = (1 - \lambda) L`)."""
    return sp.simplify(sp.simplify(ell**4 * rho_s * h_f * W * om2 / (E * W * h_f**3 / 12))
                       .subs(L_f, (1 - lam) * L))


@functools.cache
def derive_divergence_threshold_free(family: str) -> Derivation:
    r"""Divergence threshold of the hinge model for a free body: the spin axis through G.

    Both moving panes deflect by :math:`\gamma` (the symmetric mode). A pane point at distance s
    from its hinge sits :math:`s \sin(\gamma)` above the hinge line, and the centre of mass G of the
    whole wing (mass :math:`m = \rho_s (n+1) h_f L W`) :math:`z_G = 2 S \sin(\gamma)/m` above it,
    :math:`S = \int s dm` of one pane. A free body spins about the axis through G, so the
    centrifugal load per unit mass is :math:`\Omega^2 (s \sin(\gamma) - z_G)` and its moment about
    the hinge is

        :math:`M_{\text{centrif}} = \Omega^2 \sin(\gamma) \cos(\gamma) (I_x - 2 S^2/m)`,

    the destabilising inertia of the book's :math:`H_G` (:math:`2 I_x - 4 S^2/m` for the two panes).
    With the spring :math:`K = 4 E J/\hat L` the pane folds at :math:`\Omega^2 = K/(I_x - 2 S^2/m)`.
    As :math:`m \to \infty` (a hinge on an infinitely heavy body, on the spin axis) this is
    :func:`derive_divergence_threshold`; for a flexible base (no mass off the panes) :math:`I_x` -
    :math:`2 S^2/m` is each half's moment of inertia about its own centre of mass.
    """
    layout, ell = _pane(family)
    tag = family.removeprefix("flexible_")
    d = Derivation(f"Divergence threshold of the hinge model, free body, {family}",
                   f"divergence-free-{tag}")
    d.context(
        "Body frame of the wing spinning steadily at $\\Omega$ about the spanwise axis "
        "**through its centre of mass $G$** (a free body); $s$ along the pane from its hinge, "
        "heights normal to the middle pane measured from the hinge line; moments about the "
        "pane's hinge.",
        ["both panes deflect by the same $\\gamma$ (the symmetric mode; the antisymmetric one "
         "moves $G$ sideways, not up)",
         "steady spin, no aerodynamic moment on the pane, rigid panes",
         "the spring $K = 4 E J/\\hat{L}$ of the uniform-load equivalence, $J = W h_f^3/12$; "
         "tips $\\hat{L} = L_f/2$, base $\\hat{L} = L_f$",
         "the moment is exact in $\\gamma$; the threshold linearises "
         "$\\sin\\gamma\\cos\\gamma \\approx \\gamma$",
         "all wings weigh $m = \\rho_s (n+1) h_f L W$ (rigid parts "
         "$h_r = h_f (1 + n/\\lambda)$ thick)"],
        "Onset of the static fold (divergence) of a freely tumbling wing in the hinge model; "
        "the heavy-end form below replaces the rigid pane and its spring by a bending sheet.")
    sig_s = sum(sig * sp.integrate(W * s, (s, s0, s1)) for s0, s1, sig in layout)
    sig_i = sum(sig * sp.integrate(W * s**2, (s, s0, s1)) for s0, s1, sig in layout)
    S_h, I_x_, z_G, m_ = (sp.Symbol(x) for x in ("S_h", "I_x", "z_G", "m"))
    d.step("first moment of one pane about its hinge, {}", S_h, sp.factor(sig_s),
           sp.Eq(S_h, sp.Integral(s, (sp.Symbol("m"),)), evaluate=False))
    d.step("its moment of inertia about the hinge", I_x_, sp.factor(sig_i))
    zg = d.step("height of the centre of mass above the hinge line (two panes, mass {})", z_G,
                2 * S_h * sp.sin(gamma) / m_,
                sp.Eq(m_, rho_s * (n + 1) * h_f * L * W, evaluate=False))
    # the centrifugal moment about the hinge, integrated over the pane: spin axis through G
    dens = Omega**2 * (s * sp.sin(gamma) - zg) * s * sp.cos(gamma)
    moment = sum(sig * W * sp.integrate(dens, (s, s0, s1)) for s0, s1, sig in layout)
    moment = sp.expand(moment.subs({sp.Symbol("S_h"): sig_s}))
    collected = Omega**2 * sp.sin(gamma) * sp.cos(gamma) * (I_x_ - 2 * S_h**2 / m_)
    check = collected.subs({I_x_: sig_i, S_h: sig_s})
    if sp.simplify(moment - check) != 0:  # the sorting below must be an identity
        raise ArithmeticError("the free-body centrifugal moment did not sort into "
                              "Omega^2 sin(gamma) cos(gamma) (I_x - 2 S^2/m)")
    d.step("centrifugal moment about the hinge, {} per unit mass", sp.Symbol("M_centrif"),
           collected, Omega**2 * (s * sp.sin(gamma) - z_G))
    mass = rho_s * (n + 1) * h_f * L * W
    i_eff = sp.simplify((sig_i - 2 * sig_s**2 / mass).subs(L_f, (1 - lam) * L))
    if family == "flexible_tips":
        i_eff = _tidy(i_eff, rho_s * h_f * W * L**3 * (1 - lam) ** 3 * (3 * lam + 4 * n + 1)
                      / (96 * (n + 1)))
    d.step("destabilising inertia, with {}", sp.Symbol("I_eff"), i_eff,
           sp.Eq(L_f, (1 - lam) * L, evaluate=False), label=f"inertia-free-{tag}")
    k = 4 * E * (W * h_f**3 / 12) / ell
    om2 = sp.simplify(k.subs(L_f, (1 - lam) * L) / i_eff)
    d.step("the pane folds when {}", Omega**2, sp.factor(om2),
           sp.Eq(K, sp.Symbol("I_eff") * Omega**2, evaluate=False))
    nb4 = _nb4(ell, om2)
    nb4 = sp.factor(nb4)
    if family == "flexible_base":
        denominator = n**2 * lam**2 + 4 * n * lam**2 - 6 * n * lam + 4 * n + 1
        nb4 = _tidy(nb4, sp.Mul(384, n + 1, (1 - lam) ** 3, sp.Pow(denominator, -1),
                                evaluate=False))
    d.result = sp.root(nb4, 4)
    d.step("buckling number at that rate", sp.Symbol("N_c^G") ** 4, nb4)
    return d


@functools.cache
def derive_end_load_stiffness() -> Derivation:
    r"""The spring of a hinged rigid pane equivalent to a sheet that carries a heavy rigid end.

    A sheet of length :math:`\ell` clamped at its root (for a flexible base: the half-sheet
    :math:`L_f/2`, clamped at midspan by symmetry) carries a rigid end whose load (weight, inertia,
    pressure) has the resultant :math:`V_e` at a distance :math:`a_r` beyond the joint: end shear
    :math:`V_e` and end moment :math:`M_e = V_e a_r`. Equating the deflection of the load point with
    that of a rigid pane on a hinge at the root (the same compliance seen by the load, hence the
    same strain energy) gives

        :math:`K_e = E J (\ell + a_r)^2 / (\ell^3/3 + a_r \ell^2 + a_r^2 \ell)`,

    :math:`3 E J/\ell` for a load at the joint :math:`(a_r = 0)` and :math:`E J/\ell` for a pure end
    moment :math:`(a_r \to \infty)`.
    """
    d = Derivation("Equivalent hinge stiffness under an end load", "hinge-stiffness-end-load")
    d.context(
        "Body frame of the wing; $x$ along the sheet from its root (the hinge), deflection "
        "$w(x)$ normal to it; for a flexible base the root is midspan and $\\ell = L_f/2$.",
        ["linear Euler-Bernoulli bending, small deflection, $J = W h_f^3/12$",
         "heavy rigid end: the sheet's own load is neglected beside the end's (the rigid parts "
         "carry $1 + n/\\lambda \\ge n + 1$ times the sheet's mass per length)",
         "the end's load acts as a resultant $V_e$ at $a_r$ beyond the joint: end shear $V_e$, "
         "end moment $M_e = V_e a_r$",
         "equivalence: the load point deflects as much on the hinged pane as on the sheet"],
        "Small deflection, a static (or slowly varying) end load; a load case whose "
        "resultant vanishes (a pure couple) is the limit $a_r \\to \\infty$.")
    x, V_e, M_e, a_r, ell_ = sp.symbols("x V_e M_e a_r ell", positive=True)
    w = sp.Function("w")
    EJ = E * J
    sol = sp.dsolve(sp.Eq(EJ * w(x).diff(x, 2), M_e + V_e * (ell_ - x)), w(x),
                    ics={w(0): 0, w(x).diff(x).subs(x, 0): 0}).rhs
    delta = sp.factor(sol.subs(x, ell_))
    phi = sp.factor(sol.diff(x).subs(x, ell_))
    sd, sp_ = sp.Symbol("delta"), sp.Symbol("phi")
    d.step("deflection of the joint, from {} with {}", sd, sp.expand(delta),
           sp.Eq(E * J * sp.Symbol("w''"), M_e + V_e * (ell_ - x), evaluate=False),
           sp.Eq(sp.Symbol("w(0)"), 0, evaluate=False))
    d.step("slope at the joint", sp_, sp.expand(phi))
    zeta_sheet = sp.expand((delta + a_r * phi).subs(M_e, V_e * a_r))
    d.step("the load point deflects by, with {}", zeta, sp.factor(zeta_sheet),
           sp.Eq(M_e, V_e * a_r, evaluate=False))
    k_e = sp.symbols("K_e", positive=True)
    zeta_hinge = V_e * (ell_ + a_r) ** 2 / k_e
    d.step("on the hinged pane, {}, it deflects by", zeta, zeta_hinge,
           sp.Eq(k_e * gamma, V_e * (ell_ + a_r), evaluate=False))
    sol_k = sp.solve(sp.Eq(zeta_sheet, zeta_hinge), k_e)[0]
    d.result = d.step("equal load-point deflections give", k_e, sp.factor(sol_k))
    return d


@functools.cache
def derive_end_load_stiffness_base() -> Derivation:
    r""":func:`derive_end_load_stiffness` for a flexible base under a uniform load on its rigid
    ends (:math:`\ell = L_f/2`, the end's resultant at :math:`a_r = L_r/4` beyond the joint):

        :math:`K_e = 6 E J (2 - \lambda)^2 / (L_f (\lambda^2 - 2 \lambda + 4))`,

    :math:`6 E J/L_f` as :math:`\lambda \to 0`, :math:`2 E J/L_f` as :math:`\lambda \to 1`; the
    paper's :math:`4 E J/L_f` lies between.
    """
    d = Derivation("Equivalent hinge stiffness of a flexible base under its rigid ends' load",
                   "hinge-stiffness-base-end-load")
    d.context(
        "As the end-load stiffness; the root at midspan, one half of the base.",
        ["the assumptions of the end-load stiffness",
         "a uniform load per unit span on each rigid end (its weight, its inertia $a + g$ and a "
         "uniform pressure all are), so its resultant acts at the end's middle, "
         "$a_r = L_r/4$ beyond the joint",
         "the half-sheet of length $\\ell = L_f/2$ is clamped at midspan by symmetry"],
        "The static load of the horizontal instant; under the spin the centrifugal load of a "
        "free body is a pure couple (the heavy-end threshold).")
    x, a_r, ell_ = sp.symbols("x a_r ell", positive=True)
    general = derive_end_load_stiffness().result
    sub = {ell_: (1 - lam) * L / 2, a_r: lam * L / 4}
    k = sp.simplify(general.subs(sub))
    nice = 6 * E * J * (2 - lam) ** 2 / ((1 - lam) * L * (lam**2 - 2 * lam + 4))
    d.result = d.step("with {} and {}", sp.Symbol("K_e"), _tidy(k, nice),
                      sp.Eq(ell_, L_f / 2, evaluate=False),
                      sp.Eq(a_r, L_r / 4, evaluate=False))
    return d


@functools.cache
def derive_divergence_threshold_end_load() -> Derivation:
    r"""Divergence of a free flexible base whose sheet carries heavy rigid ends.

    With the sheet's mass neglected beside the ends', G lies at the height of the ends' own
    centres of mass, so a free body's centrifugal load on each end (per unit mass
    :math:`\Omega^2 (z - z_G)`, z linear along the tilted end) is a pure couple
    :math:`\Omega^2 I_G \phi`, :math:`I_G` the end's moment of inertia about its own centre; the
    joint carries no shear. The sheet's end then turns by :math:`\phi = M_e \ell/(E J)`, so the end
    folds at :math:`\Omega^2 = E J/(\ell I_G)`, with :math:`\ell = L_f/2` and
    :math:`I_G = m_r (L_r/2)^2/12`, :math:`m_r = \rho_s h_f (1 + n/\lambda) W L_r/2`. In the book's
    buckling number (formed with :math:`\ell = L_f`) that is
    :math:`N^4 = 192 (1 - \lambda)^3/(\lambda^2 (\lambda + n))`.
    """
    d = Derivation("Divergence threshold of a free flexible base with heavy rigid ends",
                   "divergence-free-base-end-load")
    d.context(
        "Body frame of the wing spinning steadily at $\\Omega$ about the spanwise axis "
        "**through its centre of mass $G$**; one half: the sheet of length $\\ell = L_f/2$ "
        "from midspan and a rigid end of length $L_r/2$ (mass $m_r$) at its tip; moments about "
        "the end's centre.",
        ["a bending sheet (linear Euler-Bernoulli, $J = W h_f^3/12$) in place of the hinged "
         "pane and its spring",
         "heavy rigid ends: the sheet's mass is neglected, so $G$ lies at the height of the "
         "ends' centres of mass",
         "the symmetric mode; steady spin, no aerodynamic load; small tilt "
         "$\\varphi$ of the end"],
        "Fold onset of a free body in the heavy-end limit (large $n/\\lambda$); it needs a "
        "rigid end long enough to carry most of the half's mass, so it fails as "
        "$\\lambda \\to 0$, where the threshold grows without bound.")
    r, z0, phi_ = sp.symbols("r z_0 phi", real=True)
    m_r, I_G = sp.symbols("m_r I_G", positive=True)
    half = L_r / 2
    mu = m_r / half  # mass per unit length of the end
    # the end: r in (-half/2, half/2) about its own centre, at height z0 + r phi (small tilt)
    z = z0 + r * phi_
    force = sp.simplify(sp.integrate(mu * Omega**2 * (z - z0), (r, -half / 2, half / 2)))
    couple = sp.simplify(sp.integrate(mu * Omega**2 * (z - z0) * r, (r, -half / 2, half / 2)))
    if force != 0:
        raise ArithmeticError("the centrifugal load on a heavy end about G should have no "
                              "resultant")
    ig = sp.simplify(sp.integrate(mu * r**2, (r, -half / 2, half / 2)))
    d.step("the end's moment of inertia about its own centre", I_G, ig)
    d.step("centrifugal load on the end, with {} (no shear: its resultant is {})",
           sp.Symbol("M_e"), couple.subs(ig, I_G) if couple.has(m_r) else couple,
           sp.Eq(sp.Symbol("z_G"), z0, evaluate=False), force)
    d.step("pure end moment on the sheet, {}: the end turns by", sp.Symbol("phi"),
           sp.Symbol("M_e") * sp.Symbol("ell") / (E * J), sp.Eq(sp.Symbol("V_e"), 0,
                                                                evaluate=False))
    om2 = E * J / (sp.Symbol("ell") * I_G)
    d.step("the end folds when {}", Omega**2, om2,
           sp.Eq(Omega**2 * I_G, E * J / sp.Symbol("ell"), evaluate=False))
    sub = {sp.Symbol("ell"): L_f / 2, J: W * h_f**3 / 12,
           I_G: ig.subs(m_r, rho_s * h_f * (1 + n / lam) * W * L_r / 2)}
    om2_v = sp.simplify(om2.subs(sub).subs(L_r, lam * L))
    nb4 = _nb4(L_f, om2_v)
    nice = 192 * (1 - lam) ** 3 / (lam**2 * (lam + n))
    d.result = sp.root(_tidy(nb4, nice), 4)
    d.step("buckling number at that rate, with {} and {}", sp.Symbol("N_c^e") ** 4,
                      _tidy(nb4, nice),
                      sp.Eq(sp.Symbol("ell"), L_f / 2, evaluate=False),
                      sp.Eq(m_r, rho_s * h_f * (1 + n / lam) * W * L_r / 2, evaluate=False))
    return d


def divergence_threshold_free(family: str, lam_value: float, paper: Paper = PAPER) -> float:
    r""":math:`N_c^G` of :func:`derive_divergence_threshold_free` at :math:`L_r/L` = lam_value."""
    return evaluate(derive_divergence_threshold_free(family).result, paper,
                    **{"lambda": lam_value})


def fold_range(threshold, Omega: float, paper: Paper = PAPER, family: str = "flexible_base"):
    r"""(lowest, highest) :math:`L_r/L` in (0, 1) at which the buckling number at ``Omega`` (formed
    with the design's :math:`\hat L`) exceeds ``threshold(lambda)``, or None when no ratio folds.
    The edges are found by bisection between the points of a grid of 0.01."""
    from flexwing.paper import designs

    nb = buckling_number()

    def excess(x):
        w = designs.FACTORIES[family](x, paper)
        return evaluate(nb, paper, Omega=Omega, ell=w.L_hat) - threshold(x)

    grid = [k / 100 for k in range(1, 100)]
    folds = [x for x in grid if excess(x) > 0]
    if not folds:
        return None

    def edge(inside, outside):
        if outside <= 0 or outside >= 1:
            return inside
        return float(brentq(excess, min(inside, outside), max(inside, outside), xtol=1e-10))

    return edge(folds[0], folds[0] - 0.01), edge(folds[-1], folds[-1] + 0.01)


def end_load_stiffness_matches_paper() -> float:
    r"""The :math:`L_r/L` at which the flexible base's end-load spring equals the paper's
    :math:`4 E J/L_f`."""
    expr = derive_end_load_stiffness_base().result / (4 * E * J / ((1 - lam) * L))
    roots = [r for r in sp.solve(sp.Eq(sp.simplify(expr), 1), lam) if r.is_real and 0 < r < 1]
    if len(roots) != 1:
        raise ArithmeticError(f"expected one root in (0, 1), found {roots}")
    return float(roots[0])


def divergence_threshold_end_load(lam_value: float, paper: Paper = PAPER) -> float:
    r""":math:`N_c^e` of :func:`derive_divergence_threshold_end_load` at :math:`L_r/L` =
    lam_value."""
    return evaluate(derive_divergence_threshold_end_load().result, paper,
                    **{"lambda": lam_value})


def divergence_threshold(family: str, lam_value: float | None = None,
                         stiffness_factor: float = 1, paper: Paper = PAPER) -> float:
    r""":math:`N_c` of :func:`derive_divergence_threshold` as a number (lam_value for a flexible
    base)."""
    expr = derive_divergence_threshold(family, stiffness_factor).result
    extra = {} if lam_value is None else {"lambda": lam_value}
    return evaluate(expr, paper, **extra)


#: Normal added mass of a flat plate of chord W and span L (potential flow, per unit span
#: :math:`\rho \pi W^2 / 4`), and the rotary added inertia about mid-chord (per unit span
#: :math:`\rho \pi W^4 / 128`) in units of :math:`\rho L W^4`; neither is in the paper's model nor
#: in flexwing's.
ADDED_MASS_NORMAL = rho * sp.pi * W**2 * L / 4
ADDED_INERTIA_STAR = sp.pi / 128

C_D_sym = sp.Symbol("C_D", positive=True)


def broadside_speed(C_D=C_D_sym) -> sp.Expr:
    r"""Terminal speed of a plate falling broadside with drag coefficient :math:`C_D`: weight =
    :math:`C_D \rho V^2/2 L W`. :math:`V_g` is this speed at :math:`C_D = 1`, the pressure
    coefficient it assumes."""
    return sp.sqrt(2 * rho_s * g * h / (C_D * rho))
