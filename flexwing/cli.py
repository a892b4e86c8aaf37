"""Command line: ``flexwing`` (or ``python -m flexwing``).

Commands::

    flexwing simulate FAMILY [RATIO] [--height H] [--out DIR]   one flight: CSV, JSON, PNG
    flexwing sweep FAMILY [--n N] [--lo LO] [--out FILE.csv]     a family over its ratio
    flexwing claims [--verdict V] [--csv FILE]                    the claims scorecard
    flexwing --version

Every user mistake gets one line on stderr saying what was wrong and what is allowed, never a
traceback: bad arguments (an unknown family or verdict, a ratio outside (0, 1], an output
path that is an existing file or directory of the wrong kind) are refused *before any work*
with exit status 2. A flight that fails (the hinge folds, ...) says what happened physically
and exits with 1; so does ``claims`` when a claim fails to evaluate. Output folders that do not
exist are created. Anything that takes more than about a second shows its progress on stderr.

Outputs carry their units and provenance: each CSV starts with ``#`` comment lines (flexwing
version, design, parameters, the unit of every column; read it with
``pandas.read_csv(path, comment="#")``), and ``simulate`` writes a JSON sidecar with the same
metadata and an annotated PNG (design, range, terminal beta, V, Omega, landing point).
Set ``FLEXWING_DEBUG=1`` to see the traceback of an internal error.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from pathlib import Path

from flexwing import __version__
from flexwing.base import formatting

EXAMPLES = """\
examples:
  flexwing simulate control                       the control wing from the inferred height
  flexwing simulate flexible_tips 0.5 --out out/  tips flexible over half the span
  flexwing simulate thick_edges 0.3 --height 2    a chordwise design released from 2 m
  flexwing sweep flexible_base --n 10 --out sweeps/base.csv
  flexwing claims --verdict differs               the claims flexwing does not reproduce
  flexwing claims --csv scorecard.csv

families: control, flexible_tips, flexible_base (RATIO = L_r/L), thick_edges, thick_middle
(RATIO = W_r/W); RATIO is in (0, 1], 1 being the control wing.
exit status: 0 success, 1 a flight or a claim failed, 2 bad arguments, 130 interrupted.
"""

#: Units of the columns a flight's CSV can hold.
UNITS = {"t": "s", "x": "m", "z": "m", "vx": "m/s", "vz": "m/s", "theta": "rad",
         "thetadot": "rad/s", "gamma": "rad", "gammadot": "rad/s", "alpha": "rad",
         "speed": "m/s", "ax": "m/s^2", "az": "m/s^2", "acceleration": "m/s^2",
         "family": "", "ratio": "1", "I_star": "1", "Cy": "1", "status": "", "range": "m",
         "duration": "s", "beta": "deg", "V": "m/s", "Omega": "rad/s", "Omega_peak": "rad/s",
         "deflection": "deg", "deflection_amplitude": "deg", "transient": "s",
         "terminal_status": "", "beta_flight": "deg", "V_flight": "m/s",
         "Omega_flight": "rad/s"}


class UsageError(ValueError):
    """A mistake in the command line (exit status 2)."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line and the allowed values, exit 2 (no usage dump)
        self.exit(2, f"{self.prog}: error: {message}\n(see {self.prog} --help)\n")


def _ratio(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"RATIO = {text!r} is not a number; the allowed range "
                                         "is (0, 1]") from None
    if not (math.isfinite(v) and 0 < v <= 1):
        raise argparse.ArgumentTypeError(f"ratio = {text} is outside the allowed range (0, 1]")
    return v


def _positive_float(name):
    def parse(text):
        try:
            v = float(text)
        except ValueError:
            v = math.nan
        if not (math.isfinite(v) and v > 0):
            raise argparse.ArgumentTypeError(f"{name} = {text!r} is outside the allowed range "
                                             "(0, inf)")
        return v
    return parse


def _positive_int(name):
    def parse(text):
        try:
            v = int(text)
        except ValueError:
            v = 0
        if v < 1:
            raise argparse.ArgumentTypeError(f"{name} = {text!r} is outside the allowed range: "
                                             "integers >= 1")
        return v
    return parse


