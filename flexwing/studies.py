"""Cached, named computations that several chapters and the claims registry share.

A chapter or claim that needs "the control wing's terminal state" calls it here, so it is
computed once per process and the same number appears everywhere.
"""

from __future__ import annotations

import functools
import math

from . import designs, metrics, scaling, simulate
from .constants import PAPER, Paper

LONG_FALL = 6.0  # m: a fall long enough for about 40 half-turns, to read terminal values


@functools.cache
def control_flight(form: str | None = None, paper: Paper = PAPER) -> simulate.Flight:
    """The control wing released from the inferred height H."""
    return simulate.fly(designs.control(paper), form=form, paper=paper)


@functools.cache
def long_flight(family: str = "control", ratio: float = 1.0, form: str | None = None,
                paper: Paper = PAPER) -> simulate.Flight:
    """A long fall of one design (rigid model), for terminal values and transients."""
    wing = designs.Wing(family, ratio, paper)
    return simulate.fly(wing, H=LONG_FALL, form=form, paper=paper)


@functools.cache
def terminal(family: str = "control", ratio: float = 1.0, form: str | None = None,
             paper: Paper = PAPER) -> dict:
    """Terminal beta (deg), V, Omega, St of a design under the rigid model."""
    f = long_flight(family, ratio, form, paper)
    return metrics.terminal(f.df, f.wing.W, f.wing.V_g)


def control_peak_acceleration_over_g(paper: Paper = PAPER) -> float:
    """Largest |dv/dt| of the control wing's flight, in units of g."""
    return float(control_flight(paper=paper).df["acceleration"].max() / paper.materials.g)


def spanwise_I_star_spread(ratios=None) -> float:
    """(max - min) / mean of I/(rho L W^4) over both spanwise families."""
    ratios = ratios or [i / 40 for i in range(1, 41)]
    vals = [designs.FACTORIES[f](r).I_star for f in designs.SPANWISE for r in ratios]
    return (max(vals) - min(vals)) / (sum(vals) / len(vals))


def chordwise_I_range(ratio_min: float = 0.05) -> float:
    """I(thick edges) / I(thick middle) at the smallest W_r/W considered."""
    return designs.thick_edges(ratio_min).I / designs.thick_middle(ratio_min).I


def moment_ratio(family: str, lam: float, paper: Paper = PAPER) -> float:
    """M_aero/M_inertia of the scaling analysis at lambda = L_r/L (a = g)."""
    expr = scaling.moment_ratio(family)
    return scaling.evaluate(expr, paper, **{"lambda": lam})


def moment_ratio_extreme(family: str, which: str) -> float:
    """min or max of M_aero/M_inertia over lambda in (0, 1]."""
    vals = [moment_ratio(family, i / 200) for i in range(1, 201)]
    return min(vals) if which == "min" else max(vals)


def buckling_numbers(Omega: float | None = None, ratios=None, paper: Paper = PAPER) -> list:
    """(F_c/F_e)^(1/4) for every flexible part of the spanwise families (rows of dicts)."""
    Omega = paper.scaling.Omega_max if Omega is None else Omega
    ratios = ratios or designs.TABLE1_SPANWISE_RATIOS
    expr = scaling.buckling_number()
    rows = []
    for fam in designs.SPANWISE:
        for r in ratios:
            w = designs.FACTORIES[fam](r)
            if w.L_hat > 0:
                rows.append({"family": fam, "ratio": r, "L_hat": w.L_hat,
                             "N_b": scaling.evaluate(expr, paper, Omega=Omega, ell=w.L_hat)})
    return rows


def max_buckling_number(Omega: float | None = None) -> float:
    return max(r["N_b"] for r in buckling_numbers(Omega, [i / 20 for i in range(1, 20)]))


