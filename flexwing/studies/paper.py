"""The paper's own results, computed: the studies the chapters show and the registry reads.

A chapter or claim that needs "the control wing's terminal state" calls it here, so it is
computed once per process and the same number appears everywhere; the expensive ones (sweeps,
the design map, long flights) are kept on disk by :func:`flexwing.base.cache.persistent`.

The boundary with :mod:`flexwing.registry.checks`: a computation lives here when a chapter shows
it (a figure, a table, a number in the prose), whether or not a registry row reads it too; a
number that only a registry row computes (a measure, a ratio, a sensitivity of a verdict) lives
in ``checks``, which reads this module and never the other way round.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pandas as pd
import sympy as sp
from scipy.optimize import brentq, least_squares
from scipy.stats import spearmanr

from flexwing.base.cache import persistent
from flexwing.derive import scaling
from flexwing.flight import metrics, release, simulate, sweeps
from flexwing.models import articulated
from flexwing.models.aero import FORMS
from flexwing.paper import designs, quoted
from flexwing.paper.constants import PAPER, Paper

LONG_FALL = 6.0  # m: a fall long enough for about 40 half-turns, to read terminal values


@functools.cache
@persistent
def control_flight(form: str | None = None, paper: Paper = PAPER) -> simulate.Flight:
    """The control wing released from the inferred height H."""
    return simulate.fly(designs.control(paper), form=form, paper=paper)


@persistent
def long_flight(family: str = "control", ratio: float = 1.0, form: str | None = None,
                paper: Paper = PAPER) -> simulate.Flight:
    """A long fall of one design (rigid model), for terminal values and transients."""
    wing = designs.Wing(family, ratio, paper)
    return simulate.fly(wing, H=LONG_FALL, form=form, paper=paper)


@functools.cache
def terminal_state(family: str = "control", ratio: float = 1.0, form: str | None = None,
                   paper: Paper = PAPER) -> dict:
    r"""Terminal :math:`\beta` (deg), V, :math:`\Omega`, St of a design under the rigid model."""
    f = long_flight(family, ratio, form, paper)
    return metrics.terminal(f.df, f.wing.W, f.wing.V_g)


def chordwise_I_range(ratio_min: float = 0.05) -> float:
    r"""I(thick edges) / I(thick middle) at the smallest :math:`W_r/W` considered."""
    return designs.thick_edges(ratio_min).I / designs.thick_middle(ratio_min).I


def moment_ratio(family: str, lam: float, paper: Paper = PAPER) -> float:
    r""":math:`M_{\text{aero}}/M_{\text{inertia}}` of the scaling analysis at
    :math:`\lambda = L_r/L (a = g)`."""
    expr = scaling.moment_ratio(family)
    return scaling.evaluate(expr, paper, **{"lambda": lam})


def moment_ratio_consistent(family: str, lam: float, paper: Paper = PAPER) -> float:
    r""":math:`M_{\text{aero}}/M_{\text{inertia}}` with the self-consistent acceleration
    :math:`a = (p L W - m g)/m` at :math:`\lambda = L_r/L`
    (``scaling.derive_moment_ratio_consistent``; independent of the speed)."""
    expr = scaling.moment_ratio_consistent(family)
    return scaling.evaluate(expr, paper, **{"lambda": lam})


def moment_ratio_extreme(family: str, which: str) -> float:
    r"""min or max of :math:`M_{\text{aero}}/M_{\text{inertia}}` over :math:`\lambda` in (0, 1]."""
    vals = [moment_ratio(family, i / 200) for i in range(1, 201)]
    return min(vals) if which == "min" else max(vals)


def buckling_numbers(Omega: float | None = None, ratios=None, paper: Paper = PAPER) -> list:
    r""":math:`(F_c/F_e)^{1/4}` for every flexible part of the spanwise families (rows of dicts)."""
    Omega = paper.scaling.Omega_max if Omega is None else Omega
    ratios = ratios or designs.TABLE1_SPANWISE_RATIOS
    expr = scaling.buckling_number()
    rows = []
    for fam in designs.SPANWISE:
        for r in ratios:
            w = designs.FACTORIES[fam](r)
            if w.L_hat > 0:
                N_c = scaling.divergence_threshold(fam, r, paper=paper)
                rows.append({"family": fam, "ratio": r, "L_hat": w.L_hat,
                             "N_b": scaling.evaluate(expr, paper, Omega=Omega, ell=w.L_hat),
                             "N_c": N_c})
    return rows


def divergence_ratio(family: str = "flexible_base", Omega: float | None = None,
                     stiffness_factor: float = 1, paper: Paper = PAPER) -> float:
    r""":math:`L_r/L` below which the buckling number :math:`N_b` at :math:`\Omega` exceeds the
    hinge model's own divergence threshold :math:`N_c` (``scaling.divergence_threshold``): the wings
    that fold.

    :math:`\Omega` defaults to the top of the measured range. Returns 0 when no ratio in (0, 1)
    folds. ``stiffness_factor`` = 2 is a flexible base whose halves are cantilevers of
    :math:`L_f/2`.
    """

    Omega = paper.scaling.Omega_max if Omega is None else Omega
    expr = scaling.buckling_number()

    def excess(lam):
        w = designs.FACTORIES[family](lam, paper)
        return (scaling.evaluate(expr, paper, Omega=Omega, ell=w.L_hat)
                - scaling.divergence_threshold(family, lam if family == "flexible_base"
                                               else None, stiffness_factor, paper))

    lo, hi = 1e-4, 1 - 1e-6
    if excess(lo) <= 0:
        return 0.0
    if excess(hi) > 0:
        return 1.0
    return float(brentq(excess, lo, hi, xtol=1e-10))


def release_height_spread() -> float:
    """(max - min) / mean of the four H_glide estimates."""
    est = list(release.release_height_estimates().values())
    return (max(est) - min(est)) / (sum(est) / len(est))


def degrees(x: float) -> float:
    return math.degrees(x)


def K_table_ratio(family: str) -> float:
    r"""Model-table K over the derived :math:`4 E J / \hat L`, with :math:`\hat L` of ``family``."""
    K_derived = scaling.derive_hinge_stiffness().result
    L_hat = scaling.L_f / 2 if family == "flexible_tips" else scaling.L_f
    table = {"flexible_tips": 8, "flexible_base": 4}[family] * scaling.E * scaling.J / scaling.L_f

    return float(sp.simplify(table / K_derived.subs(scaling.L_hat, L_hat)))


def rigid_summary(paper: Paper = PAPER, form: str | None = None) -> dict:
    r"""Terminal :math:`\beta`, V, :math:`\Omega`, St, range and peak acceleration of the control
    wing."""
    term = terminal_state("control", 1.0, form, paper)
    f = control_flight(form, paper)
    return {**{k: term[k] for k in ("beta", "V", "Omega", "St")}, "range": f.range,
            "peak_acceleration_over_g": float(f.df["acceleration"].max() / paper.materials.g)}


SENSITIVITY_PARAMETERS = ("C_L", "C_R", "C_D", "e", "mu")


@persistent
def sensitivity(change: float = 0.2):
    r""":math:`\beta`, V, :math:`\Omega`, range of the control wing with each parameter changed by
    +-change."""

    rows = [{"parameter": "baseline", "change": 0.0, **rigid_summary()}]
    for name in SENSITIVITY_PARAMETERS:
        for sign in (-1, 1):
            value = getattr(PAPER.aero, name) * (1 + sign * change)
            rows.append({"parameter": name, "change": sign * change,
                         **rigid_summary(PAPER.with_aero(**{name: value}))})
    return pd.DataFrame(rows)


@persistent
def coefficient_form_comparison():
    """rigid_summary for each coefficient form."""

    return pd.DataFrame([{"form": f, **rigid_summary(form=f)} for f in FORMS])


def convergence_of_range(rtols=(1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10)):
    """Control-wing range at several tolerances (atol = rtol / 100)."""

    wing = designs.control()
    H = release.release_height()
    rows = [{"rtol": r, "range": simulate.fly(wing, H=H, rtol=r, atol=r / 100).range}
            for r in rtols]
    df = pd.DataFrame(rows)
    df["change from tightest (mm)"] = (df["range"] - df["range"].iloc[-1]) * 1e3
    return df


# ------------------------------------------------------------------------- spanwise sweeps
SPANWISE_GRID = tuple(round(0.025 * k, 3) for k in range(1, 41))  # 40 values of L_r/L


def spanwise_sweep(family: str, hinge_terms: str = articulated.PAPER_MODEL):
    """The articulated model over ``SPANWISE_GRID`` (rows: see
    flexwing.flight.sweeps.flight_row), with the paper's printed hinge terms unless
    ``hinge_terms`` names a variant (``articulated.HINGE_TERMS``)."""
    return _spanwise_sweep(family, hinge_terms)


@persistent
def _spanwise_sweep(family: str, hinge_terms: str):
    return sweeps.sweep(family, SPANWISE_GRID, hinge_terms=hinge_terms)


def spanwise_row(family: str, ratio: float, hinge_terms: str = articulated.PAPER_MODEL) -> dict:
    df = spanwise_sweep(family, hinge_terms)
    i = int((df["ratio"] - ratio).abs().idxmin())
    if abs(df["ratio"].iloc[i] - ratio) > 1e-9:
        raise ValueError(f"ratio = {ratio!r} is not on the spanwise grid {SPANWISE_GRID}")
    return df.iloc[i].to_dict()


def max_range_ratio(families=designs.SPANWISE, hinge_terms: str = articulated.PAPER_MODEL) -> float:
    """Largest range of a flexible design over the control's, over the spanwise sweeps."""
    ctrl = control_flight().range
    best = max(float(spanwise_sweep(f, hinge_terms)["range"][
        spanwise_sweep(f, hinge_terms)["ratio"] < 1].max()) for f in families)
    return best / ctrl


