"""Build the book with jupyter-book on every core: ``python tools/build_book.py build book ...``
takes the arguments of ``jupyter-book build`` (the Makefile passes ``-W -n --keep-going``).

Jupyter Book 1's command line has no option for Sphinx's parallel build, though its
``build_sphinx`` takes ``jobs``; this runs the same command with ``jobs`` = the number of cores
(``FLEXWING_BOOK_JOBS`` overrides it; 1 is the plain serial build). Sphinx then reads the pages
in worker processes and writes them in chunks, with every extension declared safe for it
(``book/_ext/parallel_safe.py`` vouches for the three that do not say); under ``-W`` a
newly added extension that does not declare it fails the build instead of quietly building on
one core. The pages are the same as from the serial build (checked byte for byte, the
footer's "local changes" aside, when this was introduced).
"""

from __future__ import annotations

import functools
import os
import sys


def jobs() -> int:
    """Worker processes for Sphinx: ``FLEXWING_BOOK_JOBS`` or the number of cores."""
    raw = os.environ.get("FLEXWING_BOOK_JOBS", "")
    if not raw:
        return os.cpu_count() or 1
    if not raw.isdigit() or int(raw) < 1:
        raise SystemExit(f"FLEXWING_BOOK_JOBS = {raw!r}: give a whole number of processes, 1 or "
                         "more (1 builds on one core)")
    return int(raw)


def main() -> int:
    import jupyter_book.sphinx
    from jupyter_book.cli.main import main as cli

    # the command imports build_sphinx from this module when it runs
    jupyter_book.sphinx.build_sphinx = functools.partial(jupyter_book.sphinx.build_sphinx,
                                                         jobs=jobs())
    return cli()


if __name__ == "__main__":
    sys.exit(main())
