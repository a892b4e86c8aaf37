r"""Integrate a model from release until the wing has fallen the release height H.

Two integrators, one set of events. A registered model (:mod:`flexwing.base.compiled`) flies
with :mod:`flexwing.flight.dop853`, Dormand and Prince's explicit 8th-order Runge-Kutta method,
compiled together with the model's right-hand side, in one call per flight: it steps from the
release and writes the states on a fixed output grid of step ``dt_out`` from its dense output,
until the first grid point below the ground (or out of the physical range). Any other
``rhs(t, y, p)``, and every flight under ``FLEXWING_PERTURB=lsoda``, is integrated by LSODA
(``scipy.integrate.odeint``, a variable-order Adams/BDF method that switches to its stiff form
by itself) in 1 s chunks on the same grid; a chunk is integrated first only up to a generous
guess of the landing (``_landing_guess``; the same numbers, bit for bit, as the whole chunk).
The two methods agree to the tolerance (``make perturb`` checks that no printed digit moves).

Events are exact, whatever ``dt_out``: the landing z = -H (and a hinge
reaching :math:`\lvert \gamma\rvert = 90^\circ`) is bracketed between two grid points, a first guess
is the root of the cubic Hermite interpolant of z (slopes :math:`v_z`), and the guess is refined by
Newton steps on the integrated solution itself (re-integrating from the grid point before the event
each time, by the same method, bisection as a safeguard) until abs(z + H) < ``EVENT_TOL``
(1e-9 m; 1e-9 rad for the hinge).
:func:`integrate` returns the output grid, the states and whether the wing landed;
:func:`frame` makes the table of a flight (state, angle of attack, speed, accelerations).

Failures are named (:mod:`flexwing.base.errors`): ``HingeFolded``, ``LeftPhysicalRange`` and
``IntegratorGaveUp``, subclasses of ``FlightError``, each with the time and the state as data.

This module knows no design and no default: :mod:`flexwing.flight.simulate` builds a model's
parameters from a wing and flies it (``fly``), :mod:`flexwing.flight.release` sets H.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pandas as pd
from scipy.integrate import ODEintWarning, odeint
from scipy.optimize import brentq

from flexwing.base import compiled, perturb, validate
from flexwing.base.errors import HingeFolded, IntegratorGaveUp, LeftPhysicalRange, format_state
from flexwing.flight import dop853
from flexwing.models import articulated, rigid

#: Default accuracy: range converged to better than 1 mm (see tests/test_rigid.py).
RTOL = 1e-8
DT_OUT = 1e-3  # s, output grid
SPEED_LIMIT = 100.0  # m/s; a wing beyond this has left the physical range
RATE_LIMIT = 1.0e4  # rad/s
EVENT_TOL = 1e-9  # m (landing) or rad (hinge fold): how exactly events are located
#: Most steps the compiled integrator takes in one flight (a flight of 30 s at the stiffest hinge
#: the articulated model is flown with, ``simulate.MAX_STIFFNESS_FACTOR``, takes fewer).
MAX_STEPS = 5_000_000


def state_names(n):
    """Names of a state vector of length n (rigid: 6, articulated: 8)."""
    names = rigid.STATE if n == len(rigid.STATE) else articulated.STATE
    return names if len(names) == n else None


def _check_state(ts, ys, t0):
    r"""Raise a named FlightError at the first output row that is non-finite or unphysical.

    Returns the index of the first row where a hinged pane has folded
    :math:`(\lvert \gamma\rvert \ge 90^\circ)`, or None: the caller locates that event exactly (see
    :func:`_locate_event`)."""
    names = state_names(ys.shape[1])
    bad_nan = ~np.all(np.isfinite(ys), axis=1)
    speed = np.hypot(ys[:, 2], ys[:, 3])
    bad_speed, bad_rate = speed > SPEED_LIMIT, np.abs(ys[:, 5]) > RATE_LIMIT
    folded = np.abs(ys[:, 6]) >= math.pi / 2 if ys.shape[1] > 6 else np.zeros(len(ts), bool)
    bad = np.nonzero(bad_nan | bad_speed | bad_rate | folded)[0]
    if not bad.size:
        return None
    k = bad[0]
    if folded[k] and not bad_nan[k]:
        return k
    if bad_nan[k]:
        what, quantity, limit = "its state became non-finite (NaN or infinite)", "state", None
    elif bad_speed[k]:
        what = (f"the speed reached {speed[k]:.4g} m/s, beyond the {SPEED_LIMIT:g} m/s a paper "
                "wing can reach (the forces have run away)")
        quantity, limit = "speed", SPEED_LIMIT
    else:
        what = (f"the tumbling rate reached {ys[k, 5]:.4g} rad/s, beyond the {RATE_LIMIT:g} rad/s"
                " a paper wing can reach (the torques have run away)")
        quantity, limit = "thetadot", RATE_LIMIT
    raise LeftPhysicalRange(f"the wing left the physical range as {what} at t = {ts[k]:.6g} s "
                            f"(integrating from t = {t0:.6g} s); state: "
                            f"{format_state(ys[k], names)}",
                            t=ts[k], state=ys[k], state_names=names, quantity=quantity,
                            limit=limit)


def format_flight_state(y):
    """The state ``y`` of a flight model, each component named."""
    return format_state(y, state_names(len(np.asarray(y).ravel())))


def _odeint(f, y0, ts, p, rtol, atol):
    names = state_names(len(y0))
    with warnings.catch_warnings():
        warnings.simplefilter("error", ODEintWarning)
        try:
            jac = compiled.jacobian(f)
            ys, info = odeint(f, y0, ts, args=(p,), Dfun=jac, tfirst=True,
                              rtol=rtol, atol=atol, full_output=True, mxstep=200000)
        except ODEintWarning as exc:
            raise IntegratorGaveUp(
                f"the integrator gave up between t = {ts[0]:.6g} s and {ts[-1]:.6g} s "
                f"(LSODA: {str(exc).strip()}); this usually means the equations are too stiff "
                "to resolve, e.g. a hinge far stiffer than the tumbling (large E or "
                f"stiffness_factor), or tolerances too tight; state at the start: "
                f"{format_state(y0, names)}", t=ts[0], state=y0, state_names=names) from None
    if info["message"] != "Integration successful.":
        raise IntegratorGaveUp(f"the integrator gave up after t = {ts[0]:.6g} s (LSODA: "
                               f"{info['message']}); state: {format_state(y0, names)}",
                               t=ts[0], state=y0, state_names=names)
    return ys


#: The integrators ``integrate(method=...)`` takes (None: the default, see :func:`integrate`).
METHODS = ("dop853", "lsoda")


def integrate(rhs, y0, p, *, H, t_max=30.0, rtol=RTOL, atol=1e-10, dt_out=DT_OUT, chunk=1.0,
              method=None):
    r"""Integrate ``rhs`` from ``y0`` until ``y[1] = z = -H``; returns (t, Y, landed).

    Every model's state starts :math:`[x, z, v_x, v_z, \theta, \dot\theta, \ldots]`. A model
    registered with :mod:`flexwing.base.compiled` runs compiled, by :mod:`flexwing.flight.dop853`
    (or, with ``FLEXWING_COMPILED=0``, the same method in plain Python on its reference form);
    any other ``rhs(t, y, p)`` is integrated by LSODA (in chunks of ``chunk`` s), called as it
    is. ``method`` ("dop853" or "lsoda") picks one for a
    registered model; None takes the default. Under ``FLEXWING_PERTURB``
    (:mod:`flexwing.base.perturb`) the start and the tolerance move, or (``lsoda``) the default
    is LSODA for every model."""
    H, t_max, rtol, atol, dt_out = validate.integration_settings(
        H=H, t_max=t_max, rtol=rtol, atol=atol, dt_out=dt_out, n_state=len(y0))
    if method is not None:
        validate.choice("method", method, METHODS)
    y0, rtol = perturb.state(y0), perturb.rtol(rtol)
    if method is None:
        method = "lsoda" if perturb.lsoda() else "dop853"
    flight_grid = dop853.solver(rhs) if method == "dop853" else None
    if flight_grid is None:
        return _integrate_lsoda(rhs, y0, p, H, t_max, rtol, atol, dt_out, chunk)
    atol = np.ascontiguousarray(np.broadcast_to(np.asarray(atol, float), y0.shape))
    ts, ys, status, t_s, y_s = flight_grid(0.0, y0, p, dt_out, t_max, H, rtol, atol, MAX_STEPS,
                                           SPEED_LIMIT, RATE_LIMIT)
    if status:
        _gave_up(status, t_s, y_s)
    landing = _grid_landing(_dop853_advance(flight_grid, p), ts, ys, 0.0, H, rtol, atol)
    if landing is None:
        return ts, ys, False
    k, t_land, y_land = landing
    return np.append(ts[:k], t_land), np.vstack([ys[:k], y_land]), True


def _grid_landing(advance, ts, ys, t0, H, rtol, atol):
    """The events on a stretch of grid ``ts`` (from ``t0``): the states up to the first point
    below the ground are checked (a hinge fold or a state out of the physical range raises,
    located by ``advance``); returns (k, t, y) of the landing between points k - 1 and k, or
    None when no point is below the ground."""
    below = np.nonzero(ys[1:, 1] <= -H)[0]
    n = below[0] + 2 if below.size else len(ts)  # rows up to the first one below ground
    k_fold = _check_state(ts[:n], ys[:n], t0)
    if k_fold is not None:
        _raise_fold(advance, ts, ys, k_fold, rtol, atol)
    if not below.size:
        return None
    k = below[0] + 1
    return (k, *_locate_event(advance, ts[k - 1], ys[k - 1], ts[k], ys[k], _landing(H),
                              rtol, atol))


def _gave_up(status, t, y):
    names = state_names(len(y))
    why = ("its step fell below the resolution of the time" if status == 1 else
           f"it took {MAX_STEPS} steps")
    raise IntegratorGaveUp(
        f"the integrator (DOP853) gave up at t = {t:.6g} s: {why}; this usually means the "
        "equations are too stiff to resolve, e.g. a hinge far stiffer than the tumbling (large "
        f"E or stiffness_factor), or tolerances too tight; state there: "
        f"{format_state(y, names)}", t=t, state=np.asarray(y), state_names=names)


def _dop853_advance(flight_grid, p):
    """advance(ta, ya, tb, rtol, atol): the state at tb from (ta, ya), by the compiled method
    (the last row of a grid of two points, ta and tb)."""
    def advance(ta, ya, tb, rtol, atol):
        _, ys, status, t, y = flight_grid(ta, np.asarray(ya, float), p, tb - ta, tb, math.inf,
                                          rtol, atol, MAX_STEPS, math.inf, math.inf)
        if status:
            _gave_up(status, t, y)
        return ys[-1]
    return advance


def _lsoda_advance(f, p):
    """advance(ta, ya, tb, rtol, atol): the state at tb from (ta, ya), by LSODA."""
    return lambda ta, ya, tb, rtol, atol: _odeint(f, ya, [ta, tb], p, rtol, atol)[-1]


def _integrate_lsoda(rhs, y0, p, H, t_max, rtol, atol, dt_out, chunk=1.0):
    """LSODA in chunks of ``chunk`` s on the output grid (see the module's docstring)."""
    n_chunk = max(2, int(round(chunk / dt_out)))
    rhs = compiled.integrand(rhs, p, y0)  # the compiled function LSODA calls (or the reference)
    advance = _lsoda_advance(rhs, p)
    ts_all, ys_all = [np.array([0.0])], [np.asarray(y0, float)[None, :]]
    t0, y = 0.0, np.asarray(y0, float)
    while t0 < t_max - 1e-12:
        ts = np.minimum(t0 + dt_out * np.arange(n_chunk + 1), t_max)  # stop at t_max
        ts = ts[np.concatenate([[True], np.diff(ts) > 0])]
        n_first = _landing_guess(t0, y, H, ts)
        ys = _odeint(rhs, y, ts[:n_first], p, rtol, atol)
        if n_first < len(ts) and not np.any(ys[1:, 1] <= -H):  # guessed short: the whole chunk
            ys = _odeint(rhs, y, ts, p, rtol, atol)
        landing = _grid_landing(advance, ts, ys, t0, H, rtol, atol)
        if landing is not None:
            k, t_land, y_land = landing
            ts_all.append(np.append(ts[1:k], t_land))
            ys_all.append(np.vstack([ys[1:k], y_land]))
            return np.concatenate(ts_all), np.vstack(ys_all), True
        ts_all.append(ts[1:])
        ys_all.append(ys[1:])
        t0, y = ts[-1], ys[-1]
    return np.concatenate(ts_all), np.vstack(ys_all), False


#: How generously a chunk's first integration overestimates the landing (see _landing_guess).
LANDING_MARGIN, LANDING_PAD = 1.25, 0.05  # factor on the remaining time, and s added


def _landing_guess(t0, y, H, ts):
    r"""How many points of the chunk's grid ``ts`` to integrate first: up to a generous guess of
    the landing, the remaining fall at the mean descent rate so far,
    :math:`t_0 + 1.25\,(H + z_0)/(-z_0/t_0) + 0.05` s; the whole chunk at the release or when
    the guess lies beyond it.

    Why this changes no number: LSODA (``odeint``'s ``itask = 1``) steps past each output time
    and interpolates, so its steps do not depend on where the grid ends, and the points it
    returns are those of the whole chunk's grid, bit for bit. When the guess falls short (the
    wing has not landed by it), the whole chunk is integrated again from the same start. A
    landing flight so skips the part of its last chunk after the landing (a 3 m fall of about
    2.1 s integrated 3 s)."""
    z0 = float(y[1])
    if t0 <= 0.0 or z0 >= 0.0:
        return len(ts)
    t_guess = t0 + LANDING_MARGIN * (H + z0) / (-z0 / t0) + LANDING_PAD
    return min(len(ts), int(np.searchsorted(ts, t_guess)) + 1)


def _landing(H):
    r"""Event function of the landing: g = -(z + H) >= 0 once fallen H, :math:`dg/dt = -v_z`."""
    return lambda y: (-(y[1] + H), -y[3])


def _fold(y):
    r"""Event function of a hinge fold: :math:`g = \lvert \gamma\rvert - 90^\circ`,
    :math:`dg/dt = \operatorname{sign}(\gamma) \dot\gamma`."""
    return abs(y[6]) - math.pi / 2, math.copysign(1.0, y[6]) * y[7]


def _raise_fold(advance, ts, ys, k, rtol, atol):
    if k == 0:
        t_f, y_f = ts[0], ys[0]
    else:
        t_f, y_f = _locate_event(advance, ts[k - 1], ys[k - 1], ts[k], ys[k], _fold, rtol, atol)
    raise HingeFolded.at(t_f, y_f, state_names(len(y_f)))


def _hermite_root(t0, t1, g0, r0, g1, r1):
    """Root in [t0, t1] of the cubic Hermite interpolant of g (values g, slopes r)."""
    dt = t1 - t0
    d0, d1 = r0 * dt, r1 * dt

    def g(s):
        h00, h10 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s
        h01, h11 = -2 * s**3 + 3 * s**2, s**3 - s**2
        return h00 * g0 + h10 * d0 + h01 * g1 + h11 * d1

    if g(0.0) * g(1.0) > 0:
        return t0 + dt * g0 / (g0 - g1) if g0 != g1 else t1
    return t0 + dt * brentq(g, 0.0, 1.0, xtol=1e-14)


def _locate_event(advance, ta, ya, tb, yb, event, rtol, atol, tol=None, max_iter=60):
    r"""(t, y) where ``event(y)[0]`` crosses zero (from < 0 to >= 0) between grid points a, b.

    ``event(y)`` returns :math:`(g, dg/dt)`; ``advance(ta, ya, t, rtol, atol)`` integrates.
    The first guess is the Hermite root between the grid points; then safeguarded Newton steps
    on the integrated solution, re-integrating from (ta, ya) each time, until abs(g) < ``tol``
    (default ``EVENT_TOL``). Independent of the grid."""
    tol = EVENT_TOL if tol is None else tol
    # the short re-integrations run 100 times tighter than the flight, so that the event's
    # location is limited by the flight's own accuracy and not by a fresh start-up
    rtol, atol = rtol / 100, np.asarray(atol, float) / 100
    ga, ra = event(ya)
    gb, rb = event(yb)
    if ga >= 0:
        return ta, np.asarray(ya, float)
    lo, hi = ta, tb  # g(lo) < 0 <= g(hi)
    t = min(max(_hermite_root(ta, tb, ga, ra, gb, rb), lo), hi)
    y = yb
    for _ in range(max_iter):
        y = advance(ta, ya, t, rtol, atol) if t > ta else np.asarray(ya, float)
        g, r = event(y)
        if abs(g) < tol:
            return t, y
        if g < 0:
            lo = t
        else:
            hi = t
        t_new = t - g / r if r != 0 else 0.5 * (lo + hi)
        if not (lo < t_new < hi):
            t_new = 0.5 * (lo + hi)
        if hi - lo <= 4 * np.finfo(float).eps * max(1.0, abs(hi)):
            return t, y
        t = t_new
    return t, y


def frame(t, Y, p, model=rigid) -> pd.DataFrame:
    r"""The DataFrame of a rigid-model flight: state, :math:`\alpha`, speed and accelerations."""
    Y = np.asarray(Y, dtype=float)
    th, vx, vz = Y[:, 4], Y[:, 2], Y[:, 3]
    acc = compiled.derivatives(model.rhs, t, Y, p)  # one compiled call for all rows
    extra = {"alpha": np.arctan2(-vx * np.sin(th) + vz * np.cos(th),
                                 vx * np.cos(th) + vz * np.sin(th)),
             "speed": np.hypot(vx, vz), "ax": acc[:, 2], "az": acc[:, 3],
             "acceleration": np.hypot(acc[:, 2], acc[:, 3])}
    data = np.column_stack([np.asarray(t, dtype=float), Y, *extra.values()])
    return pd.DataFrame(data, columns=["t", *model.STATE, *extra])  # one block
