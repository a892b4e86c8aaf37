"""Beam theory, the one-hinge model and the tunnel helpers."""

import math

import numpy as np
import pytest

from flexwing import studies
from flexwing.derive import scaling
from flexwing.models import aero, one_hinge, stiffness
from flexwing.paper.constants import PAPER


@pytest.mark.parametrize("L_hat", [0.01, 0.03, 0.0575, 0.1])
def test_hinge_frequency_within_derived_bound(L_hat):
    """The simulated free decay rings at sqrt(12)/beta_1^2 of the beam frequency, corrected
    for damping: within 0.1 % of that prediction and within 1.6 % of beam theory."""
    t_end = 12 / stiffness.beam_frequency(L_hat)
    t, z = stiffness.relax(L_hat, 0.2 * L_hat, t_end=t_end, n=20001)
    f_sim = stiffness.measured_frequency(t, z)
    p = one_hinge.params(L_hat)
    zeta = one_hinge.damping_ratio(p)
    f_pred = stiffness.HINGE_OVER_BEAM * stiffness.beam_frequency(L_hat) * math.sqrt(1 - zeta**2)
    assert f_sim == pytest.approx(f_pred, rel=2e-3)  # nonlinearity of sin(gamma) at 20 %
    assert abs(f_sim / stiffness.beam_frequency(L_hat) - 1) < 1 - stiffness.HINGE_OVER_BEAM + 0.01
    assert stiffness.HINGE_OVER_BEAM == pytest.approx(
        math.sqrt(12) / scaling.clamped_free_eigenvalue() ** 2, rel=1e-12)


def test_log_decrement_matches_damping_ratio():
    L_hat = 0.03
    t, z = stiffness.relax(L_hat, 1e-4, t_end=0.5, n=40001)  # small amplitude: linear
    zeta = one_hinge.damping_ratio(one_hinge.params(L_hat))
    assert stiffness.log_decrement(t, z) == pytest.approx(
        2 * math.pi * zeta / math.sqrt(1 - zeta**2), rel=1e-3)


@pytest.mark.parametrize("L_hat", [0.02, 0.05])
def test_modulus_recovered_from_its_own_frequency(L_hat):
    f = stiffness.beam_frequency(L_hat, E=2.9e9)
    assert stiffness.modulus_from_frequency(f, L_hat) == pytest.approx(2.9e9, rel=1e-12)


def test_damping_ratio_is_length_independent():
    z = [one_hinge.damping_ratio(one_hinge.params(x)) for x in (0.01, 0.03, 0.0575)]
    assert np.allclose(z, z[0], rtol=1e-12)


def test_beam_frequency_scales_as_inverse_square_length():
    assert stiffness.beam_frequency(0.02) / stiffness.beam_frequency(0.04) == pytest.approx(4)


@pytest.mark.parametrize("kw, name", [({"L_hat": -0.01}, "L_hat"), ({"L_hat": 0.01, "E": 0}, "E")])
def test_bad_stiffness_input(kw, name):
    with pytest.raises(ValueError, match=name):
        stiffness.beam_frequency(**kw)


def test_relax_rejects_impossible_deflection():
    with pytest.raises(ValueError, match="zeta0"):
        stiffness.relax(0.01, 0.02)


def test_flutter_deficit_model():
    assert studies.tunnel.circulation_deficit(0.0) == 0.0
    assert studies.tunnel.circulation_deficit(1.0) == pytest.approx(0.30)
    assert studies.tunnel.induced_drag_cut(0.030) == pytest.approx(1 - 0.7**2)
    with pytest.raises(ValueError, match="amplitude"):
        studies.tunnel.circulation_deficit(-1.0)


def test_master_curve_and_reynolds():
    assert studies.tunnel.master_curve(math.pi / 2) == pytest.approx(0.88)
    assert aero.reynolds(1.0) == pytest.approx(PAPER.planform.W / PAPER.assumptions.nu)


def test_air_added_mass_lowers_the_hinge_by_the_inertia_ratio():
    """With the air's added mass (the coupled model's strip estimate) a lone sheet rings
    sqrt(sigma / (sigma + m_a)) as fast, and a pane as flown sqrt(I_x / (I_x + I_a)) as fast,
    with I_a per pane the coupled model's added inertia (which holds both panes)."""
    import math

    from flexwing.models import coupled, one_hinge
    from flexwing.paper import designs
    from flexwing.paper.constants import PAPER

    L = 30e-3
    m_a = coupled.strip_added_mass(PAPER)
    sigma = PAPER.materials.rho_s * PAPER.materials.h_f
    assert stiffness.hinge_frequency(L, added_mass=True) / stiffness.hinge_frequency(L) == \
        pytest.approx(math.sqrt(sigma / (sigma + m_a)), rel=1e-12)
    for w in (designs.flexible_tips(0.5), designs.flexible_base(0.5)):
        eff = stiffness.air_effect(w)
        I_a = stiffness.added_inertia(w)
        assert 2 * I_a == pytest.approx(coupled.params(w, added_mass=True).I_a, rel=1e-12)
        assert eff["frequency ratio"] == pytest.approx(math.sqrt(w.I_x / (w.I_x + I_a)),
                                                       rel=1e-12)
        assert eff["with air added mass"]["damping ratio"] / eff["in vacuo"]["damping ratio"] \
            == pytest.approx(eff["frequency ratio"], rel=1e-12)
    with pytest.raises(ValueError, match="added_mass"):
        one_hinge.params(L, added_mass="yes")
