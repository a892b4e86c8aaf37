r"""The book's notation: one map from sympy symbol names to the paper's LaTeX.

Every equation a reader sees is produced from a sympy object by :func:`latex`, which looks each
free symbol up by *name* in :data:`SYMBOLS` (so symbols created in different modules with
different assumptions, e.g. a positive ``W`` in :mod:`flexwing.derive.scaling` and a real ``W`` in
:mod:`flexwing.derive.panes`, print the same). Names not in the map fall back to sympy's own
printer.
Conventions, following the paper:

* Greek letters and subscripted quantities as printed: ``rho_s`` is :math:`\rho_s`, ``h_f`` is
  :math:`h_f`, ``V_g`` is :math:`V_g`, ``Lhat`` is :math:`\hat L`, ``Delta_beta`` is
  :math:`\Delta\beta`;
* subscripts that are words are upright: ``M_aero`` is :math:`M_\text{aero}`,
  ``tau_linear`` is :math:`\tau_\text{linear}`;
* dimensionless groups named by two letters are operator names: ``Cy`` is
  :math:`\operatorname{Cy}`, ``St`` is :math:`\operatorname{St}`, ``Re`` is
  :math:`\operatorname{Re}`;
* a ratio of two moments is a fraction, written ``M_aero / M_inertia`` with two symbols.

:func:`phrase` writes a derivation step's description: words go into ``\text{}`` and the sympy
objects between them through :func:`latex`. :func:`ascii_words` finds what a reader should
never see inside math (``rho-s``, ``Vg``, a word such as "with" outside ``\text{}``); the tests
and the browser check use it.

This module imports nothing from flexwing, so every other module may use it.
"""

from __future__ import annotations

import math
import re

import sympy as sp

#: sympy symbol name -> LaTeX, in the paper's notation.
SYMBOLS: dict[str, str] = {
    # material and geometry
    "rho": r"\rho", "rho_s": r"\rho_s", "rho_f": r"\rho_f", "g": "g", "a": "a",
    "h": "h", "h_f": "h_f", "h_r": "h_r", "E": "E", "n": "n", "lambda": r"\lambda",
    "L": "L", "W": "W", "L_f": "L_f", "L_r": "L_r", "W_f": "W_f", "W_r": "W_r",
    "Lhat": r"\hat{L}", "ell": r"\ell", "s": "s", "xi": r"\xi", "y_0": "y_0",
    "sigma": r"\sigma", "m": "m", "J": "J", "A": "A", "nu": r"\nu",
    # stiffness and hinges
    "B": "B", "B_f": "B_f", "K": "K", "k_s": "k_s", "q": "q", "zeta": r"\zeta",
    "gamma": r"\gamma", "gammadot": r"\dot{\gamma}", "gammaddot": r"\ddot{\gamma}",
    "I_x": "I_x", "I_eff": r"I_\text{eff}", "I_G": "I_G", "z_G": "z_G", "m_r": "m_r",
    "S_h": "S", "delta": r"\delta", "phi": r"\varphi", "V_e": "V_e", "M_e": "M_e",
    "K_e": r"K_\text{e}", "a_r": "a_r", "N_c^G": r"N_c^G", "N_c^e": r"N_c^\text{e}",
    # motion
    "V": "V", "V_g": "V_g", "U": "U", "Omega": r"\Omega", "theta": r"\theta",
    "thetadot": r"\dot{\theta}", "thetaddot": r"\ddot{\theta}", "beta": r"\beta",
    "beta_0": r"\beta_0", "Delta_beta": r"\Delta\beta", "R": "R", "t": "t",
    "a_x": "a_x", "a_z": "a_z", "a_ez": r"\dot{\boldsymbol{v}}_r\cdot\boldsymbol{e}_z",
    "v_x": "v_x", "v_z": "v_z", "x": "x", "z": "z",
    # forces, moments, time scales
    "F": "F", "F_p": "F_p", "F_L": "F_L", "F_D": "F_D", "F_c": "F_c", "F_e": "F_e",
    "f_x": "f_x", "f_n": "f_n", "T": "T", "m g": "m g",
    "M_aero": r"M_\text{aero}", "M_inertia": r"M_\text{inertia}",
    "M_centrif": r"M_\text{centrif}",
    "tau_linear": r"\tau_\text{linear}", "tau_angular": r"\tau_\text{angular}",
    "I": "I", "I^*": "I^*", "S": "S", "C_L": "C_L", "C_D": "C_D",
    # dimensionless groups
    "Cy": r"\operatorname{Cy}", "St": r"\operatorname{St}", "Re": r"\operatorname{Re}",
    "N_b": "N_b", "N_c": "N_c", "lambda_flip": r"\lambda_\text{flip}",
}

