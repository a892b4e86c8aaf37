"""The paper's numbers, and every choice flexwing makes where the paper is silent.

Everything here is SI. Each field says where in the paper it comes from ("Exp. design" is the
main text's "Experimental Design" section, "S-model" the supplement's "Control wing:
quasi-steady force model", and so on). Fields under ``Assumptions`` are *not* in the paper:
they are flexwing's choices, each stated once here and discussed in the book's
"Reproducibility notes" chapter.

Nothing else in the package types a physical number; it reads it from here.

Every dataclass checks its fields when it is built (:mod:`flexwing.base.validate`): a value that is
non-finite, out of its physical range or of the wrong kind raises ``ValueError`` naming the
field, the value and the allowed range, so an invalid ``Paper`` cannot exist.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

from flexwing.base import validate as _v

#: The shapes of the lift and drag curves flexwing knows (see flexwing.models.aero).
COEFFICIENT_FORMS = ("sinusoidal", "normal-force", "early-stall")
MASS_CLOSURES = ("measured-mass", "sheets")


def _set(obj, name, value):
    object.__setattr__(obj, name, value)


@dataclass(frozen=True)
class Materials:
    """Paper and air (main text, "Experimental Design: Wing design")."""

    E: float = 3.6e9  # Pa, Young's modulus of the paper, "E=3.6 Gpa"
    rho_s: float = 780.0  # kg/m^3, density of the paper, "rho_s = 780 Kg/m^3"
    h_f: float = 0.1e-3  # m, thickness of one sheet, "h_f = 0.1 mm"
    n: int = 2  # extra sheets on top of the base sheet ("three identical ... sheets")
    rho: float = 1.20  # kg/m^3, air, "rho = 1.20 Kg/m^3"
    g: float = 9.81  # m/s^2, "g=9.81 m/s^2" (caption of the control-wing validation figure)

    def __post_init__(self):
        _set(self, "E", _v.real("E", self.E, 0.0, 1e13, lo_open=True, unit="Pa",
                                why="Young's modulus; no material is stiffer than diamond, "
                                "1.2e12 Pa"))
        _set(self, "rho_s", _v.positive("rho_s", self.rho_s, unit="kg/m^3",
                                        why="density of the paper"))
        _set(self, "h_f", _v.positive("h_f", self.h_f, unit="m", why="thickness of one sheet"))
        _set(self, "n", _v.integer("n", self.n, 0, why="extra sheets on the base sheet"))
        _set(self, "rho", _v.non_negative("rho", self.rho, unit="kg/m^3",
                                          why="air density; 0 is a fall without air"))
        _set(self, "g", _v.non_negative("g", self.g, unit="m/s^2",
                                        why="gravity points down, z up; 0 only for geometry"))

    @property
    def h(self) -> float:
        """Thickness of the control wing, h = (n+1) h_f ("overall thickness h = 0.3 mm")."""
        return (self.n + 1) * self.h_f

    @property
    def V_g(self) -> float:
        """Velocity scale sqrt(2 rho_s g h / rho) (m/s), as printed in Experimental Design
        (derived in ``flexwing.derive.scaling.derive_velocity_scale``; the tests check they agree).
        Infinite without air (rho = 0): nothing balances the weight."""
        if self.rho == 0:
            return math.inf
        return math.sqrt(2 * self.rho_s * self.g * self.h / self.rho)


@dataclass(frozen=True)
class Planform:
    """Mass and planform shared by every wing (caption of Table 1)."""

    m: float = 1.30e-3  # kg, "the same mass m=1.30 g"
    L: float = 0.12  # m, span, "planform L = 12 cm"
    W: float = 0.042  # m, chord, "W = 4.2 cm"

    def __post_init__(self):
        _set(self, "m", _v.positive("m", self.m, unit="kg", why="mass of the wing"))
        _set(self, "L", _v.positive("L", self.L, unit="m", why="span"))
        _set(self, "W", _v.positive("W", self.W, unit="m", why="chord"))


@dataclass(frozen=True)
class Aero:
    """Adjustable parameters of the quasi-steady model (S-model, "Adjustable parameters")."""

    C_L: float = 1.12  # maximum translational lift coefficient
    C_R: float = 0.94  # rotational-lift coefficient, Gamma_R = C_R W^2 thetadot / 2
    C_D: float = 2.07  # maximum drag coefficient
    e: float = 0.18  # lever arm of the lift force, fraction of the chord
    mu: float = 0.024  # dissipative torque coefficient, T_D = mu rho L W^4 thetadot|thetadot|

    def __post_init__(self):
        for name, why in (("C_L", "lift coefficient; 0 is a plate without translational lift"),
                          ("C_R", "rotational-lift coefficient; 0 switches rotational lift off"),
                          ("C_D", "drag coefficient"),
                          ("mu", "dissipative torque coefficient; 0 is no rotational damping")):
            _set(self, name, _v.non_negative(name, getattr(self, name), why=why))
        _set(self, "e", _v.real("e", self.e, 0.0, 0.5, why="lever arm of the lift as a fraction "
                                "of the chord: the centre of pressure lies on the plate"))


@dataclass(frozen=True)
class Hinge:
    """Hinge damping of the articulated models (model-parameter table, stiffness section).

    The table prints k_s = 4.5e-5 L_f/2 (tips) and 4.5e-5 L_f (middle), i.e. 4.5e-5 times the
    uninterrupted flexible length L_hat, without a unit. flexwing reads L_hat in metres and the
    prefactor in N s, so that k_s is a torque per angular velocity (N m s).
    """

    k_s_per_length: float = 4.5e-5  # N s (assumed unit, see docstring)

    def __post_init__(self):
        _set(self, "k_s_per_length", _v.non_negative(
            "k_s_per_length", self.k_s_per_length, unit="N s", why="hinge damping per length; "
            "0 is an undamped hinge"))


@dataclass(frozen=True)
class Release:
    """Initial conditions (S-model, "Adjustable parameters")."""

    epsilon: float = math.radians(0.7)  # rad, "epsilon is fixed at 0.7 deg"

    def __post_init__(self):
        _set(self, "epsilon", _v.real("epsilon", self.epsilon, -math.pi / 2, math.pi / 2,
                                      unit="rad", why="release angle from edge-on, in radians"))

    @property
    def theta0(self) -> float:
        """theta(0) = -90 deg + epsilon: released edge-on."""
        return -math.pi / 2 + self.epsilon


@dataclass(frozen=True)
class ScalingInputs:
    """Numbers the scaling arguments take as given (supplement, "Scaling Analysis")."""

    beta0: float = math.radians(90.0)  # rad, initial descent angle, "beta_0 ~ 90 deg"
    beta: float = math.radians(45.0)  # rad, terminal descent angle, "beta ~ 45 deg"
    St: float = 0.15  # terminal Strouhal number, "St ~ 0.15"
    a_over_g: float = 1.0  # deceleration scale, "approximately equal to ... g"
    Omega_max: float = 50.0  # rad/s, top of the measured range "Omega = 25-50 rad/s"

    def __post_init__(self):
        for name in ("beta0", "beta"):
            _set(self, name, _v.real(name, getattr(self, name), 0.0, math.pi / 2, lo_open=True,
                                     unit="rad", why="a descent angle, in radians"))
        for name, unit in (("St", ""), ("a_over_g", ""), ("Omega_max", "rad/s")):
            _set(self, name, _v.positive(name, getattr(self, name), unit=unit))


@dataclass(frozen=True)
class Assumptions:
    """flexwing's own choices where the paper gives no number. Each is discussed in the book.

    MASS_CLOSURE
        The layers' nominal mass rho_s (n+1) h_f L W is 1.18 g, but the paper's wings weigh
        1.30 g. flexwing keeps the measured mass for the dynamics and spreads it over the layers
        in proportion to their thickness (an effective sheet density m / (h L W)). The scaling
        laws keep the paper's rho_s, as printed. Set it to "sheets" to fly the sheets' own mass.
    nu
        Kinematic viscosity of air at 20 C (m^2/s), a textbook value, used only for Reynolds
        numbers and the skin-friction floor of the drag curve.
    C_D0_from_blasius
        The drag curve's value at zero incidence is the laminar (Blasius) skin friction of both
        faces, 2 x 1.328 / sqrt(Re), at the Reynolds number Re = C_D0_speed W / nu.
    C_D0_speed
        The speed (m/s) at which that skin friction is evaluated: the paper's velocity scale
        V_g = sqrt(2 rho_s g h / rho) = 1.96 m/s, computed once from the paper's materials and
        then held fixed. The drag floor therefore depends on W, nu and this speed only (and
        vanishes without air, rho = 0): changing g, rho_s, h or rho in a study does not move it
        silently. Set it explicitly to study the floor itself.
    coefficient_form
        Shape of c_L(alpha), c_D(alpha); see flexwing.models.aero.
    """

    MASS_CLOSURE: str = "measured-mass"
    nu: float = 1.5e-5
    C_D0_from_blasius: bool = True
    coefficient_form: str = "sinusoidal"
    C_D0_speed: float = Materials().V_g

    def __post_init__(self):
        _v.choice("MASS_CLOSURE", self.MASS_CLOSURE, MASS_CLOSURES)
        _set(self, "nu", _v.non_negative("nu", self.nu, unit="m^2/s", why="kinematic viscosity "
                                         "of air; 0 is inviscid air without skin friction"))
        _v.boolean("C_D0_from_blasius", self.C_D0_from_blasius)
        _v.choice("coefficient_form", self.coefficient_form, COEFFICIENT_FORMS)
        _set(self, "C_D0_speed", _v.positive("C_D0_speed", self.C_D0_speed, unit="m/s",
                                             why="reference speed of the skin-friction floor"))


@dataclass(frozen=True)
class Paper:
    """Everything flexwing takes from the paper, plus its stated assumptions."""

    materials: Materials = field(default_factory=Materials)
    planform: Planform = field(default_factory=Planform)
    aero: Aero = field(default_factory=Aero)
    hinge: Hinge = field(default_factory=Hinge)
    release: Release = field(default_factory=Release)
    scaling: ScalingInputs = field(default_factory=ScalingInputs)
    assumptions: Assumptions = field(default_factory=Assumptions)

    def __post_init__(self):
        for f in fields(self):
            part = getattr(self, f.name)
            if not isinstance(part, f.default_factory):
                raise ValueError(f"paper.{f.name} = {part!r} must be a flexwing.paper.constants."
                                 f"{f.default_factory.__name__}")
        thick = self.materials.h
        if thick >= self.planform.W / 10:
            raise ValueError(f"h = (n+1) h_f = {thick!r} m is outside the allowed range "
                             f"(0, W/10) = (0, {self.planform.W / 10:g}) m: the models are thin-"
                             "plate models (thickness much smaller than the chord)")

    def with_aero(self, **changes: float) -> Paper:
        """A copy with some aerodynamic parameters changed (for sensitivity studies)."""
        return replace(self, aero=replace(self.aero, **changes))


PAPER = Paper()
"""The paper's values. Treat as read-only; use ``dataclasses.replace`` for variants."""


