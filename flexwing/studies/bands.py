r"""The calibrated model's 95 % bands of the rebuilt trend figures: the paper's Fig. 3(d) (range
from H and flight-average descent angle against :math:`L_r/L`, both spanwise families) and Fig. 6(b,
c) (range from H and transient duration against :math:`I^* = I/(\rho L W^4)`, both chordwise
families).

What is flown
-------------
Every posterior draw of :func:`flexwing.studies.calibration.predictive` (``N_DRAWS`` of them,
with its importance weight) flies every design of a band grid with its own coefficients
:math:`\theta = (C_L, C_R, C_D, e, \mu)` and from its own release height H = H_glide + d, d the
depth of the draw's own terminal glide line at x = 0 (column ``H`` of ``predictive``), as
``predictive`` does for the control. A draw that failed there (weight 0) is not flown; at ratio 1
the families of a kind are the same uniform plate, flown once per draw and entered for each
family; a flight that fails
(a hinge that folds, an integrator that gives up, a chordwise wing that does not settle into
tumbling within the long fall) keeps weight 0 for that design and its reason in ``status``.

* spanwise: the articulated model with its default hinge terms (those of the figure's lines),
  one flight from H per design; range x at the landing and the flight average of :math:`\beta` over
  the phase-locked window of the last ``sweeps.N_LAST`` half-turns (``beta_flight``, as the
  figure's lines; fewer whole half-turns for a wing that turns less, NaN below one);
* chordwise: the rigid model, one fall of ``sweeps.LONG_FALL`` = 6 m per design: the range from
  H is read on its prefix where it first reaches z = -H (the flight from H is that prefix:
  same release, same equations; linear between output samples 1 ms apart), the terminal
  :math:`\beta` from the phase-locked window at its end and the transient duration from that
  :math:`\beta`, as :func:`flexwing.flight.sweeps.chordwise_row` does.

Flights run at the calibration's tolerance (``calibration.RTOL`` = 1e-7; the book's sweeps use
1e-8): the bands are quantiles over draws whose ranges spread by centimetres, far above the
micrometres the tolerance moves a range.

The grids (the named choice of this module): every fourth :math:`L_r/L` of the book's spanwise grid
(``SPAN_GRID``: 0.1, 0.2, ..., 1.0) and every other :math:`W_r/W` of its chordwise grid
(``CHORD_GRID``: 0.1, ..., 1.0), ten designs per family; the figures' lines keep the full
grids. This keeps the bands inside the calibration's time budget (about 2000 flights); the band
is drawn between its grid points and a feature narrower than one band step (the range cliff of
the widest tips) is resolved by the line, not by the band.

The band at a design is the weighted 2.5 and 97.5 % quantiles (and the median) of the model's
own value over the draws that fly it (no measurement error: a band of the model, not a
predictive interval of a measurement), weights renormalised over those draws; ``flying`` is the
posterior weight that flies the design. A design that less than ``MIN_FLYING`` of the posterior
weight flies has no band (NaN).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from flexwing.base import errors, validate
from flexwing.base.cache import persistent
from flexwing.flight import metrics, release, simulate, sweeps
from flexwing.paper import designs
from flexwing.studies import calibration
from flexwing.studies.paper import CHORDWISE_GRID, SPANWISE_GRID

SPAN_GRID = SPANWISE_GRID[3::4]  # 0.1, 0.2, ..., 1.0
CHORD_GRID = CHORDWISE_GRID[1::2]  # 0.1, 0.2, ..., 1.0
LEVELS = (0.025, 0.5, 0.975)
MIN_FLYING = 0.5  # share of the posterior weight that must fly a design for it to have a band
#: The quantities each band reads, by kind of sweep.
COLUMNS = {"spanwise": ("range", "beta_flight"), "chordwise": ("range", "transient")}


def _draws(model: calibration.Model | None = None) -> pd.DataFrame:
    r"""Draw index, :math:`\theta`, H and weight of the flown posterior draws that can fly (weight >
    0): those of :func:`flexwing.studies.calibration.predictive` for the paper's model (``model``
    None), else those of ``calibration.calibrate(model=model)``, with H = H_glide + d and d the
    depth of the draw's own terminal glide line at x = 0 from its calibration flight."""
    if model is None:
        df = calibration.predictive()
    else:
        r = calibration.calibrate(model=calibration.check_model(model))
        df = r["draws"].copy()
        df["H"] = release.glide_height() - df["glide_intercept"]
        df["weight"] = np.where(df["status"] == "ok", r["weights"], 0.0)
        for n, v in zip(model.parameters, calibration.theta_of(r["u_draws"], model).T,
                        strict=True):
            df[n] = v
    df = df.assign(draw=np.arange(len(df)))
    return df[df["weight"] > 0]


