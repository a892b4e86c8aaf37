"""Print the built book as one PDF that reads as a book: a title page, a table of contents
with page numbers, then every page in table-of-contents order, numbered continuously.

Route: the built HTML pages (book/_build/html) are opened in headless Chromium (Debian's
package, driven by Playwright as in tools/browser_check.py) with the network off; once MathJax
has typeset the page, it is printed to A4 with a print stylesheet that drops the navigation and
lets tables wrap to the page. The title page (the paper, from CITATION.cff; the book's version,
commit and date) and the contents are HTML printed the same way. pypdf joins the parts, stamps
the running footer (chapter title and page number, printed by Chromium on otherwise empty
pages) over each page and writes the PDF's outline (bookmarks). This needs no LaTeX, and
equations, figures and tables keep the numbers the HTML book gives them.

Checks (exit status 1 on any failure):

* a table, figure or display equation wider than the printed column;
* text lost in print: every run of text of each page's HTML (paragraphs, list items, captions,
  headings, table cells; math left out) must appear, letter for letter, in the text layer of
  the PDF pages printed from it (``pdftotext``, Debian's poppler-utils). Text cut at a margin
  loses letters there, so it fails.

Usage: python tools/make_pdf.py [BUILD_DIR] [OUT_PDF]
(``PAGES=intro,spanwise`` prints only those pages, for a quicker look; ``PDF_KEEP=1`` keeps
each page's PDF and its HTML text runs in the temporary directory it names, to study a
reported loss.)
"""

from __future__ import annotations

import datetime
import html
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import unicodedata
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from browser_check import CHROMIUM_ARGS, serve, wait_for_math  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent

#: printed page: A4 and its margins (the footer is stamped inside the bottom margin)
MARGIN = {"top": "16mm", "bottom": "18mm", "left": "16mm", "right": "16mm"}

PRINT_CSS = """
@page { size: A4; }
.bd-header, .bd-sidebar-primary, .bd-sidebar-secondary, .header-article, .bd-footer,
.bd-footer-content, .prev-next-area, .footer-article, .bd-header-announcement, #pst-back-to-top,
.headerlink, .search-button-field, .sidebar-toggle, .toggle-secondary-sidebar,
.bd-search, .theme-switch-button, .dropdown-download-buttons, .article-header-buttons,
.dtsp-panesContainer, .dt-search, .dt-buttons, .anim-controls, .admonition.tip,
#jb-print-docs-body
  { display: none !important; }
html, body { font-size: 10pt !important; }
.bd-page-width, .bd-main, .bd-container, .bd-container__inner, .bd-article-container,
.bd-content, .bd-article, .bd-main .bd-content .bd-article-container
  { max-width: none !important; width: auto !important; margin: 0 !important;
    padding: 0 !important; overflow: visible !important; }
/* the theme's flex containers keep a child's min-content width (a wide table or formula) and
   centre it, which pushed the whole column past both margins; as blocks they keep the page's */
.bd-container, .bd-container__inner, .bd-main, .bd-main .bd-content, .bd-article-container
  { display: block !important; min-width: 0 !important; }
.bd-sidebar-secondary, .bd-toc, #pst-secondary-sidebar { display: none !important; }
table { font-size: 7.5pt !important; width: 100% !important; table-layout: auto !important; }
/* a cell breaks a word only when the word is wider than its whole column (break-word, not
   anywhere: "anywhere" let the table squeeze headers to "reproduce|d", "settin|gs") */
table td, table th { white-space: normal !important; overflow-wrap: break-word !important;
  padding: 2px 4px !important; }
table a[href*="#equation-"], table .math, table mjx-container { white-space: nowrap !important; }
.pst-scrollable-table-container, .table-wrapper { overflow: visible !important; }
/* the scorecard: DataTables' layout rows are flex boxes, which print as one unbreakable
   block (the table then started on a fresh page); as blocks they break between rows */
.dt-container .dt-layout-row, .dt-container .dt-layout-cell { display: block !important; }
/* the scorecard: the claim's words get the room (its id, chapter and kind are short) */
table.flexwing-tool th:nth-child(2) { width: 36% !important; }
img { max-width: 100% !important; height: auto !important; page-break-inside: avoid; }
figure, .figure, tr, div.math, mjx-container[display="true"]
  { page-break-inside: avoid; break-inside: avoid; }
mjx-container[display="true"] { overflow: visible !important; background: none !important; }
h1, h2, h3 { page-break-after: avoid; break-after: avoid; }
/* the theme's print style hides the page's first heading, since its own print header (hidden
   above) repeats it: every chapter then opened without its title */
.bd-main .bd-content .bd-article h1:first-of-type { display: block !important; }
.bd-article h1 { font-size: 2em !important; margin: 0 0 0.8em !important; }
/* a hidden code cell's "Show code cell source" bar: a control, not content, on paper */
details.hide { display: none !important; }
/* a code block wraps its long lines instead of running past the margin (where print cuts) */
pre { white-space: pre-wrap !important; overflow-wrap: anywhere !important;
      overflow: visible !important; }
a { color: inherit !important; text-decoration: none !important; }
"""

