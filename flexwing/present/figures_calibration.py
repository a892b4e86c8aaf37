"""Figures of the calibration chapter: the posterior of the five force coefficients (a corner
plot) and the posterior-predictive gain of the L_r/L = 0.75 tip wing.

Each function takes the study's results and returns a matplotlib figure in the book's house
style (:mod:`flexwing.present.figures`: one text column wide, no text below ``MIN_FONT_PT``,
legends off the data, labels in words).
"""

from __future__ import annotations

import math

import numpy as np

from flexwing.base.formatting import ends_text
from flexwing.present.figures import QUOTED_STYLE, figure, legend_below
from flexwing.studies import calibration as cal

#: The coefficients in words, for axis labels.
WORDS = {"C_L": "lift $C_L$", "C_R": "rotation $C_R$", "C_D": "drag $C_D$",
         "e": "lever arm $e$", "mu": r"damping $\mu$"}
POST_COLOR = "#1f4e79"
PRIOR_COLOR = "0.6"


def _levels(H, fractions=(0.393, 0.865)):
    """Density levels enclosing the given probability fractions of a 2-D histogram."""
    flat = np.sort(H.ravel())[::-1]
    c = np.cumsum(flat) / flat.sum()
    return sorted({float(flat[min(np.searchsorted(c, f), len(flat) - 1)]) for f in fractions})


def corner(result: dict | None = None):
    """Posterior of (C_L, C_R, C_D, e, mu): marginals on the diagonal with the prior (grey),
    pairs below it (contours holding 39 % and 86 % of the samples, the 1- and 2-sigma regions
    of a normal), the paper's fit as a white dot. Axes in ln(theta / theta_paper)'s units,
    labelled with theta itself."""
    r = cal.calibrate() if result is None else result
    u = r["flat"]
    names = cal.PARAMETERS
    n = len(names)
    s = math.log(r["factor"])
    fig, axes = figure(height=7.4, nrows=n, ncols=n, sharex="col")
    lim = [(float(np.quantile(u[:, i], 0.002)), float(np.quantile(u[:, i], 0.998)))
           for i in range(n)]
    for i in range(n):
        for j in range(n):
            ax = axes[i, j]
            if j > i:
                ax.set_axis_off()
                continue
            if i == j:
                x = np.linspace(*lim[i], 200)
                ax.hist(u[:, i], bins=40, range=lim[i], density=True, color=POST_COLOR,
                        alpha=0.75, label="posterior")
                ax.plot(x, np.exp(-0.5 * (x / s) ** 2) / (s * math.sqrt(2 * math.pi)),
                        color=PRIOR_COLOR, lw=1.4, label="prior")
                ax.set_yticks([])
                ax.grid(False)
            else:
                H, xe, ye = np.histogram2d(u[:, j], u[:, i], bins=24, range=[lim[j], lim[i]])
                xc, yc = 0.5 * (xe[1:] + xe[:-1]), 0.5 * (ye[1:] + ye[:-1])
                ax.contour(xc, yc, H.T, levels=_levels(H), colors=POST_COLOR, linewidths=1.0)
                ax.plot(0, 0, **dict(QUOTED_STYLE, ms=5))
                ax.set_ylim(lim[i])
                if j > 0:
                    ax.set_yticklabels([])
            ax.set_xlim(lim[j])
            if i == n - 1:
                ax.set_xlabel(WORDS[names[j]], fontsize=9)
                _theta_ticks(ax, j, "x")
            if j == 0 and i > 0:
                ax.set_ylabel(WORDS[names[i]], fontsize=9)
                _theta_ticks(ax, i, "y")
    axes[0, 0].plot([], [], **dict(QUOTED_STYLE, ms=5), label="paper's fit")
    legend_below(fig, axes[0, 0], ncol=3)
    return fig


