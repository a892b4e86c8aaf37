r"""Articulated blade-element models of the spanwise non-uniform wings (supplement,
"Spanwise non-uniform wings: blade-element models").

Two geometries share this module (ASCII: back view, :math:`\gamma > 0` lifts the moving panes
towards the wing's normal :math:`\hat z`)::

    flexible tips: three panes                 flexible middle: two panes
            gamma /                     \\ gamma      gamma \\     / gamma
     ____________/ L_f/2       L_f/2 \\____            L/2   \\___/   L/2
    |____________| rigid middle L_r |                     hinge at y = 0
     hinges at y = +-L_r/2

Body equations (as the paper writes them, Eq. "linear"): the whole wing of mass m and moment of
inertia I translates and tumbles like the rigid plate of :mod:`flexwing.models.rigid`, but the
drag, translational lift and lift torque are integrated along the span from blade elements that
each see their own relative wind. Rotational lift and the dissipative torque are those of the
whole wing. The panes' inertia does not feed back into the body equations (the paper's model).

Blade elements. A section of a moving pane at distance s from its hinge moves, relative to the
air, with (derived in :mod:`flexwing.derive.panes`)

.. math::

    u_x &= \mathbf{v} \cdot \hat x - \dot\theta s \sin\gamma \qquad \text{along the chord} \\
    u_n &= (\mathbf{v} \cdot \hat z) \cos\gamma + s \dot\gamma
        \qquad \text{along the pane's normal } \hat n

and feels, per unit span, drag and lift as in :mod:`flexwing.models.aero` with :math:`\alpha_r` =
:math:`\operatorname{atan2}(u_n, u_x)`:

.. math::

    \mathbf{f} &= -\tfrac12 \rho W \lvert u\rvert \left[c_D(\alpha_r) (u_x, u_n)
        + c_L(\alpha_r) (-u_n, u_x)\right] \quad \text{in } (\hat x, \hat n) \\
    \tau &= -e W \tfrac12 \rho W c_L(\alpha_r) \lvert u\rvert^2
        \quad \text{(torque density about the tumbling axis)}

The panes' forces along :math:`\hat n` contribute :math:`\cos(\gamma)` of themselves to the body's
:math:`\hat z` force; their spanwise parts cancel between the two mirror-image panes. Integrals over
s use Gauss-Legendre quadrature with ``n_quad`` nodes per moving pane (default 8; the tests show
convergence); the middle pane of the tip-flexible wing sees a uniform wind and is integrated
exactly.

Hinge equation. The paper's model is the supplement's printed equation, term for term
(``HINGE_TERMS["printed"]``, the default):

.. math::

    I_x \ddot\gamma &= \int s f_n \, ds + M_\text{inertia} + M_\text{centrif} - K \gamma
        - k_s \dot\gamma, \\
    M_\text{inertia} &= -S (g \cos\theta + \mathbf{a} \cdot \mathbf{e}_z), \quad
    M_\text{centrif} = C \dot\theta^2 \sin\gamma \quad \text{(printed)}

with :math:`S = \int s \, dm`, a the lab acceleration of the wing's centre and C the printed mass
factor (:math:`I_x` for the tips; :math:`\rho_s h_f W L^3 [\lambda(5 \lambda - 3) + 1]/24` for the
flexible middle). flexwing's other readings are the named variants of ``HINGE_TERMS`` (each entry
says what departs from the print and why); the mechanics-consistent model is
:mod:`flexwing.models.coupled`.

State ``y`` (SI)::

    y = [x, z, v_x, v_z, theta, thetadot, gamma, gammadot]

Parameters: the :class:`Params` built by :func:`params`; ``rhs`` is compiled by numba and
``compiled.reference(rhs)`` is the same source run as plain Python (see
:mod:`flexwing.base.compiled`).
"""

from __future__ import annotations

import functools
import math
from typing import NamedTuple

import numpy as np

from flexwing.base.compiled import difference_step, jit, register
from flexwing.derive import panes
from flexwing.models import rigid
from flexwing.models.aero import coefficient_constants, lift_drag
from flexwing.paper.constants import Paper
from flexwing.paper.designs import SPANWISE, Wing, check_positive, flexible_tips

