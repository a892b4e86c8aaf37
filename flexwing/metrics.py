"""Flight metrics, as the paper defines them, from a flight's DataFrame.

Half-turns. The wing is edge-on (chord vertical) whenever theta = -90 deg + k 180 deg. Between two
consecutive edge-on instants the wing has turned by exactly half a revolution; phase averages
are taken over such whole half-turns, so that the periodic oscillation inside one turn does not
bias them. For half-turn k (from t_k to t_{k+1})::

    beta_k  = atan(-(z_{k+1} - z_k) / (x_{k+1} - x_k))      descent angle
    V_k     = mean |v| over the half-turn                     translational speed
    Omega_k = pi / (t_{k+1} - t_k)                            tumbling rate

Terminal values are the mean over the last ``n_last`` half-turns of a flight long enough to be
periodic. The Strouhal number follows the supplement, St = Omega W / (2 pi V_g).

Transient duration (main text, "Chordwise-heterogeneous wings"): the time needed to reach a
phase-averaged descent angle within 2 deg of the terminal one. flexwing takes the end of the
first half-turn from which every later half-turn stays within the band.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd


def half_turns(df: pd.DataFrame) -> pd.DataFrame:
    """Phase averages over whole half-turns (one row per half-turn)."""
    t, th = df["t"].to_numpy(), df["theta"].to_numpy()
    if len(t) < 3:
        return pd.DataFrame(columns=["t0", "t1", "beta", "V", "Omega", "x0", "z0", "x1", "z1"])
    direction = 1.0 if th[-1] >= th[0] else -1.0
    phase = direction * (th + math.pi / 2) / math.pi  # integer at edge-on instants
    k = np.floor(phase + 1e-12)
    idx = np.nonzero(np.diff(k) != 0)[0]
    x, z, sp = df["x"].to_numpy(), df["z"].to_numpy(), df["speed"].to_numpy()
    times, xs, zs = [], [], []
    for i in idx:
        target = max(k[i], k[i + 1])
        f = (target - phase[i]) / (phase[i + 1] - phase[i])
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
    return pd.DataFrame(rows)


def terminal(df: pd.DataFrame, W: float, V_g: float, n_last: int = 6) -> dict:
    """Terminal beta (deg), V (m/s), Omega (rad/s), St from the last ``n_last`` half-turns."""
    ht = half_turns(df)
    if len(ht) < n_last:
        raise ValueError(f"the flight has {len(ht)} whole half-turns; terminal values need at "
                         f"least n_last = {n_last} (fly longer)")
    last = ht.iloc[-n_last:]
    Omega = float(last["Omega"].mean())
    return {
        "beta": float(last["beta"].mean()),
        "V": float(last["V"].mean()),
        "Omega": Omega,
        "St": Omega * W / (2 * math.pi * V_g),
        "beta_spread": float(last["beta"].max() - last["beta"].min()),
        "glide_intercept": float(last["z1"].iloc[-1] + last["x1"].iloc[-1]
                                 * math.tan(math.radians(last["beta"].mean()))),
    }


def transient_duration(ht: pd.DataFrame, beta_terminal: float, band: float = 2.0) -> float:
    """End time of the first half-turn after which every phase-averaged beta stays within
    ``band`` degrees of ``beta_terminal``. NaN-free: raises if the band is never reached."""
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
    """Pane deflection in the lab at the instants the middle of the wing is horizontal.

    At theta = k pi the wing's normal z_hat points up (k even) or down (k odd); a pane raised by
    gamma in the wing's frame is raised by gamma cos(theta) in the lab. Returns one row per
    horizontal instant after ``t_from`` with the lab deflection angle in degrees (> 0: the
    moving panes are above the hinge, a cup shape for tips and a cap shape inverted for a
    flexible middle, see the spanwise chapter).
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
