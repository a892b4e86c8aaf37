r"""The compiled integrator: Dormand and Prince's explicit Runge-Kutta method of order 8(5, 3).

Every registered flight model (:mod:`flexwing.base.compiled`) flies with this method, compiled
by numba together with the model's right-hand side, so that a flight runs without calling back
into Python. The method is that of ``scipy.integrate.solve_ivp(method="DOP853")``, with its
published coefficients (scipy's table ``dop853_coefficients``) and its error control:

* a step of size :math:`h` takes 12 stages; the error estimate combines the 5th- and 3rd-order
  embedded solutions, each component weighted by
  :math:`w_i = 1/(\mathrm{atol}_i + \mathrm{rtol}\max(\lvert y_i\rvert, \lvert y^{new}_i\rvert))`:

  .. math::

     \lVert e\rVert = \frac{h\,\lVert w\,e_5\rVert^2}
                          {\sqrt{N\,(\lVert w\,e_5\rVert^2 + 0.01\,\lVert w\,e_3\rVert^2)}};

* a step with :math:`\lVert e\rVert < 1` is accepted, and the next is
  :math:`h \min(10, 0.9\,\lVert e\rVert^{-1/8})` (no growth right after a rejection); a
  rejected step is retried with :math:`h \max(0.2, 0.9\,\lVert e\rVert^{-1/8})`;
* the first step is Hairer's estimate from the state and its derivative;
* the state between steps comes from the method's 7th-order dense output (three extra
  stages per step), so the output grid does not change the steps.

Every sum is an explicit loop in a fixed order (no BLAS), so that the arithmetic, and hence
every bit of a flight, does not depend on the CPU's vector kernels.

One source, several compiled copies. numba can keep on disk a function that calls a global
compiled function, but not one that receives it as an argument; so the integrator is written
once, here, between the two ``# --- integrator`` markers, around a global ``rhs``, and
:func:`generate` writes one copy per model (``flexwing/flight/_dop853_<model>.py``, which
import that model's ``rhs``). ``tests/test_dop853.py`` checks that every copy is current and
its accuracy on a problem with a known solution, and its agreement with LSODA on flights. Here
``rhs`` is a
point in free fall with an angle on a spring, so that this module runs and is tested on its own.

The function (compiled; its plain-Python form is :func:`flexwing.base.compiled.reference`):

* ``flight_grid(t0, y0, p, dt_out, t_max, H, rtol, atol, max_steps, speed_limit, rate_limit)``:
  the states on the grid :math:`t_k = t_0 + k\,\Delta t_{out}` (the last one at ``t_max``),
  stopping at the first grid point where the wing has fallen ``H`` or is out of
  the physical range (non-finite, faster than ``speed_limit``, turning faster than
  ``rate_limit``, a hinge folded); returns ``(T, Y, status, t, y)``, ``status`` 0 when it
  reached such a point or ``t_max``, 1 when the step fell below the resolution of ``t``, 2 after
  ``max_steps`` steps, and ``(t, y)`` where it stopped;
* the state at a time ``tb`` from ``(ta, ya)`` (for locating an event) is the last row of
  ``flight_grid(ta, ya, p, tb - ta, tb, inf, ...)``, from the dense output like every grid point.

``flight_grid`` is one function, written with loops and ``math`` only (no compiled
helpers, no array slices, no numpy functions): numba spends most of a first compilation
lowering the implementations of the operations a function uses, and this form compiles a copy
in about 4 s where the same method in helpers with numpy's functions took 8 to 16 s (measured).
A fresh checkout compiles the copies once (``make prefill`` does it first); later
processes load them from the disk cache.

What it changes against LSODA, the method used before: a flight takes 2 to 4 times less time
(the right-hand side is no longer called from Python), and its numbers move at the level of the
tolerance (a range by about 1e-7 m at ``rtol`` = 1e-8). ``make perturb`` flies everything again
with LSODA (``FLEXWING_PERTURB=lsoda``) and fails if a printed digit or a verdict moves. For the
added-mass model's Monte Carlo and chaotic estimates (the refit's posterior chain, the APW
regimes, the Lyapunov ensemble) another method gives another realisation, so those are printed
with their Monte Carlo error and compared within it (:mod:`flexwing.studies.added_mass`).
"""

from __future__ import annotations

import importlib
import math
import re
from pathlib import Path

import numpy as np
from scipy.integrate._ivp import dop853_coefficients as _dop  # the tableau (scipy is pinned)

from flexwing.base import compiled
from flexwing.base.compiled import jit

# --- integrator: header (a generated copy replaces this part with its model's import) ---


@jit
def rhs(t, y, p):
    """This module's own test problem, in a flight's state layout: a point falling freely,
    :math:`\\ddot x = 0`, :math:`\\ddot z = -p_1`, and an angle on a spring,
    :math:`\\ddot\\theta = -p_0 \\theta`."""
    return np.array([y[2], y[3], 0.0, -p[1], y[5], -p[0] * y[4]])


