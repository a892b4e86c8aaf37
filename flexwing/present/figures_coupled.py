"""Figures of the coupled-wing chapter (flexwing's extension): the paper's decoupled
articulated model and the coupled one side by side. Same house style as
:mod:`flexwing.present.figures` (colours by family; solid lines the paper's decoupled model,
dashed the
coupled model); quoted numbers are open black circles, nothing else is data. One text column
wide, no text below ``MIN_FONT_PT``, one legend below the axes, labels in words with units.
"""

from __future__ import annotations

import math

import numpy as np

from flexwing.flight import metrics
from flexwing.models import articulated
from flexwing.paper import designs, quoted
from flexwing.present.figures import (
    COLORS,
    FAMILY_WORDS,
    LAMBDA_LABEL,
    QUOTED_STYLE,
    T_LABEL,
    X_LABEL,
    Z_LABEL,
    figure,
    legend_below,
)

MODEL_STYLE = {"decoupled": {"ls": "-", "marker": "o", "ms": 2.8},
               "coupled": {"ls": "--", "marker": "s", "ms": 2.8, "mfc": "white"}}
MODEL_LABEL = {"decoupled": "decoupled, derived terms", "coupled": "coupled (baseline)"}


def _folded_band(ax, df, fam, label):
    bad = df[df["status"] != "ok"]
    if len(bad):
        half = 0.5 * float(np.diff(np.sort(df["ratio"].unique())).min())
        ax.axvspan(bad["ratio"].min() - half, bad["ratio"].max() + half, color=COLORS[fam],
                   alpha=0.08, label=label)


def _wing_words(fam, ratio, model):
    return f"{FAMILY_WORDS[fam]}, $L_r/L$ = {ratio:g}, {MODEL_LABEL[model]}"


def performance(sweeps):
    """Fig. 3(d) under both models: range and descent angle against L_r/L.
    ``sweeps[family][model]`` is a sweep table (model "decoupled" or "coupled")."""
    fig, (a1, a2) = figure(5.0, ncols=2)
    for fam, by_model in sweeps.items():
        for model, df in by_model.items():
            ok = df[df["status"] == "ok"]
            kw = dict(color=COLORS[fam], **MODEL_STYLE[model])
            a1.plot(ok["ratio"], ok["range"], label=f"{FAMILY_WORDS[fam]}, "
                    f"{MODEL_LABEL[model]}", **kw)
            a2.plot(ok["ratio"], ok["beta"], **kw)
        _folded_band(a1, by_model["decoupled"], fam,
                     f"{FAMILY_WORDS[fam]}: folds in the paper's model")
        _folded_band(a2, by_model["decoupled"], fam, None)
    q = quoted.value
    a1.plot([1.0], [q("flight.control.range")], **QUOTED_STYLE, label="quoted in the text")
    a2.plot([1.0], [q("flight.control.beta")], **QUOTED_STYLE)
    a1.plot([0.75], [q("flight.tips075.range")], **QUOTED_STYLE)
    a2.plot([0.75], [q("flight.tips075.beta")], **QUOTED_STYLE)
    for ax, lab in ((a1, "range (m)"), (a2, "descent angle β (deg)")):
        ax.set_xlabel(r"flexion ratio $L_r/L$")
        ax.set_ylabel(lab)
    return legend_below(fig, a1, ncol=2)


def trajectories(pairs, control_flight):
    """Fig. 3(c) under both models: one panel per family, the control and the same wing
    under each model. ``pairs`` maps a family to a list of flights."""
    fig, axes = figure(6.0, ncols=len(pairs), sharey=True, squeeze=False)
    for ax, (fam, flights) in zip(axes[0], pairs.items(), strict=True):
        ax.plot(control_flight.df["x"], control_flight.df["z"], color=COLORS["control"],
                label=FAMILY_WORDS["control"])
        seen = set()
        for f in flights:
            model = "coupled" if f.meta["model"] == "coupled" else "decoupled"
            ls = ":" if (model in seen) else MODEL_STYLE[model]["ls"]
            seen.add(model)
            ax.plot(f.df["x"], f.df["z"], color=COLORS[fam], ls=ls,
                    label=_wing_words(fam, f.wing.ratio, model))
        ax.set_aspect("equal")
        ax.set_xlabel(X_LABEL)
        ax.set_title(designs.FAMILY_LABELS[fam])
    axes[0, 0].set_ylabel(Z_LABEL + ", from the release point")
    return legend_below(fig, axes, ncol=1)


