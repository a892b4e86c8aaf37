"""One function per figure or table of the book, each returning a matplotlib Figure (or a
DataFrame for tables), in one shared house style. Chapters set captions and labels; the
functions only draw. Each function's name is the provenance line printed under its figure.

House style (``apply_style``):

* every figure is drawn at the width of the book's text column, ``COLUMN_PX`` pixels at
  ``DPI`` (measured in the built HTML at a 1400 px window), so the PNG is shown at its own size
  and its text at the size it was drawn: no text below 9 pt;
* axis labels in words, with the symbol and the unit ("time t (s)");
* families named in words (``FAMILY_WORDS``), never by their code names;
* legends below the axes (``legend_below``), never on the data;
* panel titles name the quantity they show.

Numbers quoted in the paper's text are drawn as open black markers labelled "quoted in the
text" and nothing else; no figure shows digitised or synthesised measurements. The schematics
(``pane_idealization``, ``force_diagram``, ``release_setup``, ``scaling_loads``) are drawn from
the model's own geometry and state, never from the paper's pictures.
"""

from __future__ import annotations

import math

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from flexwing import studies
from flexwing.derive import scaling
from flexwing.flight import metrics
from flexwing.models import aero, articulated, one_hinge, stiffness
from flexwing.paper import designs, quoted
from flexwing.paper.constants import PAPER

#: Width of the figures in the book's text column and the resolution they are drawn at.
#: Measured in Chromium on the built HTML (sphinx-book-theme 1.3) at a 1400 px window: the
#: text column is 784 px and a figure's image box 768 px. A figure ``COLUMN_IN`` wide is a PNG
#: of about ``COLUMN_PX`` pixels (plus the tight bounding box's 10 px), shown at 100 %.
COLUMN_PX = 756
DPI = 100
COLUMN_IN = COLUMN_PX / DPI
#: Smallest font size (pt) any text of a figure may have at the size it is drawn.
MIN_FONT_PT = 9.0

COLORS = {
    "control": "0.15",
    "flexible_tips": "#1f77b4",
    "flexible_base": "#d62728",
    "thick_edges": "#9acd32",
    "thick_middle": "#2e8b57",
    "model": "0.55",
}
#: Family names as words, for legends and titles.
FAMILY_WORDS = {
    "control": "control (uniform)",
    "flexible_tips": "flexible tips",
    "flexible_base": "flexible base",
    "thick_edges": "thick edges",
    "thick_middle": "thick middle",
}
#: The fitted parameters as the paper writes them.
PARAMETER_SYMBOLS = {"C_L": "$C_L$", "C_R": "$C_R$", "C_D": "$C_D$", "e": "$e$", "mu": r"$\mu$"}
QUOTED_STYLE = {"marker": "o", "mfc": "white", "mec": "k", "ms": 7, "ls": "none", "zorder": 5}

X_LABEL = "horizontal distance x (m)"
Z_LABEL = "height z (m)"
T_LABEL = "time t (s)"
LAMBDA_LABEL = r"flexion ratio $L_r/L$ (rigid length / span)"
ISTAR_LABEL = r"moment of inertia $I^* = I/(\rho L W^4)$"


def apply_style():
    """The book's matplotlib style (see the module docstring)."""
    mpl.rcParams.update({
        "figure.dpi": DPI, "savefig.dpi": DPI, "figure.figsize": (COLUMN_IN, 3.6),
        "font.size": 10, "axes.titlesize": 10, "axes.labelsize": 10,
        "xtick.labelsize": 9, "ytick.labelsize": 9, "legend.fontsize": 9,
        "legend.title_fontsize": 9, "figure.titlesize": 10,
        "axes.spines.top": False, "axes.spines.right": False, "axes.grid": True,
        "grid.alpha": 0.3, "figure.constrained_layout.use": True, "lines.linewidth": 1.6,
        "legend.frameon": False, "mathtext.fontset": "dejavusans",
    })


def figure(height: float = 3.6, **kw):
    """A figure (and axes, as ``plt.subplots``) one text column wide."""
    return plt.subplots(figsize=(COLUMN_IN, height), **kw)


def legend_below(fig, axes=None, ncol: int = 2, handles=None, labels=None):
    """One legend for the whole figure, centred below the axes (off the data)."""
    if handles is None:
        handles, labels, seen = [], [], set()
        for ax in np.atleast_1d(axes if axes is not None else fig.axes).ravel():
            for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
                if lab not in seen and not lab.startswith("_"):
                    seen.add(lab)
                    handles.append(h)
                    labels.append(lab)
    if handles:
        fig.legend(handles, labels, loc="outside lower center", ncol=ncol,
                   handlelength=1.8, columnspacing=1.2)
    return fig


def legend_right(fig, ax, handles=None, labels=None):
    """One legend to the right of the axes (for figures whose axes keep an equal aspect)."""
    if handles is None:
        handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside right center", handlelength=1.8)
    return fig


def wing_label(wing, inertia: bool = False) -> str:
    """A wing named in words: "flexible tips, L_r/L = 0.25" (I* appended on request)."""
    if wing.family == "control":
        text = FAMILY_WORDS["control"]
    else:
        sym = "$L_r/L$" if wing.is_spanwise else "$W_r/W$"
        text = f"{FAMILY_WORDS[wing.family]}, {sym} = {wing.ratio:g}"
    if inertia:
        text += f", $I^*$ = {wing.I_star:.2f}"
    return text


def text_sizes(fig) -> list[float]:
    """Font sizes (pt) of every visible text of ``fig``, for the house-style tests."""
    fig.canvas.draw()
    return [t.get_fontsize() for t in fig.findobj(mpl.text.Text)
            if t.get_visible() and t.get_text().strip()]


# ------------------------------------------------------------------------- wing designs
def design_table(spanwise_ratios=designs.TABLE1_SPANWISE_RATIOS,
                 chordwise_ratios=designs.TABLE1_CHORDWISE_RATIOS) -> pd.DataFrame:
    """Table 1 rebuilt: every derived column, in table units (mm, g, ...)."""
    wings = [designs.control()]
    for fam in designs.SPANWISE:
        wings += [designs.FACTORIES[fam](r) for r in spanwise_ratios]
    for fam in designs.CHORDWISE:
        wings += [designs.FACTORIES[fam](r) for r in chordwise_ratios]
    rows = []
    for w in wings:
        s = w.summary()
        rows.append({
            "family": FAMILY_WORDS[w.family].replace(" (uniform)", ""),
            "L_r/L or W_r/W": "—" if w.family == "control" else f"{w.ratio:g}",
            "L_f (mm)": s["L_f"] * 1e3, "h_r (mm)": s["h_r"] * 1e3, "W_r (mm)": s["W_r"] * 1e3,
            "m (g)": s["mass"] * 1e3, "I/(ρLW⁴)": s["I_star"], "Cy": s["Cy"],
            "K (mN m/rad)": s["K"] * 1e3 if math.isfinite(s["K"]) else float("nan"),
            "k_s (µN m s)": s["k_s"] * 1e6, "I_x (kg m²)": s["I_x"],
        })
    return pd.DataFrame(rows)


def model_parameter_table() -> pd.DataFrame:
    """The supplement's "Model parameters" table with flexwing's values."""
    ae = PAPER.aero
    rows = []
    for label, K, ks in [("Rigid", "—", "—"),
                         ("Flexible tips", "8 E J / L_f = 4 E J / (L_f/2)", "4.5e-5 · L_f/2"),
                         ("Flexible middle", "4 E J / L_f", "4.5e-5 · L_f")]:
        rows.append({"model": label, "C_L": ae.C_L, "C_R": ae.C_R, "C_D": ae.C_D, "e": ae.e,
                     "μ": ae.mu, "K": K, "k_s (N m s)": ks})
    return pd.DataFrame(rows)


