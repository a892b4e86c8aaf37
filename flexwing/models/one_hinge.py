r"""One-hinge model of a clamped flexible part (supplement, "Measuring wing's stiffness and
damping parameters")::

     clamp |=========\  gamma          a rigid pane of length L_hat, one sheet thick, hinged at
           |          \                the clamp with a torsional spring K = 4 E J / L_hat and a
           |           o tip           damper k_s; tip deflection zeta = L_hat sin(gamma)

.. math::

    I_x \ddot\gamma + k_s \dot\gamma + K \gamma = 0, \qquad I_x = \sigma_f W \hat L^3 / 3

released at rest from a tip deflection :math:`\zeta_0`. Gravity and air are left out, as in the
paper's fit of :math:`k_s` ("all dissipation sources other than aerodynamic" are lumped into
:math:`k_s`).

State ``y = [gamma, gammadot]``; parameters :class:`Params` ``(I_x, K, k_s)``, built by
:func:`params` for a one-sheet part of length :math:`\hat L`. ``rhs`` is compiled by numba;
``compiled.reference(rhs)`` is the same source as plain Python.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from flexwing.base.compiled import difference_step, jit, register
from flexwing.paper.constants import PAPER, Paper
from flexwing.paper.designs import check_positive

STATE = ("gamma", "gammadot")


class Params(NamedTuple):
    """Parameters of :func:`rhs` (SI)."""

    I_x: float  #: moment of inertia of the pane about the clamp
    K: float    #: hinge stiffness :math:`4 E J / \hat L`
    k_s: float  #: hinge damping


@jit
def rhs(t, y, p):
    return np.array([y[1], -(p.K * y[0] + p.k_s * y[1]) / p.I_x])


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


def params(L_hat: float, *, rho_s: float | None = None, paper: Paper = PAPER,
           added_mass: bool = False) -> Params:
    r""":math:`(I_x, K, k_s)` of a one-sheet part of length :math:`\hat L` (m):
    :math:`I_x = \rho_s h_f W \hat L^3 / 3`, :math:`K = 4 E J / \hat L` with
    :math:`J = W h_f^3 / 12`, :math:`k_s = k_s' \hat L` (:math:`k_s'` the damping per length).

    ``added_mass=True`` adds the air's added inertia of the moving sheet, :math:`m_a W \hat L^3 / 3`
    with :math:`m_a` the strip estimate of :func:`flexwing.models.coupled.strip_added_mass` (the
    coupled model's option, named there once): the pane "with air added mass" of the
    stiffness and tunnel chapters. The default is the paper's one-hinge model, in vacuo."""
    mat, W = paper.materials, paper.planform.W
    L_hat = check_positive("L_hat", L_hat)
    if not isinstance(added_mass, bool):
        raise ValueError(f"added_mass = {added_mass!r}; the allowed values are True, False")
    rho_s = mat.rho_s if rho_s is None else check_positive("rho_s", rho_s)
    I_x = rho_s * mat.h_f * W * L_hat**3 / 3
    if added_mass:
        from flexwing.models.coupled import strip_added_mass

        I_x += strip_added_mass(paper) * W * L_hat**3 / 3
    K = 4 * mat.E * (W * mat.h_f**3 / 12) / L_hat
    k_s = paper.hinge.k_s_per_length * L_hat
    return Params(float(I_x), float(K), float(k_s))


def example_params() -> Params:
    """A 30 mm one-sheet part (for compiling ahead and for tests)."""
    return params(30e-3)


def natural_frequency(p) -> float:
    r"""Undamped natural frequency :math:`\sqrt{K / I_x}` (rad/s)."""
    return math.sqrt(p.K / p.I_x)


def damping_ratio(p) -> float:
    r""":math:`\zeta = k_s / (2 \sqrt{K I_x})`."""
    return p.k_s / (2 * math.sqrt(p.K * p.I_x))
