"""The force laws and the mechanical models: the lift, drag and hinge laws (:mod:`.aero`,
:mod:`.stiffness`), one module per mechanical model and the table that names the models.

The models:
:mod:`.rigid` (the paper's tumbling plate), :mod:`.articulated` (the paper's hinged wing),
:mod:`.one_hinge` (a clamped flexible part ringing in still air), :mod:`.coupled` (the hinged
wing with the mass matrix of its multibody mechanics) and :mod:`.added_mass` (the rigid plate with
the air's added mass).

Each model module exposes

* ``STATE`` (names of the state's components) and, for flight models, ``ATOL`` (per state);
* ``Params``, a ``typing.NamedTuple`` of the model's parameters, and ``params(...)`` that builds
  it (validating its inputs);
* ``rhs(t, y, p)``, compiled by numba from plain Python (``@compiled.jit``) and registered with
  ``compiled.register(rhs, rows=...)``; ``compiled.reference(rhs)`` is the same source run as
  plain Python (the tests' reference and ``make bench``'s baseline);
* ``example_params()`` (for compiling ahead and for the tests) and, for flight models,
  ``initial_state(paper)``.

How a new model plugs in (compiled, tested against its reference, flown by
``integration.integrate``) is written out in :mod:`flexwing.base.compiled`; it is then added to
:data:`COMPILED` and, if it flies, to :data:`FLIGHT`, which is the only list of models that
:func:`flexwing.flight.simulate.fly`, the compile-ahead (:func:`warm_up`) and the tests read.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from types import ModuleType

import numpy as np

from flexwing.base import compiled
from flexwing.models import added_mass, articulated, coupled, one_hinge, rigid


@dataclass(frozen=True)
class FlightModel:
    """How :func:`flexwing.flight.simulate.fly` builds a model's parameters.

    ``takes``: the settings of ``fly`` the model's ``params`` receives (by keyword);
    ``fixed``: settings the model does not let vary, {name: (the one allowed value, why)};
    ``hinged``: the model has a hinge (``gamma``, ``gammadot`` in its state);
    ``options``: ``fly``'s ``model_options`` go to its ``params`` too."""

    module: ModuleType
    takes: tuple[str, ...]
    fixed: dict = field(default_factory=dict)
    hinged: bool = False
    options: bool = False


#: The models a wing can be flown with, by the name ``fly(model=...)`` takes.
FLIGHT: dict[str, FlightModel] = {
    "rigid": FlightModel(rigid, takes=("I",)),
    "articulated": FlightModel(articulated, hinged=True,
                               takes=("n_quad", "I", "stiffness_factor", "hinge_terms",
                                      "induced_drag_cut")),
    "coupled": FlightModel(coupled, hinged=True,
                           takes=("n_quad", "stiffness_factor", "induced_drag_cut"),
                           fixed={"hinge_terms": (None, "the coupled model derives its own "
                                                  "hinge terms"),
                                  "I": (None, "the coupled model takes its inertia from the "
                                        "panes' mass layout")},
                           options=True),
    "added_mass": FlightModel(added_mass, takes=("I",), options=True),
}

#: Every module whose compiled ``rhs`` follows the convention above (flight models and the
#: one-hinge model of the stiffness measurement).
COMPILED: tuple[ModuleType, ...] = (rigid, articulated, one_hinge, coupled, added_mass)


def warm_up() -> float:
    """Compile (or load from the disk cache) every model's rhs and rows functions for its
    ``example_params()``; returns the seconds taken. In a fresh checkout this is the cold
    compile time that ``make bench`` reports."""
    t0 = time.perf_counter()
    for mod in COMPILED:
        p = mod.example_params()
        y = np.zeros(len(mod.STATE))
        compiled.entry(mod.rhs, 0.0, y, p)(0.0, y, p)
        compiled.derivatives(mod.rhs, np.zeros(1), y[None, :], p)
    return time.perf_counter() - t0