def design_sketches():
    """Thickness profiles of the families (the grey regions of the paper's Table 1): spanwise
    designs along the span (top row), chordwise designs along the chord (bottom row)."""
    fig, axes = figure(4.3, nrows=2, ncols=3, sharey=True)
    rows = [[("control", 1.0), ("flexible_tips", 0.5), ("flexible_base", 0.5)],
            [("control", 1.0), ("thick_edges", 0.4), ("thick_middle", 0.4)]]
    for r, cases in enumerate(rows):
        for ax, (fam, ratio) in zip(axes[r], cases, strict=True):
            w = designs.Wing(fam, ratio)
            chordwise = r == 1
            prof = w.chord_profile() if chordwise else w.span_profile()
            for lo, hi, t in prof:
                shade = "0.6" if t > w.h_f * 1.01 else "0.92"
                ax.add_patch(mpl.patches.Rectangle((lo * 1e3, 0), (hi - lo) * 1e3, t * 1e3,
                                                   fc=shade, ec="k", lw=0.8))
            span = (w.W if chordwise else w.L) * 1e3
            ax.set_xlim(-span / 2 * 1.05, span / 2 * 1.05)
            ax.set_ylim(0, 0.9)
            ax.set_title(wing_label(w))
            ax.set_xlabel("chord position ξ (mm)" if chordwise else "span position y (mm)")
            ax.grid(False)
        axes[r][0].set_ylabel("thickness (mm)")
    return fig
# ------------------------------------------------------------------------- scaling laws
def moment_ratio_figure(paper_wings=designs.TABLE1_SPANWISE_RATIOS):
    """The paper's Fig. 2(c) rebuilt: M_aero/M_inertia against L_r/L for both spanwise
    families, under the paper's closure (a = g, solid) and the self-consistent deceleration
    (dashed)."""
    lam = np.linspace(0.01, 1.0, 200)
    fig, ax = figure(3.9)
    for fam, label in [("flexible_tips", "flexible tips (bend up, ∪)"),
                       ("flexible_base", "flexible base (bend down, ∩)")]:
        ax.plot(lam, moment_ratios(fam, lam), color=COLORS[fam], label=label)
        pts = [r for r in paper_wings if r < 1]
        ax.plot(pts, moment_ratios(fam, pts), "s", color=COLORS[fam], ms=5)
        ax.plot(lam, [studies.paper.moment_ratio_consistent(fam, float(x)) for x in lam], ls="--",
                color=COLORS[fam], lw=1.2)
    ax.axhline(1.0, color="k", lw=1, ls=":")
    ax.set_xlabel(LAMBDA_LABEL)
    ax.set_ylabel(r"moment ratio $M_\mathrm{aero}/M_\mathrm{inertia}$")
    ax.set_ylim(0, 3.3)
    handles, labels = ax.get_legend_handles_labels()
    handles += [mpl.lines.Line2D([], [], color="0.4", ls="--", lw=1.2),
                mpl.lines.Line2D([], [], color="0.4", marker="s", ms=5, ls="none"),
                mpl.lines.Line2D([], [], color="k", ls=":", lw=1)]
    labels += ["dashed: self-consistent a = (pA − mg)/m", "squares: the paper's Table 1 designs",
               "moments balance (above: bends up)"]
    return legend_below(fig, handles=handles, labels=labels, ncol=2)


def moment_ratios(family: str, lam) -> np.ndarray:
    """M_aero/M_inertia at each lambda (a = g), through ``studies.paper.moment_ratio``."""
    return np.array([studies.paper.moment_ratio(family, float(x)) for x in np.atleast_1d(lam)])


def scaling_loads(ratio: float = 0.5):
    """The paper's Fig. S1 rebuilt from the scaling argument: the loads per unit span on a
    horizontal wing (aerodynamic pressure up, weight and deceleration down, a = g) for (a)
    flexible tips and (b) a flexible base, drawn along the span from the wing's own layout.
    The moving parts are shaded; the arrows' lengths are the loads to one scale."""
    mat = PAPER.materials
    fig, axes = figure(4.6, nrows=2, sharex=True)
    q_aero = 0.5 * mat.rho * mat.V_g**2  # pressure, N/m^2 (times W: per unit span)
    scale = None
    for ax, fam, tag in zip(axes, designs.SPANWISE, "ab", strict=True):
        w = designs.Wing(fam, ratio)
        W = w.W
        prof = w.span_profile()
        # loads per unit span (N/m) on each section: the scaling argument's rho_s, a = g
        ys = np.linspace(-w.L / 2, w.L / 2, 25)
        t_at = np.array([next(t for lo, hi, t in prof if lo - 1e-12 <= y <= hi + 1e-12)
                         for y in ys])
        aero_load = q_aero * W * np.ones_like(ys)
        inertia_load = mat.rho_s * t_at * 2 * mat.g * W
        if scale is None:
            scale = 0.9 / max(aero_load.max(), inertia_load.max())
        moving = [(lo, hi) for lo, hi, t in prof
                  if (fam == "flexible_tips" and abs(lo) + abs(hi) > 0 and t == w.h_f)]
        if fam == "flexible_base":
            moving = [(-w.L / 2, 0.0), (0.0, w.L / 2)]
        for lo, hi in moving:
            ax.axvspan(lo * 1e3, hi * 1e3, color=COLORS[fam], alpha=0.08, lw=0)
        for lo, hi, t in prof:
            ax.add_patch(mpl.patches.Rectangle((lo * 1e3, -0.04), (hi - lo) * 1e3, t * 1e2,
                                               fc="0.6" if t > w.h_f * 1.01 else "0.92",
                                               ec="k", lw=0.8))
        for y, fa, fi in zip(ys, aero_load, inertia_load, strict=True):
            ax.annotate("", (y * 1e3, 0.08 + fa * scale), (y * 1e3, 0.08),
                        arrowprops={"arrowstyle": "-|>", "color": COLORS["flexible_tips"],
                                    "lw": 1.1})
            ax.annotate("", (y * 1e3, -0.06 - fi * scale), (y * 1e3, -0.06),
                        arrowprops={"arrowstyle": "-|>", "color": COLORS["flexible_base"],
                                    "lw": 1.1})
        hinges = [-w.L_r / 2, w.L_r / 2] if fam == "flexible_tips" else [0.0]
        ax.plot(np.array(hinges) * 1e3, [0.0] * len(hinges), "o", ms=7, mfc="white", mec="k",
                zorder=6)
        ax.set_ylim(-1.05, 1.05)
        ax.set_yticks([])
        ax.grid(False)
        ax.spines["left"].set_visible(False)
        ax.set_title(f"({tag}) {wing_label(w)}: "
                     + ("each tip turns about its hinge" if fam == "flexible_tips"
                        else "each half-wing turns about the midspan hinge"))
    axes[-1].set_xlabel("span position y (mm)")
    handles = [mpl.lines.Line2D([], [], color=COLORS["flexible_tips"], marker=">", ls="-"),
               mpl.lines.Line2D([], [], color=COLORS["flexible_base"], marker=">", ls="-"),
               mpl.lines.Line2D([], [], ls="none", marker="o", mfc="white", mec="k"),
               mpl.patches.Patch(color="0.6")]
    labels = [r"aerodynamic load $\rho W V_g^2/2$ per unit span",
              r"weight and deceleration $\rho_s t\,(a+g)\,W$, $a = g$",
              "hinge", "multi-sheet (rigid) region"]
    return legend_below(fig, handles=handles, labels=labels, ncol=2)


def buckling_table() -> pd.DataFrame:
    rows = studies.paper.buckling_numbers()
    df = pd.DataFrame(rows)
    df["family"] = df["family"].map(designs.FAMILY_LABELS)
    df["L_hat (mm)"] = df.pop("L_hat") * 1e3
    df = df.rename(columns={"ratio": "L_r/L", "N_b": "(F_c/F_e)^(1/4)",
                            "N_c": "threshold N_c"})
    df["folds (N_b > N_c)"] = np.where(df["(F_c/F_e)^(1/4)"] > df["threshold N_c"], "yes", "no")
    return df


