r"""The fully coupled articulated wing (flexwing's extension beyond the paper).

The equations of motion are derived in :mod:`flexwing.derive.multibody` with Kane's method: the
reference body (the rigid middle for flexible tips; the massless hinge line for a flexible
base) and two mirror-image panes with their real mass distributions; generalized coordinates
x, z (of the reference point O), :math:`\theta`, :math:`\gamma`. In the paper's articulated model
(:mod:`flexwing.models.articulated`) the wing moves as one rigid plate; here the mass matrix
carries :math:`I(\gamma) = I_0 + 2 I_x \sin^2(\gamma)`, the centre-of-mass shift
:math:`2 S \sin(\gamma) \hat z` and every Coriolis and centrifugal coupling, so the panes' inertia
acts back on the body:

.. math::

    M(\theta, \gamma) \, [\dot v_x, \dot v_z, \ddot\theta, \ddot\gamma]^T = F(q, u) + Q_\text{aero}

The aerodynamic loads are today's (:mod:`flexwing.models.articulated`): blade elements at the
Gauss nodes of each moving pane, each with its own relative wind :math:`(u_x, u_n)` and the force
density :math:`f = -(1/2) \rho W \lvert u\rvert [c_D (u_x, u_n) + c_L (-u_n, u_x)]` in
:math:`(\hat x, \hat n)`, entering through the element's partial velocities; the lift-torque density
:math:`-e W (1/2) \rho W c_L u^2` as a couple about the tumbling axis; the middle pane's uniform
wind integrated exactly; rotational lift kR :math:`\dot\theta v_\perp` at O (v the velocity
of O) and the dissipative torque
-kD :math:`\dot\theta \lvert \dot\theta\rvert` on the reference body, as today.

Two open choices of this model, each named once below and stated in ``book/coupled.md``:

* :data:`LOAD_POINTS`, where the whole-wing rotational lift acts (``load_point``): at O with
  the velocity of O (the default, :data:`LOAD_POINT`), at the centre of mass G with the
  velocity of G, or distributed over the blade elements, each with its own velocity. The
  whole-wing couples (the dissipative torque, the lift-torque density) act about the tumbling
  axis, so their generalized forces are the same on whichever body they act: a couple about
  -``N.y`` has no component along the hinge axis ``B.x``, the panes' partial angular velocity for
  :math:`\dot\gamma`. Only the rotational lift, a force, depends on its point.
* :data:`ADDED_MASS`, air added mass on the moving panes (``added_mass``, off by default):
  the 2-D strip estimate :func:`strip_added_mass`, applied to the panes' motion relative to
  the body (the hinge coordinate); the body's own added mass is left to the paper's fitted
  coefficients, which were fitted without it.

The right-hand side is the generated code of ``flexwing.models._coupled_generated``
compiled by numba (``nopython``, cached on disk by numba).

State ``y`` (SI), the articulated model's layout::

    y = [x, z, v_x, v_z, theta, thetadot, gamma, gammadot]     x, z, v: of O (not of G)

Parameters: the :class:`Params` NamedTuple built by :func:`params`.
"""

from __future__ import annotations

import functools
import hashlib
import math
from pathlib import Path
from typing import NamedTuple

import numba
import numpy as np

from flexwing.base.compiled import difference_step, jit, register
from flexwing.models import _coupled_generated as gen
from flexwing.models import articulated, rigid
from flexwing.models.aero import coefficient_constants, lift_drag
from flexwing.paper.constants import Paper
from flexwing.paper.designs import SPANWISE, Wing, check_positive, flexible_base

STATE = articulated.STATE
N_QUAD = articulated.N_QUAD
ATOL = articulated.ATOL
#: sha256 (first 16 hex digits) of the generated module this file was written against. numba's
#: disk cache of :func:`accelerations` and :func:`rhs` is keyed on this file only, so it would not
#: notice a regenerated _coupled_generated.py; a test keeps this stamp equal to the generated
#: file's hash (so regenerating means editing this line, which invalidates the cache), and if
#: they differ the two callers are compiled afresh in each process instead of cached.
GENERATED_SHA = "505001947b6d"
_GENERATED_NOW = hashlib.sha256(Path(gen.__file__).read_bytes()).hexdigest()[:12]
_caller_jit = jit if _GENERATED_NOW == GENERATED_SHA else numba.njit