def best_ratio(family: str, hinge_terms: str = articulated.PAPER_MODEL) -> float:
    r""":math:`L_r/L` of the longest flight of ``family`` (ties broken towards the stiffer wing)."""
    df = spanwise_sweep(family, hinge_terms)
    df = df[df["status"] == "ok"]
    top = df["range"].max()
    return float(df[df["range"] >= top - 1e-6]["ratio"].max())


def deflection_extreme(family: str, which: str,
                       hinge_terms: str = articulated.PAPER_MODEL) -> float:
    df = spanwise_sweep(family, hinge_terms)
    df = df[(df["status"] == "ok") & (df["ratio"] < 1)]
    return float(df["deflection"].min() if which == "min" else df["deflection"].max())


def folded_fraction(family: str, hinge_terms: str = articulated.PAPER_MODEL) -> float:
    df = spanwise_sweep(family, hinge_terms)
    return float((df["status"] != "ok").mean())


def max_simulated_buckling_number(hinge_terms: str = articulated.PAPER_MODEL) -> float:
    r""":math:`(F_c/F_e)^{1/4}` with each design's own peak simulated tumbling rate, maximised."""
    return max_buckling_over({fam: spanwise_sweep(fam, hinge_terms) for fam in designs.SPANWISE})


def max_buckling_over(sweeps: dict) -> float:
    r""":math:`(F_c/F_e)^{1/4}` with each flying design's own peak tumbling rate, maximised over the
    spanwise ``sweeps`` ({family: sweep table} of any model)."""
    expr = scaling.buckling_number()
    best = 0.0
    for fam, df in sweeps.items():
        for _, r in df[(df["status"] == "ok") & (df["ratio"] < 1)].iterrows():
            w = designs.Wing(fam, r["ratio"])
            best = max(best, scaling.evaluate(expr, Omega=r["Omega_peak"], ell=w.L_hat))
    return best


