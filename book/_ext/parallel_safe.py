"""Let Sphinx read and write the book's pages on every core.

Sphinx reads (and writes) the pages in parallel only when every loaded extension declares that
safe; three of the book's extensions do not say either way, so Sphinx falls back to one core
(and under ``-W`` its warning fails the build). flexwing vouches for them here, each for its
reason, checked against its source (the versions pinned in environment.txt):

* ``sphinx_multitoc_numbering`` replaces the section numbering, which Sphinx runs once in the
  main process after all pages are read and merged; it keeps no data of its own per page.
* ``sphinx-mathjax-offline`` only copies MathJax's files when the build has finished.
* ``sphinx_jupyterbook_latex`` sets its options on the environment when the builder starts
  (before the reading processes fork, which inherit them) and its transforms act in the LaTeX
  builder only.

The build itself (``tools/build_book.py``) asks for one process per core. Under ``-W`` an
extension added later that does not declare itself fails the build ("doing serial read").
"""

from __future__ import annotations

#: The extensions vouched for (see above); any other undeclared one still makes Sphinx warn.
VOUCHED = ("sphinx_multitoc_numbering", "sphinx-mathjax-offline", "sphinx_jupyterbook_latex")


def _vouch(app) -> None:
    for name in VOUCHED:
        if name in app.extensions:
            app.extensions[name].parallel_read_safe = True


def setup(app):
    app.connect("builder-inited", _vouch)  # every extension is loaded by then
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
