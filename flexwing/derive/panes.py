r"""Pane kinematics, inertias and hinge moments of the articulated models, derived with sympy.

Geometry (body frame of the middle pane: :math:`\hat x` chord, :math:`\hat y` span, :math:`\hat z`
normal; the wing tumbles about :math:`\hat y`)::

      flexible tips (hinges at y = +-L_r/2)           flexible middle (hinge at y = 0)
                        ___ gamma                                     ___ gamma
      ________________ /  s                              ____________/ s
     |_______________|/ L_f/2                           |___________|/   L/2
     -L_r/2       +L_r/2                                 y = 0

A point of the right moving pane at distance s from its hinge (at :math:`y = y_0`) and chordwise
position :math:`\xi` is

.. math::

    r = r_c + \xi \hat x + (y_0 + s \cos \gamma) \hat y + s \sin \gamma \, \hat z,

with :math:`\hat x = (\cos \theta, 0, \sin \theta)`, :math:`\hat y = (0, 1, 0)`,
:math:`\hat z = (-\sin \theta, 0, \cos \theta)` in the lab and :math:`\theta` counter-clockwise in
the (x, z) plane (as in :mod:`flexwing.models.aero`); the left pane is the mirror image. The hinge
equation is the balance of moments about the hinge axis (through :math:`r_c + y_0 \hat y`, along
:math:`\hat x`) of the pane's weight and inertia (d'Alembert),

.. math::

    \int [(r - r_P) \times (g - r'')] \cdot \hat x \, dm
    + M_\text{aero} - K \gamma - k_s \gamma' = 0
    \quad \text{(over the pane)}

which :func:`derive_hinge_equation` integrates over the pane's mass layout (one sheet over the
flexible part; for the flexible middle, :math:`h_r = h_f (1 + n/\lambda)` over the rigid outer part)
and sorts into the paper's terms::

    I_x gamma''  =  M_aero + M_inertia + M_centrif - K gamma - k_s gamma'
    M_inertia    = -S cos(gamma) (g cos(theta) + a . z_hat)        S = integral s dm
    M_centrif    =  I_x thetadot^2 sin(gamma) cos(gamma)           I_x = integral s^2 dm

where a is the acceleration of the wing's centre. The aerodynamic moment is
:math:`M_{\text{aero}}` = integral :math:`s f_n ds`, :math:`f_n` the blade-element force density
normal to the pane.

The paper prints the same structure with three differences, registered as claims: its
M_inertia uses :math:`\dot v_r \cdot e_z` (the lab vertical) where the derivation gives the body
normal :math:`\hat z`, and omits :math:`\cos(\gamma)`; its flexible-middle M_centrif has a mass
factor :math:`\lambda(5 \lambda - 3) + 1` where the derivation (and its own :math:`I_x`) gives
:math:`7 - 6 \lambda + 2 \lambda^2`; and its relative wind omits the chordwise velocity
:math:`-\dot\theta s \sin(\gamma)` of a raised pane.
"""

from __future__ import annotations

import functools

import sympy as sp

from flexwing.base import notation
from flexwing.base.cache import persistent
from flexwing.paper.constants import PAPER

t = sp.Symbol("t")
xi, s, y0, W, g = sp.symbols("xi s y_0 W g", real=True)
sigma, n, lam, L, L_f = sp.symbols("sigma n lambda L L_f", positive=True)
# state symbols replacing the time functions after differentiation
ax, az, thd, thdd, ga, gad, gadd, th = sp.symbols(
    "a_x a_z thetadot thetaddot gamma gammadot gammaddot theta", real=True)

FAMILIES = ("flexible_tips", "flexible_base")


def _pane_layout(family: str):
    r"""[:math:`(s_\text{start}, s_\text{end},` areal density)] of one moving pane, s from its
    hinge."""
    if family == "flexible_tips":
        return [(0, L_f / 2, sigma)]
    if family == "flexible_base":
        return [(0, L_f / 2, sigma), (L_f / 2, L / 2, sigma * (1 + n / lam))]
    raise ValueError(f"family = {family!r}; the allowed values are {FAMILIES}")


def kinematics():
    """Position of a pane point in the lab, as sympy expressions of time functions."""
    x, z, theta, gamma = (sp.Function(name)(t) for name in ("x", "z", "theta", "gamma"))
    xh = sp.Matrix([sp.cos(theta), 0, sp.sin(theta)])
    yh = sp.Matrix([0, 1, 0])
    zh = sp.Matrix([-sp.sin(theta), 0, sp.cos(theta)])
    r_c = sp.Matrix([x, 0, z])
    r = r_c + xi * xh + (y0 + s * sp.cos(gamma)) * yh + s * sp.sin(gamma) * zh
    return {"x": x, "z": z, "theta": theta, "gamma": gamma, "xh": xh, "yh": yh, "zh": zh,
            "r_c": r_c, "r": r, "P": r_c + y0 * yh}


