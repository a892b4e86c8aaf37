"""One validation layer: every bad input is refused before any work
with a ValueError naming the parameter, its value and the allowed range; every valid design
flies with finite metrics or raises a named FlightError.

BAD_INPUTS is the catalogue of misuses (``python -m pytest tests/test_validation.py -k
catalogue -s`` prints the message each gives).
"""

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from flexwing.base import errors
from flexwing.flight import integration, metrics, simulate
from flexwing.paper import designs
from flexwing.paper.constants import PAPER, Paper

NAN, INF = float("nan"), float("inf")
ctrl = designs.control()
tips = designs.flexible_tips(0.5)


def part(name, **kw):
    """PAPER with one part's fields changed (built inside the test, so the error is caught)."""
    return dataclasses.replace(PAPER, **{name: dataclasses.replace(getattr(PAPER, name), **kw)})


def fly_control(**kw):
    return simulate.fly(ctrl, **{"H": 0.5, **kw})


# (label, the misuse as a thunk, the parameter its message must name)
BAD_INPUTS = [
    # materials
    ("E = 0", lambda: part("materials", E=0.0), "E"),
    ("E = -1", lambda: part("materials", E=-1.0), "E"),
    ("E = nan", lambda: part("materials", E=NAN), "E"),
    ("E = 1e30", lambda: part("materials", E=1e30), "E"),
    ("rho_s = 0", lambda: part("materials", rho_s=0.0), "rho_s"),
    ("rho_s = inf", lambda: part("materials", rho_s=INF), "rho_s"),
    ("h_f = 0", lambda: part("materials", h_f=0.0), "h_f"),
    ("h_f = -1e-4", lambda: part("materials", h_f=-1e-4), "h_f"),
    ("h_f = 5 mm (not thin)", lambda: part("materials", h_f=5e-3), "h"),
    ("n = -1", lambda: part("materials", n=-1), "n"),
    ("n = 2.5", lambda: part("materials", n=2.5), "n"),
    ("n = '2'", lambda: part("materials", n="2"), "n"),
    ("n = True", lambda: part("materials", n=True), "n"),
    ("rho = -1.2", lambda: part("materials", rho=-1.2), "rho"),
    ("rho = nan", lambda: part("materials", rho=NAN), "rho"),
    ("g = -9.81", lambda: part("materials", g=-9.81), "g"),
    ("g = nan", lambda: part("materials", g=NAN), "g"),
    ("g = inf", lambda: part("materials", g=INF), "g"),
    ("g = 0 in a flight", lambda: simulate.fly(ctrl, H=1.0, paper=part("materials", g=0.0)), "g"),
    # planform
    ("m = 0", lambda: part("planform", m=0.0), "m"),
    ("m = -1.3e-3", lambda: part("planform", m=-1.3e-3), "m"),
    ("L = -0.12", lambda: part("planform", L=-0.12), "L"),
    ("L = 0", lambda: part("planform", L=0.0), "L"),
    ("W = nan", lambda: part("planform", W=NAN), "W"),
    ("W = '4.2 cm'", lambda: part("planform", W="4.2 cm"), "W"),
    # aerodynamics
    ("C_L = -1", lambda: PAPER.with_aero(C_L=-1.0), "C_L"),
    ("C_R = nan", lambda: PAPER.with_aero(C_R=NAN), "C_R"),
    ("C_D = inf", lambda: PAPER.with_aero(C_D=INF), "C_D"),
    ("e = 0.6", lambda: PAPER.with_aero(e=0.6), "e"),
    ("e = -0.1", lambda: PAPER.with_aero(e=-0.1), "e"),
    ("mu = -0.024", lambda: PAPER.with_aero(mu=-0.024), "mu"),
    # hinge, release, scaling, assumptions
    ("k_s_per_length = -1e-5", lambda: part("hinge", k_s_per_length=-1e-5), "k_s_per_length"),
    ("epsilon = nan", lambda: part("release", epsilon=NAN), "epsilon"),
    ("epsilon = 2 rad", lambda: part("release", epsilon=2.0), "epsilon"),
    ("beta = 0", lambda: part("scaling", beta=0.0), "beta"),
    ("St = -0.15", lambda: part("scaling", St=-0.15), "St"),
    ("Omega_max = 0", lambda: part("scaling", Omega_max=0.0), "Omega_max"),
    ("MASS_CLOSURE = 'guess'", lambda: part("assumptions", MASS_CLOSURE="guess"), "MASS_CLOSURE"),
    ("nu = -1.5e-5", lambda: part("assumptions", nu=-1.5e-5), "nu"),
    ("nu = nan", lambda: part("assumptions", nu=NAN), "nu"),
    ("C_D0_from_blasius = 'yes'", lambda: part("assumptions", C_D0_from_blasius="yes"),
     "C_D0_from_blasius"),
    ("coefficient_form = 'magic'", lambda: part("assumptions", coefficient_form="magic"),
     "coefficient_form"),
    ("C_D0_speed = 0", lambda: part("assumptions", C_D0_speed=0.0), "C_D0_speed"),
    ("Paper(planform='big')", lambda: Paper(planform="big"), "planform"),
    # the wing
    ("family = 'wavy'", lambda: designs.Wing("wavy", 0.5), "family"),
    ("ratio = 0", lambda: designs.flexible_tips(0.0), "ratio"),
    ("ratio = 1.5", lambda: designs.thick_edges(1.5), "ratio"),
    ("ratio = nan", lambda: designs.flexible_base(NAN), "ratio"),
    ("ratio = '0.5'", lambda: designs.flexible_base("0.5"), "ratio"),
    ("control at ratio 0.5", lambda: designs.Wing("control", 0.5), "ratio"),
    ("Wing(paper='PAPER')", lambda: designs.Wing("control", 1.0, "PAPER"), "paper"),
    # the flight: model parameters and integration settings
    ("fly('control')", lambda: simulate.fly("control"), "wing"),
    ("paper = 3", lambda: simulate.fly(ctrl, paper=3), "paper"),
    ("H = 0", lambda: fly_control(H=0.0), "H"),
    ("H = -1", lambda: simulate.fly(ctrl, H=-1.0), "H"),
    ("H = inf", lambda: simulate.fly(ctrl, H=INF), "H"),
    ("rtol = 0", lambda: fly_control(rtol=0.0), "rtol"),
    ("rtol = 1", lambda: fly_control(rtol=1.0), "rtol"),
    ("atol = -1", lambda: fly_control(atol=-1.0), "atol"),
    ("atol of the wrong length", lambda: fly_control(atol=[1e-10] * 3), "atol"),
    ("dt_out = 0", lambda: fly_control(dt_out=0.0), "dt_out"),
    ("dt_out > t_max", lambda: fly_control(dt_out=2.0, t_max=1.0), "dt_out"),
    ("t_max = -1", lambda: fly_control(t_max=-1.0), "t_max"),
    ("t_max = nan", lambda: fly_control(t_max=NAN), "t_max"),
    ("form = 'magic'", lambda: fly_control(form="magic"), "form"),
    ("I = 0", lambda: fly_control(I=0.0), "I"),
    ("I = 1 kg m^2 (> m W^2/4)", lambda: fly_control(I=1.0), "I"),
    ("model = 'flexible'", lambda: fly_control(model="flexible"), "model"),
    ("model = 'articulated' for the control",
     lambda: fly_control(model="articulated"), "family"),
    ("n_quad = 0", lambda: simulate.fly(tips, H=0.5, n_quad=0), "n_quad"),
    ("n_quad = 2.5", lambda: simulate.fly(tips, H=0.5, n_quad=2.5), "n_quad"),
    ("stiffness_factor = -1", lambda: simulate.fly(tips, H=0.5, stiffness_factor=-1.0),
     "stiffness_factor"),
    ("stiffness_factor = 1e9", lambda: simulate.fly(tips, H=0.5, stiffness_factor=1e9),
     "stiffness_factor"),
    ("stiffness_factor for the control", lambda: fly_control(stiffness_factor=10.0),
     "stiffness_factor"),
    ("hinge_terms = 'exact'", lambda: simulate.fly(tips, H=0.5, hinge_terms="exact"),
     "hinge_terms"),
    ("induced_drag_cut = 1", lambda: simulate.fly(tips, H=0.5, induced_drag_cut=1.0),
     "induced_drag_cut"),
    ("require_landing = 'no'", lambda: fly_control(require_landing="no"), "require_landing"),
    ("integrate(H = nan)",
     lambda: integration.integrate(lambda t, y, p: [0] * 6, [0.0] * 6, None, H=NAN), "H"),
]


