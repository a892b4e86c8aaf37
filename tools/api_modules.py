"""Write the API reference: one page per layer of the flexwing package (book/api_LAYER.md) and
an overview page (book/api.md) that lists the layers and documents the entry points.

Run by ``make book`` before the build, so that a module added to a layer's folder appears on
its layer's page without anyone editing it (the generated pages are committed too). The layers
are the package's folders, in the order data flows through them (``LAYERS``, the same list the
layer test reads); within a layer, modules are listed alphabetically. Private modules
(``_name``) are left out. The pages must be listed in book/_toc.yml (the test
tests/test_book_tools.py checks that the table of contents has each of them).

Usage: python tools/api_modules.py [BOOK_FOLDER]
"""

import ast
import pkgutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
from import_graph import LAYERS  # noqa: E402

#: Entry points at the package's top, documented on the overview page.
TOP = ["cli", "prefill", "bench"]
SKIP = {"__main__"}


def layer_modules(layer: str) -> list[str]:
    """The public modules of one layer folder, alphabetically (``layer.module``)."""
    found = pkgutil.iter_modules([str(ROOT / "flexwing" / layer)])
    return [f"{layer}.{m.name}" for m in sorted(found, key=lambda m: m.name)
            if not m.ispkg and not m.name.startswith("_")]


def top_modules() -> list[str]:
    """The public modules at the package's top: ``TOP`` first, then any other."""
    top = [m.name for m in pkgutil.iter_modules([str(ROOT / "flexwing")])
           if not m.ispkg and not m.name.startswith("_") and m.name not in SKIP]
    return [m for m in TOP if m in top] + sorted(set(top) - set(TOP))


def modules() -> list[str]:
    """Every public module, layer by layer, then the entry points."""
    return [m for layer in LAYERS for m in layer_modules(layer)] + top_modules()


def pages() -> list[str]:
    """The names of the generated pages (without .md), overview first."""
    return ["api"] + [f"api_{layer}" for layer in LAYERS]


def _summary(layer: str) -> str:
    """What the layer holds, from its package docstring (the words before the first colon)."""
    init = ROOT / "flexwing" / layer / "__init__.py"  # read, not imported (3 s of imports)
    doc = " ".join((ast.get_docstring(ast.parse(init.read_text("utf8"))) or layer).split())
    return doc.split(": ", 1)[0].rstrip(".")


def _section(name: str) -> str:
    """A module's section, headed by its own name (the page's title names its layer: a heading
    of the full dotted name in code type is wider than a phone's screen)."""
    return (f"## `{name.rpartition('.')[2]}`\n\n```{{eval-rst}}\n.. automodule:: flexwing.{name}\n"
            "   :members:\n```\n")


def _layer_page(layer: str) -> str:
    head = (f"# API: `flexwing.{layer}`\n\n"
            f"```{{eval-rst}}\n.. automodule:: flexwing.{layer}\n   :members:\n```\n\n"
            "One of the package's layers, listed in the order data flows on the "
            "{doc}`overview <api>`; its modules import only from this layer and those "
            "before it. Generated from the docstrings by `tools/api_modules.py`; each section "
            "opens with the module's physics and sign conventions, and signatures show defaults "
            "by name (`paper=PAPER`), as they are written in the source.\n")
    return "\n".join([head] + [_section(m) for m in layer_modules(layer)])


def _overview() -> str:
    rows = "\n".join(f"{i + 1}. {{doc}}`flexwing.{layer} <api_{layer}>`: {_summary(layer)}."
                     for i, layer in enumerate(LAYERS))
    head = ("# API reference\n\n"
            "The `flexwing` package is split into layers, one folder each, listed here in the "
            "order data flows through them. A module imports only from its own layer and the "
            "layers before it, a rule that `tests/test_layers.py` checks on every import of "
            "the source, including imports inside functions. Each layer has its own page, "
            "generated from the docstrings by `tools/api_modules.py`.\n\n" + rows + "\n\n"
            "The entry points sit above every layer: the command line (`python -m flexwing`), "
            "the study-cache prefill (`make prefill`) and the benchmark (`make bench`).\n")
    return "\n".join([head] + [_section(m) for m in top_modules()])


def _write(path: Path, text: str) -> None:
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def main(book=ROOT / "book") -> int:
    book = Path(book)
    _write(book / "api.md", _overview())
    for layer in LAYERS:
        _write(book / f"api_{layer}.md", _layer_page(layer))
    print(f"API pages: {len(pages())} pages, {len(modules())} modules")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
