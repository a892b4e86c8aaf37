"""Figures of the added-mass chapter (flexwing's extension beyond the paper).

Each function takes the studies' results and returns a matplotlib figure in the book's house
style (:mod:`flexwing.present.figures`: one text column wide, no text below ``MIN_FONT_PT``, one
legend
below the axes, labels in words with units). Quoted numbers are drawn as the paper states them.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.ticker import NullFormatter

from flexwing import studies
from flexwing.derive import scaling
from flexwing.flight import metrics
from flexwing.paper import designs, quoted
from flexwing.present.figures import (
    FAMILY_WORDS,
    ISTAR_LABEL,
    T_LABEL,
    figure,
    legend_below,
)
from flexwing.registry import claims

AM_COLOR = "#8c2d04"  # with added mass
RIGID_COLOR = "0.45"  # the paper's model
#: APW's plate by the moment of inertia it is given (the ``inertia`` argument of the studies).
PLATE_WORDS = {"ellipse": "elliptic plate", "rectangle": "rectangular plate"}


#: The control-wing variants of :func:`control_comparison`: (variant, colour, line style).
CONTROL_LINES = (("rigid", RIGID_COLOR, "-"), ("added_mass", "#fdae6b", "--"),
                 ("refit_median", AM_COLOR, "-"))
CONTROL_WORDS = {"rigid": "paper's model",
                 "added_mass": "paper's coefficients + added mass (moment counted twice)",
                 "refit_median": "refit: added mass, e = 0, posterior-median coefficients"}


def control_comparison():
    """The control wing under the paper's model, with added mass on the paper's five
    coefficients (the lift's moment counted twice) and under the refit's posterior-median
    coefficients: descent angle per half-turn and tumbling rate against time."""
    beta_q = quoted.value("flight.control.beta")
    lo_O, hi_O = quoted.value("flight.Omega")
    fig, axes = figure(4.6, ncols=2)
    for variant, color, ls in CONTROL_LINES:
        label = CONTROL_WORDS[variant]
        f = studies.added_mass.control_long_flight(variant)
        ht = metrics.half_turns(f.df)
        s = studies.added_mass.control_summary(variant)
        axes[0].step(ht["t1"], ht["beta"], where="post", color=color, ls=ls, label=label)
        axes[0].axvline(s["transient"], color=color, ls=":", lw=1)
        df = f.df[f.df["t"] <= 2.5]
        axes[1].plot(df["t"], np.abs(df["thetadot"]), color=color, ls=ls, lw=1.2, label=label)
    axes[0].plot([], [], color="0.3", ls=":", lw=1, label="end of the transient")
    axes[0].axhline(beta_q, color="k", ls="--", lw=1,
                    label=f"β = {beta_q:g}°, quoted in the text")
    axes[0].set_xlim(0, 2.5)
    axes[0].set_ylim(20, 90)
    axes[0].set_xlabel(T_LABEL)
    axes[0].set_ylabel("descent angle β per half-turn (deg)")
    axes[0].set_title("(a) descent angle")
    axes[1].axhspan(lo_O, hi_O, color="0.85", zorder=0,
                    label=f"Ω quoted in the text ({lo_O:g}–{hi_O:g} rad/s)")
    axes[1].set_xlabel(T_LABEL)
    axes[1].set_ylabel(r"tumbling rate $|\dot\theta|$ (rad/s)")
    axes[1].set_title("(b) tumbling rate")
    return legend_below(fig, axes, ncol=1)


def transients_figure():
    """Fig. 6(c) out of sample, one panel per chordwise family: the transient against I* under
    the paper's model with the paper's coefficients (points), the 95 % bands of the calibrated
    paper's model and of the refit (median line), and the two scaling laws."""
    from flexwing.studies import bands

    tl = scaling.evaluate(scaling.derive_tau_linear().result)
    ta = scaling.derive_tau_angular().result
    line = studies.paper.chordwise_all()
    line = line[line["status"] == "ok"]
    rigid_band = bands.band_of(bands.flights("chordwise"), "transient")
    refit_band = bands.band_of(studies.added_mass.refit_flights(), "transient")
    fig, axes = figure(4.8, ncols=2, sharey=True)
    xmax = max(1.0, float(line["I_star"].max()))
    top = float(np.nanmax(np.concatenate([line["transient"].to_numpy(float),
                                          rigid_band["high"].to_numpy(float),
                                          refit_band["high"].to_numpy(float)])))
    for ax, fam, tag in zip(axes, designs.CHORDWISE, "ab", strict=True):
        e = line[line["family"] == fam]
        ax.plot(e["I_star"], e["transient"], "o", ms=4, color=RIGID_COLOR, mfc="white",
                label="paper's model, paper's coefficients")
        for b, color, label in ((rigid_band, RIGID_COLOR, "paper's model, calibrated"),
                                (refit_band, AM_COLOR, "refit (added mass, e = 0)")):
            d = b[b["family"] == fam].sort_values("I_star")
            ax.fill_between(d["I_star"], d["low"], d["high"], color=color, alpha=0.25, lw=0,
                            zorder=0, label=f"{label}: 95 % band")
            ax.plot(d["I_star"], d["median"], color=color, lw=1.4, label=f"{label}: median")
        xs = np.linspace(0, 1.05 * xmax, 100)
        ax.plot(xs, [tl] * len(xs), color="k", lw=1,
                label=r"$\tau_\mathrm{linear}$ (scaling law)")
        ax.plot(xs, [scaling.evaluate(ta, **{"I^*": x}) for x in xs], color="k", ls="--", lw=1,
                label=r"$\tau_\mathrm{angular}$ (scaling law)")
        ax.set_xlabel(ISTAR_LABEL + ", flexwing's")
        ax.set_title(f"({tag}) {FAMILY_WORDS[fam]}")
        ax.set_ylim(0, 1.05 * top)
    axes[0].set_ylabel("transient duration (s)")
    return legend_below(fig, axes, ncol=2)


def regime_figure():
    """APW's plate released from rest at 45 deg: period and regime against I*, for an
    elliptic plate (I = m a^2/4, the peer's mapping) and a rectangular one (I = m a^2/3)."""
    marks = {"fluttering": ("o", "fluttering"), "tumbling": ("^", "tumbling"),
             "mixed": ("x", "mixed")}
    fig, ax = figure(4.8)
    for inertia, color in (("ellipse", "#1f77b4"), ("rectangle", AM_COLOR)):
        df = studies.added_mass.regime_scan(inertia)
        ax.plot(df["I*"], df["period"], "-", color=color, lw=0.8, alpha=0.5)
        for reg, (mk, name) in marks.items():
            d = df[df["regime"] == reg]
            ax.plot(d["I*"], d["period"], mk, color=color, ms=6, mfc="white" if mk == "o" else
                    color, label=f"{PLATE_WORDS[inertia]}: {name}")
    for label, I_star, T, _ in studies.added_mass.PEER_CASES:
        ax.plot([I_star], [T], "*", color="k", ms=7,
                label="period quoted in the peer's comments" if label == "3a" else None)
    ax.set_xscale("log")
    ax.set_xticks([0.25, 0.5, 1, 2, 3, 5, 10], labels=["0.25", "0.5", "1", "2", "3", "5", "10"])
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel(r"dimensionless mass $I^*$ (APW's)")
    ax.set_ylabel(r"period $T$ (in units of $a/U$)")
    ax.set_ylim(0, 50)
    return legend_below(fig, ax, ncol=2)


def peer_table():
    """One row per peer case: the peer's numbers obtained here, flexwing's, and the verdicts of
    the registry's peer rows (computed now)."""

    score = claims.evaluate([c for c in claims.load() if c.origin == "peer"]).set_index("id")
    regime_names = {v: k for k, v in studies.added_mass.REGIME_CODES.items()}

    def cell(cid, what="flexwing"):
        if cid not in score.index:
            return None
        return score.loc[cid, what]

    def verdict(cid):
        if cid not in score.index:
            return "—"
        row = score.loc[cid]
        if row["verdict"] == "reproduced":
            return "yes"
        if row["verdict"] == "differs" and row["factor"] is not None:
            return f"no (×{row['factor']:.3g})"
        return str(row["verdict"])

    rows = []
    for label, I_star, T, _ in studies.added_mass.PEER_CASES:
        th, reg, per, q = (f"peer.run.theta_T.{label}", f"peer.run.regime.{label}",
                           f"peer.run.period.{label}", f"peer.quoted.period.{label}")
        per_peer = claims.get(per).value if per in score.index else None
        per_flex = studies.added_mass.peer_row(label)["period"]
        reg_peer, reg_flex = regime_names[claims.get(reg).value], regime_names[cell(reg)]
        rows.append({
            "case": label, "I*": I_star,
            "θ(T): peer, flexwing": f"{claims.get(th).value:.5f}, {cell(th):.5f}",
            "regime: peer, flexwing": reg_peer if reg_peer == reg_flex
            else f"{reg_peer}, {reg_flex}",
            "period: peer, flexwing": "—" if per_peer is None
            else f"{per_peer:.4g}, {per_flex:.4g}",
            "T quoted": T,
            "agrees with peer": ", ".join(verdict(c) for c in (th, reg, per)),
            "quoted T": verdict(q),
        })
    return pd.DataFrame(rows)
