"""One number formatter for the book's prose, tables and CSV files.

Rules (one place, so every page writes numbers the same way):

* a number is rounded to ``sig`` significant figures, chosen for the quantity by the caller
  (3 by default); a value that rounds to zero prints as ``0``, never ``0.0000`` or ``-0.00``;
* below ``floor`` (a resolution: the smallest difference that means something) a value prints
  as ``< floor``, e.g. ``< 10⁻⁴ mm``;
* magnitudes from 10⁻³ up to 10⁵ print in fixed notation, others as ``1.2 × 10⁻⁵``
  (never ``1e-08`` or ``1e+04``);
* the unit follows after a single space (``0.27 m``, ``12 %``); angles in
  degrees take ``°`` without a space;
* CSV files carry full precision without floating-point noise: :func:`csv_value` rounds to
  12 significant figures, so ``0.39999999999999997`` is written ``0.4``;
* a quantity that is not robust to last-bit differences (a chaotic average, a finite-time
  exponent) is an :class:`Estimate`: a mean with its standard error s. It prints as
  ``mean ± U`` with U = 2 s (about a 95 % interval) rounded *up* to one significant figure,
  and the mean rounded to U's last decimal (:func:`with_uncertainty`): ``0.138 ± 0.003``. These
  are the digits the uncertainty supports; no format spec or ``sig`` can print more. Two such
  numbers agree (:func:`agree`) when their printed intervals overlap;
* the ends of a Monte Carlo interval (a band, a posterior's 95 % interval) print with the same
  U of their bootstrap error, after them: ``0.6 to 1.5 g (ends ± 0.3 g)`` (:func:`ends_text`),
  ``1.37 ± 0.03 m (95 % interval 1.3–1.7 m, ends ± 0.3 m)`` (:func:`quantiles_text`).

This module imports nothing from flexwing.
"""

from __future__ import annotations

import math
import numbers
import re

_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")
#: significant figures kept in CSV files (below the noise of the float64 arithmetic chains)
CSV_SIG = 12


def _is_number(x) -> bool:
    return isinstance(x, numbers.Real) and not isinstance(x, bool)


def power_of_ten(e: int) -> str:
    """``10⁻⁴`` for ``e = -4``."""
    return "10" + str(e).translate(_SUPERSCRIPT)


def fmt(x, unit: str = "", sig: int = 3, *, floor: float | None = None, signed: bool = False,
        strip: bool = False) -> str:
    """``x`` for a reader: ``sig`` significant figures, the unit after it.

    unit   appended after a space ("m", "%", "rad/s"); "°" is appended without one
    sig    significant figures (1 or more)
    floor  when given and 0 < |x| < floor, the text is "< floor unit"
    signed a "+" before positive values (for changes)
    strip  drop trailing zeros after the decimal point ("1.50" -> "1.5")
    """
    if not isinstance(sig, int) or sig < 1:
        raise ValueError(f"sig = {sig!r}; the allowed values are integers >= 1")
    if x is None or not _is_number(x) or not math.isfinite(float(x)):
        return "—"
    if isinstance(x, Estimate):
        return _join(x.text, unit)
    x = float(x)
    if floor is not None and 0 < abs(x) < floor:
        return "< " + _join(_plain(floor, 1, strip=True), unit)
    if isinstance(x, float) and x == 0:
        return _join("0", unit)
    r = float(f"{x:.{sig}g}")
    if r == 0:
        return _join("0", unit)
    text = _plain(r, sig, strip=strip)
    if signed and r > 0:
        text = "+" + text
    return _join(text, unit)


def _plain(r: float, sig: int, strip: bool) -> str:
    e = math.floor(math.log10(abs(r)))
    if -3 <= e < 5:
        text = f"{r:.{max(0, sig - 1 - e)}f}"
        if strip and "." in text:
            text = text.rstrip("0").rstrip(".")
        return text
    mant = f"{r / 10**e:.{sig - 1}f}"
    if strip and "." in mant:
        mant = mant.rstrip("0").rstrip(".")
    if mant in ("1", "-1") and (strip or sig == 1):
        return ("-" if r < 0 else "") + power_of_ten(e)
    return f"{mant} × {power_of_ten(e)}"


def _join(text: str, unit: str) -> str:
    if not unit or unit == "1":
        return text
    if unit in ("°", "′", "″"):
        return text + unit
    return f"{text} {unit}"


