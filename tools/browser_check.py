"""Open every page of the built book in headless Chromium with the network off.

Checks, for each page at a 1400 x 900 window:

* no uncaught JavaScript error; every image loads;
* math, where the page has any, is typeset by the book's own MathJax without errors, and no
  formula carries ASCII identifiers or words outside ``\text{}`` (``rho-s``, ``V-g``, "with";
  :func:`flexwing.base.notation.ascii_words` decides);
* no table is wider than its column (a horizontal scroll bar hides columns, and print cuts
  them), no figure is shown at less than 75 % of its pixel width (its text would shrink below
  the size it was drawn for), and the text never says "Eq. Eq.";

* accessibility: axe-core (the npm package, installed by ``make test-browser`` into
  book/_build/axe; another copy can be named by ``AXE_JS``) runs its WCAG 2.1 A/AA rules on the
  whole page, theme included; any violation of impact "serious" or "critical" fails, and the
  counts by impact of every page go to SCREENSHOT_DIR/axe.json (``BROWSER_CHECK_STRICT=0``
  turns these, the phone's and the scorecard's failures into warnings);

then every page again in a phone's window, 390 x 844 (:data:`PHONE`):

* the page body never scrolls sideways; no element clips its text without letting it scroll
  (overflow hidden/clip with content wider than the box); no display equation is wider than
  its box unless the box scrolls; no figure caption is wider than the window; no table cell
  breaks a word across lines (a cell with more lines than words);
* screenshots of the front page, the scorecard and the spanwise chapter at 390 px;
* every figure (an image of the page's body, ``_images/...``) is a link to its own full-size
  file (book/_ext/a11y.py), with the visible cue "Enlarge", on every page; on the pages
  screenshot at 390 px the figure the phone shrinks most is tapped, and the tap must open that
  file alone (an image document, which a phone's browser lets one pinch-zoom to the figure's
  full pixel size, where its text has the size it was drawn at) and no smaller than the page
  showed it (screenshot ``phone-enlarged-PAGE.png``);
* the root discrepancies' table (scorecard) is a stack of cards at 390 px: every row a block no
  wider than the window, every value headed by its column's name;

then the search page must find "Cauchy", the scorecard must filter, sort, keep its header in
view while its rows scroll (2000 px down) and scroll to a
claim's permalink, and no exported notebook (book/_notebooks) keeps a raw MyST role or directive
in its markdown. Each failure names the page and the element (table
caption or id, image file, the formula's source). Screenshots at 1400 x 900 go to
SCREENSHOT_DIR: the front page, the scaling-law derivations, the rigid validation figure, the
paper's Fig. 3(d), and the top of the spanwise chapter.

Usage: python tools/browser_check.py [BUILD_DIR] [SCREENSHOT_DIR]
(``PAGES=intro,scorecard`` checks only those pages.)
Exit status 0 when every check passes, 1 otherwise.
"""

from __future__ import annotations

import functools
import http.server
import json
import os
import re
import shutil
import socketserver
import sys
import threading
from pathlib import Path
from urllib.parse import urlparse

from playwright.sync_api import sync_playwright

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from export_notebooks import leftover  # noqa: E402

from flexwing.base.notation import ascii_words  # noqa: E402

#: window of every check and screenshot
VIEWPORT = {"width": 1400, "height": 900}
#: a phone's window (an iPhone 12-15 in portrait)
PHONE = {"width": 390, "height": 844}
#: (page, screenshot name) at the phone's width
PHONE_SHOTS = [("intro.html", "phone-intro"), ("scorecard.html", "phone-scorecard"),
               ("spanwise.html", "phone-spanwise")]