STATE = rigid.STATE + ("gamma", "gammadot")
N_QUAD = 8
#: Absolute tolerances per state. A stiff hinge (short flexible part) rings at up to
#: :math:`\sim10^4` rad/s with micro-radian amplitude; resolving it to 1e-10 rad costs seconds and
#: changes the range by less than 1e-3 mm (tests/test_articulated.py), so :math:`\gamma` is resolved
#: to 1e-7 rad.
ATOL = rigid.ATOL + (1e-7, 1e-4)
#: The articulated model's hinge terms, by name: "printed" is the paper's model, the others are
#: flexwing's readings. Each entry states what departs from the print and why.
HINGE_TERMS = {
    "printed": (
        "The paper's model: the supplement's printed hinge terms. M_inertia = -S (g cos(theta) "
        "+ a . e_z), a . e_z the lab-vertical acceleration of the wing's centre (the printed "
        "v_r' . e_z; the flexible middle's printed v' . z is read the same way), with no "
        "cos(gamma); M_centrif = C thetadot^2 sin(gamma) with the printed C (I_x for the tips, "
        "rho_s h_f W L^3 [lambda(5 lambda - 3) + 1]/24 for the flexible middle); the printed "
        "I_x (equal to the integral of s^2 dm for both families). One reading stays "
        "flexwing's: the blade elements' relative wind keeps the chordwise velocity "
        "-thetadot s sin(gamma) of a raised pane, which the printed v_r omits (small at the "
        "deflections of flying wings). The printed a . e_z does not turn with the wing: under "
        "the mirror image of a flight (theta -> -pi - theta, gamma -> -gamma) g cos(theta) "
        "changes sign and a . e_z does not, so a printed flight and its mirror image differ "
        "(tests/test_articulated.py)."),
    "printed-normal": (
        "flexwing's sign variant of the print: the printed terms with the acceleration taken "
        "along the wing's normal, a . z_hat = -a_x sin(theta) + a_z cos(theta), in place of the "
        "lab-vertical a . e_z, so that the inertial moment turns with the wing as the weight "
        "term g cos(theta) does and the model keeps the mirror symmetry of the flight; no "
        "cos(gamma), the printed centrifugal factor."),
    "derived": (
        "flexwing's hinge-on-axis variant (flexwing.derive.panes): the pane's d'Alembert "
        "moments about its hinge, with the hinge on the spin axis and moving with the centre "
        "of mass G. M_inertia = -S cos(gamma) (g cos(theta) + a . z_hat), the body-normal "
        "part of G's acceleration; M_centrif = I_x thetadot^2 sin(gamma) cos(gamma). It departs "
        "from the print in the frame of the acceleration, in the cos(gamma) factors and in the "
        "flexible middle's centrifugal factor (its I_x, 7 - 6 lambda + 2 lambda^2 in units of "
        "rho_s h_f W L^3/24, for the printed lambda(5 lambda - 3) + 1). It neglects that the "
        "hinge sits 2 S sin(gamma)/m from G when the panes deflect: about G the destabilising "
        "inertia is I_x - 2 S^2/m, so this variant's flexible-base hinge diverges (folds) at "
        "tumbling rates that neither the printed terms nor the coupled model fold at."),
    "centre-of-mass": (
        "flexwing's centre-of-mass variant: as 'derived', but the centrifugal field is taken "
        "about the spin axis through G, M_centrif = (I_x - 2 S^2/m) thetadot^2 sin(gamma) "
        "cos(gamma) (the centrifugal part of the coupled model's angular momentum about G, "
        "(2 I_x - 4 S^2/m) sin^2(gamma)); the body still ignores the panes' inertia."),
}
PAPER_MODEL = "printed"  #: the default: the paper's printed equations


class Params(NamedTuple):
    """Parameters of :func:`rhs` (SI)."""

    m: float          #: mass of the whole wing
    I: float          #: its moment of inertia about the spanwise axis
    kf: float         #: :math:`\rho W / 2`, force factor per unit span
    kR: float         #: :math:`\rho L C_R W^2 / 2`, rotational lift factor of the whole wing
    kt: float         #: e W, lift-torque arm
    kD: float         #: :math:`\mu \rho L W^4`, dissipative-torque factor of the whole wing
    g: float          #: gravity
    form: int         #: coefficient form, ``aero.FORM_CODES`` (for ``aero.lift_drag``)
    C_Lf: float       #: amplitude of the lift curve
    C_D: float        #: broadside drag coefficient
    C_D0: float       #: drag coefficient at zero incidence
    #: :math:`c_D` loses ``k_induced`` :math:`c_L^2` (induced-drag cut; 0 in the paper's model)
    k_induced: float
    L_mid: float      #: length of the middle pane (uniform wind; 0 for the flexible middle)
    s_k: np.ndarray   #: Gauss-Legendre nodes along one moving pane, distance from its hinge
    w_k: np.ndarray   #: their weights
    I_x: float        #: moment of inertia of one moving pane about its hinge
    S_x: float        #: its first moment of mass about the hinge
    K: float          #: hinge stiffness
    k_s: float        #: hinge damping
    C_c: float        #: coefficient of the centrifugal hinge moment (HINGE_TERMS)
    #: :math:`M_\text{inertia}` and :math:`M_\text{centrif}` carry :math:`\cos\gamma` (derived),
    #: or not (printed)
    cos_hinge: bool
    #: acceleration along the body normal :math:`\hat z`, or the lab vertical :math:`e_z`
    a_normal: bool


