r"""The detectors that read a chordwise flight, and how much they decide.

Two readings of a simulated flight turn a trajectory into the numbers the chordwise claims
compare:

* the **transient duration** (main text: "the time needed for the wing to reach a phase-average
  value within 2° of the terminal descent angle"): flexwing slides a phase-locked window of
  ``window`` half-turns along the flight, :math:`\beta_n(t)` = the descent angle over the ``window``
  half-turns ending at t, and takes the time it enters the ``band`` around the terminal angle:
  the *last* entry (it stays inside for good, flexwing's reading) or the *first* one. The paper
  states the band (2°) and "phase-average"; the window and which entry are flexwing's choices.
* the **tumbling test**: a wing counts as tumbling when its long fall (``LONG_FALL``) turns
  through at least ``n_last`` = 6 half-turns (the terminal window) and ends with its
  one-half-turn descent angle inside the 2° band of the terminal one (it has settled). The
  variants drop the settling condition, or ask for 12 half-turns.

:func:`chordwise_detectors` flies every design of ``CHORDWISE_GRID`` once (the long fall of
:func:`flexwing.flight.sweeps.chordwise_row`) and records the transient under every detector
setting and the tumbling test under every variant; the registry's
``claims.detector_sensitivity`` turns that into the chordwise verdicts per setting.
"""

from __future__ import annotations

import math

import pandas as pd

from flexwing.base.cache import persistent
from flexwing.flight import metrics, simulate
from flexwing.paper import designs
from flexwing.studies.paper import CHORDWISE_GRID, LONG_FALL

#: The paper's 2° band, halved and doubled (deg).
BANDS = (1.0, 2.0, 4.0)
#: Half-turns of the phase-averaging window.
WINDOWS = (1, 2)
#: Which entry into the band ends the transient.
ENTRIES = ("last", "first")
#: flexwing's detector (the one every chapter uses).
DEFAULT = {"band": 2.0, "window": 1, "entry": "last"}
#: The tumbling tests: (half-turns the long fall must turn through, must it settle in the band).
TUMBLING_TESTS = {"turns 6 half-turns and settles (flexwing)": (6, True),
                  "turns 6 half-turns": (6, False),
                  "turns 12 half-turns and settles": (12, True)}
DEFAULT_TUMBLING = "turns 6 half-turns and settles (flexwing)"


def column(band: float, window: int, entry: str) -> str:
    """The column of :func:`chordwise_detectors` holding one detector setting's transient."""
    return f"transient band={band:g} window={window} entry={entry}"


@persistent
def chordwise_detectors(family: str):
    r"""One row per design of ``CHORDWISE_GRID``: :math:`W_r/W`, I*, the half-turns the long fall
    turns through, the terminal angle, whether the last half-turn settles in the 2° band, and the
    transient (s) under every (band, window, entry) setting (NaN where that detector finds no
    entry)."""
    rows = []
    for r in CHORDWISE_GRID:
        wing = designs.Wing(family, r)
        df = simulate.fly(wing, H=LONG_FALL).df
        ph = metrics.phase(df)
        row = {"family": family, "ratio": r, "I_star": wing.I_star,
               "half_turns": float(ph[-1] - ph.min())}
        try:
            beta_T = metrics.terminal(df, wing.W, wing.V_g)["beta"]
        except ValueError:
            beta_T = math.nan
        row["beta"] = beta_T
        row["settles"] = False
        for band in BANDS:
            for window in WINDOWS:
                for entry in ENTRIES:
                    try:
                        tau = metrics.transient_duration(df, beta_T, band, window=window,
                                                         entry=entry)
                    except ValueError:
                        tau = math.nan
                    row[column(band, window, entry)] = tau
        row["settles"] = math.isfinite(row[column(**DEFAULT)])
        rows.append(row)
    return pd.DataFrame(rows)


def tumbles(table, test: str = DEFAULT_TUMBLING):
    """Boolean Series: the rows of a :func:`chordwise_detectors` table that pass ``test``."""
    if test not in TUMBLING_TESTS:
        raise ValueError(f"test = {test!r} is not one of {tuple(TUMBLING_TESTS)}")
    n, settle = TUMBLING_TESTS[test]
    ok = (table["half_turns"] >= n) & table["beta"].notna()
    return ok & table["settles"] if settle else ok
