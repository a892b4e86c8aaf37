"""How flexwing reads the paper's qualitative words: one definition each, used everywhere.

The paper states some results in words ("bend upwards", "sharp decrease", "monotonic trend",
"outperformed", "significantly longer"). A test of such a sentence needs a threshold, and a
threshold chosen per claim could be tuned to pass. So each word is defined once, here, from the
paper's own numbers where it gives one, and the claims registry (``data/claims.toml``), the
studies and the chapters all use these definitions. The book's notes page lists them.

Every threshold below is either stated by the paper (quoted) or flexwing's choice with its
reason; none is borrowed from an unrelated quantity. The scorecard shows each claim's verdict at
half and at double its threshold.

RESOLVABLE_DEFLECTION
    "bend upwards" / "bend downwards" (main text, "Spanwise flexible wings" and "Scaling
    analysis"): the mean tip displacement at the instants the wing is horizontal must exceed
    the wing's own thickness h = 0.3 mm (Experimental Design, "a wing of overall thickness
    h = 0.3 mm") in the stated direction. flexwing's choice: the paper gives no resolution of
    its flight images, and a tip that moves less than the wing is thick leaves the wing flat to
    within its thickness, neither a '∪' nor a '∩'.
SHARP_SLOPE_RATIO
    "sharp decrease ... particularly evident for W_r/W < 0.4" (main text, "Chordwise-
    heterogeneous wings"): a breakpoint test at the paper's breakpoint. The curve is sharp when
    its mean slope on the steep side of the breakpoint is at least twice the mean slope on the
    other side (the slope at least doubles at the kink); "gradual" is the opposite. flexwing's
    choice; the threshold is measured from a straight line (ratio 1), so its half is 1.5 and
    its double 3.
MONOTONIC
    "the monotonic trend observed for each family of wings": every step between consecutive
    designs (ordered by the abscissa) that is larger than the numerical noise floor of the
    compared quantity has the same sign, and at least one is; steps within the floor are ties
    (``monotonic_sign`` with ``floor``).
SIGNIFICANT
    "significant decrease", "significantly longer": a relative change larger than 10 %, the
    margin the tolerance rule gives to "about" (``flexwing.registry.claims.ABOUT``), so that a
    "significant" change is one the paper's own approximate numbers could not hide. flexwing's
    choice.
SAME_RANGE
    "outperform", "smaller / improved / diminished flight range": two ranges within 1 % of the
    control's are the same flight. The paper prints its ranges to the centimetre at best
    ("x ≈ 1.15 m", on a control range of about 1 m), so a difference below 1 % is below its
    own precision; a physical insignificance, far above the integration's accuracy (better
    than 1e-5 of a range).
SAME_ANGLE
    a descent angle higher or lower than another: by more than 1°, the spread the paper states
    for its own angles ("43 ± 1°", Chordwise-heterogeneous wings).
BUILT_RANGE
    the designs a family verdict uses: ratios L_r/L or W_r/W from 0.25 to 1, the range the
    paper's text supports. Its smallest quoted ratio is "0.25 ≲ L_r/L < 1" (Flight
    performance); chordwise it shows wings below "W_r/W < 0.4"; and a wing at 0.25 already
    stacks 1 + n/0.25 = 9 sheets in its thick part. The grid's designs below 0.25 (down to
    0.05, 41 sheets) are shown as sensitivity, never as the basis of a verdict. (The range is
    not read from any claim it then tests: the chordwise contrast of moments of inertia,
    ``design.I_order``, is judged on it, not used to set it.)
SAME_INERTIA
    two moments of inertia (or two ratios of them) within 3.8 % are the same: the paper gives
    its wings' mass as "m = 1.3 ± 0.05 g" (Experimental Design), and at a fixed layout a wing's
    moment of inertia is proportional to its mass, so a wing's I is known to ±0.05/1.3 = 3.8 %
    at best. A ratio of two wings' I carries both wings' spread (up to 7.7 %); the smaller,
    one-wing figure is used, so the tie is the narrower of the two. A value short of a
    threshold by less than this is a tie and satisfies it; the scorecard shows the verdict at
    half and double the threshold beside it (the tie itself is not scaled).
TUMBLES and the model's validity
    "All wings settled into an auto-rotating (tumbling) motion at quasi-constant rotation rate"
    (Experimental Design): every wing the paper built tumbled, so each of its sentences about
    those wings is a sentence about tumbling wings. A model's flight tumbles when it lands
    having turned at least ``MIN_HALF_TURNS`` half-turns (one full turn; the test of
    ``flight.all_tumble``). The one rule (``OUTSIDE_RULE``, applied to every claim row by
    ``flexwing.registry.claims``): a row's verdict is judged again with the flights that do not
    tumble in its model taken out of the sweeps it reads (``tumbling_only``). When that verdict
    differs from the one over all flights, or nothing is left to judge, the verdict rests on
    wings the model fails to tumble although the paper saw them tumble, and the row is
    "outside the model's validity"; when it is the same, the tumbling flights decide it and the
    verdict stands (the row's note says that non-tumbling flights are part of its evidence
    when they move its value). Designs outside the built range never decide a verdict
    (``BUILT_RANGE``), so the rule has no second clause for them.
SAME_TRANSIENT
    "longer / shorter transience" against the control: the paper measures a transient with a
    camera at 400 frames per second; one frame, 2.5 ms, is 1.6 % of its scaling transient
    tau_linear ≈ 0.16 s, and a transient ratio within that of 1 is a tie.
"""

