r"""Bayesian calibration of the rigid model's five force coefficients against the control wing's
quoted measurements, and the posterior-predictive bands of every comparison with a measurement.

Parameters and priors
---------------------
:math:`\theta = (C_L, C_R, C_D, e, \mu)` of :class:`flexwing.paper.constants.Aero` (supplement,
"Adjustable parameters"). The paper fitted them to flat-plate data and the control's descent and
calls them adjustable, with no uncertainty. flexwing works in
:math:`u_i = \ln(\theta_i / \theta_i^\text{paper})` and takes independent normal priors
:math:`u_i \sim N(0, s^2)`, s = ln(PRIOR_FACTOR): the paper's fit is the centre and a factor
PRIOR_FACTOR either way is one standard deviation; e is also bounded by the plate,
:math:`0 < e < E_{\text{MAX}} = 1/2` (the centre of pressure lies on the chord). The skin-friction
floor :math:`C_{D0}` of the drag curve (``Assumptions.C_D0_from_blasius``) is not calibrated: it is
flexwing's Blasius value, fixed, because the terminal descent of a tumbling plate barely sees the
drag at zero incidence and no quoted number constrains it.

Data and measurement errors (``DATA``)
--------------------------------------
Only numbers the text quotes for the control, each with its sentence (``Datum.quote``)::

    beta   "43 ± 1 deg" (chordwise wings, the control among them) and "beta ~ 43 deg" (the
           control): one datum, normal, sigma = 1 deg (the text's own ±);
    V      "V = 1.5-1.9 m/s" (all wings): the control's V lies in the box; box likelihood with
           edges softened by sigma = half a unit of the last printed digit (0.05 m/s);
    Omega  "Omega = 25-50 rad/s" (all wings): box, sigma = 0.5 rad/s (same rule);
    St     "For our experiments, St ~ 0.15": normal with sigma = 5 % (the registry's ±10 % for
           "~" read as a 95 % band). St = Omega W / (2 pi V_g) with V_g fixed: a datum on Omega.

Not used: the range :math:`x \sim 1` m (it fixes the release height H together with the other three
quoted pairs, so it is not independent of :math:`\beta`), the transient (the text quotes no number
for the control's; its velocity and rotation-rate curves are in a figure that is not in the source),
and the spanwise and chordwise wings (kept for out-of-sample checks).

Box likelihood of a value y against [lo, hi] with softening :math:`\sigma` (:math:`\Phi`: the normal
CDF)::

    L = Phi((hi - y)/sigma) - Phi((lo - y)/sigma)

Forward model, emulator and sampler
-----------------------------------
The forward model is the rigid model (compiled) flying the control from rest over
``FALL`` = 3 m (terminal :math:`\beta` within 0.02 deg of a 6 m fall for the paper's values), read
with the phase-locked terminal window of :func:`flexwing.flight.metrics.terminal`.

Zero-likelihood rule: a coefficient set whose flight fails (it leaves the physical range, the
integrator gives up, it does not fall in 60 s) or whose wing does not settle into periodic
tumbling (fewer half-turns than the terminal window needs, or a terminal window whose
one-half-turn angles spread by more than ``MAX_SPREAD``, after a second, ``RETRY_FALL`` long
fall) has likelihood zero, and the reason is kept.

A flight costs about 15 ms, too much for a chain of :math:`10^5` evaluations inside a 30 s budget.
The chain therefore runs on an emulator: a cubic polynomial in u of :math:`(\beta, V, \Omega)`,
fitted by least squares to flights at scrambled-Sobol points (fixed seeds), first over the prior
(``N_DESIGN_1`` points) and then over the box the first posterior occupies (``N_DESIGN_2``); its
error on held-out flights is added to each datum's variance. emcee's ensemble sampler then runs
``N_WALKERS`` x ``N_STEPS`` (vectorised, seeded, differential-evolution move). Last,
``N_DRAWS`` draws of the chain are flown with the real model and importance-weighted by
L_flown / L_emulated, which corrects the emulator's remaining error and applies the
zero-likelihood rule to real flights; every band is a weighted quantile over those draws.

Other models (``Model``)
------------------------
The same machinery (data, priors, emulator, sampler, seeds, zero-likelihood rule) calibrates
another model of the control when :func:`calibrate` is given a :class:`Model`: which flight
model flies it (``"rigid"`` or ``"added_mass"``), which coefficients are free (their priors as
above, centred on the paper's values) and which are held at a stated value. The default,
``RIGID``, is the chapter's calibration; the added-mass chapter refits the added-mass plate
without the centre-of-pressure torque (``flexwing.studies.added_mass.REFIT``).

Posterior-predictive verdicts
-----------------------------
For each measurement row (``MEASUREMENT_ROWS``) the predictive quantity of a draw is the model's
value plus a measurement error of the row's :math:`\sigma` (``ROW_SIGMA``, ``N_NOISE`` samples
per draw: :func:`measured`, the one place of that rule, which also takes the Table 1 designs as
measured for the registry's row on the measured ranges); its 95 % interval
(weighted 2.5 and 97.5 % quantiles) is "consistent" with the paper when it contains the quoted value
(or overlaps the quoted range), else "inconsistent at 95 %".
"""

from __future__ import annotations

import functools
import itertools
import math
import os
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

import numpy as np
import pandas as pd

from flexwing.base import errors, validate
from flexwing.base.cache import persistent
from flexwing.flight import integration, metrics, release, simulate
from flexwing.flight.sweeps import _prepare
from flexwing.models import FLIGHT
from flexwing.paper import designs, quoted
from flexwing.paper.constants import PAPER, Aero, Paper

