"""Phase averages and the transient detector on constructed signals with known answers."""

import math

import numpy as np
import pandas as pd
import pytest

from flexwing.flight import metrics


def constructed(betas, Omega=30.0, V=1.8, dt=1e-4):
    """A flight that tumbles at a constant rate and, in half-turn k, moves in a straight line at
    descent angle betas[k] (deg). Returns the DataFrame and the half-turn edges."""
    T = math.pi / Omega
    t = np.arange(0, T * len(betas) + dt / 2, dt)
    theta = -math.pi / 2 + Omega * t
    k = np.minimum((t // T).astype(int), len(betas) - 1)
    b = np.radians(np.asarray(betas))[k]
    step_x, step_z = V * np.cos(b) * dt, -V * np.sin(b) * dt
    x = np.concatenate([[0], np.cumsum(step_x[1:])])
    z = np.concatenate([[0], np.cumsum(step_z[1:])])
    df = pd.DataFrame({"t": t, "x": x, "z": z, "theta": theta, "speed": np.full_like(t, V)})
    return df, T


def test_half_turns_recover_constructed_angles_and_rate():
    betas = [80, 70, 60, 50, 45, 45, 45, 45]
    df, T = constructed(betas)
    ht = metrics.half_turns(df)
    # the release (t = 0) is edge-on but not a crossing: whole half-turns start at T
    assert len(ht) == len(betas) - 1
    assert ht["t0"].iloc[0] == pytest.approx(T, rel=1e-6)
    assert np.allclose(ht["Omega"], 30.0, rtol=1e-6)
    assert np.allclose(ht["V"], 1.8)
    # each whole half-turn carries its own angle (up to one time step)
    assert np.allclose(ht["beta"], betas[1:], atol=0.05)


def test_transient_detector_known_answer():
    betas = [80, 70, 60, 50.5, 49.0, 48.5, 48.5, 48.5, 48.5]
    df, T = constructed(betas)
    ht = metrics.half_turns(df)
    t_tr = metrics.transient_duration(ht, 48.5, band=2.0)
    # first half-turn within 2 deg is the one at 50.5 deg, index 3; it ends at 4 T
    assert t_tr == pytest.approx(4 * T, rel=1e-3)


def test_transient_detector_ignores_an_early_visit_to_the_band():
    betas = [80, 49, 60, 55, 48.5, 48.5, 48.5, 48.5]
    df, T = constructed(betas)
    ht = metrics.half_turns(df)
    assert metrics.transient_duration(ht, 48.5) == pytest.approx(5 * T, rel=1e-3)


def test_transient_detector_raises_when_band_not_reached():
    df, _ = constructed([80, 70, 60, 55, 54, 53])
    ht = metrics.half_turns(df)
    with pytest.raises(ValueError, match="fly longer"):
        metrics.transient_duration(ht, 40.0)


def test_terminal_needs_enough_half_turns():
    df, _ = constructed([45] * 4)
    with pytest.raises(ValueError, match="n_last"):
        metrics.terminal(df, 0.042, 1.96, n_last=6)


def test_backward_tumbling_is_handled():
    df, _ = constructed([45] * 8)
    df["theta"] = -math.pi - df["theta"]  # mirror: tumbling clockwise
    ht = metrics.half_turns(df)
    assert len(ht) == 7 and np.allclose(ht["Omega"], 30.0, rtol=1e-6)


# ------------------------------------------------------------------- phase-locked windows
def test_window_is_independent_of_the_phase_it_ends_at():
    """A periodic flight: the n-half-turn window gives the same V, beta, Omega wherever in the
    half-turn it ends (the old last-whole-half-turns average jumped here)."""
    Omega, V = 30.0, 1.8
    T = math.pi / Omega
    t = np.arange(0, 12 * T, 1e-4)
    speed = V * (1 + 0.2 * np.sin(2 * Omega * t))  # oscillates once per half-turn
    b = math.radians(45)
    df = pd.DataFrame({"t": t, "theta": -math.pi / 2 + Omega * t, "speed": speed,
                       "x": V * math.cos(b) * t + 0.01 * np.sin(2 * Omega * t),
                       "z": -V * math.sin(b) * t})
    vals = [metrics.window(df, 4, t_end=te) for te in np.linspace(8 * T, 9 * T, 7)]
    for key, want in (("V", V), ("beta", 45.0), ("Omega", Omega)):
        got = np.array([v[key] for v in vals])
        assert np.allclose(got, want, rtol=2e-3), key


def test_continuous_transient_interpolates_within_a_half_turn():
    """beta jumps from 55 to 48.5 deg at 4 T: the one-half-turn sliding window enters the
    2-deg band at the fraction s of the next half-turn where the blended chord is 50.5 deg."""
    from scipy.optimize import brentq

    betas = [80, 49, 60, 55, 48.5, 48.5, 48.5, 48.5]
    df, T = constructed(betas)

    def blend(s):
        b3, b4 = math.radians(55), math.radians(48.5)
        dx = (1 - s) * math.cos(b3) + s * math.cos(b4)
        dz = (1 - s) * math.sin(b3) + s * math.sin(b4)
        return math.degrees(math.atan2(dz, dx)) - 50.5

    s = brentq(blend, 0, 1)
    t_tr = metrics.transient_duration(df, 48.5)
    assert t_tr == pytest.approx(4 * T + s * T, abs=2e-4)
    # the half-turn table gives the quantised answer (resolution pi / Omega)
    assert metrics.transient_duration(metrics.half_turns(df), 48.5) == pytest.approx(5 * T,
                                                                                     rel=1e-3)


def test_terminal_values_are_continuous_over_a_fine_sweep():
    """thick_edges over W_r/W = 0.10 ... 0.30 in steps of 0.005 (41 designs): no jump between
    neighbouring designs larger than JUMP times the median neighbouring difference. The old
    flight average (last four whole half-turns before landing from H) jumps by ~350 times the
    median there (V from 1.975 to 1.861 m/s between 0.155 and 0.16): the test would catch it."""
    from flexwing.flight import sweeps

    JUMP = 3.0
    ratios = np.round(np.arange(0.10, 0.3001, 0.005), 4)
    df = sweeps.sweep("thick_edges", ratios, processes=1)
    assert (df["terminal_status"] == "ok").all()
    for key in ("V", "beta", "Omega"):
        d = np.abs(np.diff(df[key].to_numpy()))
        assert d.max() <= JUMP * np.median(d), (key, d.max(), np.median(d))
    # the old definition on the same designs, to show the criterion can fail
    from flexwing.flight import simulate
    from flexwing.paper import designs

    old = []
    for r in ratios:
        ht = metrics.half_turns(simulate.fly(designs.thick_edges(r)).df)
        old.append(ht["V"].iloc[-4:].mean())
    d = np.abs(np.diff(old))
    assert d.max() > JUMP * np.median(d)
