r"""Rigid plate tumbling in the vertical plane (supplement, "Control wing: quasi-steady force
model"). Conventions, forces and torques are drawn in :mod:`flexwing.models.aero`.

Balance laws (no added mass, as in the paper):

.. math::

    m \frac{d\mathbf{v}}{dt} = m \mathbf{g} + \mathbf{F}_L + \mathbf{F}_R + \mathbf{F}_D,
    \qquad I \ddot\theta = T_L - T_D

State ``y`` (SI)::

    y = [x, z, v_x, v_z, theta, thetadot]

    x, z      position of the centre of mass (m), z up, released at (0, 0)
    v_x, v_z  its velocity (m/s) in the lab frame
    theta     pitch of the chord from the horizontal (rad), counter-clockwise
    thetadot  tumbling rate (rad/s), counter-clockwise positive

Parameters ``p``: a :class:`Params` built by :func:`params`; ``rhs`` is compiled by numba and
``compiled.reference(rhs)`` is the same source run as plain Python (see
:mod:`flexwing.base.compiled`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from flexwing.base.compiled import difference_step, jit, register
from flexwing.models.aero import coefficient_constants, lift_drag
from flexwing.paper.constants import PAPER, Paper
from flexwing.paper.designs import Wing, check_positive, control

STATE = ("x", "z", "vx", "vz", "theta", "thetadot")
ATOL = (1e-10,) * 6  # absolute tolerance per state (SI)


class Params(NamedTuple):
    """Parameters of :func:`rhs` (SI)."""

    m: float          #: mass
    I: float          #: moment of inertia about the spanwise axis
    kF: float         #: :math:`\rho L W / 2`, translational force factor
    #: :math:`\rho L C_R W^2 / 2`, rotational lift factor:
    #: :math:`F_R = k_R \dot\theta v_\perp`
    kR: float
    kT: float         #: e W, lift-torque arm
    kD: float         #: :math:`\mu \rho L W^4`, dissipative-torque factor
    g: float          #: gravity
    form: int         #: coefficient form, ``aero.FORM_CODES`` (for ``aero.lift_drag``)
    C_Lf: float       #: amplitude of the lift curve
    C_D: float        #: broadside drag coefficient
    C_D0: float       #: drag coefficient at zero incidence
    #: :math:`c_D` loses ``k_induced`` :math:`c_L^2` (induced-drag cut; 0 in the paper's model)
    k_induced: float


def params(wing: Wing, paper: Paper | None = None, form: str | None = None,
           I: float | None = None) -> Params:
    """The parameters of :func:`rhs` for ``wing`` (``I`` overrides its inertia)."""
    paper = paper or wing.paper
    ae, mat = paper.aero, paper.materials
    # the aerodynamic coefficients and rho are checked when the Paper is built
    rho = mat.rho
    L, W = wing.L, wing.W
    m = check_positive("m", wing.mass)
    I = check_positive("I", wing.I if I is None else I)
    return Params(float(m), float(I), float(rho * L * W / 2),
                  float(rho * L * ae.C_R * W**2 / 2), float(ae.e * W),
                  float(ae.mu * rho * L * W**4), float(mat.g),
                  *coefficient_constants(paper, form))


@jit
def rhs(t, y, p):
    """Time derivative of the state ``y`` (see module docstring)."""
    vx, vz, th, om = y[2], y[3], y[4], y[5]
    c, s = math.cos(th), math.sin(th)
    alpha = math.atan2(-vx * s + vz * c, vx * c + vz * s)
    c_L, c_D = lift_drag(alpha, p.form, p.C_Lf, p.C_D, p.C_D0, p.k_induced)
    sp = math.hypot(vx, vz)
    kd, kl = p.kF * c_D * sp, p.kF * c_L * sp
    fx = -kd * vx + kl * vz - p.kR * om * vz
    fz = -kd * vz - kl * vx + p.kR * om * vx
    torque = -p.kT * kl * sp - p.kD * om * abs(om)
    return np.array([vx, vz, fx / p.m, fz / p.m - p.g, om, torque / p.I])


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
    """The control wing's parameters (for compiling ahead and for tests)."""

    return params(control())


def initial_state(paper: Paper = PAPER):
    r"""Released at rest, edge-on: :math:`\theta(0) = -90^\circ + \epsilon`."""
    return [0.0, 0.0, 0.0, 0.0, paper.release.theta0, 0.0]