def _theta_ticks(ax, i, which):
    """Two ticks, at round values of theta a quarter and three quarters along an axis drawn
    in ln(theta/theta_paper)."""
    c = cal.centre()[i]
    lo, hi = (ax.get_xlim() if which == "x" else ax.get_ylim())
    vals = sorted({float(f"{c * math.exp(lo + f * (hi - lo)):.2g}") for f in (0.2, 0.8)})
    pos = [math.log(v / c) for v in vals]
    labels = [f"{v:g}" for v in vals]
    if which == "x":
        ax.set_xticks(pos, labels, fontsize=9)
    else:
        ax.set_yticks(pos, labels, fontsize=9)


def tip_gain_figure(draws=None, gain=None):
    """Range gain of the L_r/L = 0.75 tip wing over the control under each flown posterior
    draw (bars: weighted histogram), against the quoted 15 %."""
    df = cal.predictive() if draws is None else draws
    g = cal.tip_gain() if gain is None else gain
    ok = df[df["weight"] > 0]
    fig, ax = figure(height=2.8)
    ax.hist(ok["gain"], bins=np.linspace(-2, 18, 201), weights=ok["weight"], color=POST_COLOR,
            label=f"model, calibrated: {g['low']:.2f} % to {g['high']:.2f} % (95 %)")
    ax.axvline(g["quoted"], color="k", ls="--", lw=1.4,
               label=f"measured: about {g['quoted']:.0f} % (quoted)")
    ax.set_xlim(-2, 18)
    ax.set_xlabel("range gain of the tip wing over the control (%)")
    ax.set_ylabel("posterior weight")
    legend_below(fig, ax, ncol=1)
    return fig


# ------------------------------------------------- the calibrated bands of the trend figures
#: The outcomes of :func:`flexwing.registry.checks.band_trends`, in the order the prose counts.
OUTCOMES = ("holds across the band", "uncertain at 95 %", "reversed across the band")


def band_trend_table(kind: str):
    """The trend verdicts of the ``kind`` ("spanwise" or "chordwise") figure under the
    calibrated model's band (:func:`flexwing.registry.checks.band_trends`), as the chapters
    show them: the measure's band with the bootstrap error of its ends, at the digits that
    error supports (``flexwing.base.formatting.ends_text``; two decimals for a band every
    draw gives alike)."""
    import pandas as pd

    from flexwing.registry import checks
    from flexwing.studies import bands

    bands._check_kind(kind)
    t = checks.band_trends()
    t = t[t["kind"] == kind]

    def rng(r):
        if not math.isfinite(r["low"]):
            return "(a sign)"
        err = max(r["low error"], r["high error"])
        return (ends_text(r["low"], r["high"], err)  # at the digits its error supports
                or f"{r['low']:.2f} to {r['high']:.2f}")

    return pd.DataFrame({
        "statement": t["statement"], "row": [f"`{r}`" for r in t["row"]],
        "paper's coefficients": [f"{v:.2f}, {w}" for v, w in
                                 zip(t["measure, paper's coefficients"],
                                     t["verdict, paper's coefficients"], strict=True)],
        "calibrated band of the measure": [rng(r) for _, r in t.iterrows()],
        "posterior weight with that verdict (≥ 97.5 %: holds)": [f"{100 * s:.0f} %" for s in
                                               t["share with the same verdict"]],
        "under the band": t["outcome"]})


