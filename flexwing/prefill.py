"""Fill the study cache before the book's chapters run: ``make prefill``
(``python -m flexwing.prefill``).

Every expensive study the chapters and the claims read is a :func:`flexwing.base.cache.persistent`
computation, kept on disk and keyed by its arguments and the package's source. This module
computes them once, the sweeps each spread over all cores, so that the chapters (each in its own
kernel) only read. The arguments here are exactly those the chapters and ``data/claims.toml``
use, so the cache keys match; a study not listed is simply computed by the first chapter that
needs it. ``--list`` prints the studies without running them.

Studies of other modules join by declaring them: a module of ``flexwing/studies/`` with a list
``PREFILL = [(label, function, args[, sweeps]), ...]`` is picked up here (for instance the
coupled model's sweeps); ``sweeps=True marks a study that spreads its own flights
over all cores (it runs alone), the others run side by side, one per core; ``"long"`` marks a
study that runs for many seconds on one core, started first, beside the compilation.

The order: the models compile in this process while the long one-core studies (among them the
sympy hinge derivations that several chapters read) run beside it; then the sweeps; then the
other studies; last the claims registry is evaluated (it reads the studies; in two parts, one
per core), so that the seven chapters that show verdicts and the tests read one table instead
of each evaluating 250 rows, and beside it two summaries several chapters read (the coupled
claims under the load cases, where a base hinge folds), computed once instead of once per
chapter.
"""

from __future__ import annotations

import importlib
import os
import pkgutil
import resource
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed

from flexwing import models, studies
from flexwing.derive import panes
from flexwing.flight import dop853, release
from flexwing.paper import designs
from flexwing.registry import claims


def plan():
    """(label, function, args[, kind]) of every study to prefill. ``kind`` (default False):
    True marks a study that spreads its own flights over all cores, "long" one that runs for
    seconds on one core (started first); the others run side by side, one per core."""
    out = [(f"hinge equation {f}", panes.derive_hinge_equation, (f,), "long")  # sympy
           for f in designs.SPANWISE]
    out += [("design map", studies.paper.design_map, (), True)]
    out += [(f"spanwise sweep {f}", studies.paper.spanwise_sweep, (f,), True)
            for f in designs.SPANWISE]
    out += [(f"spanwise sweep {f} (derived-terms variant)", studies.paper.spanwise_sweep,
             (f, "derived"), True)
            for f in designs.SPANWISE]
    out += [("spanwise sweep flexible_base (centre-of-mass variant)",
             studies.paper.spanwise_sweep, ("flexible_base", "centre-of-mass"), True)]
    out += [(f"chordwise sweep {f}", studies.paper.chordwise_sweep, (f,), True)
            for f in designs.CHORDWISE]
    out += [("tip-flutter extension", studies.tunnel.flutter_extension, ()),
            ("sensitivity", studies.paper.sensitivity, (0.2,)),
            ("coefficient forms", studies.paper.coefficient_form_comparison, ()),
            ("control long fall", studies.paper.long_flight, ()),
            ("control terminal state", studies.paper.terminal_state, ())]
    return out + declared()


def declared():
    """The ``PREFILL`` lists of the modules of :mod:`flexwing.studies`, alphabetically."""
    out = []
    for info in sorted(pkgutil.iter_modules(studies.__path__), key=lambda m: m.name):
        mod = importlib.import_module(f"flexwing.studies.{info.name}")
        out += list(getattr(mod, "PREFILL", []))
    return out


def _fold_summary():
    """The buckling finding's summary (front page, scaling chapter); the presentation layer is
    imported here, in the worker, not in the process that compiles the models."""
    from flexwing.present import book

    return book.fold_summary()


def _registry(part):
    t0, c0 = time.perf_counter(), time.process_time()
    claims._evaluated_part(part)
    return (f"claims registry evaluated, part {part + 1} of {claims.PARTS}",
            time.perf_counter() - t0, time.process_time() - c0)


def _kind(task):
    """True (a sweep over all cores), "long" (long, on one core) or False."""
    return task[3] if len(task) > 3 else False


def _run(task):
    label, fn, args = task[:3]
    t0, c0 = time.perf_counter(), time.process_time()
    fn(*args)
    return label, time.perf_counter() - t0, time.process_time() - c0


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    tasks = plan()
    if "--list" in argv:
        for task in tasks:
            print(f"{task[0]}: {task[1].__module__}.{task[1].__name__}{task[2]!r}")
        return 0
    t_all = time.perf_counter()
    workers = os.cpu_count() or 1
    with ProcessPoolExecutor(max_workers=workers) as pool:
        # 1. the models and their integrators compile here (numba's disk cache; compiling
        #    them in two processes at once was slower, each compiling the shared functions
        #    again) while the long one-core studies run beside them
        long = [pool.submit(_run, t) for t in tasks if _kind(t) == "long"]
        models.warm_up()
        dop853.warm_up([m.module for m in models.FLIGHT.values()])  # and their integrators
        t = time.perf_counter() - t_all
        release.release_height()
        print(f"prefill: compiled models ready in {t:.2f} s", flush=True)
        # 2. the sweeps, each over all cores
        for task in [t for t in tasks if _kind(t) is True]:
            print("prefill: {}: {:.2f} s ({:.2f} s CPU here)".format(*_run(task)), flush=True)
        # 3. the other studies side by side, one per core, and last the registry, which
        #    reads them (a study still being computed by the other core is waited for, on
        #    the cache's lock, not computed twice)
        rest = long + [pool.submit(_run, t) for t in tasks if not _kind(t)]
        rest += [pool.submit(_registry, k) for k in range(claims.PARTS)]  # side by side
        rest += [pool.submit(_run, ("coupled claims under the load cases",
                                    claims.load_sensitivity, ())),
                 pool.submit(_run, ("where a base hinge folds", _fold_summary, ()))]
        for fut in as_completed(rest):
            print("prefill: {}: {:.2f} s ({:.2f} s CPU)".format(*fut.result()), flush=True)

    cpu = sum(resource.getrusage(who).ru_utime + resource.getrusage(who).ru_stime
              for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
    print(f"prefill: study cache filled in {time.perf_counter() - t_all:.1f} s "
          f"({cpu:.1f} s CPU in all, load average {os.getloadavg()[0]:.1f})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
