"""The paper's quoted numbers: the one lookup of a number the paper states.

Every module that needs a number the paper states but which is not a physical constant of the
model reads it here with :func:`value`: the release height (:mod:`flexwing.flight.release`)
needs the four (descent angle, range) pairs of "Flight performance", the studies the tabulated
moment of inertia and the wind-tunnel numbers, the chapters and figures the quoted ranges they
draw. The numbers come straight from ``data/claims.toml`` (the one file that holds every number
the paper states, with its section and sentence), so that no layer below the registry imports
:mod:`flexwing.registry.claims`.

This module imports nothing from flexwing.
"""

from __future__ import annotations

import functools
import math
import tomllib
from pathlib import Path

DATA = Path(__file__).resolve().parents[2] / "data" / "claims.toml"

#: The registry rows holding the (beta, range) pairs quoted in the main text, "Flight
#: performance" ("The control wing descended at an angle beta ~ 43 deg and reached x ~ 1 m
#: whereas beta ~ 52 deg and x ~ 0.7 m for the wing with maximum flexible area at the outer edges
#: and beta ~ 66 deg and x ~ 0.4 m for the wing with the widest flexible base"; "L_r/L = 0.75 ...
#: beta ~ 39 deg ... x ~ 1.15 m"). They are the only input to the release height H.
H_SOURCES = (
    ("flight.control.beta", "flight.control.range"),
    ("flight.tips075.beta", "flight.tips075.range"),
    ("flight.widest_tips.beta", "flight.widest_tips.range"),
    ("flight.widest_base.beta", "flight.widest_base.range"),
)


@functools.cache
def _rows(path: str | None = None) -> dict:
    with open(path or DATA, "rb") as fh:
        raw = tomllib.load(fh)["claim"]
    out = {}
    for row in raw:
        out[row["id"]] = row
        for alias in row.get("aliases", ()):
            out[alias] = row
    return out


def value(claim_id: str):
    """The paper's number for ``claim_id`` in the row's unit (a (low, high) pair for a range)."""
    try:
        row = _rows()[claim_id]
    except KeyError:
        raise ValueError(f"no claim with id {claim_id!r} in {DATA.name}") from None
    if row.get("form") == "range":
        return (row["low"], row["high"])
    return row["value"]


def h_pairs() -> dict[str, tuple[float, float]]:
    """The quoted pairs {wing: (beta in deg, range x in m)} that fix the release height."""
    return {b.rsplit(".", 1)[0]: (value(b), value(x)) for b, x in H_SOURCES}


def glide_heights(pairs: dict[str, tuple[float, float]] | None = None) -> dict[str, float]:
    """H_glide = x tan(beta) (m) for each quoted pair (or for ``pairs``)."""
    pairs = h_pairs() if pairs is None else pairs
    return {k: x * math.tan(math.radians(b)) for k, (b, x) in pairs.items()}