def threshold_table(Omega: float | None = None) -> pd.DataFrame:
    """Each spanwise Table 1 ratio of a flexible base: its buckling number at Omega (default the
    top of the measured range) against the three divergence thresholds (hinge on the spin axis,
    free body, free body with heavy rigid ends) and the end-load spring over the paper's."""
    Omega = PAPER.scaling.Omega_max if Omega is None else Omega
    rows = []
    for lam in designs.TABLE1_SPANWISE_RATIOS:
        if lam >= 1:
            continue
        w = designs.FACTORIES["flexible_base"](lam)
        nb = scaling.evaluate(scaling.buckling_number(), Omega=Omega, ell=w.L_hat)
        cols = {"hinge on axis": scaling.divergence_threshold("flexible_base", lam),
                "free body": scaling.divergence_threshold_free("flexible_base", lam),
                "heavy ends": scaling.divergence_threshold_end_load(lam)}
        row = {"L_r/L": lam, "N_b": nb, **cols}
        for k, v in cols.items():
            row[f"folds, {k}"] = "yes" if nb > v else "no"
        row["spring ratio"] = scaling.evaluate(
            (scaling.derive_end_load_stiffness_base().result / scaling.PRINTED["K"]).subs(
                {scaling.L_hat: scaling.L_f}).subs(scaling.L_f, (1 - scaling.lam) * scaling.L),
            **{"lambda": lam})
        rows.append(row)
    return pd.DataFrame(rows)


def time_scales_figure():
    """tau_linear (flat) and tau_angular (linear in I*) against I/(rho L W^4)."""
    tl = scaling.evaluate(scaling.derive_tau_linear().result)
    ta_expr = scaling.derive_tau_angular().result
    I_c = scaling.evaluate(scaling.derive_transition().result)
    Is = np.linspace(0, 10, 200)
    ta = np.array([scaling.evaluate(ta_expr, **{"I^*": x}) for x in Is])
    fig, ax = figure(3.8)
    ax.plot(Is, np.full_like(Is, tl), color="k",
            label=r"$\tau_\mathrm{linear}$: turning the path (linear momentum)")
    ax.plot(Is, ta, color=COLORS["thick_edges"],
            label=r"$\tau_\mathrm{angular}$: spinning up (angular momentum)")
    ax.axvline(I_c, color="0.5", ls=":", lw=1, label=f"crossover, $I^*$ = {I_c:.2f}")
    for fam in designs.CHORDWISE:
        xs = [designs.FACTORIES[fam](r).I_star for r in designs.TABLE1_CHORDWISE_RATIOS]
        ax.plot(xs, np.zeros_like(xs) + 0.005, "|", ms=12, color=COLORS[fam],
                label=f"{FAMILY_WORDS[fam]} wings, $I^*$ as flexwing computes it")
    I_paper = quoted.value("table1.I_star")
    ax.plot([I_paper], [0.005], **QUOTED_STYLE,
            label=f"control's $I^*$ = {I_paper:.2f} tabulated in the paper's Table 1")
    ax.set_xlabel(ISTAR_LABEL)
    ax.set_ylabel("transient time scale τ (s)")
    ax.set_ylim(0, None)
    return legend_below(fig, ax, ncol=2)


# ------------------------------------------------------------------------- rigid wing
def coefficient_curves(forms=aero.FORMS):
    """The lift and drag coefficient curves c_L(alpha), c_D(alpha) of each form."""
    al = np.linspace(0, math.pi / 2, 200)
    fig, ax = figure(3.8)
    styles = {"sinusoidal": "-", "normal-force": "--", "early-stall": ":"}
    for form in forms:
        c_L, c_D = aero.coefficients(al, form=form)
        ax.plot(np.degrees(al), c_L, styles[form], color=COLORS["flexible_tips"],
                label=f"lift $c_L$, {form}")
        ax.plot(np.degrees(al), c_D, styles[form], color=COLORS["flexible_base"],
                label=f"drag $c_D$, {form}")
    ax.axhline(PAPER.aero.C_L, color="0.6", lw=0.8,
               label=f"the paper's maxima $C_L$ = {PAPER.aero.C_L:g}, $C_D$ = {PAPER.aero.C_D:g}")
    ax.axhline(PAPER.aero.C_D, color="0.6", lw=0.8)
    ax.set_xlabel(r"angle of attack $\alpha$ (deg)")
    ax.set_ylabel("lift or drag coefficient")
    ax.set_xticks([0, 15, 30, 45, 60, 75, 90])
    return legend_below(fig, ax, ncol=3)


def wing_outline(ax, x, z, theta, W, **kw):
    """Draw the wing's chord as a segment centred on (x, z)."""
    dx, dz = W / 2 * math.cos(theta), W / 2 * math.sin(theta)
    ax.plot([x - dx, x + dx], [z - dz, z + dz], **kw)


def control_validation(flight, every: float = 0.04):
    """The paper's Fig. S4 rebuilt: (a) trajectory with outlines, (b) speed and, below it,
    the acceleration the paper shows as an inset, (c) tumbling rate."""
    df, W = flight.df, flight.wing.W
    fig, axd = plt.subplot_mosaic([["a", "b"], ["a", "b2"], ["a", "c"]],
                                  figsize=(COLUMN_IN, 5.6),
                                  gridspec_kw={"width_ratios": [1, 1.25],
                                               "height_ratios": [1.2, 0.8, 1.2]})
    ax = axd["a"]
    ax.plot(df["x"], df["z"], color=COLORS["model"], lw=3, alpha=0.6,
            label="model: path of the centre")
    for t in np.arange(0, df["t"].iloc[-1], every):
        r = df.iloc[int(np.searchsorted(df["t"], t))]
        wing_outline(ax, r["x"], r["z"], r["theta"], W, color="k", lw=1.2)
    ax.plot([], [], color="k", lw=1.2, label=f"chord every {every * 1e3:.0f} ms")
    quoted_range = quoted.value("flight.control.range")
    ax.plot([quoted_range], [-flight.H], **QUOTED_STYLE,
            label=f"range quoted in the text ({quoted_range:g} m)")
    ax.set_aspect("equal")
    ax.set_xlabel(X_LABEL)
    ax.set_ylabel(Z_LABEL)
    ax.set_title("(a) trajectory")
    ax = axd["b"]
    ax.plot(df["t"], df["speed"], color=COLORS["model"], lw=2)
    lo, hi = quoted.value("flight.V")
    ax.axhspan(lo, hi, color="k", alpha=0.08, label=f"$V$ = {lo:g}–{hi:g} m/s quoted in the text")
    ax.set_ylabel("speed |v| (m/s)")
    ax.set_title("(b) speed and acceleration")
    ax.tick_params(labelbottom=False)
    ax = axd["b2"]
    ax.plot(df["t"], df["acceleration"] / PAPER.materials.g, color="k", lw=0.8)
    ax.axhline(1, color="0.5", ls="--", lw=0.8)
    ax.set_ylabel("acceleration\n|dv/dt| / g")
    ax.sharex(axd["b"])
    ax.tick_params(labelbottom=False)
    ax = axd["c"]
    ax.plot(df["t"], df["thetadot"], color=COLORS["model"], lw=2)
    lo, hi = quoted.value("flight.Omega")
    ax.axhspan(lo, hi, color="0.4", alpha=0.12,
               label=f"Ω = {lo:g}–{hi:g} rad/s quoted in the text")
    ax.sharex(axd["b"])
    ax.set_xlabel(T_LABEL)
    ax.set_ylabel(r"tumbling rate $\dot\theta$ (rad/s)")
    ax.set_title("(c) tumbling rate")
    return legend_below(fig, list(axd.values()), ncol=2)


def half_turn_figure(flight, beta_terminal: float, transient: float):
    """Phase-averaged descent angle per half-turn, with the 2 deg band and the transient."""
    ht = metrics.half_turns(flight.df)
    fig, ax = figure(3.6)
    mid = 0.5 * (ht["t0"] + ht["t1"])
    ax.plot(mid, ht["beta"], "o-", color=COLORS["model"], ms=4,
            label="descent angle averaged over each half-turn")
    ax.axhspan(beta_terminal - 2, beta_terminal + 2, color=COLORS["thick_middle"], alpha=0.15,
               label="terminal β ± 2°")
    ax.axvline(transient, color="k", ls=":", lw=1, label=f"transient ends, t = {transient:.2f} s")
    ax.axhline(quoted.value("flight.control.beta"), color="k", lw=0.8, ls="--",
               label="β = 43° quoted in the text")
    ax.set_xlabel(T_LABEL)
    ax.set_ylabel("descent angle β (deg)")
    return legend_below(fig, ax, ncol=2)