def percent(fraction, sig: int = 2, **kw) -> str:
    """A fraction (0.153) as a percentage ("15 %")."""
    if fraction is None or not _is_number(fraction):
        return "—"
    return fmt(100 * float(fraction), "%", sig, **kw)


def csv_value(x):
    """``x`` for a CSV cell: floats rounded to :data:`CSV_SIG` significant figures (so no
    ``0.39999999999999997``); other values unchanged."""
    if _is_number(x) and not isinstance(x, numbers.Integral):
        x = float(x)
        if math.isfinite(x) and x != 0:
            return float(f"{x:.{CSV_SIG}g}")
    return x


def clean_frame(df):
    """A copy of a DataFrame with every float column passed through :func:`csv_value`."""
    out = df.copy()
    for col in out.columns:
        if out[col].dtype.kind == "f":
            out[col] = out[col].map(csv_value)
        elif out[col].dtype == object:
            out[col] = out[col].map(csv_value)
    return out


def to_csv(df, path, **kw) -> None:
    """Write a DataFrame as CSV without floating-point noise (``index=False`` by default)."""
    kw.setdefault("index", False)
    clean_frame(df).to_csv(path, **kw)


def format_spec(value, spec: str) -> str:
    """``format(value, spec)`` with the rules above applied, for ``{glue:text}`name:spec```.

    The book's glue roles go through this (book/_ext/numbers.py), so a spec written for the
    usual size of a quantity still gives a readable number at any size: a value that would
    print as ``0.0000`` prints in scientific form with as many significant figures as the spec
    has decimals, a zero never carries a minus sign (``-0.00`` -> ``0.00``), and exponents are
    written ``1.5 × 10⁻⁵`` instead of ``1.5e-05``.
    """
    if isinstance(value, Estimate):  # a spec cannot add digits the uncertainty does not support
        return value.text
    text = format(value, spec)
    if not _is_number(value) or not math.isfinite(float(value)):
        return text
    m = re.fullmatch(r"(?P<mant>[-+]?[0-9.]+)[eE](?P<exp>[-+]?\d+)", text)
    if m:
        mant, exp = m["mant"], int(m["exp"])
        if float(mant) == 0:
            return "0"
        if float(mant) in (1.0, -1.0):
            return ("-" if mant.startswith("-") else "") + power_of_ten(exp)
        return f"{mant} × {power_of_ten(exp)}"
    pct = text.endswith("%")
    core = text[:-1] if pct else text
    try:
        shown = float(core.replace(",", ""))
    except ValueError:
        return text
    if shown == 0 and float(value) != 0:
        decimals = len(core.split(".")[1]) if "." in core else 0
        out = fmt(float(value) * (100 if pct else 1), sig=max(1, min(decimals, 3)))
        return out + ("%" if pct else "")
    if shown == 0 and core.lstrip().startswith("-"):
        return text.replace("-", "", 1)
    return text


class Formatted(float):
    """A number that shows itself formatted: ``repr`` is the reader's text (so that
    ``{glue:text}`` prints it as is), while it still compares and computes as a float."""

    def __new__(cls, value, text: str):
        obj = super().__new__(cls, value)
        obj.text = text
        return obj

    def __repr__(self) -> str:
        return self.text

    __str__ = __repr__


# ------------------------------------------------------------ numbers with an uncertainty
#: U = COVERAGE * s: the printed half-width of an estimate with standard error s (~95 %)
COVERAGE = 2.0


def _round_up_1sig(u: float) -> float:
    """``u`` rounded up to one significant figure (0.0023 -> 0.003, 0.003 -> 0.003)."""
    e = math.floor(math.log10(u))
    q = 10.0 ** e
    m = math.ceil(round(u / q, 9))
    return float(f"{m * q:.1g}") if m < 10 else 10.0 ** (e + 1)


def half_width(se: float) -> float:
    """The printed half-width U of an estimate with standard error ``se`` (see the rules)."""
    if not (math.isfinite(se) and se > 0):
        raise ValueError(f"se = {se!r}; the allowed range is a finite number > 0")
    return _round_up_1sig(COVERAGE * se)