def test_catalogue_has_at_least_40_distinct_bad_inputs():
    labels = [b[0] for b in BAD_INPUTS]
    assert len(set(labels)) == len(labels) >= 40


@pytest.mark.parametrize("label,thunk,name", BAD_INPUTS, ids=[b[0] for b in BAD_INPUTS])
def test_catalogue_each_bad_input_names_its_parameter(label, thunk, name):
    with pytest.raises(ValueError) as info:
        thunk()
    msg = str(info.value)
    assert name in msg, msg
    assert "allowed" in msg or "must be" in msg, msg
    print(f"{label}: {msg}")


def test_paper_drives_every_part_of_the_flight():
    """fly(wing, paper=P) flies P's planform, hinge, materials, aero and release: no mix."""
    base = simulate.fly(tips, H=1.0)
    heavier = simulate.fly(tips, H=1.0, paper=part("planform", m=2.6e-3))
    assert heavier.wing.mass == pytest.approx(2.6e-3)
    assert heavier.range != pytest.approx(base.range, abs=1e-4)
    stiff = simulate.fly(tips, H=1.0, paper=part("materials", E=7.2e9))
    assert stiff.wing.K == pytest.approx(2 * tips.K)
    assert stiff.range != pytest.approx(base.range, abs=1e-5)
    damped = simulate.fly(tips, H=1.0, paper=part("hinge", k_s_per_length=9e-5))
    assert damped.range != pytest.approx(base.range, abs=1e-5)
    # the same paper by value flies the same flight
    same = simulate.fly(tips, H=1.0, paper=dataclasses.replace(PAPER))
    assert same.range == base.range