def _to_state(expr, k):
    """Replace time derivatives by state symbols."""
    rep = {
        k["x"].diff(t, 2): ax, k["z"].diff(t, 2): az,
        k["theta"].diff(t, 2): thdd, k["gamma"].diff(t, 2): gadd,
        k["theta"].diff(t): thd, k["gamma"].diff(t): gad,
    }
    expr = expr.subs(rep)
    return expr.subs({k["theta"]: th, k["gamma"]: ga}).subs(
        {k["x"].diff(t): sp.Symbol("v_x"), k["z"].diff(t): sp.Symbol("v_z")})


@functools.cache
def section_velocity():
    r""":math:`(v \cdot \hat x, v \cdot \hat n)` of a pane point, :math:`\hat n` the pane's normal
    (derived)."""
    k = kinematics()
    v = k["r"].diff(t)
    n_hat = -sp.sin(k["gamma"]) * k["yh"] + sp.cos(k["gamma"]) * k["zh"]
    vx_b = sp.simplify(_to_state(v.dot(k["xh"]), k).subs(xi, 0))
    vn_b = sp.simplify(_to_state(v.dot(n_hat), k).subs(xi, 0))
    return vx_b, vn_b


@functools.cache
@persistent  # a few seconds of sympy, read by six chapters, the registry and the tests
def derive_hinge_equation(family: str) -> dict:
    r"""The hinge equation's inertial terms for ``family``, integrated over the pane.

    Returns :math:`I_x`, S (first moment), M_inertia, M_centrif and the remainder (what is left of
    the d'Alembert moment after those terms; zero when the sorting is complete).
    """
    k = kinematics()
    a = k["r"].diff(t, 2)
    gvec = sp.Matrix([0, 0, -g])
    density = ((k["r"] - k["P"]).cross(gvec - a)).dot(k["xh"])
    density = _to_state(sp.expand(density), k)
    total = 0
    for s0, s1, sig in _pane_layout(family):
        inner = sp.integrate(density, (xi, -W / 2, W / 2))
        total += sp.integrate(sig * inner, (s, s0, s1))
    total = sp.expand(total)
    I_x = sp.factor(sp.trigsimp(-total.coeff(gadd)))
    S = sp.factor(sum(sig * sp.integrate(W * s, (s, s0, s1))
                      for s0, s1, sig in _pane_layout(family)))
    a_zhat = -ax * sp.sin(th) + az * sp.cos(th)
    M_inertia = -S * sp.cos(ga) * (g * sp.cos(th) + a_zhat)
    M_centrif = I_x * thd**2 * sp.sin(ga) * sp.cos(ga)
    remainder = sp.simplify(total + I_x * gadd - M_inertia - M_centrif)
    return {"I_x": I_x, "S": S, "M_inertia": M_inertia, "M_centrif": M_centrif,
            "remainder": remainder, "total": total}


# The paper's printed forms (supplement, "Spanwise non-uniform wings: blade-element models"),
# with rho_s h_f written as sigma. ``a_ez`` is the printed v_r'.e_z (the lab vertical).
a_ez = sp.Symbol("a_ez", real=True)
PRINTED = {
    "flexible_tips": {
        "I_x": sigma * W * (L_f / 2) ** 3 / 3,
        "M_inertia": -sp.Rational(1, 2) * (g * sp.cos(th) + a_ez) * sigma * W * (L_f / 2) ** 2,
        "M_centrif": sp.Rational(1, 3) * sigma * W * thd**2 * sp.sin(ga) * (L_f / 2) ** 3,
    },
    "flexible_base": {
        "I_x": sigma * W / 24 * ((2 / lam + 1) * L**3 - (2 / lam) * L_f**3),
        "M_inertia": -(g * sp.cos(th) + a_ez) * sigma * W
        * (L_f**2 + (2 / lam + 1) * (L**2 - L_f**2)) / 8,
        "M_centrif": sigma * W * L**3 * thd**2 * sp.sin(ga) * (lam * (5 * lam - 3) + 1) / 24,
    },
}

#: A representative state for comparing printed and derived moments (SI, radians).
REFERENCE_STATE = {"theta": 0.6, "gamma": 0.2, "thetadot": 35.0, "a_x": 1.0, "a_z": -3.0,
                   "lambda": 0.5}


