r"""Wing stiffness: cantilever beam theory, its inverse, and the one-hinge model.

Beam theory (Euler-Bernoulli cantilever, first mode; the stiffness section):

.. math::

    f_n &= \frac{\beta_1^2}{2\pi} \sqrt{\frac{E J}{\rho_s A \hat L^4}}, \quad \beta_1 = 1.8751
        \ (\cos x \cosh x = -1) \\
    J &= W h_f^3 / 12, \quad A = h_f W \quad \text{(one sheet bends)}

The paper prints A = h W and the density as :math:`\rho` (the air's symbol); flexwing uses the
bending sheet's own section and density, and registers both differences.

One-hinge model (:mod:`flexwing.models.one_hinge`): :math:`I_x = \sigma W \hat L^3 / 3` and
:math:`K = 4 E J / \hat L` give :math:`\omega_h^2 = 12 E J / (\sigma W \hat L^4)`, so that

    f_hinge :math:`/ f_{\text{beam}} = \sqrt{12} / \beta_1^2 = 0.98525`...

whatever the wing: the hinge model rings 1.5 % below the beam. That is the bound the tests
hold the simulated frequency to.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from flexwing.base import compiled, perturb
from flexwing.derive import scaling
from flexwing.models import one_hinge
from flexwing.paper.constants import PAPER, Paper
from flexwing.paper.designs import Wing, check_positive


def beam_frequency(L_hat: float, *, E: float | None = None, rho_s: float | None = None,
                   paper: Paper = PAPER) -> float:
    r"""First natural frequency :math:`f_n` (Hz) of a one-sheet cantilever of length :math:`\hat L`
    (m)."""
    mat, W = paper.materials, paper.planform.W
    E = mat.E if E is None else check_positive("E", E)
    rho_s = mat.rho_s if rho_s is None else check_positive("rho_s", rho_s)
    L_hat = check_positive("L_hat", L_hat)
    J, A = W * mat.h_f**3 / 12, mat.h_f * W
    b1 = scaling.clamped_free_eigenvalue()
    return b1**2 / (2 * math.pi) * math.sqrt(E * J / (rho_s * A * L_hat**4))


def modulus_from_frequency(f_n: float, L_hat: float, *, rho_s: float | None = None,
                           paper: Paper = PAPER) -> float:
    r"""Young's modulus E (Pa) that gives the measured first frequency :math:`f_n` (Hz): the inverse
    of :func:`beam_frequency`."""
    mat, W = paper.materials, paper.planform.W
    f_n, L_hat = check_positive("f_n", f_n), check_positive("L_hat", L_hat)
    rho_s = mat.rho_s if rho_s is None else check_positive("rho_s", rho_s)
    J, A = W * mat.h_f**3 / 12, mat.h_f * W
    b1 = scaling.clamped_free_eigenvalue()
    return (2 * math.pi * f_n / b1**2) ** 2 * rho_s * A * L_hat**4 / J


HINGE_OVER_BEAM = math.sqrt(12.0) / 1.8751040687119611**2


def hinge_frequency(L_hat: float, **kw) -> float:
    """Undamped frequency of the one-hinge model (Hz); ``added_mass=True`` (keyword of
    :func:`flexwing.models.one_hinge.params`) with the air's added inertia."""
    return one_hinge.natural_frequency(one_hinge.params(L_hat, **kw)) / (2 * math.pi)


def relax(L_hat: float, zeta0: float = 15e-3, *, t_end: float = 0.5, n: int = 4001,
          rho_s: float | None = None, paper: Paper = PAPER):
    r"""Tip deflection :math:`\zeta(t)` (m) of the one-hinge model released from rest at zeta0."""

    L_hat = check_positive("L_hat", L_hat)
    zeta0 = check_positive("zeta0", zeta0)
    if zeta0 >= L_hat:
        raise ValueError(f"zeta0 = {zeta0!r} is outside the allowed range (0, L_hat = {L_hat})")
    p = one_hinge.params(L_hat, rho_s=rho_s, paper=paper)
    t = np.linspace(0.0, check_positive("t_end", t_end), n)
    sol = solve_ivp(compiled.form(one_hinge.rhs), (0, t_end),
                    perturb.state([math.asin(zeta0 / L_hat), 0.0]), args=(p,),
                    t_eval=t, rtol=perturb.rtol(1e-10), atol=1e-12, method="DOP853")
    if not sol.success:
        raise RuntimeError(f"one-hinge relaxation failed at t = {sol.t[-1]:.4g} s: "
                           f"{sol.message}")
    return sol.t, L_hat * np.sin(sol.y[0])


def measured_frequency(t, zeta) -> float:
    """Mean frequency (Hz) from the zero crossings of a decaying oscillation."""
    s = np.sign(zeta)
    idx = np.nonzero(s[:-1] * s[1:] < 0)[0]
    if idx.size < 3:
        raise ValueError("fewer than three zero crossings: no frequency can be measured")
    tc = t[idx] - zeta[idx] * (t[idx + 1] - t[idx]) / (zeta[idx + 1] - zeta[idx])
    return 0.5 / float(np.mean(np.diff(tc)))


