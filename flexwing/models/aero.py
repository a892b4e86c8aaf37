r"""Quasi-steady aerodynamics of a tumbling plate (supplement, "Control wing: quasi-steady
force model"), with flexwing's sign conventions.

Frames and angles (the wing tumbles in the vertical (x, z) plane, z up)::

              z                     x_hat = ( cos theta, sin theta)   chord
              ^     z_hat           z_hat = (-sin theta, cos theta)   plate normal
              |    \    x_hat
              |     \  /            theta   pitch of the chord from e_x, counter-clockwise
              |      \/ theta       thetadot > 0: counter-clockwise (leading edge turning up
              +-----------> x                   for a wing moving towards +x: "backspin")

    v = v (cos alpha x_hat + sin alpha z_hat),   alpha = atan2(v . z_hat, v . x_hat)
    v_perp = v rotated by +90 deg = (-v_z, v_x)

Forces (per wing of span L and chord W):

.. math::

    \mathbf{F}_D &= -\tfrac12 \rho L W c_D(\alpha) \lvert\mathbf{v}\rvert \mathbf{v}
        \qquad \text{drag, along } -\mathbf{v} \\
    \mathbf{F}_L &= -\tfrac12 \rho L W c_L(\alpha) \lvert\mathbf{v}\rvert \mathbf{v}_\perp
        \qquad \text{translational lift} \\
    \mathbf{F}_R &= +\rho L \Gamma_R \mathbf{v}_\perp, \quad \Gamma_R = C_R W^2 \dot\theta / 2
        \qquad \text{rotational lift}

The printed rotational lift, ``F_R = -F_R v_perp/|v|``, points along ``-v_perp``: for a wing
moving towards +x with backspin it would push the wing *down*. Kutta-Joukowski with the
circulation the spin induces gives lift *up* (the Magnus sense), so flexwing uses the sign
above. With ``c_L = C_L sin 2 alpha`` the translational lift of a plate pitched nose-up is up.

Torques about the spanwise axis (positive counter-clockwise):

.. math::

    T_L &= -e W F_L(\alpha), \quad F_L(\alpha) = \tfrac12 \rho L W c_L(\alpha) v^2
        \ \text{(signed)} \\
    T_D &= \mu \rho L W^4 \dot\theta \lvert\dot\theta\rvert, \quad I \ddot\theta = T_L - T_D

The printed torque ``e W F_L alpha/|alpha|`` leaves the sign rule open. flexwing's rule is the
physical one: the centre of pressure lies ahead of mid-chord, so the lift torque turns the
plate broadside to the flow (:math:`\lvert\alpha\rvert` grows towards 90°) whatever edge leads.

Coefficient curves (``FORMS``), each :math:`\pi`-periodic in :math:`\alpha` and with maxima
:math:`C_L` and :math:`C_D`:

* ``sinusoidal``:  :math:`c_L = C_L \sin 2a`,  :math:`c_D = C_{D0} \cos^2 a + C_D \sin^2` a  (the
  default);
* ``normal-force``: the force is normal to the plate, :math:`c_N = C_D \sin` a:
  :math:`c_L = (C_D/2) \sin 2a` (its maximum is tied to :math:`C_D/2`, not :math:`C_L`),
  :math:`c_D = C_{D0} \cos^2 a + C_D \sin^2` a;
* ``early-stall``: lift peaks at 35.3 deg, :math:`c_L = C_L \sin 2a \lvert \cos a\rvert / 0.7698`,
  same :math:`c_D`.

:math:`C_{D0}` is the skin-friction floor at zero incidence (``Assumptions.C_D0_from_blasius``).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from flexwing.base import validate
from flexwing.base.compiled import jit
from flexwing.paper.constants import COEFFICIENT_FORMS, PAPER, Paper

FORMS = COEFFICIENT_FORMS
_A_PEAK = math.atan(math.sqrt(0.5))  # 35.26 deg: maximum of sin 2a |cos a|
_EARLY_STALL_PEAK = 2 * math.sin(_A_PEAK) * math.cos(_A_PEAK) ** 2


def reynolds(V: float, paper: Paper = PAPER) -> float:
    r"""Chord Reynolds number :math:`V W / \nu` (infinite in inviscid air, :math:`\nu = 0`)."""
    nu = paper.assumptions.nu
    return math.inf if nu == 0 else V * paper.planform.W / nu


def C_D0(paper: Paper = PAPER) -> float:
    r"""Drag coefficient at zero incidence: laminar (Blasius) skin friction of both faces,
    :math:`2 \times 1.328 / \sqrt{\mathrm{Re}}`, at :math:`\mathrm{Re} = V W / \nu` with V the speed
    ``Assumptions.C_D0_speed`` (the paper's :math:`V_g` held fixed). It depends on W, :math:`\nu`
    and that speed only, not on g, :math:`\rho_s` or h; it is 0 without air :math:`(\rho = 0)`, in
    inviscid air :math:`(\nu = 0)` or when the floor is switched off."""
    ass = paper.assumptions
    if not ass.C_D0_from_blasius or paper.materials.rho == 0 or ass.nu == 0:
        return 0.0  # no air, or no viscosity: no skin friction
    return 2 * 1.328 / math.sqrt(reynolds(ass.C_D0_speed, paper))


def check_form(form: str) -> str:
    return validate.choice("coefficient form", form, FORMS)


#: Lift curve of each form: (amplitude taken from the paper's constants, shape in sin a, cos a).
#: The builtin ``abs`` works on floats and numpy arrays alike, so this one table feeds both the
#: scalar closure of the integrators and the array version of the blade elements.
_LIFT = {
    "sinusoidal": (lambda ae: ae.C_L, lambda s_, c_: 2 * s_ * c_),
    "normal-force": (lambda ae: ae.C_D, lambda s_, c_: s_ * c_),
    "early-stall": (lambda ae: ae.C_L, lambda s_, c_: 2 * s_ * c_ * abs(c_) / _EARLY_STALL_PEAK),
}


def _curves(paper: Paper, form: str | None, cd0: float | None, sin, cos):
    """``alpha -> (c_L, c_D)`` built from ``sin`` and ``cos`` (math or numpy)."""
    form = check_form(form or paper.assumptions.coefficient_form)
    amplitude, shape = _LIFT[form]
    C_Lf, C_D = amplitude(paper.aero), paper.aero.C_D
    cd0 = C_D0(paper) if cd0 is None else cd0

    def f(alpha):
        s_, c_ = sin(alpha), cos(alpha)
        return C_Lf * shape(s_, c_), cd0 * c_ * c_ + C_D * s_ * s_
    return f


def coefficients(alpha, paper: Paper = PAPER, form: str | None = None, cd0: float | None = None):
    r""":math:`(c_L, c_D)` at angle(s) of attack ``alpha`` (rad)."""
    return _curves(paper, form, cd0, np.sin, np.cos)(alpha)


def induced_drag_factor(paper: Paper = PAPER) -> float:
    r""":math:`1 / (\pi \mathrm{AR})` with AR = L / W: the induced drag
    :math:`c_L^2 / (\pi \mathrm{AR})` of an elliptic wing."""
    return paper.planform.W / (math.pi * paper.planform.L)


def _with_induced_cut(f, cut: float, paper: Paper):
    r"""Wrap ``f`` so that :math:`c_D` loses ``cut`` of the induced drag
    :math:`c_L^2/(\pi \mathrm{AR})`."""
    if cut == 0.0:
        return f
    validate.real("induced_drag_cut", cut, 0.0, 1.0, hi_open=True,
                  why="fraction of the induced drag removed")
    k = cut * induced_drag_factor(paper)

    def g(alpha):
        c_L, c_D = f(alpha)
        return c_L, c_D - k * c_L * c_L
    return g


def vector_coefficient_function(paper: Paper = PAPER, form: str | None = None,
                                induced_cut: float = 0.0):
    """``alpha array -> (c_L, c_D)`` with the constants bound once (for blade elements)."""
    return _with_induced_cut(_curves(paper, form, None, np.sin, np.cos), induced_cut, paper)


# ------------------------------------------------------------------- compiled coefficient forms
#: The integer code of each form in the models' parameter structures (``Params.form``).
FORM_CODES = {name: i for i, name in enumerate(FORMS)}


class Coefficients(NamedTuple):
    """What the compiled :func:`lift_drag` needs: the form's code and its constants."""

    form: int        #: FORM_CODES[form]
    C_Lf: float      #: amplitude of the lift curve (:math:`C_L`, or :math:`C_D` for "normal-force")
    C_D: float       #: broadside drag coefficient
    C_D0: float      #: drag at zero incidence
    #: ``induced_drag_cut`` :math:`/ (\pi \mathrm{AR})`:
    #: :math:`c_D` loses ``k_induced`` :math:`c_L^2`
    k_induced: float


def coefficient_constants(paper: Paper = PAPER, form: str | None = None,
                          induced_cut: float = 0.0) -> Coefficients:
    """The constants of ``form`` (default: ``Assumptions.coefficient_form``) for
    :func:`lift_drag`."""
    name = check_form(form or paper.assumptions.coefficient_form)
    amplitude, _ = _LIFT[name]
    if not (0.0 <= induced_cut < 1.0):
        raise ValueError(f"induced_drag_cut = {induced_cut!r} is outside the allowed range [0, 1)")
    k = induced_cut * induced_drag_factor(paper) if induced_cut != 0.0 else 0.0
    return Coefficients(FORM_CODES[name], float(amplitude(paper.aero)), float(paper.aero.C_D),
                        float(C_D0(paper)), float(k))


@jit
def lift_drag(alpha, form, C_Lf, C_D, C_D0, k_induced):
    r""":math:`(c_L, c_D)` at angle of attack ``alpha`` (rad) for the form of code ``form``: the
    same curves as :func:`coefficients` (``_LIFT``), written out so that numba can compile them."""
    s_, c_ = math.sin(alpha), math.cos(alpha)
    if form == 0:  # sinusoidal
        shape = 2 * s_ * c_
    elif form == 1:  # normal-force
        shape = s_ * c_
    else:  # early-stall
        shape = 2 * s_ * c_ * abs(c_) / _EARLY_STALL_PEAK
    c_L = C_Lf * shape
    c_D = C_D0 * c_ * c_ + C_D * s_ * s_
    if k_induced != 0.0:
        c_D = c_D - k_induced * c_L * c_L
    return c_L, c_D