def fold_threshold(family: str = "flexible_base",
                   hinge_terms: str = articulated.PAPER_MODEL) -> float:
    r"""Largest :math:`L_r/L` of the sweep whose hinge folds (the model leaves its range)."""
    df = spanwise_sweep(family, hinge_terms)
    bad = df[df["status"] != "ok"]
    return float(bad["ratio"].max()) if len(bad) else 0.0


@functools.cache
def spanwise_flight(family: str, ratio: float, hinge_terms: str = articulated.PAPER_MODEL):
    """One articulated flight from H (for figures)."""
    return simulate.fly(designs.Wing(family, ratio), hinge_terms=hinge_terms)


def most_flexible_flying(family: str, hinge_terms: str = articulated.PAPER_MODEL) -> float:
    r"""Smallest :math:`L_r/L` of the sweep that flies to the ground."""
    df = spanwise_sweep(family, hinge_terms)
    return float(df[df["status"] == "ok"]["ratio"].min())


def quadrature_convergence(family: str, ratio: float, nodes=(2, 4, 8, 16, 32)):
    """Range against the number of Gauss nodes per moving pane."""

    wing = designs.Wing(family, ratio)
    rows = [{"n_quad": q, "range": simulate.fly(wing, n_quad=q).range} for q in nodes]
    df = pd.DataFrame(rows)
    df["change from finest (mm)"] = (df["range"] - df["range"].iloc[-1]) * 1e3
    return df


