"""Tables and captions for the chapters: a DataFrame as a numbered MyST table, and the line
under a figure or table that names the flexwing function that made it.

Numbers in a table are written by :func:`flexwing.base.formatting.fmt` (the same rule as the
prose and the CSV files). Outside a book build (``FLEXWING_BOOK_BUILD`` unset: plain JupyterLab)
a table is plain Markdown, without MyST's directives and roles.
"""

from __future__ import annotations

import os
import re

import pandas as pd
from IPython.display import Markdown

from flexwing.base import formatting


def provenance(func, **params) -> str:
    """One line for a caption: which flexwing function made the figure, with which parameters."""
    args = ", ".join(f"{k}={v!r}" for k, v in params.items())
    return f"Made by `{func.__module__}.{func.__qualname__}({args})`."


#: Symbols as the data and the study code spell them, and as a reader sees them in a caption
#: or a table header (the prose's typesetting). Whole names only; a name inside a literal
#: (backticks) or already inside math is left alone.
SYMBOLS_TYPESET = {
    "(F_c/F_e)^(1/4)": r"$(F_c/F_e)^{1/4}$", "L_r/L": "$L_r/L$", "W_r/W": "$W_r/W$",
    "L_hat": r"$\hat L$", "L_f/2": "$L_f/2$", "L_f": "$L_f$", "N_c": "$N_c$", "N_b": "$N_b$",
    "k_s": "$k_s$", "h_f": "$h_f$", "rho_s": r"$\rho_s$", "V_g": "$V_g$", "I*": "$I^*$",
    "τ_linear": r"$\tau_\mathrm{linear}$", "τ_angular": r"$\tau_\mathrm{angular}$",
    "tau_linear": r"$\tau_\mathrm{linear}$", "tau_angular": r"$\tau_\mathrm{angular}$",
    "f_beam": r"$f_\mathrm{beam}$", "f_hinge": r"$f_\mathrm{hinge}$",
    "n_quad": "Gauss nodes per pane", "tau_0": r"$\tau_0$", "h_r": "$h_r$", "W_r": "$W_r$",
    "I_x": "$I_x$", "C_D": "$C_D$", "C_L": "$C_L$", "C_R": "$C_R$",
}
_SYMBOL_RE = re.compile(
    r"(`[^`]*`|\$[^$]*\$)|(?<![\w.])(" + "|".join(
        re.escape(k) for k in sorted(SYMBOLS_TYPESET, key=len, reverse=True)) + r")(?![\w])")


def _cell_text(v, sig: int) -> str:
    return formatting.fmt(v, sig=sig, strip=True) if isinstance(v, float) else str(v)


def _fold_constant_columns(df: pd.DataFrame) -> tuple[pd.DataFrame, list]:
    """A table of three or more rows without the columns (other than its first) that hold one
    value in every row, and those (column, value) pairs, which the caption then states once."""
    if len(df) < 3:
        return df, []
    same = [(c, df[c].iloc[0]) for c in df.columns[1:]
            if df[c].map(lambda v: repr(v)).nunique() == 1]
    return df.drop(columns=[c for c, _ in same]), same


def typeset(text: str) -> str:
    """``text`` with the symbols of :data:`SYMBOLS_TYPESET` written as math ("L_r/L = 0.1" ->
    "$L_r/L$ = 0.1"), outside literals and existing math."""
    return _SYMBOL_RE.sub(lambda m: m.group(1) or SYMBOLS_TYPESET[m.group(2)], str(text))


def md_table(df: pd.DataFrame, caption: str, name: str, sig: int = 4, compact: bool = False,
             cards: bool = False):
    """A numbered MyST table (``{table}`` directive) from a DataFrame, as IPython Markdown.

    Floats are written by :func:`flexwing.base.formatting.fmt` with ``sig`` significant figures
    (trailing zeros dropped), so no cell shows ``1e+04`` or ``-0.00``. Symbols in the caption
    and the headers are typeset (:func:`typeset`); a column that holds one value in every row
    of a table of three or more rows is stated once in the caption instead. ``compact`` sets a table
    of many columns or long identifiers in smaller type and padding
    (CSS class ``flexwing-compact``), so that it fits the page's column instead of scrolling;
    ``cards`` makes each row a card on a phone, each value headed by its column's name (CSS
    class ``flexwing-cards``, book/_static/flexwing.css and flexwing.js), for a table too wide
    for a phone's screen even in small type."""
    df, same = _fold_constant_columns(df)
    caption = typeset(caption)
    if same:  # stated before the provenance line, which ends the caption
        said = "In every row " + "; ".join(f"{typeset(c)} = {_cell_text(v, sig)}"
                                           for c, v in same) + "."
        head, made, tail = caption.partition(" Made by ")
        caption = f"{head} {said}{made}{tail}"
    cols = [typeset(c) for c in df.columns]
    esc = lambda x: str(x).replace("|", "\\|")
    lines = ["| " + " | ".join(map(esc, cols)) + " |", "|" + "---|" * len(cols)]
    for _, row in df.iterrows():
        cells = []
        for v in row:
            if isinstance(v, float):
                cells.append(formatting.fmt(v, sig=sig, strip=True))
            else:
                cells.append(esc(v))
        lines.append("| " + " | ".join(cells) + " |")
    body = "\n".join(lines)
    if not os.environ.get("FLEXWING_BOOK_BUILD"):  # plain Jupyter: no MyST directive or role
        return Markdown(f"**{plain_roles(caption)}**\n\n{plain_roles(body)}\n")
    classes = [c for c, on in (("flexwing-compact", compact), ("flexwing-cards", cards)) if on]
    cls = f":class: {' '.join(classes)}\n" if classes else ""
    return Markdown(f":::{{table}} {caption}\n:name: {name}\n:align: center\n{cls}\n{body}\n:::\n")


def plain_roles(text: str) -> str:
    """MyST roles written as plain Markdown: {eq}`eq-x` -> eq-x, {doc}`t <p>` -> t."""
    def one(m):
        inner = re.match(r"^(.*?)\s*<([^>]+)>$", m.group(2))
        return inner.group(1) if inner else m.group(2)
    return re.sub(r"\{([a-z][a-z0-9:_-]*)\}`([^`]*)`", one, text)
