"""Accessibility fixes the theme and docutils leave to the book (checked by axe-core in
tools/browser_check.py).

* Every figure's image gets alternative text that says what it shows: the alt text the chapter
  gives (``mystnb: image: alt:`` in the cell's metadata, or ``:alt:`` of a figure directive),
  else its caption up to the provenance note ("Made by ..."), instead of the file name that
  Sphinx writes for an image without one (a hash, for a notebook output). An image that is
  neither given alt text nor captioned fails the build, so that no figure is left unnamed.
* Citations: docutils marks each entry of a citation list ``role="doc-biblioentry"``, a role
  ARIA 1.2 deprecates, inside a ``role="list"`` whose children must then be list items; the
  entries become ``role="listitem"``.
* A hidden code cell's toggle: myst-nb names its ``<summary>`` "Toggle hidden content" while it
  shows "Show code cell source", so a voice user saying what they see does not reach it (WCAG
  2.5.3, axe's label-content-name-mismatch); the label is dropped and the visible text is the
  name.
* Long code names (``flexwing.present.figures_added_mass.control_comparison()`` in a caption's
  "Made by" note) get a line-break opportunity (``<wbr>``) after each dot and underscore, so that
  on a phone they wrap at those points instead of running past the column (flexwing.css lets
  the theme's one-line ``span.pre`` wrap).
* The sidebar's expand buttons: the theme's ``<summary>`` holds only a chevron icon and has no
  name at all (axe's summary-name); each is named after the entry it opens ("Sections of API
  reference"), in the navigation HTML the theme generates for every page.
"""

from __future__ import annotations

import re

from docutils import nodes
from sphinx.util import logging

logger = logging.getLogger(__name__)

#: where a caption stops describing the figure and starts saying what made it
_PROVENANCE = re.compile(r"\s*(Made by\b|Computed by\b).*$", re.S)
#: longest alt text kept from a caption (screen readers read it all; the caption follows)
MAX_ALT = 300


def _is_file_name(alt: str, uri: str) -> bool:
    return not alt or alt == uri or bool(re.fullmatch(r"[\w/.-]*\.(png|svg|jpe?g|gif)", alt))


def alt_from_caption(text: str) -> str:
    """A figure's caption as alternative text: whitespace folded, the provenance note dropped,
    cut at a sentence end (or a word) before :data:`MAX_ALT` characters."""
    text = _PROVENANCE.sub("", " ".join(text.split())).strip()
    if len(text) <= MAX_ALT:
        return text
    cut = text[:MAX_ALT]
    end = max(cut.rfind(". "), cut.rfind("; "), cut.rfind(": "))
    return (cut[:end + 1] if end > MAX_ALT // 3 else cut.rsplit(" ", 1)[0] + " …").strip()


def _doctree_resolved(app, doctree, docname):
    for img in doctree.findall(nodes.image):
        uri = img.get("uri", "")
        if not _is_file_name(img.get("alt", ""), uri):
            continue
        fig = img.parent
        while fig is not None and not isinstance(fig, nodes.figure):
            fig = fig.parent
        caption = next(iter(fig.findall(nodes.caption)), None) if fig is not None else None
        if caption is not None:
            img["alt"] = alt_from_caption(caption.astext())
        elif uri.startswith(("http", "data:")) or img.get("classes") == ["no-alt"]:
            continue
        else:
            logger.warning(f"image {uri} in {docname} has neither alt text nor a caption; give "
                           "it one (mystnb: image: alt: ...) or a figure caption",
                           location=img)


#: myst-nb's toggle of a hidden cell: an aria-label that is not the text it shows
_HIDE_CELL_SUMMARY = '<summary aria-label="Toggle hidden content">'
#: a code name's text in the theme's markup; only names longer than this get break points
_PRE = re.compile(r'(<span class="pre">)([^<]*)(</span>)')
MIN_BREAK = 10


def break_code_names(body: str) -> str:
    """Every long code name of ``body`` with ``<wbr>`` after its dots and underscores."""
    def wbr(m):
        text = m.group(2)
        if len(text) <= MIN_BREAK or not re.search(r"[._]", text):
            return m.group(0)
        return m.group(1) + re.sub(r"([._])(?=[\w(])", r"\1<wbr>", text) + m.group(3)

    return _PRE.sub(wbr, body)


#: an image of the page's body that Sphinx copied into _images (a figure, a cell's output)
_IMG = re.compile(r'<img\b[^>]*\bsrc="((?:\.\./)*_images/[^"]+)"[^>]*>')
_OPEN_LINK = re.compile(r'<a\b[^>]*>\s*$')


def enlarge_links(body: str) -> str:
    """Every body image that is not already a link wrapped in a link to its own full-size
    file (``<a class="flexwing-enlarge" href=...>``)."""
    out, last = [], 0
    for m in _IMG.finditer(body):
        before = body[max(last, m.start() - 300):m.start()]
        link = _OPEN_LINK.search(before)
        if link:  # an image with a link of its own (Sphinx's image-reference): that link enlarges
            tag = link.group(0)
            if "flexwing-enlarge" not in tag and 'class="' in tag:
                start = m.start() - len(before) + link.start()
                out.append(body[last:start] + tag.replace('class="', 'class="flexwing-enlarge ', 1))
                last = start + len(tag)
            continue
        out.append(body[last:m.start()])
        out.append(f'<a class="flexwing-enlarge" href="{m.group(1)}" '
                   f'title="Enlarge: the full-size image">{m.group(0)}</a>')
        last = m.end()
    out.append(body[last:])
    return "".join(out)


def name_nav_toggles(nav):
    """The sidebar's navigation (the theme's BeautifulSoup tree, or its HTML) with every
    nameless expand button (``<summary>`` holding only the chevron) named after the entry it
    opens."""
    from bs4 import BeautifulSoup

    soup = BeautifulSoup(nav, "html.parser") if isinstance(nav, str) else nav
    for li in soup.select("li.has-children"):
        link = li.find("a", recursive=False)
        summary = li.select_one(":scope > details > summary")
        if link is not None and summary is not None and not summary.get_text(strip=True):
            summary["aria-label"] = f"Sections of {link.get_text(' ', strip=True)}"
    return str(soup) if isinstance(nav, str) else soup


def _page_context(app, pagename, templatename, context, doctree):
    body = context.get("body")
    if body and 'role="doc-biblioentry"' in body:
        body = context["body"] = body.replace('role="doc-biblioentry"', 'role="listitem"')
    if body and _HIDE_CELL_SUMMARY in body:
        body = context["body"] = body.replace(_HIDE_CELL_SUMMARY, "<summary>")
    if body and '<span class="pre">' in body:
        body = context["body"] = break_code_names(body)
    if body and "_images/" in body:
        context["body"] = enlarge_links(body)
    toctree = context.get("generate_toctree_html")
    if callable(toctree) and not getattr(toctree, "_flexwing_named", False):
        def generate_toctree_html(*args, **kwargs):
            return name_nav_toggles(toctree(*args, **kwargs))

        generate_toctree_html._flexwing_named = True
        context["generate_toctree_html"] = generate_toctree_html


def setup(app):
    app.connect("doctree-resolved", _doctree_resolved)
    # after the theme's handler (priority 500), which puts generate_toctree_html in the context
    app.connect("html-page-context", _page_context, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
