"""The claims scorecard as a reader sees it: a summary by section and verdict, the full table
(claim in words, the paper's value, flexwing's value with its unit, a coloured verdict badge,
where the book explains it), and the same rows as CSV and JSON files to download.

Everything here presents :func:`flexwing.registry.claims.evaluate`; no verdict is made and
nothing is counted here (the counts are :func:`flexwing.registry.claims.counts_by_kind`). Only
rows whose role is ``claim`` carry a verdict of a claim; inputs, settings, definitions and
calibrated numbers are shown apart. Registries without a ``role``/``origin``/``kind`` column
(older schemas) are read as: role "input" where the verdict says so, else "claim"; origin
"paper"; kind "model".
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pandas as pd

from flexwing.base.formatting import clean_frame, ends_text, fmt
from flexwing.derive import panes
from flexwing.registry import claims as _claims
from flexwing.registry.claims import counts_by_kind, counts_by_root, section_words

BOOK = Path(__file__).resolve().parents[2] / "book"

CLAIM_VERDICTS = ("reproduced", "differs", "ambiguous reading", "not testable with this model",
                  "outside the model's validity", "needs data", "error")
OTHER_ROLES = ("input", "setting", "definition", "calibrated")
#: sphinx-design badge role for each verdict (and for the rows that are not claims).
BADGE = {"reproduced": "bdg-success", "differs": "bdg-danger", "needs data": "bdg-warning",
         "ambiguous reading": "bdg-warning", "not testable with this model": "bdg-secondary",
         "outside the model's validity": "bdg-secondary",
         "error": "bdg-dark", "input": "bdg-secondary", "setting": "bdg-secondary",
         "definition": "bdg-secondary", "calibrated": "bdg-info"}
#: The kinds of claim, in the order the summaries show them, and their names for readers.
KIND_WORDS = {"erratum": "errata in the paper's text",
              "judgement": "the paper's judgements against its own numbers",
              "model": "the paper's model and "
              "derivations", "measurement": "measurements against a model",
              "extension": "flexwing's extensions", "peer": "a published peer model"}

#: Where a claim is explained when no chapter table lists it: the chapter of its id's prefix.
PREFIX_DOC = {
    "design": "designs", "table1": "designs", "flight": "rigid", "model": "rigid",
    "scaling": "scaling", "s_span": "scaling", "s_chord": "scaling", "main": "scaling",
    "span": "spanwise", "chord": "chordwise", "s_stiff": "stiffness", "tunnel": "tunnel",
}


def _words(section: str) -> str:
    return section_words(section)


def top_section(where: str) -> str:
    """The part of the paper a written-out section belongs to ("Main text, Scaling
    analysis", "Supplement, Low-speed wind tunnel"): the first entry, up to a second comma."""
    first = where.split(";")[0].strip()
    bits = [b.strip() for b in first.split(",")]
    if bits[0] in ("Main text", "Supplement") and len(bits) > 1:
        return f"{bits[0]}, {bits[1]}"
    if bits[0].startswith(("Table 1", "Spanwise flexible", "Conclusion")):
        return "Main text, " + bits[0]
    return bits[0]


def normalise(score: pd.DataFrame) -> pd.DataFrame:
    """``score`` with the columns this module needs: role, origin, where (section written
    out), part (top section). Older registries lack role/origin; see the module docstring."""
    df = score.copy()
    if "role" not in df:
        df["role"] = ["input" if v == "input" else "claim" for v in df["verdict"]]
    if "origin" not in df:
        df["origin"] = "paper"
    if "kind" not in df:
        df["kind"] = "model"
    if "root" not in df:
        df["root"] = ""
    if "where" not in df:
        df["where"] = [_words(s) for s in df["section"]]
    df["part"] = [top_section(w) for w in df["where"]]
    return df


def summary(score: pd.DataFrame) -> pd.DataFrame:
    """Counts by part of the paper: claim verdicts, then the other roles apart."""
    full = normalise(score)
    df = full[full["origin"] == "paper"]
    rows = []
    first_seen = list(dict.fromkeys(df["part"]))
    order = sorted(first_seen, key=lambda p: (not p.startswith("Main"), first_seen.index(p)))
    for part in order + ["all"]:
        sub = df if part == "all" else df[df["part"] == part]
        rows.append(_count_row("**all sections**" if part == "all" else part, sub, df))
    beyond = full[full["origin"] != "paper"]
    if len(beyond):
        rows.append(_count_row("*beyond the paper: flexwing's extensions*", beyond, beyond))
    return pd.DataFrame(rows).fillna(0)


def _count_row(name: str, sub: pd.DataFrame, df: pd.DataFrame) -> dict:
    """One summary row: claim verdicts of ``sub``, then its other roles (columns present in
    ``df``)."""
    cl = sub[sub["role"] == "claim"]
    seen = set(df.loc[df["role"] == "claim", "verdict"])
    row = {"section of the paper": name}
    for v in CLAIM_VERDICTS:  # a verdict no claim of the table has gets no column
        if v in ("reproduced", "differs", "needs data") or v in seen:
            row[v] = int((cl["verdict"] == v).sum())
    for role in OTHER_ROLES:
        n = int((sub["role"] == role).sum())
        if n or (df["role"] == role).any():
            row[role] = n
    return row


def _num(x) -> str:
    """flexwing's value for a reader (the book's one formatter, 4 significant figures)."""
    if isinstance(x, str):
        return x
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"

    return fmt(x, sig=4, strip=True)


def shown_value(row):
    """flexwing's value of a scorecard row as the pages print it: rounded as the committed
    scorecard rounds it (:func:`flexwing.registry.claims.scorecard_value`, to a thousandth of
    the row's tolerance, three significant digits), so that no page prints a digit below the
    numerical noise that ``make perturb`` does not check (a range ratio equal to 1 to 1e-6 is
    printed 1, not 1.000001). A row the registry does not hold is printed as computed."""
    v = row["flexwing"]
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return None
    try:
        c = _claims.get(row["id"])
    except (KeyError, ValueError):
        return v
    text = _claims.scorecard_value(c, v)
    try:
        return float(text)
    except ValueError:  # an estimate printed with its uncertainty
        return text or None


def _unit(u: str) -> str:
    """A unit to append to a number ("m/s"); descriptive units ("max range / control range")
    are shown with the claim instead (``_compared``)."""
    return "" if u in ("1", "") or not _simple_unit(u) else f" {u}"


def _simple_unit(u: str) -> bool:
    return " " not in u.strip() and len(u) <= 10


def _compared(u: str) -> str:
    return "" if u in ("1", "") or _simple_unit(u) else f" *Compared*: {u}."


def formula_words(row) -> str | None:
    """For a formula check ("derived / printed"): what is compared, and at which state."""
    if row["unit"] != "derived / printed":
        return None
    comp = str(row.get("computed by", ""))
    if "panes." in comp:
        st = panes.REFERENCE_STATE
        at = (f" at θ = {st['theta']:g} rad, γ = {st['gamma']:g} rad, θ̇ = {st['thetadot']:g} "
              f"rad/s, L_r/L = {st['lambda']:g}")
    else:
        at = " in the paper's symbols"
    return f"flexwing's derivation over the printed expression{at}; 1 when they agree"


def explained_in() -> dict[str, str]:
    """claim id -> the label of the chapter table that lists it (parsed from the chapters'
    ``claims_table([...], ..., "tbl-...")`` calls)."""
    out = {}
    for src in (p.read_text() for p in sorted(BOOK.glob("*.md"))):
        for m in re.finditer(r"claims_table\(\s*(?:[\[(](?P<ids>[^\])]*)[\])]|(?P<var>\w+))\s*,"
                             r"(?P<rest>.*?)[\"'](?P<label>tbl-[a-z0-9-]+)[\"']\s*\)", src, re.S):
            ids = m.group("ids")
            if ids is None:  # ``ids = [...]`` assigned before the call
                assigned = re.findall(rf"{m.group('var')}\s*=\s*[\[(]([^\])]*)[\])]",
                                      src[:m.start()])
                ids = assigned[-1] if assigned else ""
            for cid in re.findall(r"[\"']([A-Za-z0-9_.]+)[\"']", ids):
                out.setdefault(cid, m.group("label"))
        # chapters that pick ids by prefix: ``c.id.startswith(("scaling.", ...))``
        for m in re.finditer(r"startswith\(\((?P<pre>[^)]*)\)\)(?P<rest>.*?)"
                             r"[\"'](?P<label>tbl-[a-z0-9-]+)[\"']\s*\)", src, re.S):
            for pre in re.findall(r"[\"']([A-Za-z0-9_.]+)[\"']", m.group("pre")):
                out.setdefault("prefix:" + pre, m.group("label"))
    return out


def link_for(cid: str, where: dict[str, str] | None = None) -> str:
    """A MyST link to where the book explains claim ``cid``."""
    where = explained_in() if where is None else where
    if cid in where:
        return f"{{numref}}`Table %s <{where[cid]}>`"
    for key, label in where.items():
        if key.startswith("prefix:") and cid.startswith(key[7:]):
            return f"{{numref}}`Table %s <{label}>`"
    return f"{{doc}}`{PREFIX_DOC.get(cid.split('.')[0], 'notes')}`"


#: Tolerances not worth a line under every claim: the default rule, a stated range, an equation.
_DEFAULT_TOLERANCES = ("half a unit of the last printed digit", "inside the stated range",
                       "relative 1e-09")


def _finite(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def badge(row) -> str:
    """The verdict as a coloured badge; a difference shows flexwing - paper in the row's unit,
    a ratio flexwing / paper, a sign or yes/no nothing more."""
    v = row["verdict"]
    text = v
    if v == "differs" and _finite(row.get("difference")):
        u = "°" if row["unit"] == "deg" else f" {_unit_of(row['unit'])}"
        text = f"differs {row['difference']:+.2g}{u}".rstrip()
    elif v == "differs" and _finite(row.get("factor")):
        text = f"differs ×{row['factor']:.3g}"
    return f"{{{BADGE.get(v, 'bdg-secondary')}}}`{text}`"


def _unit_of(u: str) -> str:
    m = re.search(r"\(([^()]*)\)\s*$", str(u))
    return m.group(1) if m else ("" if u == "1" else str(u))


def threshold_words(row) -> str:
    """The threshold a claim's verdict rests on, its source, and the verdict at half and double
    it (only the ones that differ from the verdict are named)."""
    t = str(row.get("threshold") or "")
    if not t:
        return ""
    src = str(row.get("threshold source") or "")
    who, _, why = src.partition(": ")
    out = f"threshold {t} ({'the paper' if who == 'paper' else 'flexwing'}: {why})"
    moves = [f"{k} → {row[f'verdict at {k}']}" for k in ("half", "double")
             if row.get(f"verdict at {k}") not in (None, row["verdict"])]
    out += "; " + ("; ".join(moves) if moves else "same verdict at half and double")
    return out


def _cell(text) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def table_markdown(score: pd.DataFrame, roles=("claim",), see: bool = True,
                   why: bool = False) -> str:
    """The scorecard rows of the given roles (all rows when ``roles`` is None) as a MyST table
    body: claim in words (with where the paper states it and its id; with ``why``, the row's
    note on what the comparison means), the paper's value, flexwing's value with unit, the
    verdict badge, and (``see``) where the book explains it."""
    df = normalise(score)
    if roles is not None:
        df = df[df["role"].isin(roles)]
    where = explained_in() if see else {}
    head = "| claim (where the paper states it) | paper | flexwing | verdict |"
    lines = [head + (" see |" if see else ""), "|---|---|---|---|" + ("---|" if see else "")]
    for _, row in df.iterrows():
        unit = _unit(row["unit"])
        fw = formula_words(row)
        if fw:
            paper = "printed form"
            flex = f"{_num(shown_value(row))} (ratio)"
            claim = f"{row['quote']}. *Checked*: {fw}."
        else:
            paper = f"{row['paper']}{unit}"
            v = shown_value(row)  # None for a missing value
            flex = "—" if v is None else f"{_num(v)}{unit}"
            claim = row["quote"] + _compared(row["unit"])
        origin = "" if row["origin"] == "paper" else f" (flexwing's {row['origin']})"
        if row["origin"] == "paper" and row.get("kind"):
            origin += f" [{row['kind']}]"
        if row["role"] != "claim" and roles != OTHER_ROLES:  # mixed tables name the role
            origin += f" (*{row['role']}*)"
        notes = [f"*{_cell(row['where'])}*"]
        tol = str(row.get("tolerance") or "")
        if tol and not tol.startswith(_DEFAULT_TOLERANCES):
            notes.append("tolerance " + _cell(tol))
        if row.get("tol_reason"):
            notes.append(_cell(row["tol_reason"]))
        for key in ("sensitivity", "posterior"):
            if row.get(key):
                notes.append(NOTE_LEADS[key] + _cell(row[key]))
        if row.get("readings"):
            notes.append("the text's readings: " + _cell(row["readings"]))
        if row["role"] == "claim" and row.get("threshold"):
            notes.append(_cell(threshold_words(row)))
        band = band_words(row)
        if band:
            notes.append(_cell(f"{band}: {row.get('verdict 95%') or ''}".rstrip(": ")))
        elif row.get("no band (why)"):
            notes.append("no calibrated band, " + _cell(row["no band (why)"]))
        if row.get("paper's model"):
            pm = {"misses": "the paper's own model misses it",
                  "matches": "the paper's own model matches it",
                  "not stated": "the paper does not say what its model gave"}[row["paper's model"]]
            q = row.get("paper's model quote")
            notes.append(pm + (f" ('{_cell(q)}')" if q else ""))
        if row.get("root"):
            notes.append(f"restates root discrepancy *{row['root']}*")
        ident = f"`{row['id']}`" if see else claim_link(row["id"])  # chapters link the row
        claim = f"{_cell(typeset_myst(claim))}{origin} <br>" + " · ".join(notes) + f" · {ident}"
        if why and row.get("note"):
            claim += f" <br>*Why*: {_cell(row['note'])}"
        line = f"| {claim} | {_cell(paper)} | {_cell(flex)} | {badge(row)} |"
        lines.append(line + (f" {link_for(row['id'], where)} |" if see else ""))
    return "\n".join(lines)


#: Column heads of the summary tables, short enough for the text column (soft hyphens let the
#: two longest words break: the front page's table of eight columns was 805 px in 784).
SHORT_HEADS = {"section of the paper": "section", "reproduced": "repro\u00adduced",
               "ambiguous reading": "ambi\u00adguous",
               "not testable with this model": "not testable",
               "outside the model's validity": "outside validity"}


def summary_markdown(score: pd.DataFrame) -> str:
    """:func:`summary` as a MyST table body narrow enough for the text column: the claim
    verdicts one column each, the other roles together in one column, "input / setting /
    definition / calibrated"."""
    s = summary(score)
    roles = [r for r in OTHER_ROLES if r in s.columns]
    verdicts = [c for c in s.columns if c not in roles]
    cols = [SHORT_HEADS.get(c, c) for c in verdicts]
    if roles:
        cols.append("other rows: " + " / ".join(roles))
    lines = ["| " + " | ".join(cols) + " |", "|---|" + "---:|" * (len(cols) - 1)]
    for _, r in s.iterrows():
        cells = [str(int(r[c])) if isinstance(r[c], (int, float)) else str(r[c]) for c in verdicts]
        if roles:
            cells.append(" / ".join(str(int(r[c])) for c in roles))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def kind_summary(score: pd.DataFrame) -> pd.DataFrame:
    """The claim verdicts by kind of claim (the paper's kinds, their total split into the
    checks of printed formulas and the results, then
    flexwing's extensions and the peer model), a root discrepancy counted once
    (:func:`flexwing.registry.claims.counts_by_kind`). Verdict columns that are zero in every
    row are left out."""

    c = counts_by_kind(normalise(score))
    order = [("erratum", "errata"), ("judgement", "the paper's judgements"),
             ("model", "the paper's model"), ("measurement", "measurements"),
             ("paper", "**the paper, all kinds**"),
             ("formula", "of which: formula checks"),
             ("results", "of which: results"),
             ("extension", "*flexwing's extensions*"), ("peer", "*peer model*")]
    rows = [{"kind": name, **c[k]} for k, name in order if c[k]["claims"]]
    df = pd.DataFrame(rows)
    keep = ["kind", "claims"] + [v for v in CLAIM_VERDICTS if v in df and df[v].any()]
    return df[keep]


def kind_summary_markdown(score: pd.DataFrame) -> str:
    """:func:`kind_summary` as a MyST table body."""
    s = kind_summary(score)
    cols = list(s.columns)
    lines = ["| " + " | ".join(cols) + " |", "|---|" + "---:|" * (len(cols) - 1)]
    for _, r in s.iterrows():
        lines.append("| " + " | ".join(str(v) for v in r) + " |")
    return "\n".join(lines)


def roots_markdown(score: pd.DataFrame, ids: bool = True) -> str:
    """The root discrepancies as a MyST table body: each with its lead row's verdict and the
    rows that restate it (counted once); with ``ids`` False, only how many rows (the front
    page's narrow table)."""

    last = "rows that restate it" if ids else "rows, counted once"
    lines = [f"| root discrepancy | kind | verdict | {last} |", "|---|---|---|---|"]
    for r in counts_by_root(normalise(score)):
        rows = ", ".join(f"`{i}`" for i in r["rows"]) if ids else str(len(r["rows"]))
        lines.append(f"| {_cell(r['title'])} (*{r['id']}*) | {r['kind']} | "
                     f"{r['verdict']} | {rows} |")
    return "\n".join(lines)


def roots_prose(score: pd.DataFrame) -> str:
    """Each root discrepancy once, as MyST paragraphs: its title, what it is (the registry's
    ``explain``), the lead row's verdict and the rows that restate it."""

    out = []
    for r in counts_by_root(normalise(score)):
        ids = ", ".join(f"`{i}`" for i in r["rows"][1:]) or "none"
        out.append(f"**{r['title']}** (*{r['id']}*). {r['explain']} *Counted once*, as "
                   f"`{r['lead']}` ({r['kind']}, {r['verdict']}); restated by {ids}.\n")
    return "\n".join(out)


def export(score: pd.DataFrame, folder: Path) -> tuple[Path, Path]:
    """Write the scorecard as ``scorecard.csv`` and ``scorecard.json`` in ``folder`` (every
    column of :func:`flexwing.registry.claims.evaluate`; numbers to 12 significant figures, without
    floating-point noise)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)

    df = clean_frame(normalise(score).drop(columns=["part"]))
    csv, js = folder / "scorecard.csv", folder / "scorecard.json"
    df.to_csv(csv, index=False)
    records = json.loads(df.to_json(orient="records"))
    js.write_text(json.dumps(records, indent=1, ensure_ascii=False) + "\n")
    return csv, js


# ------------------------------------------------------------------ the scorecard as a tool
#: The page that holds the interactive scorecard, and the anchor of each claim's row on it.
SCORECARD_PAGE = "scorecard.html"


def claim_anchor(cid: str) -> str:
    """The HTML id of claim ``cid``'s row on the scorecard page (``claim-design.mass``)."""
    return "claim-" + re.sub(r"[^A-Za-z0-9_.-]", "-", cid)


def claim_link(cid: str, text: str | None = None) -> str:
    """An inline HTML link to claim ``cid``'s row on the scorecard page, for chapter tables and
    prose (the scorecard scrolls to the row and marks it)."""
    import html

    label = html.escape(text if text is not None else cid)
    return (f'<a class="flexwing-claim-link" href="{SCORECARD_PAGE}#{claim_anchor(cid)}">'
            f"<code>{label}</code></a>")


def _symbol_pattern() -> re.Pattern:
    from flexwing.base.notation import SYMBOLS

    names = sorted((n for n in SYMBOLS if " " not in n and "^" not in n), key=len, reverse=True)
    alt = "|".join(re.escape(n) for n in names)
    return re.compile(rf"(?<![\w.])(?:{alt})(?:\s?/\s?(?:{alt}))*(?![\w.(])")


def _strong(token: str) -> bool:
    """A token worth typesetting: it holds a subscript, a Greek name or a hat (a lone "L" or
    "m" in running words stays a letter)."""
    from flexwing.base.notation import SYMBOLS

    return any("_" in p or SYMBOLS.get(p, p).startswith("\\") for p in re.split(r"\s?/\s?",
                                                                              token))


def typeset_myst(text: str) -> str:
    """``text`` for a MyST table cell with the paper's symbols written in ASCII (``beta``,
    ``rho_s``, ``L_r/L``) as ``$...$`` math in the book's notation, as :func:`typeset_html` does
    for the interactive table; literals (backticks) and math already there are left alone."""
    from flexwing.base.notation import SYMBOLS

    out = []
    for k, part in enumerate(re.split(r"(`[^`]*`|\$[^$]*\$)", str(text))):
        if k % 2:  # a literal or math
            out.append(part)
            continue
        pos = 0
        for m in _symbol_pattern().finditer(part):
            if not _strong(m.group()):
                continue
            tex = "/".join(SYMBOLS[q] for q in re.split(r"\s?/\s?", m.group()))
            out += [part[pos:m.start()], f"${tex}$"]
            pos = m.end()
        out.append(part[pos:])
    return "".join(out)


def typeset_html(text: str) -> str:
    """``text`` as HTML with the paper's symbols written in ASCII (``h_f``, ``rho_s``,
    ``L_r/L``, ``M_aero/M_inertia``) as inline math in the book's notation, and unit powers
    (``m^3``) and decimal powers (``10^0.7``) as superscripts. Everything else is escaped."""
    import html

    from flexwing.base.notation import SYMBOLS

    out, pos = [], 0
    for m in _symbol_pattern().finditer(text):
        if not _strong(m.group()):
            continue
        out.append(html.escape(text[pos:m.start()]))
        tex = "/".join(SYMBOLS[p] for p in re.split(r"\s?/\s?", m.group()))
        out.append(f'<span class="math notranslate nohighlight">\\({tex}\\)</span>')
        pos = m.end()
    out.append(html.escape(text[pos:]))
    return re.sub(r"\^(-?\d+(?:\.\d+)?)", r"<sup>\1</sup>", "".join(out))


def chapter_titles() -> dict[str, str]:
    """Book page name -> its title (the first ``# `` heading of ``book/NAME.md``)."""
    out = {}
    for p in sorted(BOOK.glob("*.md")):
        m = re.search(r"^# (.+)$", p.read_text(encoding="utf-8"), re.M)
        if m:
            out[p.stem] = m.group(1).strip()
    return out


def explained_at(cid: str, where: dict[str, str] | None = None,
                 docs: dict[str, str] | None = None) -> tuple[str, str]:
    """(page name, HTML anchor or "") of where the book explains claim ``cid``: the chapter
    whose claims table lists it, else the chapter of its id's prefix."""
    where = explained_in() if where is None else where
    label = where.get(cid)
    if label is None:
        label = next((lab for key, lab in where.items()
                      if key.startswith("prefix:") and cid.startswith(key[7:])), None)
    if label is not None:
        docs = label_docs() if docs is None else docs
        if label in docs:
            return docs[label], label
    return PREFIX_DOC.get(cid.split(".")[0], "notes"), ""


def label_docs() -> dict[str, str]:
    """Table label (``tbl-...``) -> the book page that defines it."""
    out = {}
    for p in sorted(BOOK.glob("*.md")):
        for lab in re.findall(r"[\"'](tbl-[a-z0-9-]+)[\"']\s*\)", p.read_text(encoding="utf-8")):
            out.setdefault(lab, p.stem)
    return out


def predictive_band_text(row_id: str, unit: str = "") -> str | None:
    """A measured number's 95 % predictive interval (``studies.calibration.MEASUREMENT_ROWS``)
    as printed (:func:`flexwing.base.formatting.ends_text`): its ends at the decimal of U, twice
    their Monte Carlo error (the bootstrap standard deviation over the flown draws,
    ``calibration.interval_error``) rounded up to one figure, followed by it: "0.6 to 1.5 g
    (ends ± 0.3 g)". The recorded ends (the scorecard's pi95 columns) keep only the digits twice
    the error supports; for ``s_span.a_approx_g`` (0.63 to 1.50 g, error 0.15 g) that is none,
    and "1 to 2" alone would read as an acceleration of 1 to 2 g. None for any other row."""
    from flexwing.studies import calibration as cal

    if row_id not in cal.MEASUREMENT_ROWS:
        return None
    lo, hi = cal.predictive_interval(row_id)
    return ends_text(lo, hi, cal.interval_error(row_id), unit)


def band_words(row) -> str:
    """The calibrated 95 % band of a measurement row in words ("" when it has none): the
    predictive interval of a measured number (:func:`predictive_band_text`), or the band over
    the posterior draws of the trend or comparison the row rests on (of its measure, for a
    sign claim)."""
    lo, hi = row.get("pi95 low"), row.get("pi95 high")
    if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in (lo, hi)):
        return ""
    text = predictive_band_text(str(row["id"]), _unit(row["unit"]))
    if text is not None:
        return f"calibrated 95 % band {text}"
    if _band_of_measure(row["id"]):
        m = row.get("measure")
        point = f", its value {_num(m)}" if isinstance(m, (int, float)) and math.isfinite(m) \
            else ""
        return f"calibrated 95 % band of its measure {_num(lo)} to {_num(hi)}{point}"
    return f"calibrated 95 % band {_num(lo)} to {_num(hi)}{_unit(row['unit'])}"


def _band_of_measure(row_id: str) -> bool:
    try:
        return _claims.get(row_id).predictive_claim is not None
    except ValueError:  # a row the tests make, not in the registry
        return False


#: How a claim cell introduces each kind of note: a verdict's dependence on another choice
#: (of the text's reading, the designs or the model), and the value under the calibrated
#: posterior (its quantiles: an uncertainty, not a choice).
NOTE_LEADS = {"sensitivity": "under another choice: ",
              "posterior": "under the calibrated posterior: "}


#: Columns of the evaluated registry shown inside the claim cell or not at all (the rest of
#: the registry's columns, whatever they are, become columns of the tool).
_FOLDED = {"id", "role", "origin", "section", "where", "quote", "paper", "unit", "flexwing",
           "verdict", "factor", "difference", "tolerance", "tol_reason", "sensitivity",
           "posterior", "audit",
           "computed by", "note", "part", "kind", "root", "measure", "compare", "threshold",
           "threshold source", "verdict at half", "verdict at double", "paper's model",
           "paper's model quote", "readings", "valid", "valid reason", "requires", "pi95 low",
           "pi95 high", "pi95 error", "pi95 unrounded"}

#: Verdict -> CSS class suffix of its badge (colours meeting WCAG AA in flexwing.css).
def _slug(v: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", str(v).lower()).strip("-")


def tool_frame(score: pd.DataFrame) -> pd.DataFrame:
    """The rows of the interactive scorecard: one per registry row, cells as HTML. Columns:
    id (the permalink), claim (quote with where the paper states it, tolerance and notes),
    chapter (where the book explains it), kind (the registry's kind where it has one, else the
    row's role), paper, flexwing (with its 95 % predictive interval where there is one),
    verdict, flexwing vs paper (the factor, or the difference for angles), the verdicts at half
    and double the threshold and the root discrepancy where the registry has them, then every
    further column of the evaluated registry that this function does not fold into the claim
    cell (threshold and its source, the text's readings, what the paper's own model gave,
    tolerance), as it is."""
    import html

    df = normalise(score)
    where, docs, titles = explained_in(), label_docs(), chapter_titles()
    rows = []
    for _, row in df.iterrows():
        cid = row["id"]
        doc, anchor = explained_at(cid, where, docs)
        href = f"{doc}.html" + (f"#{anchor}" if anchor else "")
        unit = _unit(row["unit"])
        fw = formula_words(row)
        if fw:
            paper, flex = "printed form", f"{_num(shown_value(row))} (ratio)"
            claim = f"{row['quote']}. Checked: {fw}."
        else:
            paper = f"{row['paper']}{unit}"
            v = shown_value(row)  # None for a missing value
            flex = "—" if v is None else f"{_num(v)}{unit}"
            claim = row["quote"] + ("" if _simple_unit(row["unit"]) or row["unit"] in ("1", "")
                                    else f". Compared: {row['unit']}.")
        notes = [html.escape(row["where"])]
        tol = str(row.get("tolerance") or "")
        if tol and not tol.startswith(_DEFAULT_TOLERANCES):
            notes.append("tolerance " + typeset_html(tol))
        for key, lead in (("tol_reason", ""), ("sensitivity", NOTE_LEADS["sensitivity"]),
                          ("posterior", NOTE_LEADS["posterior"]),
                          ("readings", "the text's readings: "), ("valid reason", "")):
            if row.get(key):
                notes.append(lead + typeset_html(str(row[key])))
        if row["role"] == "claim" and row.get("threshold"):
            notes.append(typeset_html(threshold_words(row)))
        said = row.get("paper's model")
        if said:
            pm = {"misses": "the paper's own model misses it",
                  "matches": "the paper's own model matches it",
                  "not stated": "the paper does not say what its model gave"
                  }.get(said, f"the paper's own model: {said}")
            q = row.get("paper's model quote")
            notes.append(html.escape(pm + (f" ('{q}')" if q else "")))
        if row["origin"] != "paper":
            notes.insert(0, f"flexwing's {html.escape(str(row['origin']))}")
        band = band_words(row)
        if band:
            said = str(row.get("verdict 95%") or "").replace(" at 95 %", "")
            flex += f" ({band}" + (f": {said}" if said else "") + ")"
        factor, diff = row.get("factor"), row.get("difference")
        ratio = ""
        if row["verdict"] == "differs":
            if isinstance(diff, float) and math.isfinite(diff):
                ratio = f"{diff:+.3g}{unit}"
            elif isinstance(factor, float) and math.isfinite(factor):
                ratio = f"×{factor:.3g}"
        out = {
            "id": f'<a class="flexwing-claim-id" href="#{claim_anchor(cid)}" '
                  f'title="link to this claim">'
                  + re.sub(r"([._])", r"\1<wbr>", html.escape(cid)) + "</a>",
            "claim": f'{typeset_html(claim)}<span class="flexwing-claim-where">'
                     f'{" · ".join(notes)} · <a href="{href}">explained</a></span>',
            "chapter": titles.get(doc, doc),
            "kind": str(row["kind"]) if "kind" in df and row.get("kind") else row["role"],
            "paper": typeset_html(paper),
            "flexwing": typeset_html(flex),
            "verdict": str(row["verdict"]),
            "flexwing vs paper": ratio,
        }
        for k in ("half", "double"):
            if f"verdict at {k}" in df:
                out[f"at {k} the threshold"] = str(row.get(f"verdict at {k}") or "")
        if "root" in df:
            out["root"] = html.escape(str(row.get("root") or ""))
        for col in df.columns:
            if col not in _FOLDED and col not in out:
                val = row[col]
                out[col] = "" if val is None or (isinstance(val, float) and math.isnan(val)) \
                    else typeset_html(_num(val) if isinstance(val, float) else str(val))
        rows.append(out)
    return pd.DataFrame(rows)


#: Columns the interactive scorecard shows (a column of the page's width at 1400 px holds
#: them); the others (the verdicts at half and double the threshold, the root discrepancy, the
#: verdict on the predictive interval, the registry's further fields) are hidden until the
#: reader picks them with the table's "More columns" button, and are searched all the same.
SHOWN_COLUMNS = ("id", "claim", "chapter", "kind", "paper", "flexwing", "verdict",
                 "flexwing vs paper")

#: Columns offered as filters (search panes) above the table.
FILTER_COLUMNS = ("chapter", "kind", "verdict")

_CREATED_ROW = r"""function (row, data, index) {
  const a = row.querySelector('a.flexwing-claim-id');
  if (a) row.id = a.hash.slice(1);
  const heads = this.api().columns().header().toArray().map(h => h.innerText.trim());
  row.querySelectorAll('td').forEach((td, i) => {
    td.setAttribute('data-label', heads[i] || '');
    if (heads[i] === 'verdict')
      td.classList.add('flexwing-verdict', 'flexwing-verdict-' +
                       td.innerText.trim().toLowerCase().replace(/[^a-z0-9]+/g, '-'));
  });
}"""

_DRAW = r"""function () {
  const api = this.api(), box = api.table().container();
  if (window.MathJax && MathJax.typesetPromise) MathJax.typesetPromise([box]);
  if (box.dataset.flexwingReady) return;
  box.dataset.flexwingReady = '1';
  // the search panes' lists scroll: reachable by keyboard
  setTimeout(() => box.querySelectorAll('.dt-scroll-body').forEach(e => {
    e.tabIndex = 0; e.setAttribute('aria-label', 'filter values'); }), 0);
  // itables 2.9 drops a user initComplete, so the one-time set-up runs at the first draw
  const show = () => {
    const id = decodeURIComponent(location.hash.slice(1));
    if (!id.startsWith('claim-')) return;
    document.querySelectorAll('tr.flexwing-target')
            .forEach(r => r.classList.remove('flexwing-target'));
    let row = document.getElementById(id);
    if (!row) {  // filtered out: clear the filters, then look again
      api.search('').columns().search('');
      if (api.searchPanes) api.searchPanes.clearSelections();
      api.draw();
      row = document.getElementById(id);
    }
    if (row) { row.classList.add('flexwing-target'); row.scrollIntoView({block: 'center'}); }
  };
  window.addEventListener('hashchange', show);
  setTimeout(show, 0);
}"""


#: The interactive table's caption.
CAPTION = ("Every row of the registry: its id (a link to the row), the claim in words (where "
           "the paper states it, the tolerance where it is not the default rule, a link to "
           "where the book explains it), the chapter, the row's kind, both values, the verdict "
           "computed at build time and, where it differs, the factor flexwing / paper; "
           "the button More columns adds the verdicts at half and double the threshold, the "
           "root discrepancy and the registry's further fields.")


def tool_html(score: pd.DataFrame, table_id: str = "flexwing-scorecard") -> str:
    """The scorecard as an interactive table (itables, which ships DataTables and its
    extensions inside the page, so it works offline): search panes for chapter, kind and
    verdict, sorting by any column, a header that stays in view, every row an anchor
    (:func:`claim_anchor`) that the rest of the book links to, math typeset by the book's
    MathJax after each draw. The columns of :data:`SHOWN_COLUMNS` are shown, the others are
    a click away ("More columns"). Narrow screens get one card per claim (``flexwing.css``)."""
    import itables
    from itables.javascript import generate_init_offline_itables_html, to_html_datatable

    df = tool_frame(score)
    shown = [c for c in SHOWN_COLUMNS if c in df.columns]
    df = df[shown + [c for c in df.columns if c not in shown]]
    cols = list(df.columns)
    panes = [cols.index(c) for c in FILTER_COLUMNS if c in cols]
    hidden = list(range(len(shown), len(cols)))
    init = generate_init_offline_itables_html(itables.options.dt_bundle)
    table = to_html_datatable(
        df, caption=CAPTION, table_id=table_id, connected=False, allow_html=True, showIndex=False,
        classes="display flexwing-tool", style="width:100%;caption-side:top", paging=False,
        autoWidth=False, scrollX=False,
        layout={"top2": "searchPanes", "topStart": "info",
                "topEnd": ["search", {"buttons": [{"extend": "colvis",
                                                   "text": "More columns",
                                                   "columns": hidden}]}],
                "bottomStart": None, "bottomEnd": None},
        searchPanes={"columns": panes, "cascadePanes": True, "viewTotal": True,
                     "initCollapsed": False, "layout": f"columns-{max(len(panes), 1)}",
                     "dtOpts": {"select": {"style": "multi"}}},
        columnDefs=[{"searchPanes": {"show": True}, "targets": panes},
                    {"searchPanes": {"show": False}, "targets": "_all"},
                    {"visible": False, "targets": hidden}],
        fixedHeader={"header": True, "headerOffset": itables.JavascriptCode(
            "(document.querySelector('.bd-header')?.offsetHeight || 0)")},
        createdRow=itables.JavascriptFunction(_CREATED_ROW),
        drawCallback=itables.JavascriptFunction(_DRAW),
        language={"search": "Search the claims:",
                  "info": "_TOTAL_ rows", "infoFiltered": "(of _MAX_)"},
        display_logo_when_loading=False, warn_on_undocumented_option=False)
    return init + table