def with_uncertainty(mean: float, se: float) -> str:
    """``mean ± U`` to the digits the uncertainty supports (module rules): the mean rounded
    to the last decimal of U = 2 se rounded up to one significant figure."""
    if not math.isfinite(mean):
        return "—"
    u = half_width(se)
    e = math.floor(math.log10(u))
    decimals = max(0, -e)
    m = round(mean / 10.0**e) * 10.0**e
    if m == 0:
        m = 0.0
    # fixed notation as for any number (magnitudes 10⁻³ to 10⁵), or for a U of 10⁻³ and more
    if abs(m) < 1e5 and (-3 <= e < 5 or (abs(m) >= 1e-3 and e >= -6)):
        return f"{m:.{decimals}f} ± {u:.{decimals}f}"
    return f"({m / 10.0**e:.0f} ± {u / 10.0**e:.0f}) × {power_of_ten(e)}"


_PM = re.compile(r"\s*(?P<m>[-+]?[0-9.]+) ± (?P<u>[0-9.]+)\s*")


def parse_uncertain(text: str):
    """(mean, U) from a ``mean ± U`` text written by :func:`with_uncertainty` (fixed notation),
    or None for any other text."""
    m = _PM.fullmatch(str(text))
    return (float(m["m"]), float(m["u"])) if m else None


_NUMBER = re.compile(r"[-+]?[0-9]+(?:\.[0-9]+)?")
_PM_AFTER = re.compile(r"\s*± ")
_ENDS = re.compile(r"ends ± $")


def _numbers_with_errors(text: str):
    """(skeleton, [(value, U)]) of a printed text: the text with every number replaced by
    ``#``, and each number that is not itself an error with the half-width it is printed with:
    U of ``mean ± U``, U of the two ends before ``ends ± U`` (:func:`quantiles_text`,
    :func:`ends_text`), 0 for any other number (it must agree exactly)."""
    text = str(text)
    found = list(_NUMBER.finditer(text))
    values, errors = [], {}
    is_error = [False] * len(found)
    for k, m in enumerate(found):
        before = text[found[k - 1].end() if k else 0:m.start()]
        if k and _PM_AFTER.fullmatch(before):  # "mean ± U": U belongs to the mean
            is_error[k] = True
            errors[k - 1] = float(m[0])
        elif _ENDS.search(before):  # "lo–hi ..., ends ± U": U belongs to the two ends
            is_error[k] = True
            ends = [j for j in range(k - 1, -1, -1) if not is_error[j]][:2]
            for j in ends:
                errors.setdefault(j, float(m[0]))
    for k, m in enumerate(found):
        if not is_error[k]:
            values.append((float(m[0]), errors.get(k, 0.0)))
    return _NUMBER.sub("#", text), values


def agreement(a: str, b: str) -> float | None:
    """How close two printed texts come to disagreeing: 0 for equal texts, else the largest
    ``|x - y| / (U_x + U_y)`` over their pairs of uncertain numbers (:func:`agree` asks for at
    most 1); None when they cannot agree (other words, an exact number that differs, no
    uncertain number).

    The two U's of a pair are not required to be alike: the bootstrap error of an interval's
    end over a few dozen draws rests on the one or two most extreme draws, and two realisations
    of one refit printed H's upper end as 1.7 ± 0.3 m and 1.45 ± 0.02 m."""
    if str(a) == str(b):
        return 0.0
    (ska, va), (skb, vb) = _numbers_with_errors(a), _numbers_with_errors(b)
    if ska != skb or len(va) != len(vb) or not any(u for _, u in va + vb):
        return None
    worst = 0.0
    for (x, ux), (y, uy) in zip(va, vb, strict=True):
        if ux == 0 and uy == 0:
            if x != y:
                return None
            continue
        if min(ux, uy) == 0:
            return None
        worst = max(worst, (abs(x - y) - 1e-12 * max(1.0, abs(x))) / (ux + uy))
    return worst


def agree(a: str, b: str) -> bool:
    """True when two printed texts say the same: equal texts, or texts alike but for numbers
    printed with a half-width U (``mean ± U``, or interval ends followed by ``ends ± U``) whose
    intervals overlap: each such pair differs by at most the sum of the two U's, every other
    number is equal (a rerun of a chaotic or Monte Carlo estimate moves its last digits by
    about its standard error; its half-width may print at another decimal)."""
    m = agreement(a, b)
    return m is not None and m <= 1.0


def quantiles_text(q, se, unit: str = "", step: float | None = None) -> str:
    """A median and 95 % interval ``q`` = (2.5 %, 50 %, 97.5 % quantiles) of a Monte Carlo
    sample (a posterior's draws) printed with the Monte Carlo standard error ``se`` of each
    (a bootstrap's): "1.37 ± 0.04 m (95 % interval 1.3–1.6 m, ends ± 0.4 m)", the two parts of
    :func:`quantiles_parts`."""
    median, interval = quantiles_parts(q, se, unit, step)
    return f"{median} (95 % interval {interval})"