def _parser() -> argparse.ArgumentParser:
    from flexwing.paper import designs
    from flexwing.registry.vocabulary import VERDICTS

    p = _Parser(prog="flexwing", formatter_class=argparse.RawDescriptionHelpFormatter,
                description="flexwing: fly the paper wings of Vincent, Zheng, Costello & Kanso, "
                "'Enhanced flight performance in non-uniformly flexible wings', and check the "
                "paper's claims.", epilog=EXAMPLES)
    p.add_argument("--version", action="version", version=f"flexwing {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND",
                           parser_class=_Parser)

    s = sub.add_parser("simulate", help="fly one design; write its flight as CSV, JSON and PNG",
                       description="Fly one design from the release height and write "
                       "FAMILY_RATIO.csv (the flight, units in its header), .json (provenance) "
                       "and .png (annotated trajectory) into --out.",
                       formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXAMPLES)
    s.add_argument("family", choices=designs.FAMILIES, metavar="FAMILY",
                   help=f"one of {', '.join(designs.FAMILIES)}")
    s.add_argument("ratio", nargs="?", type=_ratio, default=1.0,
                   help="L_r/L (spanwise) or W_r/W (chordwise), in (0, 1]; default 1")
    s.add_argument("--height", type=_positive_float("--height"), default=None,
                   help="release height H in m (default: inferred from the paper, ~1 m)")
    s.add_argument("--out", type=Path, default=Path("."),
                   help="output folder, created if missing (default .)")

    w = sub.add_parser("sweep", help="fly a family over its ratio; write a CSV",
                       description="Fly FAMILY at N ratios from LO to 1 and write one row per "
                       "design (range from H; terminal beta, V, Omega from a long fall).",
                       formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXAMPLES)
    w.add_argument("family", choices=designs.FAMILIES[1:], metavar="FAMILY",
                   help=f"one of {', '.join(designs.FAMILIES[1:])}")
    w.add_argument("--n", type=_positive_int("--n"), default=20,
                   help="number of ratios (default 20)")
    w.add_argument("--lo", type=_ratio, default=0.05, help="smallest ratio (default 0.05)")
    w.add_argument("--processes", type=_positive_int("--processes"), default=None,
                   help="worker processes (default: all cores)")
    w.add_argument("--out", type=Path, default=None,
                   help="CSV file, its folder created if missing (default FAMILY.csv)")

    c = sub.add_parser("claims", help="print the claims scorecard",
                       description="Evaluate every claim of the registry (data/claims.toml) and "
                       "print the scorecard; the first run takes about a minute (progress on "
                       "stderr), later runs use the disk cache.",
                       formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXAMPLES)
    c.add_argument("--verdict", default=None, choices=VERDICTS, metavar="VERDICT",
                   help=f"show only this verdict: one of {', '.join(VERDICTS)}")
    c.add_argument("--csv", type=Path, default=None, help="also write the scorecard as CSV")
    return p


# ----------------------------------------------------------------------- output paths
def _check_folder(path: Path, flag: str) -> Path:
    """An output folder: refused if it is an existing file; created if missing."""
    if path.exists() and not path.is_dir():
        raise UsageError(f"{flag} = {str(path)!r} is an existing file; the allowed value is a "
                         "folder (created if missing)")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"{flag} = {str(path)!r}: cannot create this folder ({exc.strerror})")\
            from None
    if not os.access(path, os.W_OK):
        raise UsageError(f"{flag} = {str(path)!r}: this folder is not writable")
    return path


def _check_file(path: Path, flag: str) -> Path:
    """An output file: refused if it is a folder; its folder is created if missing."""
    if path.is_dir():
        raise UsageError(f"{flag} = {str(path)!r} is a folder; the allowed value is a file "
                         "path (it is overwritten if it exists)")
    _check_folder(path.parent if str(path.parent) else Path("."), f"the folder of {flag}")
    return path


def _progress(label: str):
    """A progress printer for (done, total) on stderr."""
    start = time.monotonic()

    def show(done, total):
        el = time.monotonic() - start
        end = "\n" if done == total else ""
        print(f"\r{label}: {done}/{total} ({el:.0f} s)", end=end, file=sys.stderr, flush=True)
    return show