#: Letter runs that may stand inside math outside \text{} (function and operator names).
_ALLOWED_RUNS = {
    "sin", "cos", "tan", "cot", "sinh", "cosh", "tanh", "exp", "log", "ln", "sqrt", "frac",
    "left", "right", "cdot", "times", "operatorname", "text", "mathrm", "textrm", "mathit",
    "begin", "end", "aligned", "align", "quad", "qquad", "hat", "dot", "ddot", "tfrac",
    "dfrac", "boldsymbol", "mathbf", "max", "min", "arcsin", "arccos", "arctan", "atan", "lim",
    "int", "sum", "prod", "approx", "simeq", "equiv", "propto", "infty", "partial", "Delta",
    "big", "Big", "bigg", "Bigg", "displaystyle", "tag", "label", "nonumber", "notag",
    "ldots", "cdots", "mid", "leq", "geq", "le", "ge", "neq", "pm", "mp", "circ", "deg",
    "mathcal", "vert", "lvert", "rvert", "langle", "rangle", "lbrace",
    "rbrace", "overline", "underline", "vec", "widehat", "tilde", "bar", "color", "boxed",
    "matrix", "pmatrix", "bmatrix", "cases", "array", "ell", "hbar", "mathbb", "limits",
}


#: The order of factors in a printed product, as a textbook writes them: numbers, then
#: densities and material constants, then the rest alphabetically, sums last.
_RANK = {"pi": 1, "rho_s": 2, "rho": 3, "sigma": 3, "m": 4, "E": 4, "g": 5, "a": 6, "I": 8,
         "I^*": 2.5, "I_x": 8, "St": 9, "Delta_beta": 10, "Omega": 11, "K": 12, "q": 12,
         "gamma": 13}


def _factor_key(f):
    if f.is_Number:
        return (0, 0, "")
    b = f.base if f.is_Pow else f
    if b == sp.pi:
        return (1, 1, "")
    if b.is_Symbol:
        return (1, _RANK.get(b.name, 50), b.name)
    return (2, 0, sp.srepr(b))


def _term_key(t):
    coeff = t.as_coeff_Mul()[0]
    return (bool(coeff < 0) if coeff.is_Number else False, t.is_Number, str(t))


def _tidy(e):
    """The same expression, rebuilt unevaluated for printing: roots of several factors folded
    into one root (``\\sqrt{2 \\rho_s g h/\\rho}``, not a product of four roots), factors and
    terms in textbook order, and a minus sign absorbed into a sum that is mostly negative."""
    if not isinstance(e, sp.Basic) or not e.args or isinstance(e, (sp.Equality,)):
        return e
    if e.is_Add:
        return sp.Add(*sorted((_tidy(a) for a in e.args), key=_term_key), evaluate=False)
    if not e.is_Mul:
        return e.func(*[_tidy(a) for a in e.args], evaluate=False) if e.is_Pow else e.func(
            *[_tidy(a) for a in e.args])
    args = list(e.args)
    coeff = sp.Mul(*[a for a in args if a.is_Number])
    args = [a for a in args if not a.is_Number]
    if coeff.is_negative:
        for i, a in enumerate(args):
            base = a.base if a.is_Pow and abs(a.exp) == 1 else a
            if base.is_Add and sum(bool(t.as_coeff_Mul()[0] < 0) for t in base.args) * 2 > len(
                    base.args):
                flipped = sp.expand(-base)
                args[i] = flipped if base is a else sp.Pow(flipped, a.exp)
                coeff = -coeff
                break
    roots = [a for a in args if a.is_Pow and a.exp.is_Rational and a.exp.q > 1]
    rest = [a for a in args if a not in roots]
    if coeff != 1:
        rest.append(coeff)
    if len(roots) >= 2 or (roots and coeff.is_Pow):
        q = math.lcm(*[a.exp.q for a in roots])
        num, den = sp.fraction(sp.Mul(*[a.base ** (a.exp * q) for a in roots]))
        inner = sp.Mul(*sorted((_tidy(x) for x in sp.Mul.make_args(num)), key=_factor_key),
                       evaluate=False)
        if den != 1:
            den = sp.Mul(*sorted((_tidy(x) for x in sp.Mul.make_args(den)), key=_factor_key),
                         evaluate=False)
            inner = sp.Mul(inner, sp.Pow(den, -1, evaluate=False), evaluate=False)
        rest.append(sp.Pow(inner, sp.Rational(1, q), evaluate=False))
    else:
        rest += [_tidy(a) for a in roots]
    rest = [_tidy(a) if a not in roots else a for a in rest]
    if len(rest) == 1:
        return rest[0]
    return sp.Mul(*sorted(rest, key=_factor_key), evaluate=False)


def _name_map(expr) -> dict:
    syms = getattr(sp.sympify(expr), "free_symbols", set())
    return {x: SYMBOLS[x.name] for x in syms if x.name in SYMBOLS}


def latex(expr, **options) -> str:
    """LaTeX of a sympy object, every symbol spelled as in :data:`SYMBOLS`."""
    if isinstance(expr, Tex):
        return str(expr)
    expr = sp.sympify(expr) if not isinstance(expr, sp.Basic) else expr
    names = _name_map(expr)
    if isinstance(expr, sp.Equality):
        return f"{latex(expr.lhs, **options)} = {latex(expr.rhs, **options)}"
    options.setdefault("order", "none")
    options.setdefault("fold_func_brackets", True)
    return sp.latex(_tidy(expr), symbol_names=names, **options)