#: A display equation wider than the printed column, or than the box it sits in (a list item,
#: a finding box), is set in smaller type until it fits (MathJax 3 does not break lines); a
#: figure of the screen's width is scaled to the column.
FIT_JS = """() => {
  const col = document.querySelector('article.bd-article') || document.body;
  const colWidth = col.getBoundingClientRect().width;
  let n = 0;
  for (const m of col.querySelectorAll('mjx-container[display="true"]')) {
    const box = m.parentElement, cs = getComputedStyle(box);
    // the equation's number ("(5.1)") shares the row with it
    const others = Array.from(box.children).filter(c => c !== m && c.getClientRects().length)
                        .reduce((s, c) => s + c.getBoundingClientRect().width, 0);
    const room = Math.min(colWidth, box.clientWidth - parseFloat(cs.paddingLeft) -
                                    parseFloat(cs.paddingRight)) - (others ? others + 16 : 0);
    const w = m.firstElementChild ? m.firstElementChild.getBoundingClientRect().width
                                  : m.scrollWidth;
    if (w > room) {  // MathJax scales its own font size; the fit scales that size
      const size = parseFloat(getComputedStyle(m).fontSize);
      m.style.fontSize = `${(size * room / w * 0.98).toFixed(2)}px`;
      n++;
    }
  }
  // the theme's print style keeps every table on one page (break-inside: avoid); a table
  // taller than a page then starts on a new one, leaving the page before it nearly empty
  // (the scorecard's page 140 held only "242 rows"): a long table breaks between its rows
  for (const t of col.querySelectorAll('table'))
    if (t.getBoundingClientRect().height > 900) t.style.breakInside = 'auto';
  return n;
}"""

OVERFLOW_JS = """() => {
  const col = document.querySelector('article.bd-article') || document.body;
  const width = col.getBoundingClientRect().width;
  const left = col.getBoundingClientRect().left;
  const out = [];
  for (const el of col.querySelectorAll('table, img, mjx-container[display="true"], ' +
                                        'span.eqno, p, li, pre')) {
    const r = el.getBoundingClientRect();
    if (r.width > width + 2 || r.left < left - 2 || r.right > left + width + 2) {
      const cap = el.closest('figure, table')?.querySelector('caption, figcaption');
      out.push(`${el.tagName.toLowerCase()} ${Math.round(r.width)} px at ${Math.round(r.left)}` +
               ` > column ${Math.round(width)} px at ${Math.round(left)}` +
               (cap ? ` ("${cap.innerText.slice(0, 60)}")` : ''));
    }
  }
  // content wider than its box: on screen it scrolls; on paper the part past the box is lost
  for (const el of col.querySelectorAll('pre, div.highlight, .cell_output, ' +
                                        '.pst-scrollable-table-container, .table-wrapper')) {
    if (el.scrollWidth > el.clientWidth + 2 && el.clientWidth > 0)
      out.push(`${el.tagName.toLowerCase()}.${el.className.split(' ')[0]} holds ` +
               `${el.scrollWidth} px in ${el.clientWidth} px: "${el.innerText.trim().slice(0, 50)}"`);
  }
  return out;
}"""