def band_summary(kind: str) -> dict:
    """What the chapters say about the bands of ``kind``: the number of flown draws, the band
    grid, the counts of each outcome of the trend verdicts (``OUTCOMES``), where the
    paper-coefficient line lies against each band, and the control's range band (the wing at
    ratio 1) against the line's control."""
    from flexwing.registry import checks
    from flexwing.studies import bands, paper

    bands._check_kind(kind)
    t = checks.band_trends()
    t = t[t["kind"] == kind]
    fl = bands.flights(kind)
    rb = bands.band(kind, "range")
    c = rb[rb["ratio"].round(6) == 1.0].iloc[0]
    out = {"n_draws": int(fl["draw"].nunique()), "n_designs": int(len(rb)),
           "grid": ", ".join(f"{r:g}" for r in bands._GRIDS[kind][1]),
           "n_trends": int(len(t)),
           "control_low": float(c["low"]), "control_high": float(c["high"]),
           "control_line": float(paper.control_flight().range),
           "n_no_band": int(rb["low"].isna().sum())}
    w = (rb["high"] - rb["low"]).to_numpy(float)
    k = int(np.nanargmax(w))
    out.update(widest_family=str(rb["family"].iloc[k]), widest_ratio=float(rb["ratio"].iloc[k]),
               widest_low=float(rb["low"].iloc[k]), widest_high=float(rb["high"].iloc[k]))
    # the two bands the chapters print, with the bootstrap error of their ends
    for name, fam, r in (("control", c["family"], c["ratio"]),
                         ("widest", out["widest_family"], out["widest_ratio"])):
        g = fl[(fl["family"] == fam) & np.isclose(fl["ratio"], r)]
        q, e = cal.quantiles_with_error(g["range"], g["weight"], (0.025, 0.975))
        out[f"{name}_text"] = (ends_text(q[0], q[1], float(np.max(e)), " m")
                               or f"{q[0]:.3g} to {q[1]:.3g} m")
    for o in OUTCOMES:
        out[o] = int((t["outcome"] == o).sum())
    for col in bands.COLUMNS[kind]:
        out[col] = bands.line_inside(kind, col)
    n_rev = out["reversed across the band"]
    out["trend_moves"] = ("reverses none of the trend verdicts" if n_rev == 0 else
                          f"reverses {n_rev} of the trend verdicts")
    below, above = out["range"]["below"], out["range"]["above"]
    out["range_moves"] = ("lengthens the flights" if below > above else
                          "shortens the flights" if above > below else
                          "leaves the flights' lengths balanced about the line")
    return out


# ------------------------------------------ the band verdicts counted as the scorecard counts
def band_verdicts_by_root(rows):
    """The banded measurement rows ``rows`` (of :func:`flexwing.registry.claims.evaluate`, with
    a column ``sample``: "in" or "out") grouped as the scorecard counts them: within each
    sample, the rows that restate one root discrepancy (column ``root``,
    ``flexwing.registry.claims.roots``) are one statement, every other row is one. Columns
    sample, statement (the root's id, else the row's), title (the root's, else ""), rows (ids),
    verdict 95% (the rows' common band verdict, or "mixed" when they differ)."""
    import pandas as pd

    from flexwing.registry import claims

    titles = {k: r.title for k, r in claims.roots().items()}
    for col in ("id", "root", "sample", "verdict 95%"):
        if col not in rows:
            raise ValueError(f"rows lacks column {col!r}; it needs id, root, sample and "
                             "verdict 95%")
    out = {}
    for _, r in rows.iterrows():
        root = r["root"] if isinstance(r["root"], str) and r["root"] else None
        if root is not None and root not in titles:
            raise ValueError(f"row {r['id']}: root = {root!r} is not one of {sorted(titles)}")
        key = (r["sample"], root or r["id"])
        g = out.setdefault(key, {"sample": r["sample"], "statement": root or r["id"],
                                 "title": titles.get(root, ""), "rows": [], "verdicts": set()})
        g["rows"].append(r["id"])
        g["verdicts"].add(r["verdict 95%"])
    return pd.DataFrame([{"sample": g["sample"], "statement": g["statement"],
                          "title": g["title"], "rows": g["rows"],
                          "verdict 95%": (next(iter(g["verdicts"])) if len(g["verdicts"]) == 1
                                          else "mixed")} for g in out.values()])


# ------------------------------------------------------------- what the strides do to a band
#: The strides whose effect :func:`stride_effect` measures: those of the strided band flights
#: (``bands.TABLE1_STRIDE``, ``draw_flights.RELEASE_STRIDE`` and ``MAP_STRIDE``).
def strides() -> tuple[int, ...]:
    from flexwing.studies import bands, draw_flights

    return tuple(sorted({bands.TABLE1_STRIDE, draw_flights.RELEASE_STRIDE,
                         draw_flights.MAP_STRIDE}))


