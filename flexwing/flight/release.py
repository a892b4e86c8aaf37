r"""The release height H, inferred from the paper's quoted glides.

The paper does not state H. :func:`release_height_estimates` infers it from the four
(descent angle, range) pairs quoted in "Flight performance". A wing that glides at its terminal
angle :math:`\beta` covers x = H_glide :math:`/ \tan(\beta)`, so each pair gives a glide height
H_glide = :math:`x \tan(\beta)`; the four agree to 4 % (0.90-0.93 m) and flexwing takes their mean
(:func:`glide_height`). But a wing released edge-on first drops almost freely before it tumbles:
in the rigid model, the control's terminal glide line meets x = 0 at a depth d below the release
point (:func:`transient_drop`). The release height is H = H_glide + d
(``release_height(correct_transient=True)``, the default); H_glide alone is available for
comparison. This is the only place H is set; :func:`flexwing.flight.simulate.fly` flies from it
unless it is given another H.
"""

from __future__ import annotations

import functools

import numpy as np

from flexwing.base.cache import persistent
from flexwing.flight import integration, metrics
from flexwing.models import rigid
from flexwing.paper import designs, quoted

#: The registry rows that hold the quoted (:math:`\beta`, range) pairs used to infer H (read through
#: flexwing.paper.quoted, so that this layer never imports the registry).
H_SOURCES = quoted.H_SOURCES

#: Release height (m) of the flight that measures the transient drop: deep enough for the
#: control to settle on its terminal glide.
TRANSIENT_FALL = 6.0


def release_height_estimates(leave_out: str | None = None) -> dict[str, float]:
    r""":math:`H = x \tan(\beta)` (m) for each quoted (:math:`\beta`, range) pair, optionally
    without the pair of wing ``leave_out`` ("flight.control", "flight.tips075", ...; for the
    leave-one-out check)."""
    est = quoted.glide_heights()
    if leave_out is not None:
        if leave_out not in est:
            raise ValueError(f"leave_out = {leave_out!r} is not one of {sorted(est)}")
        est = {k: v for k, v in est.items() if k != leave_out}
    return est


def glide_height(leave_out: str | None = None) -> float:
    """H_glide (m): the mean of :func:`release_height_estimates`."""
    est = release_height_estimates(leave_out)
    return sum(est.values()) / len(est)


@functools.cache
@persistent  # one flight, read by every chapter through the release height
def transient_drop() -> float:
    """d (m): depth at x = 0 of the control's terminal glide line, from the rigid model."""
    wing = designs.control()
    p = rigid.params(wing)
    t, Y, _ = integration.integrate(rigid.rhs, rigid.initial_state(wing.paper), p,
                                    H=TRANSIENT_FALL, atol=np.array(rigid.ATOL))
    df = integration.frame(t, Y, p, rigid)
    return -metrics.terminal(df, wing.W, wing.V_g)["glide_intercept"]


def release_height(correct_transient: bool = True, leave_out: str | None = None) -> float:
    """Release height H (m) = H_glide + d (or H_glide alone); see the module docstring.
    ``leave_out`` drops one quoted pair from H_glide (the leave-one-out check of the range
    predictions)."""
    return glide_height(leave_out) + (transient_drop() if correct_transient else 0.0)