#: The printed page's text, in runs that must reach the PDF's text layer unchanged: the text
#: of paragraphs, list items, captions, headings, table cells and code blocks, split at math, badges and
#: hidden elements (their text is typeset, placed apart by the text layer, or not printed);
#: each run as [text, whether it is in a table].
TEXT_JS = r"""() => {
  const col = document.querySelector('article.bd-article') || document.body;
  const runs = [];
  const skip = (el) => el.closest('mjx-container, .math, script, style, .headerlink, ' +
                                  '[aria-hidden="true"], .dtsp-panesContainer, .dt-search, ' +
                                  '.sd-badge, details:not([open]) > :not(summary)') ||
                       el.getClientRects().length === 0 ||
                       getComputedStyle(el).visibility === 'hidden';
  const blocks = col.querySelectorAll('p, li, figcaption, caption, h1, h2, h3, td, th, dt, dd, ' +
                                      'pre');
  for (const b of blocks) {
    if (b.querySelector('p, li, td, pre') || skip(b)) continue;
    let cur = '';
    const cell = !!b.closest('table');
    const walk = (n) => {
      if (n.nodeType === 3) { cur += n.nodeValue; return; }
      if (n.nodeType !== 1 || n.nodeName === 'WBR') return;  // a break point, not a gap
      if (skip(n)) { runs.push([cur, cell]); cur = ''; return; }
      // a block or a line break inside the cell separates words ("agree." / "Main text")
      const gap = n.nodeName === 'BR' || getComputedStyle(n).display !== 'inline' ? ' ' : '';
      cur += gap;
      for (const c of n.childNodes) walk(c);
      cur += gap;
    };
    walk(b);
    runs.push([cur, cell]);
  }
  return runs;
}"""

#: a run shorter than this (letters and digits) is not checked: too short to be sure of
MIN_RUN = 12


def letters(text: str) -> str:
    """``text`` reduced to what survives any text layer: letters and digits, case folded
    (ligatures, hyphens, spaces and line breaks dropped)."""
    text = unicodedata.normalize("NFKC", text).casefold()
    return "".join(ch for ch in text if ch.isalnum())


def _words(text: str) -> list[str]:
    return [w for w in (letters(t) for t in text.split()) if w]


#: a word may be printed broken over this many lines (a long code name at its dots)
MAX_PIECES = 4


def _match_from(words: list[str], toks: list[str], j: int, slack: int) -> int:
    """How many of ``words``, in order, are in ``toks`` from ``toks[j]`` on, with at most
    ``slack`` other tokens between them in all (typeset math, a neighbouring table cell) and a
    word broken across lines (at a hyphen, or a code name at its dots: up to
    :data:`MAX_PIECES` lines) read as one; ``len(words)`` when all are."""
    skipped = 0
    for i, w in enumerate(words):
        while j < len(toks):
            n = next((k for k in range(1, MAX_PIECES + 1)
                      if "".join(toks[j:j + k]) == w and j + k <= len(toks)), 0)
            if n:
                j += n
                break
            j += 1
            skipped += 1
            if skipped > slack:
                return i
        else:
            return i
    return len(words)


def lost_text(runs: list[str], pages: list[str]) -> list[tuple[str, int, str]]:
    """The runs of HTML text whose words are not all in the PDF's text (in reading order,
    :func:`pdf_pages_text`), in order, letter for letter (other tokens may come between them:
    math, a neighbouring cell of a table), each with the page (1-based) where its first word
    is and the word where the match stops. A word cut at a margin loses letters, so the run is
    lost."""
    toks, page_of = [], []
    for k, text in enumerate(pages):
        w = _words(text)
        toks += w
        page_of += [k + 1] * len(w)
    where: dict[str, list[int]] = {}
    for j, t in enumerate(toks):
        where.setdefault(t, []).append(j)
    # the first word may be printed broken over lines ("register(rhs," as "register ( rhs,"),
    # and printed whole elsewhere (a code block), so both are places to start from
    broken: dict[str, list[int]] = {}
    for k in range(2, MAX_PIECES + 1):
        for j in range(len(toks) - k + 1):
            broken.setdefault("".join(toks[j:j + k]), []).append(j)
    lost = []
    for run in runs:
        words = _words(run)
        if len("".join(words)) < MIN_RUN:
            continue
        slack = 2 * len(words) + 40
        starts = where.get(words[0], []) + broken.get(words[0], [])
        best = max((_match_from(words, toks, j, slack) for j in starts), default=0)
        if best < len(words):
            lost.append((" ".join(run.split())[:90], page_of[starts[0]] if starts else 0,
                         words[best]))
    return lost