#: Where the whole-wing rotational lift kR :math:`\dot\theta v_\perp` acts
#: (``params(load_point=...)``): "O", the reference point with its velocity (the paper's model
#: applies it to the whole wing, which has no other point); "G", the centre of mass,
#: :math:`O + (2 S \sin(\gamma)/m) \hat z`, with the velocity of G; "elements", per unit span (kR /
#: L) :math:`\dot\theta u_\perp` at every blade element with the element's own velocity (the
#: middle pane's share at O). Codes as stored in Params.
LOAD_POINTS = {"O": 0, "G": 1, "elements": 2}
#: The default load point: the paper's whole-wing load where flexwing's coupled model first
#: put it (the sensitivity study is ``studies.coupled.load_sensitivity``).
LOAD_POINT = "O"
#: Air added mass on the moving panes, off by default (``params(added_mass=...)``).
ADDED_MASS = False


def strip_added_mass(paper: Paper) -> float:
    r"""Added mass per unit area (kg/m²) of a flat strip of chord W moving normal to itself,
    the 2-D potential-flow value :math:`\rho \pi (W/2)^2` per unit span (the plate's added mass in
    normal motion, as in the Andersen-Pesavento-Wang model) divided by W: :math:`\rho \pi W / 4`. At
    the paper's numbers it is about half the areal mass of one sheet (a test checks)."""
    return paper.materials.rho * math.pi * paper.planform.W / 4


class Params(NamedTuple):
    """Parameters of :func:`rhs` (SI)."""

    m_0: float  # reference body: mass
    J_0: float  # and chordwise moment int xi^2 dm (its inertia about the tumbling axis)
    m_p: float  # one moving pane: mass
    S: float  # int s dm about its hinge
    I_x: float  # int s^2 dm about its hinge
    J_p: float  # int xi^2 dm
    y_0: float  # spanwise position of the hinges
    g: float
    K: float  # hinge spring (N m / rad)
    k_s: float  # hinge damper (N m s / rad)
    kf: float  # rho W / 2: blade-element force per unit span and speed^2
    kR: float  # rotational lift factor rho L C_R W^2 / 2
    kt: float  # lift-torque arm e W
    kD: float  # dissipative-torque factor mu rho L W^4
    L_mid: float  # length of the middle pane in uniform wind (0 for a flexible base)
    s_k: np.ndarray  # Gauss nodes along a moving pane (from its hinge)
    w_k: np.ndarray  # and their weights
    form: int  # coefficient form (aero.FORM_CODES) and its constants, for aero.lift_drag
    C_Lf: float
    C_D: float
    C_D0: float
    k_induced: float  # removed induced-drag factor (the tunnel chapter's extension; 0 default)
    load_point: int = 0  # LOAD_POINTS code of the rotational lift
    L_total: float = 1.0  # the whole span L (per-length share of kR for "elements")
    I_a: float = 0.0  # added mass moment of both panes about their hinges (kg m^2)

    @property
    def mass(self) -> float:
        return self.m_0 + 2 * self.m_p

    @property
    def I(self) -> float:  # noqa: E743 - the paper's symbol
        r"""Tumbling inertia of the flat wing, :math:`I_0 = J_0 + 2 J_p`."""
        return self.J_0 + 2 * self.J_p


