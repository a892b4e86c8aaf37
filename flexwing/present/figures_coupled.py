"""Figures of the coupled-wing chapter (flexwing's extension): the paper's model (the
articulated model with its printed hinge terms) drawn first, as the reference, the coupled
model (flexwing's consistent baseline) beside it, and flexwing's derived-terms variant
labelled as a variant. Same house style as :mod:`flexwing.present.figures` (colours by
family; solid lines the paper's printed model, dashed the coupled model, dotted and lighter the
variant); quoted numbers are open black circles, nothing else is data. One text column wide,
no text below ``MIN_FONT_PT``, one legend below the axes, labels in words with units.

Every figure takes its sweeps or flights keyed by model name (``studies.coupled.MODELS``:
"printed", "coupled", "derived") and draws them in that order.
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

#: Line style of each model: the paper's model solid (the reference), the coupled baseline
#: dashed, the variant dotted and lighter.
MODEL_STYLE = {"printed": {"ls": "-", "marker": "o", "ms": 2.8, "lw": 1.5},
               "coupled": {"ls": "--", "marker": "s", "ms": 2.8, "mfc": "white", "lw": 1.3},
               "derived": {"ls": ":", "marker": "^", "ms": 2.4, "lw": 1.1, "alpha": 0.6}}
MODEL_LABEL = {"printed": "paper's model (printed terms)",
               "coupled": "coupled (consistent baseline)",
               "derived": "variant: derived hinge-on-axis terms"}


def _model_of(flight) -> str:
    """The key of ``MODEL_STYLE`` a flight was flown with: "coupled", or the articulated
    model's hinge terms ("printed", "derived")."""
    if flight.meta["model"] == "coupled":
        return "coupled"
    terms = flight.meta.get("hinge_terms", articulated.PAPER_MODEL)
    if terms not in MODEL_STYLE:
        raise ValueError(f"hinge_terms = {terms!r}: the coupled chapter's figures draw "
                         f"{tuple(MODEL_STYLE)}")
    return terms


def _folded_band(ax, df, fam, label):
    bad = df[df["status"] != "ok"]
    if len(bad):
        half = 0.5 * float(np.diff(np.sort(df["ratio"].unique())).min())
        ax.axvspan(bad["ratio"].min() - half, bad["ratio"].max() + half, color=COLORS[fam],
                   alpha=0.08, label=label)


def _wing_words(fam, ratio, model):
    return f"{FAMILY_WORDS[fam]}, $L_r/L$ = {ratio:g}, {MODEL_LABEL[model]}"


def performance(sweeps):
    """Fig. 3(d) under the three models: range and descent angle against L_r/L.
    ``sweeps[family][model]`` is a sweep table (model "printed", "coupled" or "derived",
    drawn in the order given); the band marks the designs whose hinge folds in the variant."""
    fig, (a1, a2) = figure(5.6, ncols=2)
    for fam, by_model in sweeps.items():
        for model, df in by_model.items():
            ok = df[df["status"] == "ok"]
            kw = dict(color=COLORS[fam], **MODEL_STYLE[model])
            a1.plot(ok["ratio"], ok["range"], label=f"{FAMILY_WORDS[fam]}, "
                    f"{MODEL_LABEL[model]}", **kw)
            a2.plot(ok["ratio"], ok["beta"], **kw)
        if "derived" in by_model:
            _folded_band(a1, by_model["derived"], fam,
                         f"{FAMILY_WORDS[fam]}: folds in the variant")
            _folded_band(a2, by_model["derived"], fam, None)
    q = quoted.value
    a1.axhline(0, color="0.6", lw=0.7)
    a1.plot([1.0], [q("flight.control.range")], **QUOTED_STYLE, label="quoted in the text")
    a2.plot([1.0], [q("flight.control.beta")], **QUOTED_STYLE)
    a1.plot([0.75], [q("flight.tips075.range")], **QUOTED_STYLE)
    a2.plot([0.75], [q("flight.tips075.beta")], **QUOTED_STYLE)
    for ax, lab in ((a1, "range (m; < 0: backwards)"), (a2, "descent angle β (deg)")):
        ax.set_xlabel(r"flexion ratio $L_r/L$")
        ax.set_ylabel(lab)
    return legend_below(fig, a1, ncol=1)


