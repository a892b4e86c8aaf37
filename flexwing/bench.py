"""Benchmarks: ``make bench`` (``python -m flexwing.bench``).

Every figure is measured twice in the same run: on the compiled path (the default) and on the
pure-Python baseline, the same source run as plain Python (``FLEXWING_COMPILED=0``, see
:mod:`flexwing.base.compiled`). Timings are wall-clock; single flights are the best of several
repeats, sweeps run once each, over all cores (a process pool, as the book's studies do). On a
machine shared with other work the figures vary; the speed-up is the ratio of two figures taken
minutes apart. Each flight runs at the book's accuracy (``integration.RTOL``); the bench prints how
far its range is from a flight ten thousand times tighter.

Output: a table on stdout and ``book/_build/bench.json``, a list of
``{"name", "seconds", "baseline_seconds", "cpu_seconds", "baseline_cpu_seconds",
"target_seconds", "target_speedup", "note"}``: wall-clock seconds, and the CPU seconds of this
process and its worker processes (``baseline_*`` is null where no pure-Python form exists, as
for the compile time).
``--quick`` skips the baselines of the sweeps and the design map.
"""

from __future__ import annotations

import contextlib
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from flexwing import models, studies
from flexwing.base import errors
from flexwing.flight import integration, release, simulate, sweeps
from flexwing.paper import designs

OUT = Path(__file__).resolve().parent.parent / "book" / "_build" / "bench.json"
#: (seconds, speed-up over the reference form) each timing is held to, on 2 cores
TARGETS = {"control flight": (3e-3, 3), "flexible flight": (50e-3, 10),
           "spanwise sweep": (2.0, 10), "design map": (5.0, 10)}


def cpu_now() -> float:
    """CPU seconds used so far by this process and its finished children (pool workers)."""
    import resource

    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(
        resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime


def best_of(fn, repeat: int = 7) -> tuple[float, float]:
    """(wall, cpu) seconds of the fastest of ``repeat`` runs."""
    best = (float("inf"), float("inf"))
    for _ in range(repeat):
        c0, t0 = cpu_now(), time.perf_counter()
        fn()
        best = min(best, (time.perf_counter() - t0, cpu_now() - c0))
    return best


def once(fn) -> tuple[float, float]:
    return best_of(fn, 1)


@contextlib.contextmanager
def reference_path():
    """Run the enclosed code (and the worker processes it starts) on the pure-Python form."""
    old = os.environ.get("FLEXWING_COMPILED")
    os.environ["FLEXWING_COMPILED"] = "0"
    try:
        yield
    finally:
        if old is None:
            del os.environ["FLEXWING_COMPILED"]
        else:
            os.environ["FLEXWING_COMPILED"] = old


def cold_compile_seconds() -> tuple[float, float]:
    """(cold, cached): seconds to compile every model's rhs in a fresh process with an empty
    numba cache, and to load them from the disk cache in another fresh process."""
    code = "from flexwing import models; print(models.warm_up())"
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, NUMBA_CACHE_DIR=tmp)
        cold = float(subprocess.run([sys.executable, "-c", code], env=env, check=True,
                                    capture_output=True, text=True).stdout.split()[-1])
        cached = float(subprocess.run([sys.executable, "-c", code], env=env, check=True,
                                      capture_output=True, text=True).stdout.split()[-1])
    return cold, cached


def accuracy_mm(wing, H, **kw) -> float:
    """|range at the book's tolerance - range at 1e-4 of it| (mm)."""
    a = simulate.fly(wing, H=H, **kw).range
    b = simulate.fly(wing, H=H, rtol=integration.RTOL * 1e-4, **kw).range
    return abs(a - b) * 1e3


def slowest(family: str, H: float) -> float:
    """The ratio of ``family`` on the book's spanwise grid whose flight takes longest."""
    times = {}
    for r in studies.paper.SPANWISE_GRID:
        if r >= 1.0:
            continue
        w = designs.Wing(family, r)
        try:
            times[r] = once(lambda w=w: simulate.fly(w, H=H))[1]
        except errors.FlightError:  # a folding hinge ends early: not the worst case
            continue
    return max(times, key=times.get)