def printed_over_derived(key: str, derived, paper: Paper = PAPER, **extra) -> float:
    """Ratio (printed expression) / (derived expression) at the paper's numbers."""
    return scaling.evaluate_printed(key, paper, **extra) / scaling.evaluate(derived, paper, **extra)


def release_height_spread() -> float:
    """(max - min) / mean of the four H_glide estimates."""
    est = list(simulate.release_height_estimates().values())
    return (max(est) - min(est)) / (sum(est) / len(est))


def degrees(x: float) -> float:
    return math.degrees(x)


def K_table_ratio(family: str) -> float:
    """Model-table K over the derived 4 E J / L_hat, with L_hat of ``family``."""
    K_derived = scaling.derive_hinge_stiffness().result
    L_hat = scaling.L_f / 2 if family == "flexible_tips" else scaling.L_f
    table = {"flexible_tips": 8, "flexible_base": 4}[family] * scaling.E * scaling.J / scaling.L_f
    import sympy as sp

    return float(sp.simplify(table / K_derived.subs(scaling.L_hat, L_hat)))


def rigid_summary(paper: Paper = PAPER, form: str | None = None) -> dict:
    """Terminal beta, V, Omega, St, range and peak acceleration of the control wing."""
    term = terminal("control", 1.0, form, paper)
    f = control_flight(form, paper)
    return {**{k: term[k] for k in ("beta", "V", "Omega", "St")}, "range": f.range,
            "peak_acceleration_over_g": float(f.df["acceleration"].max() / paper.materials.g)}


SENSITIVITY_PARAMETERS = ("C_L", "C_R", "C_D", "e", "mu")


@functools.cache
def sensitivity(change: float = 0.2):
    """beta, V, Omega, range of the control wing with each parameter changed by +-change."""
    import pandas as pd

    rows = [{"parameter": "baseline", "change": 0.0, **rigid_summary()}]
    for name in SENSITIVITY_PARAMETERS:
        for sign in (-1, 1):
            value = getattr(PAPER.aero, name) * (1 + sign * change)
            rows.append({"parameter": name, "change": sign * change,
                         **rigid_summary(PAPER.with_aero(**{name: value}))})
    return pd.DataFrame(rows)


@functools.cache
def coefficient_form_comparison():
    """rigid_summary for each coefficient form."""
    import pandas as pd

    from .aero import FORMS

    return pd.DataFrame([{"form": f, **rigid_summary(form=f)} for f in FORMS])


def convergence_of_range(rtols=(1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10)):
    """Control-wing range at several tolerances (atol = rtol / 100)."""
    import pandas as pd

    wing = designs.control()
    H = simulate.release_height()
    rows = [{"rtol": r, "range": simulate.fly(wing, H=H, rtol=r, atol=r / 100).range}
            for r in rtols]
    df = pd.DataFrame(rows)
    df["change from tightest (mm)"] = (df["range"] - df["range"].iloc[-1]) * 1e3
    return df


# ------------------------------------------------------------------------- spanwise sweeps
SPANWISE_GRID = tuple(round(0.025 * k, 3) for k in range(1, 41))  # 40 values of L_r/L


@functools.cache
def spanwise_sweep(family: str, hinge_terms: str = "derived"):
    """The articulated model over ``SPANWISE_GRID`` (rows: see flexwing.sweeps.flight_row)."""
    from . import sweeps

    return sweeps.sweep(family, SPANWISE_GRID, hinge_terms=hinge_terms)


def spanwise_row(family: str, ratio: float, hinge_terms: str = "derived") -> dict:
    df = spanwise_sweep(family, hinge_terms)
    i = int((df["ratio"] - ratio).abs().idxmin())
    if abs(df["ratio"].iloc[i] - ratio) > 1e-9:
        raise ValueError(f"ratio = {ratio!r} is not on the spanwise grid {SPANWISE_GRID}")
    return df.iloc[i].to_dict()


