"""Studies of the added-mass extension, shared by the chapter ``added_mass.md``, the
claims registry and the tests. Expensive ones are cached on disk
(:func:`flexwing.base.cache.persistent`).

Two groups:

* **the paper's wings** with and without added mass: the control wing's terminal flight
  under each named variant (``VARIANTS``), and the refit (``REFIT``): the added-mass plate
  without the paper's centre-of-pressure torque, calibrated to the control's measurements by
  :func:`flexwing.studies.calibration.calibrate`, then tested out of sample on what it was not
  fitted to (the chordwise transients and ranges, each draw from its own release height);
* **APW's plate** in APW's dimensionless variables, for the comparison with the public MATLAB
  implementation ``danielecertini90/freely_falling_plate`` (the peer). The peer's parameters,
  initial conditions and the periods its comments quote are in ``PEER_CASES``; the numbers
  flexwing obtained by running the peer here are in the claims registry (origin "peer").
"""

from __future__ import annotations

import dataclasses
import functools
import inspect
import math

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from flexwing.base import formatting, perturb, validate
from flexwing.base.cache import persistent
from flexwing.base.compiled import jit
from flexwing.derive import scaling
from flexwing.flight import integration, metrics, simulate
from flexwing.models import added_mass as am
from flexwing.paper import designs
from flexwing.paper.constants import APW, PAPER
from flexwing.studies import bands, calibration
from flexwing.studies.paper import (
    LONG_FALL,
    chordwise_all,
    transient_fit,
)

#: Named model variants of the control-wing comparison: (model, model_options). Two fly the
#: added-mass plate with other coefficients than the paper's (``VARIANT_AERO``).
VARIANTS = {
    "rigid": ("rigid", None),
    "added_mass": ("added_mass", {}),
    "no_lift_torque": ("added_mass", {}),
    "refit_median": ("added_mass", {}),
    "no_rotary": ("added_mass", {"k_rotary": 0.0}),
    "rotary_only": ("added_mass", {"k_normal": 0.0, "k_tangential": 0.0}),
    "apw_forces": ("added_mass", {"forces": "apw"}),
    "apw_forces_no_added_mass": ("added_mass", {"forces": "apw", "k_normal": 0.0,
                                                "k_tangential": 0.0, "k_rotary": 0.0}),
}
VARIANT_LABELS = {
    "rigid": "paper's model (no added mass)",
    "added_mass": "paper's five coefficients + added mass (lift torque and Munk moment both "
                  "counted)",
    "no_lift_torque": "paper's coefficients + added mass, e = 0 (not refitted)",
    "refit_median": "refit: added mass, e = 0, posterior-median coefficients",
    "no_rotary": "paper's five coefficients + translational added mass only",
    "rotary_only": "paper's five coefficients + rotary added inertia only",
    "apw_forces": "APW's forces + added mass",
    "apw_forces_no_added_mass": "APW's forces, no added mass",
}


def _variant_aero(variant: str) -> dict | None:
    """The coefficients a variant flies instead of the paper's (None: the paper's)."""
    if variant == "no_lift_torque":
        return {"e": 0.0}
    if variant == "refit_median":
        return refit_median()
    return None


def _fly_kwargs(variant: str, **extra) -> dict:
    if variant not in VARIANTS:
        raise ValueError(f"variant = {variant!r}; the allowed values are {tuple(VARIANTS)}")
    model, opts = VARIANTS[variant]
    kw = {"model": model, **extra}
    if opts is not None:
        kw["model_options"] = dict(opts)
    return kw


@persistent
def control_long_flight(variant: str = "added_mass"):
    """A long fall (``LONG_FALL``) of the control wing under ``variant``."""
    kw = _fly_kwargs(variant, H=LONG_FALL)
    aero = _variant_aero(variant)
    paper = PAPER if aero is None else PAPER.with_aero(**aero)
    return simulate.fly(designs.control(paper), paper=paper, **kw)


def glide_intercept(df: pd.DataFrame, beta_deg: float, n_last: int = 6) -> float:
    """Depth (m, < 0 below the release point) at which the terminal glide line crosses the
    release vertical, whichever way the wing drifts."""
    ht = metrics.half_turns(df).iloc[-n_last:]
    return float(ht["z1"].iloc[-1] + abs(ht["x1"].iloc[-1]) * math.tan(math.radians(beta_deg)))


@functools.cache
def control_summary(variant: str = "added_mass") -> dict:
    r"""Terminal :math:`\beta` (deg), V (m/s), :math:`\Omega` (rad/s), St, transient (s), glide
    intercept (m) and drift direction of the control wing under ``variant``."""
    f = control_long_flight(variant)
    w = f.wing
    ht = metrics.half_turns(f.df)
    if len(ht) < 6:
        return {"variant": variant, "tumbles": False, "beta": math.nan, "V": math.nan,
                "Omega": math.nan, "St": math.nan, "transient": math.nan,
                "glide_intercept": math.nan, "drift": math.nan, "half_turns": len(ht),
                "mean_descent": float(math.degrees(math.atan2(-f.df["z"].iloc[-1],
                                                              abs(f.df["x"].iloc[-1]))))}
    term = metrics.terminal(f.df, w.W, w.V_g)
    return {"variant": variant, "tumbles": True, "beta": term["beta"], "V": term["V"],
            "Omega": term["Omega"], "St": term["St"],
            "transient": metrics.transient_duration(ht, term["beta"]),
            "glide_intercept": glide_intercept(f.df, term["beta"]),
            "drift": float(np.sign(f.df["x"].iloc[-1])), "half_turns": len(ht),
            "mean_descent": term["beta"]}


