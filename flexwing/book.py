"""Helpers the chapters share: glueing numbers into the prose and showing claims rows."""

from __future__ import annotations

import numbers

from . import claims, figures


def glue(name: str, value) -> None:
    """Glue a number (numpy scalars become Python numbers) without displaying it."""
    from myst_nb import glue as _glue

    if isinstance(value, numbers.Integral):
        value = int(value)
    elif isinstance(value, numbers.Real):
        value = float(value)
    _glue(name, value, display=False)


def claims_table(ids, caption: str, name: str, columns=("id", "quote", "paper", "unit",
                                                         "flexwing", "verdict")):
    """The scorecard rows of ``ids`` as a numbered table (verdicts computed now)."""
    score = claims.evaluate([claims.get(i) for i in ids])
    score = score.assign(verdict=score.apply(claims.format_verdict, axis=1))
    return figures.md_table(score[list(columns)],
                            caption + " " + figures.provenance(claims.evaluate), name)
