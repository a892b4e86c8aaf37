r"""Flight metrics, as the paper defines them, from a flight's DataFrame.

Phase. The wing is edge-on (chord vertical) whenever :math:`\theta = -90^\circ + k 180^\circ`; its
phase is :math:`\phi(t) = \pm (\theta(t) + 90^\circ) / 180^\circ` (sign: the sense of tumbling), so
:math:`\phi` grows by one per half-turn. A symmetric plate repeats its motion every half-turn, so
averages over whole half-turns do not see the oscillation inside one turn.

Half-turns (``half_turns``, for tables and figures). For half-turn k, between consecutive
edge-on instants :math:`t_k` and :math:`t_{k+1}`:

.. math::

    \beta_k &= \arctan\left(-\frac{z_{k+1} - z_k}{x_{k+1} - x_k}\right)
        \qquad \text{descent angle} \\
    V_k &= \text{mean of } \lvert\mathbf{v}\rvert \text{ over the half-turn}
        \qquad \text{translational speed} \\
    \Omega_k &= \pi / (t_{k+1} - t_k) \qquad \text{tumbling rate}

Phase-locked windows (``window``, the terminal values). A window of N half-turns ending at
time :math:`t_e` starts at the instant :math:`t_a` where the phase is :math:`\phi(t_e) - N`
(interpolated between samples), so it spans exactly N half-turns whatever the phase at :math:`t_e`.
Over it:

.. math::

    \beta = \arctan\left(-\frac{z(t_e) - z(t_a)}{\lvert x(t_e) - x(t_a)\rvert}\right), \quad
    V = \frac{1}{t_e - t_a} \int_{t_a}^{t_e} \lvert\mathbf{v}\rvert \, dt, \quad
    \Omega = \frac{N \pi}{t_e - t_a}

Terminal values (``terminal``) use the window of ``n_last`` half-turns ending at the end of a
flight long enough to be periodic (a long fall, the terminal regime). The end of a flight, its
landing, moves continuously with the design, and so does the window: neighbouring designs give
neighbouring values. (Averaging the last n whole edge-on-to-edge-on half-turns instead makes
the window jump by one half-turn whenever one more edge-on instant fits before the landing,
which made V and :math:`\beta` jump between neighbouring designs; the tests show the difference.)
The Strouhal number follows the supplement, :math:`\operatorname{St} = \Omega W / (2 \pi V_g)`. The
terminal glide line passes through the window's mean position with slope :math:`-\tan(\beta)`.

Transient duration (main text, "Chordwise-heterogeneous wings"): the time needed to reach a
phase-averaged descent angle within 2° of the terminal one. flexwing slides a one-half-turn
phase-locked window along the flight, :math:`\beta_1(t) = \beta` of the half-turn *ending at t*, and
takes the last time :math:`\beta_1` enters the band and stays in it, interpolated between output
samples: its resolution is the output step, not the half-turn (given the half-turn table instead,
the answer is quantised to whole half-turns, :math:`\pi / \Omega \sim 0.1` s, and says so).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

HALF_TURN_COLUMNS = ["t0", "t1", "beta", "V", "Omega", "x0", "z0", "x1", "z1"]


def phase(df: pd.DataFrame) -> np.ndarray:
    r""":math:`\phi(t)`: :math:`\pm (\theta + 90^\circ)/180^\circ`, increasing by one per half-turn
    (either sense)."""
    th = df["theta"].to_numpy()
    direction = 1.0 if th[-1] >= th[0] else -1.0
    return direction * (th + math.pi / 2) / math.pi


def half_turns(df: pd.DataFrame) -> pd.DataFrame:
    """Phase averages over whole half-turns (one row per half-turn)."""
    t = df["t"].to_numpy()
    if len(t) < 3:
        return pd.DataFrame(columns=HALF_TURN_COLUMNS)
    phase_ = phase(df)  # integer at edge-on instants
    k = np.floor(phase_ + 1e-12)
    idx = np.nonzero(np.diff(k) != 0)[0]
    x, z, sp = df["x"].to_numpy(), df["z"].to_numpy(), df["speed"].to_numpy()
    times, xs, zs = [], [], []
    for i in idx:
        target = max(k[i], k[i + 1])
        f = (target - phase_[i]) / (phase_[i + 1] - phase_[i])
        times.append(t[i] + f * (t[i + 1] - t[i]))
        xs.append(x[i] + f * (x[i + 1] - x[i]))
        zs.append(z[i] + f * (z[i + 1] - z[i]))
    rows = []
    for j in range(len(times) - 1):
        t0, t1 = times[j], times[j + 1]
        if t1 <= t0:
            continue
        inside = (t >= t0) & (t <= t1)
        dx, dz = xs[j + 1] - xs[j], zs[j + 1] - zs[j]
        rows.append({
            "t0": t0, "t1": t1, "beta": math.degrees(math.atan2(-dz, abs(dx))),
            "V": float(np.trapezoid(sp[inside], t[inside]) / (t[inside][-1] - t[inside][0]))
            if inside.sum() > 1 else float("nan"),
            "Omega": math.pi / (t1 - t0), "x0": xs[j], "z0": zs[j], "x1": xs[j + 1],
            "z1": zs[j + 1],
        })
    return pd.DataFrame(rows, columns=HALF_TURN_COLUMNS)


def _cumulative(t, f):
    """Cumulative trapezoid integral of f over t, starting at 0."""
    return np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(t))])


def _time_at_phase(t, ph, target):
    """Times at which the (running-maximum) phase reaches ``target`` (linear interpolation)."""
    mono = np.maximum.accumulate(ph)
    # strictly increasing copy for interpolation: drop plateaus of the running maximum
    keep = np.concatenate([[True], np.diff(mono) > 0])
    return np.interp(target, mono[keep], t[keep], left=np.nan, right=np.nan)


def half_turns_turned(df: pd.DataFrame) -> float:
    """How many half-turns (a real number) the wing has turned through by the end of the flight,
    counted from its lowest phase (the phase-locked windows need a whole number of them)."""
    ph = phase(df)
    return float(ph[-1] - np.min(ph))


def _last_time_at_phase(t, ph, target):
    """The last time at which the phase passes ``target`` on its way up (linear interpolation
    on the running minimum taken from the end, so an early backward swing does not matter)."""
    low = np.minimum.accumulate(ph[::-1])[::-1]  # min of the phase over [t_i, end]: rising
    keep = np.concatenate([np.diff(low) > 0, [True]])
    return np.interp(target, low[keep], t[keep], left=np.nan, right=np.nan)


def window(df: pd.DataFrame, n: float, t_end: float | None = None) -> dict:
    r"""Phase-locked averages over exactly ``n`` half-turns ending at ``t_end`` (default: the
    end of the flight): :math:`\beta` (deg), V (m/s), :math:`\Omega` (rad/s), the window's start and
    end times and its mean position :math:`(x_{\text{mean}}, z_{\text{mean}})`. Raises ValueError
    when the flight has not turned through ``n`` half-turns before ``t_end``."""
    return _window(_series(df), n, t_end)


def _series(df: pd.DataFrame) -> dict:
    """The arrays :func:`window` reads, computed once for several windows of one flight."""
    t = df["t"].to_numpy()
    x, z, sp = df["x"].to_numpy(), df["z"].to_numpy(), df["speed"].to_numpy()
    return {"t": t, "ph": phase(df), "x": x, "z": z, "S": _cumulative(t, sp),
            "Sx": _cumulative(t, x), "Sz": _cumulative(t, z)}


def _window(a: dict, n: float, t_end: float | None) -> dict:
    t, ph = a["t"], a["ph"]
    t_end = float(t[-1]) if t_end is None else float(t_end)
    ph_end = float(np.interp(t_end, t, ph))
    upto = t <= t_end
    t_a = float(_last_time_at_phase(t[upto], ph[upto], ph_end - n))
    if not math.isfinite(t_a) or t_a >= t_end:
        turned = ph_end - float(np.min(ph[t <= t_end]))
        raise ValueError(f"the flight has turned through {turned:.2f} half-turns before t = "
                         f"{t_end:.4g} s; a window of n_last = {n} whole half-turns needs more "
                         "(fly longer)")
    x, z = a["x"], a["z"]
    xa, za = np.interp(t_a, t, x), np.interp(t_a, t, z)
    xe, ze = np.interp(t_end, t, x), np.interp(t_end, t, z)
    span = t_end - t_a

    def mean(C):
        return float((np.interp(t_end, t, C) - np.interp(t_a, t, C)) / span)

    return {"beta": math.degrees(math.atan2(-(ze - za), abs(xe - xa))), "V": mean(a["S"]),
            "Omega": n * math.pi / span, "t0": t_a, "t1": t_end, "x_mean": mean(a["Sx"]),
            "z_mean": mean(a["Sz"])}


def terminal(df: pd.DataFrame, W: float, V_g: float, n_last: int = 6) -> dict:
    r"""Terminal :math:`\beta` (deg), V (m/s), :math:`\Omega` (rad/s), St over the phase-locked
    window of the last ``n_last`` half-turns of the flight (see the module docstring);
    ``beta_spread`` is the range of the one-half-turn descent angles inside the window (how periodic
    it is) and ``glide_intercept`` the depth at x = 0 of the terminal glide line (whichever way the
    wing glides: it uses |x|)."""
    a = _series(df)
    w = _window(a, n_last, None)
    ends = np.linspace(w["t1"] - (n_last - 1) * (w["t1"] - w["t0"]) / n_last, w["t1"], n_last)
    betas = [_window(a, 1, te)["beta"] for te in ends]
    return {
        "beta": w["beta"],
        "V": w["V"],
        "Omega": w["Omega"],
        "St": w["Omega"] * W / (2 * math.pi * V_g),
        "beta_spread": float(max(betas) - min(betas)),
        "glide_intercept": float(w["z_mean"]
                                 + abs(w["x_mean"]) * math.tan(math.radians(w["beta"]))),
    }


def sliding_beta(df: pd.DataFrame, window: float = 1) -> pd.DataFrame:
    r""":math:`\beta_n(t)`: the descent angle over the ``window`` half-turns ending at each sample t
    (deg; n = 1 by default); NaN before the wing has turned through that many."""
    t, ph = df["t"].to_numpy(), phase(df)
    t_a = _time_at_phase(t, ph, ph - float(window))
    x, z = df["x"].to_numpy(), df["z"].to_numpy()
    ok = np.isfinite(t_a) & (t_a < t)
    xa = np.interp(np.where(ok, t_a, t[0]), t, x)
    za = np.interp(np.where(ok, t_a, t[0]), t, z)
    beta = np.degrees(np.arctan2(-(z - za), np.abs(x - xa)))
    return pd.DataFrame({"t": t, "beta": np.where(ok, beta, np.nan)})


def transient_duration(data: pd.DataFrame, beta_terminal: float, band: float = 2.0, *,
                       window: float = 1, entry: str = "last") -> float:
    r"""Time from which the phase-averaged descent angle stays within ``band`` deg of
    ``beta_terminal`` (``entry`` "last", flexwing's reading), or at which it first enters the
    band (``entry`` "first"); the phase average runs over ``window`` half-turns (a flight's
    DataFrame only).

    ``data`` is a flight's DataFrame (column ``theta``): the one-half-turn sliding window
    :func:`sliding_beta` is used and the entry into the band is interpolated between samples
    (resolution: the output step). Given the half-turn table of :func:`half_turns` instead,
    the answer is the end of the first whole half-turn after which every later one stays in
    the band (resolution: one half-turn, :math:`\pi / \Omega`). Raises ValueError if the band is
    never reached, never NaN."""
    if entry not in ("last", "first"):
        raise ValueError(f"entry = {entry!r}; the allowed values are 'last', 'first'")
    if not math.isfinite(beta_terminal):
        raise ValueError("no terminal descent angle (the flight does not settle): no transient")
    if "theta" in data:
        sb = sliding_beta(data, window)
        t, dev = sb["t"].to_numpy(), np.abs(sb["beta"].to_numpy() - beta_terminal) - band
        valid = np.isfinite(dev)
        if not valid.any():
            raise ValueError("no whole half-turn in this flight: no transient duration")
        if entry == "first":
            inside = np.nonzero(valid & (dev <= 0))[0]
            if inside.size == 0:
                raise ValueError(f"the descent angle never enters the {band} deg band around "
                                 f"{beta_terminal:.2f} deg")
            j = inside[0]
            if j == 0 or not valid[j - 1]:
                return float(t[j])
            f = dev[j - 1] / (dev[j - 1] - dev[j])
            return float(t[j - 1] + f * (t[j] - t[j - 1]))
        if dev[-1] > 0:
            raise ValueError(f"the last half-turn is {sb['beta'].iloc[-1]:.2f} deg, outside the "
                             f"{band} deg band around {beta_terminal:.2f} deg: fly longer")
        outside = np.nonzero(~valid | (dev > 0))[0]
        if outside.size == 0:
            return float(t[0])
        i = outside[-1]  # last sample outside the band; i + 1 is inside for good
        f = dev[i] / (dev[i] - dev[i + 1]) if valid[i] else 1.0
        return float(t[i] + f * (t[i + 1] - t[i]))
    ht = data
    if len(ht) == 0:
        raise ValueError("no whole half-turn in this flight: no transient duration")
    inside = np.abs(ht["beta"].to_numpy() - beta_terminal) <= band
    if not inside[-1]:
        raise ValueError(f"the last half-turn is {ht['beta'].iloc[-1]:.2f} deg, outside the "
                         f"{band} deg band around {beta_terminal:.2f} deg: fly longer")
    outside = np.nonzero(~inside)[0]
    first_in = 0 if outside.size == 0 else outside[-1] + 1
    return float(ht["t1"].iloc[first_in])


def horizontal_deflection(df: pd.DataFrame, t_from: float = 0.0) -> pd.DataFrame:
    r"""Pane deflection in the lab at the instants the middle of the wing is horizontal.

    At :math:`\theta = k \pi` the wing's normal :math:`\hat z` points up (k even) or down (k odd); a
    pane raised by :math:`\gamma` in the wing's frame is raised by :math:`\gamma \cos(\theta)` in
    the lab. Returns one row per horizontal instant after ``t_from`` with the lab deflection angle
    in degrees (> 0: the moving panes are above the hinge, a cup shape for tips and a cap shape
    inverted for a flexible middle, see the spanwise chapter).
    """
    if "gamma" not in df:
        raise ValueError("this flight has no hinge (column 'gamma'): no deflection to measure")
    t, th, ga = df["t"].to_numpy(), df["theta"].to_numpy(), df["gamma"].to_numpy()
    k = np.floor(th / math.pi + 1e-12)
    idx = np.nonzero(np.diff(k) != 0)[0]
    rows = []
    for i in idx:
        target = max(k[i], k[i + 1]) * math.pi
        f = (target - th[i]) / (th[i + 1] - th[i])
        ti = t[i] + f * (t[i + 1] - t[i])
        if ti < t_from:
            continue
        gi = ga[i] + f * (ga[i + 1] - ga[i])
        rows.append({"t": ti, "lab_deflection": math.degrees(gi * math.cos(target))})
    return pd.DataFrame(rows, columns=["t", "lab_deflection"])


def horizontal_accelerations(df: pd.DataFrame, g: float, from_fraction: float = 0.5) -> np.ndarray:
    r"""The vertical acceleration :math:`a_z / g` (upward positive: the fall decelerating) at the
    instants the wing is horizontal (:math:`\theta = k \pi`, interpolated between samples), over the
    part of the flight after ``from_fraction`` of its duration (steady tumbling, for a long fall).
    ValueError when that part holds fewer than 4 such instants."""
    t, th, az = df["t"].to_numpy(), df["theta"].to_numpy(), df["az"].to_numpy()
    k = np.floor(th / math.pi + 1e-12)
    out = []
    for i in np.nonzero(np.diff(k) != 0)[0]:
        if t[i] < from_fraction * t[-1]:
            continue
        target = max(k[i], k[i + 1]) * math.pi
        f = (target - th[i]) / (th[i + 1] - th[i])
        out.append((az[i] + f * (az[i + 1] - az[i])) / g)
    if len(out) < 4:
        raise ValueError(f"the flight has {len(out)} horizontal instants after {from_fraction:g} "
                         "of its duration; steady tumbling needs at least 4")
    return np.asarray(out)