# --- integrator: body ---

_A = np.ascontiguousarray(_dop.A, dtype=np.float64)  # 16 x 16: 12 stages and 3 for dense output
_B = np.ascontiguousarray(_dop.B, dtype=np.float64)  # 12: the 8th-order solution
_C = np.ascontiguousarray(_dop.C, dtype=np.float64)  # 16: the stages' times
_E3 = np.ascontiguousarray(_dop.E3, dtype=np.float64)  # 13: 3rd-order error estimate
_E5 = np.ascontiguousarray(_dop.E5, dtype=np.float64)  # 13: 5th-order error estimate
_D = np.ascontiguousarray(_dop.D, dtype=np.float64)  # 4 x 16: the dense output
_SAFETY, _MIN_FACTOR, _MAX_FACTOR = 0.9, 0.2, 10.0
_EXPONENT = -1.0 / 8.0  # -1 / (order of the error estimator + 1)
_EPS = 2.220446049250313e-16  # the machine epsilon of a float64




@jit
def flight_grid(t0, y0, p, dt_out, t_max, H, rtol, atol, max_steps, speed_limit, rate_limit):
    """The states of ``rhs`` from ``(t0, y0)`` on the grid ``t0 + k dt_out`` up to ``t_max``,
    to the first grid point fallen ``H`` or out of the physical range: ``(T, Y, status, t,
    y)`` (see the module's docstring)."""
    n = y0.size
    cap = 1024
    T = np.empty(cap)
    Y = np.empty((cap, n))
    T[0] = t0
    for i in range(n):
        Y[0, i] = y0[i]
    k = 1
    t = t0
    y = np.empty(n)
    for i in range(n):
        y[i] = y0[i]
    f = rhs(t, y, p)
    K = np.empty((16, n))  # 12 stages, the derivative at the new state, 3 dense-output stages
    F = np.empty((7, n))  # the dense output's coefficients
    yy = np.empty(n)
    y_new = np.empty(n)
    # the first step (Hairer's estimate, as scipy's select_initial_step for order 7)
    d0, d1 = 0.0, 0.0
    for i in range(n):
        scale = atol[i] + abs(y[i]) * rtol
        u, v = y[i] / scale, f[i] / scale
        d0 += u * u
        d1 += v * v
    d0, d1 = math.sqrt(d0 / n), math.sqrt(d1 / n)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, t_max - t0)
    for i in range(n):
        yy[i] = y[i] + h0 * f[i]
    f1 = rhs(t + h0, yy, p)
    d2 = 0.0
    for i in range(n):
        scale = atol[i] + abs(y[i]) * rtol
        v = (f1[i] - f[i]) / scale
        d2 += v * v
    d2 = math.sqrt(d2 / n) / h0
    h1 = max(1e-6, h0 * 1e-3) if (d1 <= 1e-15 and d2 <= 1e-15) else (0.01 / max(d1, d2)) ** 0.125
    h_abs = min(100.0 * h0, h1, t_max - t0)
    steps = 0
    while True:
        # one accepted step from (t, y), of size h
        rejected = False
        min_step = 10.0 * _EPS * abs(t)  # 10 units in the last place of t
        while True:
            if h_abs < min_step:
                return T[:k], Y[:k], 1, t, y
            if steps >= max_steps:
                return T[:k], Y[:k], 2, t, y
            steps += 1
            h = h_abs
            for i in range(n):
                K[0, i] = f[i]
            for s in range(1, 13):  # the 12 stages, then (s = 12) the new state
                for i in range(n):
                    acc = 0.0
                    for j in range(s):
                        acc += (_A[s, j] if s < 12 else _B[j]) * K[j, i]
                    yy[i] = y[i] + h * acc
                if s < 12:
                    fs = rhs(t + _C[s] * h, yy, p)
                    for i in range(n):
                        K[s, i] = fs[i]
            fs = rhs(t + h, yy, p)
            for i in range(n):
                y_new[i] = yy[i]
                K[12, i] = fs[i]
            e5, e3 = 0.0, 0.0
            for i in range(n):
                scale = atol[i] + max(abs(y[i]), abs(y_new[i])) * rtol
                a5, a3 = 0.0, 0.0
                for j in range(13):
                    a5 += _E5[j] * K[j, i]
                    a3 += _E3[j] * K[j, i]
                a5, a3 = a5 / scale, a3 / scale
                e5 += a5 * a5
                e3 += a3 * a3
            err = 0.0 if (e5 == 0.0 and e3 == 0.0) else h * e5 / math.sqrt((e5 + 0.01 * e3) * n)
            if err < 1.0:
                factor = _MAX_FACTOR if err == 0.0 else min(_MAX_FACTOR,
                                                             _SAFETY * err ** _EXPONENT)
                h_abs = h * (min(1.0, factor) if rejected else factor)
                break
            # rejected (a non-finite stage gives err = nan: shrink as far as allowed)
            h_abs = h * (_MIN_FACTOR if err != err else
                         max(_MIN_FACTOR, _SAFETY * err ** _EXPONENT))
            rejected = True
        t_new = t + h
        t_k = min(t0 + k * dt_out, t_max)
        if t_k <= t_new:
            # the dense output of the step: 3 more stages, then the 7 coefficients
            for s in range(13, 16):
                for i in range(n):
                    acc = 0.0
                    for j in range(s):
                        acc += _A[s, j] * K[j, i]
                    yy[i] = y[i] + h * acc
                fs = rhs(t + _C[s] * h, yy, p)
                for i in range(n):
                    K[s, i] = fs[i]
            for i in range(n):
                dy = y_new[i] - y[i]
                F[0, i] = dy
                F[1, i] = h * K[0, i] - dy
                F[2, i] = 2.0 * dy - h * (K[12, i] + K[0, i])
                for r in range(4):
                    acc = 0.0
                    for j in range(16):
                        acc += _D[r, j] * K[j, i]
                    F[3 + r, i] = h * acc
            while t_k <= t_new:
                if k == cap:
                    cap *= 2
                    T2 = np.empty(cap)
                    Y2 = np.empty((cap, n))
                    for r in range(k):
                        T2[r] = T[r]
                        for i in range(n):
                            Y2[r, i] = Y[r, i]
                    T, Y = T2, Y2
                T[k] = t_k
                x = (t_k - t) / h
                for i in range(n):
                    v = 0.0
                    for r in range(7):
                        v += F[6 - r, i]
                        v *= x if r % 2 == 0 else 1.0 - x
                    Y[k, i] = v + y[i]
                k += 1
                # the flight ends at a grid point fallen H or out of the physical range
                z = Y[k - 1]
                stop = t_k >= t_max or z[1] <= -H
                stop = stop or math.hypot(z[2], z[3]) > speed_limit or abs(z[5]) > rate_limit
                stop = stop or (n > 6 and abs(z[6]) >= np.pi / 2)
                for i in range(n):
                    stop = stop or not math.isfinite(z[i])
                if stop:
                    return T[:k], Y[:k], 0, t_new, y_new
                t_k = min(t0 + k * dt_out, t_max)
        t = t_new
        for i in range(n):
            y[i] = y_new[i]
            f[i] = K[12, i]


