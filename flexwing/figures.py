"""One function per figure or table of the book, each returning a matplotlib Figure (or a
DataFrame for tables), in one shared style. Chapters set captions and labels; the functions
only draw. Each function's name is the provenance line printed under its figure.

Numbers quoted in the paper's text are drawn as open black markers labelled "quoted in the
text" and nothing else; no figure shows digitised or synthesised measurements.
"""

from __future__ import annotations

import math

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import Markdown

from . import aero, claims, designs, metrics, scaling, studies
from .constants import PAPER

COLORS = {
    "control": "0.15",
    "flexible_tips": "#1f77b4",
    "flexible_base": "#d62728",
    "thick_edges": "#9acd32",
    "thick_middle": "#2e8b57",
    "model": "0.55",
}
QUOTED_STYLE = {"marker": "o", "mfc": "white", "mec": "k", "ms": 7, "ls": "none", "zorder": 5}


def apply_style():
    """The book's matplotlib style."""
    mpl.rcParams.update({
        "figure.dpi": 110, "savefig.dpi": 110, "font.size": 10, "axes.titlesize": 10,
        "axes.labelsize": 10, "legend.fontsize": 8.5, "axes.spines.top": False,
        "axes.spines.right": False, "axes.grid": True, "grid.alpha": 0.3,
        "figure.constrained_layout.use": True, "lines.linewidth": 1.6,
    })


def provenance(func, **params) -> str:
    """One line for a caption: which flexwing function made the figure, with which parameters."""
    args = ", ".join(f"{k}={v!r}" for k, v in params.items())
    return f"Made by `{func.__module__}.{func.__qualname__}({args})`."


def md_table(df: pd.DataFrame, caption: str, name: str, floatfmt: str = ".4g") -> Markdown:
    """A numbered MyST table (``{table}`` directive) from a DataFrame."""
    cols = list(df.columns)
    esc = lambda x: str(x).replace("|", "\\|")
    lines = ["| " + " | ".join(map(esc, cols)) + " |", "|" + "---|" * len(cols)]
    for _, row in df.iterrows():
        cells = []
        for v in row:
            if isinstance(v, float):
                cells.append("—" if not math.isfinite(v) else format(v, floatfmt))
            else:
                cells.append(esc(v))
        lines.append("| " + " | ".join(cells) + " |")
    body = "\n".join(lines)
    return Markdown(f":::{{table}} {caption}\n:name: {name}\n:align: center\n\n{body}\n:::\n")