def phrase(template: str, *objects) -> str:
    r"""A step description: words in ``\text{}``, each ``{}`` replaced by ``latex(object)``.

    >>> phrase("with {} (one sheet bends)", sp.Eq(sp.Symbol("B"), 1))
    '\\text{with }B = 1\\text{ (one sheet bends)}'
    """
    parts = template.split("{}")
    if len(parts) != len(objects) + 1:
        raise ValueError(f"template = {template!r} has {len(parts) - 1} placeholder(s) for "
                         f"{len(objects)} object(s); the counts must match")
    out = []
    for i, words in enumerate(parts):
        if words:
            out.append(r"\text{" + _escape_text(words) + "}")
        if i < len(objects):
            obj = objects[i]
            out.append(obj if isinstance(obj, Tex) else latex(obj))
    return "".join(out)


class Tex(str):
    """A piece of LaTeX that :func:`phrase` inserts verbatim (e.g. a unit or an ``\\ldots``)."""


def _escape_text(words: str) -> str:
    for ch, rep in (("\\", r"\textbackslash "), ("%", r"\%"), ("&", r"\&"), ("#", r"\#"),
                    ("_", r"\_"), ("$", r"\$")):
        words = words.replace(ch, rep)
    return words


def equation(lhs, rhs) -> str:
    """``lhs = rhs`` in LaTeX (neither side evaluated)."""
    return f"{latex(lhs)} = {latex(rhs)}"


_TEXT_GROUP = re.compile(r"\\(?:text|textrm|mathrm|operatorname)\*?\s*\{")
_GREEK = {"alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "kappa",
          "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "phi", "chi", "psi", "omega",
          "Gamma", "Delta", "Theta", "Lambda", "Sigma", "Phi", "Omega"}
_CODE_NAMES = {"Lhat", "lhat", "Vg", "hf", "rhos", "thetadot", "gammadot", "Delta_beta",
               "tau_linear", "tau_angular", "M_aero", "M_inertia", "I_star"}


def _text_groups(src: str):
    """(contents of the \\text{...}-like groups, the source with them removed)."""
    texts, rest, i = [], [], 0
    while True:
        m = _TEXT_GROUP.search(src, i)
        if not m:
            rest.append(src[i:])
            return texts, "".join(rest)
        rest.append(src[i:m.start()] + " ")
        depth, j = 1, m.end()
        while j < len(src) and depth:
            depth += {"{": 1, "}": -1}.get(src[j], 0)
            j += 1
        texts.append(src[m.end():j - 1])
        i = j


def ascii_words(src: str) -> list[str]:
    """What a reader should not see in typeset math, as a list of offending fragments.

    Inside ``\\text{}``: symbols spelled as code (``V-g``, ``rho-s``, ``h_f``, ``Lhat``, a
    Greek letter spelled out) and formulas (``=`` or ``^`` in the words). Outside it: English
    words and spelled-out Greek letters without a backslash (``with``, ``rho``), hyphenated
    names (``rho-s``). Single letters, products of single letters (``h L W``), commands and
    the operator names of ``_ALLOWED_RUNS`` are fine. Empty when the math is clean.
    """
    texts, body = _text_groups(src)
    bad = []
    for words in texts:
        words = words.replace(r"\_", "_")
        for m in re.finditer(r"(?<![A-Za-z])([A-Za-z]+)[-_]([A-Za-z0-9]{1,2})(?![A-Za-z])", words):
            if len(m.group(1)) == 1 or m.group(1) in _GREEK:
                bad.append(m.group(0))
        for w in re.findall(r"[A-Za-z_]+", words):
            if w in _GREEK or w in _CODE_NAMES:
                bad.append(w)
        if re.search(r"[=^]", words):
            bad.append(words.strip())
    body = re.sub(r"\\[A-Za-z]+", " ", body)  # commands
    for tok in re.findall(r"[A-Za-z]+(?:-[A-Za-z]+)*", body):
        parts = tok.split("-")
        if len(parts) > 1 and any(len(p) > 1 for p in parts):
            bad.append(tok)
            continue
        for w in parts:
            if len(w) >= 2 and w not in _ALLOWED_RUNS and (w.lower() in _WORDS or w in _GREEK
                                                           or w in _OPERATORS):
                bad.append(w)
    return bad


#: Two-letter groups that must be operator names (else "Cy" reads as C times y).
_OPERATORS = {"Cy", "St", "Re"}

# Words that, found inside math outside \text{}, mean the LaTeX was written as ASCII.
# Products of single-letter symbols (hLW, mg) are not words.
_WORDS = {
    "lhat", "ell", "vg", "hf", "rhos",
    "with", "and", "the", "for", "per", "unit", "area", "gives", "from", "of", "at", "by",
    "aero", "inertia", "linear", "angular", "centrif", "where", "when", "one", "sheet",
    "balance", "weight", "force", "moment", "ratio", "lift", "drag", "torque", "radius",
    "arc", "length", "time", "speed", "small", "equal", "tip", "tips", "base", "hinge",
    "pane", "load", "pressure", "part", "is", "in", "on", "to", "as", "if", "or", "then",
}