@functools.cache
def _gauss_legendre(n: int):
    """Gauss-Legendre nodes and weights on [-1, 1] (read-only, shared)."""
    nodes, weights = np.polynomial.legendre.leggauss(n)
    nodes.flags.writeable = weights.flags.writeable = False
    return nodes, weights


def params(wing: Wing, paper: Paper | None = None, form: str | None = None, *,
           n_quad: int = N_QUAD, stiffness_factor: float = 1.0, hinge_terms: str = PAPER_MODEL,
           I: float | None = None, induced_drag_cut: float = 0.0) -> Params:
    r"""Parameters of :func:`rhs` for a spanwise design.

    ``stiffness_factor`` multiplies the hinge stiffness K (for the rigid-limit checks).
    ``I`` overrides the wing's tumbling inertia (a chordwise layout of the rigid part).
    ``induced_drag_cut`` removes that fraction of the induced drag :math:`c_L^2/(\pi \mathrm{AR})`
    from every section's :math:`c_D` (the tip-flutter extension of the wind-tunnel chapter; 0 is the
    paper's model). ``hinge_terms`` names the hinge terms (``HINGE_TERMS``): "printed", the paper's
    model (the default), or one of flexwing's variants.
    """
    if hinge_terms not in HINGE_TERMS:
        raise ValueError(f"hinge_terms = {hinge_terms!r}; the allowed values are "
                         f"{tuple(HINGE_TERMS)}")
    if wing.family not in SPANWISE:
        raise ValueError(f"family = {wing.family!r}: the articulated models take one of "
                         f"{SPANWISE}")
    if not (isinstance(n_quad, int) and 1 <= n_quad <= 256):
        raise ValueError(f"n_quad = {n_quad!r} is outside the allowed range 1..256 (integer)")
    check_positive("stiffness_factor", stiffness_factor)
    if wing.ratio >= 1.0:
        raise ValueError(f"ratio = {wing.ratio!r}: a wing with no flexible part has no hinge; "
                         "the allowed range is (0, 1) (use the rigid model at 1)")
    paper = paper or wing.paper
    body = rigid.params(wing, paper, form, I)
    coef = coefficient_constants(paper, form, induced_drag_cut)
    rho, W = paper.materials.rho, wing.W
    # length of the middle pane (uniform wind) and of each moving pane
    L_mid, span = (wing.L_r, wing.L_f / 2) if wing.family == "flexible_tips" else (0.0, wing.L / 2)
    nodes, weights = _gauss_legendre(n_quad)
    s_k = 0.5 * span * (nodes + 1.0)
    w_k = 0.5 * span * weights
    K = check_positive("K", wing.K * stiffness_factor)
    k_s = wing.k_s
    if not (math.isfinite(k_s) and k_s >= 0):
        raise ValueError(f"k_s = {k_s!r} is outside the allowed range [0, inf)")
    I_x = check_positive("I_x", wing.I_x)
    if hinge_terms == "derived":
        C_c, cos_hinge, a_normal = I_x, True, True
    elif hinge_terms == "centre-of-mass":
        C_c, cos_hinge, a_normal = I_x - 2 * wing.S_x**2 / body.m, True, True
    else:
        C_c, cos_hinge = panes.printed_centrifugal_coefficient(wing), False
        a_normal = hinge_terms == "printed-normal"
    return Params(body.m, body.I, float(rho * W / 2), body.kR, float(paper.aero.e * W), body.kD,
                  body.g, *coef, float(L_mid), np.ascontiguousarray(s_k, dtype=float),
                  np.ascontiguousarray(w_k, dtype=float), float(I_x), float(wing.S_x), float(K),
                  float(k_s), float(C_c), bool(cos_hinge), bool(a_normal))