#: axe-core, installed by `make test-browser` (npm install --prefix book/_build/axe)
AXE_JS = Path(os.environ.get("AXE_JS", "book/_build/axe/node_modules/axe-core/axe.min.js"))
#: axe-core rule sets run on every page (WCAG 2.0/2.1, levels A and AA)
AXE_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
#: impacts that fail the check
AXE_FAIL = ("serious", "critical")
#: The accessibility, phone and scorecard checks fail the run like every other check;
#: BROWSER_CHECK_STRICT=0 prints them as WARN lines instead (to survey a page in progress).
STRICT = os.environ.get("BROWSER_CHECK_STRICT", "1") != "0"
#: a figure shown at less than this fraction of its pixel width fails
MIN_FIGURE_SCALE = 0.75
#: (page, CSS selector scrolled to the top of the window or None, screenshot name)
SHOTS = [
    ("intro.html", None, "intro"),
    ("scaling.html", "#velocity-scale-and-cauchy-number", "scaling-derivations"),
    ("scaling.html", "#which-way-do-the-flexible-parts-bend", "scaling-moment-ratio"),
    ("rigid.html", "#fig-control-validation", "rigid-validation"),
    ("spanwise.html", "#fig-spanwise-performance", "fig-3d"),
    ("spanwise.html", None, "spanwise"),
    ("spanwise.html", "div.animation", "spanwise-animation"),
    ("derivations.html", None, "derivations"),
]

LAYOUT_JS = r"""(minScale) => {
  const out = [];
  const article = document.querySelector('article.bd-article') || document.body;
  const col = article.getBoundingClientRect().width;
  const label = (el) => {
    const t = el.closest('table') || el;
    const cap = (t.querySelector && t.querySelector('caption')) ||
                (el.closest('figure') && el.closest('figure').querySelector('figcaption'));
    const id = t.id || (t.closest('[id]') && t.closest('[id]').id) || '';
    return (id ? '#' + id + ' ' : '') + (cap ? '"' + cap.innerText.trim().slice(0, 70) + '"' : '');
  };
  // every table must fit its column, the scorecard's interactive one included (its extra
  // columns are behind its More columns button)
  for (const t of article.querySelectorAll('table')) {
    const w = t.getBoundingClientRect().width;
    const box = t.parentElement;
    const scrolls = box && box.scrollWidth > box.clientWidth + 1 &&
                    getComputedStyle(box).overflowX !== 'visible';
    if (w > col + 1 || scrolls || t.scrollWidth > t.clientWidth + 1)
      out.push(`table ${label(t)} is ${Math.round(Math.max(w, t.scrollWidth))} px wide in a ` +
               `${Math.round(scrolls ? box.clientWidth : col)} px column`);
  }
  for (const img of article.querySelectorAll('img')) {
    if (!img.naturalWidth || /\.svg(\?|$)/.test(img.src)) continue;
    const shown = img.getBoundingClientRect().width;
    if (shown < minScale * img.naturalWidth)
      out.push(`figure ${img.src.split('/').pop()} ${label(img)} is shown at ` +
               `${Math.round(shown)} px, ${Math.round(100 * shown / img.naturalWidth)} % of ` +
               `its ${img.naturalWidth} px`);
  }
  return out;
}"""


