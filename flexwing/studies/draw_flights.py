r"""The measurement rows' own flights under the posterior draws that the band grids do not hold:
the release-angle test (``flight.ic_independent``), the mass factor of a rigid control that
flies the paper's 15 % farther (``flight.half_weight``) and the (:math:`L_r/L`, :math:`W_r/W`)
design map (``chord.optimal_design``, ``chord.optimal_tips``, ``chord.optimal_min_I``).

Each draw of :func:`flexwing.studies.calibration.predictive` that can fly (weight > 0; the same
draws as :mod:`flexwing.studies.bands`) flies what the row's own computation flies
(:mod:`flexwing.registry.checks`), with its own coefficients :math:`\theta` and from its own
release height H = H_glide + d, at the calibration's tolerance (``calibration.RTOL``):

* ``"release"``: the control released at :math:`\epsilon` = ``RELEASE_ANGLES`` (0.7, 3 and
  10 deg), each a fall of ``LONG_FALL`` = 6 m read by the phase-locked terminal window
  (:func:`flexwing.registry.checks.terminal_with_release_angle`), under every
  ``RELEASE_STRIDE``-th draw;
* ``"mass"``: the root search of :func:`flexwing.registry.checks.mass_factor_for_gain`: the
  factor on the control's mass (and so on its moment of inertia) that lengthens its range from
  the draw's H by the quoted gain (1.15 m over 1 m), bracketed in [0.5, 1], to ``MASS_XTOL``;
* ``"map"``: the design map of :func:`flexwing.flight.sweeps.map_row` (tips flexible, middle
  thick) on ``MAP_BAND_LAMBDAS`` x ``MAP_BAND_WIDTHS``, under every ``MAP_STRIDE``-th draw.

The named choices of this module are the design map's and the two strides (stated, with
their reasons and their computed consequences, in the calibration chapter). The band map: of
the built part of ``MAP_GRID`` (the values the rows read), every other value counted down
from 1 on both axes, and on the :math:`W_r/W` axis also the smallest (the design of least
moment of inertia, which the rows compare with; I depends on :math:`W_r/W` only). It
therefore leaves out the full map's stiffest flexible tips, the :math:`L_r/L` next below 1:
there a tip wing's range differs from the rigid wing's by an amount of the order of the band
flights' integration noise (the chapter computes both), too little for one draw's flights to
order the two reliably. Every ``MAP_STRIDE``-th draw flies the map and every
``RELEASE_STRIDE``-th the release angles, to keep the flights inside the calibration's time
budget; each band's printed digits come from its own bootstrap error over its draws
(:func:`flexwing.studies.calibration.rounded_quantiles`).

A flight that fails keeps its reason in ``status`` and gives no value: the draw's measure is
then NaN (a mass search whose bracket does not change sign, a release whose wing does not
tumble), and the band is taken over the draws that give one (``checks.band_95``).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from flexwing.base import errors
from flexwing.base.cache import persistent
from flexwing.flight import metrics, simulate
from flexwing.paper import designs, quoted
from flexwing.studies import bands, calibration
from flexwing.studies.paper import LONG_FALL, MAP_GRID

#: deg: the release angles of ``flight.ic_independent`` (``checks.INITIAL_CONDITION_VARIANTS``).
RELEASE_ANGLES = (0.7, 3.0, 10.0)
MASS_BRACKET = (0.5, 1.0)  # the mass factor's bracket (lighter still, the wing flutters)
#: The band's root searches stop at 1e-6 (the row's own at 1e-4, its recorded resolution): a
#: quantile of the draws' roots is printed at the digits its bootstrap error supports, and a
#: root known only to 1e-4 could move an end that lies near a rounding edge (two or so more
#: flights a search).
MASS_XTOL = 1e-6
#: The band's design map (see the module docstring): of MAP_GRID's built values (>= 0.25),
#: every other one counted down from 1 on both axes, and on the :math:`W_r/W` axis also the
#: smallest (the least moment of inertia, which the rows compare with: I depends on
#: :math:`W_r/W` only).
MAP_BAND_LAMBDAS = MAP_GRID[4::2]
MAP_BAND_WIDTHS = (MAP_GRID[3],) + MAP_GRID[4::2]
MAP_STRIDE = 4  # every MAP_STRIDE-th flown draw flies the band map
#: every RELEASE_STRIDE-th flown draw flies the release angles (the row's band is printed at
#: the row's own resolution; the chapter compares the changes the draws measure with it)
RELEASE_STRIDE = 2
KINDS = ("release", "mass", "map")


def quoted_gain() -> float:
    """The gain the mass factor must give: quoted tip-wing range over the control's, minus 1."""
    return quoted.value("flight.tips075.range") / quoted.value("flight.control.range") - 1