# ---------------------------------------------------- beyond the paper: the added-mass plate
@dataclass(frozen=True)
class APWForms:
    """Coefficients of the Andersen-Pesavento-Wang quasi-steady plate model (J. Fluid Mech. 541,
    2005), used only by flexwing's added-mass extension (``flexwing.models.added_mass``).

    NOT the paper's numbers. These are the values of the public MATLAB implementation
    ``danielecertini90/freely_falling_plate`` (commit 138c2d3), whose comments attribute its
    forms to APW's eqs. 4.7-4.9 and 5.1-5.3; a public transcription of APW's text (J. Fluid
    Mech. 541, 91-104, sections 4-5) gives the same forms and values (book: added_mass.md).
    In APW's dimensionless variables (half-chord a, fluid density, weight-based speed scale U)::

        Gamma = (2/pi) (-C_T u w / |v| + C_R thetadot)            circulation
        F     = (1/pi) (A - B cos 2 alpha) |v| (u, w)               drag, cos 2a = (u^2-w^2)/v^2
        tau   = (mu_1 + mu_2 |thetadot|) thetadot                   dissipative torque
    """

    C_T: float = 1.2  # translational circulation
    C_R: float = math.pi  # rotational circulation
    A: float = 1.4  # drag: mean of the broadside and edgewise coefficients
    B: float = 1.0  # drag: half their difference
    mu_1: float = 0.2  # linear dissipative torque
    mu_2: float = 0.2  # quadratic dissipative torque

    def __post_init__(self):
        for name, why in (("C_T", "translational circulation; 0 is no translational lift"),
                          ("C_R", "rotational circulation; 0 is no rotational lift"),
                          ("A", "mean drag coefficient"),
                          ("mu_1", "linear dissipative torque; 0 switches it off"),
                          ("mu_2", "quadratic dissipative torque; 0 switches it off")):
            _set(self, name, _v.non_negative(name, getattr(self, name), why=why))
        _set(self, "B", _v.real("B", self.B, 0.0, self.A, why="drag anisotropy; the edgewise "
                                "drag A - B and the broadside drag A + B must not be negative"))


APW = APWForms()