# --- integrator: end ---

_HERE = Path(__file__).resolve().parent
_MARK_BODY, _MARK_END = "# --- integrator: body ---\n", "# --- integrator: end ---\n"


def solver(rhs):
    """``flight_grid`` of the copy for a registered model's ``rhs`` (compiled, or its
    plain-Python form with ``FLEXWING_COMPILED=0``); None for any other function."""
    if rhs not in compiled.REGISTRY:
        return None
    name = rhs.py_func.__module__
    try:
        mod = importlib.import_module(f"flexwing.flight.{copy_path(name).stem}")
    except ModuleNotFoundError:
        raise RuntimeError(f"{name} is registered but has no compiled integrator: run "
                           "`python -m flexwing.flight.dop853`") from None
    return mod.flight_grid if compiled.use_compiled() else compiled.reference(mod.flight_grid)


def warm_up(modules) -> None:
    """Compile (or load from the disk cache) the copies of the model modules ``modules``, for
    the types of their ``example_params()``, as the flights call them."""
    for mod in modules:
        n = len(mod.STATE)
        solver(mod.rhs)(0.0, np.zeros(n), mod.example_params(), 1e-3, 1e-3, np.inf, 1e-8,
                        np.full(n, 1e-10), 10, np.inf, np.inf)


def copy_path(model_module: str) -> Path:
    """Where the copy for model module ``flexwing.models.X`` lives."""
    return _HERE / f"_dop853_{model_module.rsplit('.', 1)[-1]}.py"


def copy_text(model_module: str) -> str:
    """The text of the generated copy of the integrator for ``model_module``."""
    src = Path(__file__).read_text()
    body = src[src.index(_MARK_BODY) + len(_MARK_BODY):src.index(_MARK_END)]
    return (f'"""The compiled integrator of {model_module}: generated by\n'
            f"``python -m flexwing.flight.dop853`` from :mod:`flexwing.flight.dop853`; "
            'do not edit."""\n\n'
            "import math\n\n"
            "import numpy as np\n"
            "from scipy.integrate._ivp import dop853_coefficients as _dop\n\n"
            "from flexwing.base.compiled import jit\n"
            f"from {model_module} import rhs\n\n"
            + re.sub(r"\n{3,}", "\n\n\n", body).strip() + "\n")


def generate(modules) -> list[Path]:
    """Write the copies for ``modules`` (module names) that are missing or out of date."""
    written = []
    for name in modules:
        path, text = copy_path(name), copy_text(name)
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
            written.append(path)
    return written


if __name__ == "__main__":  # pragma: no cover
    from flexwing import models

    for path in generate([m.module.__name__ for m in models.FLIGHT.values()]):
        print(f"wrote {path}")
