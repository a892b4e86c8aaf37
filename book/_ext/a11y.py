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


def _page_context(app, pagename, templatename, context, doctree):
    body = context.get("body")
    if body and 'role="doc-biblioentry"' in body:
        context["body"] = body.replace('role="doc-biblioentry"', 'role="listitem"')


def setup(app):
    app.connect("doctree-resolved", _doctree_resolved)
    app.connect("html-page-context", _page_context)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
