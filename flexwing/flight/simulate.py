"""Fly a wing: build a model's parameters from a design and integrate it until it has fallen H.

:func:`fly` checks every input (a ValueError names the parameter, its value and the allowed
range), picks the model (:func:`model_for`; the table :data:`flexwing.models.FLIGHT`), builds its
parameters from the wing and the paper's constants, and integrates it with exact events
(:func:`flexwing.flight.integration.integrate`) from rest, edge-on, until it has fallen the
release height (:func:`flexwing.flight.release.release_height` unless ``H`` is given). The result
is a :class:`Flight`: a pandas DataFrame with SI columns and the landing data.

Failures are named (:mod:`flexwing.base.errors`): ``HingeFolded``, ``LeftPhysicalRange``,
``IntegratorGaveUp``, ``DidNotLand``, all subclasses of ``FlightError``, each with the time and
the state as data.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from flexwing import models
from flexwing.base import validate
from flexwing.base.errors import DidNotLand, IntegratorGaveUp
from flexwing.flight import integration, release
from flexwing.models import articulated, coupled
from flexwing.paper.constants import COEFFICIENT_FORMS, Paper
from flexwing.paper.designs import SPANWISE, Wing


@dataclass
class Flight:
    """One simulated flight."""

    wing: Wing
    df: pd.DataFrame
    H: float
    landed: bool
    meta: dict = field(default_factory=dict)

    @property
    def range(self) -> float:
        """Horizontal distance at landing (m)."""
        return float(self.df["x"].iloc[-1])

    @property
    def duration(self) -> float:
        return float(self.df["t"].iloc[-1])


#: The names ``fly(model=...)`` takes (the table :data:`flexwing.models.FLIGHT`).
MODELS = tuple(models.FLIGHT)


#: Largest multiple of the hinge stiffness K the articulated model is flown with. Beyond it the
#: hinge rings so fast and so little that an integrator can spend minutes on it (measured with
#: LSODA: factor 1e8 on flexible tips at :math:`L_r/L = 0.25` took 215 s; at 1e6 it takes 8 s,
#: the compiled DOP853 0.2 s); the rigid model is the limit of such a wing.
MAX_STIFFNESS_FACTOR = 1e6


def _check_flight_inputs(wing, paper, form, I, model, n_quad, stiffness_factor, hinge_terms,
                         induced_drag_cut, require_landing):
    r"""Check everything ``fly`` takes except the integration settings; returns the wing (rebuilt
    from ``paper`` when one is given), the paper, the model's name and :math:`n_{\text{quad}}` as an
    int."""
    if not isinstance(wing, Wing):
        raise ValueError(f"wing = {wing!r} must be a flexwing.paper.designs.Wing (e.g. "
                         "designs.control() or designs.Wing('flexible_tips', 0.5))")
    if paper is not None and not isinstance(paper, Paper):
        raise ValueError(f"paper = {paper!r} must be a flexwing.paper.constants.Paper")
    if paper is not None and paper is not wing.paper:
        wing = Wing(wing.family, wing.ratio, paper)  # the paper drives every part of the flight
    paper = wing.paper
    if paper.materials.g == 0:
        raise ValueError("g = 0 is outside the allowed range (0, inf) m/s^2 for a flight: with "
                         "no gravity a wing released at rest never moves, so it cannot fall H")
    if form is not None:
        validate.choice("form", form, COEFFICIENT_FORMS)
    if I is not None:
        I_max = wing.mass * wing.W**2 / 4
        validate.real("I", I, 0.0, I_max, lo_open=True, unit="kg m^2",
                      why="at most m W^2/4, all the mass at the two edges of the chord")
    validate.boolean("require_landing", require_landing)
    if model is not None:
        validate.choice("model", model, MODELS)
    name = model_for(wing, model)
    if models.FLIGHT[name].hinged and not (wing.is_spanwise and wing.ratio < 1.0):
        raise ValueError(f"model = {model!r} needs a hinge, but {wing.name} has none; the "
                         f"allowed families are {SPANWISE} with L_r/L < 1 (family = "
                         f"{wing.family!r}, ratio = {wing.ratio!r})")
    n_quad = validate.integer("n_quad", n_quad, 1, 256, why="Gauss nodes per moving pane")
    validate.real("stiffness_factor", stiffness_factor, 0.0, MAX_STIFFNESS_FACTOR,
                  lo_open=True, why="multiplies the hinge stiffness K; beyond the bound the "
                  "wing is rigid for all purposes: use model='rigid'")
    if hinge_terms is not None:
        validate.choice("hinge_terms", hinge_terms, tuple(articulated.HINGE_TERMS))
    validate.real("induced_drag_cut", induced_drag_cut, 0.0, 1.0, hi_open=True)
    if name == "rigid" and model is None and not wing.is_spanwise:
        given = {k: v for k, v, default in (
            ("n_quad", n_quad, articulated.N_QUAD), ("stiffness_factor", stiffness_factor, 1.0),
            ("hinge_terms", hinge_terms, None), ("induced_drag_cut", induced_drag_cut, 0.0))
            if v != default}
        if given:
            k, v = next(iter(given.items()))
            raise ValueError(f"{k} = {v!r} applies to hinged wings only, but {wing.name} "
                             f"has no hinge (family {wing.family!r} flies with the rigid model); "
                             "the allowed value here is its default (a spanwise family uses "
                             "the articulated model below L_r/L = 1)")
    return wing, paper, name, n_quad


def coupled_options(options: dict) -> dict:
    """Check the coupled model's ``model_options`` (``load_point``, ``added_mass``) without
    a wing; returns them."""
    allowed = {"load_point": tuple(coupled.LOAD_POINTS), "added_mass": (True, False)}
    for k, v in options.items():
        if k not in allowed:
            raise ValueError(f"model_options key {k!r}; the coupled model takes "
                             f"{tuple(allowed)}")
        if v not in allowed[k] or (k == "added_mass" and not isinstance(v, bool)):
            raise ValueError(f"{k} = {v!r}; the allowed values are {allowed[k]}")
    return options


def model_for(wing: Wing, model: str | None = None) -> str:
    r""""articulated" for a spanwise design with a flexible part, else "rigid"; "coupled"
    (flexwing's extension, :mod:`flexwing.models.coupled`) only when asked for; a wing
    without a hinge :math:`(L_r/L = 1)` is the rigid plate in the coupled model too."""
    if model is None:
        return "articulated" if wing.is_spanwise and wing.ratio < 1.0 else "rigid"
    if model not in MODELS:
        raise ValueError(f"model = {model!r}; the allowed values are {MODELS}")
    if model == "coupled" and wing.family in ("control",) + SPANWISE and wing.ratio == 1.0:
        return "rigid"
    return model


def fly(wing: Wing, *, H: float | None = None, paper: Paper | None = None, form: str | None = None,
        I: float | None = None, rtol: float = integration.RTOL, atol=None,
        dt_out: float = integration.DT_OUT, t_max: float = 30.0, require_landing: bool = True,
        model: str | None = None, n_quad: int = articulated.N_QUAD, stiffness_factor: float = 1.0,
        hinge_terms: str | None = None, induced_drag_cut: float = 0.0,
        model_options: dict | None = None, method: str | None = None) -> Flight:
    r"""Fly ``wing`` from release until it has fallen ``H``.

    ``H`` defaults to :func:`flexwing.flight.release.release_height`; ``form`` to
    ``Assumptions.coefficient_form``; ``I`` overrides the wing's moment of inertia.
    ``paper`` replaces the wing's constants in *every* part of the flight: the wing is rebuilt
    from it (planform, mass, hinge stiffness and damping, materials), and it supplies the
    aerodynamics and the release. It defaults to the wing's own constants.
    ``model`` defaults to the articulated model for spanwise designs with a flexible part and to
    the rigid model otherwise; ``n_quad``, ``stiffness_factor`` and ``hinge_terms`` go to the
    articulated model (``hinge_terms`` None: the paper's printed terms,
    ``articulated.PAPER_MODEL``; a name of ``articulated.HINGE_TERMS`` picks a variant), and
    so does ``induced_drag_cut`` (the wind-tunnel chapter's
    extension); giving them for a control or chordwise wing, which has no hinge, is an error,
    not ignored (a spanwise wing at :math:`L_r/L = 1` takes them, so that sweeps can pass them to
    every design; the rigid plate it flies has no hinge for them to act on). ``atol`` defaults to
    the model's ``ATOL`` (per state). ``model_options`` are keyword arguments of the chosen
    model's ``params`` (e.g. ``forces``, ``k_normal`` of :mod:`flexwing.models.added_mass`).
    ``method`` picks the integrator (``integration.METHODS``; None: the default of
    :func:`flexwing.flight.integration.integrate`).

    Every input is checked before any work (ValueError naming it, its value and the allowed
    range); a flight that fails raises a named :class:`~flexwing.base.errors.FlightError`.
    """
    wing, paper, name, n_quad = _check_flight_inputs(wing, paper, form, I, model, n_quad,
                                                     stiffness_factor, hinge_terms,
                                                     induced_drag_cut, require_landing)
    if H is not None:
        H = validate.positive("H", H, unit="m", why="release height")
    if method is not None:
        validate.choice("method", method, integration.METHODS)
    spec = models.FLIGHT[name]
    if model_options and model == "coupled" and name == "rigid":
        # a spanwise wing at L_r/L = 1 flies the rigid plate: the coupled model's options
        # (checked as its params would) have no panes to act on, so that sweeps pass them on
        coupled_options(model_options)
        model_options = None
    if model_options and not spec.options:
        takers = [k for k, v in models.FLIGHT.items() if v.options]
        raise ValueError(f"model_options = {model_options!r}; only model = "
                         f"{' or '.join(map(repr, takers))} takes options")
    settings = {"I": I, "n_quad": n_quad, "stiffness_factor": stiffness_factor,
                "hinge_terms": hinge_terms, "induced_drag_cut": induced_drag_cut}
    for k, (allowed, why) in spec.fixed.items():
        if settings[k] != allowed:
            raise ValueError(f"{k} = {settings[k]!r}: {why}; the allowed value is {allowed!r}")
    if name == "articulated" and hinge_terms is None:
        settings["hinge_terms"] = articulated.PAPER_MODEL
    mod = spec.module
    p = mod.params(wing, paper, form, **{k: settings[k] for k in spec.takes},
                   **(model_options or {}))
    y0 = mod.initial_state(paper)
    atol = np.array(mod.ATOL) if atol is None else atol
    validate.integration_settings(H=1.0 if H is None else H, t_max=t_max, rtol=rtol, atol=atol,
                                  dt_out=dt_out, n_state=len(y0))
    H = release.release_height() if H is None else H
    try:
        t, Y, landed = integration.integrate(mod.rhs, y0, p, H=H, t_max=t_max, rtol=rtol, atol=atol,
                                             dt_out=dt_out, method=method)
    except IntegratorGaveUp as exc:
        if not spec.hinged:
            raise
        omega = math.sqrt(wing.K * stiffness_factor / wing.I_x)
        raise IntegratorGaveUp(f"{exc} [{wing.name}: the hinge's natural frequency "
                               f"sqrt(K/I_x) = {omega:.3g} rad/s against a tumbling rate of "
                               "~30 rad/s; a hinge this stiff makes the wing rigid: "
                               "model='rigid' flies it]", t=exc.t, state=exc.state,
                               state_names=exc.state_names) from None
    if require_landing and not landed:
        raise DidNotLand(f"{wing.name} had not fallen H = {H:.4g} m by t_max = {t_max} s (it "
                         f"fell {-Y[-1, 1]:.4g} m); state at t = {t[-1]:.6g} s: "
                         f"{integration.format_flight_state(Y[-1])}",
                         t=t[-1], state=Y[-1], state_names=integration.state_names(Y.shape[1]))
    meta = {"model": name, "form": form or paper.assumptions.coefficient_form, "I": p.I,
            "rtol": rtol, "atol": tuple(float(a) for a in np.atleast_1d(atol))}
    if spec.options:
        meta.update(model_options or {})
    if spec.hinged:
        meta.update(n_quad=n_quad, stiffness_factor=stiffness_factor,
                    hinge_terms=settings["hinge_terms"],
                    induced_drag_cut=induced_drag_cut)
    return Flight(wing, integration.frame(t, Y, p, mod), H, landed, meta)