def sensitivity_figure(table: pd.DataFrame):
    """Response of beta, V, Omega and range to +-20 % in each adjustable parameter."""
    metrics_ = [("beta", "descent angle β", "°", "deg", ".1f"),
                ("V", "speed V", " m/s", "m/s", ".2f"),
                ("Omega", "tumbling rate Ω", " rad/s", "rad/s", ".1f"),
                ("range", "range from release", " m", "m", ".2f")]
    fig, axes = figure(5.0, nrows=2, ncols=2, sharey=True)
    params = [p for p in dict.fromkeys(table["parameter"]) if p != "baseline"]
    base = table[table["change"] == 0].iloc[0]
    y = np.arange(len(params))
    for ax, (col, name, sym, unit, fmt) in zip(axes.ravel(), metrics_, strict=True):
        for sign, color in [(-0.2, COLORS["flexible_base"]), (0.2, COLORS["flexible_tips"])]:
            vals = [table[(table["parameter"] == p) & np.isclose(table["change"], sign)][col]
                    .iloc[0] - base[col] for p in params]
            ax.barh(y + (0.18 if sign > 0 else -0.18), vals, height=0.34, color=color,
                    label=f"parameter changed by {sign:+.0%}")
        ax.axvline(0, color="k", lw=0.8)
        ax.set_xlabel(f"change in {name} ({unit})")
        ax.set_title(f"{name}: baseline {format(base[col], fmt)}{sym}")
    axes[0][0].set_yticks(y, [PARAMETER_SYMBOLS.get(p, p) for p in params])
    for ax in axes[:, 0]:
        ax.set_ylabel("fitted parameter")
    return legend_below(fig, axes, ncol=2)


# ------------------------------------------------------------------------- schematics
def _spring(ax, x, y, r=2.2, turns=2.5, color="k", **kw):
    """A torsional spring drawn as a spiral centred on (x, y) (data units)."""
    ph = np.linspace(0, 2 * math.pi * turns, 120)
    rad = r * (0.25 + 0.75 * ph / ph[-1])
    ax.plot(x + rad * np.cos(ph), y + rad * np.sin(ph), color=color, lw=0.9, **kw)


def _pane(ax, origin, ang, s0, s1, thick, shade):
    """One pane segment from distance ``s0`` to ``s1`` along direction ``ang`` (rad) from
    ``origin``, ``thick`` thick on its upper side (data units)."""
    c, s = math.cos(ang), math.sin(ang)
    nrm = np.array([-s, c]) if c >= 0 else np.array([s, -c])  # the upward normal
    o, d = np.asarray(origin, float), np.array([c, s])
    corners = [o + s0 * d, o + s1 * d, o + s1 * d + thick * nrm, o + s0 * d + thick * nrm]
    ax.add_patch(mpl.patches.Polygon(corners, closed=True, fc=shade, ec="k", lw=0.8))


def _dimension(ax, a, b, z, text):
    ax.annotate("", (a, z), (b, z), arrowprops={"arrowstyle": "<->", "lw": 0.7, "color": "0.3",
                                                 "shrinkA": 0, "shrinkB": 0})
    ax.text(0.5 * (a + b), z - 1.2, text, fontsize=9, ha="center", va="top")


def pane_idealization(gamma_deg: float = 18.0, ratio: float = 0.5, exaggerate: float = 20.0):
    """The paper's Fig. 4 and Fig. S2 rebuilt from the models' own geometry: back views of
    (a) the rigid control, one pane; (b) a tip-flexible wing, three panes hinged at
    y = ±L_r/2; (c) a base-flexible wing, two panes hinged at midspan. The moving panes are
    deflected by γ (exaggerated) and laid out as the model's ``Wing.pane_layout`` says
    (thickness drawn ``exaggerate`` times); every hinge carries a torsional spring K and a
    damper k_s; G marks the centre of the middle pane, where the body frame sits."""

    g = math.radians(gamma_deg)
    wings = [designs.control(), designs.flexible_tips(ratio), designs.flexible_base(ratio)]
    # rows as tall as what they show: the control is flat, the base's half-wings rise most
    tops = [9.0, 15.0, 33.0]
    fig, axes = figure(6.3, nrows=3, sharex=True,
                       gridspec_kw={"height_ratios": [t + 12 for t in tops]})
    ex = exaggerate

    def shade(t, w):
        return "0.6" if t > w.h_f * 1.01 else "0.92"

    for ax, w, tag in zip(axes, wings, "abc", strict=True):
        L2 = w.L / 2 * 1e3
        if w.family == "control":
            _pane(ax, (0, 0), 0.0, -L2, L2, w.h * 1e3 * ex, "0.6")
            hinges = []
            ax.set_title(f"({tag}) rigid control: one pane of thickness h")
            _dimension(ax, -L2, L2, -5, "L")
        else:
            # hinge positions from the model's back-view outline (its first right-hand point)
            pts = np.array(articulated.pane_shape(w, g)) * 1e3
            right = pts[pts[:, 0] >= -1e-9]
            y0 = float(right[0, 0])
            hinges = [(-y0, 0.0), (y0, 0.0)] if y0 > 0 else [(0.0, 0.0)]
            if y0 > 0:  # the rigid middle pane between the hinges
                _pane(ax, (0, 0), 0.0, -y0, y0, w.h_r * 1e3 * ex, "0.6")
            for (hy, hz), ang in ((hinges[-1], g), (hinges[0], math.pi - g)):
                for s0, s1, t in w.pane_layout():
                    _pane(ax, (hy, hz), ang, s0 * 1e3, s1 * 1e3, t * 1e3 * ex, shade(t, w))
            hy, hz = hinges[-1]
            ax.plot([hy, hy + 24], [hz, hz], color="0.4", lw=0.7, ls="--")
            ax.add_patch(mpl.patches.Arc((hy, hz), 40, 40, theta1=0, theta2=gamma_deg,
                                         color="k", lw=0.9))
            ax.text(hy + 21.5, hz + 2.0, "γ", fontsize=10)
            for hy, hz in hinges:
                _spring(ax, hy, hz - 3.2, color=COLORS[w.family])
                ax.plot([hy], [hz], "o", ms=6, mfc="white", mec="k", zorder=6)
            if w.family == "flexible_tips":
                ax.set_title(f"({tag}) flexible tips, $L_r/L$ = {ratio:g}: three panes, "
                             r"hinges at $y = \pm L_r/2$")
                _dimension(ax, -y0, y0, -7, r"$L_r$, thickness $h_r$")
                _dimension(ax, y0, L2, -7, r"$L_f/2$, one sheet")
            else:
                ax.set_title(f"({tag}) flexible base, $L_r/L$ = {ratio:g}: two panes, "
                             "hinge at midspan")
                lf2 = w.L_f / 2 * 1e3
                _dimension(ax, -lf2, lf2, -7, r"$L_f$, one sheet")
                _dimension(ax, lf2, L2, -7, r"$L_r/2$, $h_r$")
        ax.plot([0], [0], "+", color="k", ms=10, mew=1.5, zorder=7)
        ax.text(-1.5, -1.0, "G", fontsize=10, ha="right", va="top")
        ax.set_aspect("equal")
        ax.set_ylim(-12, tops["abc".index(tag)])
        ax.set_xlim(-L2 * 1.06, L2 * 1.06)
        ax.grid(False)
        ax.set_yticks([])
        ax.spines["left"].set_visible(False)
    axes[-1].set_xlabel(f"span position y (mm); thickness drawn {ex:g}× exaggerated, "
                        f"γ = {gamma_deg:g}°")
    handles = [mpl.lines.Line2D([], [], ls="none", marker="o", ms=6, mfc="white", mec="k"),
               mpl.lines.Line2D([], [], color=COLORS["flexible_tips"], lw=0.9),
               mpl.patches.Patch(fc="0.6", ec="k"), mpl.patches.Patch(fc="0.92", ec="k"),
               mpl.lines.Line2D([], [], ls="none", marker="+", ms=10, mew=1.5, color="k")]
    labels = ["hinge", r"torsional spring $K$ and damper $k_s$ (spiral)",
              "multi-sheet (rigid) region", "one sheet (flexible)",
              "G: centre of the middle pane, tumbling axis"]
    return legend_below(fig, handles=handles, labels=labels, ncol=2)