def stride_effect() -> object:
    """What flying only every s-th draw does to a band, measured without new flights on the
    bands flown under every draw (``bands.flights``, spanwise and chordwise): each design's
    band of each quantity (``bands.COLUMNS``, where at least ``bands.MIN_FLYING`` of the
    weight flies it), taken again over every s-th of the same draws (s of :func:`strides`, the
    draws in the order the strided studies take them). One row per band end and stride:
    band, end ("low" or "high"), stride, full (the end over every draw), strided (over every
    s-th), error (the strided end's bootstrap standard deviation,
    ``calibration.quantiles_with_error``: the error its printed digits would come from) and
    shift (|strided - full| / error; 0 where both agree exactly)."""
    import pandas as pd

    from flexwing.studies import bands

    order = sorted(bands._draws()["draw"])
    out = []
    for kind in ("spanwise", "chordwise"):
        fl = bands.flights(kind)
        wide = fl.set_index(["draw", "family", "ratio"])  # one flight per draw and design
        w = wide["weight"].unstack(["family", "ratio"]).reindex(order).fillna(0.0)
        for col in bands.COLUMNS[kind]:
            v = wide[col].unstack(["family", "ratio"]).reindex(order)
            for key in v.columns:
                y, ws = v[key].to_numpy(float), w[key].to_numpy(float)
                ok = np.isfinite(y) & (ws > 0)
                if ok.sum() < 2 or ws[ok].sum() < bands.MIN_FLYING * w.max(axis=1).sum():
                    continue  # no band: too little of the weight flies it
                full = cal.weighted_quantile(y, ws, [0.025, 0.975])
                for s in strides():
                    if (np.isfinite(y[::s]) & (ws[::s] > 0)).sum() < 2:
                        continue
                    q, e = cal.quantiles_with_error(y[::s], ws[::s], (0.025, 0.975))
                    for i, end in enumerate(("low", "high")):
                        d = abs(q[i] - full[i])
                        out.append({"band": f"{kind} {col}, {key[0]} {key[1]:g}", "end": end,
                                    "stride": s, "full": full[i], "strided": q[i],
                                    "error": e[i], "shift": 0.0 if d == 0 else
                                    (d / e[i] if e[i] > 0 else math.inf)})
    return pd.DataFrame(out)


def stride_verdicts() -> object:
    """The band verdict of each trend row of :func:`stride_effect` (``claims.verdict_95`` of
    its band recorded as the registry records it: ``calibration.rounded_quantiles``, then
    ``claims._band_end``) over every draw and over every s-th draw (s of :func:`strides`):
    columns row, stride, low, high, verdict."""
    import pandas as pd

    from flexwing.registry import checks, claims
    from flexwing.studies import bands

    order = sorted(bands._draws()["draw"])
    out = []
    for row, (kind, _) in checks.DRAW_MEASURES.items():
        if kind not in ("spanwise", "chordwise"):
            continue
        c = claims.get(row)
        m = checks.draw_measures(row).set_index("draw").reindex(order)
        y, w = m["value"].to_numpy(float), m["weight"].fillna(0.0).to_numpy(float)
        for s in (1, *strides()):
            lo, hi = cal.rounded_quantiles(y[::s], w[::s], (0.025, 0.975))
            b = (claims._band_end(c, float(lo)), claims._band_end(c, float(hi)))
            out.append({"row": row, "stride": s, "low": b[0], "high": b[1],
                        "verdict": claims.verdict_95(c, b)})
    return pd.DataFrame(out)


def _over(x: float) -> str:
    """A lower bound of ``x`` >= 1 at one significant digit, in words ("over 100" for 114):
    what the chapter can print of a number whose last digits are not stable."""
    floor = 10 ** math.floor(math.log10(x))
    return f"over {math.floor(x / floor) * floor:g}"


