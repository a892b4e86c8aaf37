r"""Scaling laws of the paper, derived with sympy from the assumptions it states.

Each ``derive_*`` function starts from the physical statement (a force balance, a distributed
load, a definition) and returns a :class:`Derivation`: the ordered steps as sympy equations and
the final result. Nothing here types a result in; the printed forms the paper gives are kept
separately in ``PRINTED`` so that the book can show both and the claims registry can compare
them. Numbers come out only through :func:`evaluate`, which lambdifies with a
``{Symbol: value}`` map built from :data:`flexwing.paper.constants.PAPER`.

Assumptions (as the paper states them):

* velocity scale: the weight of a plate of thickness h is held by a pressure rho V^2/2 on
  its planform, so  V_g = sqrt(2 rho_s g h / rho)  (Experimental Design);
* bending: at the horizontal instant the pressure rho V_g^2 / 2 acts upward, uniformly over the
  span, and weight plus inertia rho_s t (a + g) per unit area act downward, with a ~ g
  (supplement, "Scaling analysis: spanwise non-uniform wings"); moments are taken about the
  hinge of the flexible part;
* buckling: the ratio of centrifugal to elastic force on a flexible part of length l spinning
  at Omega, F_c / F_e = (rho_s h_f W l Omega^2 l) / (B / l^2); its fourth root equals the
  free-free beam eigenvalue beta_1 l = 4.730 when Omega reaches the first bending frequency;
* transient: (linear) a lift rho L W V_g^2 / 2 turns the path by Delta beta on a circle of
  radius m V_g^2 / F_L at speed V_g; (angular) a lift torque W F_L spins the wing up to the
  terminal tumbling rate Omega = 2 pi St V_g / W (supplement, chordwise scaling analysis).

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

    def step(self, text: str, lhs, rhs, *given):
        """Append a step; ``text`` is words with a ``{}`` for each of ``given`` (sympy)."""
        self.steps.append((notation.phrase(text, *given), sp.Eq(lhs, rhs, evaluate=False)))
        return rhs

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
    """V_g from weight = pressure rho V^2/2 times the planform."""
    d = Derivation("Velocity scale", "vg")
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
    """Cy = (pressure force on a flexible part L_f/2) x (its length)^2 / B."""
    d = Derivation("Cauchy number", "cy-derived")
    ell = L_f / 2
    force = d.step("pressure force on a flexible part of length {}",
                   sp.Symbol("F_p"), rho * V_g**2 / 2 * W * ell, ell)
    cy = d.step("ratio to the elastic force {}", sp.Symbol("Cy"),
                sp.simplify(force * ell**2 / B), B / ell**2)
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
    """M_aero / M_inertia about the hinge of the flexible part, at the horizontal instant.

    family : "flexible_tips" (one tip of length L_f/2, about its hinge at L_r/2) or
    "flexible_base" (one half-wing of length L/2, about midspan).
    """
    if family not in ("flexible_tips", "flexible_base"):
        raise ValueError(f"family = {family!r}; the allowed values are flexible_tips, "
                         "flexible_base")
    d = Derivation(f"Bending moment ratio, {family}",
                   "moment-ratio-" + family.removeprefix("flexible_"))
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
    m_aero = d.step("moment of the uniform pressure {} about the hinge",
                    sp.Symbol("M_aero"), sp.integrate(p * W * s, (s, 0, span)), p)
    m_in = d.step("moment of weight and inertia, {} per unit area",
                  sp.Symbol("M_inertia"), sp.factor(sp.simplify(m_in)),
                  rho_s * sp.Symbol("t") * (a + g))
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
    """(printed expression) / (derived expression), simplified.

    Both sides are written with V_g = sqrt(2 rho_s g (n+1) h_f / rho) and h = (n+1) h_f (and
    a = g when ``a_equals_g``). If the ratio is a pure number it is returned; otherwise (the
    two differ by a dimensional factor) it is evaluated at the paper's numbers and ``point``.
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
    """The flexion ratio lambda at which a flexible base's M_aero/M_inertia reaches 1 (a = g)."""
    d = Derivation("Flexion ratio of the bending flip", "bending-flip")
    r = d.step("the flexible base's moment ratio with {}",
               sp.Symbol("M_aero") / sp.Symbol("M_inertia"),
               moment_ratio("flexible_base").subs(a, g), sp.Eq(a, g, evaluate=False))
    d.result = d.step("it reaches 1 at", sp.Symbol("lambda_flip"), sp.solve(sp.Eq(r, 1), lam)[0])
    return d


def bending_flip_ratio() -> sp.Expr:
    """The lambda at which M_aero/M_inertia = 1 for a flexible base (with a = g)."""
    return derive_bending_flip().result


# --- buckling -------------------------------------------------------------------------------
@functools.cache
def derive_buckling_number() -> Derivation:
    """(F_centrifugal / F_elastic)^(1/4) for a flexible part of length ell."""
    d = Derivation("Buckling number", "buckling")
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
    """Time to turn the path by Delta beta under the lift alone."""
    d = Derivation("Linear-momentum time scale", "tau-linear")
    fl = d.step("lift at the velocity scale", F_L, rho * L * W * V_g**2 / 2)
    radius = d.step("radius of the turn, {}, with {}", R,
                    sp.simplify((rho_s * h * L * W) * V_g**2 / fl),
                    m * V_g**2 / F_L, sp.Eq(m, rho_s * h * L * W, evaluate=False))
    arc = d.step("arc length to turn the path by {} (in radians)", l, radius * Delta_beta,
                 Delta_beta)
    vg = velocity_scale()
    d.result = d.step("travelled at the constant speed {}", tau_lin,
                      sp.simplify((arc / V_g).subs(V_g, vg)), V_g)
    return d