def log_decrement(t, zeta) -> float:
    """Mean logarithmic decrement between successive positive peaks."""
    i = np.nonzero((zeta[1:-1] > zeta[:-2]) & (zeta[1:-1] >= zeta[2:]) & (zeta[1:-1] > 0))[0] + 1
    if i.size < 2:
        raise ValueError("fewer than two peaks: no decrement can be measured")
    return float(np.mean(np.log(zeta[i[:-1]] / zeta[i[1:]])))


def part_table(wings) -> list[dict]:
    """Beam and hinge frequencies, the E each recovers, and the damping ratio, per wing."""
    rows = []
    for w in wings:
        if not isinstance(w, Wing) or w.L_hat <= 0:
            continue
        f_b = beam_frequency(w.L_hat)
        p = one_hinge.params(w.L_hat)
        f_h = one_hinge.natural_frequency(p) / (2 * math.pi)
        rows.append({"design": w.name, "L_hat (mm)": w.L_hat * 1e3, "f_beam (Hz)": f_b,
                     "f_hinge (Hz)": f_h, "E from f_hinge (GPa)":
                     modulus_from_frequency(f_h, w.L_hat) / 1e9,
                     "damping ratio": one_hinge.damping_ratio(p),
                     **{f"{k}, in flight": v for k, v in flight_hinge(w).items()}})
    return rows


def pane_length(wing: Wing) -> float:
    r"""Length (m) of one moving pane from its hinge: :math:`L_f/2` for tips, L/2 for a flexible
    base (the half-wing about midspan), as in the articulated and coupled models."""
    if not isinstance(wing, Wing) or wing.L_hat <= 0:
        raise ValueError(f"wing = {wing!r} has no hinge; the allowed designs are spanwise wings "
                         "with L_r/L in (0, 1)")
    return wing.L_f / 2 if wing.family == "flexible_tips" else wing.L / 2


def added_inertia(wing: Wing) -> float:
    r"""The air's added inertia of one moving pane about its hinge (kg m²), :math:`m_a W l^3 / 3`
    with l = :func:`pane_length` and :math:`m_a` the strip estimate
    (:func:`flexwing.models.coupled.strip_added_mass`): the coupled model's ``added_mass``
    option, per pane."""
    from flexwing.models.coupled import strip_added_mass

    return strip_added_mass(wing.paper) * wing.W * pane_length(wing) ** 3 / 3


def air_effect(wing: Wing) -> dict:
    r"""How the air's added mass changes a wing's hinge as flown: {"in vacuo": flight_hinge,
    "with air added mass": flight_hinge(added_mass=True), "frequency ratio", "added / pane
    inertia"}. Frequency and damping ratio both scale as :math:`\sqrt{I_x / (I_x + I_a)}`."""
    vac, air = flight_hinge(wing), flight_hinge(wing, added_mass=True)
    return {"in vacuo": vac, "with air added mass": air,
            "frequency ratio": air["f_hinge (Hz)"] / vac["f_hinge (Hz)"],
            "added / pane inertia": added_inertia(wing) / float(wing.I_x)}


def flight_hinge(wing: Wing, added_mass: bool = False) -> dict:
    r"""Frequency and damping ratio of a wing's hinge *as flown* in the articulated model.

    The stiffness section's one-hinge model clamps one sheet of length :math:`\hat L` and lets it
    ring alone; that is what :func:`part_table`'s ``f_hinge`` and ``damping ratio`` describe, and
    for a lone sheet :math:`\zeta = k_s / (2 \sqrt{K I_x})` does not depend on :math:`\hat L`. In
    flight the pane of a flexible base carries its rigid outer part (``Wing.I_x``, the half-wing
    about midspan), so its :math:`I_x` is larger, its frequency lower and its damping ratio smaller;
    the tips' pane is the lone sheet, at the flight's sheet density (``Wing.rho_eff``, the measured
    mass). Returns {"f_hinge (Hz)", "damping ratio"} of :math:`(I_x, K, k_s)` = (``wing.I_x``,
    ``wing.K``, ``wing.k_s``); ``added_mass=True`` adds the pane's air added inertia
    (:func:`added_inertia`) to :math:`I_x`.
    """
    if not isinstance(wing, Wing) or wing.L_hat <= 0:
        raise ValueError(f"wing = {wing!r} has no hinge; the allowed designs are spanwise wings "
                         "with L_r/L in (0, 1)")
    if not isinstance(added_mass, bool):
        raise ValueError(f"added_mass = {added_mass!r}; the allowed values are True, False")
    I_x = float(wing.I_x) + (added_inertia(wing) if added_mass else 0.0)
    p = one_hinge.Params(I_x, float(wing.K), float(wing.k_s))
    return {"f_hinge (Hz)": one_hinge.natural_frequency(p) / (2 * math.pi),
            "damping ratio": one_hinge.damping_ratio(p)}