def stride_words(effect=None) -> dict:
    """The chapter's words on :func:`stride_effect`: "largest" (the largest move over every
    stride, as a bound: "more than 100 errors") and "often" (how the share of ends that move by
    more than two errors compares with the share a correct error would give, at the stride
    where it comes closest: "more than 10 times as often", or "no more often")."""
    from scipy.stats import norm

    e = stride_effect() if effect is None else effect
    ratios = []
    for s in strides():
        t = e[e["stride"] == s]
        ratios.append(float((t["shift"] > 2).mean()) / (2 * norm.cdf(-2 / math.sqrt(1 - 1 / s))))
    r = min(ratios)
    top = float(e["shift"].max())
    return {"largest": (_over(top).replace("over", "more than") + " errors" if top >= 1
                        else "less than one error"),
            "often": (_over(r).replace("over", "more than") + " times as often" if r >= 2
                      else "about as often" if r >= 0.5 else "less often")}


def stride_table(effect=None) -> object:
    r"""The chapter's summary of :func:`stride_effect`: per stride, the number of band ends, the
    share that moves by more than one and more than two of their bootstrap errors, the share a
    correct error would give, and the largest move (in those errors). A correct error: the
    end over every s-th draw differs from the end over all n draws, of which they are a part,
    by a normal error of variance :math:`\sigma_s^2 (1 - 1/s)`, :math:`\sigma_s` the strided
    end's error (a quantile's variance falls as one over the number of draws), so it moves by
    more than k errors with probability :math:`2\Phi(-k/\sqrt{1 - 1/s})`."""
    import pandas as pd
    from scipy.stats import norm

    e = stride_effect() if effect is None else effect
    out = []
    for s in strides():
        t = e[e["stride"] == s]
        sd = math.sqrt(1 - 1 / s)
        top = float(t["shift"].max())
        out.append({"draws": f"every {s}{'nd' if s == 2 else 'th'}", "band ends": len(t),
                    "> 1 error: moved": f"{100 * float((t['shift'] > 1).mean()):.0f} %",
                    "> 1 error: expected": f"{100 * 2 * norm.cdf(-1 / sd):.0f} %",
                    "> 2 errors: moved": f"{100 * float((t['shift'] > 2).mean()):.0f} %",
                    "> 2 errors: expected": f"{100 * 2 * norm.cdf(-2 / sd):.1f} %",
                    "largest move": f"{_over(top)} errors" if top >= 1 else "under 1 error"})
    return pd.DataFrame(out)


#: The factors the measured numbers' errors are scaled by to test their band verdicts (the
#: scorecard's half / double test of a threshold, applied to the errors the bands assume).
SIGMA_FACTORS = (0.5, 2.0)


def sigma_sensitivity(factors=SIGMA_FACTORS):
    """Each measured-number row (``calibration.MEASUREMENT_ROWS``): its 95 % predictive interval
    and band verdict with the measurement errors as assumed (``calibration.ROW_SIGMA``,
    ``RANGE_REL_SIGMA``) and with every error scaled by each of ``factors``, in increasing
    order of the factor. Each verdict is taken on the interval rounded to the digits its
    bootstrap error supports, as the registry records it; the interval is printed with one
    digit more (so that rounding does not make a wider interval look narrower)."""
    import pandas as pd

    from flexwing.registry import claims

    rows = []
    for rid in cal.MEASUREMENT_ROWS:
        c = claims.get(rid)
        d = cal.decimals_for(cal.interval_error(rid))
        row = {"id": rid}
        for f in sorted({1.0, *factors}):
            lo, hi = cal.predictive_interval(rid, sigma_factor=f)
            row[f"band x{f:g}"] = f"{lo:.{d + 1}f} to {hi:.{d + 1}f}"
            row[f"verdict x{f:g}"] = claims.verdict_95(c, cal.predictive_95(rid, sigma_factor=f))
        rows.append(row)
    return pd.DataFrame(rows)