PHONE_JS = r"""(width) => {
  // the window's width as the phone has it: a page wider than the phone widens a mobile
  // browser's layout viewport (window.innerWidth) to its own width, hiding the fault
  const W = width || window.innerWidth;
  const out = [];
  const doc = document.documentElement;
  if (doc.scrollWidth > W + 1)
    out.push(`the page is ${doc.scrollWidth} px wide in a ${W} px window`);
  const article = document.querySelector('article.bd-article') || document.body;
  const name = (el) => {
    const id = el.id || (el.closest('[id]') && el.closest('[id]').id) || '';
    const t = (el.innerText || el.textContent || '').trim().replace(/\s+/g, ' ').slice(0, 50);
    return `${el.tagName.toLowerCase()}${el.className && typeof el.className === 'string' ?
      '.' + el.className.trim().split(/\s+/)[0] : ''}${id ? ' in #' + id : ''} "${t}"`;
  };
  // the theme hides the body's sideways overflow, so a too-wide page is clipped, not scrolled
  const main = document.querySelector('.bd-container') || document.body;
  if (main.scrollWidth > W + 1) {
    const wide = Array.from(article.querySelectorAll('*')).filter(el =>
      el.getBoundingClientRect().right > W + 1 &&
      !el.closest('.pst-scrollable-table-container, .table-wrapper, div.math, .dt-container, ' +
                  '.cell_output .output, pre, .highlight'));
    const leaf = wide.filter(el => !wide.some(o => o !== el && el.contains(o)))[0];
    out.push(`the page is ${main.scrollWidth} px wide in a ${W} px window` +
             (leaf ? `, e.g. ${name(leaf)}` : ''));
  }
  for (const el of article.querySelectorAll('*')) {
    if (el.closest('mjx-container, svg, .dt-scroll-body, .dtsp-panesContainer') ||
        el.querySelector('mjx-container')) continue;  // glyphs overhang a formula's box
    const cs = getComputedStyle(el);
    if (el.scrollWidth > el.clientWidth + 1 && el.clientWidth > 0 &&
        ['hidden', 'clip'].includes(cs.overflowX) && cs.textOverflow !== 'ellipsis')
      out.push(`${name(el)} clips its content (${el.scrollWidth} px in ${el.clientWidth} px, ` +
               `overflow ${cs.overflowX})`);
  }
  for (const m of article.querySelectorAll('mjx-container[display="true"]')) {
    const box = m.parentElement;
    const w = m.scrollWidth, cw = box.clientWidth;
    const scrolls = ['auto', 'scroll'].includes(getComputedStyle(m).overflowX) ||
                    ['auto', 'scroll'].includes(getComputedStyle(box).overflowX);
    if (!scrolls && (m.getBoundingClientRect().right > W + 1 || w > cw + 1))
      out.push(`display equation ${name(box)} is ${w} px wide in ${cw} px and does not scroll`);
  }
  for (const c of article.querySelectorAll('figcaption, caption')) {
    // a table's caption in a table that scrolls sideways wraps at the table's width
    if (c.tagName === 'CAPTION' && c.closest('.pst-scrollable-table-container, .table-wrapper'))
      continue;
    const r = c.getBoundingClientRect();
    if (r.width > W + 1 || c.scrollWidth > c.clientWidth + 1)
      out.push(`caption ${name(c)} is ${Math.round(Math.max(r.width, c.scrollWidth))} px wide`);
  }
  for (const td of article.querySelectorAll('td, th')) {
    if (td.closest('.dtsp-panesContainer')) continue;
    // a line may end at a space, after a hyphen, slash or dash, or after a dot or underscore
    // inside a dotted name (flexwing.present.figures); a cell with more lines than such pieces
    // breaks inside them, letter by letter
    const words = (td.innerText || '').trim()
      .split(/\s+|(?<=[-\/\u2013\u2014_])(?=\S)|(?<=[A-Za-z0-9_]\.)(?=[A-Za-z_])/)
      .filter(Boolean).length;
    if (!words || td.querySelector('mjx-container, img, svg')) continue;
    const range = document.createRange();
    range.selectNodeContents(td);
    // lines: boxes that overlap vertically are one line (a code literal's padded box starts
    // above the text beside it)
    const rects = Array.from(range.getClientRects()).filter(r => r.width > 0)
                       .sort((a, b) => a.top - b.top);
    let lines = 0, bottom = -Infinity;
    for (const r of rects) {
      if (r.top >= bottom - 2) { lines++; bottom = r.bottom; }
      else bottom = Math.max(bottom, r.bottom);
    }
    if (lines > words + 1)
      out.push(`table cell ${name(td)} breaks words: ${words} pieces on ${lines} lines`);
  }
  return out;
}"""