def control_table() -> pd.DataFrame:
    """control_summary for every variant (one row each)."""
    rows = [{"model": VARIANT_LABELS[v], **control_summary(v)} for v in VARIANTS]
    return pd.DataFrame(rows)


# ------------------------------------------------------ the refit without double counting
#: The added-mass model refitted (issue #24, item 3): the paper's force laws on the plate with
#: the air's added mass (2-D strip theory, :math:`k_n = k_t = k_r = 1`), without the paper's
#: separate centre-of-pressure torque (e = 0), its four other coefficients calibrated to the
#: control's measurements exactly as the paper's model is
#: (:func:`flexwing.studies.calibration.calibrate`: same data, priors, emulator, sampler and seeds).
#: Why this and not APW's force set: the lift torque :math:`-e W F_L` and the Munk moment
#: :math:`(m_t - m_n) u w` are two accounts of one physics, the moment of the lift about mid-chord
#: (for a thin plate in steady potential flow the Munk moment is exactly the lift acting at the
#: quarter chord), so keeping both counts it twice; dropping e keeps every other law of the paper,
#: so that the refit differs from the paper's calibrated model by added mass alone, and the
#: comparison stays inside one coefficient family with the same priors. APW's forms were fitted to
#: cards at :math:`\mathrm{Re} \sim 10^3` and, with their own values, do not make the control tumble
#: at all (``control_summary("apw_forces")``).
REFIT = calibration.Model(
    "added mass without the centre-of-pressure torque", "added_mass",
    ("C_L", "C_R", "C_D", "mu"), fixed=(("e", 0.0),),
    why="the Munk moment of added mass replaces the paper's lift torque, which stands for the "
        "same physics; the four other coefficients are refitted")


#: Every other flown draw of the refit flies the chordwise grid (24 of 48): 20 flights of 6 m a
#: draw keep the refit and its test near 20 s of CPU (the budget of #24: 30 s); the printed
#: quantiles carry the Monte Carlo error of that number of draws.
REFIT_STRIDE = 2


def refit() -> dict:
    """The calibration of :data:`REFIT` (cached by ``calibration.calibrate``)."""
    return calibration.calibrate(model=REFIT)


def refit_median() -> dict:
    """The refit's posterior median of each coefficient, rounded to the digits its Monte Carlo
    error supports (:func:`flexwing.studies.calibration.monte_carlo_error`), with e = 0: the
    coefficients of the one representative flight (variant ``"refit_median"``)."""
    r = refit()
    t = calibration.posterior_table(r).set_index("parameter")
    err = calibration.monte_carlo_error(r)
    out = {n: round(float(t.loc[n, "median"]),
                    calibration.decimals_for(err[n] * float(t.loc[n, "median"])))
           for n in REFIT.parameters}
    return {**dict(REFIT.fixed), **out}


def refit_flights() -> pd.DataFrame:
    """The chordwise band grid flown under every flown draw of the refit, each from its own
    release height (:func:`flexwing.studies.bands.flights` with ``model=REFIT``, every
    ``REFIT_STRIDE``-th draw): the out-of-sample test, since no chordwise number entered the
    fit."""
    return bands.flights("chordwise", REFIT, REFIT_STRIDE)


