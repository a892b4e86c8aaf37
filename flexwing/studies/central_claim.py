r"""The paper's central claim put to a physical test: can tip flutter give a 15 % longer range?

The paper reports that wings with flexible tips at :math:`L_r/L = 0.75` fly about 15 % farther than
the rigid control, that its quasi-steady model does not show it, and that flutter-induced drag
reduction (a weaker tip vortex measured in a wind tunnel) is the candidate mechanism. This module
computes what the text's own numbers and beam theory allow about that mechanism. Everything is
flexwing's extension, not the paper's model.

Plausibility budget (one flexible tip, :math:`\hat L = L_f/2 = (1 - \lambda) L / 2`, one sheet)::

    f_vac = (beta_1^2 / 2 pi) sqrt(E J / (sigma_f W L_hat^4))      clamped-free beam, first mode
    f_air = f_vac / sqrt(1 + m_a / (sigma_f W))                    with the air's added mass
    m_a   = rho pi (W/2)^2                                         per unit span (2-D flat plate)
    U_R   = U / (f W)                                              reduced velocity
    zeta  = q L_hat^4 / (8 E J),  q = (1/2) rho U^2 C_D W          static tip deflection

``J = W h_f^3 / 12`` and ``sigma_f = rho_eff h_f`` (the sheet density of the flown 1.30 g, as the
flights use; the stiffness chapter's cantilever uses the printed :math:`\rho_s`, 10 % lighter). The
added mass is the normal added mass per unit span of the strip-theory plate of
:func:`flexwing.models.added_mass.added_masses` (derived in :mod:`flexwing.derive.kirchhoff`):
every spanwise strip of the tip is a 2-D flat plate of chord W moving normal to itself. A tip
shorter than its chord lets the air escape round its free end, so the strip value is an upper
bound on the added mass and :math:`f_{\text{air}}` a lower bound on the frequency in air: the true
frequency lies between :math:`f_{\text{air}}` and :math:`f_{\text{vac}}`. The static load takes the
largest (broadside) drag coefficient :math:`C_D` of the paper's fit and ignores the tip's weight and
inertia, which oppose it (":math:`M_{\text{aero}} / M_{\text{inertia}}` = 3/2" in the paper's
scaling): :math:`\zeta` is an upper bound on the static deflection.

The go/no-go reading rests on the paper's own tunnel observation (``TUNNEL_ANCHOR``): "at V = 1 m/s,
we observed little or no deflection for all wing tips", and at 2 m/s flutter of 2-30 mm. The most
flexible tip the paper names is the stiffness test's :math:`L_f/2 = 57.5` mm. flexwing assumes that
onset is set by the reduced velocity :math:`U/(f_n W)` (same sheet, same chord, the same angles of
attack), so that a tip in flight at a reduced velocity below that of the 57.5 mm tip at 1 m/s is
where the tunnel saw no flutter ("excluded"), one at or above that tip's value at 2 m/s is where it
saw flutter ("possible"), and between the two the text does not decide ("undetermined"). The flight
speed is the top of the quoted range (1.9 m/s, the least favourable to "excluded");
``speed_with_rotation`` adds the tumbling's own chordwise speed :math:`\Omega W / 2` at the top
quoted :math:`\Omega`, an upper bound on the wind any part of the tip sees.

Resolution of the drop tests (``detectable_difference``): the text gives seven flights per wing
and no spread of the ranges. flexwing reads the only quoted flight-to-flight number, the
chordwise wings' "43 ± 1 deg", as the standard deviation :math:`\sigma_{\beta}` of one flight's
terminal angle (``RESOLUTION_READING``), turns it into a range spread by the glide law
:math:`x = H / \tan(\beta)`, :math:`\sigma_x / x = \sigma_{\beta} / (\sin \beta \cos \beta)`, and
asks for the smallest difference of two seven-flight means that a two-sided t test at 5 % detects
with 80 % power: :math:`\delta = (t_{0.975, 12} + t_{0.80, 12}) \sqrt{2 / 7}\, \sigma_x`. The other
reading (the ±1 deg is the spread of the wings' means) is computed beside it.

Meandering (``meander_circulation``): a Lamb-Oseen tip vortex (vorticity
:math:`\omega = \Gamma / (\pi r_c^2) \exp(-r^2 / r_c^2)`) whose centre follows a tip fluttering as A
:math:`\sin(\phi)`, time-averaged over whole periods, and the circulation of that mean field inside
a circle of radius R about the mean centre: the fraction of a 2-D Gaussian (variance
:math:`r_c^2 / 2` per axis) centred at distance A :math:`\lvert \sin \phi\rvert` that lies inside R,
averaged over :math:`\phi`.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pandas as pd
from scipy.optimize import brentq
from scipy.special import i0e
from scipy.stats import ncx2, t

from flexwing.base.cache import persistent
from flexwing.base.validate import check_in_range, check_positive
from flexwing.derive import scaling
from flexwing.flight import release, simulate
from flexwing.models import added_mass
from flexwing.paper import designs, quoted
from flexwing.paper.constants import PAPER, Paper
from flexwing.studies import calibration
from flexwing.studies.paper import control_flight, spanwise_sweep
from flexwing.studies.tunnel import flutter_extension, induced_drag_cut

#: The tip-flexible designs of the budget (the tunnel chapter's extension grid, so that the
#: model's tip excursion of :func:`flexwing.studies.tunnel.flutter_extension` joins row by row).
BUDGET_GRID = tuple(round(0.05 * k, 2) for k in range(1, 20))
#: The wing the paper calls optimal (its one place: :data:`flexwing.paper.designs.OPTIMAL_TIPS`).
OPTIMAL = designs.OPTIMAL_TIPS
#: The registry rows whose quoted numbers anchor the flutter reading: the longest tip the paper
#: names, the tunnel speed without flutter and the one with it.
TUNNEL_ANCHOR = {"L_hat": "s_stiff.L_long", "quiet": "tunnel.V_weak", "flutter": "tunnel.V_strong"}
#: How the quoted "43 ± 1 deg" is read for the resolution estimate (see the module docstring).
RESOLUTION_READING = "one flight's standard deviation"
#: Significance level (two-sided) and power of the resolution estimate.
ALPHA, POWER = 0.05, 0.80
#: Stiffness factor that makes the hinged models' tips rigid for the missing control (the
#: articulated and coupled models converge to the rigid plate as K grows: spanwise and coupled
#: chapters' stiffness-convergence tables).
RIGID_TIP_FACTOR = 1.0e4
#: Posterior draws under which the calibrated study flies the rigid-tip twin itself (evenly
#: spaced over the flown draws). Under every draw the twin is the control's rigid body (equal
#: mass and I; Table 1), which those flights check; at ``RIGID_TIP_FACTOR`` the hinge is stiff
#: and a flight costs ~350 control flights, so flying it under all 48 draws would make this one
#: check the longest study of the book.
TWIN_DRAWS = 8


# ----------------------------------------------------------------------- the budget
def tip_length(lam: float, paper: Paper = PAPER) -> float:
    r""":math:`\hat L = L_f / 2` (m) of the flexible-tips design at ``lam`` = :math:`L_r/L`."""
    return designs.flexible_tips(lam, paper).L_hat


def _sheet(paper: Paper = PAPER):
    wing = designs.flexible_tips(0.5, paper)  # any tip design: the sheet is the same
    EJ = paper.materials.E * wing.J
    sigma = wing.sigma_f
    m_a = added_mass.added_masses(designs.control(paper), paper)["m_n"] / wing.L
    return wing, EJ, sigma, m_a


def added_mass_ratio(paper: Paper = PAPER) -> float:
    r""":math:`m_a / (\sigma_f W)`: the air's added mass over the sheet's mass, per unit span."""
    wing, _, sigma, m_a = _sheet(paper)
    return m_a / (sigma * wing.W)


def frequency(L_hat: float, air: bool = True, paper: Paper = PAPER) -> float:
    """First natural frequency (Hz) of a one-sheet tip of length ``L_hat`` (m), in vacuum
    (``air=False``) or with the strip-theory added mass."""
    L_hat = check_positive("L_hat", L_hat)
    wing, EJ, sigma, m_a = _sheet(paper)
    b1 = scaling.clamped_free_eigenvalue()
    f = b1**2 / (2 * math.pi) * math.sqrt(EJ / (sigma * wing.W * L_hat**4))
    return f / math.sqrt(1.0 + added_mass_ratio(paper)) if air else f


def reduced_velocity(U: float, L_hat: float, air: bool = True, paper: Paper = PAPER) -> float:
    r""":math:`U / (f_n W)` of a tip of length ``L_hat`` in a wind ``U`` (m/s)."""
    check_positive("U", U)
    return U / (frequency(L_hat, air, paper) * paper.planform.W)


def static_deflection(U: float, L_hat: float, paper: Paper = PAPER) -> float:
    r"""Tip deflection (m) of the cantilever under the broadside load
    :math:`(1/2) \rho U^2 C_D W`."""
    check_positive("U", U)
    L_hat = check_positive("L_hat", L_hat)
    _, EJ, _, _ = _sheet(paper)
    q = 0.5 * paper.materials.rho * U**2 * paper.aero.C_D * paper.planform.W
    return q * L_hat**4 / (8 * EJ)


def flight_speed() -> float:
    """The top of the quoted flight speeds (m/s): the reading least favourable to 'excluded'."""
    return float(quoted.value("flight.V")[1])


def speed_with_rotation() -> float:
    r""":math:`V + \Omega W / 2` at the top quoted V and :math:`\Omega` (m/s): the fastest wind any
    point of a tumbling tip meets (the chord's edge, moving with the rotation against the flow)."""
    return flight_speed() + float(quoted.value("flight.Omega")[1]) * PAPER.planform.W / 2


def anchor_length() -> float:
    r""":math:`\hat L` (m) of the most flexible tip the paper names (the stiffness test's)."""
    return quoted.value(TUNNEL_ANCHOR["L_hat"]) * 1e-3


def anchor_reduced_velocities() -> dict:
    r""":math:`U/(f_n W)` of the paper's longest tip at the tunnel's quiet (1 m/s) and fluttering
    (2 m/s) speeds: the thresholds of the go/no-go reading (with air; the vacuum values differ
    by the same factor for every tip, so the reading does not depend on the choice)."""
    L = anchor_length()
    return {"quiet": reduced_velocity(quoted.value(TUNNEL_ANCHOR["quiet"]), L),
            "flutter": reduced_velocity(quoted.value(TUNNEL_ANCHOR["flutter"]), L)}


def reading(U_R: float) -> str:
    """'excluded', 'undetermined' or 'possible' for a tip at reduced velocity ``U_R``."""
    a = anchor_reduced_velocities()
    if U_R < a["quiet"]:
        return "excluded"
    return "possible" if U_R >= a["flutter"] else "undetermined"


def excluded_above(U: float | None = None) -> float:
    r""":math:`L_r/L` above which a tip in a wind ``U`` (default: the top quoted flight speed) sits
    below the quiet anchor: :math:`\hat L = \hat L_\text{anchor} \sqrt{V_\text{quiet} / U}`,
    :math:`\lambda = 1 - 2 \hat L / L`.

    :math:`U_R` scales as :math:`U \hat L^2` for a fixed sheet, so the bound needs no frequency at
    all."""
    U = flight_speed() if U is None else check_positive("U", U)
    L_hat = anchor_length() * math.sqrt(quoted.value(TUNNEL_ANCHOR["quiet"]) / U)
    return max(0.0, 1.0 - 2 * L_hat / PAPER.planform.L)


def quiet_speed_of(lam: float) -> float:
    r"""Wind (m/s) at which the tip at ``lam`` reaches the quiet anchor's reduced velocity:
    :math:`V_\text{quiet} (\hat L_\text{anchor} / \hat L)^2`."""
    return quoted.value(TUNNEL_ANCHOR["quiet"]) * (anchor_length() / tip_length(lam)) ** 2


@persistent
def budget(ratios=BUDGET_GRID) -> pd.DataFrame:
    """One row per tip-flexible design: tip length, natural frequencies, reduced velocities at the
    flight and tunnel speeds, static deflection at the flight speed, the articulated model's own
    tip excursion and tumbling rate, and the go/no-go reading."""
    ext = flutter_extension().set_index("L_r/L")
    sweep = spanwise_sweep("flexible_tips")
    U_f, U_rot = flight_speed(), speed_with_rotation()
    V1, V2 = quoted.value(TUNNEL_ANCHOR["quiet"]), quoted.value(TUNNEL_ANCHOR["flutter"])
    rows = []
    for lam in ratios:
        L_hat = tip_length(lam)
        i = int((sweep["ratio"] - lam).abs().idxmin())
        Omega = float(sweep["Omega"].iloc[i])
        f_air = frequency(L_hat)
        rows.append({
            "L_r/L": lam, "L_hat (mm)": 1e3 * L_hat,
            "f_n, vacuum (Hz)": frequency(L_hat, air=False), "f_n, air (Hz)": f_air,
            "f_n / tumbling frequency": f_air / (Omega / (2 * math.pi)),
            "U_R, flight": reduced_velocity(U_f, L_hat),
            "U_R, flight + rotation": reduced_velocity(U_rot, L_hat),
            "U_R, 1 m/s": reduced_velocity(V1, L_hat), "U_R, 2 m/s": reduced_velocity(V2, L_hat),
            "static deflection (mm)": 1e3 * static_deflection(U_f, L_hat),
            "model tip excursion (mm)": float(ext.loc[lam, "tip amplitude (mm)"])
            if lam in ext.index else math.nan,
            "reading, flight": reading(reduced_velocity(U_f, L_hat)),
            "reading, flight + rotation": reading(reduced_velocity(U_rot, L_hat)),
        })
    return pd.DataFrame(rows)


def budget_row(lam: float) -> dict:
    df = budget()
    i = int((df["L_r/L"] - lam).abs().idxmin())
    if abs(df["L_r/L"].iloc[i] - lam) > 1e-9:
        raise ValueError(f"L_r/L = {lam!r} is not on the budget grid {BUDGET_GRID}")
    return df.iloc[i].to_dict()


def optimal_margin() -> float:
    r"""How far the optimal wing's tip sits below the quiet anchor in flight:
    :math:`U_{R,\text{quiet}}` over its :math:`U_R` at the top quoted flight speed with the rotation
    added (> 1: below the anchor)."""
    return anchor_reduced_velocities()["quiet"] / budget_row(OPTIMAL)["U_R, flight + rotation"]


# ----------------------------------------------------------------------- resolution
def range_spread(sigma_beta_deg: float | None = None, beta_deg: float | None = None) -> float:
    r""":math:`\sigma_x / x = \sigma_{\beta} / (\sin \beta \cos \beta)` of the glide law
    :math:`x = H / \tan(\beta)` (fraction); defaults from the quoted "43 ± 1 deg": :math:`\beta` its
    centre, :math:`\sigma_{\beta}` its half-width."""
    lo, hi = quoted.value("chord.beta_value")
    sb = (hi - lo) / 2 if sigma_beta_deg is None else check_positive("sigma_beta_deg",
                                                                      sigma_beta_deg)
    b = (hi + lo) / 2 if beta_deg is None else beta_deg
    check_in_range("beta_deg", b, 0.0, 90.0)
    br = math.radians(b)
    return math.radians(sb) / (math.sin(br) * math.cos(br))


def detectable_difference(cv: float, n: int | None = None, alpha: float = ALPHA,
                          power: float = POWER) -> float:
    r"""Smallest difference of two n-flight mean ranges (as a fraction of the range) that a
    two-sided two-sample t test at level ``alpha`` detects with ``power``, for a flight-to-flight
    coefficient of variation ``cv``:
    :math:`(t_{1-\alpha/2,\, 2n-2} + t_{\text{power},\, 2n-2})\, \text{cv} \sqrt{2/n}`."""

    n = int(quoted.value("flight.repeats")) if n is None else n
    if not (isinstance(n, int) and n >= 2):
        raise ValueError(f"n = {n!r} is outside the allowed range: an integer >= 2 flights")
    check_positive("cv", cv)
    check_in_range("alpha", alpha, 0.0, 1.0)
    check_in_range("power", power, 0.0, 1.0)
    dof = 2 * n - 2
    return float((t.ppf(1 - alpha / 2, dof) + t.ppf(power, dof)) * cv * math.sqrt(2.0 / n))


def resolution() -> dict:
    """The resolution of the drop tests under both readings of "43 ± 1 deg" (fractions)."""
    cv = range_spread()
    n = int(quoted.value("flight.repeats"))
    return {"cv_single": cv, "delta_single": detectable_difference(cv),
            # the ±1 deg read as the spread of the seven-flight means: cv of one flight sqrt(n) cv
            "delta_means": detectable_difference(cv * math.sqrt(n)),
            "cv_limit": 0.15 / detectable_difference(1.0), "n": n}


@persistent
def mass_spread_effect() -> float:
    """Range change (fraction) of the control between the two ends of "m = 1.3 ± 0.05 g"
    (rigid model, same H): a wing-to-wing difference that repeated flights of one wing cannot
    average out."""
    lo, hi = quoted.value("design.mass")
    H = release.release_height()
    out = []
    for m in (lo, hi):
        paper = replace(PAPER, planform=replace(PAPER.planform, m=m * 1e-3))
        out.append(simulate.fly(designs.control(paper), H=H, paper=paper).range)
    return float(out[0] / out[1] - 1)


def mass_spread_effect_measured() -> float:
    r"""The same range change (fraction) at the paper's measured mass sensitivity instead of the
    model's: a rigid wing needs half the weight for the 15 % gain ("its weight would have to be
    reduced by half"), read as a power law :math:`x \sim m^e`, e = ln(1.15) / ln(0.5)."""
    lo, hi = quoted.value("design.mass")
    e = math.log(1 + quoted.value("flight.tips075.gain") / 100) / math.log(
        quoted.value("flight.half_weight"))
    return float((lo / hi) ** e - 1)


# ----------------------------------------------------------------------- the missing control
@persistent
def rigid_tip_control(lam: float = OPTIMAL) -> pd.DataFrame:
    r"""The tip design's mass layout with rigid tips, against the same design flexible and
    against the control, in every model flexwing has.

    Rigid and added-mass models: the plate has no hinge, and the spanwise layout does not enter
    (strip theory; :math:`I = m W^2 / 12` for every spanwise design), so the rigid-tip wing is the
    control by construction; it is flown anyway, and its ranges are distances (the added-mass wing
    tumbles the other way and drifts towards -x, as in its chapter). Articulated and coupled
    models: the hinge stiffness
    times ``RIGID_TIP_FACTOR`` (the coupled model keeps the real masses of the rigid middle and
    the tips)."""
    wing = designs.flexible_tips(lam)
    ctrl = designs.control()
    H = release.release_height()
    rows = []
    for model in ("rigid", "added_mass"):  # |range|: the added-mass wing drifts towards -x
        x_c = abs(simulate.fly(ctrl, H=H, model=model).range)
        x_r = abs(simulate.fly(wing, H=H, model=model).range)
        rows.append({"model": model, "control (m)": x_c, "rigid tips (m)": x_r,
                     "flexible tips (m)": math.nan})
    for model in ("articulated", "coupled"):
        x_c = simulate.fly(ctrl, H=H).range
        x_r = simulate.fly(wing, H=H, model=model, stiffness_factor=RIGID_TIP_FACTOR).range
        x_f = simulate.fly(wing, H=H, model=model).range
        rows.append({"model": model, "control (m)": x_c, "rigid tips (m)": x_r,
                     "flexible tips (m)": x_f})
    df = pd.DataFrame(rows)
    df["layout effect (%)"] = 100 * (df["rigid tips (m)"] / df["control (m)"] - 1)
    df["flexibility effect (%)"] = 100 * (df["flexible tips (m)"] / df["rigid tips (m)"] - 1)
    return df


def _rigid_twin_one(args) -> float:
    """Range of the rigid-tip twin under one posterior draw ``u``, from that draw's ``H``."""
    u, H = args
    paper = calibration.paper_for(calibration.theta_of(u))
    f = simulate.fly(designs.Wing("flexible_tips", OPTIMAL, paper),
                     H=calibration.FALL, paper=paper, rtol=calibration.RTOL,
                     stiffness_factor=RIGID_TIP_FACTOR)
    return calibration.range_at(f.df, H)


@persistent
def rigid_tip_calibrated() -> pd.DataFrame:
    """The missing control in the calibrated model: for each posterior draw of the calibration
    that the calibration flew (:func:`flexwing.studies.calibration.predictive`, with its
    importance weight), the tip design flexible against its rigid-tip twin.

    The twin of a spanwise design is the control's rigid body under every draw (equal mass and
    moment of inertia, and strip theory), so its range is the draw's control range; under
    ``TWIN_DRAWS`` draws, evenly spaced over the flown ones, the twin is flown itself (hinge
    stiffness x ``RIGID_TIP_FACTOR``, from the draw's own release height) and its column
    "layout effect (%)" checks that identity (NaN under the other draws). "flexibility effect
    (%)" is the flexible wing against its twin. A draw whose flights failed keeps weight 0."""
    df = calibration.predictive()
    ok = (df["status"] == "ok").to_numpy()
    flown = np.flatnonzero(ok)
    picked = flown[np.linspace(0, len(flown) - 1, min(TWIN_DRAWS, len(flown))).round()
                   .astype(int)] if len(flown) else flown
    u_draws = calibration.calibrate()["u_draws"]
    out = pd.DataFrame({"weight": df["weight"], "control (m)": df["range"],
                        "flexible tips (m)": df["tips_range"]})
    twin = np.full(len(df), math.nan)
    twin[picked] = calibration.pmap(_rigid_twin_one, [(u_draws[i], df["H"].iloc[i])
                                                      for i in picked])
    out["rigid tips, flown (m)"] = twin
    out["layout effect (%)"] = 100 * (out["rigid tips, flown (m)"] / out["control (m)"] - 1)
    out["flexibility effect (%)"] = 100 * (out["flexible tips (m)"] / out["control (m)"] - 1)
    out.loc[~ok, "flexibility effect (%)"] = math.nan
    return out


def calibrated_effect(column: str = "flexibility effect (%)",
                      levels=(0.025, 0.5, 0.975)) -> list[float]:
    """Weighted quantiles (default: 95 % interval and median) of ``column`` of
    :func:`rigid_tip_calibrated` over the posterior draws."""
    df = rigid_tip_calibrated()
    if column not in ("layout effect (%)", "flexibility effect (%)"):
        raise ValueError(f"column = {column!r}; the allowed values are 'layout effect (%)', "
                         "'flexibility effect (%)'")
    ok = (df["weight"] > 0) & df[column].notna()  # the layout effect: the flown twins only
    return [float(v) for v in calibration.weighted_quantile(df.loc[ok, column],
                                                            df.loc[ok, "weight"], list(levels))]


def layout_effect_calibrated_max() -> float:
    """Largest |range change| (%) of the flown rigid-tip twins against their draws' control."""
    return float(rigid_tip_calibrated()["layout effect (%)"].abs().max())


def layout_effect_max() -> float:
    """Largest |range change| (%) of the rigid-tip wing against the control, over the models."""
    return float(rigid_tip_control()["layout effect (%)"].abs().max())


def flexibility_effect(model: str) -> float:
    """Range change (%) of the flexible tips against the rigid-tip wing in ``model``."""
    df = rigid_tip_control().set_index("model")
    if model not in ("articulated", "coupled"):
        raise ValueError(f"model = {model!r}; the allowed values are 'articulated', 'coupled'")
    return float(df.loc[model, "flexibility effect (%)"])


# ----------------------------------------------------------------------- the extension's inputs
@persistent
def extension_at_top_deficit(lam: float = OPTIMAL) -> dict:
    """The tunnel extension at ``lam`` with its amplitude input replaced by the two ends the
    evidence allows: the static deflection under flight loads (the tip cannot flutter there, so
    its excursion is at most that) and the largest quoted flutter amplitude (30 mm, the top
    deficit), lift held; ranges (m) and gains (%) against the control."""
    wing = designs.flexible_tips(lam)
    x0 = control_flight().range
    A_static = static_deflection(flight_speed(), tip_length(lam))
    cut_static = induced_drag_cut(A_static)
    A_top = quoted.value("tunnel.flutter_range")[1] * 1e-3
    cut_top = induced_drag_cut(A_top)
    x_static = simulate.fly(wing, induced_drag_cut=cut_static).range
    x_top = simulate.fly(wing, induced_drag_cut=cut_top).range
    return {"A_static (mm)": 1e3 * A_static, "cut_static": cut_static, "range_static": x_static,
            "gain_static (%)": 100 * (x_static / x0 - 1), "cut_top": cut_top,
            "range_top": x_top, "gain_top (%)": 100 * (x_top / x0 - 1)}


# ----------------------------------------------------------------------- meandering
def meander_circulation(A_over_R: float, rc_over_R: float, n_phase: int = 2001) -> float:
    r"""Circulation of the time-averaged field inside a fixed circle R about the mean centre, over
    the true circulation, for a Lamb-Oseen vortex of core :math:`r_c` whose centre oscillates as
    A :math:`\sin(\phi)` (whole periods)."""

    check_in_range("A_over_R", A_over_R, 0.0, 100.0, lo_open=False)
    rc_over_R = check_positive("rc_over_R", rc_over_R)
    s = rc_over_R / math.sqrt(2.0)  # standard deviation per axis of the vorticity, in R
    phi = np.linspace(0.0, math.pi, n_phase)
    d = A_over_R * np.abs(np.sin(phi))
    inside = ncx2.cdf((1.0 / s) ** 2, 2, (d / s) ** 2)
    return float(np.trapezoid(inside, phi) / math.pi)


def meander_peak(A_over_rc: float) -> float:
    r"""Peak vorticity of the time-averaged field over the true peak:
    exp(-k) I_0(k), :math:`k = A^2 / (2 r_c^2)` (sinusoidal displacement of amplitude A)."""

    check_in_range("A_over_rc", A_over_rc, 0.0, 1e3, lo_open=False)
    return float(i0e(A_over_rc**2 / 2))


def meander_amplitude_for(deficit: float, rc_over_R: float) -> float:
    """A / R at which the fixed contour loses ``deficit`` of the circulation by smearing alone."""

    check_in_range("deficit", deficit, 0.0, 1.0, hi_open=True)
    base = meander_circulation(0.0, rc_over_R)
    return float(brentq(lambda a: meander_circulation(a, rc_over_R) / base - (1 - deficit),
                        0.0, 5.0, xtol=1e-6))


def meander_table(rc_over_R=(0.1, 0.25, 0.5), deficits=(0.10, 0.30)) -> pd.DataFrame:
    r"""A / R that smearing alone needs for each quoted deficit, per core size :math:`r_c / R`."""
    return pd.DataFrame([{"r_c / R": rc, **{f"A / R for a {100 * d:.0f} % deficit":
                                              meander_amplitude_for(d, rc) for d in deficits}}
                         for rc in rc_over_R])