#: every figure of the page links to its full-size file (book/_ext/a11y.py)
ENLARGE_JS = r"""() => {
  const out = [];
  const article = document.querySelector('article.bd-article') || document.body;
  for (const img of article.querySelectorAll('img')) {
    const src = img.getAttribute('src') || '';
    if (!/(^|\/)_images\//.test(src)) continue;
    const a = img.closest('a');
    if (!a || !a.classList.contains('flexwing-enlarge'))
      out.push(`figure ${src.split('/').pop()} has no enlarge link`);
    else if (a.href !== img.src)
      out.push(`figure ${src.split('/').pop()} links to ${a.href}, not to its own file`);
    else if (!/Enlarge/.test(getComputedStyle(a, '::after').content))
      out.push(`figure ${src.split('/').pop()}: its link shows no "Enlarge" cue`);
  }
  return out;
}"""

#: the pages whose wide tables are cards on a phone: the root discrepancies (scorecard) and the
#: measurement rows with and without a band (calibration)
CARD_PAGES = ("scorecard.html", "calibration.html")
#: the tables of class flexwing-cards as cards on a phone (flexwing.css, flexwing.js)
CARDS_JS = r"""(width) => {
  const out = [];
  const tables = document.querySelectorAll('table.flexwing-cards');
  if (!tables.length) return ['no table of class flexwing-cards'];
  for (const t of tables) {
    const heads = Array.from(t.querySelectorAll('thead th')).map(h => h.innerText.trim());
    const rows = t.querySelectorAll('tbody tr');
    let tallest = 0;
    for (const tr of rows) {
      const r = tr.getBoundingClientRect();
      tallest = Math.max(tallest, r.height);
      if (getComputedStyle(tr).display !== 'block')
        { out.push(`#${t.id}: rows are not cards (display ${getComputedStyle(tr).display})`); break; }
      if (r.right > width + 1) { out.push(`#${t.id}: a card is ${Math.round(r.right)} px wide`); break; }
      const cells = Array.from(tr.children);
      const unlabelled = cells.slice(1).filter((td, i) => td.dataset.label !== heads[i + 1]);
      if (unlabelled.length)
        { out.push(`#${t.id}: ${unlabelled.length} values without their column's name`); break; }
    }
    window.__flexwingCards = (window.__flexwingCards || []).concat(
      [`#${t.id}: ${rows.length} cards, tallest ${Math.round(tallest)} px`]);
  }
  return out;
}"""

#: On the page a claim's permalink opened: the marked row's first line must be the element
#: seen there (not a floating header or the page's bar drawn over it).
PERMALINK_JS = r"""() => {
  const r = document.querySelector('tr.flexwing-target');
  const b = r.getBoundingClientRect();
  if (b.top < 0 || b.top > window.innerHeight - 40) return `the marked row starts at ${Math.round(b.top)} px`;
  const hit = document.elementFromPoint(b.left + 20, b.top + 12);
  if (!hit || !r.contains(hit))
    return `the marked row's first line is covered by ${hit ? hit.tagName.toLowerCase() + '.' + hit.className : 'nothing'}`;
  return '';
}"""


