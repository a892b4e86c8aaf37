"""The computations behind the claims registry's qualitative, calibration and audit rows.

Three kinds of test live here (the rows that call them are in ``data/claims.toml``):

* **Qualitative sentences, tested as written.** Each uses one definition from
  :mod:`flexwing.registry.criteria` ("bend up" needs a resolvable tip displacement, "sharp" a
  slope that
  at least doubles at the paper's breakpoint, "monotonic" every step of one sign, ...).
* **The calibration of the release height H**, and its honest test: H is inferred from the four
  quoted (beta, range) pairs (``flexwing.flight.release.release_height``), so a range prediction
  from that H is not independent of the range it is compared with. The leave-one-out check
  infers H from the other three pairs and predicts the fourth.
* **The paper against itself**: arithmetic on the paper's own numbers (two statements of one
  quantity, a number that should follow from others it states, units that should balance).

Every function returns a plain number (or a {choice: number} dict for a sensitivity), in the
unit of the registry row that calls it. The boundary with :mod:`flexwing.studies.paper`: a
computation a chapter shows lives in the studies; a number only a registry row computes (or a
chapter quotes as a verdict's measure) lives here, built from the studies. Data flows one way:
this module reads the studies, the flights and the paper's quoted numbers, and is read by the
claims registry and the chapters.
"""

from __future__ import annotations

import contextlib
import functools
import math
import sys
from dataclasses import replace

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from flexwing import studies
from flexwing.base import validate
from flexwing.base.cache import persistent
from flexwing.flight import integration, metrics, release, simulate
from flexwing.models import stiffness
from flexwing.paper import designs, quoted
from flexwing.paper.constants import PAPER, Paper
from flexwing.registry import criteria


def _spanwise_tested():
    """flexwing's Table 1 spanwise ratios below 1 inside the built range (criteria.built)."""
    return tuple(r for r in designs.TABLE1_SPANWISE_RATIOS if r < 1 and criteria.built(r))


SPANWISE_TESTED = tuple(r for r in designs.TABLE1_SPANWISE_RATIOS if r < 1)


# ------------------------------------------------------------------ bending direction
def _pane_length(family: str, ratio: float) -> float:
    w = designs.Wing(family, ratio)
    return w.L_f / 2 if family == "flexible_tips" else w.L / 2


#: The models a spanwise check can be asked about: "paper" (the articulated model with the
#: paper's printed hinge terms), a named variant of ``articulated.HINGE_TERMS``, or "coupled"
#: (flexwing's mechanics-consistent baseline). The same criterion is applied to each.
CHECK_MODELS = ("paper", "derived", "centre-of-mass", "coupled")


def _raw_sweep(family: str, model: str):
    if model == "paper":
        return studies.paper.spanwise_sweep(family)
    if model == "coupled":
        return studies.coupled.sweep(family)
    if model in CHECK_MODELS:
        return studies.paper.spanwise_sweep(family, model)
    raise ValueError(f"model = {model!r}; the allowed values are {CHECK_MODELS}")


def spanwise_sweep(family: str, model: str = "paper"):
    """The 40-point spanwise sweep of ``family`` under ``model`` (``CHECK_MODELS``). Inside
    ``criteria.tumbling_only`` the flights that do not tumble (``criteria.tumbles``) are marked
    as not flying; while :class:`reading_flights` records, the (family, model) read is noted."""
    df = _raw_sweep(family, model)
    for read in _READING:
        read.add((family, model))
    if criteria.only_tumbling():
        df = df.copy()
        off = (df["status"] == "ok") & ~criteria.tumbles(df["status"], df["half_turns"])
        df.loc[off, "status"] = (f"does not tumble (fewer than {criteria.MIN_HALF_TURNS:g} "
                                 "half-turns before landing)")
    return df


#: Each of ``CHECK_MODELS`` in words.
MODEL_WORDS = {"paper": "the paper's model, printed hinge terms",
               "derived": "the derived hinge-on-axis variant",
               "centre-of-mass": "the centre-of-mass variant", "coupled": "the coupled model"}


def model_words(model: str) -> str:
    return MODEL_WORDS[model]


_READING: list = []


class reading_flights:
    """Context that records which spanwise sweeps (family, model) the code inside it reads
    through :func:`spanwise_sweep`: ``with reading_flights() as read: ...``, then ``read`` is
    a set of (family, model)."""

    def __enter__(self):
        self.read = set()
        _READING.append(self.read)
        return self.read

    def __exit__(self, *exc):
        _READING.remove(self.read)


def non_tumbling(family: str, model: str = "paper") -> pd.DataFrame:
    """The designs of ``family`` in the built range (below 1) that land under ``model`` but do
    not tumble (``criteria.tumbles``): ratio, half-turns and range / control range."""
    df = _raw_sweep(family, model)
    df = df[(df["ratio"] < 1) & criteria.built(df["ratio"]) & (df["status"] == "ok")]
    off = ~criteria.tumbles(df["status"], df["half_turns"])
    out = df.loc[off, ["ratio", "half_turns", "range"]].reset_index(drop=True)
    out["range"] = out["range"] / studies.paper.control_flight().range
    return out.rename(columns={"range": "range / control"})


def tip_displacements(family: str, ratios=None, model: str = "paper"):
    """Mean tip displacement (mm, > 0 up) at the horizontal instants of the second half of each
    flight, for the designs of ``family`` that fly to the ground (under ``model``)."""

    return _tip_displacements_of(spanwise_sweep(family, model), family, ratios)


def _tip_displacements_of(df, family: str, ratios=None) -> pd.DataFrame:
    """:func:`tip_displacements` of a table of spanwise flights."""
    df = df[(df["family"] == family) & (df["status"] == "ok") & (df["ratio"] < 1)]
    if ratios is not None:
        keep = np.isclose(df["ratio"].to_numpy()[:, None], np.asarray(ratios)[None, :]).any(1)
        df = df[keep]
    zeta = [criteria.tip_displacement(d, _pane_length(family, r))
            for r, d in zip(df["ratio"], df["deflection"], strict=True)]
    return pd.DataFrame({"ratio": df["ratio"].to_numpy(), "deflection (deg)": df["deflection"],
                         "tip displacement (mm)": 1e3 * np.asarray(zeta)})


def bend_extreme(family: str, ratios=None, model: str = "paper") -> float:
    """The least resolvable bend in the stated direction (mm): the smallest upward tip
    displacement for flexible tips, the smallest downward one (as a negative number, i.e. the
    largest signed value) for a flexible base, over ``ratios`` (flexwing's Table 1 grid inside
    the built range), under ``model`` (``CHECK_MODELS``)."""
    ratios = _spanwise_tested() if ratios is None else ratios
    z = tip_displacements(family, ratios, model)["tip displacement (mm)"]
    return _bend_extreme_of(family, z)


def _bend_extreme_of(family: str, z) -> float:
    """:func:`bend_extreme` of the tip displacements ``z`` (mm) of the flying designs."""
    z = np.asarray(z, float)
    if len(z) == 0:
        return math.nan
    return float(z.min()) if family == "flexible_tips" else float(z.max())


def bend_sensitivity(family: str) -> dict:
    """The same extreme over the Table 1 grid and over the whole spanwise sweep, and the
    fraction of the sweep's flying designs whose bend is resolvable in the stated direction."""
    direction = "up" if family == "flexible_tips" else "down"
    z = tip_displacements(family)["tip displacement (mm)"]
    ok = [criteria.bends(v * 1e-3, direction) for v in z]
    return {"Table 1 grid": bend_extreme(family),
            "whole sweep": float(z.min() if direction == "up" else z.max()),
            "fraction of the sweep resolvable": float(np.mean(ok)) if len(ok) else math.nan}


# ------------------------------------------------------------------ performance statements
def range_ratios(family: str, model: str = "paper"):
    """(ratio, range / control range) of the flying designs of a spanwise family (< 1)."""
    df = spanwise_sweep(family, model)
    df = df[(df["status"] == "ok") & (df["ratio"] < 1) & criteria.built(df["ratio"])]
    return df["ratio"].to_numpy(), df["range"].to_numpy() / studies.paper.control_flight().range


def window_fraction(low: float | None = None, model: str = "paper") -> float:
    """Fraction of the tip-flexible designs with ``low`` <= L_r/L < 1 that outperform the
    control (by more than ``criteria.OUTPERFORM_MARGIN``); the paper: all of them."""
    low = window_low() if low is None else low
    r, g = range_ratios("flexible_tips", model)
    inside = r >= low - 1e-9
    return float(np.mean(g[inside] > 1 + criteria.OUTPERFORM_MARGIN)) if inside.any() else math.nan


#: The designs whose range is flown again at a looser tolerance to measure the noise floor:
#: the control, and one built design of each family (the articulated and the rigid model).
NOISE_DESIGNS = (("control", 1.0), ("flexible_tips", 0.75), ("flexible_base", 0.8),
                 ("thick_middle", 0.5))