def _span_one(task) -> dict:
    r"""One spanwise design under one draw: range and flight-average :math:`\beta` from the draw's
    H."""
    i, theta, H, family, ratio, _ = task
    paper = calibration.paper_for(theta)
    row = {"draw": i, "family": family, "ratio": ratio, "status": "ok", "range": math.nan,
           "beta_flight": math.nan}
    try:
        f = simulate.fly(designs.Wing(family, ratio, paper), H=H, paper=paper,
                         rtol=calibration.RTOL)
    except (errors.FlightError, ValueError) as exc:
        row["status"] = f"{type(exc).__name__}: {exc}"
        return row
    row["range"] = f.range
    row["half_turns"] = float(metrics.half_turns_turned(f.df))  # the validity rule's count
    n_avail = math.floor(metrics.half_turns_turned(f.df))
    if n_avail >= 1:
        row["beta_flight"] = float(metrics.window(f.df, min(sweeps.N_LAST, n_avail))["beta"])
    return row


def _chord_one(task) -> dict:
    r"""One chordwise design under one draw: range from H (prefix of the long fall; under another
    calibration's model its size |x|, since a plate with added mass may tumble the other way
    and glide towards -x), terminal :math:`\beta` and transient duration."""
    i, theta, H, family, ratio, model = task
    paper = calibration.paper_for(theta, model or calibration.RIGID)
    wing = designs.Wing(family, ratio, paper)
    row = {"draw": i, "family": family, "ratio": ratio, "I_star": wing.I_star, "status": "ok",
           "range": math.nan, "half_turns": math.nan, "beta": math.nan, "V": math.nan,
           "Omega": math.nan, "transient": math.nan}
    kw = {} if model is None else {"model": model.flight_model}
    try:
        g = simulate.fly(wing, H=sweeps.LONG_FALL, paper=paper, rtol=calibration.RTOL, **kw)
        x = calibration.range_at(g.df, H)
        row["range"] = x if model is None else abs(x)
        row["half_turns"] = float(metrics.half_turns_turned(calibration.from_H(g.df, H)))
        term = metrics.terminal(g.df, g.wing.W, g.wing.V_g)
        row.update(beta=float(term["beta"]), V=float(term["V"]), Omega=float(term["Omega"]),
                   transient=float(metrics.transient_duration(g.df, term["beta"])))
    except (errors.FlightError, ValueError, IndexError) as exc:
        row["status"] = f"{type(exc).__name__}: {exc}"
    return row


_ONE = {"spanwise": _span_one, "chordwise": _chord_one}
_GRIDS = {"spanwise": (designs.SPANWISE, SPAN_GRID), "chordwise": (designs.CHORDWISE, CHORD_GRID)}


def _check_kind(kind: str) -> str:
    return validate.choice("kind", kind, tuple(_ONE))


@persistent
def flights(kind: str, model: calibration.Model | None = None, stride: int = 1) -> pd.DataFrame:
    """Every design of the band grid of ``kind`` ("spanwise" or "chordwise") flown under every
    posterior draw that can fly (one row each, with the draw's ``weight``; a failed flight has
    weight 0 and its reason in ``status``). Spread over all cores
    (:func:`flexwing.studies.calibration.pmap`). ``model``: another calibration's model
    (:class:`flexwing.studies.calibration.Model`, chordwise only: a rigid plate) flown under
    that calibration's draws; None, the paper's model and the chapter's calibration.
    ``stride``: every ``stride``-th of the draws that can fly (weights renormalised), to keep
    another model's test inside its time budget."""
    kind = _check_kind(kind)
    if model is not None and kind != "chordwise":
        raise ValueError(f"model = {model.name!r} for kind = {kind!r}: another calibration's "
                         "model flies the chordwise grid only (its plates are rigid)")
    families, grid = _GRIDS[kind]
    stride = int(validate.real("stride", stride, 1, 8, why="every stride-th draw is flown"))
    draws = _draws(model).iloc[::stride]
    names = (model or calibration.RIGID).parameters
    # at ratio 1 every family of a kind is the same uniform plate: flown once, for the first
    tasks = [(int(d["draw"]), [float(d[n]) for n in names], float(d["H"]), fam, float(r), model)
             for _, d in draws.iterrows() for fam in families for r in grid
             if r < 1 or fam == families[0]]
    rows = calibration.pmap(_ONE[kind], tasks)
    rows += [dict(row, family=fam) for row in rows if row["ratio"] >= 1
             for fam in families[1:]]
    df = pd.DataFrame(rows).sort_values(["draw", "family", "ratio"], kind="stable",
                                        ignore_index=True)
    w = dict(zip(draws["draw"], draws["weight"], strict=True))
    df["weight"] = np.where(df["status"] == "ok", df["draw"].map(w), 0.0)
    return df