SCORECARD_JS = r"""async () => {
  const out = [];
  const box = document.querySelector('.dt-container');
  if (!box) return ['no interactive table (DataTables) on the scorecard'];
  const table = document.getElementById('flexwing-scorecard');
  const rows = () => table.querySelectorAll('tbody tr').length;
  const all = rows();
  if (all < 50) out.push(`the scorecard shows ${all} rows`);
  const panes = box.querySelectorAll('.dtsp-searchPane');
  if (panes.length < 3) out.push(`${panes.length} filter panes (chapter, kind, verdict expected)`);
  const heads = Array.from(table.querySelectorAll('thead th')).map(h => h.innerText.trim());
  for (const col of ['id', 'claim', 'chapter', 'kind', 'paper', 'flexwing', 'verdict'])
    if (!heads.includes(col)) out.push(`no column "${col}" (columns: ${heads.join(', ')})`);
  if (!window.$ || !window.$.fn.DataTable) return ['DataTables is not loaded'];
  const dt = window.$(table).DataTable();
  const v = heads.indexOf('verdict');
  dt.column(v).search('^differs$', {regex: true}).draw();
  const n = rows();
  if (!(n > 0 && n < all)) out.push(`filtering verdict = differs leaves ${n} of ${all} rows`);
  for (const r of table.querySelectorAll('tbody tr td:nth-child(' + (v + 1) + ')'))
    if (r.innerText.trim() !== 'differs') { out.push(`filter kept a "${r.innerText}" row`); break; }
  dt.column(v).search('').draw();
  const id = heads.indexOf('id');
  dt.order([id, 'desc']).draw();
  const first = table.querySelector('tbody tr td').innerText.trim();
  const ids = dt.column(id, {order: 'applied'}).nodes().toArray().map(n => n.innerText.trim());
  const sorted = [...ids].sort((a, b) => b.localeCompare(a));
  if (first !== sorted[0]) out.push(`sorting by id descending starts with ${first}, not ${sorted[0]}`);
  dt.order([]).draw();
  // the header stays in view (DataTables' FixedHeader) while the rows scroll under it
  window.scrollTo(0, table.getBoundingClientRect().top + window.scrollY + 2000);
  await new Promise(r => setTimeout(r, 500));
  const floating = document.querySelector('table.fixedHeader-floating');
  const fr = floating && floating.getBoundingClientRect();
  if (!fr || fr.bottom <= 0 || fr.top > 150 || !/verdict/.test(floating.innerText))
    out.push('scrolled 2000 px into the table, its header is not in view' +
             (fr ? ` (floating header at ${Math.round(fr.top)} px)` : ''));
  window.scrollTo(0, 0);
  await new Promise(r => setTimeout(r, 200));
  if (table.querySelectorAll('td mjx-container').length === 0)
    out.push('no typeset formula in the table');
  if (table.querySelectorAll('td .math:not(:has(mjx-container))').length)
    out.push('formulas left untypeset in the table');
  return out;
}"""


def run_axe(page) -> list[dict]:
    """axe-core's violations of :data:`AXE_TAGS` on the open page (impact, rule, nodes)."""
    page.add_script_tag(path=str(AXE_JS))
    return page.evaluate("""async (tags) => {
      const r = await axe.run(document, {runOnly: {type: 'tag', values: tags},
                                         resultTypes: ['violations']});
      return r.violations.map(v => ({id: v.id, impact: v.impact, help: v.help,
        nodes: v.nodes.map(n => n.target.join(' ') + (n.failureSummary ?
          ' -- ' + n.failureSummary.split(String.fromCharCode(10)).slice(1, 2).join(' ') : ''))}));
    }""", AXE_TAGS)


def wait_for_math(page, failures: list, name: str) -> int:
    """Wait until MathJax has typeset the page; the number of formulas."""
    if not page.evaluate("document.querySelectorAll('.math, div.math, span.math').length"):
        return 0
    page.wait_for_function("window.MathJax && MathJax.startup && MathJax.startup.document && "
                           "document.querySelectorAll('mjx-container').length > 0",
                           timeout=30000)
    page.evaluate("MathJax.startup.promise")
    return page.evaluate("document.querySelectorAll('mjx-container').length")


def open_page(context, url: str):
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda exc, errors=errors: errors.append(str(exc)))
    page.goto(url, wait_until="load", timeout=120000)
    try:  # a page that keeps a request open (an animation) never idles
        page.wait_for_load_state("networkidle", timeout=15000)
    except Exception:  # noqa: BLE001 - load has fired; the checks below still run
        pass
    return page, errors