def _fits_per_draw(df: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for d, g in df.groupby("draw", sort=True):
        w = float(g["weight"].max())
        ok = g[g["status"] == "ok"]
        ctrl = ok[np.isclose(ok["ratio"], 1.0) & (ok["family"] == designs.CHORDWISE[0])]
        fit = transient_fit(ok) if len(ok) >= 3 else {"tau_0": math.nan, "k": math.nan}
        rows.append({"draw": d, "weight": w, "tau_0": fit["tau_0"], "slope": fit["k"],
                     "control range": float(ctrl["range"].iloc[0]) if len(ctrl) else math.nan,
                     "control transient": float(ctrl["transient"].iloc[0]) if len(ctrl)
                     else math.nan,
                     "tumbling": int(len(ok))})
    out = pd.DataFrame(rows)
    out["weight"] = out["weight"] / out["weight"].sum()
    return out


def out_of_sample(model: str = "refit") -> pd.DataFrame:
    r"""Per flown draw of the refit (``model="refit"``) or of the paper's calibrated model
    (``"rigid"``, :func:`flexwing.studies.bands.flights`): the fit :math:`\tau` =
    max(:math:`\tau_0`, k I*) to its chordwise transients (:math:`\tau_0`, slope k), the control's
    range from the draw's H (and H) and its transient, the number of band-grid designs that tumble
    (of ``N_BAND_DESIGNS``), and the draw's weight."""
    return _out_of_sample(validate.choice("model", model, ("refit", "rigid"))).copy()


@functools.cache  # read by every quantile of the chapter and the registry: fitted once
def _out_of_sample(model: str) -> pd.DataFrame:
    fl = refit_flights() if model == "refit" else bands.flights("chordwise")
    out = _fits_per_draw(fl)
    d = bands._draws(REFIT if model == "refit" else None).set_index("draw")["H"]
    out["H"] = out["draw"].map(d)
    return out


#: Rows of a chordwise band table: both families on ``bands.CHORD_GRID`` (ratio 1 once each).
N_BAND_DESIGNS = len(designs.CHORDWISE) * len(bands.CHORD_GRID)
OOS_MODELS = {"paper's model, calibrated": "rigid", "refit (added mass, e = 0)": "refit"}


def transient_comparison() -> pd.DataFrame:
    r""":math:`\tau_0` and the slope of the chordwise transients (fit max(:math:`\tau_0`, k I*)):
    the paper's model with the paper's coefficients (the book's sweep), the calibrated paper's model
    and the refit (posterior median and 95 % interval over their draws, printed with their Monte
    Carlo error, :func:`refit_parts`), and the scaling laws."""
    tau_lin = scaling.evaluate(scaling.derive_tau_linear().result)
    slope_ang = scaling.evaluate(scaling.derive_tau_angular().result, **{"I^*": 1.0})
    fit = transient_fit(chordwise_all())
    rows = [{"model": "paper's model, paper's coefficients", "tau_0 (s)": fit["tau_0"],
             "tau_0 95 %": "—", "slope (s per unit I*)": fit["k"], "slope 95 %": "—"}]
    for label, m in OOS_MODELS.items():
        t0, k = refit_parts("tau_0", m), refit_parts("slope", m)
        rows.append({"model": label, "tau_0 (s)": t0[0], "tau_0 95 %": t0[1],
                     "slope (s per unit I*)": k[0], "slope 95 %": k[1]})
    rows.append({"model": "scaling laws", "tau_0 (s)": tau_lin, "tau_0 95 %": "—",
                 "slope (s per unit I*)": slope_ang, "slope 95 %": "—"})
    return pd.DataFrame(rows)


def refit_quantiles(column: str, model: str = "refit") -> tuple[float, float, float]:
    """Weighted 2.5, 50 and 97.5 % quantiles of ``column`` of :func:`out_of_sample` (or, for
    "beta", "V", "Omega", "St" of the refit, over its flown draws: the in-sample fit), each
    rounded to the decimals its Monte Carlo error supports
    (:func:`flexwing.studies.calibration.rounded_quantiles`)."""
    return calibration.rounded_quantiles(*_refit_sample(column, model))


def refit_quantiles_with_error(column: str, model: str = "refit") -> tuple:
    """The quantiles of :func:`refit_quantiles`, unrounded, and the Monte Carlo standard error
    of each (:func:`flexwing.studies.calibration.quantiles_with_error`): what the book prints,
    as :func:`flexwing.base.formatting.quantiles_text` writes it. The chain and its flown draws
    are one realisation: another integration method (``make perturb``) gives another, whose
    quantiles differ from these by about their error."""
    return calibration.quantiles_with_error(*_refit_sample(column, model))


#: Columns of :func:`out_of_sample` that count (designs that tumble): printed at a resolution of 1.
COUNTS = ("tumbling",)


def _step(column: str) -> int | None:
    """The resolution a column is printed at: 1 for a count of :data:`COUNTS`, else none."""
    return 1 if column in COUNTS else None


def refit_text(column: str, model: str = "refit", unit: str = "") -> str:
    """:func:`refit_quantiles_with_error` as printed: "median ± U (95 % interval lo–hi, ends ±
    U)" (:func:`flexwing.base.formatting.quantiles_text`; a count of :data:`COUNTS` to whole
    numbers)."""
    return formatting.quantiles_text(*refit_quantiles_with_error(column, model), unit,
                                     step=_step(column))


def refit_parts(column: str, model: str = "refit", unit: str = "") -> tuple[str, str]:
    """The (median, interval) texts of :func:`refit_text`
    (:func:`flexwing.base.formatting.quantiles_parts`)."""
    return formatting.quantiles_parts(*refit_quantiles_with_error(column, model), unit,
                                      step=_step(column))


def refit_estimate(column: str, model: str = "refit", scale: float = 1.0) -> formatting.Estimate:
    """The weighted posterior median of :func:`refit_quantiles_with_error`, times ``scale``, with
    its Monte Carlo standard error, as a :class:`flexwing.base.formatting.Estimate`: what the
    registry's rows print (``median ± U``) and compare by its interval (a count of
    :data:`COUNTS` at a resolution of 1, as :func:`refit_text` prints it)."""
    q, se = refit_quantiles_with_error(column, model)
    floor = (_step(column) or 0) / formatting.COVERAGE
    return formatting.Estimate(float(q[1]) * scale, max(float(se[1]), floor) * scale)


def refit_interval_text(column: str, model: str = "refit", unit: str = "") -> str:
    """The 95 % interval of :func:`refit_text` alone: "lo–hi, ends ± U"."""
    return refit_parts(column, model, unit)[1]


def _refit_sample(column: str, model: str):
    """(values, weights) of ``column`` over the draws (see :func:`refit_quantiles`)."""
    if column in ("beta", "V", "Omega", "St"):
        if model != "refit":
            raise ValueError(f"model = {model!r}: the in-sample column {column!r} is the "
                             "refit's (the paper's calibration: studies.calibration)")
        r = refit()
        return r["draws"][column].to_numpy(float), r["weights"]
    df = out_of_sample(model)
    if column not in df or column in ("draw", "weight"):
        raise ValueError(f"column = {column!r}; the allowed values are "
                         f"{[c for c in df.columns if c not in ('draw', 'weight')]}")
    return df[column].to_numpy(float), df["weight"].to_numpy(float)


# ------------------------------------------------------------- APW's dimensionless plate
#: The peer's six cases (file GitHub_Andersen_Pesavento_Wang2005Fig3.m at commit 138c2d3):
#: (label, I*, the period T its comments quote, initial state :math:`(u, v, \omega, \theta, x, y)`).
#: Its script integrates from t = 0 to 4 T with MATLAB's ode45 at default tolerances.
PEER_COMMIT = "138c2d337314f119106879e320560a0adbc4d9c0"
PEER_CASES = (
    ("3a", 1.1, 8.1, (0.001, 0.001, 0.001, math.pi / 4, 4.0, 0.0)),
    ("3b", 1.4, 17.3, (0.001, 0.001, 0.001, math.pi / 4, 4.0, 0.0)),
    ("3c", 1.45, 34.1, (0.001, 0.001, 0.001, math.pi / 4, 4.0, 0.0)),
    ("3d", 1.6, 43.4, (0.001, 0.001, 0.001, -4 * math.pi / 9, -25.0, 0.0)),
    ("3e", 2.2, 12.1, (0.001, 0.001, 0.001, math.pi / 4, 4.0, 0.0)),
    ("3f", 3.0, 12.1, (0.001, 0.001, 0.001, math.pi / 4, 4.0, 0.0)),
)
APW_DT = 0.01  # output step in APW's time unit a / U
APW_RTOL = 1e-10


#: One-term what-ifs for the diagnosis (none is flexwing's model): "derived" is APW's forms on
#: the derived Kirchhoff equations; "mu1_zero" drops the linear dissipative torque;
#: "gravity_mirrored" reverses the sign of the weight's component along the chord
#: (:math:`-\sin\theta` :math:`\to +\sin \theta` in the u equation) while keeping everything else,
#: as a sign-convention slip between the gravity term and the kinematics would.
WHAT_IFS = ("derived", "mu1_zero", "gravity_mirrored")


def _gravity_mirrored_rhs(t, y, p):
    d = am.rhs(t, y, p)
    c, s = math.cos(y[4]), math.sin(y[4])
    extra = 2 * p.weight * s / (p.m + p.m_t)  # +W sin(theta) instead of -W sin(theta)
    d[2] += extra * c
    d[3] += extra * s
    return d


@persistent
def apw_run(I_star: float, y0: tuple, t_end: float, inertia: str = "ellipse",
            what_if: str = "derived"):
    r"""Integrate APW's dimensionless plate from APW's state ``y0`` =
        :math:`(u, v, \omega, \theta, x, y)` to ``t_end``; returns (t, Y) with flexwing's lab-frame
        states."""

    if what_if not in WHAT_IFS:
        raise ValueError(f"what_if = {what_if!r}; the allowed values are {WHAT_IFS}")
    apw = dataclasses.replace(APW, mu_1=0.0) if what_if == "mu1_zero" else APW
    p = am.apw_dimensionless(I_star, apw=apw, inertia=inertia)
    f = _gravity_mirrored_rhs if what_if == "gravity_mirrored" else am.rhs
    t, Y, _ = integration.integrate(f, am.apw_state(*y0), p, H=1.0e9, t_max=t_end,
                                 rtol=APW_RTOL, atol=np.full(6, 1e-12), dt_out=APW_DT,
                                 chunk=50.0)
    return t, Y


def classify(t, Y, tail: float = 0.5) -> dict:
    r"""Regime over the last ``tail`` of a run (states in flexwing's layout, APW's units):

    * "tumbling": the plate turns by more than two full turns, and at least 90 % of all its
      turning goes one way; period = the mean time per full turn;
    * "fluttering": :math:`\theta` swings within less than half a turn; period = the mean time
      between successive upward zero crossings of :math:`\dot\theta` (one full swing back and
      forth);
    * "mixed": anything else (swings that go over the edge-on position, turn reversals).

    When the swing times do not repeat (no period up to ``N_MAX`` swings, :func:`section_period`:
    a chaotic motion), the period is their mean with its standard error
    (:class:`flexwing.base.formatting.Estimate`): one run's mean of a chaotic motion moves with
    the last bits of the arithmetic.

    Also the mean descent rate (in a/(a/U) = U) and the swing amplitude of :math:`\theta` (deg)."""
    t, Y = np.asarray(t), np.asarray(Y)
    keep = t >= t[0] + (1 - tail) * (t[-1] - t[0])
    t, Y = t[keep], Y[keep]
    th, om = Y[:, 4], Y[:, 5]
    turned, span = th[-1] - th[0], t[-1] - t[0]
    swing = float(np.degrees(np.ptp(th)))
    total = float(np.sum(np.abs(np.diff(th))))
    if abs(turned) > 4 * math.pi and abs(turned) >= 0.9 * total:
        regime, period = "tumbling", 2 * math.pi * span / abs(turned)
    else:
        up = np.nonzero((om[:-1] < 0) & (om[1:] >= 0))[0]
        tz = t[up] - om[up] * (t[up + 1] - t[up]) / (om[up + 1] - om[up])
        d = np.diff(tz)
        period = float(np.mean(d)) if len(tz) > 2 else math.nan
        if len(d) > 2 and section_period(d) is None:
            period = formatting.Estimate.of(d)
        regime = "fluttering" if swing < 180.0 else "mixed"
    return {"regime": regime, "period": period if isinstance(period, formatting.Estimate)
            else float(period),
            "descent_rate": float(-(Y[-1, 1] - Y[0, 1]) / span),
            "swing": swing if regime != "tumbling" else math.nan}


N_PERIODS = 40  # each peer case is run to 40 of its quoted periods for the regime


def peer_comparison(inertia: str = "ellipse") -> pd.DataFrame:
    r"""flexwing in APW's variables on the peer's six cases: :math:`\theta` and (x, y) at t = T, and
    the regime and period over the second half of a run to 40 T."""
    rows = []
    for label, I_star, T, y0 in PEER_CASES:
        t, Y = apw_run(I_star, y0, N_PERIODS * T, inertia)
        i = int(round(T / APW_DT))
        c = classify(t, Y)
        rows.append({"case": label, "I*": I_star, "T quoted": T, "theta(T)": float(Y[i, 4]),
                     "x(T)": float(Y[i, 0]), "y(T)": float(Y[i, 1]), **c})
    df = pd.DataFrame(rows)
    df["period"] = pd.Series([r["period"] for r in rows], dtype=object)  # keeps an Estimate
    return df


def peer_row(label: str, inertia: str = "ellipse") -> dict:
    df = peer_comparison(inertia)
    row = df[df["case"] == label].iloc[0]
    return {k: row[k] for k in row.index}  # to_dict() would turn an Estimate into a float


APW_SCAN = (0.25, 0.5, 0.75, 1.0, 1.1, 1.25, 1.4, 1.45, 1.6, 1.8, 2.0, 2.2, 2.5, 3.0, 4.0, 6.0,
            10.0)
SCAN_T = 800.0  # APW time units


def regime_scan(inertia: str = "ellipse", what_if: str = "derived", grid=APW_SCAN) -> pd.DataFrame:
    r"""Regime and period against I*, released from rest at :math:`\theta = 45^\circ` (the peer's
    3a)."""
    y0 = PEER_CASES[0][3]
    rows = []
    for I_star in grid:
        t, Y = apw_run(I_star, y0, SCAN_T, inertia, what_if)
        rows.append({"I*": I_star, **classify(t, Y)})
    return pd.DataFrame(rows)


REGIME_CODES = {"fluttering": 0.0, "mixed": 0.5, "tumbling": 1.0}


def regime_code(label: str, inertia: str = "ellipse") -> float:
    """0 fluttering, 0.5 mixed, 1 tumbling: flexwing's regime on the peer's case ``label``."""
    return REGIME_CODES[peer_row(label, inertia)["regime"]]


# ------------------------------------------------ APW's published results (APW 2005b)
#: Where the published numbers below come from. flexwing could not read APW's paper itself; it
#: read a public model specification that transcribes it (a Markdown file in a public GitHub
#: repository, found through a code index that does not name the repository; it describes
#: itself as a draft transcription of the PDF's text awaiting a second reader). It gives APW's
#: equations (4.7)-(4.9) and (5.1)-(5.3), their parameter values, the regimes of their Fig. 3,
#: the heteroclinic transition, the saddle's eigenvalues, the Hopf curve (6.3) and the Lyapunov
#: exponent. The registry quotes those numbers (rows peer.apw.*).
APW_TEXT = ("Andersen, Pesavento & Wang, J. Fluid Mech. 541, 91-104 (2005), 'Analysis of "
            "transitions between fluttering, tumbling and steady descent of falling cards', "
            "as transcribed in a public model specification")

#: The published regimes of APW's Fig. 3 (as transcribed), in flexwing's words, by I*.
APW_FIG3 = ((1.1, "fluttering"), (1.4, "tumbling, period one"), (1.45, "tumbling, period two"),
            (1.6, "periodic mixture"), (2.2, "chaotic"), (3.0, "fluttering"))
FINE_REGIMES = ("fluttering", "tumbling, period one", "tumbling, period two",
                "periodic mixture", "chaotic", "other")
#: flexwing's release for the Fig. 3 runs (APW's initial states are not in the text available;
#: its periodic solutions are said not to depend on them after short transients): the peer's
#: 3a state, nearly at rest at 45 degrees.
FIG3_Y0 = PEER_CASES[0][3]
FIG3_T = 2000.0  # APW time units; the section is read over the second half
PERIODIC_RTOL = 1e-3  # successive section intervals repeating to 0.1 % count as periodic
N_MAX = 6  # longest period (in section crossings) looked for


def _crossings(t, f):
    """Times where ``f`` crosses zero upwards (linear interpolation between output steps)."""
    i = np.nonzero((f[:-1] < 0) & (f[1:] >= 0))[0]
    return t[i] - f[i] * (t[i + 1] - t[i]) / (f[i + 1] - f[i])


def section_intervals(t, Y, tail: float = 0.5):
    r"""Intervals between successive crossings of a Poincare section over the last ``tail``:
    for a plate that tumbles (turns one way), its edge-on passages :math:`\theta = \pi/2 + k \pi`
    (so the plate's front-back symmetry makes a period-one tumble one half turn); otherwise the
    upward zero crossings of :math:`\dot\theta`."""
    t, Y = np.asarray(t), np.asarray(Y)
    keep = t >= t[0] + (1 - tail) * (t[-1] - t[0])
    t, Y = t[keep], Y[keep]
    c = classify(t, Y, tail=1.0)
    if c["regime"] == "tumbling":
        sgn = np.sign(Y[-1, 4] - Y[0, 4])
        ph = sgn * Y[:, 4] - math.pi / 2
        k = np.floor(ph / math.pi)
        i = np.nonzero(np.diff(k) > 0)[0]
        frac = ((k[i + 1] * math.pi) - ph[i]) / (ph[i + 1] - ph[i])
        times = t[i] + frac * (t[i + 1] - t[i])
    else:
        times = _crossings(t, Y[:, 5])
    return c["regime"], np.diff(times)


def section_period(intervals, rtol: float = PERIODIC_RTOL, n_max: int = N_MAX):
    r"""Smallest :math:`n \le n_{\text{max}}` with interval[k + n] = interval[k] (to ``rtol``) for
    every k; None when there is none (aperiodic) or too few crossings to tell."""
    d = np.asarray(intervals)
    for n in range(1, n_max + 1):
        if len(d) >= 4 * n and np.allclose(d[n:], d[:-n], rtol=rtol, atol=0.0):
            return n
    return None


def fine_regime(t, Y) -> dict:
    """APW's finer regime labels from a long run: fluttering, tumbling of period one or two
    (in half turns), periodic mixture (turns over and back, periodically) or chaotic (no
    period up to ``N_MAX`` crossings); "other" for anything else."""
    regime, d = section_intervals(t, Y)
    n = section_period(d)
    if regime == "tumbling":
        label = {1: "tumbling, period one", 2: "tumbling, period two"}.get(n, "other")
    elif regime == "fluttering":
        label = "fluttering" if n == 1 else "other"
    else:
        label = "periodic mixture" if n is not None else "chaotic"
    c = classify(t, Y)
    return {"regime": label, "section period": n, "swing": c["swing"],
            "descent_rate": c["descent_rate"]}


@persistent
def fig3_run(I_star: float, inertia: str = "ellipse", what_if: str = "derived"):
    return apw_run(I_star, FIG3_Y0, FIG3_T, inertia, what_if)


def fig3_table(inertia: str = "ellipse", what_if: str = "derived") -> pd.DataFrame:
    """flexwing's fine regime at each I* of APW's Fig. 3, next to the published one."""
    rows = []
    for I_star, published in APW_FIG3:
        t, Y = fig3_run(I_star, inertia, what_if)
        rows.append({"I*": I_star, "published (APW Fig. 3)": published, **fine_regime(t, Y)})
    return pd.DataFrame(rows)


#: The mapping both codes use and the one-term changes tried against APW's Fig. 3.
WHAT_IF_CASES = (("elliptic plate, I = m a^2/4 (as derived; = peer)", "ellipse", "derived"),
                 ("rectangular plate, I = m a^2/3", "rectangle", "derived"),
                 ("no linear torque (mu_1 = 0)", "ellipse", "mu1_zero"),
                 ("weight along the chord sign-reversed", "ellipse", "gravity_mirrored"))


#: The what-if table compares regimes at the level its question needs (which one-term change
#: keeps APW's Fig. 3): "chaotic" and "periodic mixture" are one class there, "irregular". The
#: split between them rests on finding a period of up to ``N_MAX`` crossings in a finite tail,
#: which a last-bit change of a run can flip where a periodic window sits inside chaos (the
#: perturbation test, ``make perturb``, found it so for the rectangular plate at I* = 2.2); the
#: registry's rows on the model as derived keep the fine labels, which no perturbation moves.
IRREGULAR = ("periodic mixture", "chaotic")


def coarse_regime(regime: str) -> str:
    """``regime`` of ``FINE_REGIMES`` at the what-if table's level (``IRREGULAR`` merged)."""
    if regime not in FINE_REGIMES:
        raise ValueError(f"regime = {regime!r}; the allowed values are {FINE_REGIMES}")
    return "irregular" if regime in IRREGULAR else regime


def what_if_table() -> pd.DataFrame:
    """flexwing's regime at each I* of APW's Fig. 3 for the mapping both codes use and for
    each one-term change, at the level of :func:`coarse_regime`, with the number of the six
    published regimes (at the same level) each one gives."""
    rows = []
    for label, inertia, what_if in WHAT_IF_CASES:
        df = fig3_table(inertia, what_if)
        got = df["regime"].map(coarse_regime)
        published = df["published (APW Fig. 3)"].map(coarse_regime)
        row = {"variant": label}
        for I_star, r in zip(df["I*"], got, strict=True):
            row[f"I* = {I_star:g}"] = r
        row["agrees with Fig. 3"] = int((got == published).sum())
        rows.append(row)
    return pd.DataFrame(rows)


def fig3_code(I_star: float) -> float:
    """Index of flexwing's fine regime at ``I_star`` in ``FINE_REGIMES`` (registry rows)."""
    t, Y = fig3_run(I_star)
    return float(FINE_REGIMES.index(fine_regime(t, Y)["regime"]))


def tumbles(I_star: float, y0=FIG3_Y0, t_end: float = 800.0) -> bool:
    """True when the plate turns more than two full turns over the second half of the run."""
    t, Y = apw_run(I_star, y0, t_end)
    keep = t >= t_end / 2
    return bool(abs(Y[-1, 4] - Y[keep][0, 4]) > 4 * math.pi)


@persistent
def heteroclinic_I_star(lo: float = 1.1, hi: float = 1.4, xtol: float = 2e-6) -> float:
    """The I* of the fluttering-to-tumbling transition, by bisection on :func:`tumbles` (the
    plate at ``lo`` flutters, at ``hi`` it tumbles; both are checked)."""
    if tumbles(lo) or not tumbles(hi):
        raise ValueError(f"the bracket [{lo}, {hi}] does not hold the transition")
    while hi - lo > xtol:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if tumbles(mid) else (mid, hi)
    return 0.5 * (lo + hi)


def _jacobian(p, y, h: float = 1e-7):
    r"""Central differences. At :math:`\dot\theta = 0` the quadratic torque
    :math:`\mu_2 \lvert w\rvert w` differences to :math:`\mu_2 h` (2e-8 here) instead of its
    derivative 0: a bias of that size in any damping."""
    y = np.asarray(y, float)
    return np.column_stack([(am.rhs(0.0, y + h * e, p) - am.rhs(0.0, y - h * e, p)) / (2 * h)
                            for e in np.eye(len(y))])


def _fixed_speed(p, theta: float, along_chord: bool) -> float:
    """Speed of steady descent with the plate at ``theta`` (edge-on: moving along the chord;
    broadside: along the normal), from flexwing's right-hand side."""

    def vz_dot(V):
        y0 = (-V, 0.0, 0.0, theta) if along_chord else (0.0, -V, 0.0, theta)
        return am.rhs(0.0, np.array(am.apw_state(*y0), float), p)[3]

    return float(brentq(vz_dot, 1e-3, 50.0, xtol=1e-14))


def edge_on_speed(I_star: float = 1.2191) -> float:
    r"""APW's V: steady edge-on descent :math:`(\theta = \pi/2)`, solved from flexwing's rhs."""
    return _fixed_speed(am.apw_dimensionless(I_star), math.pi / 2, True)


def broadside_speed(I_star: float = 1.2191) -> float:
    r"""APW's W: steady broadside descent :math:`(\theta = 0)`, solved from flexwing's rhs."""
    return _fixed_speed(am.apw_dimensionless(I_star), 0.0, False)


def edge_on_eigenvalues(I_star: float | None = None) -> dict:
    """Eigenvalues of flexwing's linearisation at the edge-on fixed point, at ``I_star``
    (default: flexwing's own transition :func:`heteroclinic_I_star`). The two zero
    eigenvalues of the position (x, z) are dropped."""
    I_star = heteroclinic_I_star() if I_star is None else I_star
    p = am.apw_dimensionless(I_star)
    V = edge_on_speed(I_star)
    ev = np.linalg.eigvals(_jacobian(p, am.apw_state(-V, 0.0, 0.0, math.pi / 2)))
    ev = ev[np.abs(ev) > 1e-8]
    real = np.sort(ev[np.abs(ev.imag) < 1e-9].real)
    pair = ev[ev.imag > 1e-9]
    return {"lambda_s": float(real[0]), "lambda_u": float(real[-1]),
            "re_pm": float(pair[0].real), "im_pm": float(pair[0].imag)}


def broadside_growth(mu_1: float, I_star: float) -> float:
    """Largest real part of the oscillatory eigenvalues at the broadside fixed point."""

    p = am.apw_dimensionless(I_star, apw=dataclasses.replace(APW, mu_1=mu_1))
    W = broadside_speed(I_star)
    ev = np.linalg.eigvals(_jacobian(p, am.apw_state(0.0, -W, 0.0, 0.0)))
    return float(ev[np.abs(ev.imag) > 1e-9].real.max())


def hopf_mu_1(I_star: float) -> float:
    r"""The linear damping :math:`\mu_1` at which broadside descent loses stability (a complex pair
    crosses the imaginary axis), by root-finding on flexwing's linearisation."""

    return float(brentq(broadside_growth, 1e-3, 10.0, args=(I_star,), xtol=1e-12))


@jit
def _rk4_step(y, p, h):
    """One classical Runge-Kutta step of :func:`flexwing.models.added_mass.rhs`."""
    k1 = am.rhs(0.0, y, p)
    k2 = am.rhs(0.0, y + 0.5 * h * k1, p)
    k3 = am.rhs(0.0, y + 0.5 * h * k2, p)
    k4 = am.rhs(0.0, y + h * k3, p)
    return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


@jit
def _benettin(y, p, d0, n_align, n_units, n_sub):
    r"""Mean log growth per unit time of a separation of size ``d0`` between two trajectories,
    renormalised every unit of time, over ``n_units`` units after ``n_align`` (not averaged);
    ``n_sub`` Runge-Kutta steps per unit. The separation is measured in
    :math:`(v_x, v_z, \theta, \dot\theta)`: the position (x, z) feeds nothing back."""
    h = 1.0 / n_sub
    e = np.zeros(6)
    e[2] = d0
    yb = y + e
    total = 0.0
    for k in range(n_align + n_units):
        for _ in range(n_sub):
            y = _rk4_step(y, p, h)
            yb = _rk4_step(yb, p, h)
        d = yb - y
        d[0] = 0.0
        d[1] = 0.0
        n = math.sqrt(d[2] * d[2] + d[3] * d[3] + d[4] * d[4] + d[5] * d[5])
        if k >= n_align:
            total += math.log(n / d0)
        yb = y + d * (d0 / n)
    return total / n_units


#: The Lyapunov estimate's ensemble (see :func:`lyapunov_max`).
#: 256 independent members. The verdict at half the tolerance asks whether the interval reaches
#: 0.135, the lower end of APW's range at half its width: with 16 members (0.139 ± 0.003) or 64
#: (0.139 ± 0.002) its lower end lay one or two standard errors above 0.135, and perturbed
#: realisations (another integration method to the attractor, rtol changed by 3 %) printed
#: 0.138 ± 0.003 and 0.137 ± 0.002, touching it; with 256 it lies about six above.
LYAP_MEMBERS = 256  # independent members
#: The members are computed in this many parts, side by side (``make prefill``).
LYAP_PARTS = 4
LYAP_UNITS = 1000  # averaged units of a/U per member
LYAP_ALIGN = 100  # units per member that turn the separation into the leading direction
LYAP_SPACING = 50.0  # a/U between the members' starting states on the attractor
LYAP_SUBSTEPS = 100  # Runge-Kutta steps per a/U (step 0.01)


@persistent
def lyapunov_max(I_star: float = 2.2, members: int = LYAP_MEMBERS, t_member: int = LYAP_UNITS,
                 t_align: int = LYAP_ALIGN, d0: float = 1e-8,
                 substeps: int = LYAP_SUBSTEPS) -> formatting.Estimate:
    """Largest Lyapunov exponent (per a/U), with its numerical uncertainty.

    Each member follows two trajectories ``d0`` apart, renormalised every a/U (Benettin), for
    ``t_align`` units that are not averaged and ``t_member`` that are; the members start
    ``LYAP_SPACING`` apart on one run past the release transient (200 a/U), so that their
    finite-time exponents are independent draws. The result is their mean with its standard
    error (:class:`flexwing.base.formatting.Estimate`), printed as mean ± 2 s: a single long
    trajectory gives one such draw, whose digits move with the last bits of the arithmetic.
    The members are computed in :data:`LYAP_PARTS` interleaved parts
    (:func:`lyapunov_part`, each its own cache entry, so that ``make prefill`` computes them
    side by side); the mean and its error do not depend on the order (exact sums).

    The integration is a compiled fixed-step Runge-Kutta scheme (no BLAS, no adaptive error
    norm, so no CPU-dependent library kernel enters it): at step 0.01 its error over one unit of
    time is at most 2e-9 of the state (measured against DOP853 at rtol 1e-13 over 200 units),
    a relative change of the separation far below the members' spread."""
    values = []
    for part in range(LYAP_PARTS):
        values += lyapunov_part(part, I_star, members, t_member, t_align, d0, substeps)
    return formatting.Estimate.of(values)


@persistent
def lyapunov_part(part: int, I_star: float = 2.2, members: int = LYAP_MEMBERS,
                  t_member: int = LYAP_UNITS, t_align: int = LYAP_ALIGN, d0: float = 1e-8,
                  substeps: int = LYAP_SUBSTEPS) -> list[float]:
    """The finite-time exponents of members ``part``, ``part + LYAP_PARTS``, ... of
    :func:`lyapunov_max` (every part integrates the same run to the attractor)."""
    validate.choice("part", part, tuple(range(LYAP_PARTS)))
    p = am.apw_dimensionless(I_star)
    t0 = 200.0
    t, Y = apw_run(I_star, FIG3_Y0, t0 + LYAP_SPACING * (members - 1))
    n_sub = perturb.steps(substeps)
    values = []
    for k in range(part, members, LYAP_PARTS):
        i = int(round((t0 + LYAP_SPACING * k) / APW_DT))
        y = np.ascontiguousarray(Y[i], dtype=float)
        values.append(_benettin(y, p, d0, t_align, t_member, n_sub))
    return values


#: Studies ``make prefill`` computes before the chapters run (``flexwing.prefill``).
PREFILL = [
    ("added mass: refit (calibration of REFIT)", refit, (), True),
    ("added mass: refit's chordwise test flights", refit_flights, (), True),
    ("added mass: APW what-if regimes", what_if_table, (), "long"),
    ("added mass: APW regime scan (rectangle)", regime_scan, ("rectangle",)),
    ("added mass: peer cases", peer_comparison, ()),
    ("added mass: APW Fig. 3 regimes", fig3_table, ()),
    ("added mass: APW heteroclinic transition", heteroclinic_I_star, ()),
    # each part with the arguments lyapunov_max passes it (its defaults), so the keys match
    *[(f"added mass: APW Lyapunov exponent, part {k + 1} of {LYAP_PARTS}", lyapunov_part,
       (k, *(q.default for q in inspect.signature(lyapunov_max).parameters.values())), "long")
      for k in range(LYAP_PARTS)],
    ("added mass: APW Lyapunov exponent", lyapunov_max, ()),
]