def params(wing: Wing, paper: Paper | None = None, form: str | None = None, *,
           n_quad: int = N_QUAD, stiffness_factor: float = 1.0, induced_drag_cut: float = 0.0,
           air: bool = True, load_point: str = LOAD_POINT,
           added_mass: bool = ADDED_MASS) -> Params:
    """Parameters of :func:`rhs` for a spanwise design with a flexible part.

    ``stiffness_factor`` multiplies K (the rigid-limit checks); ``air=False`` switches every
    aerodynamic load off (the mechanics checks), the added mass included; ``load_point``
    (:data:`LOAD_POINTS`) and ``added_mass`` are the model's two open choices (module
    docstring). Raises ValueError as the articulated model does for a design or setting
    outside the model.
    """
    if load_point not in LOAD_POINTS:
        raise ValueError(f"load_point = {load_point!r}; the allowed values are "
                         f"{tuple(LOAD_POINTS)}")
    if not isinstance(added_mass, bool):
        raise ValueError(f"added_mass = {added_mass!r}; the allowed values are True, False")
    if wing.family not in SPANWISE:
        raise ValueError(f"family = {wing.family!r}: the coupled model takes one of {SPANWISE}")
    if not (isinstance(n_quad, int) and 1 <= n_quad <= 256):
        raise ValueError(f"n_quad = {n_quad!r} is outside the allowed range 1..256 (integer)")
    check_positive("stiffness_factor", stiffness_factor)
    if wing.ratio >= 1.0:
        raise ValueError(f"ratio = {wing.ratio!r}: a wing with no flexible part has no hinge; "
                         "the allowed range is (0, 1) (use the rigid model at 1)")
    if not isinstance(air, bool):
        raise ValueError(f"air = {air!r}; the allowed values are True, False")
    paper = paper or wing.paper
    body = rigid.params(wing, paper, form)
    coef = coefficient_constants(paper, form, induced_drag_cut)
    rho_eff, W = wing.rho_eff, wing.W
    if wing.family == "flexible_tips":
        m_0 = rho_eff * wing.h_r * W * wing.L_r
        J_0 = m_0 * W**2 / 12
        y_0, L_mid, span = wing.L_r / 2, wing.L_r, wing.L_f / 2
    else:
        m_0 = J_0 = y_0 = L_mid = 0.0
        span = wing.L / 2
    m_p = wing._pane_moment(0)
    J_p = m_p * W**2 / 12
    nodes, weights = np.polynomial.legendre.leggauss(n_quad)
    K = check_positive("K", wing.K * stiffness_factor)
    k_s = wing.k_s
    if not (math.isfinite(k_s) and k_s >= 0):
        raise ValueError(f"k_s = {k_s!r} is outside the allowed range [0, inf)")
    on = 1.0 if air else 0.0
    # both panes: T = 1/2 sum over panes of int m_a W (s gammadot)^2 ds, m_a per unit area
    I_a = on * (2 * strip_added_mass(paper) * W * span**3 / 3 if added_mass else 0.0)
    f = float
    return Params(f(m_0), f(J_0), f(m_p), f(wing.S_x), f(check_positive("I_x", wing.I_x)),
                  f(J_p), f(y_0), f(body.g), f(K), f(k_s), f(on * paper.materials.rho * W / 2),
                  f(on * body.kR), f(paper.aero.e * W), f(on * body.kD), f(L_mid),
                  np.ascontiguousarray(0.5 * span * (nodes + 1.0), dtype=float),
                  np.ascontiguousarray(0.5 * span * weights, dtype=float), *coef,
                  LOAD_POINTS[load_point], f(wing.L), f(I_a))


# The generated functions, compiled and cached on disk by numba against their own file.
_mass_matrix = jit(gen.mass_matrix)
_forcing = jit(gen.forcing)
_element = jit(gen.element)
_body_loads = jit(gen.body_loads)


@jit
def _solve4(M00, M01, M02, M03, M11, M12, M13, M22, M23, M33, b0, b1, b2, b3):
    r"""Solve the symmetric positive-definite system M a = b, M given by its upper triangle
    (Cholesky :math:`M = L L^T`, unrolled on scalars: no arrays allocated per call)."""
    l00 = math.sqrt(M00)
    l10, l20, l30 = M01 / l00, M02 / l00, M03 / l00
    l11 = math.sqrt(M11 - l10 * l10)
    l21 = (M12 - l20 * l10) / l11
    l31 = (M13 - l30 * l10) / l11
    l22 = math.sqrt(M22 - l20 * l20 - l21 * l21)
    l32 = (M23 - l30 * l20 - l31 * l21) / l22
    l33 = math.sqrt(M33 - l30 * l30 - l31 * l31 - l32 * l32)
    z0 = b0 / l00
    z1 = (b1 - l10 * z0) / l11
    z2 = (b2 - l20 * z0 - l21 * z1) / l22
    z3 = (b3 - l30 * z0 - l31 * z1 - l32 * z2) / l33
    a3 = z3 / l33
    a2 = (z2 - l32 * a3) / l22
    a1 = (z1 - l21 * a2 - l31 * a3) / l11
    a0 = (z0 - l10 * a1 - l20 * a2 - l30 * a3) / l00
    return a0, a1, a2, a3


