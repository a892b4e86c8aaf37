r"""Rigid plate with added mass: flexwing's extension beyond the paper.

The paper's balance laws (:mod:`flexwing.models.rigid`) move the wing as if the air it pushes had
no inertia. Here the plate carries the air's potential-flow inertia (derived in
:mod:`flexwing.derive.kirchhoff`): per wing of span L and chord W = 2a, thickness h = 2b (strip
theory):

.. math::

    m_n &= k_n \rho \pi a^2 L \qquad \text{normal added mass (0.20 g for the control)} \\
    m_t &= k_t \rho \pi b^2 L \qquad \text{tangential added mass (ellipse of semi-axes } a, b) \\
    I_a &= k_r \rho \pi (a^2 - b^2)^2 L / 8 \qquad \text{rotary added inertia, about the mid-chord}

and moves by Kirchhoff's equations in the body frame
:math:`(u = v \cdot \hat x, w = v \cdot \hat z)`:

.. math::

    (m + m_t) \dot u &= (m + m_n) \dot\theta w + F_u - W_g \sin\theta \\
    (m + m_n) \dot w &= -(m + m_t) \dot\theta u + F_w - W_g \cos\theta \\
    (I + I_a) \ddot\theta &= (m_t - m_n) u w + M \quad \text{(Munk moment + torques)}

``k_n, k_t, k_r`` (default 1, the two-dimensional values) scale each added mass; 0 removes it.
With all three 0 the model is the paper's (tested to machine precision against ``rigid``).

Forces (``forces``), sign conventions of :mod:`flexwing.models.aero`:

* ``"paper"``: the paper's laws unchanged: lift :math:`c_L`, drag :math:`c_D`, rotational lift
  ``rho L Gamma_R v_perp`` with ``Gamma_R = C_R W^2 thetadot / 2``, lift torque
  ``-e W F_L(alpha)``, dissipative torque ``mu rho L W^4 thetadot abs(thetadot)``; weight
  ``W_g = m g``.
* ``"apw"``: Andersen-Pesavento-Wang's forms (``constants.APWForms``), written dimensionally:
  circulation ``Gamma = -C_T W u w / abs(v) + C_R W^2 thetadot / 2`` (force
  ``rho L Gamma v_perp``), drag ``(1/2) rho L W (A - B cos 2 alpha) abs(v) v``, no
  centre-of-pressure torque, dissipative torque
  ``pi rho L a^4 (mu_1 U / a + mu_2 abs(thetadot)) thetadot`` with APW's speed scale
  ``U = sqrt(W_g / (pi rho a L))``; weight less buoyancy, ``W_g = (m - rho h W L) g``.
  In APW's units (a = 1, ``pi rho L a^2 = 1``, ``W_g = 1``, see :func:`apw_dimensionless`)
  these are APW's dimensionless equations.
* ``"none"``: added mass and gravity only (for the energy-conservation check).

State ``y`` (SI), as every model: ``[x, z, v_x, v_z, theta, thetadot]`` (lab frame).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from flexwing.base import validate
from flexwing.base.compiled import jit, register
from flexwing.models import rigid
from flexwing.models.aero import FORM_CODES, coefficient_constants, lift_drag
from flexwing.paper.constants import APW, PAPER, APWForms, Paper
from flexwing.paper.designs import Wing, control

STATE = rigid.STATE
ATOL = rigid.ATOL
FORCES = ("paper", "apw", "none")
INERTIA_SHAPES = ("ellipse", "rectangle")
K_MAX = 10.0  # largest allowed multiple of a potential-flow added mass
I_STAR_MAX = 1.0e3  # largest APW dimensionless mass accepted


class Params(NamedTuple):
    """Parameters of :func:`rhs` (SI). Field 1 is the plate's own I, as in every model."""

    m: float  # plate mass
    I: float  # plate moment of inertia about the mid-chord
    m_t: float  # tangential added mass
    m_n: float  # normal added mass
    I_a: float  # rotary added inertia
    kF: float  # rho L W / 2: c_L, c_D -> force
    kR: float  # rotational lift factor: F_R = kR thetadot v_perp
    kT: float  # lift-torque arm (e W; 0 for APW)
    kD1: float  # linear dissipative torque factor
    kD2: float  # quadratic dissipative torque factor
    weight: float  # gravity force on the plate (less buoyancy for APW)
    form: int  # coefficient curves for aero.lift_drag (APW: sinusoidal with its constants)
    C_Lf: float
    C_D: float
    C_D0: float
    k_induced: float


