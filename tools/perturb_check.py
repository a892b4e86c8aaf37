"""The perturbation test (``make perturb``): no printed digit or verdict may move when the
numerics move in their last bits.

For each perturbation of :mod:`flexwing.base.perturb` (``FLEXWING_PERTURB`` = state, rtol, lsoda)
this script, in a process of its own with that variable set (so the study cache keeps the
perturbed results in their own folder):

1. fills the study cache (``python -m flexwing.prefill``, both cores) and writes the scorecard
   as ``make scorecard`` would, to a file of its own;
2. with ``--book`` (the default), executes the book's chapters (as ``make execute`` does, one
   kernel per core) and collects every number the pages print through glue: each
   ``{glue:text}`name:spec``` formatted by the build's own formatter
   (``book/_ext/glue_numbers.py``) with the spec the page uses, and each glued Markdown or LaTeX
   text. Glued figures are not compared.

It compares them with the unperturbed run (the committed ``data/scorecard.csv``, and the
chapters' executions in the book's execution cache, ``make book`` first) and fails when any
text differs, except that two ``mean ± U`` texts agree while their intervals overlap
(:func:`flexwing.base.formatting.agree`): that is what the ± prints.

Usage: python tools/perturb_check.py [--modes state,rtol,lsoda] [--no-book]
       python tools/perturb_check.py --collect OUT.json   (internal: glue of this process's run)
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
sys.path[:0] = [str(ROOT / "tools"), str(BOOK / "_ext")]

ROLE = re.compile(r"\{glue(?::text)?\}`(?P<name>[A-Za-z0-9_.\-]+)(?::(?P<spec>[^`]*))?`")


def chapters() -> list[str]:
    """The chapters ``make book`` executes (the Makefile's CHAPTERS)."""
    text = (ROOT / "Makefile").read_text()
    return re.search(r"^CHAPTERS := (.*)$", text, re.M).group(1).split()


def glue_outputs(nb) -> dict:
    """{name: {mime: data}} of the glue outputs of an executed notebook."""
    out = {}
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            meta = o.get("metadata", {}).get("scrapbook")
            if meta and "name" in meta:
                # myst-nb stores each glued value under its scrapbook prefix
                # ("application/papermill.record/text/plain")
                prefix = meta.get("mime_prefix", "")
                data = {k.removeprefix(prefix): v for k, v in o.get("data", {}).items()}
                out[meta["name"]] = {k: v for k, v in data.items()
                                     if k in ("text/plain", "text/markdown", "text/latex")}
    return out


def printed(chapter: str, glued: dict) -> dict:
    """{key: text} of what the page prints from ``glued``: each text role with its spec, and
    each glued Markdown/LaTeX text."""
    from glue_numbers import format_plain_text

    src = (BOOK / f"{chapter}.md").read_text("utf8")
    out = {}
    for m in ROLE.finditer(src):
        name, spec = m["name"], m["spec"] or ""
        data = glued.get(name)
        if data is None or "text/plain" not in data:
            continue
        try:
            out[f"{name}:{spec}"] = format_plain_text(data["text/plain"], spec)
        except (TypeError, ValueError) as exc:
            out[f"{name}:{spec}"] = f"unformattable ({exc})"
    for name, data in glued.items():
        for mime in ("text/markdown", "text/latex"):
            if mime in data:
                out[f"{name} [{mime}]"] = data[mime]
    return out


def collect(path: str, names: list[str]) -> None:
    """Execute the chapters in this process's environment; write what their pages print."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor, as_completed

    import execute_book

    os.environ.setdefault("FLEXWING_BOOK_BUILD", "1")
    todo = [str(BOOK / f"{c}.md") for c in names if _is_notebook(c)]
    result = {}
    with ProcessPoolExecutor(max_workers=os.cpu_count() or 1,
                             initializer=execute_book._worker_init,
                             mp_context=mp.get_context("spawn")) as pool:
        for fut in as_completed([pool.submit(execute_book.execute, p) for p in todo]):
            p, nb, seconds, err = fut.result()
            if err:
                raise SystemExit(f"perturb: {Path(p).stem} failed\n{err}")
            result[Path(p).stem] = printed(Path(p).stem, glue_outputs(nb))
            print(f"perturb: executed {Path(p).stem} in {seconds:.1f} s", flush=True)
    Path(path).write_text(json.dumps(result, indent=1, sort_keys=True))


def _is_notebook(chapter: str) -> bool:
    from myst_nb.core.read import is_myst_markdown_notebook

    return is_myst_markdown_notebook((BOOK / f"{chapter}.md").read_text("utf8"))


def reference_book(names: list[str]) -> dict | None:
    """What the pages print in the unperturbed run, from the book's execution cache (None for
    a chapter without a cached execution of its current code)."""
    import execute_book
    from jupyter_cache import get_cache

    cache = get_cache(str(BOOK / "_build" / ".jupyter_cache"))
    out = {}
    for c in names:
        if not _is_notebook(c):
            continue
        try:
            rec = cache.match_cache_notebook(execute_book.read(BOOK / f"{c}.md"))
        except KeyError:
            return None
        nb = cache.get_cache_bundle(rec.pk).nb
        out[c] = printed(c, glue_outputs(nb))
    return out


#: (margin, where, reference, perturbed) of every uncertain text that moved yet agreed
#: (flexwing.base.formatting.agreement: 1 would be a failure); the closest are printed.
CLOSE: list[tuple[float, str, str, str]] = []


def agree(where: str, a: str, b: str) -> bool:
    from flexwing.base.formatting import agreement

    m = agreement(a, b)
    if m is not None and m <= 1 and str(a) != str(b):
        CLOSE.append((m, where, str(a), str(b)))
    return m is not None and m <= 1


def compare_scorecard(ref: Path, new: Path, mode: str = "") -> list[str]:
    import pandas as pd

    a = pd.read_csv(ref, dtype=str, keep_default_na=False).set_index("id")
    b = pd.read_csv(new, dtype=str, keep_default_na=False).set_index("id")
    bad = [f"row {i}: missing" for i in a.index.symmetric_difference(b.index)]
    for i in a.index.intersection(b.index):
        for col in ("flexwing", "verdict", "verdict at half", "verdict at double", "pi95 low",
                    "pi95 high", "verdict 95%"):
            if not agree(f"{mode}: {i} {col}", a.loc[i, col], b.loc[i, col]):
                bad.append(f"{i} {col}: {a.loc[i, col]!r} -> {b.loc[i, col]!r}")
    return bad


def compare_book(ref: dict, new: dict, mode: str = "") -> list[str]:
    bad = []
    for c, items in ref.items():
        got = new.get(c, {})
        for k, v in items.items():
            if k not in got:
                bad.append(f"{c}: {k} missing")
            elif not agree(f"{mode}: {c}: {k}", v, got[k]):
                bad.append(f"{c}: {k}: {v!r} -> {got[k]!r}")
    return bad


def run_mode(mode: str, book: bool, names: list[str], tmp: Path) -> tuple[Path, Path | None]:
    env = dict(os.environ, FLEXWING_PERTURB=mode, MPLBACKEND="Agg")
    py = sys.executable
    t0 = time.perf_counter()
    subprocess.run([py, "-m", "flexwing.prefill"], cwd=ROOT, env=env, check=True,
                   stdout=subprocess.DEVNULL)
    csv = tmp / f"scorecard-{mode}.csv"
    subprocess.run([py, "-m", "flexwing.registry.claims", str(csv)], cwd=ROOT, env=env,
                   check=True, stdout=subprocess.DEVNULL)
    print(f"perturb: {mode}: registry in {time.perf_counter() - t0:.1f} s", flush=True)
    glued = None
    if book:
        glued = tmp / f"book-{mode}.json"
        env.pop("MPLBACKEND")
        subprocess.run([py, __file__, "--collect", str(glued), *names], cwd=ROOT, env=env,
                       check=True, stdout=subprocess.DEVNULL)
        print(f"perturb: {mode}: registry and book in {time.perf_counter() - t0:.1f} s",
              flush=True)
    return csv, glued


def main(argv) -> int:
    if argv[:1] == ["--collect"]:
        collect(argv[1], argv[2:])
        return 0
    from flexwing.base import perturb

    modes = list(perturb.MODES)
    if "--modes" in argv:
        modes = argv[argv.index("--modes") + 1].split(",")
    book = "--no-book" not in argv
    names = chapters()
    ref_book = reference_book(names) if book else None
    if book and ref_book is None:
        print("perturb: the book's execution cache is not current; run `make book` first")
        return 2
    failures = {}
    with tempfile.TemporaryDirectory() as d:
        for mode in modes:
            csv, glued = run_mode(mode, book, names, Path(d))
            bad = compare_scorecard(ROOT / "data" / "scorecard.csv", csv, mode)
            if glued is not None:
                bad += compare_book(ref_book, json.loads(glued.read_text()), mode)
            failures[mode] = bad
    n_book = sum(len(v) for v in (ref_book or {}).values())
    if book and n_book == 0:
        print("perturb: no printed book value was found in the execution cache (glue outputs "
              "not recognised); the book comparison would compare nothing")
        return 2
    for mode, bad in failures.items():
        print(f"perturb: FLEXWING_PERTURB={mode}: "
              + ("every printed number and verdict unchanged" if not bad else
                 f"{len(bad)} printed numbers or verdicts moved:"))
        for line in bad:
            print("    " + line)
    if CLOSE:
        print(f"perturb: {len(CLOSE)} uncertain values moved within their ± (|change| / sum "
              "of the two U's; 1 would fail); the closest:")
        for m, where, a, b in sorted(CLOSE, reverse=True)[:8]:
            print(f"    {m:.2f}  {where}: {a!r} -> {b!r}")
    print(f"perturb: compared the scorecard ({len(modes)} perturbations)"
          + (f" and {n_book} printed book values" if book else ""))
    return 1 if any(failures.values()) else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