def trajectories(pairs, control_flight):
    """Fig. 3(c) under the three models: one panel per family, the control and the same wing
    under each model. ``pairs`` maps a family to a list of flights (drawn in order)."""
    fig, axes = figure(6.4, ncols=len(pairs), sharey=True, squeeze=False)
    for ax, (fam, flights) in zip(axes[0], pairs.items(), strict=True):
        ax.plot(control_flight.df["x"], control_flight.df["z"], color=COLORS["control"],
                label=FAMILY_WORDS["control"])
        for f in flights:
            model = _model_of(f)
            st = {k: v for k, v in MODEL_STYLE[model].items() if k not in ("marker", "ms", "mfc")}
            ax.plot(f.df["x"], f.df["z"], color=COLORS[fam], **st,
                    label=_wing_words(fam, f.wing.ratio, model))
        ax.axvline(0, color="0.7", lw=0.7)
        ax.set_aspect("equal")
        ax.set_xlabel(X_LABEL)
        ax.set_title(designs.FAMILY_LABELS[fam])
    axes[0, 0].set_ylabel(Z_LABEL + ", from the release point")
    return legend_below(fig, axes, ncol=1)


def flapping(pairs):
    """gamma(t) in the wing's own frame under each model, one panel per family."""
    fig, axes = figure(2.2 * len(pairs) + 1.6, nrows=len(pairs), sharex=True, squeeze=False)
    for ax, (fam, flights) in zip(axes[:, 0], pairs.items(), strict=True):
        for f in flights:
            model = _model_of(f)
            st = {k: v for k, v in MODEL_STYLE[model].items() if k not in ("marker", "ms", "mfc")}
            ax.plot(f.df["t"], np.degrees(f.df["gamma"]), color=COLORS[fam], **st,
                    label=_wing_words(fam, f.wing.ratio, model))
        ax.axhline(0, color="k", lw=0.8)
        ax.set_ylabel(r"flapping angle $\gamma$ (deg)")
        ax.set_title(designs.FAMILY_LABELS[fam])
    axes[-1, 0].set_xlabel(T_LABEL)
    return legend_below(fig, axes, ncol=1)


def shapes(pairs, n_shapes: int = 6):
    """Back views in the lab at the instants the wing is horizontal (second half of each
    flight), each model: one panel per family."""
    fig, axes = figure(4.8, ncols=len(pairs), squeeze=False)
    for ax, (fam, flights) in zip(axes[0], pairs.items(), strict=True):
        top = 3.0
        for f in flights:
            model = _model_of(f)
            st = {k: v for k, v in MODEL_STYLE[model].items() if k not in ("marker", "ms", "mfc")}
            hd = metrics.horizontal_deflection(f.df, t_from=f.duration / 2).iloc[-n_shapes:]
            for j, (_, r) in enumerate(hd.iterrows()):
                pts = np.array(articulated.pane_shape(f.wing, math.radians(r["lab_deflection"])))
                ax.plot(pts[:, 0] * 1e3, pts[:, 1] * 1e3, color=COLORS[fam], **st,
                        label=_wing_words(fam, f.wing.ratio, model) if j == 0 else None)
                top = max(top, float(np.abs(pts[:, 1]).max() * 1e3))
        ax.axhline(0, color="0.7", lw=0.8)
        ax.set_ylim(-1.25 * top, 1.25 * top)
        ax.set_xlabel("span position y (mm)")
        ax.set_ylabel("height (mm)")
        ax.set_title(designs.FAMILY_LABELS[fam])
    return legend_below(fig, axes, ncol=1)


def swing(sweeps, family: str = "flexible_base"):
    """Largest abs(gamma) in the second half of each flight against L_r/L, each model (in the
    order of ``sweeps[family]``); a design whose hinge folds is drawn at 90 deg (crosses)."""
    fig, ax = figure(4.2)
    for model, df in sweeps[family].items():
        ok, bad = df[df["status"] == "ok"], df[df["status"] != "ok"]
        ax.plot(ok["ratio"], ok["deflection_amplitude"], color=COLORS[family],
                label=MODEL_LABEL[model], **MODEL_STYLE[model])
        if len(bad):
            ax.plot(bad["ratio"], np.full(len(bad), 90.0), "x", color=COLORS[family],
                    alpha=MODEL_STYLE[model].get("alpha", 1.0),
                    label=f"{MODEL_LABEL[model]}: hinge folds")
    ax.axhline(90, color="k", lw=0.8, ls=":")
    ax.set_xlabel(LAMBDA_LABEL)
    ax.set_ylabel(r"largest $|\gamma|$, second half (deg)")
    ax.set_ylim(0, 100)
    ax.set_title(designs.FAMILY_LABELS[family])
    return legend_below(fig, ax, ncol=1)