def stiffness_convergence(family: str, ratio: float, factors=(1, 10, 100, 1000, 10000)):
    """Largest trajectory distance to the rigid control as K is multiplied by each factor."""

    wing = designs.Wing(family, ratio)
    H = release.release_height()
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


# ------------------------------------------------------------------------- chordwise layout
CHORDWISE_GRID = tuple(round(0.05 * k, 3) for k in range(1, 21))  # 20 values of W_r/W
MAP_GRID = tuple(float(x) for x in __import__("numpy").linspace(0.1, 1.0, 15))


@persistent
def chordwise_sweep(family: str):
    """Range, terminal angle and transient of ``family`` over ``CHORDWISE_GRID``."""

    return sweeps.sweep(family, CHORDWISE_GRID, kind="chordwise")


def chordwise_all():
    return pd.concat([chordwise_sweep(f) for f in designs.CHORDWISE], ignore_index=True)


def chordwise_tumbling():
    df = chordwise_all()
    return df[df["status"] == "ok"]


def chordwise_beta_spread() -> float:
    """max - min of the terminal descent angle over the chordwise wings that tumble (deg)."""
    b = chordwise_tumbling()["beta"]
    return float(b.max() - b.min())


def chordwise_beta_mean() -> float:
    return float(chordwise_tumbling()["beta"].mean())


def range_inertia_rank_correlation(family: str) -> float:
    r"""Spearman rank correlation of range against :math:`I/(\rho L W^4)` over a chordwise
    family."""

    df = chordwise_sweep(family)
    df = df[df["status"] == "ok"]
    return float(spearmanr(df["I_star"], df["range"]).statistic)


def thick_edges_drop_ratio(split: float = 0.4) -> float:
    r"""Mean :math:`\lvert d\,\text{range} / d(W_r/W)\rvert` of the thick-edge wings below ``split``
    over that above."""

    df = chordwise_sweep("thick_edges")
    r, x = df["range"].to_numpy(), df["ratio"].to_numpy()
    slope = np.abs(np.diff(r) / np.diff(x))
    mid = 0.5 * (x[1:] + x[:-1])
    return float(slope[mid < split].mean() / slope[mid > split].mean())


def transient_knee() -> dict:
    r"""Fit :math:`\tau` = max(:math:`\tau_0`, k I*) to the simulated transients; the knee is
    :math:`\tau_0 / k`."""
    fit = transient_fit(chordwise_tumbling())
    del fit["n"]
    return fit


def transient_fit(df) -> dict:
    r"""Fit :math:`\tau` = max(:math:`\tau_0`, k I*) to the tumbling rows (status "ok") of a
    chordwise table: :math:`\tau_0`, k, the knee :math:`\tau_0 / k` and n, the number of rows
    fitted."""

    d = df[df["status"] == "ok"]
    x, y = d["I_star"].to_numpy(), d["transient"].to_numpy()

    def resid(p):
        return np.maximum(p[0], p[1] * x) - y

    fit = least_squares(resid, [float(np.median(y)), float(y.max() / x.max())],
                        bounds=([0, 0], [np.inf, np.inf]))
    tau0, k = fit.x
    return {"tau_0": float(tau0), "k": float(k), "knee": float(tau0 / k) if k > 0 else math.inf,
            "n": len(d)}