from __future__ import annotations

import numpy as np

RESOLVABLE_DEFLECTION = 0.3e-3  # m: the wing's thickness h = (n + 1) h_f

#: Mechanisms a claim may be about, and the flexwing models that represent each. A claim whose
#: ``requires`` names a mechanism with no model is "not testable with this model": every
#: flexwing model is quasi-steady and quasi-two-dimensional (blade elements along the span,
#: each seeing a two-dimensional flow), so none carries a wingtip vortex or its downwash.
MECHANISMS = {
    "tip_vortex": {
        "what": "the wingtip vortex and the downwash-induced drag it brings, which the paper "
                "holds responsible for the gain of moderately tip-flexible wings",
        "models": (),
    },
}
SHARP_SLOPE_RATIO = 2.0
SIGNIFICANT = 0.10
SAME_RANGE = 0.01
OUTPERFORM_MARGIN = SAME_RANGE  # "outperform": a range more than SAME_RANGE above the control's
SAME_ANGLE = 1.0  # deg
SAME_TRANSIENT = (1 / 400) / 0.16
BUILT_RANGE = (0.25, 1.0)
SAME_INERTIA = 0.05 / 1.3  # relative: the paper's mass tolerance over its mass
#: The physical insignificances a registry row may name as its ``tie`` (relative).
TIES = {"SAME_INERTIA": SAME_INERTIA}

#: A flight tumbles when it lands having turned at least this many half-turns (one full turn).
MIN_HALF_TURNS = 2.0
#: The validity rule in words (the scorecard and the notes page print it).
OUTSIDE_RULE = ("the paper saw every wing tumble; a verdict that changes when the flights that "
                "do not tumble in the model (fewer than "
                f"{MIN_HALF_TURNS:g} half-turns before landing) are taken out, or that has "
                "nothing left to judge without them, rests on wings the model fails to tumble: "
                "outside the model's validity")

_whole_grid = [False]
_tumbling_only = [False]


def tumbles(status, half_turns) -> np.ndarray:
    """True for the flights that tumble: they land (``status`` "ok") having turned at least
    ``MIN_HALF_TURNS`` half-turns (a missing count, as in a sweep of the rigid model whose
    status already says it settles into tumbling, counts as tumbling)."""
    st = np.asarray(status, object)
    ht = np.asarray(half_turns, float)
    return (st == "ok") & np.where(np.isnan(ht), True, ht >= MIN_HALF_TURNS)


#: The tumbling tests the validity rule is shown under (half-turns before landing): half a
#: turn, flexwing's one full turn, and the chordwise tumbling test's six half-turns
#: (``flexwing.studies.detectors``), a sensitivity; ``MIN_HALF_TURNS`` decides.
TUMBLING_TESTS = (1.0, MIN_HALF_TURNS, 6.0)


