"""Resolve ``{numref}`` without unpickling the target page once per reference.

Sphinx (7.4) resolves every ``{numref}`` by unpickling the *whole* doctree of the page that
holds the target (``env.get_doctree``), only to look up one node by its id. This book has some
300 such references (the front page's findings, the paper-to-book map, the scorecard's links and
the chapters' own), many into the spanwise chapter, whose doctree carries the 2.5 MB
animation: about a third of a full build went into unpickling the same few pages again and
again.

Here each page is unpickled once per write phase for this read-only lookup, and the copy is
dropped when the build finishes. The pages written are not affected: they are still read and
resolved by Sphinx itself, and the numbers come from the same ``get_fignumber`` as before.
"""

from __future__ import annotations

from sphinx.domains.std import StandardDomain

_DOCTREES: dict[str, object] = {}


def _clear(*_args) -> None:
    _DOCTREES.clear()


def setup(app):
    original = StandardDomain._resolve_numref_xref

    def resolve_numref(self, env, fromdocname, builder, typ, target, node, contnode):
        read = type(env).get_doctree

        def cached(docname):
            if docname not in _DOCTREES:
                _DOCTREES[docname] = read(env, docname)
            return _DOCTREES[docname]

        env.get_doctree = cached  # this lookup only: an attribute shadowing the method
        try:
            return original(self, env, fromdocname, builder, typ, target, node, contnode)
        finally:
            del env.get_doctree

    StandardDomain._resolve_numref_xref = resolve_numref
    app.connect("env-updated", _clear)  # the pages were read again: forget the old copies
    app.connect("build-finished", _clear)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": False}