def transition_in_flexwing_units() -> float:
    """The crossover I* of the scaling law, rescaled as if the paper's tabulated I* (3.60 for
    the control) and flexwing's differ by one constant factor."""

    factor = designs.control().I_star / quoted.value("table1.I_star")
    return scaling.evaluate(scaling.derive_transition().result) * factor


@functools.cache
def chordwise_flight(family: str, ratio: float):
    return simulate.fly(designs.Wing(family, ratio))


@persistent
def design_map():
    r"""Range over :math:`(L_r/L, W_r/W)` in ``MAP_GRID`` x ``MAP_GRID``: tips flexible, middle
    thick."""

    return sweeps.design_map(MAP_GRID, MAP_GRID)


def best_design() -> dict:
    """The row of the design map with the longest flight (the first such row if two tie)."""
    df = design_map()
    df = df[df["status"] == "ok"]
    return df.loc[df["range"].idxmax()].to_dict()


def best_design_gain() -> float:
    """Range of :func:`best_design` over the control's."""
    return best_design()["range"] / control_flight().range


# ------------------------------------------------------------------------- stiffness, tunnel
OSCILLOGRAM_LENGTHS = (30e-3, 57.5e-3)  # m, the two flexible parts of the oscillogram figure
OSCILLOGRAM_ZETA0 = 15e-3  # m, their initial tip deflection


def bent_wing_forces(ratio: float = 0.5, alpha_deg: float = 30.0, V: float = 1.8,
                     gammas_deg=(-30, -20, -10, 0, 10, 20, 30)):
    r"""Quasi-steady drag and lift of a tip-flexible wing held at angle of attack :math:`\alpha` in
    a wind V, with its tips deflected by :math:`\gamma` (no motion): what planform reduction and
    reconfiguration do in the model."""

    wing = designs.flexible_tips(ratio)
    p = articulated.params(wing)
    m, g = p.m, p.g
    a = math.radians(alpha_deg)
    rows = []
    for gd in gammas_deg:
        # wing moving at V along +x, pitched nose-up by alpha
        y = np.array([0.0, 0.0, V, 0.0, a, 0.0, math.radians(gd), 0.0])  # nose up: lift up
        d = articulated.rhs(0.0, y, p)
        F = m * np.array([d[2], d[3] + g])  # aerodynamic force (lab)
        drag, lift = -F[0], F[1]
        rows.append({"gamma (deg)": gd, "drag (mN)": drag * 1e3, "lift (mN)": lift * 1e3,
                     "lift / drag": lift / drag})
    df = pd.DataFrame(rows)
    flat = df[df["gamma (deg)"] == 0].iloc[0]
    df["drag / flat"] = df["drag (mN)"] / flat["drag (mN)"]
    return df


# ------------------------------------------- a referee's questions: buckling, the hinge as flown
def I_star_other_axis(wing) -> float:
    r""":math:`I/(\rho L W^4)` with I about the *chordwise* axis through the centre, integral
    :math:`y^2 dm` (y along the span): the candidate reading of the paper's tabulated 3.60. For the
    control it is :math:`m L^2 / 12 / (\rho L W^4)`."""
    sigma = wing.rho_eff * wing.W
    I_y = sigma * sum(t * (b**3 - a**3) / 3 for a, b, t in wing.span_profile())
    return I_y / (wing.paper.materials.rho * wing.L * wing.W**4)