def _release_one(i, theta, H, eps) -> dict:
    paper = calibration.paper_for(theta)
    paper = replace(paper, release=replace(paper.release, epsilon=math.radians(eps)))
    row = {"draw": i, "epsilon": eps, "status": "ok", "beta": math.nan, "V": math.nan,
           "Omega": math.nan}
    wing = designs.control(paper)
    try:
        f = simulate.fly(wing, H=LONG_FALL, paper=paper, rtol=calibration.RTOL)
        term = metrics.terminal(f.df, wing.W, wing.V_g)
    except (errors.FlightError, ValueError) as exc:
        row["status"] = f"{type(exc).__name__}: {exc}"
        return row
    row.update(beta=float(term["beta"]), V=float(term["V"]), Omega=float(term["Omega"]))
    return row


def _mass_one(i, theta, H) -> dict:
    paper = calibration.paper_for(theta)
    row = {"draw": i, "status": "ok", "factor": math.nan, "flights": 0}
    gain = quoted_gain()

    def fly(f):
        p = replace(paper, planform=replace(paper.planform, m=paper.planform.m * f))
        row["flights"] += 1
        return simulate.fly(designs.control(p), H=H, paper=p, rtol=calibration.RTOL).range

    try:
        base = fly(1.0)
        row["factor"] = float(brentq(lambda f: fly(f) / base - 1 - gain, *MASS_BRACKET,
                                     xtol=MASS_XTOL))
    except (errors.FlightError, ValueError) as exc:  # ValueError: no sign change in [0.5, 1]
        row["status"] = f"{type(exc).__name__}: {exc}"
    return row


def _map_one(i, theta, H, lam, wr) -> dict:
    """One design of the band map under one draw, as :func:`flexwing.flight.sweeps.map_row`."""
    paper = calibration.paper_for(theta)
    I = designs.tips_with_thick_middle_I(lam, wr, paper)
    wing = designs.flexible_tips(lam, paper) if lam < 1 else designs.thick_middle(wr, paper)
    row = {"draw": i, "L_r/L": lam, "W_r/W": wr,
           "I_star": I / (paper.materials.rho * wing.L * wing.W**4), "status": "ok",
           "range": math.nan}
    try:
        row["range"] = simulate.fly(wing, I=I, H=H, paper=paper, rtol=calibration.RTOL).range
    except errors.FlightError as exc:
        row["status"] = f"{type(exc).__name__}: {exc}"
    return row


_ONE = {"release": _release_one, "mass": _mass_one, "map": _map_one}


def _run(task) -> dict:
    kind, *args = task
    return {"kind": kind, **_ONE[kind](*args)}


def tasks() -> list:
    r"""(kind, draw, :math:`\theta`, H, ...) of every flight task, the longest (the mass
    searches, about ten flights each) first, so that the last tasks on the cores are short
    ones."""
    draws = bands._draws()
    th = [(int(d["draw"]), [float(d[n]) for n in calibration.PARAMETERS], float(d["H"]))
          for _, d in draws.iterrows()]
    out = [("mass", *t) for t in th]
    out += [("release", *t, eps) for t in th[::RELEASE_STRIDE] for eps in RELEASE_ANGLES]
    out += [("map", *t, lam, wr) for t in th[::MAP_STRIDE] for lam in MAP_BAND_LAMBDAS
            for wr in MAP_BAND_WIDTHS]
    return out


@persistent
def flights() -> dict:
    """{kind: table} of ``KINDS``, one row per flight task (a mass search per draw), each with
    the draw's index, its posterior ``weight`` (0 for a failed task, whose reason is in
    ``status``) and the values the row's measure reads. One process pool over all cores
    (:func:`flexwing.studies.calibration.pmap`) for all three."""
    rows = calibration.pmap(_run, tasks())
    w = bands._draws().set_index("draw")["weight"]
    out = {}
    for kind in KINDS:
        df = pd.DataFrame([r for r in rows if r["kind"] == kind]).drop(columns="kind")
        df["weight"] = np.where(df["status"] == "ok", df["draw"].map(w), 0.0)
        out[kind] = df
    return out


PREFILL = [("calibration bands: release angles, mass factor, design map", flights, (), True)]
