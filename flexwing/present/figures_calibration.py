"""Figures of the calibration chapter: the posterior of the five force coefficients (a corner
plot) and the posterior-predictive gain of the L_r/L = 0.75 tip wing.

Each function takes the study's results and returns a matplotlib figure in the book's house
style (:mod:`flexwing.present.figures`: one text column wide, no text below ``MIN_FONT_PT``,
legends off the data, labels in words).
"""

from __future__ import annotations

import math

import numpy as np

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
    show them: the measure's band at two decimals (48 draws do not support a third)."""
    import pandas as pd

    from flexwing.registry import checks
    from flexwing.studies import bands

    bands._check_kind(kind)
    t = checks.band_trends()
    t = t[t["kind"] == kind]

    def rng(r):
        return ("(a sign)" if not math.isfinite(r["low"]) else
                f"{r['low']:.2f} to {r['high']:.2f}")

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