def I_star_candidate(paper: Paper = PAPER) -> dict:
    r"""Test the candidate :math:`3.60 = m L^2 / (12 \rho L W^4)` (the moment about the other axis).

    Returns the candidate's value for the control at the measured mass, the mass that would give
    the tabulated value exactly, whether that mass lies in the stated m = 1.30 +- 0.05 g, and
    the spread (max/min) of the candidate over each family of Table 1: the paper says the
    spanwise wings share one I* and the chordwise ones vary by nearly an order of magnitude.
    """

    ctrl = designs.control(paper)
    pl, rho = paper.planform, paper.materials.rho
    target = quoted.value("table1.I_star")
    m_needed = target * 12 * rho * pl.L * pl.W**4 / pl.L**2
    m_lo, m_hi = (m * 1e-3 for m in quoted.value("design.mass"))  # "m = 1.3 +- 0.05 g"
    spread = {}
    for fam in designs.SPANWISE + designs.CHORDWISE:
        vals = [I_star_other_axis(designs.FACTORIES[fam](r, paper))
                for r in designs.TABLE1_SPANWISE_RATIOS]
        spread[fam] = max(vals) / min(vals)
    return {"candidate": I_star_other_axis(ctrl), "tabulated": target,
            "m_needed_g": m_needed * 1e3, "within_stated_mass": bool(m_lo <= m_needed <= m_hi),
            "spread": spread,
            "spanwise_spread": max(spread[f] for f in designs.SPANWISE),
            "chordwise_spread": max(spread[f] for f in designs.CHORDWISE)}


@functools.cache
@persistent
def release_angle_readings() -> dict:
    r"""Two readings of the quoted descent angles, tested against the model's control wing.

    Reading A: :math:`\beta` is the terminal glide angle (flexwing's reading), and the release
    height is H = H_glide + d, d the drop before the glide (``release.release_height``). Reading B:
    :math:`\beta` is the angle of the straight line from release to landing, so
    :math:`H = x \tan(\beta)` exactly, H = H_glide.

    Both fit the four quoted pairs equally (:math:`x \tan\beta` agree to 4 %); what tells them apart
    is what each implies. Under (A) the model's glide angle is compared with the quoted 43 deg;
    under (B) the model's release-to-landing angle from H_glide is, and (B) also implies a glide
    angle atan((H_glide - d) / x) for the control's quoted range x.
    """

    beta_q, x_q = quoted.value("flight.control.beta"), quoted.value("flight.control.range")
    H_glide, d = release.glide_height(), release.transient_drop()
    term = terminal_state()
    fB = simulate.fly(designs.control(), H=H_glide)
    angle_B = math.degrees(math.atan2(H_glide, fB.range))
    fA = control_flight()
    return {"beta_quoted": beta_q, "H_glide": H_glide, "d": d, "H_A": H_glide + d,
            "glide_A": term["beta"], "miss_A": term["beta"] - beta_q,
            "range_A": fA.range, "release_to_landing_A":
                math.degrees(math.atan2(H_glide + d, fA.range)),
            "range_B": fB.range, "release_to_landing_B": angle_B, "miss_B": angle_B - beta_q,
            "implied_glide_B": math.degrees(math.atan2(H_glide - d, x_q))}


def range_cliff(family: str = "flexible_tips", hinge_terms: str = articulated.PAPER_MODEL) -> dict:
    r"""The largest fall of range between neighbouring :math:`L_r/L` of the sweep (flights that
    land): ``ratio_hi``/``range_hi`` above it, ``ratio_lo``/``range_lo`` below it."""
    df = spanwise_sweep(family, hinge_terms)
    ok = df[df["status"] == "ok"].sort_values("ratio")
    r, x = ok["range"].to_numpy(), ok["ratio"].to_numpy()
    i = int((r[1:] - r[:-1]).argmax())
    return {"ratio_lo": float(x[i]), "range_lo": float(r[i]), "ratio_hi": float(x[i + 1]),
            "range_hi": float(r[i + 1])}


def upward_base_deflection(hinge_terms: str = articulated.PAPER_MODEL) -> dict:
    r"""Flexible-base wings that fly with a mean lab deflection pointing up (a cup, against the
    scaling law): the :math:`L_r/L` span and the largest mean deflection (deg)."""
    df = spanwise_sweep("flexible_base", hinge_terms)
    ok = df[(df["status"] == "ok") & (df["ratio"] < 1)]
    up = ok[ok["deflection"] > 0]
    if not len(up):
        return {"n": 0, "ratio_min": math.nan, "ratio_max": math.nan, "max": math.nan}
    return {"n": len(up), "ratio_min": float(up["ratio"].min()),
            "ratio_max": float(up["ratio"].max()), "max": float(up["deflection"].max())}