PARAMETERS = ("C_L", "C_R", "C_D", "e", "mu")
#: One standard deviation of each log-normal prior, as a factor on the paper's value.
PRIOR_FACTOR = 1.5
#: The lift's lever arm as a fraction of the chord: the centre of pressure lies on the plate.
E_MAX = 0.5
FALL = 3.0  # m: the calibration flight (terminal window at its end)
RETRY_FALL = 6.0  # m: the longer fall of a wing not yet periodic after FALL
RTOL = 1e-7
MAX_SPREAD = 1.0  # deg: a terminal window whose half-turn angles spread more is not terminal
N_DESIGN_1, N_DESIGN_2 = 64, 256  # emulator design points (scrambled Sobol, powers of two)
N_WALKERS, N_STEPS, N_BURN = 32, 2000, 300
N_PILOT = 500  # steps of the chain on the first emulator (it only finds the posterior's box)
N_DRAWS = 48  # posterior draws flown with the real model
SEED = 20170  # every random number of this module starts from this seed
OUTPUTS = ("beta", "V", "Omega")
#: The banded measurement rows that are in sample: the control's angle, speed, rate and St are
#: the likelihood's data, and its ranges follow from the same quoted (:math:`\beta`, range) pairs
#: that fix each draw's release height. Every other banded row (the accelerations, the tip wing) is
#: a prediction the calibration was not fitted to.
IN_SAMPLE = ("flight.beta", "flight.V", "flight.Omega", "s_chord.St", "flight.control.beta",
             "flight.control.range", "flight.loo.control")
#: The flight models a calibration can fly the control with (names of flexwing.models.FLIGHT):
#: both are rigid plates with the same state; the added-mass one adds the air's inertia.
CALIBRATED_MODELS = ("rigid", "added_mass")


@dataclass(frozen=True)
class Model:
    """What a calibration fits: the flight model that flies the control (``flight_model``), the
    coefficients of :class:`flexwing.paper.constants.Aero` it calibrates (``parameters``, the
    order of u), those it holds at a stated value instead of the paper's (``fixed``, pairs
    (name, value)) and why. The default, :data:`RIGID`, is the paper's model with all five."""

    name: str
    flight_model: str
    parameters: tuple[str, ...]
    fixed: tuple[tuple[str, float], ...] = ()
    why: str = ""

    def __post_init__(self):
        validate.choice("flight_model", self.flight_model, CALIBRATED_MODELS)
        fields = tuple(Aero.__dataclass_fields__)
        if not self.parameters or len(set(self.parameters)) != len(self.parameters):
            raise ValueError(f"parameters = {self.parameters!r}: a calibration needs one or more "
                             f"distinct coefficients of {fields}")
        for name in self.parameters:
            validate.choice("calibrated parameter", name, fields)
        for name, value in self.fixed:
            validate.choice("fixed parameter", name, fields)
            if name in self.parameters:
                raise ValueError(f"fixed parameter {name!r} is also calibrated; a coefficient is "
                                 "either fixed or calibrated")
            validate.real(f"fixed {name}", value)


#: The paper's model with its five fitted coefficients: the calibration of the chapter.
RIGID = Model("rigid", "rigid", PARAMETERS, why="the paper's model and its five coefficients")


@dataclass(frozen=True)
class Datum:
    """One quoted measurement of the control wing."""

    quantity: str  #: "beta" (deg), "V" (m/s), "Omega" (rad/s) or "St"
    #: "normal" (value, :math:`\sigma`) or "box" (low, high, edge softening :math:`\sigma`)
    kind: str
    value: float | None
    low: float | None
    high: float | None
    sigma: float
    quote: str
    where: str
    why_sigma: str


DATA = (
    Datum("beta", "normal", 43.0, None, None, 1.0,
          "the terminal descent angles of all wings is identical (43 ± 1°); "
          "the control wing descended at an angle β ≈ 43°",
          "Main text, chordwise wings; Flight performance",
          "the text's own ± 1° for the terminal angles, read as one standard deviation"),
    Datum("V", "box", None, 1.5, 1.9, 0.05,
          "the values obtained were within the range: ... V = 1.5-1.9 m/s",
          "Main text, Experimental Design: Flight experiments",
          "half a unit of the last printed digit softens the box's edges"),
    Datum("Omega", "box", None, 25.0, 50.0, 0.5,
          "the values obtained were within the range: Ω = 25-50 rad/s",
          "Main text, Experimental Design: Flight experiments",
          "half a unit of the last printed digit softens the box's edges"),
    Datum("St", "normal", 0.15, None, None, 0.0075,
          "For our experiments, St ≈ 0.15",
          "Supplement, Scaling analysis: chordwise wings",
          "the registry's ±10 % for '≈', read as a 95 % band (sigma = 5 %)"),
)


def check_data(data=DATA) -> tuple:
    """``data`` as a tuple of valid :class:`Datum`; ValueError naming the bad one."""
    data = tuple(data)
    if not data:
        raise ValueError("data = () is empty; the calibration needs at least one Datum")
    for d in data:
        if not isinstance(d, Datum):
            raise ValueError(f"data entry {d!r} must be a flexwing.studies.calibration.Datum")
        validate.choice(f"datum quantity ({d.quote[:30]}...)", d.quantity, OUTPUTS + ("St",))
        validate.choice(f"datum {d.quantity} kind", d.kind, ("normal", "box"))
        validate.positive(f"datum {d.quantity} sigma", d.sigma, why=d.why_sigma)
        if d.kind == "normal":
            validate.real(f"datum {d.quantity} value", d.value)
        else:
            lo = validate.real(f"datum {d.quantity} low", d.low)
            validate.real(f"datum {d.quantity} high", d.high, lo, lo_open=True,
                          why="a box needs low < high")
    return data