#: where a word may break over lines: after a hyphen, dot, underscore, slash or dash
_BREAK = re.compile(r"(?<=[-._/\u2013\u2014])")
#: how many other tokens may come between two lines of a table cell in reading order (the
#: row's other cells, on the same printed line)
CELL_GAP = 40


def _pieces_in_order(segments: list[str], toks: list[str], where: dict[str, list[int]]) -> bool:
    """Whether ``segments`` (a word split at its break points, letters only) are printed as
    lines of one cell: consecutive groups of them, each a token, in reading order with at most
    :data:`CELL_GAP` other tokens between one and the next."""
    def rest(i: int, after: int) -> bool:
        if i == len(segments):
            return True
        for k in range(len(segments), i, -1):
            for j in where.get("".join(segments[i:k]), []):
                if after < j <= after + CELL_GAP + 1 and rest(k, j):
                    return True
        return False

    return any(rest(k, j) for k in range(len(segments), 0, -1)
               for j in where.get("".join(segments[:k]), []))


def lost_words(runs: list[str], pages: list[str],
               order: list[str] | None = None) -> list[tuple[str, int, str]]:
    """The runs of a table's cells with a word that is nowhere in the PDF's text of these
    pages, neither whole nor as pieces printed on consecutive lines, each with the page of its
    first word and the first word missing. Cells are checked word by word, not in order as
    :func:`lost_text` does: the text reads a table's row across its cells line by line,
    interleaving them. A word broken at its hyphens, dots or underscores over lines of a
    narrow cell (``design.`` / ``planform_`` / ``mm``) is found as those pieces in reading
    order (``order``: the pages in reading order, :func:`pdf_pages_text`; ``pages`` when not
    given), the row's other cells between them. A word cut at a margin is still caught unless
    the same cut word happens to be printed elsewhere in the chapter."""
    toks = [w for text in pages for w in _words(text)]
    have = set(toks)
    joined = {"".join(toks[j:j + k]) for k in range(2, MAX_PIECES + 1)
              for j in range(len(toks) - k + 1)}
    seq = [w for text in (order if order is not None else pages) for w in _words(text)]
    where: dict[str, list[int]] = {}
    for j, t in enumerate(seq):
        where.setdefault(t, []).append(j)

    def found(raw: str) -> bool:
        w = letters(raw)
        if (w in have or w in joined
                or any(w[:i] in have and w[i:] in have for i in range(3, len(w) - 2))):
            return True
        segments = [p for p in (letters(x) for x in _BREAK.split(raw)) if p]
        return len(segments) > 1 and _pieces_in_order(segments, seq, where)

    lost = []
    for run in runs:
        words = _words(run)
        if len("".join(words)) < MIN_RUN:
            continue
        missing = next((raw for raw in run.split() if letters(raw) and not found(raw)), None)
        if missing is not None:
            first = next((k + 1 for k, text in enumerate(pages)
                          if words[0] in _words(text)), 0)
            lost.append((" ".join(run.split())[:90], first, letters(missing)))
    return lost


_WORD = re.compile(r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">'
                   r'([^<]*)</word>')


def reading_order(words: list[tuple[float, float, float, float, str]]) -> str:
    """A page's words (xMin, yMin, xMax, yMax, text) as the reader reads them: lines top to
    bottom, each left to right. A word belongs to a line when their boxes overlap vertically by
    half the smaller height, so a superscript, a subscript or a badge stays in its line (the
    text layer's own order, ``pdftotext`` without ``-bbox``, moves them, and the words after
    them, lines away, and joins a word ending in a hyphen to whatever starts the next line)."""
    lines: list[list] = []  # [top, bottom, [(x, text), ...]]
    for x0, y0, _x1, y1, text in sorted(words, key=lambda w: (w[1], w[0])):
        for line in reversed(lines[-8:]):
            overlap = min(y1, line[1]) - max(y0, line[0])
            if overlap >= 0.5 * min(y1 - y0, line[1] - line[0]):
                line[0], line[1] = min(line[0], y0), max(line[1], y1)
                line[2].append((x0, text))
                break
        else:
            lines.append([y0, y1, [(x0, text)]])
    lines.sort(key=lambda line: line[0])
    return "\n".join(" ".join(t for _x, t in sorted(line[2])) for line in lines)