def folded_buckling_numbers(Omega: float | None = None,
                            hinge_terms: str = articulated.PAPER_MODEL) -> dict:
    """Buckling numbers of the spanwise wings whose hinge folds in the sweep (left out of
    :func:`max_simulated_buckling_number`), at ``Omega`` (default: the control's peak tumbling
    rate, reached during the transient in which they fold), with their own thresholds."""
    if Omega is None:
        Omega = float(control_flight().df["thetadot"].abs().max())
    expr = scaling.buckling_number()
    rows = []
    for fam in designs.SPANWISE:
        df = spanwise_sweep(fam, hinge_terms)
        for r in df[df["status"] != "ok"]["ratio"]:
            w = designs.Wing(fam, float(r))
            rows.append((scaling.evaluate(expr, Omega=Omega, ell=w.L_hat),
                         scaling.divergence_threshold(fam, float(r) if fam == "flexible_base"
                                                      else None)))
    if not rows:
        return {"n": 0, "Omega": Omega, "N_b_max": math.nan, "excess_min": math.nan}
    return {"n": len(rows), "Omega": Omega, "N_b_max": max(b for b, _ in rows),
            "excess_min": min(b / c for b, c in rows)}


@persistent
def _concat_unique(*frames):
    return pd.concat(frames, ignore_index=True).drop_duplicates("ratio")


def transient_summary() -> dict:
    r"""What the simulated transients of the chordwise sweep show, in the detector's own unit.

    The transient (``metrics.transient_duration`` on each flight) is interpolated within a
    sliding one-half-turn window, so it is not quantised in half-turns; it can still jump
    between neighbouring designs where the settling angle grazes the 2 deg band. Returns the
    half-turn :math:`\pi / \Omega` at the control's terminal rate, the smallest and largest such
    jump between neighbouring designs of a family (in half-turns), the least-squares slope of the
    thick-edge transients against I*, and the span of the thick-middle transients over the
    wings that fly at least as far as the control (lighter ones wander near the flutter-tumble
    boundary before they settle).
    """

    df = chordwise_tumbling()
    half = math.pi / terminal_state()["Omega"]
    e = df[df["family"] == "thick_edges"].sort_values("I_star")
    slope = float(np.polyfit(e["I_star"], e["transient"], 1)[0])
    # the same slope within the longest run of thick-edge wings free of detector steps
    tr = e["transient"].to_numpy()
    cuts = [0] + [i + 1 for i in range(len(tr) - 1) if abs(tr[i + 1] - tr[i]) > half / 2]
    runs = list(zip(cuts, cuts[1:] + [len(tr)], strict=True))
    a, b = max(runs, key=lambda r: r[1] - r[0])
    run = e.iloc[a:b]
    slope_run = (float(np.polyfit(run["I_star"], run["transient"], 1)[0]) if b - a >= 2
                 else math.nan)
    m = df[(df["family"] == "thick_middle") & (df["ratio"] < 1)
           & (df["range"] >= control_flight().range)]
    jumps = []  # between neighbouring designs of the steadily tumbling wings
    for d in (e, _concat_unique(m, df[df["ratio"] == 1.0])):
        d = d.sort_values("ratio")
        step = np.abs(np.diff(d["transient"].to_numpy()))
        jumps += [float(x) for x in step if x > half / 2]
    if not jumps:
        jumps = [0.0]
    return {"half_turn": half, "jump_min": min(jumps) / half, "jump_max": max(jumps) / half,
            "n_jumps": sum(1 for x in jumps if x > 0),
            "edges_slope": slope, "edges_slope_within": slope_run,
            "middle_lo": float(m["transient"].min()),
            "middle_hi": float(m["transient"].max()), "middle_ratio_lo": float(m["ratio"].min()),
            "middle_ratio_hi": float(m["ratio"].max()),
            "control": float(df[df["ratio"] == 1.0]["transient"].iloc[0])}