def flapping(pairs):
    """gamma(t) in the wing's own frame under both models, one panel per family."""
    fig, axes = figure(2.2 * len(pairs) + 1.2, nrows=len(pairs), sharex=True, squeeze=False)
    for ax, (fam, flights) in zip(axes[:, 0], pairs.items(), strict=True):
        for f in flights:
            model = "coupled" if f.meta["model"] == "coupled" else "decoupled"
            ax.plot(f.df["t"], np.degrees(f.df["gamma"]), color=COLORS[fam],
                    ls=MODEL_STYLE[model]["ls"], lw=1.2,
                    alpha=1.0 if model == "coupled" else 0.6,
                    label=_wing_words(fam, f.wing.ratio, model))
        ax.axhline(0, color="k", lw=0.8)
        ax.set_ylabel(r"flapping angle $\gamma$ (deg)")
        ax.set_title(designs.FAMILY_LABELS[fam])
    axes[-1, 0].set_xlabel(T_LABEL)
    return legend_below(fig, axes, ncol=1)


def shapes(pairs, n_shapes: int = 6):
    """Back views in the lab at the instants the wing is horizontal (second half of each
    flight), both models: one panel per family."""
    fig, axes = figure(4.4, ncols=len(pairs), squeeze=False)
    for ax, (fam, flights) in zip(axes[0], pairs.items(), strict=True):
        top = 3.0
        for f in flights:
            model = "coupled" if f.meta["model"] == "coupled" else "decoupled"
            hd = metrics.horizontal_deflection(f.df, t_from=f.duration / 2).iloc[-n_shapes:]
            for j, (_, r) in enumerate(hd.iterrows()):
                pts = np.array(articulated.pane_shape(f.wing, math.radians(r["lab_deflection"])))
                ax.plot(pts[:, 0] * 1e3, pts[:, 1] * 1e3, color=COLORS[fam],
                        ls=MODEL_STYLE[model]["ls"], lw=1.2,
                        alpha=1.0 if model == "coupled" else 0.55,
                        label=_wing_words(fam, f.wing.ratio, model) if j == 0 else None)
                top = max(top, float(np.abs(pts[:, 1]).max() * 1e3))
        ax.axhline(0, color="0.7", lw=0.8)
        ax.set_ylim(-1.25 * top, 1.25 * top)
        ax.set_xlabel("span position y (mm)")
        ax.set_ylabel("height (mm)")
        ax.set_title(designs.FAMILY_LABELS[fam])
    return legend_below(fig, axes, ncol=1)


def swing(sweeps, family: str = "flexible_base"):
    """Largest abs(gamma) in the second half of each flight against L_r/L, both models; a
    design whose hinge folds is drawn at 90 deg (crosses)."""
    fig, ax = figure(4.0)
    for model, df in sweeps[family].items():
        ok, bad = df[df["status"] == "ok"], df[df["status"] != "ok"]
        ax.plot(ok["ratio"], ok["deflection_amplitude"], color=COLORS[family],
                label=MODEL_LABEL[model], **MODEL_STYLE[model])
        if len(bad):
            ax.plot(bad["ratio"], np.full(len(bad), 90.0), "x", color=COLORS[family],
                    label=f"{MODEL_LABEL[model]}: hinge folds")
    ax.axhline(90, color="k", lw=0.8, ls=":")
    ax.set_xlabel(LAMBDA_LABEL)
    ax.set_ylabel(r"largest $|\gamma|$, second half (deg)")
    ax.set_ylim(0, 100)
    ax.set_title(designs.FAMILY_LABELS[family])
    return legend_below(fig, ax, ncol=2)