class tumbling_test:
    """Context in which a flight tumbles from ``half_turns`` half-turns on (a sensitivity of
    the validity rule; flexwing's test is ``MIN_HALF_TURNS``)."""

    def __init__(self, half_turns: float):
        if not half_turns > 0:
            raise ValueError(f"half_turns = {half_turns!r} must be a positive number of "
                             "half-turns")
        self.n = float(half_turns)

    def __enter__(self):
        global MIN_HALF_TURNS
        self._before, MIN_HALF_TURNS = MIN_HALF_TURNS, self.n

    def __exit__(self, *exc):
        global MIN_HALF_TURNS
        MIN_HALF_TURNS = self._before


def only_tumbling() -> bool:
    """True inside :class:`tumbling_only`."""
    return _tumbling_only[0]


class tumbling_only:
    """Context in which the spanwise sweeps the registry reads keep only the flights that
    tumble (:func:`tumbles`); the others are marked as not flying: the validity rule's second
    look (``OUTSIDE_RULE``)."""

    def __enter__(self):
        self._before = _tumbling_only[0]
        _tumbling_only[0] = True

    def __exit__(self, *exc):
        _tumbling_only[0] = self._before


def built(ratio) -> np.ndarray:
    """True for the ratios inside ``BUILT_RANGE`` (all of them inside :func:`whole_grid`)."""
    r = np.asarray(ratio, float)
    if _whole_grid[0]:
        return np.ones(r.shape, bool)
    return (r >= BUILT_RANGE[0] - 1e-9) & (r <= BUILT_RANGE[1] + 1e-9)


class whole_grid:
    """Context in which family verdicts use every design of flexwing's grid (a sensitivity)."""

    def __enter__(self):
        self._before = _whole_grid[0]
        _whole_grid[0] = True

    def __exit__(self, *exc):
        _whole_grid[0] = self._before


def tip_displacement(deflection_deg: float, L_hat: float) -> float:
    """Tip displacement (m) of a pane of length L_hat deflected by ``deflection_deg`` (lab)."""
    return float(L_hat * np.sin(np.radians(deflection_deg)))


def bends(displacement: float, direction: str) -> bool:
    """True when ``displacement`` (m, > 0 up) is resolvable in ``direction`` ("up"/"down")."""
    if direction not in ("up", "down"):
        raise ValueError(f"direction = {direction!r} is not 'up' or 'down'")
    sign = 1.0 if direction == "up" else -1.0
    return sign * displacement > RESOLVABLE_DEFLECTION


def slope_ratio(x, y, split: float, steep: str = "below") -> float:
    """Mean abs(dy/dx) on the ``steep`` side of ``split`` over the mean on the other side.

    ``x`` must be increasing; each segment between consecutive points is assigned to a side by
    its midpoint."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 3 or np.any(np.diff(x) <= 0):
        raise ValueError(f"x must hold at least 3 increasing values; got {x.tolist()}")
    slope = np.abs(np.diff(y) / np.diff(x))
    mid = 0.5 * (x[1:] + x[:-1])
    below, above = slope[mid < split], slope[mid > split]
    if len(below) == 0 or len(above) == 0:
        raise ValueError(f"split = {split!r} leaves no segment on one side of x = {x.tolist()}")
    num, den = (below, above) if steep == "below" else (above, below)
    return float(num.mean() / den.mean()) if den.mean() > 0 else float("inf")


def is_sharp(ratio: float) -> bool:
    return ratio >= SHARP_SLOPE_RATIO


def monotonic_sign(x, y, floor: float = 0.0) -> int:
    """+1 if y increases at every step of increasing x, -1 if it decreases at every step,
    0 otherwise. Steps no larger than ``floor`` (the numerical noise floor of y) are ties and
    count for neither sign; at least one step must exceed it."""
    order = np.argsort(np.asarray(x, float))
    d = np.diff(np.asarray(y, float)[order])
    d = d[np.abs(d) > floor]
    if len(d) and np.all(d > 0):
        return 1
    if len(d) and np.all(d < 0):
        return -1
    return 0


def counter_step(x, y, sign: int) -> float:
    """The largest step of y against the trend ``sign`` (+1 rising, -1 falling) between
    consecutive x, in y's unit (0 when every step goes the trend's way): the continuous
    measure of a monotonic claim, compared with the noise floor."""
    order = np.argsort(np.asarray(x, float))
    d = np.diff(np.asarray(y, float)[order])
    return float(max(0.0, np.max(-sign * d))) if len(d) else 0.0