def plate_loads(wing, y, paper=PAPER):
    """Forces (N, lab frame) and torques (N m) on the rigid plate in state
    ``y = [x, z, v_x, v_z, theta, thetadot]``, by the formulas of :mod:`flexwing.models.aero`:
    weight, drag, translational lift, rotational lift, lift torque and dissipative torque."""
    ae, mat = paper.aero, paper.materials
    L, W, rho = wing.L, wing.W, mat.rho
    vx, vz, th, om = y[2], y[3], y[4], y[5]
    c, s = math.cos(th), math.sin(th)
    alpha = math.atan2(-vx * s + vz * c, vx * c + vz * s)
    c_L, c_D = aero.coefficients(alpha, paper)
    sp_ = math.hypot(vx, vz)
    v = np.array([vx, vz])
    v_perp = np.array([-vz, vx])
    k = 0.5 * rho * L * W * sp_
    Gamma_R = 0.5 * ae.C_R * W**2 * om
    return {
        "alpha": alpha,
        "weight": np.array([0.0, -wing.mass * mat.g]),
        "drag": -k * float(c_D) * v,
        "lift": -k * float(c_L) * v_perp,
        "rotational lift": rho * L * Gamma_R * v_perp,
        "lift torque": -ae.e * W * 0.5 * rho * L * W * float(c_L) * sp_**2,
        "dissipative torque": ae.mu * rho * L * W**4 * om * abs(om),
    }


def _alpha(theta, vx, vz):
    """Angle of attack (rad) from the chord to the velocity, as :mod:`flexwing.models.aero`."""
    return np.arctan2(-vx * np.sin(theta) + vz * np.cos(theta),
                      vx * np.cos(theta) + vz * np.sin(theta))


def force_diagram(flight, t: float | None = None):
    """The paper's Fig. S3(a) rebuilt: the forces and torques on the plate at one instant of
    the simulated control flight (force arrows to one scale), with the body axes, the pitch
    θ, the velocity v and the angle of attack α. By default the instant is taken in steady
    tumbling, where the lift points up and the angle of attack is nearest 30°."""
    df = flight.df
    if t is None:
        late = df[df["t"] > df["t"].iloc[-1] * 0.6]
        al = np.degrees(_alpha(late["theta"].to_numpy(), late["vx"].to_numpy(),
                               late["vz"].to_numpy()))
        lift_up = [plate_loads(flight.wing, [0, 0, r.vx, r.vz, r.theta, r.thetadot])["lift"][1]
                   > 0 for r in late.itertuples()]
        score = np.where(lift_up, np.abs(np.abs(al) - 30), np.inf)
        t = float(late["t"].iloc[int(np.argmin(score))])
    r = df.iloc[int(np.searchsorted(df["t"], t))]
    y = [r["x"], r["z"], r["vx"], r["vz"], r["theta"], r["thetadot"]]
    loads = plate_loads(flight.wing, y)
    W = flight.wing.W * 1e3  # mm
    th = math.atan2(math.sin(r["theta"]), math.cos(r["theta"]))  # pitch in (-180, 180] deg
    fig, ax = figure(4.6)
    xh, zh = np.array([math.cos(th), math.sin(th)]), np.array([-math.sin(th), math.cos(th)])
    ax.plot([-W / 2 * xh[0], W / 2 * xh[0]], [-W / 2 * xh[1], W / 2 * xh[1]], color="k", lw=4,
            solid_capstyle="butt", label=f"the plate's chord W = {W:.0f} mm (side view)")
    scale = 40.0 / np.linalg.norm(loads["weight"])  # mm per N: weight drawn 40 mm long
    arrows = [("weight", "weight $m\\mathbf{g}$", "0.35"),
              ("drag", "drag $\\mathbf{F}_D$, along −v", COLORS["flexible_base"]),
              ("lift", "lift $\\mathbf{F}_L$, normal to v", COLORS["flexible_tips"]),
              ("rotational lift", "rotational lift $\\mathbf{F}_R$ (from the lift's tip)",
               COLORS["thick_middle"])]
    for key, label, color in arrows:
        F = loads[key] * scale
        # the rotational lift is parallel to the lift: drawn from the lift's tip, head to tail
        o = loads["lift"] * scale if key == "rotational lift" else np.zeros(2)
        ax.annotate("", tuple(o + F), tuple(o), arrowprops={
            "arrowstyle": "-|>", "color": color, "lw": 2, "shrinkA": 0, "shrinkB": 0})
        ax.plot([], [], color=color, lw=2,
                label=f"{label}: {np.linalg.norm(loads[key]) * 1e3:.1f} mN")
    v = np.array([r["vx"], r["vz"]])
    vhat = v / np.linalg.norm(v)
    ax.annotate("", tuple(-vhat * 30), tuple(-vhat * 55),
                arrowprops={"arrowstyle": "-|>", "color": "0.5", "lw": 1.2, "ls": "--"})
    ax.text(*(-vhat * 60), "relative\nwind −v", fontsize=9, ha="center", va="center",
            color="0.3")
    for vec, name in ((xh, r"$\hat{\mathbf{x}}$"), (zh, r"$\hat{\mathbf{z}}$")):
        ax.annotate("", tuple(vec * 30), (0, 0), arrowprops={"arrowstyle": "->", "lw": 0.8})
        ax.text(*(vec * 35), name, fontsize=10, ha="center", va="center")
    ax.plot([], [], color="k", lw=0.8, label=r"body axes: $\hat{\mathbf{x}}$ chord, "
            r"$\hat{\mathbf{z}}$ normal")
    # pitch theta from the horizontal, and the angle of attack from the chord to v
    ax.plot([0, 24], [0, 0], color="0.6", lw=0.7, ls=":")
    t1, t2 = sorted([0.0, math.degrees(th)])
    ax.add_patch(mpl.patches.Arc((0, 0), 30, 30, theta1=t1, theta2=t2, lw=0.8))
    ax.text(18 * math.cos(th / 2), 18 * math.sin(th / 2), "θ", fontsize=10)
    a_v = math.degrees(math.atan2(v[1], v[0]))
    ax.plot([0, vhat[0] * 45], [0, vhat[1] * 45], color="0.5", lw=0.9)
    ax.text(*(vhat * 49), "v", fontsize=10, color="0.3")
    a_x = math.degrees(th) if np.dot(xh, vhat) >= 0 else math.degrees(th) + 180
    a1, a2 = sorted([a_x, a_v])
    if a2 - a1 > 180:
        a1, a2 = a2, a1 + 360
    ax.add_patch(mpl.patches.Arc((0, 0), 80, 80, theta1=a1, theta2=a2, lw=0.8, color="0.3"))
    amid = math.radians(0.5 * (a1 + a2))
    ax.text(44 * math.cos(amid), 44 * math.sin(amid), "α", fontsize=10, color="0.3")
    # torques: curved arrows, counter-clockwise positive; I theta'' = T_L - T_D
    torques = (("lift torque", 12, "lift torque $T_L$", COLORS["flexible_tips"]),
               ("dissipative torque", 20, "dissipative torque $T_D$", COLORS["flexible_base"]))
    for key, rad, label, color in torques:
        T = loads[key] if key == "lift torque" else -loads[key]
        sense = 1 if T > 0 else -1
        start = math.degrees(th) + 100
        arc = mpl.patches.FancyArrowPatch(
            (rad * math.cos(math.radians(start)), rad * math.sin(math.radians(start))),
            (rad * math.cos(math.radians(start + 60 * sense)),
             rad * math.sin(math.radians(start + 60 * sense))),
            connectionstyle=f"arc3,rad={0.3 * sense}", arrowstyle="-|>", mutation_scale=10,
            color=color, lw=1.3)
        ax.add_patch(arc)
        ax.plot([], [], color=color, lw=1.3,
                label=f"{label}: {abs(T) * 1e6:.1f} µN m, "
                      f"{'counter-clockwise' if sense > 0 else 'clockwise'}")
    ax.plot([0], [0], "o", ms=4, color="k")
    ax.set_aspect("equal")
    ax.set_xlim(-62, 62)
    ax.set_ylim(-55, 55)
    ax.set_xlabel("lab x (mm); forces drawn 40 mm per weight")
    ax.set_ylabel("lab z (mm)")
    ax.grid(False)
    ax.set_title(f"t = {t:.3f} s: θ̇ = {r['thetadot']:.1f} rad/s, |v| = {np.linalg.norm(v):.2f} "
                 f"m/s, α = {math.degrees(loads['alpha']):.0f}°")
    return legend_right(fig, ax)


