"""Docstrings read as written on the API page.

flexwing's docstrings write formulas in plain text, where ``|gamma|`` is an absolute value; to
reStructuredText it is a substitution reference, which fails the strict build. Before autodoc
parses a docstring, this extension escapes each ``|`` outside literal blocks (after ``::``),
inline literals (````...````) and tables, so it prints as a bar. It also turns the
``nitpick_ignore`` pairs of _config.yml into the tuples Sphinx expects.

Formulas in the prose of a docstring are typeset: written as ``:math:`V_g = \\sqrt{2 \\rho_s g h /
\\rho}``` (or in a ``.. math::`` block), they render through the book's MathJax like the
chapters' equations. :func:`ascii_math` finds a formula left in plain text (a Greek letter
spelled out, ``sqrt(``, a power ``x^2``, a subscripted symbol ``V_g``, ``dv/dt``) outside code,
roles, quotes and literal blocks; tests/test_book_tools.py fails on any in the modules a reader
of the API meets most (:data:`TYPESET_LAYERS`).

Values are shown by name: a default or a module constant that *is* one of
``flexwing.paper.constants``' objects prints as that name (``paper=PAPER``, not the eight-line repr
of the paper's numbers), and any other repr longer than a line prints as ``Type(…)``.
"""

import re

_INLINE_LITERAL = re.compile(r"(``.+?``|:\w+:`[^`]*`)")  # an inline literal or a role


def _escape(line: str) -> str:
    parts = _INLINE_LITERAL.split(line)
    return "".join(p if i % 2 else p.replace("|", r"\|") for i, p in enumerate(parts))


def escape_bars(lines: list[str]) -> list[str]:
    out, literal_indent = [], None
    for i, line in enumerate(lines):
        indent = len(line) - len(line.lstrip())
        if literal_indent is not None:
            if line.strip() and indent <= literal_indent:
                literal_indent = None
            else:
                out.append(line)
                continue
        stripped = line.strip()
        if stripped.startswith(("+-", "+=")) or (stripped.startswith("|") and stripped.endswith("|")
                                                 and stripped.count("|") > 2):
            out.append(line)  # a table row
        else:
            out.append(_escape(line))
        if stripped.endswith("::"):
            literal_indent = indent
    return out


#: the package's layers whose docstrings typeset every formula (checked by the tests)
TYPESET_LAYERS = ("models", "derive", "flight", "studies")

_GREEK = ("alpha beta gamma delta epsilon zeta eta theta kappa lambda mu nu xi pi rho sigma tau "
          "phi chi psi omega Gamma Delta Theta Lambda Sigma Phi Omega Psi").split()
#: what plain-text math looks like: a Greek letter spelled out (``rho``, ``rho_s``,
#: ``thetadot``), ``sqrt(``, a power (``V^2``, ``10^4``, ``x**2``), a subscripted one- or
#: two-letter symbol (``V_g``, ``L_r``, ``F_Rx``), a derivative ``dv/dt``, ``a ~ g``
_ASCII_MATH = re.compile(
    r"(?<![\w.])(?:(?:%s)(?:_\w+)?(?![A-Za-z0-9])|(?:theta|gamma)d?dot\b|sqrt\(|[A-Za-z]\w*\^\w"
    r"|\w\*\*\w|[A-Za-z]{1,2}_[A-Za-z0-9]{1,4}(?![\w(])|d\w*/dt\b|Lhat\b)|\d\^[\w(]|\s~\s"
    % "|".join(_GREEK))
#: what is not prose: inline literals, roles (``:math:`...```), `interpreted text`, $math$,
#: "quoted names or the paper's words", and a frame's unit vector (``B.x``)
_NOT_PROSE = re.compile(r"``.+?``|:\w+:`[^`]*`|`[^`]*`|\$[^$]*\$|\"[^\"\s][^\"]*\""
                        r"|(?<![\w.`])[A-Z]\.[xyz]\b")


def ascii_math(doc: str) -> list[str]:
    """The formulas of ``doc`` (a docstring, or a ``#:`` comment) left in plain text, as
    ``"fragment | line"`` strings; literal blocks (after ``::``), ``.. math::`` blocks and
    doctest lines are code or typeset already. Empty when every formula is typeset."""
    out, literal = [], None
    for line in doc.splitlines():
        indent, stripped = len(line) - len(line.lstrip()), line.strip()
        if literal is not None:
            if stripped and indent <= literal:
                literal = None
            else:
                continue
        if stripped.startswith(">>>"):
            continue
        if stripped.startswith(".. math::") or stripped.endswith("::"):
            literal = indent
        if stripped.startswith(".."):
            continue
        prose = _NOT_PROSE.sub(" ", line)
        out += [f"{m.group(0).strip()} | {stripped[:90]}" for m in _ASCII_MATH.finditer(prose)]
    return out


def _process(app, what, name, obj, options, lines):
    lines[:] = escape_bars(lines)


_MAX_REPR = 60


def _short_description(original):
    def describe(obj, *args, **kwargs):
        try:
            from flexwing.paper import constants
        except ImportError:  # pragma: no cover - the book always has flexwing
            constants = None
        if constants is not None and not isinstance(obj, (int, float, str, bool, type(None))):
            for name, value in vars(constants).items():
                if value is obj and name.isupper():
                    return name
        text = original(obj, *args, **kwargs)
        if len(text) > _MAX_REPR:
            return f"{type(obj).__name__}(…)" if "(" in text else text[:_MAX_REPR] + "…"
        return text
    return describe


def _tuples(app, config):
    """_config.yml can only give lists; Sphinx compares nitpick_ignore entries as tuples."""
    config.nitpick_ignore = [tuple(x) for x in (config.nitpick_ignore or [])]


def setup(app):
    import sphinx.ext.autodoc
    import sphinx.util.inspect

    short = _short_description(sphinx.util.inspect.object_description)
    sphinx.util.inspect.object_description = short
    sphinx.ext.autodoc.object_description = short
    app.connect("autodoc-process-docstring", _process)
    app.connect("config-inited", _tuples)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