def quantiles_parts(q, se, unit: str = "", step: float | None = None) -> tuple[str, str]:
    """(median, interval) texts of :func:`quantiles_text`: the median as ``mean ± U``
    (:func:`with_uncertainty`), the ends at the decimal of the larger end's U, followed by it
    ("1.3–1.6 m, ends ± 0.4 m"). A quantile with zero error (every resample gives the same)
    prints as it is, without ±. ``step``: the resolution of a quantity that takes only
    multiples of it (1 for a count), below which no U is printed ("15 ± 1", not "15.0 ± 0.5")."""
    lo, med, hi = (float(v) for v in q)
    e_lo, e_med, e_hi = (max(float(v), step / COVERAGE if step else 0.0) for v in se)
    mid = _join(with_uncertainty(med, e_med) if e_med > 0 else f"{med:g}", unit)
    e = max(e_lo, e_hi)
    if e > 0:
        lo_t, hi_t, u_t = _ends(lo, hi, e)
        return mid, f"{lo_t}–{hi_t}{_unit(unit)}, ends ± {u_t}{_unit(unit)}"
    return mid, f"{lo:g}–{hi:g}{_unit(unit)}"


def ends_text(lo: float, hi: float, se: float | None, unit: str = "",
              sep: str = " to ") -> str | None:
    """A band's ends with their Monte Carlo error ``se`` (a bootstrap standard deviation), as
    every ± of the book: U = twice the error rounded up to one figure, the ends at its decimal,
    followed by it: "0.6 to 1.5 g (ends ± 0.3 g)". ``unit`` is appended as given (" m").
    None when the error is not a positive number (an end every draw gives alike, or a band
    without an error)."""
    if se is None or not (se > 0 and math.isfinite(se)):
        return None
    lo_t, hi_t, u_t = _ends(lo, hi, se)
    return f"{lo_t}{sep}{hi_t}{unit} (ends ± {u_t}{unit})"


def _ends(lo: float, hi: float, se: float) -> tuple[str, str, str]:
    """The texts of two ends and their U (:func:`half_width` of ``se``), at U's decimal."""
    u = half_width(se)
    d = max(0, -math.floor(math.log10(u)))
    return f"{lo:.{d}f}", f"{hi:.{d}f}", f"{u:.{d}f}"


def _unit(unit: str) -> str:
    """The unit as :func:`_join` appends it to a number."""
    return _join("", unit) if unit and unit != "1" else ""


class Estimate(float):
    """A numerical estimate with its standard error: the mean of ``n`` independent members
    (a float, so it still computes), ``se`` the standard error of that mean, ``members`` the
    members' values. It prints as :func:`with_uncertainty` does, and :meth:`interval` is the
    printed interval, which a verdict compares with the paper's."""

    def __new__(cls, mean: float, se: float, members=()):
        obj = super().__new__(cls, mean)
        obj.se = float(se)
        obj.members = tuple(float(v) for v in members)
        return obj

    @classmethod
    def of(cls, members) -> Estimate:
        """Mean and standard error (sample standard deviation / sqrt(n)) of ``members``."""
        v = [float(x) for x in members]
        if len(v) < 2:
            raise ValueError(f"members = {members!r}; an estimate needs at least 2")
        mean = math.fsum(v) / len(v)
        var = math.fsum((x - mean) ** 2 for x in v) / (len(v) - 1)
        return cls(mean, math.sqrt(var / len(v)), v)

    def __reduce__(self):
        return (Estimate, (float(self), self.se, self.members))

    @property
    def n(self) -> int:
        return len(self.members)

    @property
    def half_width(self) -> float:
        return half_width(self.se)

    def interval(self) -> tuple[float, float]:
        """(low, high) of the printed interval, from the printed (rounded) mean and U."""
        m, u = parse_uncertain(self.text) or (float(self), self.half_width)
        return m - u, m + u

    @property
    def text(self) -> str:
        return with_uncertainty(float(self), self.se)

    def __repr__(self) -> str:
        return self.text

    __str__ = __repr__

    def __format__(self, spec: str) -> str:  # no spec prints more than the supported digits
        return self.text