#: flexwing's Table 1 spanwise designs that the registry's Table 1 rows read (below 1, inside
#: the built range: ``flexwing.registry.checks.SPANWISE_TABLE1``; a test keeps the two equal).
TABLE1_SPANWISE = (0.25, 0.5, 0.75)
#: Every ``TABLE1_STRIDE``-th of the flown draws flies them (the named choice that keeps the
#: long falls inside the time budget; the bands' digits come from their own bootstrap error).
TABLE1_STRIDE = 2


def _table1_one(task) -> dict:
    r"""One spanwise Table 1 design under one draw, as :func:`flexwing.flight.sweeps.flight_row`
    summarises it, from one long fall (``sweeps.LONG_FALL``) whose prefix to z = -H is the
    flight from H (:func:`flexwing.studies.calibration.from_H`): status and half-turns of the
    flight from H, its range and hinge summaries
    (:func:`flexwing.flight.sweeps.hinge_columns`), and the terminal :math:`\beta`, V,
    :math:`\Omega` of the long fall. When the long fall fails (a hinge that
    folds below H), the flight from H is flown alone and the terminal columns are NaN with the
    reason in ``terminal_status``, as in the sweep row."""
    i, theta, H, family, ratio, _ = task
    paper = calibration.paper_for(theta)
    wing = designs.Wing(family, ratio, paper)
    row = {"draw": i, "family": family, "ratio": ratio, "status": "ok", "range": math.nan,
           "half_turns": math.nan, "deflection": math.nan, "deflection_amplitude": math.nan,
           "beta": math.nan, "V": math.nan, "Omega": math.nan, "terminal_status": "ok"}
    try:
        g = simulate.fly(wing, H=sweeps.LONG_FALL, paper=paper, rtol=calibration.RTOL)
        df = calibration.from_H(g.df, H)
        try:
            term = metrics.terminal(g.df, wing.W, wing.V_g)
            row.update(beta=float(term["beta"]), V=float(term["V"]),
                       Omega=float(term["Omega"]))
        except ValueError as exc:
            row["terminal_status"] = f"no terminal regime: {exc}"
    except errors.FlightError as exc:
        row["terminal_status"] = f"the long fall failed: {exc}"
        try:
            df = simulate.fly(wing, H=H, paper=paper, rtol=calibration.RTOL).df
        except (errors.FlightError, ValueError) as exc2:
            row["status"] = f"{type(exc2).__name__}: {exc2}"
            return row
    except ValueError as exc:
        row["status"] = f"{type(exc).__name__}: {exc}"
        return row
    row.update(range=float(df["x"].iloc[-1]), half_turns=float(metrics.half_turns_turned(df)),
               **sweeps.hinge_columns(df))
    return row


@persistent
def table1_flights(stride: int = TABLE1_STRIDE) -> pd.DataFrame:
    """flexwing's Table 1 spanwise designs (``TABLE1_SPANWISE``, both families) under every
    ``stride``-th posterior draw that can fly (``_table1_one``, one row each, with the
    draw's weight; a failed flight from H has weight 0 and its reason in ``status``). The
    chordwise Table 1 designs are on the chordwise band grid (:func:`flights`)."""
    stride = int(validate.real("stride", stride, 1, 8, why="every stride-th draw is flown"))
    draws = _draws().iloc[::stride]
    names = calibration.RIGID.parameters
    tasks = [(int(d["draw"]), [float(d[n]) for n in names], float(d["H"]), fam, float(r), None)
             for _, d in draws.iterrows() for fam in designs.SPANWISE for r in TABLE1_SPANWISE]
    df = pd.DataFrame(calibration.pmap(_table1_one, tasks))
    w = dict(zip(draws["draw"], draws["weight"], strict=True))
    df["weight"] = np.where(df["status"] == "ok", df["draw"].map(w), 0.0)
    return df


