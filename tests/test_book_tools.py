"""The book's tools: the bibliography converter, the API page's docstring escaping, the
author-year labels."""

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "book" / "_ext"))


def test_bib_entries_are_typed_and_clean():
    import make_bib

    art = make_bib.entry("Alben2008", "Alben S.\n\\newblock Optimal flexibility.\n"
                         "\\newblock J Fluid Mech. 2008;614:355--380.")
    assert art.startswith("@article{Alben2008") and "journal = {J Fluid Mech}" in art
    assert "volume = {614}" in art and "pages = {355--380}" in art
    assert art.count("{2008}") == 1  # the year is a field, once
    ed = make_bib.entry("Green1995", "Green SI, editor.\n\\newblock Fluid Vortices.\n"
                        "\\newblock Kluwer Academic Publishers; 1995.")
    assert "editor = {Green, S. I.}" in ed and "author" not in ed and ed.startswith("@book")
    tex = make_bib.entry("K", "Kowarik I, S{\\\"a}umel I.\n\\newblock Flora: \\textit{Ailanthus"
                         " altissima}.\n\\newblock Perspect plant ecol. 2007;7:207--237.")
    assert "\\textit" not in tex and "Ailanthus altissima" in tex and "Säumel" in tex


def test_committed_bibliography_has_no_raw_tex_and_one_year_each():
    bib = (ROOT / "book" / "references.bib").read_text(encoding="utf-8")
    assert "\\textit" not in bib and "{editor}" not in bib and "howpublished = {J " not in bib
    for block in bib.split("\n@")[1:]:
        years = re.findall(r"^\s*year = \{(\d{4})\}", block, re.M)
        assert len(years) <= 1, block[:60]


def test_author_year_labels():
    from bibstyle import author_year
    from pybtex.database import Entry, Person

    e = Entry("article", fields={"year": "2014"},
              persons={"author": [Person("Lucas, K. N."), Person("Johnson, N."),
                                  Person("others")]})
    assert author_year(e) == "Lucas et al., 2014"
    two = Entry("article", fields={"year": "2002"},
                persons={"author": [Person("Alben, S."), Person("Shelley, M.")]})
    assert author_year(two) == "Alben and Shelley, 2002"


def test_docstring_bars_are_escaped_outside_literals():
    from docstrings import escape_bars

    lines = ["until |z + H| < ``|tol|``", "tree::", "", "    |- HingeFolded", "back |x|"]
    out = escape_bars(lines)
    assert out[0] == r"until \|z + H\| < ``|tol|``"
    assert out[3] == "    |- HingeFolded" and out[4] == r"back \|x\|"


def test_api_shows_defaults_by_name():
    import sphinx.util.inspect as si
    from docstrings import _short_description

    from flexwing.paper.constants import PAPER

    describe = _short_description(si.object_description)
    assert describe(PAPER) == "PAPER"
    assert describe(PAPER.materials) == "Materials(…)"
    assert describe(0.5) == "0.5"


def test_chapters_glue_through_flexwing_book():
    """myst_nb's glue writes outputs plain JupyterLab cannot render; flexwing.present.book's glue
    helpers write them only during the book build."""
    for md in (ROOT / "book").glob("*.md"):
        assert "from myst_nb" not in md.read_text(encoding="utf-8"), md.name


FORK_CHECK = r'''
import json, os, re, sys
sys.path.insert(0, sys.argv[1])
import forked_kernels as fk
import nbformat
from jupyter_cache.executors.utils import single_nb_execution

def notebook(cells):
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nb.cells = [nbformat.v4.new_code_cell(c) for c in cells]
    return nb

CELLS = ["import sys; print('flexwing.present.figures' in sys.modules)",  # imported yet?
         "import matplotlib.pyplot as plt\nfrom flexwing.paper import designs\n"
         "print(designs.control().mass)",
         "fig, ax = plt.subplots(figsize=(2, 1)); ax.plot([0, 1], [1, 0]);",
         "from IPython.display import Markdown; Markdown('**x = 1**')",
         "import matplotlib; matplotlib.get_backend()"]

def run(cells, forked):
    nb = notebook(cells)
    kw = {"kernel_manager_class": fk.ForkedKernelManager} if forked else {}
    res = single_nb_execution(nb, cwd=None, timeout=120, allow_errors=False, **kw)
    outs = [[json.dumps({k: v for k, v in o.items() if k != "execution_count"},
                        sort_keys=True) for o in c.outputs] for c in nb.cells]
    return outs, res.err is not None

fk.preload()
plain, _ = run(CELLS, False)
forked, err = run(CELLS, True)
_, fails = run(["x = 1", "raise ValueError('boom')"], True)
# one ordinary kernel (the costly one to start) and two forked: the first cell tells whether
# flexwing was imported before it ran, the others must show the same outputs
print(json.dumps({"same": plain[1:] == forked[1:], "err": err, "fails": fails,
                  "forked": forked, "preloaded": [plain[0], forked[0]]}))
'''


