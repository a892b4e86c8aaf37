"""Phase averages and the transient detector on constructed signals with known answers."""

import math

import numpy as np
import pandas as pd
import pytest

from flexwing import metrics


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
