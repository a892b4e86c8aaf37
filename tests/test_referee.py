"""A referee's questions: buckling onset of the base wings, the hinge as flown, the
3.60 candidate and the two readings of the quoted descent angles."""

import math

import pytest

from flexwing import studies
from flexwing.derive import scaling
from flexwing.flight import release
from flexwing.models import stiffness
from flexwing.paper import designs
from flexwing.paper.constants import PAPER


def test_divergence_ratio_brackets_the_fold():
    """Below the returned L_r/L the base's buckling number exceeds its own threshold, above it
    it does not; it falls with the tumbling rate, and tips never fold at the measured rates."""
    nb = scaling.buckling_number()
    lam = studies.paper.divergence_ratio("flexible_base")
    for r, folds in ((lam - 0.01, True), (lam + 0.01, False)):
        w = designs.flexible_base(r)
        excess = (scaling.evaluate(nb, Omega=PAPER.scaling.Omega_max, ell=w.L_hat)
                  - scaling.divergence_threshold("flexible_base", r))
        assert (excess > 0) is folds
    assert studies.paper.divergence_ratio("flexible_base", 25.0) < lam
    assert studies.paper.divergence_ratio("flexible_base", None, 2) < lam
    assert studies.paper.divergence_ratio("flexible_tips") == 0.0


def test_flight_hinge_of_a_base_pane_carries_its_rigid_ends():
    """A lone sheet has one damping ratio at every length; the base pane as flown is heavier:
    lower frequency and smaller damping ratio, falling with L_r/L."""
    lone = [stiffness.part_table([designs.flexible_tips(r)])[0]["damping ratio"]
            for r in (0.1, 0.5, 0.9)]
    assert max(lone) - min(lone) < 1e-12
    rows = {r: stiffness.flight_hinge(designs.flexible_base(r)) for r in (0.25, 0.5, 0.75)}
    assert rows[0.25]["damping ratio"] > rows[0.5]["damping ratio"] > rows[0.75]["damping ratio"]
    w = designs.flexible_base(0.5)
    assert rows[0.5]["f_hinge (Hz)"] < stiffness.hinge_frequency(w.L_hat)
    # tips as flown: the same lone sheet at the flight's density (measured mass)
    t = designs.flexible_tips(0.5)
    ratio = stiffness.flight_hinge(t)["f_hinge (Hz)"] / stiffness.hinge_frequency(t.L_hat)
    assert ratio == pytest.approx(math.sqrt(PAPER.materials.rho_s / t.rho_eff), rel=1e-12)
    with pytest.raises(ValueError, match="no hinge"):
        stiffness.flight_hinge(designs.control())


def test_I_star_candidate_other_axis():
    """m L^2 / 12 / (rho L W^4) for the control; it varies across spanwise wings and not at all
    across chordwise ones."""
    c = studies.paper.I_star_candidate()
    pl, rho = PAPER.planform, PAPER.materials.rho
    assert c["candidate"] == pytest.approx(pl.m * pl.L**2 / 12 / (rho * pl.L * pl.W**4))
    m_needed = c["m_needed_g"] * 1e-3
    assert m_needed * pl.L**2 / 12 / (rho * pl.L * pl.W**4) == pytest.approx(c["tabulated"])
    assert c["within_stated_mass"] == (abs(c["m_needed_g"] - 1.3) <= 0.05)
    assert c["chordwise_spread"] == pytest.approx(1.0)
    assert c["spanwise_spread"] > 2


def test_release_angle_readings_are_consistent():
    """Reading A flies the control from H_glide + d, reading B from H_glide; the implied
    release-to-landing angles follow from the flights' own ranges."""
    r = studies.paper.release_angle_readings()
    assert r["H_A"] == pytest.approx(release.release_height())
    assert math.tan(math.radians(r["release_to_landing_B"])) == pytest.approx(
        r["H_glide"] / r["range_B"])
    assert r["range_B"] < r["range_A"]
    assert r["miss_A"] == pytest.approx(r["glide_A"] - r["beta_quoted"])


def test_sweep_summaries_on_a_synthetic_sweep(monkeypatch):
    """range_cliff, upward_base_deflection and transient_summary read what their sweeps show."""
    import types

    import pandas as pd

    span = pd.DataFrame({"ratio": [0.1, 0.2, 0.3, 1.0], "status": ["ok"] * 4,
                         "range": [0.1, 0.6, 0.7, 0.8], "deflection": [-1.0, 2.0, 5.0, 0.0]})
    monkeypatch.setattr(studies.paper, "spanwise_sweep", lambda fam, *a: span)
    c = studies.paper.range_cliff("flexible_tips")
    assert (c["ratio_lo"], c["ratio_hi"]) == (0.1, 0.2)
    up = studies.paper.upward_base_deflection()
    assert (up["ratio_min"], up["ratio_max"], up["max"]) == (0.2, 0.3, 5.0)

    half = math.pi / 30.0
    chord = pd.DataFrame({
        "family": ["thick_edges"] * 3 + ["thick_middle"] * 3,
        "ratio": [0.2, 0.6, 1.0, 0.3, 0.6, 1.0], "status": ["ok"] * 6,
        "I_star": [0.9, 0.6, 0.4, 0.2, 0.3, 0.4],
        "transient": [1.0 + half, 1.0, 1.0, 0.65, 0.7, 1.0],
        "range": [0.5, 0.6, 0.8, 0.9, 0.85, 0.8]})
    monkeypatch.setattr(studies.paper, "chordwise_tumbling", lambda: chord)
    monkeypatch.setattr(studies.paper, "terminal_state", lambda *a: {"Omega": 30.0})
    monkeypatch.setattr(studies.paper, "control_flight",
                        lambda *a: types.SimpleNamespace(range=0.8))
    t = studies.paper.transient_summary()
    assert t["half_turn"] == pytest.approx(half)
    assert t["jump_max"] == pytest.approx((1.0 - 0.7) / half)
    assert t["jump_min"] == pytest.approx(1.0)
    assert (t["middle_lo"], t["middle_hi"]) == (0.65, 0.7)
    assert t["edges_slope"] > 0