def test_drag_floor_does_not_move_with_g():
    from flexwing.models import aero

    assert aero.C_D0(part("materials", g=1.62)) == aero.C_D0(PAPER)
    assert aero.C_D0(part("assumptions", nu=0.0)) == 0.0  # inviscid air: no skin friction
    assert aero.C_D0(part("materials", rho=0.0)) == 0.0  # no air
    assert aero.C_D0(part("assumptions", C_D0_speed=4 * PAPER.assumptions.C_D0_speed)) \
        == pytest.approx(aero.C_D0(PAPER) / 2)


@pytest.mark.parametrize("paper", [
    part("materials", n=2.0), part("materials", rho=0.0), part("assumptions", nu=0.0),
    part("release", epsilon=0.0), part("hinge", k_s_per_length=0.0), part("materials", g=1.62),
], ids=["n=2.0", "rho=0", "nu=0", "epsilon=0", "k_s=0", "moon"])
def test_physical_edge_cases_fly(paper):
    for wing in (ctrl, tips):
        f = simulate.fly(wing, H=0.5, paper=paper)
        assert f.landed and np.isfinite(f.df[["x", "z", "speed"]].to_numpy()).all()


# ------------------------------------------------------------------ property-based tests
VALID = settings(max_examples=20, deadline=None, derandomize=True,
                 suppress_health_check=[HealthCheck.too_slow])


@st.composite
def valid_flights(draw):
    family = draw(st.sampled_from(designs.FAMILIES))
    ratio = 1.0 if family == "control" else draw(st.floats(0.05, 1.0))
    aero = {k: draw(st.floats(0.5, 1.5)) * getattr(PAPER.aero, k)
            for k in ("C_L", "C_R", "C_D", "mu")}
    aero["e"] = draw(st.floats(0.0, 0.5))
    eps = draw(st.floats(0.0, math.radians(10)))
    paper = dataclasses.replace(PAPER.with_aero(**aero),
                                release=dataclasses.replace(PAPER.release, epsilon=eps))
    return designs.Wing(family, ratio, paper)


@pytest.mark.slow
@VALID
@given(valid_flights())
def test_every_valid_design_flies_with_finite_metrics_or_a_named_error(wing):
    try:
        f = simulate.fly(wing, H=0.6, t_max=10.0)
    except errors.FlightError as exc:
        assert exc.t is not None and exc.state is not None and str(exc)
        return
    assert f.landed and math.isfinite(f.range) and math.isfinite(f.duration)
    assert np.isfinite(f.df.to_numpy()).all()
    ht = metrics.half_turns(f.df)
    assert len(ht) == 0 or np.isfinite(ht[["beta", "V", "Omega"]].to_numpy()).all()


#: one invalid value per field of each part, drawn at random: each must name its field
_FIELDS = {
    "materials": ["E", "rho_s", "h_f", "rho", "g"],
    "planform": ["m", "L", "W"],
    "aero": ["C_L", "C_R", "C_D", "e", "mu"],
    "hinge": ["k_s_per_length"],
    "release": ["epsilon"],
    "assumptions": ["nu", "C_D0_speed"],
}
_BAD_VALUES = st.one_of(st.just(NAN), st.just(INF), st.just(-INF), st.floats(-1e6, -1e-12),
                        st.text(max_size=3), st.none(), st.lists(st.floats(), max_size=2))


@settings(max_examples=60, deadline=None, derandomize=True)
@given(st.sampled_from([(p, f) for p, fs in _FIELDS.items() for f in fs]), _BAD_VALUES)
def test_any_invalid_constant_names_its_field(where, value):
    part_name, field = where
    if part_name == "release" and isinstance(value, float) and value >= -math.pi / 2:
        value = -2.0  # small negative release angles are allowed
    with pytest.raises(ValueError, match=rf"\b{field}\b"):
        part(part_name, **{field: value})


@settings(max_examples=40, deadline=None, derandomize=True)
@given(st.sampled_from(["H", "rtol", "dt_out", "t_max"]),
       st.one_of(st.just(NAN), st.just(INF), st.floats(-10, 0), st.text(max_size=2)))
def test_any_invalid_setting_names_its_parameter(name, value):
    with pytest.raises(ValueError, match=rf"\b{name}\b"):
        simulate.fly(ctrl, **{name: value})