def release_setup(flight, beta: float):
    """The paper's Fig. 1 as far as the text describes it: the wing held edge-on in an
    electromagnetic clamp at the release height H, released at rest, its simulated path to
    the floor, the terminal descent angle ``beta`` (deg) and the range x. Camera and mirror
    positions are not in the text and are not drawn."""
    df = flight.df
    H = flight.H
    fig, ax = figure(4.4)
    ax.plot(df["x"], df["z"] + H, color=COLORS["model"], lw=2.5,
            label="simulated path of the control wing")
    for t in np.arange(0, df["t"].iloc[-1], 0.06):
        r = df.iloc[int(np.searchsorted(df["t"], t))]
        wing_outline(ax, r["x"], r["z"] + H, r["theta"], flight.wing.W, color="k", lw=1)
    ax.plot([], [], color="k", lw=1, label="its chord every 60 ms (true size)")
    ax.add_patch(mpl.patches.Rectangle((-0.05, H + 0.025), 0.1, 0.06, fc="0.3", ec="k"))
    ax.text(0.08, H + 0.055, "electromagnetic clamp: the wing is held edge-on\n"
            "(θ = −90° + 0.7°) and released at rest", fontsize=9, va="center")
    ax.axhline(0, color="k", lw=1.2)
    ax.annotate("", (-0.08, 0), (-0.08, H), arrowprops={"arrowstyle": "<->", "lw": 0.9})
    ax.text(-0.11, H / 2, f"release\nheight\nH = {H:.2f} m\n(inferred:\nnot in\nthe text)",
            fontsize=9, ha="right", va="center")
    x_end = flight.range
    ax.annotate("", (0, -0.06), (x_end, -0.06), arrowprops={"arrowstyle": "<->", "lw": 0.9})
    ax.text(x_end / 2, -0.09, f"range x = {x_end:.2f} m (model)", fontsize=9, ha="center",
            va="top")
    b = math.radians(beta)
    ax.plot([x_end - 0.5, x_end], [0.5 * math.tan(b), 0], color="k", lw=0.8, ls="--")
    ax.add_patch(mpl.patches.Arc((x_end, 0), 0.36, 0.36, theta1=180 - beta, theta2=180,
                                 lw=0.9))
    ax.text(x_end - 0.22, 0.03, f"β = {beta:.0f}°", fontsize=9, ha="right")
    ax.text(0.95, 0.75, "high-speed camera, 400 frames/s:\nthe side view, and the back\n"
            "view through a mirror\n(positions not in the text)", fontsize=9, va="center",
            color="0.25")
    ax.set_aspect("equal")
    ax.set_xlim(-0.62, 1.9)
    ax.set_ylim(-0.22, H + 0.15)
    ax.set_xlabel(X_LABEL)
    ax.set_ylabel("height above the floor (m)")
    ax.grid(False)
    return legend_below(fig, ax, ncol=2)


# ------------------------------------------------------------------------- spanwise wings
def wing_shapes(flights, n_shapes: int = 6):
    """Back views of bending wings at the instants they are horizontal, in the lab (the
    paper's Fig. 2a)."""

    fig, axes = figure(2.5 * len(flights) + 0.4, nrows=len(flights), squeeze=False)
    for ax, f in zip(axes[:, 0], flights, strict=True):
        hd = metrics.horizontal_deflection(f.df, t_from=f.duration / 2)
        hd = hd.iloc[-n_shapes:]
        cmap = plt.get_cmap("viridis")
        for j, (_, r) in enumerate(hd.iterrows()):
            pts = np.array(articulated.pane_shape(f.wing, math.radians(r["lab_deflection"])))
            ax.plot(pts[:, 0] * 1e3, pts[:, 1] * 1e3, "-o", ms=2.5,
                    color=cmap(j / max(1, len(hd) - 1)), label=f"t = {r['t']:.2f} s")
        ax.axhline(0, color="0.7", lw=0.8)
        top = max(3.0, float(np.abs(hd["lab_deflection"]).max()) * f.wing.L * 1e3 / 2 * 0.02)
        ax.set_ylim(-1.6 * top, 1.6 * top)
        ax.set_xlabel("span position y (mm)")
        ax.set_ylabel("height ζ (mm)")
        ax.set_title(f"{wing_label(f.wing)}: back view in the lab, wing horizontal")
        ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=9,
                  title="instant")
    return fig


def flapping_angle(flights):
    """The flapping angle gamma(t) in the wing's own frame (the paper's Fig. 2b)."""
    fig, ax = figure(3.4)
    for f in flights:
        ax.plot(f.df["t"], np.degrees(f.df["gamma"]), color=COLORS[f.wing.family],
                label=wing_label(f.wing))
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel(T_LABEL)
    ax.set_ylabel(r"flapping angle $\gamma$ (deg)")
    return legend_below(fig, ax, ncol=2)


FOLD_LABEL = "hinge folds (the model leaves its range)"


def _folded_span(df):
    """(low, high) of the ratios of a sweep whose hinge folded, or None."""
    bad = df[df["status"] != "ok"]
    if not len(bad):
        return None
    half = 0.5 * float(np.diff(np.sort(df["ratio"].unique())).min())
    return bad["ratio"].min() - half, bad["ratio"].max() + half


def _shade_folded(ax, df, fam):
    """Shade, over the whole height of ``ax``, the ratios of a sweep whose hinge folded (use
    only on axes that show this family alone)."""
    span = _folded_span(df)
    if span:
        ax.axvspan(*span, color=COLORS[fam], alpha=0.1, label=FOLD_LABEL)


def _strip_folded(ax, df, fam, row: int = 0) -> bool:
    """Mark the folded ratios of one family as a thin strip along the bottom of ``ax`` (for
    axes that also show other families' data, which a full-height band would cover). The
    caller keeps the data above the strips (``row`` counts the strips drawn before)."""
    span = _folded_span(df)
    if span:
        y0 = 0.005 + 0.035 * row
        ax.axvspan(*span, ymin=y0, ymax=y0 + 0.03, color=COLORS[fam], alpha=0.6, lw=0,
                   label=f"{FAMILY_WORDS[fam]}: {FOLD_LABEL}")
    return bool(span)


def bending_direction_figure(sweeps_by_family):
    """Simulated lab-frame deflection at the horizontal instants against L_r/L, one panel per
    family, with the direction the scaling law predicts; each family's folding band is drawn
    on its own panel only."""
    fams = list(sweeps_by_family)
    fig, axes = figure(2.3 * len(fams) + 0.9, nrows=len(fams), sharex=True, squeeze=False)
    for ax, fam, tag in zip(axes[:, 0], fams, "abcd", strict=False):
        df = sweeps_by_family[fam]
        ok = df[(df["status"] == "ok") & (df["ratio"] < 1)]
        pred = moment_ratios(fam, ok["ratio"].to_numpy())
        ax.plot(ok["ratio"], ok["deflection"], "o-", ms=3.5, color=COLORS[fam])
        sign = np.where(pred > 1, 1.0, -1.0)
        ax.plot(ok["ratio"], sign * 0.5, "_", ms=9, color="k", mew=2)
        _shade_folded(ax, df, fam)
        ax.axhline(0, color="k", lw=0.8)
        ax.set_ylabel("mean deflection (deg)")
        ax.set_title(f"({tag}) {FAMILY_WORDS[fam]}: the scaling law predicts "
                     f"{'up (∪)' if sign.mean() > 0 else 'down (∩)'}")
    axes[-1, 0].set_xlabel(LAMBDA_LABEL)
    handles = [mpl.lines.Line2D([], [], color="0.4", marker="o", ms=3.5),
               mpl.lines.Line2D([], [], color="k", marker="_", ms=9, mew=2, ls="none"),
               mpl.patches.Patch(color="0.4", alpha=0.15)]
    labels = ["simulated: lab deflection of the moving panes when the wing is horizontal",
              "direction the scaling law predicts (+0.5°: up, −0.5°: down)", FOLD_LABEL]
    return legend_below(fig, handles=handles, labels=labels, ncol=1)