def spanwise_tasks():
    return [("flight", f, r, {}) for f in designs.SPANWISE for r in studies.paper.SPANWISE_GRID]


def chordwise_tasks():
    grid = studies.paper.CHORDWISE_GRID
    return [("chordwise", f, r, {}) for f in designs.CHORDWISE for r in grid]


def map_tasks():
    return [("map", a, b, {}) for a in studies.paper.MAP_GRID for b in studies.paper.MAP_GRID]


def entry(name, measured, baseline, note=""):
    """One bench.json row from (wall, cpu) pairs (``baseline`` may be None)."""
    t = next((v for k, v in TARGETS.items() if name.startswith(k)), (None, None))
    return {"name": name, "seconds": measured[0], "baseline_seconds":
            baseline[0] if baseline else None, "cpu_seconds": measured[1],
            "baseline_cpu_seconds": baseline[1] if baseline else None,
            "target_seconds": t[0], "target_speedup": t[1], "note": note}


def report(rows) -> None:
    print(f"\n{'figure (wall clock; CPU seconds in brackets)':<56} {'compiled':>18} "
          f"{'baseline':>18} {'speed-up':>9}  target (wall)")
    for r in rows:
        s, b = r["seconds"], r["baseline_seconds"]
        sp = f"{b / s:8.1f}x" if b else "        -"
        tgt = ""
        if r["target_seconds"]:
            ok = s <= r["target_seconds"] and (not b or b / s >= r["target_speedup"])
            tgt = (f"<= {_fmt(r['target_seconds'])}, >= {r['target_speedup']}x: "
                   + ("met" if ok else "NOT met"))
        cs = f"{_fmt(s)} ({_fmt(r['cpu_seconds'])})"
        cb = f"{_fmt(b)} ({_fmt(r['baseline_cpu_seconds'])})" if b else "-"
        print(f"{r['name']:<56} {cs:>18} {cb:>18} {sp}  {tgt}")


def _fmt(s):
    return f"{s * 1e3:.1f} ms" if s < 1 else f"{s:.2f} s"


