r"""One source, two forms: how a model's right-hand side is compiled.

A model writes its right-hand side once, in plain Python that numba can compile, with its
parameters in a :class:`typing.NamedTuple` so that the physics reads like the paper::

    from typing import NamedTuple
    import numpy as np
    from flexwing.base.compiled import jit, register

    class Params(NamedTuple):          # fields: float, int, bool or 1-D float arrays
        m: float                       # mass (kg)
        ...

    @jit
    def rhs(t, y, p):                  # y: float array; returns a new float array
        ... p.m ...
        return np.array([...])

    @jit
    def rhs_rows(t, Y, p):             # optional: rhs at every output row, in one call
        out = np.empty_like(Y)
        for i in range(len(t)):
            out[i] = rhs(t[i], Y[i], p)
        return out

    @jit
    def rhs_jacobian(t, y, p):         # optional: d rhs / d y for LSODA's stiff steps
        f0, J, yy = rhs(t, y, p), np.empty((len(y), len(y))), y.copy()
        for j in range(len(y)):
            h = difference_step(y[j])
            yy[j] = y[j] + h
            J[:, j] = (rhs(t, yy, p) - f0) / h
            yy[j] = y[j]
        return J

    register(rhs, rows=rhs_rows, jacobian=rhs_jacobian)

``@jit`` is ``numba.njit(cache=True)``: the first call in a fresh checkout compiles the machine
code and writes it next to the source (``__pycache__``); later processes load it in
milliseconds, and a changed source file is recompiled. Functions that ``rhs`` calls (such as
:func:`flexwing.models.aero.lift_drag`) are ``@jit`` too and are imported by name (``from ..aero
import lift_drag``), so that :func:`reference` can swap them for their Python forms. A model
generated from sympy writes the same pieces (``Params``, ``rhs``, ``register``) from its
expressions into a module (for instance with ``sympy.pycode`` for the arithmetic).

The two forms of the one source:

* compiled: ``rhs`` itself (a numba dispatcher), or the entry :func:`entry` returns;
* reference: ``reference(rhs)``, the plain-Python function numba compiled (``rhs.py_func``) with
  every compiled function it calls replaced, recursively, by its own plain-Python form. The tests
  compare the two on random states; ``make bench`` uses it as the pure-Python baseline.

Which form :func:`flexwing.flight.integration.integrate` uses is set by the environment variable
``FLEXWING_COMPILED`` (default ``1``; ``0`` runs everything on the reference form, in this
process and in the worker processes it starts).

How a flight uses these. :mod:`flexwing.flight.dop853` compiles a copy of its integrator
around each flying model's ``rhs``, so that a flight runs in compiled code from release to
landing; the functions below serve scipy's LSODA, which integrates any other function, and every
flight under ``FLEXWING_PERTURB=lsoda`` (the perturbation test's other method).

The Jacobian. In its stiff (BDF) mode LSODA needs d rhs / d y; left to itself it builds it by
forward differences, with one Python call per state component. ``rhs_jacobian`` builds the
same kind of forward-difference Jacobian inside compiled code, in one call (steps from
:func:`difference_step`); its reference form is used on the reference path, so
both paths run the same algorithm. It changes the Newton iterations, not the error control: a
flight moves by less than the integration tolerance. ``rhs_rows`` and ``rhs_jacobian`` are
written out in each model rather than shared, because numba cannot keep on disk a function
that receives another compiled function as an argument, nor one made inside a factory.

LSODA's callback. LSODA calls the right-hand side thousands of times per flight, from
Python. Calling a numba dispatcher first works out the types of its arguments, which for a
NamedTuple of 20 fields costs more than the arithmetic; :func:`entry` looks the compiled
function up once per flight, for the exact types of ``(t, y, p)``, and hands LSODA that
function, which only unpacks its arguments.

A model is flown with ``integration.integrate(module.rhs, y0, module.params(...), H=...)``; its
state must start ``[x, z, v_x, v_z, theta, thetadot, ...]``. ``tests/test_compiled.py``
compares the two forms of every model in :data:`flexwing.models.COMPILED`, the table a new
model joins. This module imports nothing from flexwing: the models stand on it.
"""

from __future__ import annotations

import os
import types

import numba
import numpy as np

#: registered rhs dispatcher -> (rows function or None, jacobian function or None)
REGISTRY: dict = {}
_REFERENCES: dict = {}
_JACOBIANS: dict = {}  # integrand handed to odeint -> its Jacobian


def jit(fn):
    """``numba.njit(cache=True)``: compiled once per signature, kept on disk."""
    return numba.njit(cache=True)(fn)


def is_compiled(fn) -> bool:
    return isinstance(fn, numba.core.dispatcher.Dispatcher)


