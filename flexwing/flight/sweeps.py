"""Many designs at once, spread over the machine's cores.

``sweep`` flies one family over a list of ratios and returns one row per design. Each flight is
independent and deterministic, so the rows are identical to flying the designs one at a time
(``processes=1``); the test suite checks this.

Where the flights run. By default, a process pool over all the machine's cores
(``processes=None``); ``processes=1`` flies them in this process. Any
``concurrent.futures.Executor`` can be passed instead (``executor=...``): the tasks are
submitted to it one per design and the rows come back in order. A cluster's executor works the
same way, for instance a ``dask.distributed`` client's ``client.get_executor()`` (see README).

A flight that leaves the model's physical range
(for instance a hinge that folds under centrifugal load) is not dropped silently: its row has
``status`` set to the error message and no range.
"""

from __future__ import annotations

import math
import os
from concurrent.futures import Executor, ProcessPoolExecutor

import numpy as np
import pandas as pd

from flexwing import models
from flexwing.base import errors
from flexwing.flight import metrics, release, simulate
from flexwing.paper import designs

LONG_FALL = 6.0  # m: the long fall whose end gives the terminal regime (as studies.LONG_FALL)
N_LAST = 4  # half-turns of the flight averages (the phase-locked window ending at the landing)


def _terminal_columns(wing, kwargs: dict) -> dict:
    r""":math:`\beta`, V, :math:`\Omega` from the terminal regime: the phase-locked window at the
    end of a long fall of the same design and model (NaN, with the reason, when that fall fails)."""
    try:
        g = simulate.fly(wing, **dict(kwargs, H=LONG_FALL))
        term = metrics.terminal(g.df, wing.W, wing.V_g)
    except (errors.FlightError, ValueError) as exc:
        return {"beta": math.nan, "V": math.nan, "Omega": math.nan,
                "terminal_status": f"no terminal regime within a {LONG_FALL:g} m fall: {exc}"}
    return {"beta": term["beta"], "V": term["V"], "Omega": term["Omega"],
            "terminal_status": "ok"}


def flight_row(family: str, ratio: float, kwargs: dict | None = None) -> dict:
    r"""Fly one design and summarise it (one sweep row): range, duration and peak tumbling rate
    of the flight from H; terminal :math:`\beta`, V, :math:`\Omega` from the terminal regime of a
    long fall (``terminal_status`` says why they are NaN when that fall fails); and the flight
    averages :math:`\beta`, :math:`V`, :math:`\Omega` (``beta_flight``, ``V_flight``,
    ``Omega_flight``) over the phase-locked window of the last ``N_LAST`` half-turns before the
    landing from H (continuous in the design, but not terminal)."""
    kwargs = dict(kwargs or {})
    wing = designs.Wing(family, ratio)
    row = {"family": family, "ratio": ratio, "I_star": wing.I_star, "Cy": wing.Cy}
    try:
        f = simulate.fly(wing, **kwargs)
    except errors.FlightError as exc:
        row.update(status=str(exc), range=math.nan, beta=math.nan, V=math.nan,
                   Omega=math.nan, beta_flight=math.nan, V_flight=math.nan,
                   Omega_flight=math.nan, Omega_peak=math.nan, deflection=math.nan,
                   deflection_amplitude=math.nan, transient=math.nan, half_turns=math.nan,
                   terminal_status="the flight from H failed")
        return row
    df = f.df
    # flight averages: the phase-locked window of the last N_LAST half-turns from H (fewer,
    # but whole ones, for a wing that turns less; NaN for one that never turns half a turn)
    n_avail = math.floor(metrics.half_turns_turned(df))
    if n_avail >= 1:
        fw = metrics.window(df, min(N_LAST, n_avail))
        avg = {"beta_flight": fw["beta"], "V_flight": fw["V"], "Omega_flight": fw["Omega"]}
    else:
        avg = {"beta_flight": math.nan, "V_flight": math.nan, "Omega_flight": math.nan}
    row.update(status="ok", range=f.range, duration=f.duration, **_terminal_columns(wing, kwargs),
               **avg, Omega_peak=float(np.abs(df["thetadot"]).max()),
               half_turns=float(metrics.half_turns_turned(df)))
    row.update(hinge_columns(df))
    return row


def hinge_columns(df: pd.DataFrame) -> dict:
    r"""The hinge's two summaries over the second half of a flight (from H): ``deflection``, the
    mean lab deflection (deg) at the instants the wing is horizontal
    (:func:`flexwing.flight.metrics.horizontal_deflection`), and ``deflection_amplitude``, the
    largest :math:`|\gamma|` (deg); both 0 for a wing without a hinge."""
    if "gamma" not in df:
        return {"deflection": 0.0, "deflection_amplitude": 0.0}
    late = df["t"] >= df["t"].iloc[-1] / 2
    hd = metrics.horizontal_deflection(df, t_from=float(df["t"].iloc[-1]) / 2)
    return {"deflection": float(hd["lab_deflection"].mean()) if len(hd) else math.nan,
            "deflection_amplitude": float(np.degrees(np.abs(df["gamma"][late]).max()))}