def pdf_pages_text(pdf: Path) -> list[str]:
    """Each page's text, in reading order (:func:`reading_order` of the word boxes that
    ``pdftotext -bbox`` reads from the PDF's text layer)."""
    out = subprocess.run(["pdftotext", "-bbox", "-enc", "UTF-8", str(pdf), "-"], check=True,
                         capture_output=True, text=True).stdout
    pages = []
    for chunk in out.split("<page ")[1:]:
        words = [(float(a), float(b), float(c), float(d), html.unescape(t))
                 for a, b, c, d, t in _WORD.findall(chunk) if t.strip()]
        pages.append(reading_order(words))
    return pages


def pdf_flow_text(pdf: Path) -> list[str]:
    """Each page's text as ``pdftotext`` reads it without ``-bbox``: in its blocks, so that a
    table cell's lines stay together (in reading order a row's cells interleave, line by line,
    and a code name broken over three lines of a narrow cell is no longer three pieces in a
    row)."""
    out = subprocess.run(["pdftotext", "-enc", "UTF-8", str(pdf), "-"], check=True,
                         capture_output=True, text=True).stdout
    pages = out.split("\f")
    return pages[:-1] if pages and not pages[-1].strip() else pages


def toc_pages(book=ROOT / "book") -> list[str]:
    toc = yaml.safe_load((book / "_toc.yml").read_text(encoding="utf-8"))
    pages = [toc["root"]]
    for part in toc.get("parts", []):
        for ch in part.get("chapters", []):
            pages.append(ch["file"])
            pages += [s["file"] for s in ch.get("sections", [])]
    pages += [c["file"] for c in toc.get("chapters", [])]
    return [p.removesuffix(".md") for p in pages]