#: The looser tolerance, ten times the integration's: its change of range bounds the error of
#: a range at the integration's own tolerance from above.
NOISE_RTOL_FACTOR = 10.0
#: The floor is measured with each integrator (``integration.METHODS``) and is the larger: a
#: range's integration error, whichever method flew it (LSODA's is the larger, about 10 times
#: DOP853's).


@persistent
def range_noise_floor() -> float:
    """The measured numerical noise floor of a range, over the control's range: the largest
    change of range when ``NOISE_DESIGNS`` are flown from H with the integration's relative
    tolerance loosened ``NOISE_RTOL_FACTOR`` times, by each integrator. A step of a trend no
    larger than this is a tie (criteria.MONOTONIC)."""
    H = release.release_height()
    ctrl = studies.paper.control_flight().range
    out = []
    for fam, r in NOISE_DESIGNS:
        wing = designs.control() if fam == "control" else designs.Wing(fam, r)
        for method in integration.METHODS:
            a = simulate.fly(wing, H=H, method=method).range
            b = simulate.fly(wing, H=H, rtol=NOISE_RTOL_FACTOR * integration.RTOL,
                             method=method).range
            out.append(abs(a - b) / ctrl)
    return float(max(out))


def noise_floor_bound_text() -> str:
    """The noise floor as printed: "below 10⁻ᵏ", the next power of ten above it (its own
    digits are integration noise and would differ between machines)."""
    k = math.ceil(math.log10(range_noise_floor())) if range_noise_floor() > 0 else -16
    sup = str(k).translate(str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"))
    return f"below 10{sup}"


def monotonic_in_ratio(family: str, model: str = "paper") -> float:
    """criteria.monotonic_sign of range against L_r/L (+1: the range falls as L_r/L falls),
    steps within the measured noise floor ties."""
    r, g = range_ratios(family, model)
    return float(criteria.monotonic_sign(r, g, floor=range_noise_floor()))


def monotonic_counter_step(family: str, model: str = "paper") -> float:
    """The largest step of range / control range against the rising trend with L_r/L (0 when
    every step rises): the continuous measure of ``span.gradual_*``."""
    r, g = range_ratios(family, model)
    return criteria.counter_step(r, g, +1)


def most_flexible_range_ratio(model: str = "paper") -> float:
    """The larger of range / control range of the most flexible flying design of each spanwise
    family (the paper's Fig. 3(c) pair)."""
    out = []
    for fam in designs.SPANWISE:
        r, g = range_ratios(fam, model)
        out.append(float(g[np.argmin(r)]))
    return max(out)


def mass_factor_for_gain(gain: float | None = None) -> float:
    """The factor on the mass (and so on I) of a rigid control wing that lengthens its range by
    ``gain`` (default: the paper's 15 %, "x ~ 1.15 m is about 15% larger"), from the same H."""

    if gain is None:
        gain = studies.draw_flights.quoted_gain()
    base = studies.paper.control_flight().range
    H = release.release_height()

    def excess(f):
        paper = replace(PAPER, planform=replace(PAPER.planform, m=PAPER.planform.m * f))
        return simulate.fly(designs.control(paper), H=H, paper=paper).range / base - 1 - gain

    # lighter still, the wing flutters (the band flights' bracket too)
    return float(brentq(excess, *studies.draw_flights.MASS_BRACKET, xtol=1e-4))


@functools.cache
def terminal_with_release_angle(epsilon_deg: float) -> dict:
    """Terminal beta, V, Omega of the control wing (rigid model) released at epsilon."""

    paper = replace(PAPER, release=replace(PAPER.release, epsilon=math.radians(epsilon_deg)))
    wing = designs.control(paper)
    f = simulate.fly(wing, H=studies.paper.LONG_FALL, paper=paper)
    return metrics.terminal(f.df, wing.W, wing.V_g)


#: deg: the paper's epsilon, and two others (the band flights' too)
INITIAL_CONDITION_VARIANTS = studies.draw_flights.RELEASE_ANGLES


def initial_condition_change() -> float:
    """Largest relative change of the terminal beta, V, Omega over the release angles
    ``INITIAL_CONDITION_VARIANTS`` (the paper: "independent of variations in initial
    conditions")."""
    return release_change({eps: terminal_with_release_angle(eps)
                           for eps in INITIAL_CONDITION_VARIANTS})


def release_change(terminal: dict) -> float:
    """Largest relative change of the terminal beta, V, Omega of {epsilon: terminal state}
    from that of the first release angle (``initial_condition_change``'s measure, and that of
    each posterior draw)."""
    base, *others = (terminal[eps] for eps in INITIAL_CONDITION_VARIANTS)
    worst = 0.0
    for t in others:
        worst = max(worst, *(abs(t[k] / base[k] - 1) for k in ("beta", "V", "Omega")))
    return worst


def lift_drag_planform_change() -> float:
    """lift/drag of a bent tip-flexible wing over that of the flat wing, the value farthest
    from 1 over the tip angles of ``studies.paper.bent_wing_forces`` (the paper: "roughly
    independent of planform reduction")."""
    df = studies.paper.bent_wing_forces()
    r = (df["lift / drag"] / df.loc[df["gamma (deg)"] == 0, "lift / drag"].iloc[0]).to_numpy()
    return float(r[np.argmax(np.abs(r - 1))])


def cauchy_contrast() -> float:
    """min Cy of the spanwise Table 1 wings over max Cy of the control and chordwise ones."""
    span = [designs.Wing(f, r).Cy for f in designs.SPANWISE for r in _spanwise_tested()]
    rigid = [designs.control().Cy] + [designs.Wing(f, r).Cy for f in designs.CHORDWISE
                                     for r in designs.TABLE1_CHORDWISE_RATIOS
                                     if r < 1 and criteria.built(r)]
    return min(span) / max(rigid)


# ------------------------------------------------------------------ chordwise statements
def chordwise_I_range_sensitivity() -> dict:
    """I(thick edges)/I(thick middle) against the smallest W_r/W tested (the text gives none):
    flexwing's smallest tabulated ratio inside the built range, then the grid's designs below
    it (not built, sensitivity only) and the limit of a vanishing strip."""
    table = min(r for r in designs.TABLE1_CHORDWISE_RATIOS if criteria.built(r))
    out = {f"smallest W_r/W = {table:g} (flexwing's Table 1 inside the built range)":
           studies.paper.chordwise_I_range(table)}
    out.update({f"smallest W_r/W = {r:g} (grid, not built)": studies.paper.chordwise_I_range(r)
                for r in (0.2, 0.1, 0.05)})
    out["limit W_r/W -> 0"] = studies.paper.chordwise_I_range(1e-6)
    return out


def transient_knee_scales() -> dict:
    """The simulated transient's knee on the two scales of I* the text admits (the readings of
    ``chord.transition_sim``): flexwing's, I/(rho L W^4) with I from the stated mass and
    geometry (the control's thin plate, m W^2/12), the scale on which the paper's own
    scaling law places its crossover; and the paper's tabulated scale, on which its Fig. 6(c)
    and its "transition ~ 4.0" are read (the control at the tabulated 3.60, every wing scaled
    by the one factor 3.60 / flexwing's control I*)."""
    return knee_readings(transient_knee())


def knee_readings(knee: float) -> dict:
    """{reading: value} of a knee ``knee`` in flexwing's I* (see :func:`transient_knee_scales`)."""
    scale = quoted.value("table1.I_star") / designs.control().I_star
    return {"flexwing's I* (stated mass and geometry)": knee,
            f"the paper's tabulated scale (control = {quoted.value('table1.I_star'):g})":
            knee * scale}


def transient_knee_scale_window() -> dict:
    """The factors on flexwing's I* for which the knee lies inside the paper's "≈ 4.0" (the
    tolerance rule's ±10 %), and the tabulated scale's factor: where the verdict turns."""
    knee = transient_knee()
    lo, hi = (v / knee for v in (0.9 * 4.0, 1.1 * 4.0))
    return {"factor from": lo, "factor to": hi,
            "tabulated factor": quoted.value("table1.I_star") / designs.control().I_star}


def sharp_split() -> float:
    """The W_r/W below which the paper sees the sharp decrease ("particularly evident for
    W_r / W < 0.4"), as registered."""
    return quoted.value("chord.sharp_drop_at")


def _tumbling(family: str, table: dict | None = None):
    """The tumbling wings of ``family`` by W_r/W: from the chordwise sweep, or from ``table``
    ({family: sweep-like DataFrame}, a detector variant of :func:`detector_table`)."""
    df = studies.paper.chordwise_sweep(family) if table is None else table[family]
    return df[(df["status"] == "ok") & criteria.built(df["ratio"])].sort_values("ratio")


def chordwise_monotonic(family: str, table: dict | None = None) -> float:
    """criteria.monotonic_sign of range against I* over the tumbling wings of ``family``,
    steps within the measured noise floor ties."""
    df = _tumbling(family, table)
    floor = range_noise_floor() * studies.paper.control_flight().range
    return float(criteria.monotonic_sign(df["I_star"], df["range"], floor=floor))


def chordwise_counter_step(family: str) -> float:
    """The largest rise of range / control range with I* between neighbouring tumbling wings
    of ``family`` (0 when every step falls): the continuous measure of ``chord.monotonic_*``."""
    df = _tumbling(family)
    return criteria.counter_step(df["I_star"], df["range"] / studies.paper.control_flight().range,
                                 -1)


def chordwise_slope_ratio(family: str, column: str = "range", split: float | None = None,
                          symmetric: bool = False, table: dict | None = None) -> float:
    """criteria.slope_ratio of ``column`` against W_r/W at ``split`` (default: the paper's
    0.4), steep side below. ``symmetric``: the larger of the ratio and its inverse (a kink
    either way), for the "gradual" test."""
    split = sharp_split() if split is None else split
    df = _tumbling(family, table)
    r = criteria.slope_ratio(df["ratio"], df[column], split)
    return max(r, 1 / r) if symmetric else r


def chordwise_beta_spread(table: dict | None = None) -> float:
    """max - min of the terminal descent angle over the tumbling chordwise wings (deg)."""
    b = np.concatenate([_tumbling(f, table)["beta"].to_numpy() for f in designs.CHORDWISE])
    return float(b.max() - b.min())


def chordwise_beta_mean(table: dict | None = None) -> float:
    """Mean terminal descent angle over the tumbling chordwise wings (deg)."""
    b = np.concatenate([_tumbling(f, table)["beta"].to_numpy() for f in designs.CHORDWISE])
    return float(b.mean())


def transient_fit(table: dict | None = None) -> dict:
    """tau = max(tau_0, k I*) fitted to the tumbling chordwise wings of the built range
    (``studies.paper.transient_fit``): tau_0, k, the knee tau_0 / k and n."""
    rows = pd.concat([_tumbling(f, table) for f in designs.CHORDWISE], ignore_index=True)
    return studies.paper.transient_fit(rows)


def transient_knee(table: dict | None = None) -> float:
    """The knee tau_0 / k of :func:`transient_fit`."""
    return float(transient_fit(table)["knee"])


def chordwise_range_vs_control(family: str, which: str, table: dict | None = None) -> float:
    """max or min of range / control range over the tumbling wings of ``family`` (< 1)."""
    df = _tumbling(family, table)
    df = df[df["ratio"] < 1]
    ctrl = studies.paper.control_flight().range
    v = df["range"] / ctrl
    return float(v.max() if which == "max" else v.min())


def chordwise_transient_vs_control(family: str, which: str, table: dict | None = None) -> float:
    """max or min of transient / control's transient over the tumbling wings (< 1)."""
    df = _tumbling(family, table)
    ctrl = float(df[np.isclose(df["ratio"], 1.0)]["transient"].iloc[0])
    df = df[df["ratio"] < 1]
    v = df["transient"] / ctrl
    return float(v.max() if which == "max" else v.min())


def _map_built(df: pd.DataFrame | None = None) -> pd.DataFrame:
    """The design map's flown designs of the built range (criteria.built on both L_r/L and
    W_r/W); ``df``: another map's rows, default the book's map."""
    df = studies.paper.design_map() if df is None else df
    return df[(df["status"] == "ok") & criteria.built(df["L_r/L"]) & criteria.built(df["W_r/W"])]


def optimal_design_holds_with_ties(df: pd.DataFrame | None = None) -> bool:
    """The Conclusion's sentence under the tie rule the book uses for "the same range"
    elsewhere (``criteria.SAME_RANGE``, as the tip wings' optimum): some design within
    SAME_RANGE of the longest flight has flexible tips and the map's smallest I*. The
    registry's rows take the single longest flight (:func:`optimal_design_holds`); the
    calibration chapter shows what this reading changes. ``df`` as in ``_map_best``."""
    df = _map_built(df)
    tied = df[df["range"] >= (1 - criteria.SAME_RANGE) * df["range"].max()]
    least = np.isclose(tied["I_star"], df["I_star"].min(), rtol=1e-9, atol=0)
    return bool((least & (tied["L_r/L"] < 1)).any())


def _map_best(df: pd.DataFrame | None = None) -> dict:
    """The design map's best wing and its smallest moment of inertia, over the designs of the
    built range (criteria.built on both L_r/L and W_r/W). ``df``: another map's rows (a
    posterior draw's, ``studies.draw_flights``); default the book's map."""
    df = _map_built(df)
    best = df.loc[df["range"].idxmax()]
    return {"L_r/L": float(best["L_r/L"]), "I_star": float(best["I_star"]),
            "I_star_min": float(df["I_star"].min())}


def best_has_flexible_tips(df: pd.DataFrame | None = None) -> float:
    """L_r/L of the map's best wing (flexible tips: below 1); ``df`` as in ``_map_best``."""
    return _map_best(df)["L_r/L"]


def stiffest_band_tips() -> float:
    """The largest L_r/L below 1 of the band's design map (``studies.draw_flights``): "flexible
    tips" on that grid, the allowed values of ``chord.optimal_tips``'s band (a best wing of
    L_r/L = 1 on every draw gives the band [1, 1], which "< 1" does not meet)."""
    return max(x for x in studies.draw_flights.MAP_BAND_LAMBDAS if x < 1)


def best_inertia_over_minimum(df: pd.DataFrame | None = None) -> float:
    """I* of the map's best wing over the map's smallest I* (minimal: 1); ``df`` as in
    ``_map_best``."""
    b = _map_best(df)
    return b["I_star"] / b["I_star_min"]


def optimal_design_holds(df: pd.DataFrame | None = None) -> float:
    """1 when the map's best wing has flexible tips AND the minimal moment of inertia, else 0
    (the Conclusion's sentence, both parts); ``df`` as in ``_map_best``."""
    b = _map_best(df)
    tips = b["L_r/L"] < 1
    minimal = math.isclose(b["I_star"], b["I_star_min"], rel_tol=1e-9)
    return float(tips and minimal)


# ------------------------------------------------------------------ calibration of H
LOO_WINGS = {"flight.control": ("control", 1.0), "flight.tips075": ("flexible_tips", 0.75)}


@functools.cache
def leave_one_out_range(key: str) -> float:
    """Range (m) of the wing of pair ``key`` flown from the H inferred from the other three
    quoted pairs."""
    if key not in LOO_WINGS:
        raise ValueError(f"key = {key!r} is not one of {sorted(LOO_WINGS)}")
    family, ratio = LOO_WINGS[key]
    H = release.release_height(leave_out=key)
    return simulate.fly(designs.Wing(family, ratio), H=H).range


def leave_one_out_heights() -> dict:
    """H (m) with each pair left out in turn (and with all four)."""
    out = {"all four": release.release_height()}
    for key in quoted.glide_heights():
        out[f"without {key}"] = release.release_height(leave_out=key)
    return out


# ------------------------------------------------------------------ the paper against itself
def beta_gain_deg() -> float:
    """Control's beta minus the L_r/L = 0.75 wing's, both as the paper quotes them (deg)."""
    return quoted.value("flight.control.beta") - quoted.value("flight.tips075.beta")


def range_gain_percent() -> float:
    """The L_r/L = 0.75 wing's range over the control's, as quoted, minus 1 (%)."""
    return 100 * (quoted.value("flight.tips075.range") / quoted.value("flight.control.range") - 1)


def piv_total_time() -> float:
    """120 snapshots times delta t = 0.7 ms (s): the averaging time the supplement's text
    implies, against its figure caption's Delta t = 0.7 s."""
    return quoted.value("tunnel.piv_average") * quoted.value("tunnel.piv_dt") * 1e-3


def rotational_lift_ratio() -> float:
    """rho Gamma_R v (printed once) over rho Gamma_R L v (printed again), in SI: 1/L (1/m)."""
    return 1.0 / PAPER.planform.L


def angular_balance_ratio() -> float:
    """The supplement's "I thetaddot ~ Omega / tau" over I Omega / tau: 1/I of the control wing
    in 1/(kg m^2); a dimensionless 1 would mean the units balance."""
    return 1.0 / designs.control().I


def window_periods_sensitivity() -> dict:
    """0.5 s in periods of the most flexible wing, for the choices of "most flexible wing" and
    of its frequency (one-hinge natural frequency, or the cantilever's)."""

    T = quoted.value("tunnel.window_time")
    out = {}
    L_named = quoted.value("s_stiff.L_long") * 1e-3
    out["L_f/2 = 57.5 mm, cantilever frequency"] = T * stiffness.beam_frequency(L_named)
    out["L_f/2 = 57.5 mm, with air added mass"] = T * stiffness.hinge_frequency(
        L_named, added_mass=True)
    for r in SPANWISE_TESTED:
        L_hat = designs.flexible_tips(r).L_hat
        out[f"Table 1 tips L_r/L = {r:g} (L_f/2 = {L_hat * 1e3:.1f} mm)"] = (
            T * stiffness.hinge_frequency(L_hat))
    return out


def window_low() -> float:
    """The lower end of the paper's window of improved tip-flexible wings (L_r/L)."""
    return quoted.value("flight.window_low")[0]


# ------------------------------------------------------------------ second reading of the paper
def _table1_rows(model: str = "paper"):
    """The sweep rows of flexwing's Table 1 designs (both spanwise families at
    ``designs.TABLE1_SPANWISE_RATIOS`` < 1, both chordwise at ``TABLE1_CHORDWISE_RATIOS`` < 1,
    and the control)."""

    parts = []
    for fam in designs.SPANWISE:
        df = spanwise_sweep(fam, model)
        parts.append(df[np.isclose(df["ratio"].to_numpy()[:, None],
                                   np.asarray(_spanwise_tested())[None, :]).any(1)])
    for fam in designs.CHORDWISE:
        df = studies.paper.chordwise_sweep(fam)
        ratios = [r for r in designs.TABLE1_CHORDWISE_RATIOS if criteria.built(r)]
        parts.append(df[np.isclose(df["ratio"].to_numpy()[:, None],
                                   np.asarray(ratios)[None, :]).any(1)])
    return pd.concat(parts, ignore_index=True)


#: A wing tumbles when it lands having turned at least this many half-turns (one full turn);
#: the definition is ``criteria.tumbles``.
MIN_HALF_TURNS = criteria.MIN_HALF_TURNS


def tumbling_fraction(model: str = "paper") -> float:
    """Fraction of flexwing's Table 1 designs that settle into tumbling and land (the paper:
    "All wings settled into an auto-rotating (tumbling) motion"): the flight lands and turns
    at least ``criteria.MIN_HALF_TURNS`` half-turns on the way (``criteria.tumbles``), under
    ``model`` for the spanwise designs (the chordwise ones fly the rigid model under every
    model, and their status says whether they settle into tumbling)."""
    return _tumbling_fraction_of(_table1_rows(model))


def _turned(df) -> np.ndarray:
    """The half-turn counts of a table of flights (NaN where it keeps none: a chordwise sweep,
    whose status says whether it settles into tumbling)."""
    return (df["half_turns"].to_numpy(float) if "half_turns" in df
            else np.full(len(df), np.nan))


def _tumbling_fraction_of(df) -> float:
    """:func:`tumbling_fraction` of a table of Table 1 flights (every design, flying or not)."""
    return float(criteria.tumbles(df["status"], _turned(df)).mean())


def coupled_row(family: str, ratio: float) -> dict:
    """The coupled sweep's row of one design of the grid (the coupled model's
    ``studies.paper.spanwise_row``): range from H, terminal beta, V, Omega of the long fall."""
    df = spanwise_sweep(family, "coupled")
    i = int((df["ratio"] - ratio).abs().idxmin())
    if abs(df["ratio"].iloc[i] - ratio) > 1e-9:
        raise ValueError(f"ratio = {ratio!r} is not on the spanwise grid "
                         f"{studies.coupled.GRID}")
    row = df.iloc[i].to_dict()
    if row["status"] != "ok" and criteria.only_tumbling():
        raise ValueError(f"{family} at {ratio:g}: {row['status']}")
    return row


def measured_ranges_fraction(quantity: str | None = None, model: str = "paper") -> float:
    """Fraction of the tumbling Table 1 designs whose beta, V and Omega (or only
    ``quantity``) lie inside the ranges the paper measured over its wings, under ``model``
    for the spanwise designs (``CHECK_MODELS``; the chordwise ones fly the rigid model)."""
    return _ranges_fraction_of(_table1_rows(model), quantity)


#: The paper's measured ranges a Table 1 design's terminal state is set against, by the
#: registry row of the control's own value of that quantity.
MEASURED_RANGE_ROWS = {"beta": "flight.beta", "V": "flight.V", "Omega": "flight.Omega"}


def _ranges_fraction_of(df, quantity: str | None = None, rng=None):
    """:func:`measured_ranges_fraction` of a table of Table 1 flights (terminal beta, V,
    Omega). ``rng`` (a numpy Generator): the values a measurement would give instead of the
    model's, as the bands of ``flight.beta``, ``flight.V`` and ``flight.Omega`` take them
    (:func:`flexwing.studies.calibration.measured`, with each of those rows' error): an array
    of ``calibration.N_NOISE`` fractions, one per measured sample."""
    from flexwing.studies import calibration

    df = df[criteria.tumbles(df["status"], _turned(df))]  # the paper measured tumbling wings
    n = 1 if rng is None else calibration.N_NOISE
    inside = np.ones((len(df), n), bool)
    for q, cid in MEASURED_RANGE_ROWS.items():
        if quantity is None or quantity == q:
            lo, hi = quoted.value(cid)
            v = df[q].to_numpy(float)
            v = v[:, None] if rng is None else calibration.measured(
                v, calibration.ROW_SIGMA[calibration.MEASUREMENT_ROWS[cid]], rng)
            inside &= (v >= lo) & (v <= hi)
    f = inside.mean(axis=0) if len(df) else np.full(n, math.nan)
    return float(f[0]) if rng is None else f


def measured_ranges_sensitivity(model: str = "paper") -> dict:
    return {f"{q} alone": measured_ranges_fraction(q, model) for q in ("beta", "V", "Omega")}


def flapping_amplitude_min(model: str = "paper") -> float:
    """Smallest flapping amplitude at the tip (mm), (pane length) x sin(max abs(gamma)) over the
    second half of the flight, over the flying Table 1 spanwise designs, under ``model``."""
    return _flapping_min_of(pd.concat([spanwise_sweep(f, model) for f in designs.SPANWISE],
                                      ignore_index=True))


def _on_ratios(df, ratios) -> pd.DataFrame:
    """The rows of ``df`` at one of ``ratios``."""
    return df[np.isclose(df["ratio"].to_numpy(float)[:, None],
                         np.asarray(ratios, float)[None, :]).any(1)]


def _flapping_min_of(df) -> float:
    """:func:`flapping_amplitude_min` of a table of spanwise flights (both families): over the
    flying Table 1 designs inside the built range."""
    df = _on_ratios(df[df["status"] == "ok"], _spanwise_tested())
    out = [1e3 * criteria.tip_displacement(a, _pane_length(fam, r))
           for fam, r, a in zip(df["family"], df["ratio"], df["deflection_amplitude"],
                                strict=True)]
    return min(out) if out else math.nan


def widest_beta_excess(model: str = "paper") -> float:
    """The smaller, over the two spanwise families, of beta(most flexible flying design) -
    beta(control) (deg), under ``model``; > 0: the widest flexible wings descend more
    steeply."""
    ctrl = spanwise_sweep("flexible_tips", model)
    b_ctrl = float(ctrl.loc[np.isclose(ctrl["ratio"], 1.0), "beta_flight"].iloc[0])
    out = []
    for fam in designs.SPANWISE:
        df = spanwise_sweep(fam, model)
        df = df[(df["status"] == "ok") & (df["ratio"] < 1) & df["beta_flight"].notna()
                & criteria.built(df["ratio"])]
        out.append(float(df.loc[df["ratio"].idxmin(), "beta_flight"]) - b_ctrl)
    return min(out)


def max_simulated_buckling(model: str = "paper") -> float:
    """(F_c/F_e)^(1/4) with each flying spanwise design's own peak simulated tumbling rate,
    maximised over the designs of the built range (``criteria.built``; the whole grid inside
    ``criteria.whole_grid``), under ``model`` (``studies.paper.max_buckling_over``)."""
    sweeps = {}
    for fam in designs.SPANWISE:
        df = spanwise_sweep(fam, model)
        sweeps[fam] = df[criteria.built(df["ratio"])]
    return studies.paper.max_buckling_over(sweeps)


def best_tip_gain(model: str = "paper") -> float:
    """The largest range gain (%) of a tip-flexible design of the built range (L_r/L < 1)
    over the control, under ``model``: the paper's "showing up to 15% improvement" read as
    the largest gain measured (``flight.improvement``)."""
    return 100 * (best_range_ratio(("flexible_tips",), model) - 1)


def optimum_ratio(family: str = "flexible_tips", model: str = "paper") -> float:
    """L_r/L of the longest flight of ``family`` over the built range, the rigid control
    (L_r/L = 1) included. Designs whose range is within ``criteria.SAME_RANGE`` of the
    longest are the same flight at the paper's precision; of those, the stiffest is the
    optimum (a flexible wing that flies no farther than a stiffer one at that precision shows
    no gain from its flexibility)."""
    r, g = range_ratios(family, model)
    r, g = np.append(r, 1.0), np.append(g, 1.0)
    tied = g >= g.max() - criteria.SAME_RANGE  # ranges are in units of the control's
    return float(r[tied].max())


def best_range_ratio(families=designs.SPANWISE, model: str = "paper") -> float:
    """Largest range / control range over the flying designs of ``families`` in the built
    range, under ``model`` (``CHECK_MODELS``; "no wing was found to outperform the rigid
    control")."""
    return float(max(range_ratios(f, model)[1].max() for f in families))


def base_best_range_ratio(model: str = "paper") -> float:
    """Largest range / control range over the flexible-base designs that fly (< 1)."""
    return float(range_ratios("flexible_base", model)[1].max())


def flutter_over_tumbling() -> float:
    """Smallest one-hinge natural frequency of flexwing's Table 1 tips over the control's
    tumbling frequency Omega / 2 pi (the paper: "flutter happens at higher frequencies than
    the wing's tumbling frequency")."""

    f_tumble = studies.paper.terminal_state()["Omega"] / (2 * math.pi)
    return min(stiffness.hinge_frequency(designs.flexible_tips(r).L_hat)
               for r in _spanwise_tested()) / f_tumble


def stiffening_trend() -> float:
    """criteria.monotonic_sign of the largest trajectory distance to the rigid control against
    the stiffness factor, for the L_r/L = 0.5 tip wing (-1: it approaches the rigid wing as K
    grows; the paper: "As the wing stiffness increases ... the wing approaches a rigid wing")."""
    df = studies.paper.stiffness_convergence("flexible_tips", 0.5)
    floor = range_noise_floor() * studies.paper.control_flight().range
    return float(criteria.monotonic_sign(df["K factor"], df["max distance to rigid (m)"],
                                         floor=floor))


def stiffening_counter_step() -> float:
    """The largest rise (m) of the distance to the rigid flight as K grows (0 when every step
    falls): the continuous measure of ``table1.stiff_limit``."""
    df = studies.paper.stiffness_convergence("flexible_tips", 0.5)
    return criteria.counter_step(df["K factor"], df["max distance to rigid (m)"], -1)


# ------------------------------------------------------------------ detectors and their weight
def detector_table(band: float | None = None, window: int | None = None,
                   entry: str | None = None, test: str | None = None) -> dict:
    """{family: chordwise sweep} with the transient read by another detector setting
    (``studies.detectors``: band in deg, window in half-turns, first or last entry) and the
    status by another tumbling test; None keeps flexwing's choice."""
    det = studies.detectors
    setting = {"band": det.DEFAULT["band"] if band is None else band,
               "window": det.DEFAULT["window"] if window is None else window,
               "entry": det.DEFAULT["entry"] if entry is None else entry}
    test = det.DEFAULT_TUMBLING if test is None else test
    out = {}
    for fam in designs.CHORDWISE:
        sw = studies.paper.chordwise_sweep(fam).sort_values("ratio").reset_index(drop=True)
        d = det.chordwise_detectors(fam).sort_values("ratio").reset_index(drop=True)
        if not np.allclose(sw["ratio"], d["ratio"]):
            raise ValueError(f"{fam}: the detector table and the sweep cover different designs")
        sw = sw.copy()
        sw["transient"] = d[det.column(**setting)]
        ok = det.tumbles(d, test) & sw["transient"].notna()
        sw["status"] = np.where(ok, "ok", f"fails the tumbling test '{test}'")
        sw["beta"] = d["beta"]
        out[fam] = pd.DataFrame(sw)
    return out


#: The chordwise rows a detector can move, and how each is computed from a detector table.
DETECTED_ROWS = {
    "chord.transient_edges": lambda t: chordwise_transient_vs_control("thick_edges", "min", t),
    "chord.transient_middle": lambda t: chordwise_transient_vs_control("thick_middle", "max", t),
    "chord.sharp_transient": lambda t: chordwise_slope_ratio("thick_edges", "transient", table=t),
    "chord.transition_sim": transient_knee,
    "chord.beta_equal": chordwise_beta_spread,
    "chord.monotonic_edges": lambda t: chordwise_monotonic("thick_edges", t),
    "chord.monotonic_middle": lambda t: chordwise_monotonic("thick_middle", t),
    "chord.edges_worse": lambda t: chordwise_range_vs_control("thick_edges", "max", t),
    "chord.sharp_drop": lambda t: chordwise_slope_ratio("thick_edges", table=t),
    "chord.gradual_middle": lambda t: chordwise_slope_ratio("thick_middle", symmetric=True,
                                                            table=t),
}


#: The rows of ``DETECTED_ROWS`` whose text admits readings (the registry's ``readings``), and
#: the readings of a detector variant's value.
DETECTED_READINGS = {"chord.transition_sim": knee_readings}


def detector_values():
    """The chordwise numbers under each detector setting: one row per setting (flexwing's
    first; then each of band, window, entry and the tumbling test varied alone), one column
    per claim of ``DETECTED_ROWS`` holding that row's value (NaN where too few wings tumble
    for the test), and the count of tumbling wings. The registry judges them
    (``claims.detector_sensitivity``)."""
    det = studies.detectors
    settings = [("flexwing: band 2°, 1 half-turn, last entry; " + det.DEFAULT_TUMBLING,
                 "flexwing's", {})]
    settings += [(f"band {b:g}°", f"band {b:g}°", {"band": b}) for b in det.BANDS
                 if b != det.DEFAULT["band"]]
    settings += [(f"window {w} half-turns", f"{w} half-turns", {"window": w})
                 for w in det.WINDOWS if w != det.DEFAULT["window"]]
    settings += [(f"{e} entry into the band", f"{e} entry", {"entry": e}) for e in det.ENTRIES
                 if e != det.DEFAULT["entry"]]
    settings += [(f"tumbling test: {k}", "test: " + k, {"test": k}) for k in det.TUMBLING_TESTS
                 if k != det.DEFAULT_TUMBLING]
    rows = []
    for name, short, kw in settings:
        table = detector_table(**kw)
        row = {"setting": name, "short": short,
               "tumbling wings": sum(len(_tumbling(f, table)) for f in table)}
        for cid, f in DETECTED_ROWS.items():
            try:
                row[cid] = float(f(table))
            except ValueError:  # too few tumbling wings for the test
                row[cid] = math.nan
        rows.append(row)
    return pd.DataFrame(rows)


# ------------------------------------------------------------------ readings of the text
def chordwise_cauchy_spread(reading: str = "composite section") -> float:
    """(max - min) / mean of Cy over the chordwise wings of Table 1 (both families, the
    control included) under one reading of the printed Cy = rho L_f^3 V_g^2 / 16 B:

    "composite section"  flexwing's: the whole plate bends (l = L) with each wing's composite
                         rigidity B = E/12 sum(w_i t_i^3) (``Wing.Cy``), which depends on where
                         the extra sheets lie;
    "printed B"          the formula as printed: B = E W h_f^3 / 12, the one flexible sheet,
                         and l = L; nothing in it depends on W_r/W, so every chordwise wing has
                         the same Cy."""
    mat = PAPER.materials
    wings = [designs.Wing(f, r) for f in designs.CHORDWISE for r in designs.TABLE1_CHORDWISE_RATIOS
             if criteria.built(r)]
    if reading == "composite section":
        cy = [w.Cy for w in wings]
    elif reading == "printed B":
        cy = [w.W * w.L**3 * mat.rho * w.V_g**2 / (16 * mat.E * w.W * mat.h_f**3 / 12)
              for w in wings]
    else:
        raise ValueError(f"reading = {reading!r} is not 'composite section' or 'printed B'")
    return float((max(cy) - min(cy)) / np.mean(cy))


def chordwise_cauchy_readings() -> dict:
    """{reading: spread} for the Table 1 caption's 'the same Cauchy number'."""
    return {r: chordwise_cauchy_spread(r) for r in ("printed B", "composite section")}


# ------------------------------------------------------------------ a ~ g, the right instant
@functools.cache
def _control_long_fall():
    return simulate.fly(designs.control(), H=studies.paper.LONG_FALL).df


def horizontal_accelerations_over_g():
    """The vertical acceleration a_z / g (upward positive: the fall decelerating) of the
    control wing at the instants it is horizontal (theta = k pi), over the second half of a long
    fall (steady tumbling): the 'a' of the supplement's scaling, whose inertial load
    rho_s (a + g) acts when the wing is horizontal (``metrics.horizontal_accelerations``)."""
    return metrics.horizontal_accelerations(_control_long_fall(), PAPER.materials.g)


def horizontal_deceleration_over_g() -> float:
    """The typical (mean) a_z / g at the horizontal instants of steady tumbling."""
    return float(np.mean(horizontal_accelerations_over_g()))


def horizontal_deceleration_spread() -> dict:
    """The same instants' smallest and largest a_z / g, and the release transient's peak
    |dv/dt| / g (the quantity this row used before, the figure caption's 'maximum')."""
    a = horizontal_accelerations_over_g()
    return {"smallest at a horizontal instant": float(a.min()),
            "largest at a horizontal instant": float(a.max()),
            "peak |dv/dt| of the flight from H": control_peak_acceleration_over_g()}


def on_whole_grid(expr: str) -> dict:
    """{"whole grid (below the built range too)": value} of a registry expression evaluated
    with every design of flexwing's grid (L_r/L down to 0.025, W_r/W down to 0.05), the built
    range's sensitivity (criteria.whole_grid). ``expr`` calls this module's functions, as
    ``checks.name(...)``."""
    with criteria.whole_grid():
        value = float(eval(expr, {"checks": sys.modules[__name__]}))  # noqa: S307
    return {"whole grid (below the built range too)": value}


# ------------------------------------------------------------ numbers of the paper's studies
def control_peak_acceleration_over_g(paper: Paper = PAPER) -> float:
    """Largest abs(dv/dt) of the control wing's flight, in units of g."""
    return studies.paper.rigid_summary(paper)["peak_acceleration_over_g"]


def spanwise_I_star_spread(ratios=None) -> float:
    """(max - min) / mean of I/(rho L W^4) over both spanwise families."""
    ratios = ratios or [i / 40 for i in range(1, 41)]
    vals = [designs.FACTORIES[f](r).I_star for f in designs.SPANWISE for r in ratios]
    return (max(vals) - min(vals)) / (sum(vals) / len(vals))


def max_buckling_number(Omega: float | None = None) -> float:
    """Largest buckling number N_b over the flexible-base wings at L_r/L = 0.05, ..., 0.95."""
    rows = studies.paper.buckling_numbers(Omega, [i / 20 for i in range(1, 20)])
    return max(r["N_b"] for r in rows)


def printed_beam_frequency_ratio() -> float:
    """f_n with the printed section A = h W over f_n with the bending sheet's A = h_f W."""
    mat = PAPER.materials
    return math.sqrt(mat.h_f / mat.h)


# ------------------------------------------------- the trend verdicts under the calibrated band
#: The trend statements of the paper's Fig. 3(d) and Fig. 6(b) put to every posterior draw of
#: the calibration (:mod:`flexwing.studies.bands`): (statement, registry row, kind of band
#: sweep, measure of one draw's table, the verdict's test of that measure). Each measure is the
#: registry row's own, on the band grid, with the draw's own control range (its L_r/L = 1 or
#: W_r/W = 1 wing, the control, flown from the same H).
def _best_over_control(family):
    def f(t):
        d = t[(t["family"] == family) & (t["ratio"] < 1) & (t["status"] == "ok")
              & criteria.built(t["ratio"])]
        return float(d["range"].max() / _band_control(t)) if len(d) else math.nan
    return f


def _worst_over_control(family):
    def f(t):
        d = t[(t["family"] == family) & (t["ratio"] < 1) & (t["status"] == "ok")
              & criteria.built(t["ratio"])]
        return float(d["range"].min() / _band_control(t)) if len(d) else math.nan
    return f


def _span_monotonic(family):
    def f(t):
        d = t[(t["family"] == family) & (t["ratio"] < 1) & (t["status"] == "ok")
              & criteria.built(t["ratio"])]
        return float(criteria.monotonic_sign(d["ratio"], d["range"]))
    return f


def _chord_monotonic(family):
    def f(t):
        d = t[(t["family"] == family) & (t["status"] == "ok") & criteria.built(t["ratio"])]
        return float(criteria.monotonic_sign(d["I_star"], d["range"]))
    return f


def _band_control(t) -> float:
    c = t[np.isclose(t["ratio"], 1.0) & (t["status"] == "ok")]["range"]
    return float(c.iloc[0]) if len(c) else math.nan


_NO_GAIN = 1 + criteria.OUTPERFORM_MARGIN
BAND_TRENDS = (
    ("no flexible-tip wing outperforms the control", "span.no_outperform_tips", "spanwise",
     _best_over_control("flexible_tips"), lambda v: v <= _NO_GAIN),
    ("no flexible-base wing outperforms the control (the base's half of the row)",
     "span.no_outperform", "spanwise",
     _best_over_control("flexible_base"), lambda v: v <= _NO_GAIN),
    ("flexible tips: the range falls at every step towards wider flexible tips",
     "span.gradual_tips", "spanwise", _span_monotonic("flexible_tips"), lambda v: v == 1),
    ("thick edges: the range falls at every step of increasing I*", "chord.monotonic_edges",
     "chordwise", _chord_monotonic("thick_edges"), lambda v: v == -1),
    ("thick middle: the range falls at every step of increasing I*", "chord.monotonic_middle",
     "chordwise", _chord_monotonic("thick_middle"), lambda v: v == -1),
    ("thick edges fly no farther than the control", "chord.edges_worse", "chordwise",
     _best_over_control("thick_edges"), lambda v: v <= 1),
    ("thick middle flies at least as far as the control", "chord.middle_better", "chordwise",
     _worst_over_control("thick_middle"), lambda v: v >= 1),
)


#: The measures of ``BAND_TRENDS`` that are a sign (+1, 0, -1), not a continuous number: their
#: band is the share of the posterior alone (a quantile of a sign says nothing more).
_SIGN_ROWS = ("span.gradual_tips", "chord.monotonic_edges", "chord.monotonic_middle")


def _paper_band_table(kind: str) -> pd.DataFrame:
    """The paper-coefficient sweeps of the book (the figures' lines) on the band grid."""
    from flexwing.studies import bands

    fams, grid = bands._GRIDS[kind]
    sweep = (studies.paper.spanwise_sweep if kind == "spanwise"
             else studies.paper.chordwise_sweep)
    df = pd.concat([sweep(f) for f in fams], ignore_index=True)
    keep = np.any(np.isclose(df["ratio"].to_numpy()[:, None], np.array(grid)[None, :]), axis=1)
    return df[keep]


#: Share of the posterior weight at which a verdict "holds across the band" (at the band's
#: two-sided 95 %, 2.5 % of the weight may give the other answer); at most 1 - it: "reversed".
BAND_HOLDS = 0.975


@functools.cache
def band_trends(model: str = "rigid") -> pd.DataFrame:
    """Each of ``BAND_TRENDS`` under the paper's coefficients (on the band grid; the registry
    row gives the verdict on the full grid) and under the calibrated posterior (``model``
    "rigid": the paper's model and the calibration chapter's; "refit": the chordwise trends
    under the refitted added-mass model, :func:`flexwing.studies.added_mass.refit_flights`,
    against the same paper-coefficient verdicts): the weighted
    share of the flown draws whose own measure gives the paper-coefficient verdict, and the
    measure's weighted 2.5 / 50 / 97.5 % quantiles over the draws (a draw with no flying
    design of the family has no measure and counts with the share that does not; a sign
    measure has no quantiles), with the bootstrap error of the 2.5 and 97.5 % ends ("low
    error", "high error": ``calibration.quantiles_with_error``). ``outcome``:
    "holds across the band" (share >= 97.5 %), "reversed across the band" (<= 2.5 %), else
    "uncertain at 95 %"."""
    from flexwing.studies import bands, calibration

    validate.choice("model", model, ("rigid", "refit"))
    rows = []
    for text, row_id, kind, measure, test in BAND_TRENDS:
        if model == "refit" and kind != "chordwise":
            continue
        fl = bands.flights(kind) if model == "rigid" else studies.added_mass.refit_flights()
        paper_value = measure(_paper_band_table(kind))
        paper_ok = bool(test(paper_value))
        vals, ws = [], []
        for _, t in fl.groupby("draw", sort=True):
            vals.append(measure(t))
            ws.append(float(t["weight"].max()))
        vals, ws = np.array(vals), np.array(ws)
        ws = ws / ws.sum()
        same = np.array([np.isfinite(v) and bool(test(v)) == paper_ok for v in vals])
        share = float(ws[same].sum())
        q = ([math.nan] * 3 if row_id in _SIGN_ROWS else
             calibration.weighted_quantile(vals, ws, [0.025, 0.5, 0.975]))
        # the bootstrap error of the band's ends (the digits they can be printed with)
        err = ([math.nan] * 2 if row_id in _SIGN_ROWS or np.isfinite(vals).sum() < 2 else
               calibration.quantiles_with_error(vals, ws, (0.025, 0.975))[1])
        rows.append({"kind": kind, "statement": text, "row": row_id,
                     "measure, paper's coefficients": paper_value, "verdict, paper's coefficients":
                     "holds" if paper_ok else "fails",
                     "low": float(q[0]), "median": float(q[1]), "high": float(q[2]),
                     "low error": float(err[0]), "high error": float(err[1]),
                     "share with the same verdict": share,
                     "outcome": "holds across the band" if share >= BAND_HOLDS else
                     ("reversed across the band" if share <= 1 - BAND_HOLDS
                      else "uncertain at 95 %")})
    return pd.DataFrame(rows)


# -------------------------------------- the calibrated 95 % band of a trend or comparison row
# A measurement row that rests on a trend or a comparison over the spanwise or chordwise designs
# (a difference, ratio, slope ratio or counter-step) gets its band from the flights the
# calibration's posterior draws already made for the figures' bands (studies.bands.flights): the
# row's own measure, with its own criterion and the designs of the built range, computed on one
# draw's flights at a time, against that draw's own control (its L_r/L = 1 or W_r/W = 1 wing,
# flown from the same H). No flight is added. The band grid is coarser than the book's sweeps
# (L_r/L and W_r/W in steps of 0.1; spanwise, each draw's L_r/L = 0.75 tip wing of
# studies.calibration.predictive joins it, the paper's optimum), and the flights run at the
# calibration's tolerance, so the point value (the paper's coefficients on the full grid) need
# not lie inside the band. The band is the weighted 2.5-97.5 % quantiles of the measure over
# the draws that give it a value (studies.calibration.rounded_quantiles: rounded to the digits
# its bootstrap error supports); no measurement error is added: the measure is the model's.
def _fam(t, family: str, below_one: bool = True) -> pd.DataFrame:
    """The flown designs of ``family`` in one draw's table: status ok, built range, by ratio
    (below 1 unless ``below_one`` is False: then the control, ratio 1, too)."""
    r = t["ratio"].to_numpy(float)  # in numpy: a measure reads this about 30 times a draw
    keep = ((t["family"].to_numpy() == family) & (t["status"].to_numpy() == "ok")
            & criteria.built(r) & ((r < 1) if below_one else True))
    idx = np.nonzero(keep)[0]
    return t.iloc[idx[np.argsort(r[idx], kind="stable")]]


def _gain(t) -> float:
    return 100 * (float(_fam(t, "flexible_tips")["range"].max()) / _band_control(t) - 1)


def _window(t) -> float:
    d = _fam(t, "flexible_tips")
    d = d[d["ratio"] >= window_low() - 1e-9]
    g = d["range"] / _band_control(t)
    return float(np.mean(g > 1 + criteria.OUTPERFORM_MARGIN)) if len(d) else math.nan


def _optimum(t) -> float:
    d = _fam(t, "flexible_tips")
    r = np.append(d["ratio"].to_numpy(float), 1.0)
    g = np.append(d["range"].to_numpy(float) / _band_control(t), 1.0)
    return float(r[g >= g.max() - criteria.SAME_RANGE].max())


def _widest_excess(t) -> float:
    c = t[np.isclose(t["ratio"], 1.0) & (t["status"] == "ok")]["beta_flight"]
    out = []
    for fam in designs.SPANWISE:
        d = _fam(t, fam)
        d = d[d["beta_flight"].notna()]
        if len(d):
            out.append(float(d["beta_flight"].iloc[0]) - float(c.iloc[0]))
    return min(out) if out and len(c) else math.nan


def _chord_values(column: str, reduce):
    def f(t):
        v = np.concatenate([_fam(t, fam, False)[column].to_numpy(float)
                            for fam in designs.CHORDWISE])
        return float(reduce(v)) if len(v) else math.nan
    return f


def _chord_vs_control(family: str, column: str, which: str):
    def f(t):
        d = _fam(t, family, False)
        c = d[np.isclose(d["ratio"], 1.0)][column]
        v = d[d["ratio"] < 1][column] / float(c.iloc[0]) if len(c) else pd.Series(dtype=float)
        return float(v.max() if which == "max" else v.min()) if len(v) else math.nan
    return f


def _chord_counter_step(family: str):
    def f(t):
        d = _fam(t, family, False)
        return (criteria.counter_step(d["I_star"], d["range"] / _band_control(t), -1)
                if len(d) >= 2 else math.nan)
    return f


def _chord_slope(family: str, column: str = "range", symmetric: bool = False):
    def f(t):
        d = _fam(t, family, False)
        r = criteria.slope_ratio(d["ratio"], d[column], sharp_split())
        return max(r, 1 / r) if symmetric else r
    return f


def _release_measure(t) -> float:
    """``release_change`` of one draw's release flights (NaN when one of them gave none)."""
    got = {float(r["epsilon"]): r for _, r in t.iterrows()}
    if not all(e in got for e in INITIAL_CONDITION_VARIANTS):
        return math.nan
    return release_change({e: got[e] for e in INITIAL_CONDITION_VARIANTS})


def _mass_measure(t) -> float:
    return float(t["factor"].iloc[0])


def _bend_of_table(family: str):
    def f(t):
        z = _tip_displacements_of(t, family, _spanwise_tested())["tip displacement (mm)"]
        return _bend_extreme_of(family, z)
    return f


#: {row id: (kind of band sweep, the row's measure of one draw's table)}: every measurement row
#: that rests on a trend or comparison over the band grid, and (kinds of
#: ``studies.draw_flights.KINDS``) the rows whose own flights the band grids do not hold.
DRAW_MEASURES = {
    "flight.improvement": ("spanwise", _gain),
    "flight.window": ("spanwise", _window),
    "flight.optimum": ("spanwise", _optimum),
    "span.base_worse": ("spanwise", _best_over_control("flexible_base")),
    "span.widest_steeper": ("spanwise", _widest_excess),
    "chord.beta_equal": ("chordwise", _chord_values("beta", np.ptp)),
    "chord.beta_value": ("chordwise", _chord_values("beta", np.mean)),
    "chord.monotonic_edges": ("chordwise", _chord_counter_step("thick_edges")),
    "chord.monotonic_middle": ("chordwise", _chord_counter_step("thick_middle")),
    "chord.edges_worse": ("chordwise", _best_over_control("thick_edges")),
    "chord.middle_better": ("chordwise", _worst_over_control("thick_middle")),
    "chord.transient_edges": ("chordwise", _chord_vs_control("thick_edges", "transient", "min")),
    "chord.transient_middle": ("chordwise",
                               _chord_vs_control("thick_middle", "transient", "max")),
    "chord.sharp_drop": ("chordwise", _chord_slope("thick_edges")),
    "chord.sharp_transient": ("chordwise", _chord_slope("thick_edges", "transient")),
    "chord.gradual_middle": ("chordwise", _chord_slope("thick_middle", symmetric=True)),
    "flight.ic_independent": ("release", _release_measure),
    "flight.half_weight": ("mass", _mass_measure),
    "chord.optimal_design": ("map", optimal_design_holds),
    "chord.optimal_tips": ("map", best_has_flexible_tips),
    "chord.optimal_min_I": ("map", best_inertia_over_minimum),
    # flexwing's Table 1 designs (studies.bands.table1_flights with the chordwise band flights
    # at the Table 1 ratios): the row's own function on one draw's table
    "flight.all_tumble": ("table1", _tumbling_fraction_of),
    "flight.ranges_all": ("table1", _ranges_fraction_of),
    "span.tips_up_sim": ("table1", _bend_of_table("flexible_tips")),
    "span.base_down_sim": ("table1", _bend_of_table("flexible_base")),
    "span.flapping": ("table1", _flapping_min_of),
}


#: The rows whose measure sets measured quantities against the paper's measured ranges: their
#: band is of what a measurement would give, by the rule of the measured-number rows
#: (:func:`flexwing.studies.calibration.measured`: each quantity plus its row's measurement
#: error, ``calibration.N_NOISE`` samples per draw). {row id: the measure of one draw's table
#: and a Generator, giving N_NOISE values}.
MEASURED = {"flight.ranges_all": lambda t, rng: _ranges_fraction_of(t, rng=rng)}


def _mark_non_tumbling(t: pd.DataFrame) -> pd.DataFrame:
    """Inside ``criteria.tumbling_only``, the spanwise flights of a band table that land
    without tumbling (``criteria.tumbles`` of their half-turn count) marked as not flying, as
    :func:`spanwise_sweep` marks the sweeps' (the validity rule's second look); else ``t``."""
    if not criteria.only_tumbling():
        return t
    t = t.copy()
    span = t["family"].isin(designs.SPANWISE).to_numpy()
    off = span & (t["status"] == "ok").to_numpy() & ~criteria.tumbles(t["status"], _turned(t))
    t.loc[off, "status"] = (f"does not tumble (fewer than {criteria.MIN_HALF_TURNS:g} "
                            "half-turns before landing)")
    return t


#: flexwing's Table 1 spanwise designs the registry's Table 1 rows read (below 1, inside the
#: built range); ``studies.bands.TABLE1_SPANWISE`` flies them under the draws.
SPANWISE_TABLE1 = _spanwise_tested()


def _table1_band_flights() -> pd.DataFrame:
    """The Table 1 designs under the draws that fly them: the spanwise ones of
    ``studies.bands.table1_flights`` and the chordwise ones (Table 1's W_r/W inside the built
    range, as :func:`_table1_rows`) of the chordwise band flights, whose half-turn count is
    dropped: as in the point value, a chordwise flight's status says whether it settles into
    tumbling."""
    from flexwing.studies import bands

    span = bands.table1_flights()
    flown = tuple(round(float(r), 9) for r in sorted(set(span["ratio"])))
    if flown != tuple(round(r, 9) for r in SPANWISE_TABLE1):
        raise ValueError(f"the Table 1 band flights fly L_r/L = {flown}; the registry's Table 1 "
                         f"rows read {SPANWISE_TABLE1}")
    ch = bands.flights("chordwise")
    ch = _on_ratios(ch[ch["draw"].isin(span["draw"])],
                    [r for r in designs.TABLE1_CHORDWISE_RATIOS if criteria.built(r)])
    return pd.concat([span, ch.assign(half_turns=math.nan)], ignore_index=True)


@functools.cache
def _draw_tables(kind: str, tumbling_only: bool = False) -> tuple:
    """((draw, weight, table), ...) of the band flights of ``kind`` ("spanwise", "chordwise"
    or "table1": :func:`_table1_band_flights`, or a kind of ``studies.draw_flights.KINDS``: that
    table of ``studies.draw_flights.flights``), one table per flown draw; spanwise, with the
    draw's L_r/L = 0.75 tip wing of ``calibration.predictive`` added. ``tumbling_only``: the
    spanwise flights that do not tumble marked as not flying (``_mark_non_tumbling``).
    The spanwise and chordwise tables hold the flown designs only; a Table 1 table holds every
    design (its rows count the ones that fail)."""
    from flexwing.studies import bands, calibration, draw_flights

    with (criteria.tumbling_only() if tumbling_only else contextlib.nullcontext()):
        if kind in draw_flights.KINDS:  # the control and the map's designs: no spanwise table
            fl = draw_flights.flights()[kind]
        else:
            fl = _table1_band_flights() if kind == "table1" else bands.flights(kind)
        if kind == "spanwise":
            pred = calibration.predictive()
            extra = pd.DataFrame({
                "draw": np.arange(len(pred)), "family": "flexible_tips",
                "ratio": float(designs.OPTIMAL_TIPS),
                "status": np.where(np.isfinite(pred["tips_range"].to_numpy(float)), "ok",
                                   "failed"),
                "range": pred["tips_range"].to_numpy(float), "beta_flight": math.nan,
                "half_turns": pred["tips_half_turns"].to_numpy(float)})
            extra = extra[extra["draw"].isin(fl["draw"])]
            on_grid = np.isclose(fl["ratio"], float(designs.OPTIMAL_TIPS)).any()
            fl = fl if on_grid else pd.concat([fl, extra], ignore_index=True)
        fl = fl if kind in draw_flights.KINDS else _mark_non_tumbling(fl)
    out = []
    order = [k for k in ("family", "ratio", "epsilon", "L_r/L", "W_r/W") if k in fl]
    for d, t in fl.groupby("draw", sort=True):
        w = float(t["weight"].max())
        # every measure reads flown designs only (a Table 1 row counts them all), by ratio
        t = t if kind == "table1" else t[t["status"] == "ok"]
        t = t.sort_values(order, kind="stable")
        out.append((int(d), w, t.reset_index(drop=True)))
    return tuple(out)


def draw_measures(row_id: str) -> pd.DataFrame:
    """The measure of row ``row_id`` (``DRAW_MEASURES``) under each flown posterior draw:
    columns draw, weight, value (NaN where the draw's flights give none: too few designs fly)."""
    validate.choice("row_id", row_id, tuple(DRAW_MEASURES))
    kind, measure = DRAW_MEASURES[row_id]
    rows = []
    for d, w, t in _draw_tables(kind, criteria.only_tumbling()):
        try:
            v = float(measure(t))
        except (ValueError, IndexError, ZeroDivisionError):  # too few flying designs
            v = math.nan
        rows.append({"draw": d, "weight": w, "value": v})
    return pd.DataFrame(rows)


class Band(tuple):
    """A band as a row's ``predictive`` expression gives it: its recorded ends (low, high),
    the ends before rounding (``unrounded``) and, as ``error``, their bootstrap error (the
    larger standard deviation of the two), from which the recorded digits come and which the
    chapters print beside the ends."""

    def __new__(cls, low: float, high: float, error: float, unrounded=None):
        band = super().__new__(cls, (float(low), float(high)))
        band.error = float(error)
        band.unrounded = (band[0], band[1]) if unrounded is None else (
            float(unrounded[0]), float(unrounded[1]))
        return band

    def __reduce__(self):  # pickled as what it is, with its error
        return (Band, (self[0], self[1], self.error, self.unrounded))


def tip_wing_tumbles() -> np.ndarray:
    """For each draw of ``calibration.predictive``: whether its :math:`L_r/L = 0.75` tip wing
    tumbles on its flight from H (``criteria.tumbles`` of its half-turns), the test
    ``_mark_non_tumbling`` applies to the band grids' spanwise flights."""
    from flexwing.studies import calibration

    pred = calibration.predictive()
    return criteria.tumbles(pred["status"], pred["tips_half_turns"])


def band_reads_articulated(row_id: str) -> bool:
    """Whether the band of row ``row_id`` reads the articulated flights that
    ``criteria.tumbling_only`` can leave out: a band over the spanwise or Table 1 band flights
    (``DRAW_MEASURES`` kinds "spanwise" and "table1", which ``_draw_tables`` marks) or a
    measured number of the tip wing (``calibration.TIP_COLUMNS``, :func:`predictive_95`).
    Any other band is the same inside the switch, so the validity rule need not compute it
    again."""
    from flexwing.studies import calibration

    if row_id in DRAW_MEASURES:
        return DRAW_MEASURES[row_id][0] in ("spanwise", "table1")
    return calibration.MEASUREMENT_ROWS.get(row_id) in calibration.TIP_COLUMNS


def predictive_95(row_id: str) -> Band:
    """The recorded 95 % predictive interval of a measured number
    (``calibration.predictive_95``, a :class:`Band` with ``calibration.interval_error``)
    under the validity rule of every band: inside
    ``criteria.tumbling_only`` the tip wing's rows (``calibration.TIP_COLUMNS``) leave out the
    draws whose tip wing does not tumble (:func:`tip_wing_tumbles`), as the band grids'
    spanwise flights are left out (``_mark_non_tumbling``); ValueError when none is
    left."""
    from flexwing.studies import calibration

    col = calibration._check_row(row_id)
    keep = (tip_wing_tumbles() if criteria.only_tumbling() and col in calibration.TIP_COLUMNS
            else None)
    return Band(*calibration.predictive_95(row_id, keep=keep),
                calibration.interval_error(row_id, keep),
                calibration.predictive_interval(row_id, keep=keep))


def band_values(row_id: str) -> tuple[np.ndarray, np.ndarray]:
    """(weights, values) the band of row ``row_id`` is taken over, one per flown draw: the
    row's measure (:func:`draw_measures`), or for a ``MEASURED`` row a row of
    ``calibration.N_NOISE`` measured values per draw."""
    m = draw_measures(row_id)
    w = m["weight"].to_numpy(float)
    if row_id not in MEASURED:
        return w, m["value"].to_numpy(float)
    from flexwing.studies import calibration

    kind, _ = DRAW_MEASURES[row_id]
    rows = []
    for d, _, t in _draw_tables(kind, criteria.only_tumbling()):
        try:
            # seeded with the draw's index: a draw's samples do not depend on the other draws
            v = MEASURED[row_id](t, np.random.default_rng([calibration.SEED + 17, d]))
        except (ValueError, IndexError, ZeroDivisionError):  # too few flying designs
            v = np.full(calibration.N_NOISE, math.nan)
        rows.append(np.asarray(v, float))
    return w, np.array(rows)


def band_95(row_id: str) -> Band:
    """The calibrated 95 % band of row ``row_id``'s measure: the weighted 2.5 and 97.5 %
    quantiles over the flown posterior draws that give it a value (:func:`band_values`),
    rounded to the digits their bootstrap error supports (a :class:`Band`, with that error).
    ValueError when less than
    ``bands.MIN_FLYING`` of the posterior weight gives a value."""
    from flexwing.studies import bands, calibration

    w, y = band_values(row_id)
    ok = np.isfinite(y.reshape(len(w), -1)).all(axis=1) & (w > 0)
    share = float(w[ok].sum() / w.sum())
    if share < bands.MIN_FLYING:
        raise ValueError(f"row {row_id}: only {share:.0%} of the posterior weight gives its "
                         f"measure a value (needs {bands.MIN_FLYING:.0%})")
    q, err = calibration.quantiles_with_error(y, w, (0.025, 0.975))
    # rounded as calibration.rounded_quantiles rounds them
    lo, hi = (round(float(v), calibration.decimals_for(float(e)))
              for v, e in zip(q, err, strict=True))
    return Band(lo, hi, float(np.max(err)), q)