def calibration_rows() -> list:
    """The calibration (studies.calibration), its bands and the added-mass refit from an empty
    study cache, as ``make prefill`` computes them: the forward flight, the two calibrations,
    the flown posterior draws, the band sweeps, the rows' own flights under the
    draws (studies.draw_flights) and the refit's test flights, with flights per second, the
    chains' length and their effective samples."""
    import numpy as np

    from flexwing.registry import checks
    from flexwing.studies import added_mass, bands, draw_flights
    from flexwing.studies import calibration as cal

    u0 = np.zeros(len(cal.PARAMETERS))
    t = best_of(lambda: cal._forward_u(u0), 9)
    rows = [entry(f"calibration forward flight (rigid, {cal.FALL:g} m fall)", t, None,
                  note=f"{1 / t[0]:.0f} flights per second on one core")]
    print(f"calibration forward flight: {_fmt(t[0])}", flush=True)
    studies_ = (cal.calibrate, cal.predictive, cal.variants, bands.flights,
                bands.table1_flights, draw_flights.flights)
    old = os.environ.get("FLEXWING_CACHE")
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["FLEXWING_CACHE"] = tmp
        try:
            for fn in studies_:
                fn.cache_clear()
            tc = once(cal.calibrate)
            tr = once(added_mass.refit)
            res, refit = cal.calibrate(), added_mass.refit()
            tp = once(cal.predictive)
            tv = once(cal.variants)
            tb = {k: once(lambda k=k: bands.flights(k)) for k in ("spanwise", "chordwise")}
            nb = {k: len(bands.flights(k)) for k in tb}
            t1 = once(bands.table1_flights)
            n1 = len(bands.table1_flights())
            td = once(draw_flights.flights)
            dfl = draw_flights.flights()
            tf = once(added_mass.refit_flights)
            n_rf = len(added_mass.refit_flights())
            checks._draw_tables.cache_clear()
            tt = once(lambda: [checks.band_95(r) for r in checks.DRAW_MEASURES])
        finally:
            if old is None:
                os.environ.pop("FLEXWING_CACHE", None)
            else:
                os.environ["FLEXWING_CACHE"] = old
            for fn in studies_:
                fn.cache_clear()

    def chain(r):
        s = r["summary"]
        return (f"{len(r['design']) + cal.N_DRAWS} flights, chain {cal.N_WALKERS} walkers x "
                f"{cal.N_STEPS} steps, tau {np.max(s['tau']):.0f} steps, effective samples "
                f">= {np.min(s['ess']):.0f}")

    rows.append(entry("calibration: design flights, chains, flown draws, all cores", tc, None,
                      note=chain(res)))
    rows.append(entry("added-mass refit: design flights, chains, flown draws, all cores", tr,
                      None, note=chain(refit)))
    rows.append(entry("calibration: predictive bands (rigid + tip wing per draw), all cores",
                      tp, None, note=f"{2 * cal.N_DRAWS} flights "
                                     f"({2 * cal.N_DRAWS / tp[0]:.1f} per second)"))
    rows.append(entry("calibration: likelihood variants (emulator chains)", tv, None,
                      note=f"{len(cal.VARIANTS)} chains"))
    for k, t_k in tb.items():
        fams, grid = bands._GRIDS[k]
        n_flown = nb[k] - (len(fams) - 1) * (nb[k] // (len(fams) * len(grid)))
        fig = "3(d)" if k == "spanwise" else "6(b, c)"
        note = (f"{n_flown} flights ({n_flown / t_k[0]:.0f} per second, "
                f"{n_flown / max(t_k[1], 1e-9):.0f} per CPU second)")
        rows.append(entry(f"calibration: {k} band sweeps (Fig. {fig}), all cores", t_k, None,
                          note=note))
    rows.append(entry("calibration: Table 1 spanwise long falls (every "
                      f"{bands.TABLE1_STRIDE}-th draw), all cores", t1, None,
                      note=f"{n1} flights ({n1 / max(t1[1], 1e-9):.1f} per CPU second)"))
    n_d = {"release": len(dfl["release"]), "mass": int(dfl["mass"]["flights"].sum()),
           "map": len(dfl["map"])}
    n_draws_map = dfl["map"]["draw"].nunique()
    rows.append(entry("calibration: rows' own flights (release, mass, design map), all cores",
                      td, None,
                      note=f"{sum(n_d.values())} flights ({sum(n_d.values()) / td[0]:.0f} per "
                           f"second, {sum(n_d.values()) / max(td[1], 1e-9):.0f} per CPU "
                           f"second): {n_d['release']} release falls, {n_d['mass']} in "
                           f"{len(dfl['mass'])} mass searches, {n_d['map']} map designs "
                           f"({n_draws_map} draws)"))
    n_flown = n_rf - n_rf // (len(added_mass.designs.CHORDWISE) * len(bands.CHORD_GRID))
    rows.append(entry("added-mass refit: out-of-sample chordwise flights, all cores", tf, None,
                      note=f"{n_flown} flights ({n_flown / max(tf[1], 1e-9):.0f} per CPU "
                           "second)"))
    rows.append(entry("calibration: measurement rows' bands from the draws' flights (no "
                      "flight)", tt, None,
                      note=f"{len(checks.DRAW_MEASURES)} measurement rows"))
    parts = (tc, tr, tp, tv, *tb.values(), t1, td, tf, tt)
    rows.append(entry("calibration, bands and refit together (cold book's added time)",
                      (sum(p[0] for p in parts), sum(p[1] for p in parts)), None,
                      note="budget of #24: <= 30 s on 2 cores"))
    for r in rows[1:]:
        print(f"{r['name']}: {_fmt(r['seconds'])} ({_fmt(r['cpu_seconds'])} CPU); {r['note']}",
              flush=True)
    return rows


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    quick = "--quick" in argv
    rows = []
    print(f"flexwing bench on {os.cpu_count()} cores; load average "
          f"{', '.join(f'{x:.1f}' for x in os.getloadavg())}", flush=True)
    cold, cached = cold_compile_seconds()
    rows.append(entry("cold first-call compile (all models)", (cold, cold), None,
                      note="fresh process, empty numba cache; baseline: none"))
    rows.append(entry("load compiled models from the disk cache", (cached, cached), None,
                      note="fresh process, numba cache filled"))
    models.warm_up()
    H = release.release_height()
    ctrl = designs.control()
    t = best_of(lambda: simulate.fly(ctrl, H=H), 15)
    with reference_path():
        b = best_of(lambda: simulate.fly(ctrl, H=H), 5)
    rows.append(entry("control flight (rigid)", t, b,
                      note=f"range within {accuracy_mm(ctrl, H):.1e} mm of rtol x 1e-4"))
    print(f"control flight: {_fmt(t[0])} (baseline {_fmt(b[0])})", flush=True)

    for fam in designs.SPANWISE:
        r = slowest(fam, H)
        w = designs.Wing(fam, r)
        t = best_of(lambda w=w: simulate.fly(w, H=H), 9)
        with reference_path():
            b = best_of(lambda w=w: simulate.fly(w, H=H), 3)
        rows.append(entry(f"flexible flight, slowest {fam} (L_r/L = {r:g})", t, b,
                          note=f"range within {accuracy_mm(w, H):.1e} mm of rtol x 1e-4"))
        print(f"{w.name}: {_fmt(t[0])} (baseline {_fmt(b[0])})", flush=True)

    if "coupled" in simulate.MODELS:
        for fam, r in (("flexible_tips", 0.5), ("flexible_base", 0.8)):
            w = designs.Wing(fam, r)
            t = best_of(lambda w=w: simulate.fly(w, H=H, model="coupled"), 5)
            dec = best_of(lambda w=w: simulate.fly(w, H=H, model="articulated"), 5)
            with reference_path():
                b = best_of(lambda w=w: simulate.fly(w, H=H, model="coupled"), 1)
            rows.append(entry(f"coupled flight, {fam} (L_r/L = {r:g})", t, b,
                              note=f"decoupled (paper's model) {_fmt(dec[0])}; coupled / "
                                   f"decoupled {t[0] / dec[0]:.2f} [target <= 2]"))
            print(f"coupled flight, {w.name}: {_fmt(t[0])} (baseline {_fmt(b[0])}; "
                  f"decoupled {_fmt(dec[0])})", flush=True)
    else:  # the hook: a coupled model is measured here once simulate.fly knows it
        print("coupled flight: model not in simulate.MODELS; skipped", flush=True)

    for name, tasks in (("spanwise sweep, 80 flights, all cores", spanwise_tasks()),
                        ("chordwise sweep, 40 wings x 2 flights, all cores", chordwise_tasks()),
                        ("design map, 225 designs, all cores", map_tasks())):
        # the fastest of a few runs, for both forms (timeit's rule): on a shared machine a
        # single run measures the neighbours as much as the code
        t = best_of(lambda tasks=tasks: sweeps.run_tasks(tasks), 3)
        b = None
        if not quick:
            with reference_path():
                b = best_of(lambda tasks=tasks: sweeps.run_tasks(tasks), 2)
        rows.append(entry(name, t, b))
        print(f"{name}: {_fmt(t[0])}" + (f" (baseline {_fmt(b[0])})" if b else ""), flush=True)

    rows += calibration_rows()

    report(rows)
    load = os.getloadavg()
    print(f"load average now {load[0]:.1f}: on a machine shared with other work the wall-clock "
          "figures include waiting for a core; the CPU seconds do not")
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(rows, indent=1))
    print(f"\nwrote {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
