r"""Wind-tunnel data and the tip-flutter extension of the articulated model.

The paper's wind tunnel (supplement, "Low-speed wind tunnel"; main text, "Flutter-induced
drag reduction") measures the circulation :math:`\Gamma` of the tip vortex of half-wings held at an
angle of attack :math:`\alpha = 9-24^\circ`. With weak flutter (V = 1 m/s) the data collapse on the
master curve :math:`\Gamma / (V W) = 0.88 \sin(\alpha)`; with strong flutter (V = 2 m/s) they lie
10-30 % below it. Only these quoted numbers are used; no measured point is drawn.

Model extension (flexwing's, beyond the paper). Induced drag grows as the square of the
circulation. flexwing assumes:

1. the rigid-wing fit already contains the rigid wing's induced drag,
   :math:`c_{Di} = c_L^2 / (\pi \mathrm{AR})`, AR = L / W (elliptic loading);
2. tip flutter of amplitude A reduces the tip circulation by a deficit
   :math:`d(A) = d_{\text{max}}` min(1, :math:`A / A_{\text{max}}`), with
   :math:`d_{\text{max}} = 30` % (the largest deficit quoted) reached at :math:`A_{\text{max}} = 30`
   mm (the top of the quoted flutter range at V = 2 m/s);
3. the induced drag of every section then falls by 1 - (1 - d)^2;
4. A is the tip-deflection amplitude :math:`L_f/2 \lvert \sin \gamma\rvert` of the same design flown
   without the extension (one pass, so the drag change does not feed back on the flutter).

Nothing in the extension is fitted to flight data.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from flexwing.base.cache import persistent
from flexwing.flight import simulate
from flexwing.models import aero
from flexwing.paper import designs, quoted
from flexwing.paper.constants import PAPER, Paper
from flexwing.studies.paper import control_flight, terminal_state

MASTER_SLOPE_KEY = "tunnel.master"


def master_curve(alpha):
    r""":math:`\Gamma / (V W) = 0.88 \sin(\alpha)` (:math:`\alpha` in rad)."""
    return quoted.value(MASTER_SLOPE_KEY) * np.sin(alpha)


def deficit_band():
    """(low, high) fractional deficit quoted for strong flutter (0.10, 0.30)."""
    lo, hi = quoted.value("tunnel.deficit_band")
    return lo / 100, hi / 100


def reynolds_table(paper: Paper = PAPER) -> list[dict]:
    """Reynolds numbers of the tunnel's speeds and of the flights."""
    lo, hi = quoted.value("tunnel.speed_range")
    flo, fhi = quoted.value("flight.V")
    rows = [
        ("tunnel, lowest fan setting", lo), ("tunnel, highest fan setting", hi),
        ("PIV, weak flutter", quoted.value("tunnel.V_weak")),
        ("PIV, strong flutter", quoted.value("tunnel.V_strong")),
        ("smoke visualisation", quoted.value("tunnel.V_visual")),
        ("flights, slowest quoted", flo), ("flights, fastest quoted", fhi),
        ("control wing, rigid model (terminal)", terminal_state()["V"]),
        ("velocity scale V_g", designs.control(paper).V_g),
    ]
    return [{"case": c, "V (m/s)": v, "Re = V W / nu": aero.reynolds(v, paper)} for c, v in rows]


def circulation_deficit(amplitude: float) -> float:
    r""":math:`d(A) = d_{\text{max}}` min(1, :math:`A / A_{\text{max}}`) (assumption 2)."""
    d_max = deficit_band()[1]
    A_max = quoted.value("tunnel.flutter_range")[1] * 1e-3
    if not (math.isfinite(amplitude) and amplitude >= 0):
        raise ValueError(f"amplitude = {amplitude!r} is outside the allowed range [0, inf) m")
    return d_max * min(1.0, amplitude / A_max)


def induced_drag_cut(amplitude: float) -> float:
    """Fraction of induced drag removed, 1 - (1 - d)^2 (assumption 3)."""
    return 1.0 - (1.0 - circulation_deficit(amplitude)) ** 2


def tip_amplitude(flight) -> float:
    r"""Tip-deflection amplitude :math:`L_f/2 \lvert \sin \gamma\rvert` over the second half of a
    flight (m)."""
    df = flight.df
    late = df["t"] >= df["t"].iloc[-1] / 2
    return float(flight.wing.L_f / 2 * np.abs(np.sin(df["gamma"][late])).max())


def extension_row(lam: float) -> dict:
    """Range of a tip-flexible wing without and with the flutter extension."""
    wing = designs.flexible_tips(lam)
    base = simulate.fly(wing)
    A = tip_amplitude(base)
    cut = induced_drag_cut(A)
    ext = simulate.fly(wing, induced_drag_cut=cut)
    return {"L_r/L": lam, "tip amplitude (mm)": A * 1e3, "circulation deficit":
            circulation_deficit(A), "induced drag cut": cut, "range, model (m)": base.range,
            "range, with extension (m)": ext.range}


EXTENSION_GRID = tuple(round(0.05 * k, 2) for k in range(1, 20))


@persistent
def flutter_extension(ratios=EXTENSION_GRID):
    """Range of tip-flexible wings with and without the tip-flutter extension."""
    return pd.DataFrame([extension_row(r) for r in ratios])


def flutter_extension_best_gain() -> float:
    """Best range with the extension over the control's range."""
    df = flutter_extension()
    return float(df["range, with extension (m)"].max() / control_flight().range)


def flutter_extension_bounds(ratio: float = 0.75) -> dict:
    r"""What the tip-flutter extension can do at most, and what its lift-holding assumption
    leaves out, for the tip-flexible wing at ``ratio`` (flights from H, articulated model).

    * ``c_Di_max``: the largest elliptic induced-drag coefficient :math:`c_L^2/(\pi \mathrm{AR})` of
      the fitted lift curve, against the broadside :math:`C_D`: the whole term the extension can
      remove;
    * ``range_no_induced``: the range with (almost) all of it removed and the lift held;
    * ``range_lift_cut``: the range when the largest quoted circulation deficit d also removes
      the fraction d of the lift (tip-vortex circulation = bound circulation), induced drag
      falling as (1 - d)^2 with it (cut 1 - (1 - d)^2 of the rigid fit's induced drag, lift
      curve scaled by 1 - d);
    * ``range_model``: the range without the extension.
    """
    wing = designs.flexible_tips(ratio)
    d = deficit_band()[1]
    c_Di = PAPER.aero.C_L**2 * aero.induced_drag_factor()
    base = simulate.fly(wing).range
    none = simulate.fly(wing, induced_drag_cut=0.999).range
    # with c_L scaled by (1 - d), the fit's induced term k c_L^2 must lose 1 - (1-d)^2 of its
    # rigid value: a cut of [1 - (1-d)^2] / (1-d)^2 of the scaled c_L^2 (capped below 1)
    cut = min(0.999, (1 - (1 - d) ** 2) / (1 - d) ** 2)
    lift = simulate.fly(wing, paper=PAPER.with_aero(C_L=PAPER.aero.C_L * (1 - d)),
                        induced_drag_cut=cut).range
    return {"ratio": ratio, "deficit": d, "c_Di_max": c_Di, "C_D": PAPER.aero.C_D,
            "range_model": base, "range_no_induced": none, "range_lift_cut": lift,
            "cut_capped": cut >= 0.999}