@jit
def rhs(t, y, p):
    """Time derivative of the state ``y`` (see module docstring)."""
    vx, vz, th, om, ga, gd = y[2], y[3], y[4], y[5], y[6], y[7]
    c, s = math.cos(th), math.sin(th)
    vxb, vzb = vx * c + vz * s, -vx * s + vz * c
    kf = p.kf
    # middle pane (uniform wind): exact integral over L_mid
    Fx = Fz = T = 0.0
    if p.L_mid > 0.0:
        c_L, c_D = lift_drag(math.atan2(vzb, vxb), p.form, p.C_Lf, p.C_D, p.C_D0, p.k_induced)
        sp = math.hypot(vxb, vzb)
        Fx = -kf * sp * (c_D * vxb - c_L * vzb) * p.L_mid
        Fz = -kf * sp * (c_D * vzb + c_L * vxb) * p.L_mid
        T = -p.kt * kf * c_L * sp * sp * p.L_mid
    # the two moving panes, by Gauss-Legendre quadrature of one and symmetry
    cg, sg = math.cos(ga), math.sin(ga)
    sum_fx = sum_fn = sum_lift = M_aero = 0.0
    for k in range(len(p.s_k)):
        s_k, w_k = p.s_k[k], p.w_k[k]
        ux = vxb - om * sg * s_k
        un = vzb * cg + gd * s_k
        cl, cd = lift_drag(math.atan2(un, ux), p.form, p.C_Lf, p.C_D, p.C_D0, p.k_induced)
        spk = math.hypot(ux, un)
        fx = -kf * spk * (cd * ux - cl * un)
        fn = -kf * spk * (cd * un + cl * ux)
        sum_fx += w_k * fx
        sum_fn += w_k * fn
        sum_lift += w_k * (cl * spk * spk)
        M_aero += w_k * (s_k * fn)
    Fx += 2.0 * sum_fx
    Fz += 2.0 * cg * sum_fn
    T += -2.0 * p.kt * kf * sum_lift
    # body equations (lab frame)
    fx_lab = Fx * c - Fz * s - p.kR * om * vz
    fz_lab = Fx * s + Fz * c + p.kR * om * vx
    ax, az = fx_lab / p.m, fz_lab / p.m - p.g
    torque = T - p.kD * om * abs(om)
    # HINGE_TERMS: the printed terms use the lab vertical and no cos(gamma)
    a_n = p.g * c - ax * s + az * c if p.a_normal else p.g * c + az
    f_h = cg if p.cos_hinge else 1.0
    M_in, M_c = -p.S_x * f_h * a_n, p.C_c * om * om * sg * f_h
    gdd = (M_aero + M_in + M_c - p.K * ga - p.k_s * gd) / p.I_x
    return np.array([vx, vz, ax, az, om, torque / p.I, gd, gdd])


@jit
def rhs_rows(t, Y, p):
    """:func:`rhs` at every row of ``Y`` (the accelerations of a flight's table)."""
    out = np.empty_like(Y)
    for i in range(len(t)):
        out[i] = rhs(t[i], Y[i], p)
    return out


@jit
def rhs_jacobian(t, y, p):
    """d rhs / d y by forward differences, for LSODA's stiff steps."""
    f0, J, yy = rhs(t, y, p), np.empty((len(y), len(y))), y.copy()
    for j in range(len(y)):
        h = difference_step(y[j])
        yy[j] = y[j] + h
        J[:, j] = (rhs(t, yy, p) - f0) / h
        yy[j] = y[j]
    return J


register(rhs, rows=rhs_rows, jacobian=rhs_jacobian)


def example_params() -> Params:
    """A tip-flexible wing's parameters (for compiling ahead and for tests)."""

    return params(flexible_tips(0.5))


def initial_state(paper: Paper):
    """Released at rest, edge-on and undeformed."""
    return rigid.initial_state(paper) + [0.0, 0.0]


def pane_shape(wing: Wing, gamma: float):
    r"""Back-view outline of the wing in its own frame: :math:`(y, \zeta)` points along the span
    (m)."""
    if wing.family == "flexible_tips":
        y0, span = wing.L_r / 2, wing.L_f / 2
    else:
        y0, span = 0.0, wing.L / 2
    right = [(y0 + s * math.cos(gamma), s * math.sin(gamma)) for s in (0.0, span)]
    left = [(-y, z) for y, z in reversed(right)]
    if y0 > 0:
        return left + right
    return left[:-1] + right