def book_facts() -> dict:
    """The paper (CITATION.cff's preferred citation), the book's version, commit and date (the
    commit's date, so that the same commit prints the same title page)."""
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    paper = cff["preferred-citation"]
    names = [f"{a.get('given-names', '')} {a['family-names']}".strip()
             for a in paper["authors"]]

    def git(*args):
        try:
            return subprocess.run(["git", "-C", str(ROOT), *args], check=True,
                                  capture_output=True, text=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return ""

    sys.path.insert(0, str(ROOT))
    from flexwing import __version__

    return {"paper": paper["title"], "authors": names, "journal": paper.get("journal", ""),
            "book": cff["title"], "version": __version__, "commit": git("rev-parse", "--short",
                                                                         "HEAD"),
            "date": git("log", "-1", "--format=%cs") or datetime.date.today().isoformat()}


PAGE_CSS = """
@page { size: A4; margin: 0; }
html, body { margin: 0; font-family: "Lato", "DejaVu Sans", sans-serif; color: #222; }
.sheet { box-sizing: border-box; width: 210mm; height: 297mm; padding: 16mm 16mm 18mm;
         page-break-after: always; break-after: page; position: relative; overflow: hidden; }
"""


def title_html(facts: dict) -> str:
    e = html.escape
    authors = ", ".join(facts["authors"][:-1]) + " and " + facts["authors"][-1]
    return f"""<!doctype html><html lang="en"><head><meta charset="utf-8">
<title>{e(facts['paper'])}</title><style>{PAGE_CSS}
.sheet {{ display: flex; flex-direction: column; justify-content: center; text-align: center; }}
h1 {{ font-size: 26pt; line-height: 1.25; margin: 0 0 6mm; font-weight: 600; }}
.sub {{ font-size: 15pt; margin-bottom: 16mm; }}
.authors {{ font-size: 13pt; margin-bottom: 40mm; }}
.facts {{ font-size: 10.5pt; color: #444; line-height: 1.7; }}
</style></head><body><div class="sheet">
<h1>{e(facts['paper'])}</h1>
<div class="sub">rebuilt and checked: an executable companion</div>
<div class="authors">to the paper by {e(authors)}</div>
<div class="facts">flexwing {e(facts['version'])}{' · commit ' + e(facts['commit'])
                                                   if facts['commit'] else ''}<br>
built from the commit of {e(facts['date'])}</div>
</div></body></html>"""


def contents_html(entries: list[tuple[int, str, int]]) -> str:
    """The table of contents: (level, title, page) rows, chapters in bold, sections indented,
    page numbers right-aligned after dot leaders."""
    rows = "\n".join(
        f'<div class="l{lvl}"><span class="t">{html.escape(t)}</span><span class="d"></span>'
        f'<span class="p">{p}</span></div>' for lvl, t, p in entries)
    return f"""<!doctype html><html lang="en"><head><meta charset="utf-8">
<title>Contents</title><style>
@page {{ size: A4; margin: 16mm 16mm 18mm; }}
html, body {{ margin: 0; font-family: "Lato", "DejaVu Sans", sans-serif; color: #222; }}
body {{ font-size: 10.5pt; }}
h1 {{ font-size: 20pt; font-weight: 600; margin: 0 0 6mm; }}
div.l1, div.l2 {{ display: flex; align-items: baseline; break-inside: avoid; }}
div.l1 {{ font-weight: 600; margin-top: 3mm; }}
div.l2 {{ padding-left: 7mm; font-size: 9.5pt; margin-top: 0.8mm; color: #333; }}
.d {{ flex: 1 1 auto; border-bottom: 1px dotted #888; margin: 0 2mm; min-width: 8mm; }}
.p {{ flex: 0 0 auto; }}
</style></head><body><h1>Contents</h1>
{rows}
</body></html>"""


def footer_html(labels: list[str]) -> str:
    """One empty A4 sheet per page of the book, with only its footer: stamped over the
    printed pages (pypdf), so that the pages are numbered across the whole book."""
    sheets = "\n".join(
        f'<div class="sheet"><div class="f">{html.escape(t)}</div></div>' for t in labels)
    return f"""<!doctype html><html lang="en"><head><meta charset="utf-8"><style>{PAGE_CSS}
.f {{ position: absolute; left: 16mm; right: 16mm; bottom: 8mm; text-align: center;
      font-size: 7.5pt; color: #555; }}
</style></head><body>{sheets}</body></html>"""


def print_html(context, markup: str, path: Path) -> Path:
    page = context.new_page()
    page.set_content(markup, wait_until="load")
    page.pdf(path=str(path), format="A4", print_background=True, prefer_css_page_size=True)
    page.close()
    return path


def section_pages(pages_text: list[str], headings: list[str]) -> list[int]:
    """The page (0-based, within one chapter's PDF) where each heading is printed: the first
    page, at or after the previous heading's, whose text holds it."""
    flat = [letters(t) for t in pages_text]
    out, at = [], 0
    for h in headings:
        key = letters(h)[:60]
        hit = next((i for i in range(at, len(flat)) if key and key in flat[i]), at)
        out.append(hit)
        at = hit
    return out


def main(build=ROOT / "book" / "_build" / "html",
         out=ROOT / "book" / "_build" / "pdf" / "flexwing.pdf") -> int:
    from playwright.sync_api import sync_playwright
    from pypdf import PdfReader, PdfWriter

    build, out = Path(build), Path(out)
    if not (build / "index.html").exists():
        print(f"no built book at {build}: run `make book` first", file=sys.stderr)
        return 1
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe or not shutil.which("pdftotext"):
        print("make pdf needs chromium and pdftotext (Debian: chromium, poppler-utils)",
              file=sys.stderr)
        return 1
    out.parent.mkdir(parents=True, exist_ok=True)
    httpd, base = serve(build)
    failures, parts = [], []
    tmp = Path(tempfile.mkdtemp(prefix="flexwing-pdf-"))
    facts = book_facts()
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
        context = browser.new_context(viewport={"width": 1100, "height": 1400})
        context.route("**/*", lambda r: r.continue_() if r.request.url.startswith(
            (base, "data:", "blob:")) else r.abort())
        names = toc_pages()
        if os.environ.get("PAGES"):  # a quicker check of some pages: PAGES=intro,spanwise
            names = [n for n in names if n in os.environ["PAGES"].split(",")]
        for name in names:
            if not (build / f"{name}.html").exists():
                failures.append(f"{name}.html: in _toc.yml but not built")
                continue
            t0 = time.monotonic()
            page = context.new_page()
            page.goto(f"{base}/{name}.html", wait_until="load", timeout=120000)
            try:  # a page that keeps a request open (an animation) never idles
                page.wait_for_load_state("networkidle", timeout=15000)
            except Exception:  # noqa: BLE001 - load has fired; the checks below still run
                pass
            wait_for_math(page, failures, name)
            page.emulate_media(media="print")
            page.add_style_tag(content=PRINT_CSS)
            # the printed column: A4 less the margins, at 96 px per inch
            page.set_viewport_size({"width": round((210 - 32) / 25.4 * 96), "height": 1000})
            # a dropdown (the references' BibTeX of each derivation) has no click on paper:
            # printed open
            page.evaluate("document.querySelectorAll('details.sd-dropdown')"
                          ".forEach(d => { d.open = true; })")
            page.wait_for_timeout(300)
            page.evaluate(FIT_JS)
            for msg in page.evaluate(OVERFLOW_JS):
                failures.append(f"{name}.html: {msg}")
            title = page.evaluate("document.querySelector('article h1')?.innerText || "
                                  "document.title").replace("#", "").strip()
            heads = page.evaluate("Array.from(document.querySelectorAll('article h2'))"
                                  ".map(h => h.innerText.replace('#', '').trim())")
            runs = page.evaluate(TEXT_JS)
            if os.environ.get("PDF_KEEP"):
                import json
                (tmp / f"{name}.runs.json").write_text(json.dumps(runs))
            pdf = tmp / f"{len(parts):02d}-{name}.pdf"
            page.pdf(path=str(pdf), format="A4", print_background=True, margin=MARGIN)
            page.close()
            text = pdf_pages_text(pdf)
            prose = [r for r, in_table in runs if not in_table]
            cells = [r for r, in_table in runs if in_table]
            cell_text = text + pdf_flow_text(pdf)  # a cell's words in either reading
            for run, at, word in (lost_text(prose, text) +
                                  lost_words(cells, cell_text, order=text)):
                failures.append(f"{name}.html: text lost in print near its PDF page {at}: "
                                f"{run!r} (not printed in its place: {word!r})")
            parts.append((name, title, heads, pdf, len(PdfReader(pdf).pages), text))
            print(f"{name:16s} {parts[-1][4]:3d} pages {time.monotonic() - t0:5.1f} s", flush=True)
        title_pdf = print_html(context, title_html(facts), tmp / "title.pdf")
        # contents: the first chapter page is page 1 (the title page and the contents are
        # front matter, unnumbered), so the contents' own length changes no number
        entries, start = [], 1
        for _name, title, heads, _pdf, n, text in parts:
            entries.append((1, title, start))
            for h, p in zip(heads, section_pages(text, heads), strict=True):
                entries.append((2, h, start + p))
            start += n
        toc_pdf = print_html(context, contents_html(entries), tmp / "contents.pdf")
        titles = [part[1] for part in parts for _ in range(part[4])]
        labels = [f"{title} · {i + 1}" for i, title in enumerate(titles)]
        feet_pdf = print_html(context, footer_html(labels), tmp / "footers.pdf")
        browser.close()
    httpd.shutdown()
    writer = PdfWriter()
    for front in (title_pdf, toc_pdf):
        writer.append(str(front))
    n_front = len(writer.pages)
    feet = PdfReader(feet_pdf).pages
    k = 0
    for _name, title, heads, pdf, n, text in parts:
        first = len(writer.pages)
        writer.append(str(pdf), outline_item=None)
        parent = writer.add_outline_item(title=title, page_number=first)
        for h, p in zip(heads, section_pages(text, heads), strict=True):
            writer.add_outline_item(title=h, page_number=first + p, parent=parent)
        for i in range(n):
            writer.pages[first + i].merge_page(feet[k])
            k += 1
    writer.add_metadata({"/Title": facts["paper"] + " — " + facts["book"],
                         "/Author": "The flexwing developers"})
    writer.page_mode = "/UseOutlines"
    with open(out, "wb") as fh:
        writer.write(fh)
    if os.environ.get("PDF_KEEP"):
        print(f"parts kept in {tmp}")
    else:
        shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("FAIL", f, file=sys.stderr)
    print(f"wrote {out}: {n_front} front pages and {k} numbered pages of {len(parts)} "
          f"chapters, {out.stat().st_size / 1e6:.1f} MB; text of every page checked against "
          f"its HTML: {sum(1 for f in failures if 'text lost' in f)} runs lost")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