@_caller_jit
def generalized_force(y, p):
    r""":math:`(Q_x, Q_z, Q_\theta, Q_\gamma)`: the load-free forcing F plus every aerodynamic load
    through its partial velocities, at state ``y``."""
    vx, vz, th, om, ga, gd = y[2], y[3], y[4], y[5], y[6], y[7]
    Q0, Q1, Q2, Q3 = _forcing(th, ga, vx, vz, om, gd, p.m_0, p.J_0, p.m_p, p.S, p.I_x, p.J_p,
                              p.y_0, p.g, p.K, p.k_s)
    kf = p.kf
    # middle pane (uniform wind, exact integral), rotational lift at O, dissipative torque
    (a0, a1, a2, a3, b0, b1, b2, b3, t0, t1, t2, t3, r0, r1, r2, r3, q0, q1, q2, q3,
     d0, d1, d2, d3) = _body_loads(th, ga)
    c, sn = math.cos(th), math.sin(th)
    if p.L_mid > 0.0 and kf > 0.0:
        vxb, vzb = vx * c + vz * sn, -vx * sn + vz * c
        c_L, c_D = lift_drag(math.atan2(vzb, vxb), p.form, p.C_Lf, p.C_D, p.C_D0,
                             p.k_induced)
        spd = math.hypot(vxb, vzb)
        Fmx = -kf * spd * (c_D * vxb - c_L * vzb) * p.L_mid
        Fmz = -kf * spd * (c_D * vzb + c_L * vxb) * p.L_mid
        tm = -p.kt * kf * c_L * spd * spd * p.L_mid
        Q0 += a0 * Fmx + b0 * Fmz + t0 * tm
        Q1 += a1 * Fmx + b1 * Fmz + t1 * tm
        Q2 += a2 * Fmx + b2 * Fmz + t2 * tm
        Q3 += a3 * Fmx + b3 * Fmz + t3 * tm
    tD = -p.kD * om * abs(om)
    Q0 += d0 * tD
    Q1 += d1 * tD
    Q2 += d2 * tD
    Q3 += d3 * tD
    if p.load_point == 1:
        # at G = O + d z_hat, d = 2 S sin(gamma)/m: partial velocities (1, 0), (0, 1),
        # dG/dtheta = -d x_hat, dG/dgamma = (2 S cos(gamma)/m) z_hat; the velocity of G
        m = p.m_0 + 2 * p.m_p
        dG, dGg = 2 * p.S * math.sin(ga) / m, 2 * p.S * math.cos(ga) / m
        vGx = vx - om * dG * c - gd * dGg * sn
        vGz = vz - om * dG * sn + gd * dGg * c
        FRx, FRz = -p.kR * om * vGz, p.kR * om * vGx
        Q0 += FRx
        Q1 += FRz
        Q2 += -dG * (FRx * c + FRz * sn)
        Q3 += dGg * (-FRx * sn + FRz * c)
    else:
        # at O (all of it, or the middle pane's share when distributed over the elements)
        share = 1.0 if p.load_point == 0 else p.L_mid / p.L_total
        FRx, FRz = -share * p.kR * om * vz, share * p.kR * om * vx
        Q0 += r0 * FRx + q0 * FRz
        Q1 += r1 * FRx + q1 * FRz
        Q2 += r2 * FRx + q2 * FRz
        Q3 += r3 * FRx + q3 * FRz
    # blade elements of the two moving panes
    if kf > 0.0:
        for k in range(p.s_k.shape[0]):
            (ux, un, x0, x1, x2, x3, n0, n1, n2, n3, e0, e1, e2, e3) = _element(
                p.s_k[k], th, ga, vx, vz, om, gd, p.y_0)
            c_L, c_D = lift_drag(math.atan2(un, ux), p.form, p.C_Lf, p.C_D, p.C_D0,
                                 p.k_induced)
            spd = math.hypot(ux, un)
            w = p.w_k[k]
            fx = -kf * spd * (c_D * ux - c_L * un) * w
            fn = -kf * spd * (c_D * un + c_L * ux) * w
            te = -p.kt * kf * c_L * spd * spd * w
            if p.load_point == 2:  # the rotational lift per unit span, the element's velocity
                kRl = p.kR / p.L_total * om * w
                fx -= kRl * un
                fn += kRl * ux
            Q0 += x0 * fx + n0 * fn + e0 * te
            Q1 += x1 * fx + n1 * fn + e1 * te
            Q2 += x2 * fx + n2 * fn + e2 * te
            Q3 += x3 * fx + n3 * fn + e3 * te
    return Q0, Q1, Q2, Q3


