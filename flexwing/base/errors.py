"""Named failures of a flight: what happened physically, when, and in what state.

A flight that cannot be completed raises one of these (never a bare NaN, never a bare state
vector). Every error carries the physics in its message and the data as attributes::

    FlightError                 base class
     |- HingeFolded             a hinged pane reached abs(gamma) = 90 deg: it folded onto the wing
     |- LeftPhysicalRange       the state became non-finite or left the models' physical range
     |                          (|v| <= SPEED_LIMIT, |thetadot| <= RATE_LIMIT)
     |- IntegratorGaveUp        the integrator could not advance (too stiff, too much work)
     '- DidNotLand              the wing had not fallen H by t_max

Attributes (``None`` where they do not apply)::

    t            time of the event (s)
    state        the state there, a tuple in SI
    state_names  the names of the state's entries (the model's STATE)
    quantity     LeftPhysicalRange: which quantity left its range ("speed", ...)
    limit        LeftPhysicalRange / HingeFolded: the bound it crossed (SI)

This module imports nothing from flexwing, so that models at any level can raise these.
"""

from __future__ import annotations

import math


def format_state(state, names=None) -> str:
    """``x = 0.1 m, z = -0.3 m, ...`` when the names are known, else a bracketed list."""
    if state is None:
        return "(unknown)"
    vals = [float(v) for v in state]
    if names is not None and len(names) == len(vals):
        return ", ".join(f"{n} = {v:.6g}" for n, v in zip(names, vals, strict=True))
    return "[" + ", ".join(f"{v:.6g}" for v in vals) + "]"


class FlightError(RuntimeError):
    """A flight that could not be completed. ``t``, ``state`` and ``state_names`` are data."""

    def __init__(self, message: str, *, t: float | None = None, state=None,
                 state_names=None, quantity: str | None = None, limit: float | None = None):
        super().__init__(message)
        self.t = None if t is None else float(t)
        self.state = None if state is None else tuple(float(v) for v in state)
        self.state_names = None if state_names is None else tuple(state_names)
        self.quantity = quantity
        self.limit = limit

    @property
    def state_dict(self) -> dict:
        """The state as ``{name: value}`` (names ``y0, y1, ...`` when unknown)."""
        if self.state is None:
            return {}
        names = self.state_names or tuple(f"y{i}" for i in range(len(self.state)))
        return dict(zip(names, self.state, strict=True))

    def __reduce__(self):  # picklable across worker processes, with its data
        return (_rebuild, (type(self), self.args[0] if self.args else "",
                           dict(t=self.t, state=self.state, state_names=self.state_names,
                                quantity=self.quantity, limit=self.limit)))


def _rebuild(cls, message, kwargs):
    return cls(message, **kwargs)



class HingeFolded(FlightError):
    """A moving pane rotated to abs(gamma) = 90 deg about its hinge: it folded onto the wing and
    the articulated model (small panes hinged to a rigid body) no longer applies."""

    @classmethod
    def at(cls, t, state, state_names=None, gamma_index: int = 6):
        gamma = float(state[gamma_index])
        return cls(f"the hinge folded: |gamma| reached 90 deg at t = {t:.6g} s (the moving "
                   f"panes turned {math.degrees(gamma):+.1f} deg about their hinge, folding onto "
                   f"the wing; the articulated model stops there); state: "
                   f"{format_state(state, state_names)}",
                   t=t, state=state, state_names=state_names, quantity="gamma",
                   limit=math.pi / 2)


class LeftPhysicalRange(FlightError):
    """The state became non-finite, or a speed or rate exceeded what a paper wing can reach."""


class IntegratorGaveUp(FlightError):
    """The ODE integrator could not advance the solution (typically a very stiff problem)."""


class DidNotLand(FlightError):
    """The wing had not fallen the release height by ``t_max``."""