def printed_over_derived(family: str, term: str, state: dict | None = None) -> float:
    """(printed)/(derived) of a hinge term at ``REFERENCE_STATE`` (n = 2, the paper's L)."""

    st = dict(REFERENCE_STATE, **(state or {}))
    d = derive_hinge_equation(family)[term]
    p = PRINTED[family][term]
    a_vert = st["a_z"]  # the printed v_r'.e_z: the lab-vertical acceleration
    L_ = PAPER.planform.L
    vals = {th: st["theta"], ga: st["gamma"], thd: st["thetadot"], ax: st["a_x"],
            az: st["a_z"], a_ez: a_vert, lam: st["lambda"], n: PAPER.materials.n, L: L_,
            L_f: L_ * (1 - st["lambda"]), sigma: 1.0, W: PAPER.planform.W, g: PAPER.materials.g}
    return float((p.subs(vals) / d.subs(vals)).evalf())


def relative_wind_chordwise_term(state: dict | None = None) -> float:
    r"""The chordwise velocity (m/s) of a raised pane point that the printed :math:`v_r` omits, at
    :math:`s = L_f/2` of a tip pane in ``REFERENCE_STATE`` (v = 0)."""

    st = dict(REFERENCE_STATE, **(state or {}))
    vx_b, _ = section_velocity()
    L_f_val = PAPER.planform.L * (1 - st["lambda"])
    vals = {sp.Symbol("v_x"): 0.0, sp.Symbol("v_z"): 0.0, th: st["theta"], ga: st["gamma"],
            thd: st["thetadot"], gad: 0.0, s: L_f_val / 2, y0: PAPER.planform.L * st["lambda"] / 2}
    return float(vx_b.subs(vals))


@functools.cache
def _printed_centrifugal(family: str):
    """The simplified symbolic C of the printed centrifugal term of ``family``: simplified once
    per family (sympy's simplify took 10 ms, about half of a band flight of the articulated
    model, when it ran for every flight); the same expression, so the same C to the last bit."""
    return sp.simplify(PRINTED[family]["M_centrif"] / (thd**2 * sp.sin(ga)))


def printed_centrifugal_coefficient(wing) -> float:
    r"""C with the printed :math:`M_{\text{centrif}} = C \dot\theta^2 \sin(\gamma)`, for a spanwise
    design (kg m²)."""

    return _printed_centrifugal_at(wing.family, float(wing.sigma_f), float(wing.W),
                                   float(wing.L), float(wing.L_f), float(wing.ratio),
                                   float(PAPER.materials.n))


@functools.lru_cache(maxsize=4096)
def _printed_centrifugal_at(family, sigma_f, W_, L_, L_f_, ratio, n_) -> float:
    """C of ``family`` at these numbers (remembered: the band flights fly each design under
    every posterior draw, whose coefficients leave C unchanged; the same substitution, so the
    same C)."""
    vals = {sigma: sigma_f, W: W_, L: L_, L_f: L_f_, lam: ratio, n: n_}
    return float(_printed_centrifugal(family).subs(vals))


def aero_moment_ratio(family: str) -> float:
    r"""Printed aerodynamic hinge moment over the derived :math:`s f_n`, for a force density with
    both a chordwise and a normal part (a symbolic identity; 1 when they agree)."""
    f_x, f_n = sp.symbols("f_x f_n", real=True)
    xh = sp.Matrix([1, 0, 0])
    yh, zh = sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1])
    n_hat = -sp.sin(ga) * yh + sp.cos(ga) * zh
    f = f_x * xh + f_n * n_hat
    if family == "flexible_tips":  # printed: [s (cos g y + sin g z) x (f_L + f_D)] . x
        printed = (s * (sp.cos(ga) * yh + sp.sin(ga) * zh)).cross(f).dot(xh)
    elif family == "flexible_base":  # printed: s f_perp, f_perp the force normal to the pane
        printed = s * f.dot(n_hat)
    else:
        raise ValueError(f"family = {family!r}; the allowed values are {FAMILIES}")
    return float(sp.simplify(printed / (s * f_n)))


def tip_deflection_ratio(gamma: float = 0.3) -> float:
    r"""Printed :math:`\zeta = (L_f/2) \sin(\gamma)` over the height of the tip in the derived
    kinematics."""
    k = kinematics()
    tip = _to_state((k["r"] - k["r_c"]).dot(k["zh"]), k).subs({xi: 0, s: L_f / 2})
    return float(sp.simplify((L_f / 2 * sp.sin(ga)) / tip).subs(ga, gamma))


_HAT = {k: notation.Tex(rf"\hat{{\boldsymbol{{{k}}}}}") for k in "xyz"}