@_caller_jit
def accelerations(y, p):
    """(M, Q) at state ``y`` as arrays: the mass matrix and the total generalized force
    (for diagnostics; :func:`rhs` works on scalars)."""
    M00, M01, M02, M03, M11, M12, M13, M22, M23, M33 = _mass_matrix(
        y[4], y[6], p.m_0, p.J_0, p.m_p, p.S, p.I_x, p.J_p)
    M33 += p.I_a
    M = np.empty((4, 4))
    M[0, 0], M[0, 1], M[0, 2], M[0, 3] = M00, M01, M02, M03
    M[1, 1], M[1, 2], M[1, 3], M[2, 2], M[2, 3], M[3, 3] = M11, M12, M13, M22, M23, M33
    M[1, 0], M[2, 0], M[3, 0], M[2, 1], M[3, 1], M[3, 2] = M01, M02, M03, M12, M13, M23
    Q0, Q1, Q2, Q3 = generalized_force(y, p)
    return M, np.array([Q0, Q1, Q2, Q3])


@_caller_jit
def rhs(t, y, p):
    """Time derivative of the state ``y`` (see module docstring)."""
    M00, M01, M02, M03, M11, M12, M13, M22, M23, M33 = _mass_matrix(
        y[4], y[6], p.m_0, p.J_0, p.m_p, p.S, p.I_x, p.J_p)
    M33 += p.I_a  # the air's added mass on the panes' motion about their hinges
    Q0, Q1, Q2, Q3 = generalized_force(y, p)
    a0, a1, a2, a3 = _solve4(M00, M01, M02, M03, M11, M12, M13, M22, M23, M33, Q0, Q1, Q2, Q3)
    out = np.empty(8)
    out[0], out[1], out[2], out[3] = y[2], y[3], a0, a1
    out[4], out[5], out[6], out[7] = y[5], a2, y[7], a3
    return out


@_caller_jit
def rhs_rows(t, Y, p):
    """:func:`rhs` at every row of ``Y`` (the accelerations of a flight's table)."""
    out = np.empty_like(Y)
    for i in range(len(t)):
        out[i] = rhs(t[i], Y[i], p)
    return out


@_caller_jit
def rhs_jacobian(t, y, p):
    """d rhs / d y by forward differences, for LSODA's stiff steps (compiled convention)."""
    f0, J, yy = rhs(t, y, p), np.empty((len(y), len(y))), y.copy()
    for j in range(len(y)):
        h = difference_step(y[j])
        yy[j] = y[j] + h
        J[:, j] = (rhs(t, yy, p) - f0) / h
        yy[j] = y[j]
    return J


register(rhs, rows=rhs_rows, jacobian=rhs_jacobian)


def example_params() -> Params:
    """A base-flexible wing's parameters (for compiling ahead and for tests)."""

    return params(flexible_base(0.8))


def initial_state(paper: Paper):
    """Released at rest, edge-on and undeformed (as the articulated model)."""
    return articulated.initial_state(paper)


# ----------------------------------------------------------------- mechanics diagnostics
@functools.cache
def _lambdified(name: str):
    # the Kane derivation (sympy.physics.mechanics) is loaded only for these diagnostics
    import sympy as sp

    from flexwing.derive import multibody as mb

    d = mb.derive()
    args = mb.STATE_SYMBOLS + mb.PARAMETERS
    if name == "com":
        return sp.lambdify(args, list(d["com"]), "numpy")
    if name == "energy":
        return sp.lambdify(args, d["T"] + d["V"], "numpy")
    return sp.lambdify(args, d["H_G"], "numpy")


def _diagnostic(name: str, Y, p: Params):
    f = _lambdified(name)
    Y = np.atleast_2d(np.asarray(Y, float))
    pars = (p.m_0, p.J_0, p.m_p, p.S, p.I_x, p.J_p, p.y_0, p.g, p.K, p.k_s)
    return np.asarray(f(*Y.T, *pars), float)


def energy(Y, p: Params):
    """Kinetic + gravitational + spring energy (J) of each state row (from the derivation)."""
    return _diagnostic("energy", Y, p)


def angular_momentum(Y, p: Params):
    r"""Angular momentum about the centre of mass, counter-clockwise (kg m²/s), per row."""
    return _diagnostic("H_G", Y, p)


def centre_of_mass(Y, p: Params):
    r""":math:`(x_G, z_G)` of each state row (m)."""
    return _diagnostic("com", Y, p)