def check_enlarge(page, shot: Path) -> list[str]:
    """Tap the figure the phone's window shrinks most (the largest ratio of pixel width to
    shown width): the tap must open the figure's own file alone, an image document that the
    phone's browser shows whole and lets one pinch-zoom to its full pixels, and not narrower
    than the page showed it; a screenshot of the enlarged view goes to ``shot``."""
    links = page.query_selector_all("article a.flexwing-enlarge")
    if not links:
        return []
    ratio = [a.evaluate("a => { const i = a.querySelector('img'); "
                        "return i.naturalWidth / Math.max(1, i.getBoundingClientRect().width); }")
             for a in links]
    link = links[ratio.index(max(ratio))]
    img = link.query_selector("img")
    shown = img.bounding_box()["width"]
    natural = img.evaluate("i => i.naturalWidth")
    href = link.evaluate("a => a.href")
    link.scroll_into_view_if_needed()
    with page.expect_navigation(timeout=30000):
        img.tap()
    out = []
    if page.url != href:
        return [f"tapping figure {href.split('/')[-1]} opened {page.url}"]
    kind = page.evaluate("document.contentType")
    width = page.evaluate("document.images.length === 1 ? document.images[0].naturalWidth : 0")
    if not kind.startswith("image/") or width != natural:
        out.append(f"the enlarged figure {href.split('/')[-1]} is {kind}, {width} px wide "
                   f"(its file: {natural} px)")
    if natural < shown:
        out.append(f"figure {href.split('/')[-1]}: the enlarged view ({natural} px) is smaller "
                   f"than the page shows it ({round(shown)} px)")
    page.screenshot(path=str(shot), full_page=False)
    print(f"  enlarged {href.split('/')[-1]}: {natural} px, shown on the page at "
          f"{round(shown)} px ({natural / shown:.1f}x)")
    return out


def check_notebooks(root: Path) -> list[str]:
    """Raw MyST left in the markdown of the exported notebooks (and their download copies)."""
    import json

    failures = []
    paths = sorted((root / "book" / "_notebooks").glob("*.ipynb"))
    paths += sorted((root / "book" / "_build" / "html" / "_downloads").glob("*/*.ipynb"))
    if not paths:
        return [f"no exported notebooks under {root / 'book' / '_notebooks'}"]
    for path in paths:
        nb = json.loads(path.read_text(encoding="utf-8"))
        raw = []
        for cell in nb.get("cells", []):
            if cell.get("cell_type") == "markdown":
                raw += leftover("".join(cell.get("source", "")))
        if raw:
            failures.append(f"{path.relative_to(root)}: {len(raw)} raw MyST roles/directives, "
                            f"e.g. {raw[:3]}")
    return failures

CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]


def serve(root: Path):
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args, **kwargs):
            pass

    handler = functools.partial(Quiet, directory=str(root))
    httpd = socketserver.TCPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    return httpd, f"http://127.0.0.1:{httpd.server_address[1]}"