def trajectories(flights, control_flight, show_inertia: bool = False):
    """Trajectories of several flights against the control's (the paper's Fig. 3c and 6a)."""
    fig, ax = figure(4.6)
    ax.plot(control_flight.df["x"], control_flight.df["z"], color=COLORS["control"],
            label=wing_label(control_flight.wing, show_inertia))
    for f in flights:
        ax.plot(f.df["x"], f.df["z"], color=COLORS[f.wing.family],
                label=wing_label(f.wing, show_inertia))
    ax.set_aspect("equal")
    ax.set_xlabel(X_LABEL)
    ax.set_ylabel(Z_LABEL + ", from the release point")
    return legend_right(fig, ax)


def spanwise_trajectories(flights, control_flight):
    """The paper's Fig. 3(c) rebuilt: the most flexible wing of each family against the
    control."""
    return trajectories(flights, control_flight)


#: How a figure's band of the calibrated model is labelled and drawn (behind the lines).
BAND_WORDS = "calibrated model's 95 % band"
BAND_STYLE = {"alpha": 0.25, "lw": 0, "zorder": 0}


def draw_band(ax, band, family: str, x: str = "ratio", label: bool = True):
    """Fill the weighted 2.5-97.5 % band of ``family`` (rows of a
    :func:`flexwing.studies.bands.band` table, columns ``x``, low, high) behind the lines, in
    the family's colour; a design without a band (NaN) leaves a gap."""
    missing = {x, "family", "low", "high"} - set(band.columns)
    if missing:
        raise ValueError(f"band is missing the columns {sorted(missing)}; it must be a table "
                         "of flexwing.studies.bands.band")
    b = band[band["family"] == family].sort_values(x)
    if not len(b):
        raise ValueError(f"band has no rows of family = {family!r}; it has "
                         f"{sorted(band['family'].unique())}")
    ax.fill_between(b[x], b["low"], b["high"], color=COLORS[family], **BAND_STYLE,
                    label=f"{FAMILY_WORDS[family]}, {BAND_WORDS}" if label else None)


#: How :func:`spanwise_performance` names its models, in the order it draws them.
PERFORMANCE_LABELS = ("the paper's model (printed hinge terms)",
                      "flexwing's variant: derived hinge terms, hinge on the spin axis",
                      "coupled multibody model (flexwing's consistent baseline)")
_VARIANT_MARKERS = ("+", "x", "^")


def spanwise_performance(sweeps_by_family, *variants, labels=PERFORMANCE_LABELS, band=None):
    """The paper's Fig. 3(d) rebuilt: range and descent angle against L_r/L, with the values
    the text quotes (control, L_r/L = 0.75; the widest wings' L_r/L is not stated). The angle
    is the flight average from H (column ``beta_flight``), as the caption says, not the terminal
    value of a long fall (column ``beta``). The first model (the paper's) is drawn as lines,
    each of ``variants`` beside it as markers; ``labels`` names them in that order. Flights
    that end behind the release point (range < 0) are drawn below the axis of the first.
    ``band`` ({"range": table, "beta_flight": table} of :func:`flexwing.studies.bands.bands`)
    draws the calibrated model's band of the first model behind each family's line."""
    fig, (a1, a2) = figure(4.6, ncols=2)
    for fam, df in sweeps_by_family.items():
        if band is not None:
            draw_band(a1, band["range"], fam)
            draw_band(a2, band["beta_flight"], fam, label=False)
        ok = df[df["status"] == "ok"]
        a1.plot(ok["ratio"], ok["range"], "o-", ms=3, lw=1.0, color=COLORS[fam],
                label=f"{FAMILY_WORDS[fam]}, {labels[0]}")
        a2.plot(ok["ratio"], ok["beta_flight"], "o-", ms=3, lw=1.0, color=COLORS[fam])
        for k, var in enumerate(variants):
            pdf = var[fam]
            pok = pdf[pdf["status"] == "ok"]
            mk = _VARIANT_MARKERS[k % len(_VARIANT_MARKERS)]
            a1.plot(pok["ratio"], pok["range"], mk, ms=5, color=COLORS[fam], alpha=0.8,
                    mfc="none", label=f"{FAMILY_WORDS[fam]}, {labels[k + 1]}")
            a2.plot(pok["ratio"], pok["beta_flight"], mk, ms=5, color=COLORS[fam], alpha=0.8,
                    mfc="none")
    q = quoted.value
    a1.plot([1.0], [q("flight.control.range")], **QUOTED_STYLE,
            label="quoted: control; tips at $L_r/L$ = 0.75")
    a2.plot([1.0], [q("flight.control.beta")], **QUOTED_STYLE)
    a1.plot([0.75], [q("flight.tips075.range")], **QUOTED_STYLE)
    a2.plot([0.75], [q("flight.tips075.beta")], **QUOTED_STYLE)
    for key, fam in (("widest_tips", "flexible_tips"), ("widest_base", "flexible_base")):
        a1.axhline(q(f"flight.{key}.range"), xmax=0.12, color=COLORS[fam], ls="--", lw=1.2,
                   label=f"quoted: widest {FAMILY_WORDS[fam]} ($L_r/L$ not stated)")
        a2.axhline(q(f"flight.{key}.beta"), xmax=0.12, color=COLORS[fam], ls="--", lw=1.2)
    a1.set_title("(a) range from release")
    a2.set_title("(b) descent angle, flight average")
    a1.set_xlabel(r"flexion ratio $L_r/L$")
    a1.set_ylabel("range x (m)")
    a2.set_xlabel(r"flexion ratio $L_r/L$")
    a2.set_ylabel("descent angle β, flight average (deg)")
    # one column when the models' labels run long (the variants and the band): two would make
    # the legend wider than the axes, and the page would shrink the whole figure to fit it
    return legend_below(fig, [a1, a2], ncol=1 if variants or band is not None else 2)


def hinge_frequency_figure(sweeps_by_family):
    """Hinge natural frequency sqrt(K/I_x) against L_r/L, with the simulated tumbling rates:
    a pane whose tumbling rate exceeds it has a negative net stiffness and folds. Folded
    ratios are marked by a strip along the bottom, so no band covers the other family."""
    fig, ax = figure(4.4)
    lam = np.linspace(0.025, 0.975, 200)
    strips, lowest = 0, np.inf
    for fam, df in sweeps_by_family.items():
        om_h = [one_hinge.natural_frequency(one_hinge.Params(w.I_x, w.K, w.k_s))
                for w in (designs.Wing(fam, r) for r in lam)]
        ax.plot(lam, om_h, color=COLORS[fam],
                label=fr"{FAMILY_WORDS[fam]}: hinge frequency $\sqrt{{K/I_x}}$")
        ok = df[(df["status"] == "ok") & (df["ratio"] < 1)]
        ax.plot(ok["ratio"], ok["Omega_peak"], "x", ms=4, color=COLORS[fam],
                label=f"{FAMILY_WORDS[fam]}: simulated peak tumbling rate")
        lowest = min(lowest, min(om_h), float(ok["Omega_peak"].min()))
        strips += _strip_folded(ax, df, fam, strips)
    lo, hi = quoted.value("flight.Omega")
    ax.axhspan(lo, hi, color="k", alpha=0.07, label=f"Ω = {lo:g}–{hi:g} rad/s quoted in the text")
    ax.set_yscale("log")
    if strips:  # room below the data for the strips (log axis: a factor per strip)
        ax.set_ylim(bottom=min(lowest, lo) / 1.6 ** (strips + 1))
    ax.set_xlabel(LAMBDA_LABEL)
    ax.set_ylabel("angular rate (rad/s)")
    return legend_below(fig, ax, ncol=2)