def chordwise_row(family: str, ratio: float, kwargs: dict | None = None) -> dict:
    """Range from H, terminal descent angle and transient duration of one design (rigid
    model), the quantities of the chordwise figures."""
    kwargs = dict(kwargs or {})
    long_fall = kwargs.pop("long_fall", LONG_FALL)
    wing = designs.Wing(family, ratio)
    row = {"family": family, "ratio": ratio, "I_star": wing.I_star}
    f = simulate.fly(wing, **kwargs)
    g = simulate.fly(wing, **dict(kwargs, H=long_fall))
    row["range"] = f.range
    try:
        term = metrics.terminal(g.df, wing.W, wing.V_g)
        row.update(status="ok", beta=term["beta"], V=term["V"], Omega=term["Omega"],
                   transient=metrics.transient_duration(g.df, term["beta"]))
    except ValueError as exc:  # no steady tumbling within the long fall
        row.update(status=f"does not settle into tumbling within {long_fall} m: {exc}",
                   beta=math.nan, V=math.nan, Omega=math.nan, transient=math.nan)
    return row


def map_row(lam: float, wr: float, kwargs: dict | None = None) -> dict:
    r"""Range of a tip-flexible wing whose rigid middle carries its extra sheets in a
    mid-chord strip of width :math:`W_r` (the design map)."""
    I = designs.tips_with_thick_middle_I(lam, wr)
    wing = designs.flexible_tips(lam) if lam < 1 else designs.thick_middle(wr)
    row = {"L_r/L": lam, "W_r/W": wr, "I_star": I / (wing.paper.materials.rho * wing.L
                                                      * wing.W**4)}
    try:
        f = simulate.fly(wing, I=I, **dict(kwargs or {}))
        row.update(status="ok", range=f.range)
    except errors.FlightError as exc:
        row.update(status=str(exc), range=math.nan)
    return row


ROW_FUNCTIONS = {"flight": flight_row, "chordwise": chordwise_row, "map": map_row}


def _run(task):
    kind, a, b, kwargs = task
    return ROW_FUNCTIONS[kind](a, b, kwargs)


def _prepare() -> None:
    """Load the compiled models and the release height once in this process, so that worker
    processes forked from it start with both (a no-op after the first call)."""
    models.warm_up()
    release.release_height()


def run_tasks(tasks, processes: int | None = None, progress=None,
              executor: Executor | None = None) -> pd.DataFrame:
    """Run (kind, arg1, arg2, kwargs) tasks, in order, on ``executor`` if one is given, else
    over ``processes`` worker processes (default: the number of cores; 1: in this process)."""
    tasks = list(tasks)
    if executor is not None and not callable(getattr(executor, "submit", None)):
        raise ValueError(f"executor = {executor!r} is not a concurrent.futures.Executor "
                         "(an object with submit(fn, *args) returning futures)")
    if processes is None:
        processes = os.cpu_count() or 1
    if not (isinstance(processes, int) and processes >= 1):
        raise ValueError(f"processes = {processes!r} is outside the allowed range >= 1")
    rows = []

    def collect(results):
        for i, row in enumerate(results):
            rows.append(row)
            if progress:
                progress(i + 1, len(tasks))

    if executor is not None:
        futures = [executor.submit(_run, task) for task in tasks]
        collect(f.result() for f in futures)
    elif processes == 1 or len(tasks) <= 1:
        collect(_run(task) for task in tasks)
    else:
        _prepare()
        with ProcessPoolExecutor(max_workers=min(processes, len(tasks))) as pool:
            futures = [pool.submit(_run, task) for task in tasks]
            collect(f.result() for f in futures)
    return pd.DataFrame(rows)


def sweep(family: str, ratios, *, processes: int | None = None, progress=None,
          kind: str = "flight", executor: Executor | None = None,
          **fly_kwargs) -> pd.DataFrame:
    """Fly ``family`` at every ratio; ``processes`` defaults to the number of cores, and
    ``executor`` (any concurrent.futures.Executor) replaces the process pool when given.

    ``kind`` is "flight" (one flight from H per design, any model) or "chordwise" (adds a long
    fall for the terminal angle and the transient). ``progress`` is called with (done, total)
    after each design (the command line uses it).
    """
    if family not in designs.FAMILIES:
        raise ValueError(f"family = {family!r} is not one of {designs.FAMILIES}")
    if kind not in ("flight", "chordwise"):
        raise ValueError(f"kind = {kind!r}; the allowed values are 'flight', 'chordwise'")
    ratios = [float(r) for r in ratios]
    for r in ratios:
        designs.check_in_range("ratio (L_r/L or W_r/W)", r, 0.0, 1.0)
    return run_tasks([(kind, family, r, fly_kwargs) for r in ratios], processes, progress,
                     executor)


def design_map(lams, wrs, *, processes: int | None = None, progress=None,
               executor: Executor | None = None, **fly_kwargs) -> pd.DataFrame:
    r"""Range over a grid of :math:`(L_r/L, W_r/W)` for tip-flexible wings with a thick middle
    (``processes`` and ``executor`` as in :func:`sweep`)."""
    tasks = [("map", float(a), float(b), fly_kwargs) for a in lams for b in wrs]
    return run_tasks(tasks, processes, progress, executor)
