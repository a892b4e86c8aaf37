"""Wing designs: the control wing and the four non-uniform families of Table 1.

Geometry (span L along y, chord W along the chordwise coordinate xi, thickness along z)::

    flexible tips (lambda = L_r/L)          flexible base (lambda = L_r/L)
    back view, thickness exaggerated        back view
       ____ ______________ ____             ______       ______
      |____|______________|____|           |______|_____|______|
       L_f/2      L_r      L_f/2            L_r/2   L_f   L_r/2
       h_f        h_r       h_f             h_r     h_f    h_r

    thick edges (W_r/W)                     thick middle (W_r/W)
    side view (chord)                        side view
     ___            ___                           ______
    |___|__________|___|                    _____|______|_____
    W_r/2   W-W_r   W_r/2                     (W-W_r)/2  W_r  (W-W_r)/2

Every wing starts from one base sheet of thickness h_f; the other n sheets are folded into the
grey (rigid) region of length L_r (or width W_r), whose thickness h_r follows from mass
conservation ("h L = h_f L_f + h_r L_r", Experimental Design)::

    h_r = h_f (1 + n / ratio),     ratio = L_r/L  or  W_r/W  in (0, 1].

All wings have the control's total mass; see ``Assumptions.MASS_CLOSURE`` for how the
measured 1.30 g is spread over the sheets (effective density ``rho_eff = m / (h L W)``).

Derived quantities (all SI):

* ``I`` moment of inertia about the spanwise tumbling axis through the centre of the chord,
  ``I = L * integral t(xi) rho_eff xi^2 dxi``; ``I_star = I / (rho L W^4)``.
* ``Cy`` Cauchy number of the compliant part, ``rho W L_f^3 V_g^2 / (16 B)`` with
  ``B = E W h_f^3 / 12`` (spanwise families); for the control and the chordwise families the
  whole plate bends with its composite rigidity ``B = E/12 sum(w_i t_i^3)`` over the span L.
  The printed Cy lacks the factor W (see ``flexwing.derive.scaling.cauchy_number``).
* ``L_hat`` the uninterrupted flexible length (L_f/2 for tips, L_f for a flexible base),
  ``K = 4 E J / L_hat`` with ``J = W h_f^3 / 12`` and ``k_s = 4.5e-5 L_hat``.
* ``I_x`` moment of inertia of a moving pane about its hinge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from flexwing.base import validate
from flexwing.base.validate import check_in_range, check_positive  # noqa: F401 - re-exported for models
from flexwing.paper.constants import PAPER, Paper

SPANWISE = ("flexible_tips", "flexible_base")
CHORDWISE = ("thick_edges", "thick_middle")
FAMILIES = ("control",) + SPANWISE + CHORDWISE

FAMILY_LABELS = {
    "control": "control (uniform)",
    "flexible_tips": "flexible tips, rigid middle",
    "flexible_base": "flexible base, rigid outer parts",
    "thick_edges": "thick edges (chordwise)",
    "thick_middle": "thick middle (chordwise)",
}


@dataclass(frozen=True)
class Wing:
    """One wing of Table 1.

    ``family`` is one of ``FAMILIES``; ``ratio`` is lambda = L_r/L (spanwise families) or
    W_r/W (chordwise families), in (0, 1], where 1 is the control wing in every family;
    ``paper`` holds the constants to use (default: the paper's).
    """

    family: str = "control"
    ratio: float = 1.0
    paper: Paper = field(default=PAPER, repr=False, compare=False)

    def __post_init__(self):
        validate.choice("family", self.family, FAMILIES)
        r = validate.real("ratio (L_r/L or W_r/W)", self.ratio, 0.0, 1.0, lo_open=True,
                          why="1 is the control wing")
        if self.family == "control" and r != 1.0:
            raise ValueError(f"ratio = {self.ratio!r} for the control wing; the allowed value is 1")
        object.__setattr__(self, "ratio", r)
        if not isinstance(self.paper, Paper):
            raise ValueError(f"paper = {self.paper!r} must be a flexwing.paper.constants.Paper "
                             "(its parts check themselves when it is built)")

    # --- geometry -------------------------------------------------------------------------
    @property
    def name(self) -> str:
        if self.family == "control":
            return "control"
        sym = "L_r/L" if self.family in SPANWISE else "W_r/W"
        return f"{self.family} ({sym} = {self.ratio:g})"

    @property
    def is_spanwise(self) -> bool:
        return self.family in SPANWISE

    @property
    def L(self) -> float:
        return self.paper.planform.L

    @property
    def W(self) -> float:
        return self.paper.planform.W

    @property
    def h_f(self) -> float:
        return self.paper.materials.h_f

    @property
    def h(self) -> float:
        """Equivalent uniform thickness (n+1) h_f, the same for every wing (m)."""
        return self.paper.materials.h

    @property
    def h_r(self) -> float:
        """Thickness of the multi-layer region by mass conservation, h_f (1 + n/ratio) (m)."""
        return self.h_f * (1.0 + self.paper.materials.n / self.ratio)

    @property
    def L_r(self) -> float:
        """Length of the rigid (multi-layer) region along the span (m)."""
        return self.ratio * self.L if self.is_spanwise else self.L

    @property
    def L_f(self) -> float:
        """Length of the flexible (single-sheet) region along the span, L - L_r (m)."""
        return self.L - self.L_r

    @property
    def W_r(self) -> float:
        """Width of the multi-layer region along the chord (m); W for spanwise designs."""
        return self.W if self.is_spanwise or self.family == "control" else self.ratio * self.W

    @property
    def L_hat(self) -> float:
        """Uninterrupted flexible length: L_f/2 (tips), L_f (flexible base), else 0 (m)."""
        return {"flexible_tips": self.L_f / 2, "flexible_base": self.L_f}.get(self.family, 0.0)

    # --- mass -----------------------------------------------------------------------------
    @property
    def mass(self) -> float:
        """Total mass (kg): the measured m ("measured-mass", the default) or the sheets' own
        rho_s (n+1) h_f L W ("sheets"), as ``Assumptions.MASS_CLOSURE`` says."""
        closure = self.paper.assumptions.MASS_CLOSURE
        if closure == "measured-mass":
            return self.paper.planform.m
        if closure == "sheets":
            return self.mass_from_layers
        raise ValueError(f"MASS_CLOSURE = {closure!r}; the allowed values are "
                         "'measured-mass', 'sheets'")

    @property
    def mass_from_layers(self) -> float:
        """Nominal mass of the sheets, rho_s (n+1) h_f L W (kg)."""
        return self.paper.materials.rho_s * self.h * self.L * self.W

    @property
    def rho_eff(self) -> float:
        """Effective sheet density m / (h L W) used by the dynamics (kg/m^3)."""
        return self.mass / (self.h * self.L * self.W)

    def chord_profile(self):
        """Thickness along the chord as ``[(xi_start, xi_end, thickness), ...]`` (m)."""
        W, W_r, h_f, h_r = self.W, self.W_r, self.h_f, self.h_r
        if self.family == "thick_edges":
            a = W / 2 - W_r / 2
            return [(-W / 2, -a, h_r), (-a, a, h_f), (a, W / 2, h_r)]
        if self.family == "thick_middle":
            return [(-W / 2, -W_r / 2, h_f), (-W_r / 2, W_r / 2, h_r), (W_r / 2, W / 2, h_f)]
        return [(-W / 2, W / 2, self.h)]

    def span_profile(self):
        """Thickness along the span as ``[(y_start, y_end, thickness), ...]`` (m)."""
        L, L_r, h_f, h_r = self.L, self.L_r, self.h_f, self.h_r
        if self.family == "flexible_tips":
            return [(-L / 2, -L_r / 2, h_f), (-L_r / 2, L_r / 2, h_r), (L_r / 2, L / 2, h_f)]
        if self.family == "flexible_base":
            a = L / 2 - L_r / 2
            return [(-L / 2, -a, h_r), (-a, a, h_f), (a, L / 2, h_r)]
        return [(-L / 2, L / 2, self.h)]

    @property
    def I(self) -> float:
        """Moment of inertia about the spanwise tumbling axis (kg m^2).

        I = rho_eff L * sum over chord strips of t (xi_2^3 - xi_1^3) / 3. Spanwise designs
        keep the control's chordwise layout, so I = m W^2 / 12 for all of them.
        """
        span = self.L
        return self.rho_eff * span * sum(t * (b**3 - a**3) / 3 for a, b, t in self.chord_profile())

    @property
    def I_star(self) -> float:
        """Dimensionless moment of inertia I / (rho L W^4) (infinite without air)."""
        rho = self.paper.materials.rho
        return math.inf if rho == 0 else self.I / (rho * self.L * self.W**4)

    # --- stiffness ------------------------------------------------------------------------
    @property
    def V_g(self) -> float:
        """Velocity scale sqrt(2 rho_s g h / rho) (m/s) (Experimental Design)."""
        return self.paper.materials.V_g

    @property
    def J(self) -> float:
        """Second moment of area of one sheet, W h_f^3 / 12 (m^4)."""
        return self.W * self.h_f**3 / 12

    @property
    def B(self) -> float:
        """Bending rigidity of the part that bends (N m^2).

        Spanwise families: one sheet, E W h_f^3 / 12. Control, chordwise families and a
        spanwise design at L_r/L = 1 (the control): the whole plate, E/12 * sum(w_i t_i^3)
        over the chord strips.
        """
        E = self.paper.materials.E
        if self.is_spanwise and self.L_f > 0:
            return E * self.J
        return E / 12 * sum((b - a) * t**3 for a, b, t in self.chord_profile())

    @property
    def Cy(self) -> float:
        """Cauchy number rho W l^3 V_g^2 / (16 B), l = L_f (spanwise) or L (others).

        A spanwise design at L_r/L = 1 has no flexible sheet: it is the control, whose whole
        plate bends (l = L and the composite B), so every family's ratio-1 row equals the
        control's."""
        l = self.L_f if self.is_spanwise and self.L_f > 0 else self.L
        mat = self.paper.materials
        # rho V_g^2 = 2 rho_s g h, which stays finite without air (rho = 0, V_g infinite)
        q = 2 * mat.rho_s * mat.g * mat.h if mat.rho == 0 else mat.rho * self.V_g**2
        return self.W * l**3 * q / (16 * self.B)

    @property
    def K(self) -> float:
        """Hinge stiffness 4 E J / L_hat (N m/rad); infinite for a wing without a hinge."""
        if self.L_hat == 0.0:
            return math.inf
        return 4 * self.paper.materials.E * self.J / self.L_hat

    @property
    def k_s(self) -> float:
        """Hinge damping 4.5e-5 L_hat (N m s/rad); see ``Hinge``."""
        return self.paper.hinge.k_s_per_length * self.L_hat

    @property
    def sigma_f(self) -> float:
        """Areal density of one sheet, rho_eff h_f (kg/m^2)."""
        return self.rho_eff * self.h_f

    def pane_layout(self):
        """Thickness along one moving pane, s from its hinge: ``[(s_start, s_end, t), ...]``.

        Tips: one sheet over L_f/2. Flexible base: the half-wing from midspan, one sheet over
        L_f/2, then the rigid part of thickness h_r out to L/2. Empty for wings without a hinge.
        """
        if self.family == "flexible_tips":
            return [(0.0, self.L_f / 2, self.h_f)]
        if self.family == "flexible_base":
            return [(0.0, self.L_f / 2, self.h_f), (self.L_f / 2, self.L / 2, self.h_r)]
        return []

    def _pane_moment(self, k: int) -> float:
        """integral s^k dm over one moving pane (chord W, density rho_eff)."""
        return self.rho_eff * self.W * sum(t * (b ** (k + 1) - a ** (k + 1)) / (k + 1)
                                           for a, b, t in self.pane_layout())

    @property
    def I_x(self) -> float:
        """Moment of inertia of a moving pane about its hinge, integral s^2 dm (kg m^2).

        Tips: ``sigma_f W (L_f/2)^3 / 3``. Flexible base (half-wing about midspan):
        ``sigma_f W [L^3 + (n/lambda)(L^3 - L_f^3)] / 24``. Zero without a hinge.
        """
        return self._pane_moment(2)

    @property
    def S_x(self) -> float:
        """First moment of mass of a moving pane about its hinge, integral s dm (kg m).

        Tips: ``sigma_f W (L_f/2)^2 / 2``; flexible base: ``sigma_f W [L^2 + (n/lambda)(L^2 -
        L_f^2)] / 8``; zero without a hinge.
        """
        return self._pane_moment(1)

    def summary(self) -> dict:
        """The derived columns of Table 1 and of the model-parameter table, in SI."""
        return {
            "design": self.name,
            "family": self.family,
            "ratio": self.ratio,
            "L_r": self.L_r,
            "L_f": self.L_f,
            "W_r": self.W_r,
            "h_r": self.h_r,
            "mass": self.mass,
            "I": self.I,
            "I_star": self.I_star,
            "Cy": self.Cy,
            "K": self.K,
            "k_s": self.k_s,
            "I_x": self.I_x,
        }


def tips_with_thick_middle_I(lam: float, wr: float, paper: Paper = PAPER) -> float:
    """Moment of inertia (kg m^2) of a wing whose n extra sheets fill the block
    abs(y) < L_r/2, abs(xi) < W_r/2 (flexible tips, thick middle), lam = L_r/L, wr = W_r/W.

    The block has thickness h_f (1 + n / (lam wr)); I = rho_eff [L h_f W^3 + (h_r - h_f) L_r
    W_r^3] / 12. At wr = 1 it is the flexible-tips family's I, at lam = 1 the thick-middle one.
    """
    check_in_range("L_r/L", lam, 0.0, 1.0)
    check_in_range("W_r/W", wr, 0.0, 1.0)
    base = Wing("control", 1.0, paper)
    L, W, h_f, n = base.L, base.W, base.h_f, paper.materials.n
    extra = h_f * n / (lam * wr)
    return base.rho_eff * (L * h_f * W**3 + extra * lam * L * (wr * W) ** 3) / 12


def control(paper: Paper = PAPER) -> Wing:
    """The uniform three-sheet control wing."""
    return Wing("control", 1.0, paper)


def flexible_tips(lam: float, paper: Paper = PAPER) -> Wing:
    """Rigid middle of length L_r = lam L, flexible tips of L_f/2 each."""
    return Wing("flexible_tips", lam, paper)


def flexible_base(lam: float, paper: Paper = PAPER) -> Wing:
    """Flexible middle of length L_f = (1 - lam) L, rigid outer parts of L_r/2 each."""
    return Wing("flexible_base", lam, paper)


def thick_edges(wr: float, paper: Paper = PAPER) -> Wing:
    """Extra sheets in two strips of W_r/2 at the leading and trailing edges."""
    return Wing("thick_edges", wr, paper)


def thick_middle(wr: float, paper: Paper = PAPER) -> Wing:
    """Extra sheets in one strip of width W_r at mid-chord."""
    return Wing("thick_middle", wr, paper)


FACTORIES = {
    "flexible_tips": flexible_tips,
    "flexible_base": flexible_base,
    "thick_edges": thick_edges,
    "thick_middle": thick_middle,
}

#: The tip design the paper calls optimal ("with optimal performance for L_r / L = 0.75"), the
#: wing of its central claim: the calibration flies it under every posterior draw, the
#: central-claim chapter builds its budget and its rigid-tip twin around it.
OPTIMAL_TIPS = 0.75

# The ratios at which Table 1 is rebuilt. The paper's text does not list its tested wings:
# lambda = 0.75 is quoted (Flight performance) and the text discusses L_r/L down to ~0.25 and
# W_r/W below 0.4; the other values are flexwing's choice of a regular grid.
TABLE1_SPANWISE_RATIOS = (0.05, 0.25, 0.5, 0.75, 1.0)
TABLE1_CHORDWISE_RATIOS = (0.1, 0.2, 0.4, 0.6, 0.8, 1.0)
