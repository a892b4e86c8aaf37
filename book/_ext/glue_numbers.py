"""Glued numbers go through flexwing's one number formatter.

myst-nb formats ``{glue:text}`name:spec``` with Python's ``format(value, spec)``, which writes
``0.0000`` for a small value, ``-0.00`` for a tiny negative one and ``1e-08`` for an exponent.
This extension routes that formatting through :func:`flexwing.base.formatting.format_spec`, so the
prose follows the same rules as the tables and CSV files (see flexwing/base/formatting.py).
"""

from ast import literal_eval

from flexwing.base.formatting import format_spec, parse_uncertain


def format_plain_text(text: str, fmt_spec: str) -> str:
    try:
        value = literal_eval(text)
    except (SyntaxError, ValueError):
        value = text
    if fmt_spec == "" or parse_uncertain(text):  # "mean ± U" is printed as it is
        return str(value)
    kind = fmt_spec[-1]
    if kind == "s":
        return format(str(value), fmt_spec)
    if kind in ("b", "c", "d", "o", "x", "X"):
        return format(int(value), fmt_spec)
    if kind in ("e", "E", "f", "F", "g", "G", "n", "%"):
        return format_spec(float(value), fmt_spec)
    return format(value, fmt_spec)


def setup(app):
    from myst_nb.core import variables
    from myst_nb.ext.glue import crossref, roles

    for module in (variables, roles, crossref):
        module.format_plain_text = format_plain_text
    return {"parallel_read_safe": True, "parallel_write_safe": True}
