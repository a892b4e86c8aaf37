"""Perturbed numerics: the one place where a run can be made to differ in its last bits.

A number the book prints must not depend on the CPU, the core count or the last bits of the
arithmetic. To prove it, every integration in flexwing asks this module for its initial state,
its relative tolerance and its integrator, and ``make perturb``
(``tools/perturb_check.py``) evaluates the registry once under each perturbation below and fails
when a printed digit or a verdict moves.

``FLEXWING_PERTURB`` selects the perturbation (unset or empty: none):

* ``state``    every initial state moved by 1e-13 relative (component i by
               ``(-1)^i 1e-13 |y_i|``; a component that is exactly 0 by 1e-13 times the largest
               component of the state), the size of a few rounding errors of a long computation;
* ``rtol``     every relative tolerance multiplied by 1.03, and every fixed step shortened by
               the same 3 % (the integrator takes other steps);
* ``lsoda``    every flight is integrated by LSODA (scipy's ``odeint``, variable-order Adams
               and BDF with its own step control) instead of the compiled DOP853
               (:mod:`flexwing.flight.integration`): another method altogether.

The value enters the study cache's key (``flexwing.base.cache._environment_tag``), so perturbed
results are kept apart from the normal ones. This module imports nothing from flexwing.
"""

from __future__ import annotations

import os

import numpy as np

MODES = ("state", "rtol", "lsoda")
STATE_SHIFT = 1e-13  # relative move of an initial state
RTOL_FACTOR = 1.03  # factor on a relative tolerance (and on the number of fixed steps)


def mode() -> str:
    """The active perturbation ("" for none); ValueError for an unknown one."""
    m = os.environ.get("FLEXWING_PERTURB", "").strip().lower()
    if m and m not in MODES:
        raise ValueError(f"FLEXWING_PERTURB = {m!r}; the allowed values are {MODES} or unset")
    return m


def state(y0) -> np.ndarray:
    """The initial state ``y0`` as the integration should start from it (a new float array)."""
    y = np.array(y0, dtype=float)
    if mode() != "state" or y.size == 0:
        return y
    scale = np.where(y != 0.0, np.abs(y), np.max(np.abs(y)) or 1.0)
    sign = np.where(np.arange(y.size) % 2 == 0, 1.0, -1.0).reshape(y.shape)
    return y + sign * STATE_SHIFT * scale


def rtol(value: float) -> float:
    """The relative tolerance to use in place of ``value``."""
    return value * RTOL_FACTOR if mode() == "rtol" else value


def steps(n: int) -> int:
    """The number of fixed steps to take in place of ``n`` (3 % more under ``rtol``)."""
    return int(round(n * RTOL_FACTOR)) if mode() == "rtol" else n


def lsoda() -> bool:
    """True under ``lsoda``: flights are integrated by LSODA, not by the compiled method."""
    return mode() == "lsoda"