def check_prior(factor: float = PRIOR_FACTOR, paper: Paper = PAPER) -> float:
    r"""The prior's one-:math:`\sigma` factor, checked (and the paper's values it is centred on)."""
    factor = validate.real("prior factor", factor, 1.0, 10.0, lo_open=True,
                           why="one standard deviation of the log-normal priors, as a factor")
    for name in PARAMETERS:
        validate.positive(f"prior centre {name}", getattr(paper.aero, name),
                          why="a log-normal prior needs a positive centre")
    return factor


def centre(paper: Paper = PAPER, model: Model = RIGID) -> np.ndarray:
    """The paper's fitted values of ``model``'s parameters, in their order."""
    return np.array([getattr(paper.aero, n) for n in model.parameters], float)


def theta_of(u, model: Model = RIGID) -> np.ndarray:
    r""":math:`\theta = \theta_\text{paper} e^u` (rows of u)."""
    return centre(model=model) * np.exp(np.asarray(u, float))


def _u_max_e() -> float:
    return math.log(E_MAX / PAPER.aero.e)


def u_max(model: Model = RIGID) -> np.ndarray:
    r"""The largest u of each of ``model``'s parameters: :math:`e < E_{\text{MAX}}`, the others
    unbounded."""
    return np.array([_u_max_e() if n == "e" else math.inf for n in model.parameters])


# ----------------------------------------------------------------------- the forward model
def paper_for(theta, model: Model = RIGID) -> Paper:
    """The paper's constants with ``model``'s coefficients replaced by ``theta`` (and its fixed
    ones by their values)."""
    return PAPER.with_aero(**{n: float(v) for n, v in model.fixed},
                           **{n: float(v) for n, v in zip(model.parameters, theta, strict=True)})


def _frame(t, Y):
    return pd.DataFrame({"t": t, "x": Y[:, 0], "z": Y[:, 1], "theta": Y[:, 4],
                         "speed": np.hypot(Y[:, 2], Y[:, 3])})


def forward(theta, fall: float = FALL, model: Model = RIGID) -> dict:
    r"""Terminal :math:`\beta` (deg), V, :math:`\Omega`, St, glide intercept of the control with
    coefficients ``theta`` (``model``'s flight model, compiled), or NaNs with ``status`` saying why
    the wing gives no terminal tumbling (the zero-likelihood rule). Invalid ``theta`` raises
    ValueError."""
    paper = paper_for(theta, model)  # validates each coefficient (Aero)
    wing = designs.control(paper)
    mod = FLIGHT[model.flight_model].module
    p = mod.params(wing, paper)
    out = {"status": "ok", **{k: math.nan for k in (*OUTPUTS, "St", "glide_intercept",
                                                   "beta_spread", "peak_acceleration_over_g")}}
    try:
        t, Y, landed = integration.integrate(mod.rhs, mod.initial_state(paper), p, H=fall,
                                             rtol=RTOL, atol=np.array(mod.ATOL) * 10,
                                             t_max=60.0)
        if not landed:
            raise errors.DidNotLand(f"had not fallen {fall} m in 60 s", t=t[-1], state=Y[-1],
                                    state_names=mod.STATE)
        term = metrics.terminal(_frame(t, Y), wing.W, wing.V_g)
    except errors.FlightError as exc:
        out["status"] = f"flight failed: {exc}"
        return out
    except ValueError as exc:  # fewer half-turns than the terminal window needs
        out["status"] = f"does not tumble: {exc}"
        return out
    if term["beta_spread"] > MAX_SPREAD and fall < RETRY_FALL:
        return forward(theta, RETRY_FALL, model)  # slow to settle: a longer fall decides
    if term["beta_spread"] > MAX_SPREAD:
        out["status"] = (f"not periodic within {fall} m: the last half-turns' descent angles "
                         f"spread by {term['beta_spread']:.2f} deg (> {MAX_SPREAD} deg)")
        return out
    out.update({k: float(term[k]) for k in (*OUTPUTS, "St", "glide_intercept", "beta_spread")})
    return out


def _forward_u(u, model: Model = RIGID):
    return forward(theta_of(u, model), model=model)