def _provenance(**items) -> dict:
    from flexwing.paper.constants import PAPER

    return {"flexwing": __version__, "command": "flexwing " + " ".join(sys.argv[1:]),
            **items, "paper_constants": _plain(PAPER)}


def _plain(obj):
    import dataclasses

    if dataclasses.is_dataclass(obj):
        return {f.name: _plain(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, tuple | list):
        return [_plain(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return str(obj)
    return obj


def _write_csv(df, path: Path, meta: dict):
    """The CSV with '#' header lines: provenance and the unit of every column."""
    lines = [f"# {k}: {json.dumps(v) if not isinstance(v, str) else v}"
             for k, v in meta.items() if k != "paper_constants"]
    lines.append("# units: " + ", ".join(f"{c} [{UNITS.get(c, '?') or '-'}]"
                                          for c in df.columns))
    lines.append("# read with pandas.read_csv(path, comment='#')")
    with open(path, "w", newline="") as fh:
        fh.write("\n".join(lines) + "\n")
        formatting.to_csv(df, fh)  # without floating-point noise


# ----------------------------------------------------------------------- commands
def _simulate(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    from flexwing.flight import simulate, sweeps
    from flexwing.paper import designs

    wing = designs.Wing(args.family, args.ratio)  # ValueError before any work
    out = _check_folder(args.out, "--out")
    print(f"flying {wing.name} ...", file=sys.stderr, flush=True)
    flight = simulate.fly(wing, H=args.height)
    term = sweeps._terminal_columns(wing, {})
    stem = f"{args.family}_{args.ratio:g}"
    csv, js, png = (out / f"{stem}{ext}" for ext in (".csv", ".json", ".png"))
    meta = _provenance(design=wing.name, family=wing.family, ratio=wing.ratio,
                       H_m=flight.H, model=flight.meta["model"],
                       parameters={k: v for k, v in flight.meta.items() if k != "model"},
                       range_m=flight.range, duration_s=flight.duration,
                       terminal={"beta_deg": term["beta"], "V_m_per_s": term["V"],
                                 "Omega_rad_per_s": term["Omega"],
                                 "from": f"a {sweeps.LONG_FALL:g} m fall, last 6 half-turns",
                                 "status": term["terminal_status"]})
    _write_csv(flight.df, csv, meta)
    js.write_text(json.dumps(_plain({**meta, "units": {c: UNITS.get(c, "")
                                                        for c in flight.df.columns}}),
                             indent=2) + "\n")
    _annotated_png(flight, term, png)
    print(f"{wing.name}: range {flight.range:.3f} m from H = {flight.H:.3f} m in "
          f"{flight.duration:.2f} s ({flight.meta['model']} model); terminal beta = "
          f"{term['beta']:.1f} deg, V = {term['V']:.2f} m/s, Omega = {term['Omega']:.1f} rad/s")
    print(f"wrote {csv}, {js} and {png}")
    return 0


def _annotated_png(flight, term, path: Path):
    import matplotlib.pyplot as plt

    fig = annotated_figure(flight, term)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def annotated_figure(flight, term):
    """The trajectory with its title (design, range, model), the terminal beta, V, Omega, the
    release and the landing point marked, and the flexwing version."""
    import matplotlib.pyplot as plt

    from flexwing.present import figures

    figures.apply_style()
    df = flight.df
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    ax.plot(df["x"], df["z"], lw=1.6, color="C0", label="path of the centre of mass")
    ax.axhline(-flight.H, color="0.5", lw=0.8, ls="--", label=f"ground, H = {flight.H:.3f} m")
    ax.plot([flight.range], [-flight.H], "o", color="C3", ms=7,
            label=f"landing, x = {flight.range:.3f} m at t = {flight.duration:.2f} s")
    ax.plot([0], [0], "k^", ms=6, label="release")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(f"{flight.wing.name}: range {flight.range:.3f} m "
                 f"({flight.meta['model']} model)", fontsize=11)

    def fmt(v, spec):
        return "n/a" if not math.isfinite(v) else format(v, spec)

    from flexwing.flight.sweeps import LONG_FALL

    text = (f"terminal (last 6 half-turns of a {LONG_FALL:g} m fall)\n"
            f"β = {fmt(term['beta'], '.1f')}°   V = {fmt(term['V'], '.2f')} m/s   "
            f"Ω = {fmt(term['Omega'], '.1f')} rad/s")
    ax.text(0.98, 0.97, text, transform=ax.transAxes, ha="right", va="top", fontsize=9,
            bbox={"boxstyle": "round", "fc": "white", "ec": "0.7"})
    ax.legend(loc="lower left", fontsize=8)
    fig.text(0.01, 0.005, f"flexwing {__version__}", fontsize=7, color="0.4")
    return fig


def _sweep(args) -> int:
    import numpy as np

    from flexwing.flight import sweeps

    if args.lo >= 1.0 and args.n > 1:
        raise UsageError(f"--lo = {args.lo:g} with --n = {args.n}: the allowed range of --lo "
                         "is (0, 1) when more than one ratio is asked for")
    out = _check_file(args.out or Path(f"{args.family}.csv"), "--out")
    ratios = np.linspace(args.lo, 1.0, args.n)
    df = sweeps.sweep(args.family, ratios, processes=args.processes,
                      progress=_progress(f"{args.family}: designs flown"))
    meta = _provenance(family=args.family, ratios=[float(r) for r in ratios],
                       H="inferred release height (flexwing.flight.release.release_height)",
                       terminal=f"beta, V, Omega from a {sweeps.LONG_FALL:g} m fall")
    _write_csv(df, out, meta)
    ok = (df["status"] == "ok").sum()
    print(f"wrote {out}: {len(df)} designs, {ok} flew to the ground")
    return 0


def _claims(args) -> int:
    import pandas as pd

    from flexwing.registry import claims

    if args.csv is not None:
        _check_file(args.csv, "--csv")
    every = claims.load()
    show = _progress("claims evaluated")
    parts = []
    for i, c in enumerate(every):
        parts.append(claims.evaluate([c]))
        show(i + 1, len(every))
    df = pd.concat(parts, ignore_index=True)
    counts = claims.scorecard_counts(df)
    df = df.assign(verdict=df.apply(claims.format_verdict, axis=1))
    shown = df if args.verdict is None else df[df["verdict"].str.startswith(args.verdict)]
    with pd.option_context("display.max_rows", None, "display.width", 160,
                           "display.max_colwidth", 48):
        if len(shown):
            print(shown[["id", "role", "paper", "unit", "flexwing", "verdict"]]
                  .to_string(index=False))
        else:
            print(f"no claim has the verdict {args.verdict!r}")
    print("\n" + ", ".join(f"{v}: {n}" for v, n in counts.items() if not isinstance(n, dict)))
    if args.csv:
        _write_csv(df, args.csv, _provenance(registry="data/claims.toml"))
        print(f"wrote {args.csv}")
    return 1 if counts["error"] else 0


def main(argv=None) -> int:
    from flexwing.base.errors import FlightError

    try:
        args = _parser().parse_args(argv)
    except SystemExit as exc:  # --help, --version and argparse's own errors
        return int(exc.code or 0)
    try:
        return {"simulate": _simulate, "sweep": _sweep, "claims": _claims}[args.command](args)
    except (ValueError, UsageError) as exc:
        print(f"flexwing {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except FlightError as exc:
        print(f"flexwing {args.command}: the flight failed: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"\nflexwing {args.command}: interrupted", file=sys.stderr)
        return 130
    except OSError as exc:
        print(f"flexwing {args.command}: error: {exc.strerror or exc}"
              f"{f' ({exc.filename})' if exc.filename else ''}", file=sys.stderr)
        return 1
    except Exception as exc:  # no traceback reaches the user
        if os.environ.get("FLEXWING_DEBUG"):
            raise
        print(f"flexwing {args.command}: internal error: {type(exc).__name__}: {exc} (set "
              "FLEXWING_DEBUG=1 for the traceback, and please report it)", file=sys.stderr)
        return 3


if __name__ == "__main__":
    sys.exit(main())