def apw_coefficients(apw: APWForms = APW):
    r"""APW's :math:`c_L = C_T \sin 2a` and
    :math:`c_D = A - B \cos 2a = (A-B) \cos^2 a + (A+B) \sin^2` a, as the constants of the
    sinusoidal form of :func:`flexwing.models.aero.lift_drag`."""
    return (FORM_CODES["sinusoidal"], float(apw.C_T), float(apw.A + apw.B),
            float(apw.A - apw.B), 0.0)


def check_apw(apw: APWForms) -> APWForms:
    """``apw`` if it is a :class:`flexwing.paper.constants.APWForms` (whose fields are checked when
    it is built, by :mod:`flexwing.base.validate`), else ValueError."""
    if not isinstance(apw, APWForms):
        raise ValueError(f"apw = {apw!r}; the allowed values are APWForms instances "
                         "(flexwing.paper.constants.APWForms)")
    return apw


def added_masses(wing: Wing, paper: Paper | None = None, k_normal: float = 1.0,
                 k_tangential: float = 1.0, k_rotary: float = 1.0) -> dict:
    r""":math:`m_n`, :math:`m_t` (kg) and :math:`I_a` (kg m²) of ``wing`` (strip theory, scaled by
    the k's)."""
    paper = paper or wing.paper
    k_normal, k_tangential, k_rotary = (
        validate.real(name, k, 0.0, K_MAX, why=f"multiple of the potential-flow {what}; "
                      "0 removes it")
        for name, k, what in (("k_normal", k_normal, "normal added mass"),
                              ("k_tangential", k_tangential, "tangential added mass"),
                              ("k_rotary", k_rotary, "rotary added inertia")))
    rho = paper.materials.rho  # checked by constants.Materials (>= 0)
    a, b, L = wing.W / 2, wing.h / 2, wing.L
    return {"m_n": k_normal * rho * math.pi * a**2 * L,
            "m_t": k_tangential * rho * math.pi * b**2 * L,
            "I_a": k_rotary * rho * math.pi * (a**2 - b**2) ** 2 * L / 8}


def params(wing: Wing, paper: Paper | None = None, form: str | None = None,
           I: float | None = None, *, forces: str = "paper", apw: APWForms = APW,
           k_normal: float = 1.0, k_tangential: float = 1.0, k_rotary: float = 1.0) -> Params:
    """The :class:`Params` of ``wing``; ``form`` picks the paper's coefficient curves
    (ignored for ``forces="apw"``); ``I`` overrides the wing's inertia."""
    paper = paper or wing.paper
    validate.choice("forces", forces, FORCES)
    am = added_masses(wing, paper, k_normal, k_tangential, k_rotary)
    mat, ae = paper.materials, paper.aero
    rho, L, W = mat.rho, wing.L, wing.W
    m = validate.positive("m", wing.mass, unit="kg", why="mass of the wing")
    I = validate.positive("I", wing.I if I is None else I, unit="kg m^2",
                          why="moment of inertia about the mid-chord")
    kF = rho * L * W / 2
    masses = (m, I, am["m_t"], am["m_n"], am["I_a"])
    if forces == "paper":  # ae's fields are checked by constants.Aero
        return Params(*masses, kF, rho * L * ae.C_R * W**2 / 2, ae.e * W, 0.0,
                      ae.mu * rho * L * W**4, m * mat.g, *coefficient_constants(paper, form))
    if forces == "none":
        return Params(*masses, 0.0, 0.0, 0.0, 0.0, 0.0, m * mat.g, 0, 0.0, 0.0, 0.0, 0.0)
    check_apw(apw)
    a = W / 2
    weight = validate.positive("weight less buoyancy", (m - rho * wing.h * W * L) * mat.g,
                               unit="N", why="APW's speed scale U needs a plate heavier than "
                               "the air it displaces, and g > 0")
    # pi rho L a^4 mu_1 U / a with U = sqrt(weight / (pi rho a L)), written without 1/rho
    kD1 = apw.mu_1 * a**2.5 * math.sqrt(math.pi * rho * L * weight)
    return Params(*masses, kF, rho * L * apw.C_R * W**2 / 2, 0.0, kD1,
                  math.pi * rho * L * a**4 * apw.mu_2, weight, *apw_coefficients(apw))