# ------------------------------------------------------------------------- chordwise layout
def chordwise_trajectories(flights, control_flight):
    """The paper's Fig. 6(a) rebuilt: a representative wing of each chordwise family and the
    control."""
    return trajectories(flights, control_flight, show_inertia=True)


def range_vs_inertia(df, *, band=None):
    """The paper's Fig. 6(b) rebuilt: range against I/(rho L W^4) for both chordwise
    families; ``band`` (a :func:`flexwing.studies.bands.band` table of the range) draws the
    calibrated model's band behind them."""
    fig, ax = figure(3.8)
    for fam in designs.CHORDWISE:
        if band is not None:
            draw_band(ax, band, fam, x="I_star")
        d = df[df["family"] == fam]
        ok, bad = d[d["status"] == "ok"], d[d["status"] != "ok"]
        ax.plot(ok["I_star"], ok["range"], "o-", ms=4, color=COLORS[fam],
                label=f"{FAMILY_WORDS[fam]}: tumbling")
        if len(bad):
            ax.plot(bad["I_star"], bad["range"], "x", ms=6, color=COLORS[fam],
                    label=f"{FAMILY_WORDS[fam]}: does not settle into tumbling")
    ax.set_xlabel(ISTAR_LABEL + ", flexwing's")
    ax.set_ylabel("range from release x (m)")
    return legend_below(fig, ax, ncol=2)


def transient_vs_inertia(df, knee: dict, *, band=None):
    """The paper's Fig. 6(c) rebuilt: simulated transient against I*, with the two scaling
    laws; ``band`` (a :func:`flexwing.studies.bands.band` table of the transient) draws the
    calibrated model's band behind the simulated points."""
    tl = scaling.evaluate(scaling.derive_tau_linear().result)
    I_c = scaling.evaluate(scaling.derive_transition().result)
    I_c_rescaled = studies.paper.transition_in_flexwing_units()
    ta_expr = scaling.derive_tau_angular().result
    xs = np.linspace(0, 1.1 * max(df["I_star"].max(), 1.0), 100)
    fig, ax = figure(4.4)
    for fam in designs.CHORDWISE:
        if band is not None:
            draw_band(ax, band, fam, x="I_star")
        d = df[(df["family"] == fam) & (df["status"] == "ok")]
        ax.plot(d["I_star"], d["transient"], "o", ms=4, color=COLORS[fam],
                label=f"{FAMILY_WORDS[fam]}: simulated")
    ax.plot(xs, [tl] * len(xs), color="k", lw=1, label=r"$\tau_\mathrm{linear}$ (scaling law)")
    ax.plot(xs, [scaling.evaluate(ta_expr, **{"I^*": x}) for x in xs], color="k", ls="--",
            lw=1, label=r"$\tau_\mathrm{angular}$ (scaling law)")
    ax.plot(xs, np.maximum(knee["tau_0"], knee["k"] * xs), color=COLORS["model"], lw=3,
            alpha=0.6, label=f"fit max(τ₀, k $I^*$), knee at $I^*$ = {knee['knee']:.2f}")
    ax.axvline(I_c_rescaled, color="0.4", ls=":", lw=1,
               label=f"crossover {I_c:.2f} × {I_c_rescaled / I_c:.3f} (a what-if rescaling)")
    ax.set_xlabel(ISTAR_LABEL + ", flexwing's")
    ax.set_ylabel("transient duration (s)")
    ax.set_ylim(0, None)
    return legend_below(fig, ax, ncol=2)


def design_map_figure(df, best: dict):
    """Range over (L_r/L, W_r/W) for tip-flexible wings with a thick middle."""
    lams = np.sort(df["L_r/L"].unique())
    wrs = np.sort(df["W_r/W"].unique())
    Z = df.pivot(index="W_r/W", columns="L_r/L", values="range").loc[wrs, lams].to_numpy()
    fig, ax = figure(5.0)
    mesh = ax.pcolormesh(lams, wrs, np.ma.masked_invalid(np.clip(Z, 0, None)), shading="nearest",
                         cmap="viridis")
    fig.colorbar(mesh, ax=ax, label="range from release x (m)")
    ax.plot([best["L_r/L"]], [best["W_r/W"]], "*", ms=14, mfc="white", mec="k", ls="none",
            label=f"best: $L_r/L$ = {best['L_r/L']:.2f}, $W_r/W$ = {best['W_r/W']:.2f}")
    ax.plot([1.0], [1.0], "s", ms=8, mfc="none", mec="k", ls="none",
            label="control (uniform)")
    ax.set_xlabel(r"$L_r/L$ (span of the rigid middle / span)")
    ax.set_ylabel(r"$W_r/W$ (chord of the thick strip / chord)")
    ax.grid(False)
    return legend_below(fig, ax, ncol=2)


# ------------------------------------------------------------------------- stiffness, tunnel
def oscillograms(lengths, zeta0: float):
    """The predicted curves of the paper's Fig. S5(c, d): tip deflection of the one-hinge
    model."""

    fig, axes = figure(3.8, ncols=len(lengths), sharey=True, squeeze=False)
    for ax, L_hat, tag in zip(axes[0], lengths, "cd", strict=False):
        t, zeta = stiffness.relax(L_hat, zeta0, t_end=0.4)
        ax.plot(t, zeta * 1e3, color=COLORS["flexible_tips"], lw=1.4,
                label=r"one-hinge model, $K = 4EJ/\hat L$, $k_s = 4.5\times10^{-5}\,\hat L$")
        f_b = stiffness.beam_frequency(L_hat)
        ax.set_title(f"({tag}) $\\hat L = L_f/2$ = {L_hat * 1e3:g} mm\n"
                     f"beam theory $f_n$ = {f_b:.1f} Hz")
        ax.set_xlabel(T_LABEL)
        ax.axhline(0, color="k", lw=0.6)
    axes[0][0].set_ylabel("tip deflection ζ (mm)")
    return legend_below(fig, axes, ncol=1)


def circulation_curves():
    """The curves of the paper's Fig. 5(c): the master curve, the 10-30 % band and the 15 %
    curve."""

    lo, hi = quoted.value("tunnel.alpha_range")
    al = np.radians(np.linspace(lo, hi, 100))
    d_lo, d_hi = studies.tunnel.deficit_band()
    ref = quoted.value("tunnel.deficit_reference") / 100
    master = studies.tunnel.master_curve(al)
    fig, ax = figure(3.8)
    ax.plot(np.degrees(al), master, color="k",
            label=f"master curve Γ/(VW) = {quoted.value('tunnel.master'):g} sin α "
                  "(weak flutter, V = 1 m/s)")
    ax.fill_between(np.degrees(al), (1 - d_hi) * master, (1 - d_lo) * master,
                    color=COLORS["flexible_tips"], alpha=0.2,
                    label=f"{d_lo:.0%}–{d_hi:.0%} below it: strong flutter, V = 2 m/s (quoted)")
    ax.plot(np.degrees(al), (1 - ref) * master, "--", color=COLORS["flexible_tips"],
            label=f"{ref:.0%} deficit (the paper's reference curve)")
    ax.set_xlabel("angle of attack α (deg)")
    ax.set_ylabel("tip-vortex circulation Γ/(V W)")
    ax.set_ylim(0, None)
    return legend_below(fig, ax, ncol=1)


def flutter_extension_figure(df, control_range: float):
    """Range of tip-flexible wings with and without the tip-flutter extension."""
    fig, ax = figure(3.8)
    ax.plot(df["L_r/L"], df["range, model (m)"], "o-", ms=3, color=COLORS["flexible_tips"],
            label="articulated model (the paper's)")
    ax.plot(df["L_r/L"], df["range, with extension (m)"], "s--", ms=3, color="k",
            label="with flutter-reduced induced drag (flexwing's extension)")
    ax.axhline(control_range, color=COLORS["control"], lw=0.8, ls=":",
               label="rigid control (uniform)")
    ax.set_xlabel(LAMBDA_LABEL)
    ax.set_ylabel("range from release x (m)")
    return legend_below(fig, ax, ncol=1)