# ------------------------------------------------------------------------- wing designs
def design_table(spanwise_ratios=designs.TABLE1_SPANWISE_RATIOS,
                 chordwise_ratios=designs.TABLE1_CHORDWISE_RATIOS) -> pd.DataFrame:
    """Table 1 rebuilt: every derived column, in table units (mm, g, ...)."""
    wings = [designs.control()]
    for fam in designs.SPANWISE:
        wings += [designs.FACTORIES[fam](r) for r in spanwise_ratios if r < 1]
    for fam in designs.CHORDWISE:
        wings += [designs.FACTORIES[fam](r) for r in chordwise_ratios if r < 1]
    rows = []
    for w in wings:
        s = w.summary()
        rows.append({
            "family": designs.FAMILY_LABELS[w.family],
            "ratio": "—" if w.family == "control" else
                     f"{'L_r/L' if w.is_spanwise else 'W_r/W'} = {w.ratio:g}",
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
    """Thickness profiles of the five design families (Table 1's grey regions)."""
    fig, axes = plt.subplots(1, 5, figsize=(11, 2.1), sharey=True)
    cases = [("control", 1.0), ("flexible_tips", 0.5), ("flexible_base", 0.5),
             ("thick_edges", 0.4), ("thick_middle", 0.4)]
    for ax, (fam, r) in zip(axes, cases, strict=True):
        w = designs.Wing(fam, r)
        prof = w.chord_profile() if fam in designs.CHORDWISE else w.span_profile()
        for a, b, t in prof:
            shade = "0.6" if t > w.h_f * 1.01 else "0.92"
            ax.add_patch(mpl.patches.Rectangle((a * 1e3, 0), (b - a) * 1e3, t * 1e3, fc=shade,
                                               ec="k", lw=0.8))
        span = (w.W if fam in designs.CHORDWISE else w.L) * 1e3
        ax.set_xlim(-span / 2 * 1.05, span / 2 * 1.05)
        ax.set_ylim(0, 0.9)
        ax.set_title(designs.FAMILY_LABELS[fam] + ("" if fam == "control" else f"\nratio {r:g}"))
        ax.set_xlabel("chord ξ (mm)" if fam in designs.CHORDWISE else "span y (mm)")
        ax.grid(False)
    axes[0].set_ylabel("thickness (mm)")
    return fig


# ------------------------------------------------------------------------- scaling laws
def moment_ratio_figure(paper_wings=designs.TABLE1_SPANWISE_RATIOS):
    """Figure 2(c) rebuilt: M_aero/M_inertia against L_r/L for both spanwise families."""
    lam = np.linspace(0.01, 1.0, 200)
    fig, ax = plt.subplots(figsize=(5.6, 3.6))
    for fam, label in [("flexible_tips", "flexible tips (bend up, ∪)"),
                       ("flexible_base", "flexible base (bend down, ∩)")]:
        f = sp_lambdify_ratio(fam)
        ax.plot(lam, f(lam), color=COLORS[fam], label=label)
        pts = [r for r in paper_wings if r < 1]
        ax.plot(pts, f(np.array(pts)), "s", color=COLORS[fam], ms=5)
    ax.axhline(1.0, color="k", lw=1, ls="--")
    ax.text(0.02, 1.04, "M_aero = M_inertia: bending flips", fontsize=8)
    ax.set_xlabel(r"flexion ratio $L_r/L$")
    ax.set_ylabel(r"$M_\mathrm{aero}/M_\mathrm{inertia}$")
    ax.set_ylim(0, 2.0)
    ax.legend(loc="center right")
    return fig


def sp_lambdify_ratio(family: str):
    """A numpy function lambda -> M_aero/M_inertia (a = g, the paper's n)."""
    import sympy as sp

    expr = scaling.moment_ratio(family)
    vals = scaling.symbol_values()
    expr = expr.subs({k: v for k, v in vals.items() if k != scaling.lam})
    f = sp.lambdify(scaling.lam, expr, "numpy")
    return lambda x: np.broadcast_to(f(x), np.shape(x)).astype(float)


def buckling_table() -> pd.DataFrame:
    rows = studies.buckling_numbers()
    df = pd.DataFrame(rows)
    df["family"] = df["family"].map(designs.FAMILY_LABELS)
    df["L_hat (mm)"] = df.pop("L_hat") * 1e3
    df = df.rename(columns={"ratio": "L_r/L", "N_b": "(F_c/F_e)^(1/4)"})
    return df


def time_scales_figure():
    """tau_linear (flat) and tau_angular (linear in I*) against I/(rho L W^4)."""
    tl = scaling.evaluate(scaling.derive_tau_linear().result)
    ta_expr = scaling.derive_tau_angular().result
    I_c = scaling.evaluate(scaling.derive_transition().result)
    Is = np.linspace(0, 10, 200)
    ta = np.array([scaling.evaluate(ta_expr, **{"I^*": x}) for x in Is])
    fig, ax = plt.subplots(figsize=(5.6, 3.4))
    ax.plot(Is, np.full_like(Is, tl), color="k", label=r"$\tau_\mathrm{linear}$")
    ax.plot(Is, ta, color=COLORS["thick_edges"], label=r"$\tau_\mathrm{angular}$")
    ax.axvline(I_c, color="0.5", ls=":", lw=1)
    ax.text(I_c + 0.15, 0.02, f"crossover I* = {I_c:.2f}", fontsize=8)
    for fam in designs.CHORDWISE:
        xs = [designs.FACTORIES[fam](r).I_star for r in designs.TABLE1_CHORDWISE_RATIOS]
        ax.plot(xs, np.zeros_like(xs) + 0.005, "|", ms=12, color=COLORS[fam],
                label=f"flexwing's I* of the {designs.FAMILY_LABELS[fam]} wings")
    I_paper = claims.quoted("table1.I_star")
    ax.plot([I_paper], [0.005], **QUOTED_STYLE,
            label=f"control's I/(ρLW⁴) = {I_paper:.2f} tabulated in the paper (Table 1)")
    ax.set_xlabel(r"$I/(\rho L W^4)$")
    ax.set_ylabel("transient time scale (s)")
    ax.set_ylim(0, None)
    ax.legend(loc="upper left")
    return fig


# ------------------------------------------------------------------------- rigid wing
def coefficient_curves(forms=aero.FORMS):
    """The lift and drag coefficient curves c_L(alpha), c_D(alpha) of each form."""
    al = np.linspace(0, math.pi / 2, 200)
    fig, ax = plt.subplots(figsize=(5.6, 3.4))
    styles = {"sinusoidal": "-", "normal-force": "--", "early-stall": ":"}
    for form in forms:
        c_L, c_D = aero.coefficients(al, form=form)
        ax.plot(np.degrees(al), c_L, styles[form], color=COLORS["flexible_tips"],
                label=f"$c_L$, {form}")
        ax.plot(np.degrees(al), c_D, styles[form], color=COLORS["flexible_base"],
                label=f"$c_D$, {form}")
    ax.axhline(PAPER.aero.C_L, color="0.6", lw=0.8)
    ax.axhline(PAPER.aero.C_D, color="0.6", lw=0.8)
    ax.set_xlabel(r"angle of attack $\alpha$ (deg)")
    ax.set_ylabel("coefficient")
    ax.set_xticks([0, 15, 30, 45, 60, 75, 90])
    ax.legend(ncol=2, loc="center right")
    return fig


def wing_outline(ax, x, z, theta, W, **kw):
    """Draw the wing's chord as a segment centred on (x, z)."""
    dx, dz = W / 2 * math.cos(theta), W / 2 * math.sin(theta)
    ax.plot([x - dx, x + dx], [z - dz, z + dz], **kw)


def control_validation(flight, every: float = 0.04):
    """The validation figure rebuilt: (a) trajectory with outlines, (b) speed with the
    acceleration inset, (c) tumbling rate."""
    df, W = flight.df, flight.wing.W
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.7))
    ax = axes[0]
    ax.plot(df["x"], df["z"], color=COLORS["model"], lw=3, alpha=0.6, label="model")
    for t in np.arange(0, df["t"].iloc[-1], every):
        r = df.iloc[int(np.searchsorted(df["t"], t))]
        wing_outline(ax, r["x"], r["z"], r["theta"], W, color="k", lw=1.2)
    quoted_range = claims.quoted("flight.control.range")
    ax.plot([quoted_range], [-flight.H], **QUOTED_STYLE,
            label=f"range quoted in the text ({quoted_range:g} m)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title("(a) trajectory")
    ax.legend(loc="upper right", fontsize=7.5)
    ax = axes[1]
    ax.plot(df["t"], df["speed"], color=COLORS["model"], lw=2)
    lo, hi = claims.quoted("flight.V")
    ax.axhspan(lo, hi, color="k", alpha=0.08, label=f"V = {lo:g}-{hi:g} m/s quoted in the text")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("speed |v| (m/s)")
    ax.set_title("(b) speed")
    ax.legend(loc="upper left", fontsize=7.5)
    ins = ax.inset_axes([0.56, 0.1, 0.41, 0.36])
    ins.plot(df["t"], df["acceleration"] / PAPER.materials.g, color="k", lw=0.8)
    ins.axhline(1, color="0.5", ls="--", lw=0.8)
    ins.set_ylabel("|dv/dt| / g", fontsize=7)
    ins.tick_params(labelsize=7)
    ax = axes[2]
    ax.plot(df["t"], df["thetadot"], color=COLORS["model"], lw=2)
    lo, hi = claims.quoted("flight.Omega")
    ax.axhspan(lo, hi, color="k", alpha=0.08, label=f"Ω = {lo:g}-{hi:g} rad/s quoted in the text")
    ax.set_xlabel("t (s)")
    ax.set_ylabel(r"tumbling rate $\dot\theta$ (rad/s)")
    ax.set_title("(c) tumbling rate")
    ax.legend(loc="lower right", fontsize=7.5)
    return fig


def half_turn_figure(flight, beta_terminal: float, transient: float):
    """Phase-averaged descent angle per half-turn, with the 2 deg band and the transient."""
    ht = metrics.half_turns(flight.df)
    fig, ax = plt.subplots(figsize=(5.6, 3.2))
    mid = 0.5 * (ht["t0"] + ht["t1"])
    ax.plot(mid, ht["beta"], "o-", color=COLORS["model"], ms=4, label="phase-averaged β")
    ax.axhspan(beta_terminal - 2, beta_terminal + 2, color=COLORS["thick_middle"], alpha=0.15,
               label="terminal β ± 2°")
    ax.axvline(transient, color="k", ls=":", lw=1, label=f"transient ends, t = {transient:.2f} s")
    ax.axhline(claims.quoted("flight.control.beta"), color="k", lw=0.8, ls="--",
               label="β = 43° quoted in the text")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("descent angle β (deg)")
    ax.legend(fontsize=7.5)
    return fig


def sensitivity_figure(table: pd.DataFrame):
    """Response of beta, V, Omega and range to +-20 % in each adjustable parameter."""
    metrics_ = [("beta", "β (deg)"), ("V", "V (m/s)"), ("Omega", "Ω (rad/s)"),
                ("range", "range (m)")]
    fig, axes = plt.subplots(1, 4, figsize=(11, 3.0), sharey=True)
    params = [p for p in dict.fromkeys(table["parameter"]) if p != "baseline"]
    base = table[table["change"] == 0].iloc[0]
    y = np.arange(len(params))
    for ax, (col, label) in zip(axes, metrics_, strict=True):
        for sign, color in [(-0.2, COLORS["flexible_base"]), (0.2, COLORS["flexible_tips"])]:
            vals = [table[(table["parameter"] == p) & np.isclose(table["change"], sign)][col]
                    .iloc[0] - base[col] for p in params]
            ax.barh(y + (0.18 if sign > 0 else -0.18), vals, height=0.34, color=color,
                    label=f"{sign:+.0%}")
        ax.axvline(0, color="k", lw=0.8)
        ax.set_xlabel(f"change in {label}")
        ax.set_title(f"baseline {base[col]:.3g}")
    axes[0].set_yticks(y, params)
    axes[0].legend(fontsize=7.5, loc="lower left")
    return fig