def test_forked_kernels_give_the_outputs_of_ordinary_kernels(tmp_path):
    """tools/forked_kernels.py: a kernel forked from a process that has imported flexwing shows
    the same outputs (text, the inline figure, rich display, matplotlib's backend) as a kernel
    started the usual way, in a process of its own, and an error in a cell is reported."""
    import json
    import subprocess

    import forked_kernels

    if not forked_kernels.available():
        import pytest

        pytest.skip("no os.fork on this platform")
    script = tmp_path / "fork_check.py"
    script.write_text(FORK_CHECK)
    import os

    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}  # the kernel's own backend
    run = subprocess.run([sys.executable, str(script), str(ROOT / "tools")], capture_output=True,
                         text=True, timeout=300, env=env)
    assert run.returncode == 0, run.stderr[-2000:]
    out = json.loads(run.stdout.strip().splitlines()[-1])
    assert out["same"] and not out["err"], out["forked"]
    assert out["fails"]  # the ValueError reached the notebook client
    texts = " ".join(" ".join(c) for c in out["forked"])
    assert "image/png" in texts and "backend_inline" in texts
    plain, forked = out["preloaded"]  # the forked kernel had flexwing before its first cell
    assert "False" in plain[0] and "True" in forked[0]


def test_the_api_pages_are_current_and_in_the_table_of_contents(tmp_path):
    """One API page per layer, written by tools/api_modules.py exactly as committed, each in
    book/_toc.yml, and every public module of the package on one of them."""
    import api_modules
    import yaml

    api_modules.main(tmp_path)
    for page in api_modules.pages():
        committed = (ROOT / "book" / f"{page}.md").read_text(encoding="utf-8")
        assert (tmp_path / f"{page}.md").read_text(encoding="utf-8") == committed, page
    toc = yaml.safe_load((ROOT / "book" / "_toc.yml").read_text(encoding="utf-8"))
    listed = set()
    for part in toc["parts"]:
        for ch in part["chapters"]:
            listed.add(ch["file"])
            listed.update(s["file"] for s in ch.get("sections", []))
    assert set(api_modules.pages()) <= listed
    text = "".join((tmp_path / f"{p}.md").read_text(encoding="utf-8")
                   for p in api_modules.pages())
    for name in api_modules.modules():
        assert f".. automodule:: flexwing.{name}\n" in text, name



def _api_docs(path: Path):
    """(line, text) of every docstring and ``#:`` comment of a module's source, as the API
    page shows them."""
    import ast

    src = path.read_text(encoding="utf-8")
    for node in ast.walk(ast.parse(src)):
        if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant) \
                and isinstance(node.value.value, str):
            import inspect

            yield node.lineno, inspect.cleandoc(node.value.value)
    for i, line in enumerate(src.splitlines(), 1):
        m = re.search(r"#:\s?(.*)$", line)
        if m:
            yield i, m.group(1)


def test_docstring_math_is_typeset_in_the_api_a_reader_meets_most():
    from docstrings import TYPESET_LAYERS, ascii_math

    # the detector sees a formula left in plain text, and not a typeset or quoted one
    assert ascii_math("so  V_g = sqrt(2 rho_s g h / rho)  (Experimental Design)")
    assert ascii_math("the pressure rho V^2/2 acts") and ascii_math("with a ~ g, and dv/dt")
    assert ascii_math("#: rotational lift F_R = kR thetadot v_perp")
    assert not ascii_math(r"so :math:`V_g = \sqrt{2 \rho_s g h / \rho}` (``rho_s`` in code)")
    assert not ascii_math('family: "flexible_tips" or "base", the paper\'s "43 ± 1 deg"')
    assert not ascii_math("State::\n\n    y = [x, z, theta]\n\nback in prose.")
    assert ascii_math("State::\n\n    y = [x, z, theta]\n\nback in prose, theta.")
    left = []
    for layer in TYPESET_LAYERS:
        for path in sorted((ROOT / "flexwing" / layer).glob("*.py")):
            if path.name.startswith("_") and path.name != "__init__.py":
                continue  # private (generated) modules have no API entry
            for line, doc in _api_docs(path):
                left += [f"{path.relative_to(ROOT)}:{line}: {hit}" for hit in ascii_math(doc)]
    assert not left, ("formulas left in plain text (write them as :math:`...`):\n"
                      + "\n".join(left[:30]))


def test_a_wide_table_can_ask_to_be_cards_on_a_phone(monkeypatch):
    """md_table's ``cards`` gives the table the class the phone's card layout reads
    (flexwing.css, flexwing.js), beside ``compact``; without either, no class line."""
    import pandas as pd

    from flexwing.present import tables

    monkeypatch.setenv("FLEXWING_BOOK_BUILD", "1")
    df = pd.DataFrame({"id": ["a", "b"], "value": [1.0, 2.0]})
    both = tables.md_table(df, "Two rows.", "tbl-x", compact=True, cards=True).data
    assert ":class: flexwing-compact flexwing-cards\n" in both
    assert ":class: flexwing-cards\n" in tables.md_table(df, "Two rows.", "tbl-x", cards=True).data
    assert ":class:" not in tables.md_table(df, "Two rows.", "tbl-x").data
