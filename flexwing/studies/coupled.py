"""Studies of the coupled articulated wing (flexwing's extension), side by side with
the paper's decoupled articulated model. The chapter ``book/coupled.md``, the claims registry
(rows with origin = "extension") and the tests share them; the sweeps use the disk cache.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
import pandas as pd
from scipy.integrate import odeint
from scipy.stats import spearmanr

from flexwing.base import errors, perturb
from flexwing.base.cache import persistent
from flexwing.flight import release, simulate, sweeps
from flexwing.models import coupled
from flexwing.paper import designs
from flexwing.paper.constants import PAPER
from flexwing.studies.paper import SPANWISE_GRID, control_flight, spanwise_sweep

GRID = SPANWISE_GRID
#: The decoupled model this chapter sets beside the coupled one: the articulated model with
#: flexwing's derived hinge terms (``articulated.HINGE_TERMS["derived"]``), which the coupled
#: model's hinge row reduces to when the body's motion is prescribed, so that the difference
#: between the two is the coupling alone. The paper's printed terms are a different reading.
DECOUPLED = "derived"


#: The load placements and air added-mass settings the sensitivity study flies (the coupled
#: model's two open choices, ``coupled.LOAD_POINTS`` and ``coupled.ADDED_MASS``):
#: {column name: (load_point, added_mass)}; the first is the model's default.
CASES = {
    "at O": (coupled.LOAD_POINT, coupled.ADDED_MASS),
    "at G": ("G", False),
    "over the elements": ("elements", False),
    "at O, added mass": ("O", True),
    "at G, added mass": ("G", True),
    "over the elements, added mass": ("elements", True),
}
_CASE = [CASES["at O"]]


class case:
    """Context in which :func:`sweep` (and every study and registry check that reads it) flies
    the coupled model with ``load_point`` and ``added_mass`` instead of the defaults."""

    def __init__(self, load_point: str, added_mass: bool):
        simulate.coupled_options({"load_point": load_point, "added_mass": added_mass})
        self.choice = (load_point, added_mass)

    def __enter__(self):
        self._before = _CASE[0]
        _CASE[0] = self.choice
        return self

    def __exit__(self, *exc):
        _CASE[0] = self._before


def sweep(family: str):
    """The coupled model over the spanwise grid (rows as flexwing.flight.sweeps.flight_row),
    with the load point and added mass of the current :class:`case` (the defaults outside
    one)."""
    return _sweep(family, *_CASE[0])


@persistent
def _sweep(family: str, load_point: str, added_mass: bool):
    return sweeps.sweep(family, GRID, model="coupled",
                        model_options={"load_point": load_point, "added_mass": added_mass})


def both(family: str) -> dict:
    """{"decoupled": the articulated sweep with ``DECOUPLED`` hinge terms, "coupled": this
    model's} for ``family``."""
    return {"decoupled": spanwise_sweep(family, DECOUPLED),
            "coupled": sweep(family)}


@functools.cache
def flight(family: str, ratio: float, model: str = "coupled"):
    """One flight from H under ``model`` ("coupled", or "articulated" with ``DECOUPLED``
    hinge terms)."""
    terms = DECOUPLED if model == "articulated" else None
    return simulate.fly(designs.Wing(family, ratio), model=model, hinge_terms=terms)


def _ok(df):
    return df[(df["status"] == "ok") & (df["ratio"] < 1)]


def max_range_ratio(families=designs.SPANWISE) -> float:
    """Largest range of a flexible design over the control's, coupled model."""
    ctrl = control_flight().range
    return max(float(_ok(sweep(f))["range"].max()) for f in families) / ctrl


def best_ratio(family: str) -> float:
    r""":math:`L_r/L` of the longest flight, the rigid :math:`L_r/L = 1` included (ties within 1 um
    go to the stiffer wing): the criterion of ``studies.paper.best_ratio``."""
    df = sweep(family)
    df = df[df["status"] == "ok"]
    top = df["range"].max()
    return float(df[df["range"] >= top - 1e-6]["ratio"].max())


def folded_count(family: str) -> int:
    """Designs of the grid whose hinge folds under the coupled model."""
    return int((sweep(family)["status"] != "ok").sum())


def fold_threshold(family: str = "flexible_base") -> float:
    r"""Largest :math:`L_r/L` of the grid that folds under the coupled model (0 when none does)."""
    bad = sweep(family)[sweep(family)["status"] != "ok"]
    return float(bad["ratio"].max()) if len(bad) else 0.0


def max_amplitude(family: str) -> float:
    r"""Largest :math:`\lvert \gamma\rvert` (deg, second half of each flight) over the grid, coupled
    model."""
    return float(_ok(sweep(family))["deflection_amplitude"].max())


def deflection_extreme(family: str, which: str) -> float:
    d = _ok(sweep(family))["deflection"]
    return float(d.min() if which == "min" else d.max())


RANGE_RESOLUTION = 1e-3  # m: a flight's range is converged to better than 1 mm (integration.RTOL)


def range_rank_correlation(family: str) -> float:
    r"""Spearman rank correlation of range with :math:`L_r/L` over the flying wings (control
    included): positive when range declines as flexibility grows. Ranges are compared at the
    resolution of a flight (``RANGE_RESOLUTION``), so that the near-rigid wings, whose ranges
    agree to far better than that, tie instead of being ordered by integration noise."""

    df = sweep(family)
    df = df[df["status"] == "ok"]
    rounded = np.round(df["range"].to_numpy() / RANGE_RESOLUTION)
    return float(spearmanr(df["ratio"], rounded).statistic)


@persistent
def turns(family: str, model: str = "coupled"):
    r"""Full turns :math:`\lvert\theta(\text{end}) - \theta(0)\rvert / 2\pi` of each flying design
    of the grid."""
    rows = []
    for r in GRID[:-1]:
        try:
            df = flight(family, r, model).df
            rows.append({"ratio": r, "turns": float(abs(df["theta"].iloc[-1]
                                                        - df["theta"].iloc[0]) / (2 * math.pi))})
        except errors.FlightError:
            rows.append({"ratio": r, "turns": math.nan})
    return pd.DataFrame(rows)


MIN_TURNS = 1.0  # a wing that never completes one full turn before landing does not tumble


def tumbling_onset(family: str = "flexible_base") -> float:
    r"""Smallest :math:`L_r/L` from which every stiffer wing of the grid tumbles (at least
    ``MIN_TURNS`` full turns before landing), coupled model."""
    df = turns(family)
    r, tumbles = df["ratio"].to_numpy(), (df["turns"] >= MIN_TURNS).to_numpy()
    if tumbles.all():
        return float(r.min())
    return float(r[r > r[~tumbles].max()].min())


def non_tumbling_range(family: str = "flexible_base") -> tuple:
    """(min, max) range (m) of the wings of the grid that do not tumble, coupled model."""
    df = turns(family)
    low = set(df[df["turns"] < MIN_TURNS]["ratio"])
    sw = sweep(family)
    rr = sw[sw["ratio"].isin(low)]["range"]
    return float(rr.min()), float(rr.max())


# --------------------------------------------------------------------- what coupling adds
def neglected_inertia(family: str, ratio: float) -> dict:
    r"""In the decoupled flight of a design: the largest and mean pane share of the tumbling
    inertia :math:`2 I_x \sin^2(\gamma) /` I, and the largest distance of the centre of mass from
    the reference point (mm) -- what the paper's model leaves out."""
    f = flight(family, ratio, "articulated")
    w = f.wing
    share = 2 * w.I_x * np.sin(f.df["gamma"].to_numpy()) ** 2 / w.I
    shift = 2 * w.S_x * np.abs(np.sin(f.df["gamma"].to_numpy())) / w.mass
    return {"max share": float(share.max()), "mean share": float(share.mean()),
            "max shift (mm)": float(shift.max() * 1e3)}


# ------------------------------------------------------------------------ mechanics checks
def no_damping_paper():
    r"""The paper's constants with the hinge damper removed :math:`(k_s = 0)`."""
    return dataclasses.replace(PAPER, hinge=dataclasses.replace(PAPER.hinge,
                                                                 k_s_per_length=0.0))


MECHANICS_STATE = (0.0, 0.0, 1.0, -0.5, 0.4, 30.0, 0.3, 0.0)  # SI: moving, tumbling, bent


def air_off_flight(family: str, ratio: float, t_end: float = 1.0, rtol: float = 1e-11,
                   y0=MECHANICS_STATE, stiffness_factor: float = 1.0):
    r"""(t, Y, p): the coupled wing with the air off and :math:`k_s = 0`, from a moving, tumbling
    and bent state, integrated by LSODA at ``rtol`` (atol = rtol / 10)."""

    w = designs.Wing(family, ratio, no_damping_paper())
    p = coupled.params(w, air=False, stiffness_factor=stiffness_factor)
    t = np.linspace(0.0, t_end, 2001)
    Y = odeint(coupled.rhs, perturb.state(y0), t, args=(p,), tfirst=True,
               rtol=perturb.rtol(rtol), atol=rtol / 10, mxstep=200000)
    return t, Y, p


@persistent
def conservation(family: str, ratio: float, rtol: float = 1e-11) -> dict:
    r"""Relative drift of the energy and of the angular momentum about the centre of mass,
    the centre of mass's fitted vertical acceleration, and how much the tumbling rate and
    :math:`\gamma` vary (the coupling at work), air off and :math:`k_s = 0`."""
    t, Y, p = air_off_flight(family, ratio, rtol=rtol)
    E, H = coupled.energy(Y, p), coupled.angular_momentum(Y, p)
    xG, zG = coupled.centre_of_mass(Y, p)
    return {"family": family, "ratio": ratio, "rtol": rtol,
            "energy drift": float(np.ptp(E) / np.abs(E).max()),
            "angular momentum drift": float(np.ptp(H) / np.abs(H).max()),
            "z̈_G (m/s²)": float(2 * np.polyfit(t, zG, 2)[0]),
            "ẍ_G (m/s²)": float(2 * np.polyfit(t, xG, 2)[0]),
            "θ̇ change (%)": float(100 * np.ptp(Y[:, 5]) / abs(Y[0, 5])),
            "γ amplitude (deg)": float(np.degrees(np.abs(Y[:, 6]).max()))}


CONSERVATION_CASES = (("flexible_tips", 0.3), ("flexible_base", 0.6))


def conservation_table() -> pd.DataFrame:
    """:func:`conservation` of both families' cases (the chapter's table)."""
    return pd.DataFrame([conservation(f, r) for f, r in CONSERVATION_CASES])


@persistent
def stiffness_convergence(family: str, ratio: float, factors=(10, 100, 1000, 10000)):
    r"""Largest distance of the coupled trajectory to the rigid control's (the rigid model of
    the same mass m and inertia I) as K is multiplied by each factor, and the local order
    :math:`\log_{10}(d_k / d_{k+1})` per decade of K."""
    H = release.release_height()
    ctrl = simulate.fly(designs.control(), H=H).df
    rows = []
    for k in factors:
        df = simulate.fly(designs.Wing(family, ratio), H=H, model="coupled",
                          stiffness_factor=k).df
        n = min(len(df), len(ctrl)) - 1
        dist = np.hypot(df["x"].to_numpy()[:n] - ctrl["x"].to_numpy()[:n],
                        df["z"].to_numpy()[:n] - ctrl["z"].to_numpy()[:n])
        rows.append({"K factor": k, "max distance to rigid (m)": float(dist.max()),
                     "max |γ| (deg)": float(np.degrees(np.abs(df["gamma"]).max()))})
    out = pd.DataFrame(rows)
    d = out["max distance to rigid (m)"].to_numpy()
    out["order per decade of K"] = np.append(np.log10(d[:-1] / d[1:]), math.nan)
    return out


def convergence_order(family: str, ratio: float) -> float:
    """Mean order of convergence to the rigid model per decade of K (1 = first order)."""
    return float(np.nanmean(stiffness_convergence(family, ratio)["order per decade of K"]))


@persistent
def dropped_coupling_drift(family: str = "flexible_base", ratio: float = 0.6) -> dict:
    r"""What the mechanics checks see when one coupling term is dropped: the Coriolis term
    :math:`-4 I_x \sin(\gamma) \cos(\gamma) \dot\gamma \dot\theta` of the :math:`\theta` row removed
    (air off, :math:`k_s = 0`, rtol 1e-11). Returns the energy and angular-momentum drifts with and
    without it."""

    w = designs.Wing(family, ratio, no_damping_paper())
    p = coupled.params(w, air=False)

    def rhs_dropped(t, y, p):
        M, Q = coupled.accelerations(y, p)
        Q[2] += 4 * p.I_x * math.sin(y[6]) * math.cos(y[6]) * y[7] * y[5]
        a = np.linalg.solve(M, Q)
        return [y[2], y[3], a[0], a[1], y[5], a[2], y[7], a[3]]

    t = np.linspace(0.0, 1.0, 2001)
    Y = odeint(rhs_dropped, perturb.state(MECHANICS_STATE), t, args=(p,), tfirst=True,
               rtol=perturb.rtol(1e-11), atol=1e-12, mxstep=200000)
    E, H = coupled.energy(Y, p), coupled.angular_momentum(Y, p)
    full = conservation(family, ratio)
    return {"energy drift, full": full["energy drift"],
            "energy drift, term dropped": float(np.ptp(E) / np.abs(E).max()),
            "angular momentum drift, full": full["angular momentum drift"],
            "angular momentum drift, term dropped": float(np.ptp(H) / np.abs(H).max())}


@persistent
def softened_hinge(family: str = "flexible_base", ratios=(0.5, 0.8),
                   factors=(1.0, 0.1, 0.01, 0.001)):
    r"""Both models with the hinge stiffness divided by up to 1000: does the hinge fold, and
    how far does it swing (largest :math:`\lvert \gamma\rvert` over the whole flight, deg)?"""
    rows = []
    for r in ratios:
        for k in factors:
            row = {"L_r/L": r, "K factor": k}
            for model in ("articulated", "coupled"):
                name = "decoupled" if model == "articulated" else "coupled"
                try:
                    f = simulate.fly(designs.Wing(family, r), model=model, stiffness_factor=k,
                                     hinge_terms=DECOUPLED if model == "articulated" else None)
                    row[f"{name}: max |γ| (deg)"] = float(np.degrees(
                        np.abs(f.df["gamma"]).max()))
                    row[f"{name}: range (m)"] = f.range
                except errors.HingeFolded as exc:
                    row[f"{name}: max |γ| (deg)"] = 90.0
                    row[f"{name}: range (m)"] = math.nan
                    row[f"{name}: folds at t (s)"] = exc.t
            rows.append(row)
    return pd.DataFrame(rows)


def tumbling_rate_drop(family: str, ratio: float) -> dict:
    """Mean terminal tumbling rate under both models (the coupled wing slows its tumbling
    as the panes swing out), from the sweeps."""
    out = {}
    for model, df in both(family).items():
        row = df[(df["ratio"] - ratio).abs() < 1e-9].iloc[0]
        out[model] = float(row["Omega"])
    return out


def range_ratio_between_models(family: str, ratio: float) -> float:
    """Range under the coupled model over the range under the decoupled one (``DECOUPLED``)."""
    out = {}
    for model, df in both(family).items():
        row = df[(df["ratio"] - ratio).abs() < 1e-9]
        if not len(row):
            raise ValueError(f"ratio = {ratio!r} is not on the spanwise grid {GRID}")
        out[model] = float(row["range"].iloc[0])
    return out["coupled"] / out["decoupled"]


def fold_causes(family: str = "flexible_base") -> pd.DataFrame:
    r"""The two candidate causes of the fold that the coupled model removes, at every :math:`L_r/L`
    the decoupled derived-terms model folds at. The hinge diverges when its net stiffness
    :math:`K - C \Omega^2` turns negative; the columns are the margins :math:`K / (C \Omega^2)` (<
    1: folds):

    * ``derived``: :math:`C = I_x` (hinge on the spin axis), :math:`\Omega` the control's peak
      tumbling rate, the rate reached in the transient in which the decoupled wings fold;
    * ``slowed tumbling``: :math:`C = I_x`, :math:`\Omega` the coupled model's own peak tumbling
      rate (what the panes' inertia acting back on the body does to the tumbling alone);
    * ``centre of mass``: :math:`C = I_x - 2 S^2/m` (the centrifugal field about the spin axis
      through G), :math:`\Omega` the control's peak rate (the static centre-of-mass kinematics
      alone);

    and whether the flight of the one-way ``centre-of-mass`` variant
    (``articulated.HINGE_TERMS``) folds (the dynamic check of the last column)."""
    Omega_c = float(control_flight().df["thetadot"].abs().max())
    dec, cpl = both(family)["decoupled"], sweep(family)
    com = spanwise_sweep(family, "centre-of-mass")
    rows = []
    for r in dec[dec["status"] != "ok"]["ratio"]:
        w = designs.Wing(family, float(r))
        om_cpl = float(cpl.loc[(cpl["ratio"] - r).abs() < 1e-9, "Omega_peak"].iloc[0])
        I_com = w.I_x - 2 * w.S_x**2 / w.mass
        folds = str(com.loc[(com["ratio"] - r).abs() < 1e-9, "status"].iloc[0]) != "ok"
        rows.append({"L_r/L": float(r), "derived": w.K / (w.I_x * Omega_c**2),
                     "slowed tumbling": w.K / (w.I_x * om_cpl**2),
                     "centre of mass": w.K / (I_com * Omega_c**2),
                     "centre-of-mass variant folds": folds})
    return pd.DataFrame(rows)


#: The studies the chapter and the registry read, for ``make prefill`` (flexwing.prefill).
PREFILL = ([(f"coupled sweep {f}", sweep, (f,), True) for f in designs.SPANWISE]  # all cores
           + [(f"coupled sweep {f}, {name}", _sweep, (f, *choice), True)
              for name, choice in list(CASES.items())[1:] for f in designs.SPANWISE]
           + [("coupled turns flexible_base", turns, ("flexible_base",))]
           + [("coupled softened hinge", softened_hinge, ())]
           + [("coupled dropped-coupling drift", dropped_coupling_drift, ())]
           + [(f"coupled stiffness convergence {f}", stiffness_convergence, (f, r))
              for f, r in (("flexible_tips", 0.25), ("flexible_base", 0.75))]
           + [(f"coupled conservation {f}", conservation, (f, r))
              for f, r in CONSERVATION_CASES])