@jit
def rhs(t, y, p):
    """Time derivative of the lab-frame state (see module docstring)."""
    vx, vz, th, om = y[2], y[3], y[4], y[5]
    c, s = math.cos(th), math.sin(th)
    u, w = vx * c + vz * s, -vx * s + vz * c  # body-frame velocity
    c_L, c_D = lift_drag(math.atan2(w, u), p.form, p.C_Lf, p.C_D, p.C_D0, p.k_induced)
    sp = math.hypot(u, w)
    kd, kl = p.kF * c_D * sp, p.kF * c_L * sp
    F_u = -kd * u + kl * w - p.kR * om * w - p.weight * s
    F_w = -kd * w - kl * u + p.kR * om * u - p.weight * c
    torque = -p.kT * kl * sp - (p.kD1 + p.kD2 * abs(om)) * om + (p.m_t - p.m_n) * u * w
    a_u = (F_u + (p.m_n - p.m_t) * om * w) / (p.m + p.m_t)  # body components of dv/dt
    a_w = (F_w + (p.m_n - p.m_t) * om * u) / (p.m + p.m_n)  # (flexwing.derive.kirchhoff)
    return np.array([vx, vz, a_u * c - a_w * s, a_u * s + a_w * c, om, torque / (p.I + p.I_a)])


@jit
def rhs_rows(t, Y, p):
    """:func:`rhs` at every row of ``Y``."""
    out = np.empty_like(Y)
    for i in range(len(t)):
        out[i] = rhs(t[i], Y[i], p)
    return out


register(rhs, rows=rhs_rows)


def example_params() -> Params:
    """The control wing's parameters (for compiling ahead and for tests)."""

    return params(control())


def initial_state(paper: Paper = PAPER):
    return rigid.initial_state(paper)


def kinetic_energy(y, p: Params) -> float:
    r"""Kinetic energy of plate and fluid,
    :math:`(m+m_t)u^2/2 + (m+m_n)w^2/2 + (I+I_a)\dot\theta^2/2`."""
    c, s = math.cos(y[4]), math.sin(y[4])
    u, w = y[2] * c + y[3] * s, -y[2] * s + y[3] * c
    return 0.5 * ((p.m + p.m_t) * u * u + (p.m + p.m_n) * w * w + (p.I + p.I_a) * y[5] ** 2)


def energy(y, p: Params) -> float:
    """Kinetic energy of plate and fluid plus the potential energy of the weight."""
    return kinetic_energy(y, p) + p.weight * y[1]


# ------------------------------------------------------------- APW's dimensionless variables
def apw_dimensionless(I_star: float, apw: APWForms = APW, inertia: str = "ellipse",
                      beta: float = 0.0) -> Params:
    r"""APW's dimensionless plate as :class:`Params`: lengths in half-chords a, masses in
    :math:`\pi \rho a^2` (per unit span), forces in the buoyancy-corrected weight, so that the
    plate's mass is I*, the normal added mass 1, the rotary added inertia 1/8 and the weight 1.

    ``inertia`` gives the plate's own moment of inertia: ``"ellipse"``
    :math:`I = I^* (1 + \beta^2)/4` (an elliptic plate, APW's geometry), ``"rectangle"``
    :math:`I = I^* (1 + \beta^2)/3` (a rectangular plate of chord 2a, flexwing's wings). ``beta`` =
    b/a is the thickness ratio."""
    I_star = validate.real("I_star", I_star, 0.0, I_STAR_MAX, lo_open=True,
                           why="APW's dimensionless mass m / (pi rho a^2)")
    beta = validate.real("beta", beta, 0.0, 1.0, hi_open=True,
                         why="thickness ratio b/a of the elliptic section")
    validate.choice("inertia", inertia, INERTIA_SHAPES)
    check_apw(apw)
    rhoL = 1 / math.pi  # so that pi rho L a^2 = 1 with a = 1
    W = 2.0
    I = I_star * (1 + beta**2) / (4 if inertia == "ellipse" else 3)
    return Params(float(I_star), float(I), beta**2, 1.0, (1 - beta**2) ** 2 / 8, rhoL * W / 2,
                  rhoL * apw.C_R * W**2 / 2, 0.0, float(apw.mu_1), float(apw.mu_2), 1.0,
                  *apw_coefficients(apw))


def apw_state(u: float, v: float, omega: float, theta: float, x: float = 0.0,
              y: float = 0.0) -> list:
    r"""flexwing's state from APW's (body-frame velocity u, v; :math:`\omega`; :math:`\theta`; x,
    y)."""
    c, s = math.cos(theta), math.sin(theta)
    return [x, y, u * c - v * s, u * s + v * c, theta, omega]


def body_velocity(Y):
    """APW's (u, v) from flexwing's states (rows of ``Y``)."""

    Y = np.atleast_2d(Y)
    c, s = np.cos(Y[:, 4]), np.sin(Y[:, 4])
    return Y[:, 2] * c + Y[:, 3] * s, -Y[:, 2] * s + Y[:, 3] * c