def pmap(fn, items) -> list:
    """``[fn(x) for x in items]`` over all cores (results in order, identical to serial)."""
    items = list(items)
    n = min(os.cpu_count() or 1, len(items))
    if n <= 1:
        return [fn(x) for x in items]

    _prepare()  # compiled models loaded here, so the forked workers start with them
    # sixteen chunks a core: chunks of a few flights keep both cores busy to the end (at four
    # a core, a core could idle through the other's last chunk of a hundred flights, and
    # tasks of unequal cost, as draw_flights' searches and single flights, came in unequal
    # chunks); the results are the same in any chunking
    with ProcessPoolExecutor(max_workers=n) as pool:
        return list(pool.map(fn, items, chunksize=max(1, len(items) // (16 * n))))


# -------------------------------------------------------------------------- the likelihood
def _norm_cdf(x):
    from scipy.special import ndtr

    return ndtr(x)


def log_likelihood(values: dict, data=DATA, extra_var: dict | None = None):
    r"""ln L of model values {quantity: array or float} (:math:`\beta, V, \Omega`; St follows from
    :math:`\Omega`). ``extra_var`` adds a variance per quantity (the emulator's error). A NaN value
    (a wing that gives no terminal tumbling) has ln L = -inf: the zero-likelihood rule, never a
    NaN."""
    extra_var = extra_var or {}
    W, V_g = PAPER.planform.W, PAPER.materials.V_g
    total = 0.0
    for d in data:
        if d.quantity == "St":
            y = np.asarray(values["Omega"], float) * W / (2 * math.pi * V_g)
            ev = extra_var.get("Omega", 0.0) * (W / (2 * math.pi * V_g)) ** 2
        else:
            y = np.asarray(values[d.quantity], float)
            ev = extra_var.get(d.quantity, 0.0)
        s = math.sqrt(d.sigma**2 + ev)
        if d.kind == "normal":
            term = -0.5 * ((y - d.value) / s) ** 2 - math.log(s * math.sqrt(2 * math.pi))
        else:
            with np.errstate(divide="ignore"):
                term = np.log(np.maximum(_norm_cdf((d.high - y) / s) - _norm_cdf((d.low - y) / s),
                                         0.0))
        total = total + term
    total = np.asarray(total, float)
    return np.where(np.isfinite(total), total, -np.inf)


def log_prior(u, factor: float = PRIOR_FACTOR, model: Model = RIGID):
    r"""ln prior of rows of u (normal in :math:`\ln \theta`, :math:`e < E_{\text{MAX}}`), up to a
    constant."""
    u = np.atleast_2d(np.asarray(u, float))
    s = math.log(factor)
    lp = -0.5 * np.sum((u / s) ** 2, axis=1)
    return np.where(np.all(u < u_max(model), axis=1), lp, -np.inf)


# ----------------------------------------------------------------------------- the emulator
@functools.cache
def _monomials(d: int, degree: int) -> np.ndarray:
    r"""Index triples (i, j, k) into :math:`[1, z_1 \ldots z_d]` of the monomials of degree <=
    ``degree`` (2 or 3): :math:`z_i z_j z_k` with 0 standing for the constant 1."""
    return np.array(sorted({tuple(sorted(c)) for c in itertools.product(range(d + 1),
                                                                         repeat=3)
                            if sum(1 for i in c if i) <= degree}), dtype=int)


def _features(z, degree: int = 3):
    r"""Monomials of degree <= ``degree`` (2 or 3) of the columns of z
    :math:`(1, z_i, z_i z_j, z_i z_j z_k)`, one column each."""
    z = np.atleast_2d(z)
    one = np.column_stack([np.ones(len(z)), z])
    m = _monomials(z.shape[1], degree)
    return one[:, m[:, 0]] * one[:, m[:, 1]] * one[:, m[:, 2]]


@dataclass(frozen=True)
class Emulator:
    """A polynomial (``degree`` 2 or 3) in z = 2 (u - lo) / (hi - lo) - 1 for each output."""

    lo: np.ndarray
    hi: np.ndarray
    coef: dict
    rms: dict  #: held-out root-mean-square error of each output
    degree: int = 3

    def z(self, u):
        return 2 * (np.atleast_2d(u) - self.lo) / (self.hi - self.lo) - 1

    def __call__(self, u) -> dict:
        F = _features(self.z(u), self.degree)
        return {k: F @ c for k, c in self.coef.items()}


def fit_emulator(u, table: pd.DataFrame, lo, hi, holdout: int = 4, degree: int = 3) -> Emulator:
    r"""Least-squares polynomial fit of :math:`(\beta, V, \Omega)` on the tumbling design points;
    every ``holdout``-th of them is held out first to measure the error, then the fit uses all."""
    ok = (table["status"] == "ok").to_numpy()
    u, table = np.asarray(u)[ok], table[ok].reset_index(drop=True)
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    em = Emulator(lo, hi, {}, {}, degree)
    F = _features(em.z(u), degree)
    if len(u) < 2 * F.shape[1]:
        raise ValueError(f"only {len(u)} design flights tumble; an emulator of degree {degree} "
                         f"needs at least {2 * F.shape[1]}")
    test = np.arange(len(u)) % holdout == 0
    coef, rms = {}, {}
    for k in OUTPUTS:
        y = table[k].to_numpy()
        c_train = np.linalg.lstsq(F[~test], y[~test], rcond=None)[0]
        rms[k] = float(np.sqrt(np.mean((F[test] @ c_train - y[test]) ** 2)))
        coef[k] = np.linalg.lstsq(F, y, rcond=None)[0]
    return Emulator(lo, hi, coef, rms, degree)


def sobol(n: int, lo, hi, seed: int) -> np.ndarray:
    """``n`` scrambled-Sobol points in the box [lo, hi] (seeded)."""
    from scipy.stats import qmc

    pts = qmc.Sobol(d=len(lo), scramble=True, seed=seed).random(n)
    return qmc.scale(pts, lo, hi)


def _fly_design(u, model: Model = RIGID) -> pd.DataFrame:
    return pd.DataFrame(pmap(functools.partial(_forward_u, model=model), list(u)))


# ------------------------------------------------------------------------------- the sampler
def _log_post_emulated(em: Emulator, data, factor, model: Model = RIGID):
    extra = {k: em.rms[k] ** 2 for k in OUTPUTS}

    def f(u):
        u = np.atleast_2d(u)
        lp = log_prior(u, factor, model)
        out = np.full(len(u), -np.inf)
        ok = np.isfinite(lp) & np.all(np.abs(em.z(u)) <= 1.0 + 1e-12, axis=1)
        if ok.any():
            out[ok] = lp[ok] + log_likelihood(em(u[ok]), data, extra)
        return out
    return f


def run_chain(em: Emulator, data=DATA, factor: float = PRIOR_FACTOR, n_walkers: int = N_WALKERS,
              n_steps: int = N_STEPS, seed: int = SEED, model: Model = RIGID):
    """emcee's ensemble sampler on the emulated posterior, with its differential-evolution
    move (integrated autocorrelation times about 20 steps here, against about 55 for the
    default stretch move at the same cost); walkers start in a small ball around the best of
    4096 emulated points. Returns the sampler."""
    import emcee

    rng = np.random.default_rng(seed)
    f = _log_post_emulated(em, data, factor, model)
    d = len(model.parameters)
    cand = em.lo + (em.hi - em.lo) * rng.random((4096, d))
    start = cand[int(np.argmax(f(cand)))]
    p0 = start + 0.01 * (em.hi - em.lo) * rng.standard_normal((n_walkers, d))
    p0 = np.clip(p0, em.lo, em.hi)
    p0 = np.minimum(p0, u_max(model) - 1e-6)
    sampler = emcee.EnsembleSampler(n_walkers, d, f, vectorize=True,
                                    moves=emcee.moves.DEMove())
    sampler.random_state = np.random.RandomState(seed).get_state()
    sampler.run_mcmc(p0, n_steps, progress=False)
    return sampler


def chain_summary(sampler, burn: int = N_BURN) -> dict:
    """Integrated autocorrelation time per parameter, effective samples, acceptance."""
    import emcee

    chain = sampler.get_chain(discard=burn)
    tau = emcee.autocorr.integrated_time(chain, quiet=True)
    n = chain.shape[0] * chain.shape[1]
    return {"tau": tau, "ess": n / tau, "n_samples": n, "steps_per_tau": chain.shape[0] / tau,
            "acceptance": float(np.mean(sampler.acceptance_fraction))}


def _posterior_box(u, widen: float = 0.25, model: Model = RIGID):
    lo, hi = np.quantile(u, 0.001, axis=0), np.quantile(u, 0.999, axis=0)
    pad = widen * (hi - lo)
    s = math.log(PRIOR_FACTOR)
    lo, hi = np.maximum(lo - pad, -3.5 * s), np.minimum(hi + pad, 3.5 * s)
    return lo, np.minimum(hi, u_max(model))


def weighted_quantile(x, w, q):
    x, w = np.asarray(x, float), np.asarray(w, float)
    keep = np.isfinite(x) & (w > 0)
    x, w = x[keep], w[keep]
    order = np.argsort(x, kind="stable")
    x, w = x[order], w[order]
    c = (np.cumsum(w) - 0.5 * w) / w.sum()
    return np.interp(q, c, x)


def check_model(model: Model) -> Model:
    """``model`` if it is a :class:`Model` (checked when built), else ValueError."""
    if not isinstance(model, Model):
        raise ValueError(f"model = {model!r}; the allowed values are "
                         "flexwing.studies.calibration.Model instances (e.g. RIGID)")
    return model


@persistent
def calibrate(data=DATA, factor: float = PRIOR_FACTOR, model: Model = RIGID) -> dict:
    """The whole calibration of ``model`` (see the module docstring); everything the chapter
    shows."""
    data, factor, model = check_data(data), check_prior(factor), check_model(model)
    s = math.log(factor)
    n = len(model.parameters)
    lo1 = np.full(n, -2.5 * s)
    hi1 = np.minimum(np.full(n, 2.5 * s), u_max(model))
    u1 = sobol(N_DESIGN_1, lo1, hi1, SEED)
    t1 = _fly_design(u1, model)
    em1 = fit_emulator(u1, t1, lo1, hi1, degree=2)  # only to find the posterior's box
    pilot = run_chain(em1, data, factor, n_steps=N_PILOT, model=model)
    lo2, hi2 = _posterior_box(pilot.get_chain(discard=N_PILOT // 2, flat=True), model=model)
    u2 = sobol(N_DESIGN_2, lo2, hi2, SEED + 1)
    t2 = _fly_design(u2, model)
    inside = np.all((u1 >= lo2) & (u1 <= hi2), axis=1)
    u_fit = np.vstack([u2, u1[inside]])
    t_fit = pd.concat([t2, t1[inside]], ignore_index=True)
    em = fit_emulator(u_fit, t_fit, lo2, hi2)
    sampler = run_chain(em, data, factor, model=model)
    summary = chain_summary(sampler)
    flat = sampler.get_chain(discard=N_BURN, flat=True)
    # the draws flown with the real model: evenly spaced through the flattened chain
    idx = np.linspace(0, len(flat) - 1, N_DRAWS).round().astype(int)
    u_draw = flat[idx]
    flown = _fly_design(u_draw, model)
    ll_true = log_likelihood({k: flown[k].to_numpy() for k in OUTPUTS}, data)
    ll_emu = log_likelihood(em(u_draw), data, {k: em.rms[k] ** 2 for k in OUTPUTS})
    logw = np.where(flown["status"] == "ok", ll_true - ll_emu, -np.inf)
    w = np.exp(logw - np.max(logw[np.isfinite(logw)]))
    w = w / w.sum()
    design = pd.concat([t1.assign(stage=1), t2.assign(stage=2)], ignore_index=True)
    return {
        "data": data, "factor": factor, "model": model, "emulator": em,
        "emulator_pilot_rms": em1.rms,
        "design": design, "design_u": np.vstack([u1, u2]),
        "chain": sampler.get_chain(discard=N_BURN)[::5],  # thinned copy for figures
        "flat": flat, "log_prob": sampler.get_log_prob(discard=N_BURN, flat=True),
        "summary": summary, "u_draws": u_draw, "draws": flown, "weights": w,
        "ess_weights": float(1.0 / np.sum(w**2)), "box": (lo2, hi2),
    }


# ----------------------------------------------------------------------- what the chapter reads
def posterior_table(result: dict | None = None) -> pd.DataFrame:
    """Prior and posterior of each coefficient: paper's value, posterior median and 95 %
    interval, posterior sd over prior sd (1: the data say nothing; small: pinned down), the
    integrated autocorrelation time and the effective number of samples."""
    r = calibrate() if result is None else result
    model = r["model"]
    th = theta_of(r["flat"], model)
    s = math.log(r["factor"])
    rows = []
    for i, name in enumerate(model.parameters):
        q = np.quantile(th[:, i], [0.025, 0.5, 0.975])
        ratio = float(np.std(np.log(th[:, i])) / s)
        rows.append({"parameter": name, "paper": centre(model=model)[i], "median": q[1],
                     "low": q[0], "high": q[2], "sd ratio": ratio,
                     "identified": "by the data" if ratio < 0.5 else
                     ("partly" if ratio < 0.85 else "left to the prior"),
                     "tau": float(r["summary"]["tau"][i]), "ess": float(r["summary"]["ess"][i])})
    return pd.DataFrame(rows)


def correlations(result: dict | None = None) -> pd.DataFrame:
    r"""Posterior correlation matrix of :math:`\ln \theta`."""
    r = calibrate() if result is None else result
    names = r["model"].parameters
    return pd.DataFrame(np.corrcoef(r["flat"].T), index=names, columns=names)


def monte_carlo_error(result: dict | None = None) -> dict:
    r"""Monte Carlo standard error of each posterior median (:math:`\ln\theta` units:
    :math:`\text{sd}/\sqrt{\text{ESS}}`), as a relative error of :math:`\theta`: the digits the
    printed medians can support."""
    r = calibrate() if result is None else result
    sd = np.std(r["flat"], axis=0)
    return {n: float(sd[i] / math.sqrt(r["summary"]["ess"][i]))
            for i, n in enumerate(r["model"].parameters)}


def range_at(df: pd.DataFrame, H: float) -> float:
    """x where the flight first reaches z = -H (the prefix of a longer fall is the flight from
    H: same release, same equations), linear between output samples 1 ms apart."""
    z, x = df["z"].to_numpy(), df["x"].to_numpy()
    k = int(np.nonzero(z <= -H)[0][0])
    f = (-H - z[k - 1]) / (z[k] - z[k - 1])
    return float(x[k - 1] + f * (x[k] - x[k - 1]))


def from_H(df: pd.DataFrame, H: float) -> pd.DataFrame:
    """The flight from H as the prefix of a longer fall (same release, same equations): the
    output samples above z = -H and the landing, linear between the samples on either side
    of it (as :func:`range_at`)."""
    z, a = df["z"].to_numpy(), df.to_numpy(float)  # a flight's table: float columns only
    k = int(np.nonzero(z <= -H)[0][0])
    f = (-H - z[k - 1]) / (z[k] - z[k - 1])
    land = a[k - 1] + f * (a[k] - a[k - 1])
    return pd.DataFrame(np.vstack([a[:k], land]), columns=df.columns)


def _predict_one(u) -> dict:
    r"""Everything a measurement row compares, under coefficients
    :math:`e^u \theta_\text{paper}`."""
    theta = theta_of(u)
    paper = paper_for(theta)
    out = {"status": "ok"}
    try:
        ctrl = simulate.fly(designs.control(paper), H=FALL, paper=paper, rtol=RTOL)
        tc = metrics.terminal(ctrl.df, ctrl.wing.W, ctrl.wing.V_g)
        d = -tc["glide_intercept"]
        H = release.glide_height() + d
        H_loo_c = release.glide_height("flight.control") + d
        H_loo_t = release.glide_height("flight.tips075") + d
        tips = simulate.fly(designs.Wing("flexible_tips", designs.OPTIMAL_TIPS, paper), H=FALL,
                            paper=paper, rtol=RTOL)
        tt = metrics.terminal(tips.df, tips.wing.W, tips.wing.V_g)
        early = ctrl.df[ctrl.df["z"] >= -H]  # the flight from H is the fall's prefix
        out.update(beta=tc["beta"], V=tc["V"], Omega=tc["Omega"], St=tc["St"], H=H,
                   peak_g=float(early["acceleration"].max() / paper.materials.g),
                   horizontal_g=float(np.mean(metrics.horizontal_accelerations(
                       ctrl.df, paper.materials.g))),
                   range=range_at(ctrl.df, H), range_loo=range_at(ctrl.df, H_loo_c),
                   tips_beta=tt["beta"], tips_range=range_at(tips.df, H),
                   tips_half_turns=float(metrics.half_turns_turned(from_H(tips.df, H))),
                   tips_range_loo=range_at(tips.df, H_loo_t))
        out["gain"] = 100 * (out["tips_range"] / out["range"] - 1)
    except (errors.FlightError, ValueError, IndexError) as exc:
        out["status"] = f"{type(exc).__name__}: {exc}"
    return out


@persistent
def predictive() -> pd.DataFrame:
    r"""The flown posterior draws: the control (:math:`\beta`, V, :math:`\Omega`, St, range from H,
    leave-one-out range) and the :math:`L_r/L = 0.75` tip wing (:math:`\beta`, range, leave-one-out
    range, gain over the control), with the draw's importance weight; H = H_glide + d with the
    draw's own d."""
    r = calibrate()
    rows = pmap(_predict_one, list(r["u_draws"]))
    df = pd.DataFrame(rows)
    w = np.where(df["status"] == "ok", r["weights"], 0.0)
    df["weight"] = w / w.sum()
    for i, n in enumerate(PARAMETERS):
        df[n] = theta_of(r["u_draws"])[:, i]
    return df


#: The measurement rows of the registry (kind "measurement") that carry a band, and the column
#: of :func:`predictive` each one reads; the registry row's ``predictive`` expression calls
#: :func:`predictive_95` with its id. The other measurement rows need a sweep of designs per
#: draw (the chordwise and spanwise trends) or have no number to compare (needs data).
MEASUREMENT_ROWS = {
    "model.acceleration": "peak_g", "s_span.a_approx_g": "horizontal_g",
    "flight.beta": "beta", "flight.V": "V", "flight.Omega": "Omega",
    "flight.control.beta": "beta", "s_chord.St": "St",
    "flight.control.range": "range", "flight.loo.control": "range_loo",
    "flight.tips075.beta": "tips_beta", "flight.tips075.range": "tips_range",
    "flight.loo.tips075": "tips_range_loo",
}
#: The measurement error added to each predictive quantity (as in ``DATA``; the others, ranges
#: and the accelerations: the registry's ±10 % for '≈' read as a 95 % band, 5 % of the
#: value).
ROW_SIGMA = {"beta": 1.0, "V": 0.05, "Omega": 0.5, "St": 0.0075, "tips_beta": 1.0}
RANGE_REL_SIGMA = 0.05
N_NOISE = 100  # measurement-error samples per draw


def measured(y, sigma: float | None, rng, scale: float = 1.0) -> np.ndarray:
    r"""The one measurement rule of the bands: model values ``y`` as a measurement would give
    them, ``N_NOISE`` samples each (shape (len(y), N_NOISE)): y plus a normal error of standard
    deviation ``sigma`` (``ROW_SIGMA`` of the quantity; None: ``RANGE_REL_SIGMA`` of
    :math:`|y|`, the ranges' and accelerations' error) times ``scale`` (1: the error as
    assumed; the chapter's half / double test scales it), drawn from the Generator ``rng``.
    The measured-number rows' intervals and the Table 1 row on the measured ranges
    (``flexwing.registry.checks.MEASURED``) both use it."""
    y = np.asarray(y, float)
    z = rng.standard_normal((len(y), N_NOISE))
    e = sigma if sigma is not None else RANGE_REL_SIGMA * np.abs(y)[:, None]
    return y[:, None] + scale * e * z  # scale 1: the same bits (1.0 * e is exact)


def _interval(y, w, sigma, level, rng, scale=1.0):
    a = (1 - level) / 2
    return weighted_quantile(measured(y, sigma, rng, scale).ravel(), np.repeat(w, N_NOISE),
                             [a, 1 - a])


def _check_row(row_id: str) -> str:
    if row_id not in MEASUREMENT_ROWS:
        raise ValueError(f"row_id = {row_id!r} is not a measurement row; the allowed ids are "
                         f"{sorted(MEASUREMENT_ROWS)}")
    return MEASUREMENT_ROWS[row_id]


#: The columns of :func:`predictive` read off the :math:`L_r/L = 0.75` tip wing's flight (an
#: articulated wing): the validity rule's tumbling test applies to them as to the band grids'
#: spanwise flights (``flexwing.registry.checks.predictive_95`` passes ``keep``).
TIP_COLUMNS = ("tips_beta", "tips_range", "tips_range_loo", "gain")


def _weights(df: pd.DataFrame, keep) -> np.ndarray:
    """The draws' weights, those outside ``keep`` (a bool per draw; None: all) set to 0 and
    the rest renormalised; ValueError when no weight is left."""
    w = df["weight"].to_numpy(float)
    if keep is None:
        return w
    keep = np.asarray(keep, bool)
    if keep.shape != w.shape:
        raise ValueError(f"keep has {keep.size} entries for {len(w)} draws; one bool per draw")
    w = np.where(keep, w, 0.0)
    if not w.sum() > 0:
        raise ValueError("keep leaves no draw with a weight: nothing left to judge")
    return w / w.sum()


def predictive_interval(row_id: str, level: float = 0.95, keep=None,
                        sigma_factor: float = 1.0) -> tuple[float, float]:
    """The 95 % posterior-predictive interval of the measurement of row ``row_id``: the
    model's value over the flown draws (importance weights) plus the row's measurement error.
    ``keep``: a bool per draw of :func:`predictive`, the draws left out weigh 0.
    ``sigma_factor`` scales the measurement error (1: as assumed)."""
    col = _check_row(row_id)
    validate.real("level", level, 0.0, 1.0, lo_open=True, hi_open=True)
    sigma_factor = validate.real("sigma_factor", sigma_factor, 0.0, 10.0, lo_open=True,
                                 why="a factor on the measurement error")
    df = predictive()
    y, w = df[col].to_numpy(float), _weights(df, keep)
    lo, hi = _interval(y, w, ROW_SIGMA.get(col), level, np.random.default_rng(SEED + 7),
                       sigma_factor)
    return float(lo), float(hi)


N_BOOT = 50  # bootstrap resamples of the flown draws


def interval_error(row_id: str, keep=None) -> float:
    """Monte Carlo error (standard deviation) of the interval's end points: the draws are
    resampled with replacement (``N_BOOT`` times, seeded). Sets the digits it is printed with.
    ``keep`` as in :func:`predictive_interval`."""
    return _column_error(_check_row(row_id),
                         None if keep is None else tuple(bool(k) for k in keep))


@functools.cache
def _column_error(col: str, keep: tuple | None = None) -> float:
    df = predictive()
    y, w = df[col].to_numpy(float), _weights(df, keep)
    rng = np.random.default_rng(SEED + 11)
    ends = []
    for _ in range(N_BOOT):
        k = rng.integers(0, len(y), len(y))
        if w[k].sum() > 0:
            ends.append(_interval(y[k], w[k] / w[k].sum(), ROW_SIGMA.get(col), 0.95, rng))
    return float(np.max(np.std(np.array(ends), axis=0)))


def decimals_for(error: float) -> int:
    """Decimals at which a number with Monte Carlo error ``error`` is printed: the last
    printed digit is at least twice the error (so another machine's run prints the same)."""
    if not (error > 0 and math.isfinite(error)):
        return 3
    return max(0, math.floor(-math.log10(2 * error)))


def predictive_95(row_id: str, keep=None, sigma_factor: float = 1.0) -> tuple[float, float]:
    """:func:`predictive_interval` rounded to the decimals its Monte Carlo error supports (what
    the registry records, so that every machine records the same); ``keep`` and
    ``sigma_factor`` as there."""
    lo, hi = predictive_interval(row_id, keep=keep, sigma_factor=sigma_factor)
    d = decimals_for(interval_error(row_id, keep))
    return round(lo, d), round(hi, d)


def interval_text(row_id: str) -> str:
    """The 95 % predictive interval as printed: 'low to high', to the digits its Monte Carlo
    error supports."""
    lo, hi = predictive_interval(row_id)
    d = decimals_for(interval_error(row_id))
    return f"{lo:.{d}f} to {hi:.{d}f}"


def verdict_text(row_id: str, stated: tuple[float, float]) -> str:
    """'consistent at 95 %' or 'inconsistent at 95 %' for the paper's value or range
    ``stated`` = (low, high) against the row's predictive interval."""
    return "consistent at 95 %" if consistent(row_id, stated) else "inconsistent at 95 %"


def consistent(row_id: str, stated: tuple[float, float]) -> bool:
    """True when the 95 % predictive interval of ``row_id`` meets the stated value or range
    (``stated`` = (low, high); a point value has low = high)."""
    lo_s = validate.real("stated low", stated[0])
    validate.real("stated high", stated[1], lo_s)
    lo, hi = predictive_interval(row_id)
    return bool(lo <= stated[1] and stated[0] <= hi)


def quantiles_with_error(y, w, levels=(0.025, 0.5, 0.975), seed: int = SEED + 13) -> tuple:
    """Weighted quantiles ``levels`` of values ``y`` with weights ``w`` (draws with a NaN value
    or weight 0 left out) and the Monte Carlo error of each: the standard deviation over
    ``N_BOOT`` bootstrap resamples of the draws (seeded). ``y`` holds one value per draw, or
    a row of values per draw (a draw's measured values, :func:`measured`: each weighs
    1/len(row) of its draw, and a resample takes or leaves a draw with its whole row).
    Returns (quantiles, errors), two arrays."""
    y, w = np.asarray(y, float), np.asarray(w, float)
    y = y[:, None] if y.ndim == 1 else y
    if y.ndim != 2 or len(y) != len(w):
        raise ValueError(f"y of shape {y.shape} for {len(w)} weights: one value or one row of "
                         "values per draw")
    keep = np.isfinite(y).all(axis=1) & (w > 0)
    if keep.sum() < 2:
        raise ValueError(f"only {int(keep.sum())} draws have a value and a weight; quantiles "
                         "need at least 2")
    y, w = y[keep], w[keep] / w[keep].sum()
    n = y.shape[1]

    def quantiles(k):
        return weighted_quantile(y[k].ravel(), np.repeat(w[k] / w[k].sum() / n, n), list(levels))

    q = quantiles(np.arange(len(y)))
    rng = np.random.default_rng(seed)
    boot = [quantiles(rng.integers(0, len(y), len(y))) for _ in range(N_BOOT)]
    return np.asarray(q, float), np.std(np.array(boot), axis=0)


def rounded_quantiles(y, w, levels=(0.025, 0.5, 0.975), seed: int = SEED + 13) -> tuple:
    """:func:`quantiles_with_error`, each quantile rounded to the decimals its Monte Carlo
    error supports (:func:`decimals_for`): what another machine's run prints the same."""
    q, err = quantiles_with_error(y, w, levels, seed)
    return tuple(round(float(v), decimals_for(float(e))) for v, e in zip(q, err, strict=True))


def model_quantiles(column: str, levels=(0.025, 0.5, 0.975)) -> list[float]:
    """Weighted quantiles of the model's own value (no measurement error) over the draws."""
    df = predictive()
    if column not in df:
        raise ValueError(f"column = {column!r} is not one of {list(df.columns)}")
    return [float(v) for v in weighted_quantile(df[column], df["weight"], list(levels))]


def tip_gain() -> dict:
    r"""The central question: the gain (%) of the :math:`L_r/L = 0.75` tip wing's range over the
    control's under the calibrated coefficients: 95 % interval, median, largest over the flown
    draws, and the quoted 15 %."""
    df = predictive()
    ok = df[df["weight"] > 0]
    lo, med, hi = model_quantiles("gain")
    return {"low": lo, "median": med, "high": hi, "max": float(ok["gain"].max()),
            "min": float(ok["gain"].min()), "n_draws": int(len(ok)),
            "quoted": float(quoted.value("flight.tips075.gain"))}


def _replace_datum(data, quantity, **changes):
    from dataclasses import replace

    return tuple(replace(d, **changes) if d.quantity == quantity else d for d in data)


#: The likelihood's choices tried against the base case: the measurement error of :math:`\beta`
#: halved and doubled, and the St datum left out (the emulator of the base case, a chain each).
VARIANTS = {
    "beta error halved (0.5 deg)": lambda: _replace_datum(DATA, "beta", sigma=0.5),
    "beta error doubled (2 deg)": lambda: _replace_datum(DATA, "beta", sigma=2.0),
    "without St ~ 0.15": lambda: tuple(d for d in DATA if d.quantity != "St"),
}


@persistent
def variants(n_steps: int = 600) -> pd.DataFrame:
    r"""Posterior medians of the coefficients and of the emulated :math:`\beta`, V, :math:`\Omega`
    as stated and under each of ``VARIANTS`` (same emulator and seed; the chains stay inside the
    emulator's box)."""
    r = calibrate()
    em = r["emulator"]
    rows = []
    for name, make in {"as stated": None, **VARIANTS}.items():
        if make is None:
            u = r["flat"]
        else:
            u = run_chain(em, check_data(make()), r["factor"], n_steps=n_steps).get_chain(
                discard=n_steps // 4, flat=True)
        th, out = theta_of(u), em(u)
        row = {"likelihood": name}
        row.update({p: float(np.median(th[:, i])) for i, p in enumerate(PARAMETERS)})
        row.update({k: float(np.median(out[k])) for k in OUTPUTS})
        rows.append(row)
    return pd.DataFrame(rows)


PREFILL = [("calibration", calibrate, (), True), ("calibration draws", predictive, (), True),
           ("calibration variants", variants, ())]