def band_of(df: pd.DataFrame, column: str, levels=LEVELS, min_flying: float = MIN_FLYING):
    """Weighted quantiles ``levels`` of ``column`` of the flown band table ``df`` (rows of
    :func:`flights`) at each (family, ratio): columns family, ratio, low, median, high, flying
    (posterior weight of the draws whose flight gives a value), n_failed and the first failure's
    reason. NaN band where the flying weight is below ``min_flying``."""
    keys = ("family", "ratio", "draw", "status", "weight", "I_star")
    if column not in df or column in keys:
        raise ValueError(f"column = {column!r} is not a value column of the band table; the "
                         f"allowed ones are {[c for c in df.columns if c not in keys]}")
    min_flying = validate.real("min_flying", min_flying, 0.0, 1.0,
                               why="a share of the posterior weight")
    levels = [validate.real("level", q, 0.0, 1.0) for q in levels]
    total = df.groupby("draw")["weight"].max().sum()  # each draw's weight once
    rows = []
    for (fam, r), g in df.groupby(["family", "ratio"], sort=True):
        ok = np.isfinite(g[column].to_numpy(float)) & (g["weight"].to_numpy(float) > 0)
        flying = float(g["weight"][ok].sum() / total) if total > 0 else 0.0
        q = ([math.nan] * len(levels) if flying < min_flying or not ok.any() else
             [float(v) for v in calibration.weighted_quantile(g[column], g["weight"], levels)])
        bad = g[g["status"] != "ok"]
        rows.append({"family": fam, "ratio": float(r), "low": q[0], "median": q[len(q) // 2],
                     "high": q[-1], "flying": flying, "n_failed": int(len(bad)),
                     "failure": str(bad["status"].iloc[0]) if len(bad) else ""})
    out = pd.DataFrame(rows)
    if "I_star" in df:
        istar = df.groupby(["family", "ratio"])["I_star"].first().reset_index()
        out = out.merge(istar, on=["family", "ratio"], how="left")
    return out


def band(kind: str, column: str) -> pd.DataFrame:
    """The 95 % band of ``column`` (``COLUMNS[kind]``) over the band grid of ``kind``."""
    kind = _check_kind(kind)
    validate.choice(f"column of the {kind} band", column, COLUMNS[kind])
    return band_of(flights(kind), column)


def bands(kind: str) -> dict:
    """{column: band} for every quantity of the figure of ``kind`` (the figures' ``band=``)."""
    return {c: band(kind, c) for c in COLUMNS[_check_kind(kind)]}


def line_inside(kind: str, column: str) -> dict:
    """Where the paper-coefficient line (the book's sweep, :mod:`flexwing.studies.paper`) lies
    against the band of ``column`` on the band grid: counts of designs with a band at which
    the line's value is inside, above and below it (a design the line does not fly or that
    has no band counts in none)."""
    from flexwing.studies import paper as paper_studies

    b = band(kind, column)
    sweep = (paper_studies.spanwise_sweep if kind == "spanwise"
             else paper_studies.chordwise_sweep)
    line = pd.concat([sweep(f) for f in _GRIDS[kind][0]], ignore_index=True)
    line = line[line["status"] == "ok"][["family", "ratio", column]]
    line = line.assign(ratio=line["ratio"].round(3))
    m = b.assign(ratio=b["ratio"].round(3)).merge(line, on=["family", "ratio"], how="inner")
    m = m[np.isfinite(m["low"]) & np.isfinite(m[column])]
    v = m[column]
    return {"inside": int(((v >= m["low"]) & (v <= m["high"])).sum()),
            "above": int((v > m["high"]).sum()), "below": int((v < m["low"]).sum()),
            "n": int(len(m))}


PREFILL = [("calibration bands spanwise", flights, ("spanwise",), True),
           ("calibration bands chordwise", flights, ("chordwise",), True),
           ("calibration bands Table 1 spanwise", table1_flights, (), True)]