def max_range_ratio(families=designs.SPANWISE) -> float:
    """Largest range of a flexible design over the control's, over the spanwise sweeps."""
    ctrl = control_flight().range
    best = max(float(spanwise_sweep(f)["range"][spanwise_sweep(f)["ratio"] < 1].max())
               for f in families)
    return best / ctrl


def best_ratio(family: str) -> float:
    """L_r/L of the longest flight of ``family`` (ties broken towards the stiffer wing)."""
    df = spanwise_sweep(family)
    df = df[df["status"] == "ok"]
    top = df["range"].max()
    return float(df[df["range"] >= top - 1e-6]["ratio"].max())


def deflection_extreme(family: str, which: str) -> float:
    df = spanwise_sweep(family)
    df = df[(df["status"] == "ok") & (df["ratio"] < 1)]
    return float(df["deflection"].min() if which == "min" else df["deflection"].max())


def folded_fraction(family: str) -> float:
    df = spanwise_sweep(family)
    return float((df["status"] != "ok").mean())


def max_simulated_buckling_number() -> float:
    """(F_c/F_e)^(1/4) with each design's own peak simulated tumbling rate, maximised."""
    expr = scaling.buckling_number()
    best = 0.0
    for fam in designs.SPANWISE:
        df = spanwise_sweep(fam)
        for _, r in df[(df["status"] == "ok") & (df["ratio"] < 1)].iterrows():
            w = designs.Wing(fam, r["ratio"])
            best = max(best, scaling.evaluate(expr, Omega=r["Omega_peak"], ell=w.L_hat))
    return best


def hinge_frequency(wing) -> float:
    """Natural frequency sqrt(K / I_x) of a moving pane on its hinge (rad/s)."""
    return math.sqrt(wing.K / wing.I_x)


def fold_threshold(family: str = "flexible_base") -> float:
    """Largest L_r/L of the sweep whose hinge folds (the model leaves its range)."""
    df = spanwise_sweep(family)
    bad = df[df["status"] != "ok"]
    return float(bad["ratio"].max()) if len(bad) else 0.0


@functools.cache
def spanwise_flight(family: str, ratio: float, hinge_terms: str = "derived"):
    """One articulated flight from H (for figures)."""
    return simulate.fly(designs.Wing(family, ratio), hinge_terms=hinge_terms)


def most_flexible_flying(family: str) -> float:
    """Smallest L_r/L of the sweep that flies to the ground."""
    df = spanwise_sweep(family)
    return float(df[df["status"] == "ok"]["ratio"].min())


def quadrature_convergence(family: str, ratio: float, nodes=(2, 4, 8, 16, 32)):
    """Range against the number of Gauss nodes per moving pane."""
    import pandas as pd

    wing = designs.Wing(family, ratio)
    rows = [{"n_quad": q, "range": simulate.fly(wing, n_quad=q).range} for q in nodes]
    df = pd.DataFrame(rows)
    df["change from finest (mm)"] = (df["range"] - df["range"].iloc[-1]) * 1e3
    return df


def stiffness_convergence(family: str, ratio: float, factors=(1, 10, 100, 1000, 10000)):
    """Largest trajectory distance to the rigid control as K is multiplied by each factor."""
    import numpy as np
    import pandas as pd

    wing = designs.Wing(family, ratio)
    H = simulate.release_height()
    rigid = simulate.fly(designs.control(), H=H).df
    rows = []
    for k in factors:
        df = simulate.fly(wing, H=H, stiffness_factor=k, require_landing=True).df
        n = min(len(df), len(rigid)) - 1
        dist = np.hypot(df["x"].to_numpy()[:n] - rigid["x"].to_numpy()[:n],
                        df["z"].to_numpy()[:n] - rigid["z"].to_numpy()[:n])
        rows.append({"K factor": k, "max distance to rigid (m)": float(dist.max()),
                     "max |gamma| (deg)": float(np.degrees(np.abs(df["gamma"]).max()))})
    return pd.DataFrame(rows)