def main(build=Path("book/_build/html"), shots=Path("book/_build/screenshots")) -> int:
    build, shots = Path(build), Path(shots)
    if not (build / "index.html").exists():
        print(f"no built book at {build}: run `make book` first", file=sys.stderr)
        return 1
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        print("chromium not found (make test-browser installs Debian's chromium)", file=sys.stderr)
        return 1
    if not AXE_JS.exists():
        print(f"axe-core not found at {AXE_JS} (make test-browser installs it with npm)",
              file=sys.stderr)
        return 1
    shots.mkdir(parents=True, exist_ok=True)
    httpd, base = serve(build)
    pages = sorted(p.name for p in build.glob("*.html"))
    if os.environ.get("PAGES"):  # a quicker run over some pages: PAGES=intro,scorecard
        pages = [f"{p.removesuffix('.html')}.html" for p in os.environ["PAGES"].split(",")]
    failures, blocked, axe_counts = [], set(), {}
    soft = failures if STRICT else []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
        context = browser.new_context(viewport=VIEWPORT)

        def route(r):
            host = urlparse(r.request.url).hostname
            if host in ("127.0.0.1", "localhost") or r.request.url.startswith("data:"):
                return r.continue_()
            blocked.add(r.request.url)
            return r.abort()

        context.route("**/*", route)
        for name in pages:
            page, errors = open_page(context, f"{base}/{name}")
            n_math = wait_for_math(page, failures, name)
            if n_math:
                n_err = page.evaluate("document.querySelectorAll('mjx-merror').length")
                if n_err:
                    failures.append(f"{name}: {n_err} MathJax errors")
                sources = page.evaluate("Array.from(MathJax.startup.document.math)"
                                        ".map(m => m.math)")
                for tex in sources:
                    bad = ascii_words(tex)
                    if bad:
                        failures.append(f"{name}: ASCII inside math {bad} in "
                                        f"{tex.strip()[:90]!r}")
            broken = page.evaluate("Array.from(document.images).filter(i => !i.complete || "
                                   "i.naturalWidth === 0).map(i => i.src)")
            n_img = page.evaluate("document.images.length")
            if broken:
                failures.append(f"{name}: images that did not load: {broken}")
            if errors:
                failures.append(f"{name}: JavaScript errors: {errors}")
            for msg in page.evaluate(LAYOUT_JS, MIN_FIGURE_SCALE):
                failures.append(f"{name}: {msg}")
            for msg in page.evaluate(ENLARGE_JS):
                failures.append(f"{name}: {msg}")
            text = page.evaluate("document.querySelector('article')?.innerText || ''")
            for m in re.finditer(r"\bEqs?\.\s*\(?Eqs?\.", text):
                failures.append(f"{name}: doubled equation reference "
                                f"{text[max(0, m.start() - 40):m.end() + 8]!r}")
            if name == "scorecard.html":
                try:
                    page.wait_for_selector("table.dataTable tbody tr", timeout=30000)
                    for msg in page.evaluate(SCORECARD_JS):
                        soft.append(f"{name}: {msg}")
                except Exception as exc:  # noqa: BLE001 - reported as a failure
                    soft.append(f"{name}: the interactive table did not work: {exc}")
            for page_name, selector, shot in SHOTS:
                if page_name != name:
                    continue
                if selector:
                    if not page.query_selector(selector):
                        failures.append(f"{name}: no element {selector} for screenshot {shot}")
                        continue
                    page.evaluate("s => document.querySelector(s).scrollIntoView()", selector)
                else:
                    page.evaluate("window.scrollTo(0, 0)")
                page.wait_for_timeout(200)
                page.screenshot(path=str(shots / f"{shot}.png"), full_page=False)
            violations = run_axe(page)
            counts = {k: 0 for k in ("critical", "serious", "moderate", "minor")}
            for v in violations:
                counts[v["impact"] or "minor"] += len(v["nodes"])
                if v["impact"] in AXE_FAIL:
                    soft.append(f"{name}: axe {v['impact']} {v['id']} ({v['help']}) on "
                                    f"{len(v['nodes'])} element(s), e.g. {v['nodes'][:2]}")
            axe_counts[name] = {"counts": counts, "violations": violations}
            print(f"{name:28s} images {n_img:3d}  math {n_math:4d}  js errors {len(errors)}  "
                  f"axe " + " ".join(f"{k} {n}" for k, n in counts.items()))
            page.close()
        # the scorecard's permalinks: a claim's anchor scrolls its row into view and marks it
        page, errors = open_page(context, f"{base}/scorecard.html#claim-design.mass")
        try:
            page.wait_for_function("document.querySelector('tr.flexwing-target')", timeout=30000)
            rid = page.evaluate("document.querySelector('tr.flexwing-target').id")
            if rid != "claim-design.mass":
                soft.append(f"scorecard.html: the permalink marked row {rid!r}")
        except Exception as exc:  # noqa: BLE001 - reported as a failure
            soft.append(f"scorecard.html: the permalink #claim-design.mass marks no row: "
                            f"{exc}")
        page.close()
        context.close()
        phone = browser.new_context(viewport=PHONE, device_scale_factor=2, is_mobile=True,
                                    has_touch=True)
        phone.route("**/*", route)
        for name in pages:
            page, errors = open_page(phone, f"{base}/{name}")
            wait_for_math(page, failures, name)
            page.wait_for_timeout(300)
            for msg in page.evaluate(PHONE_JS, PHONE["width"]):
                soft.append(f"{name} at {PHONE['width']} px: {msg}")
            if name in CARD_PAGES:
                for msg in page.evaluate(CARDS_JS, PHONE["width"]):
                    soft.append(f"{name} at {PHONE['width']} px: {msg}")
                print("  " + "; ".join(page.evaluate("window.__flexwingCards || []")))
                cards = page.query_selector("table.flexwing-cards")
                if cards:
                    cards.scroll_into_view_if_needed()
                    shot = "phone-roots" if name == "scorecard.html" else f"phone-cards-{name[:-5]}"
                    page.screenshot(path=str(shots / f"{shot}.png"), full_page=False)
            for page_name, shot in PHONE_SHOTS:
                if page_name == name:
                    page.evaluate("window.scrollTo(0, 0)")
                    page.screenshot(path=str(shots / f"{shot}.png"), full_page=False)
                    soft.extend(f"{name} at {PHONE['width']} px: {msg}"
                                for msg in check_enlarge(page, shots / f"phone-enlarged-{shot[6:]}.png"))
            page.close()
        if "scorecard.html" in pages:  # a permalink on a phone, to a card far down the table
            # (where a floating header would be drawn): the card it opens is not covered
            page, errors = open_page(phone, f"{base}/scorecard.html#claim-flight.improvement")
            try:
                page.wait_for_function("document.querySelector('tr.flexwing-target')",
                                       timeout=30000)
                page.wait_for_timeout(500)
                msg = page.evaluate(PERMALINK_JS)
                if msg:
                    soft.append(f"scorecard.html at {PHONE['width']} px: {msg}")
                page.screenshot(path=str(shots / "phone-permalink.png"), full_page=False)
            except Exception as exc:  # noqa: BLE001 - reported as a failure
                soft.append(f"scorecard.html at {PHONE['width']} px: the permalink "
                            f"#claim-flight.improvement marks no row: {exc}")
            page.close()
        phone.close()
        page = browser.new_page()
        page.route("**/*", route)
        page.goto(f"{base}/search.html?q=Cauchy", wait_until="load", timeout=120000)
        try:
            page.wait_for_function("document.querySelectorAll('#search-results li').length > 0",
                                   timeout=30000)
            hits = page.evaluate("document.querySelectorAll('#search-results li').length")
            print(f"search 'Cauchy': {hits} results")
        except Exception as exc:  # noqa: BLE001 - reported as a failure
            failures.append(f"search page found no result for 'Cauchy': {exc}")
        browser.close()
    httpd.shutdown()
    (shots / "axe.json").write_text(json.dumps(axe_counts, indent=1) + "\n")
    if blocked:
        print(f"blocked {len(blocked)} off-machine requests (network off): "
              f"{sorted(blocked)[:5]}")
    failures += check_notebooks(build.resolve().parent.parent.parent)
    names = [s[2] for s in SHOTS] + [s[1] for s in PHONE_SHOTS] + \
        ["phone-roots", "phone-permalink"] + ["phone-enlarged-" + s[1][6:] for s in PHONE_SHOTS]
    print(f"screenshots in {shots}: "
          f"{', '.join(n + '.png' for n in names if (shots / (n + '.png')).exists())}")
    if soft is not failures:
        for f in soft:
            print("WARN", f, file=sys.stderr)
    for f in failures:
        print("FAIL", f, file=sys.stderr)
    bad_pages = {f.split(":")[0].split(" at ")[0] for f in failures}
    print(f"{len(pages) - len(bad_pages & set(pages))} pages passed, "
          f"{len(failures)} failure(s) on {len(bad_pages)} page(s) or notebook(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