@functools.cache
def derive_tau_angular() -> Derivation:
    """Time to spin up to Omega = 2 pi St V_g / W under a lift torque W F_L."""
    d = Derivation("Angular-momentum time scale", "tau-angular")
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
    """I* at which tau_linear = tau_angular."""
    d = Derivation("Crossover of the two time scales", "transition")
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
    z_beam = d.step("tip deflection of a cantilever of length {} under a uniform load {}", zeta,
                    q * L_hat**4 / (8 * E * J), L_hat, q)
    qs = d.step("torque balance on the hinged pane, {}", q, 2 * K * gamma / L_hat**2,
                sp.Eq(K * gamma, q * L_hat**2 / 2, evaluate=False))
    sol = sp.solve(sp.Eq(z_beam.subs(q, qs), L_hat * gamma), K)[0]
    d.result = d.step("equal tip deflections, {} (small {}), give", K, sol,
                      sp.Eq(zeta, L_hat * gamma, evaluate=False), gamma)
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

#: Which printed expressions take Delta beta in degrees (the rest use radians).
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
    """A printed expression's value, with Delta beta in the unit the paper uses for it."""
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
    r"""M_aero/M_inertia with the wing's acceleration taken from its own force balance.

    The paper's closure takes the wing's deceleration a ~ g while its pressure is
    rho V_g^2/2, the pressure that *balances* the weight (a = 0). Here the pressure is
    p = rho V^2/2 at any speed V, and the upward acceleration of the whole wing at the
    horizontal instant follows from Newton's law on the wing of mass m = rho_s h L W,

        a = (p L W - m g) / m,

    so that the inertial load rho_s t (a + g) = t p / h per unit area. The ratio then no longer
    depends on V: n + 1 = 3 for flexible tips, (n + 1)/(1 + n (2 - lambda)) = 3/(5 - 2 lambda)
    for a flexible base, and exactly 1 for the uniform control (a uniform plate under the load
    that accelerates it is not bent), where the paper's closure (a = g) would give 1/2.
    """
    if family not in CONSISTENT_FAMILIES:
        raise ValueError(f"family = {family!r}; the allowed values are {CONSISTENT_FAMILIES}")
    d = Derivation(f"Self-consistent bending moment ratio, {family}",
                   "moment-ratio-consistent-" + family.removeprefix("flexible_"))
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
    """The self-consistent M_aero/M_inertia of :func:`derive_moment_ratio_consistent`."""
    return derive_moment_ratio_consistent(family).result


def moment_ratio_uniform_paper_closure() -> sp.Expr:
    """The paper's closure (V = V_g and a = g) applied to the uniform control: 1/2."""
    p = rho * V_g**2 / 2
    ratio = p / (rho_s * (n + 1) * h_f * (a + g))
    return sp.simplify(ratio.subs(V_g, velocity_scale().subs(h, (n + 1) * h_f)).subs(a, g))


@functools.cache
def derive_divergence_threshold(family: str, stiffness_factor=1) -> Derivation:
    r"""Buckling number N_b = ell (rho_s h_f W Omega^2 / B)^(1/4) at which the hinge model of
    ``family`` diverges (K = I_x Omega^2), with ell = Lhat.

    The net stiffness of a pane spinning at Omega is K - I_x Omega^2 (the centrifugal moment
    I_x Omega^2 sin(gamma) cos(gamma) of the hinge equation), so the pane folds at
    Omega^2 = K / I_x. With K = stiffness_factor * 4 E J / Lhat and I_x of the pane about its
    hinge (one sheet of the sheet density rho_s; for a flexible base the rigid parts it carries
    as well), the threshold is a pure number: 12^(1/4) = 1.861 for flexible tips (a clamped-free
    part; the continuous cantilever's own value is 1.875) and a falling function of lambda for
    a flexible base, far below the free-free 4.730 that the paper uses.
    """
    if family not in ("flexible_tips", "flexible_base"):
        raise ValueError(f"family = {family!r}; the allowed values are flexible_tips, "
                         "flexible_base")
    d = Derivation(f"Divergence threshold of the hinge model, {family}",
                   "divergence-" + family.removeprefix("flexible_"))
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


def divergence_threshold(family: str, lam_value: float | None = None,
                         stiffness_factor: float = 1, paper: Paper = PAPER) -> float:
    """N_c of :func:`derive_divergence_threshold` as a number (lam_value for a flexible base)."""
    expr = derive_divergence_threshold(family, stiffness_factor).result
    extra = {} if lam_value is None else {"lambda": lam_value}
    return evaluate(expr, paper, **extra)


#: Normal added mass of a flat plate of chord W and span L (potential flow, per unit span
#: rho pi W^2 / 4), and the rotary added inertia about mid-chord (per unit span
#: rho pi W^4 / 128) in units of rho L W^4; neither is in the paper's model nor in flexwing's.
ADDED_MASS_NORMAL = rho * sp.pi * W**2 * L / 4
ADDED_INERTIA_STAR = sp.pi / 128

C_D_sym = sp.Symbol("C_D", positive=True)


def broadside_speed(C_D=C_D_sym) -> sp.Expr:
    """Terminal speed of a plate falling broadside with drag coefficient C_D: weight =
    C_D rho V^2/2 L W. V_g is this speed at C_D = 1, the pressure coefficient it assumes."""
    return sp.sqrt(2 * rho_s * g * h / (C_D * rho))