@functools.cache
def hinge_derivation(family: str):
    """The steps of :func:`derive_hinge_equation` as a
    :class:`~flexwing.derive.scaling.Derivation`, its three numbered results labelled
    ``hinge-i-x-<tag>``, ``hinge-m-inertia-<tag>`` and ``hinge-m-centrif-<tag>`` (tag: tips or
    base)."""
    from flexwing.derive.scaling import Derivation

    terms = derive_hinge_equation(family)
    tag = family.removeprefix("flexible_")
    X, Y, Z = _HAT["x"], _HAT["y"], _HAT["z"]
    d = Derivation(f"Hinge terms of the articulated model, {family}", f"hinge-m-centrif-{tag}")
    layout = ("one sheet, $\\sigma$ per unit area, over $0 \\le s \\le L_f/2$" if tag == "tips"
              else "one sheet over $0 \\le s \\le L_f/2$, then the rigid part, "
                   "$\\sigma (1 + n/\\lambda)$ per unit area, out to $s = L/2$")
    d.context(
        "Lab frame $(x, z)$, $z$ up, gravity $-g\\boldsymbol{e}_z$; body frame of the middle "
        "pane: $\\hat{\\boldsymbol{x}}$ chord, $\\hat{\\boldsymbol{y}}$ span, "
        "$\\hat{\\boldsymbol{z}}$ normal, pitched by $\\theta$ (the wing tumbles about "
        "$\\hat{\\boldsymbol{y}}$). **Reference point** $\\boldsymbol{r}_c$: the mid-chord point "
        "of the middle pane at midspan, on the line of the hinges (tips: the centre of the rigid "
        "middle, hinges at $y_0 = \\pm L_r/2$; base: the middle of the hinge line, $y_0 = 0$). "
        "$a_x, a_z$ are the lab components of $\\ddot{\\boldsymbol{r}}_c$, the acceleration of "
        "that point; moments are about the hinge axis through $\\boldsymbol{r}_c + y_0 "
        "\\hat{\\boldsymbol{y}}$ along $\\hat{\\boldsymbol{x}}$.",
        [f"a rigid pane turning by $\\gamma$ about its hinge; its mass layout: {layout}",
         "the middle pane rigid, the motion in the $(x, z)$ plane (no roll or yaw)",
         "no small angles: every term is exact in $\\gamma$ and $\\theta$",
         "$M_\\text{centrif}$ is the centrifugal moment of the spin about the axis through "
         "$\\boldsymbol{r}_c$: the hinge line on the spin axis"],
        "Exact for the pane's rigid-body motion when $a_x, a_z$ are the acceleration of "
        "$\\boldsymbol{r}_c$. A model that feeds them the whole wing's force over its mass "
        "(the acceleration of the centre of mass $G$), as the articulated model's `derived` "
        "variant does, puts the hinge on the spin axis through $G$; $G$ lies "
        "$2 S \\sin\\gamma/m$ off the hinge line, and for a steady spin the difference is "
        "$-(2 S^2/m)\\,\\dot{\\theta}^2 \\sin\\gamma\\cos\\gamma$, which the model's "
        "`centre-of-mass` variant adds (the free-body thresholds of the scaling chapter). The "
        "paper's printed terms, the model's default, are set beside these in the table above. "
        "The aerodynamic moment and the spring are outside these terms.")
    d.step("a pane point at distance {} from its hinge and chordwise position {}",
           notation.Tex(r"\boldsymbol{r}"), notation.Tex(
               rf"\boldsymbol{{r}}_c + \xi {X} + (y_0 + s\cos\gamma)\,{Y} + s\sin\gamma\,{Z}"),
           s, xi)
    d.step("the reference point's acceleration in the lab",
           notation.Tex(r"\ddot{\boldsymbol{r}}_c"),
           notation.Tex(r"a_x \boldsymbol{e}_x + a_z \boldsymbol{e}_z"))
    d.step("balance of moments about the hinge axis (d'Alembert), over the pane's mass", sp.Symbol(
        "0"), notation.Tex(
            rf"\int [(\boldsymbol{{r}} - \boldsymbol{{r}}_P) \times (\boldsymbol{{g}} - "
            rf"\ddot{{\boldsymbol{{r}}}})] \cdot {X}\, dm + M_\text{{aero}} - K\gamma - "
            r"k_s \dot{\gamma}"))
    d.step("the coefficient of {}: the moment of inertia about the hinge, {}",
           sp.Symbol("I_x"), terms["I_x"], gadd,
           notation.Tex(r"I_x = \int s^2\, dm"), label=f"hinge-i-x-{tag}")
    d.step("the first moment, {}", sp.Symbol("S"), terms["S"],
           notation.Tex(r"S = \int s\, dm"))
    d.step("the terms in {} and {}, with {}", sp.Symbol("M_inertia"), terms["M_inertia"],
           g, sp.Symbol("a"),
           notation.Tex(rf"\boldsymbol{{a}} \cdot {Z} = -a_x \sin\theta + a_z \cos\theta"),
           label=f"hinge-m-inertia-{tag}")
    d.step("the terms in {} (nothing is left over: remainder {})", sp.Symbol("M_centrif"),
           terms["M_centrif"], thd**2, terms["remainder"])
    return d