def reference(fn):
    """The plain-Python form of a compiled function: its ``py_func`` with every compiled
    function among its globals replaced by that function's plain-Python form (recursively).
    Anything else is returned as it is."""
    if not is_compiled(fn):
        return fn
    if fn in _REFERENCES:
        return _REFERENCES[fn]
    py = fn.py_func
    glb = dict(py.__globals__)
    _REFERENCES[fn] = py  # provisional, in case of recursion
    for name in py.__code__.co_names:
        if is_compiled(glb.get(name)):
            glb[name] = reference(glb[name])
    ref = types.FunctionType(py.__code__, glb, py.__name__, py.__defaults__, py.__closure__)
    ref.__doc__, ref.__qualname__ = py.__doc__, py.__qualname__
    _REFERENCES[fn] = ref
    return ref


def register(rhs, rows=None, jacobian=None) -> None:
    """Declare a model's compiled ``rhs`` (and its optional ``rows`` and ``jacobian``)."""
    for name, fn in (("rhs", rhs), ("rows", rows), ("jacobian", jacobian)):
        if fn is not None and not is_compiled(fn):
            raise TypeError(f"register: {name} = {fn!r} is not a compiled (@jit) function")
    REGISTRY[rhs] = (rows, jacobian)


@jit
def difference_step(y_j):
    """Forward-difference step for a state component: ``h = sqrt(eps) max(abs(y_j), 1)``."""
    return 1.4901161193847656e-08 * max(abs(y_j), 1.0)


def use_compiled() -> bool:
    """False when ``FLEXWING_COMPILED=0`` (everything runs on the reference form)."""
    flag = os.environ.get("FLEXWING_COMPILED", "1").strip().lower()
    if flag not in ("0", "1", "false", "true", "no", "yes", "off", "on", ""):
        raise ValueError(f"FLEXWING_COMPILED = {flag!r}; the allowed values are 0 and 1")
    return flag not in ("0", "false", "no", "off")


def _type_key(a):
    """What numba's type of ``a`` depends on, cheap to compute (``numba.typeof`` of a 20-field
    parameter tuple costs as much as a few dozen right-hand-side calls, once per flight)."""
    if isinstance(a, np.ndarray):
        return (np.ndarray, a.dtype.str, a.ndim, a.flags.c_contiguous, a.flags.f_contiguous,
                a.flags.writeable, a.flags.aligned)
    if isinstance(a, tuple):
        return (type(a), tuple(_type_key(v) for v in a))
    return type(a)


_ENTRIES: dict = {}


def entry(fn, *args):
    """The compiled function of dispatcher ``fn`` for the exact types of ``args`` (compiled or
    loaded from the disk cache if needed); calling it skips numba's per-call type dispatch.
    Falls back to ``fn`` itself if this numba does not expose its compiled entries."""
    try:
        key = (fn, tuple(_type_key(a) for a in args))
        found = _ENTRIES.get(key)
        if found is not None:
            return found
        sig = tuple(numba.typeof(a) for a in args)
        cres = fn.overloads.get(sig)
        if cres is None:
            fn.compile(sig)
            cres = fn.overloads[sig]
        _ENTRIES[key] = cres.entry_point
        return cres.entry_point
    except (AttributeError, KeyError, TypeError):  # pragma: no cover - numba internals moved
        return fn


def form(rhs):
    """``rhs`` as it should run now: itself, or its reference with ``FLEXWING_COMPILED=0``."""
    return rhs if use_compiled() else reference(rhs)


def integrand(rhs, p, y0):
    """The function to hand scipy's ``odeint(f, y0, ts, args=(p,), tfirst=True)``, which
    always passes a float ``t`` and a contiguous float array ``y``: a registered model's
    compiled entry for those types and ``p`` (or, with ``FLEXWING_COMPILED=0``, its reference
    form); any other function as it is. (For other integrators use :func:`form`.)"""
    if rhs not in REGISTRY:
        return rhs
    jac = REGISTRY[rhs][1]
    if not use_compiled():
        f = reference(rhs)
        if jac is not None:
            _JACOBIANS[f] = reference(jac)
        return f
    y = np.ascontiguousarray(y0, dtype=float)
    f = entry(rhs, 0.0, y, p)
    if jac is not None:
        _JACOBIANS[f] = entry(jac, 0.0, y, p)
    return f


def jacobian(f):
    """The Jacobian that goes with an :func:`integrand` (``odeint``'s ``Dfun``), or None."""
    try:
        return _JACOBIANS.get(f)
    except TypeError:  # an unhashable callable
        return None


def derivatives(rhs, t, Y, p) -> np.ndarray:
    """``rhs`` at every row of ``Y`` (times ``t``): an array shaped like ``Y``."""
    t = np.ascontiguousarray(t, dtype=float)
    Y = np.ascontiguousarray(Y, dtype=float)
    if len(t) == 0:
        return np.empty_like(Y)
    rows = REGISTRY.get(rhs, (None, None))[0]
    compiled = rhs in REGISTRY and use_compiled()
    if compiled and rows is not None:
        return rows(t, Y, p)
    f = entry(rhs, 0.0, Y[0], p) if compiled else reference(rhs)
    return np.array([f(ti, yi, p) for ti, yi in zip(t, Y, strict=True)], dtype=float)
