r"""One-hinge model of a clamped flexible part (supplement, "Measuring wing's stiffness and
damping parameters")::

     clamp |=========\  gamma          a rigid pane of length L_hat, one sheet thick, hinged at
           |          \                the clamp with a torsional spring K = 4 E J / L_hat and a
           |           o tip           damper k_s; tip deflection zeta = L_hat sin(gamma)

    I_x gammaddot + k_s gammadot + K gamma = 0,     I_x = sigma_f W L_hat^3 / 3

released at rest from a tip deflection zeta_0. Gravity and air are left out, as in the paper's
fit of k_s ("all dissipation sources other than aerodynamic" are lumped into k_s).

State ``y = [gamma, gammadot]``; parameters ``p = (I_x, K, k_s)``.
"""

from __future__ import annotations

import math

STATE = ("gamma", "gammadot")


def rhs(t, y, p):
    I_x, K, k_s = p
    return [y[1], -(K * y[0] + k_s * y[1]) / I_x]


def natural_frequency(p) -> float:
    """Undamped natural frequency sqrt(K / I_x) (rad/s)."""
    I_x, K, _ = p
    return math.sqrt(K / I_x)


def damping_ratio(p) -> float:
    """zeta = k_s / (2 sqrt(K I_x))."""
    I_x, K, k_s = p
    return k_s / (2 * math.sqrt(K * I_x))
