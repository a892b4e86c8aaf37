"""The book's prose carries no typed number that a computation should supply, and the numbers
it glues agree with the tables they describe.

1. Every digit left in a chapter's prose, after removing code cells, math, MyST roles (glue,
   numref, doc, cite, eq), inline code, quotations and references to the paper's own figures
   and tables, must be a number the paper prints (any number in ``data/claims.toml``'s values,
   printed forms or quotes: the book may quote the paper) or one of ``ALLOWED``.
2. For the statements that cite a table, the chapter's glue cell is executed with a recording
   ``glue`` and each glued value is compared with the table's own cell, computed by the
   function that draws the table.
"""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parent.parent / "book"
CLAIMS = Path(__file__).resolve().parent.parent / "data" / "claims.toml"

#: Typed numbers that are neither computed nor the paper's, with why (chapter, number).
ALLOWED = {
    ("intro.md", "3.11"): "the Python version in the rerun instructions",
    ("calibration.md", "95"): "the level of every band, a convention (95 %)",
    ("central_claim.md", "95"): "the calibration's band level, a convention (95 %)",
    ("scorecard.md", "95"): "the calibration's band level, a convention (95 %)",
    ("added_mass.md", "2005"): "APW 2005b: the year and letter that tell APW's two papers apart",
}
#: A single-digit integer matches some number of the paper too easily, so each one typed in
#: prose is listed here with what it quotes (chapter, digit).
SMALL_OK = {
    ("central_claim.md", "1"): "the tunnel's V = 1 m/s; the paper's 43 ± 1 deg",
    ("central_claim.md", "2"): "the tunnel's V = 2 m/s",
    ("chordwise.md", "2"): "the paper's 2 deg transient criterion",
    ("chordwise.md", "4"): "the paper's transition at I* ~ 4",
    ("notes.md", "1"): "the control's quoted 1 m range",
    ("rigid.md", "1"): "the control's quoted 1 m range",
    ("scaling.md", "1"): "a pressure coefficient of 1; a moment ratio of 1",
    ("scorecard.md", "1"): "a derived/printed ratio of 1: the two expressions agree",
    ("tunnel.md", "1"): "the tunnel's V = 1 m/s",
    ("tunnel.md", "2"): "the tunnel's V = 2 m/s",
}
NUMBER = re.compile(r"(?<![A-Za-z_\d.])\d+(?:\.\d+)?")


def _paper_numbers() -> set[float]:
    data = tomllib.loads(CLAIMS.read_text())
    out: set[float] = set()

    def add(v):
        if isinstance(v, bool):
            return
        if isinstance(v, int | float):
            out.add(round(float(v), 9))
        elif isinstance(v, str):
            for m in NUMBER.finditer(v.replace("\u2212", "-")):
                out.add(round(float(m.group()), 9))
        elif isinstance(v, list):
            for x in v:
                add(x)

    for c in data["claim"]:
        for key in ("value", "low", "high", "printed", "quote"):
            if key in c:
                add(c[key])
    return out


def prose(src: str) -> str:
    """The prose of a MyST chapter: no front matter, code cells, directives or math."""
    src = re.sub(r"\A---\n.*?\n---\n", "", src, flags=re.S)
    lines, fence = [], None
    for line in src.split("\n"):
        m = re.match(r"^\s*(`{3,}|:{3,})(.*)$", line)
        if fence is None and m:
            fence = m.group(1)
            if m.group(2).startswith("{admonition}"):
                fence = ("keep", fence)  # an admonition's body is prose
            continue
        if fence is not None:
            closing = fence[1] if isinstance(fence, tuple) else fence
            if line.strip() == closing:
                fence = None
            elif isinstance(fence, tuple) and not line.lstrip().startswith(":"):
                lines.append(line)
            continue
        lines.append(line)
    text = "\n".join(lines)
    text = re.sub(r"\$\$.*?\$\$", " ", text, flags=re.S)
    text = re.sub(r"\$[^$]+\$", " ", text)
    text = re.sub(r"\{[a-z:-]+\}`[^`]*`", " ", text)  # roles: glue, numref, doc, cite, eq, ...
    text = re.sub(r"`[^`]*`", " ", text)  # inline code
    text = re.sub(r"\"[^\"]*\"|“[^”]*”", " ", text)  # quotations of the paper
    text = re.sub(r"^\([A-Za-z0-9_-]+\)=$", " ", text, flags=re.M)  # labels
    text = re.sub(r"^\s*\d+\.\s", " ", text, flags=re.M)  # numbered-list markers
    text = re.sub(r"\b(?:Figures?|Fig\.|Tables?|Eq\.)\s*\d+(?:\([a-z](?:[,-]\s*[a-z])*\))?"
                  r"(?:\s*\([a-z](?:[,-]\s*[a-z])*\))?", " ", text)
    text = re.sub(r"\b\d+\([a-z](?:[,-]\s*[a-z])*\)", " ", text)  # "6(b)" after "Figure 6(a),"
    text = re.sub(r"\b1/m\b", " ", text)  # the unit 1/m
    return text


def typed_numbers(name: str, src: str, paper: set[float]) -> list[str]:
    bad = []
    for m in NUMBER.finditer(prose(src)):
        tok = m.group()
        if (name, tok) in ALLOWED:
            continue
        if re.fullmatch(r"\d", tok):
            if (name, tok) not in SMALL_OK:
                bad.append(tok)
            continue
        if round(float(tok), 9) in paper:
            continue
        bad.append(tok)
    return bad


def test_the_scanner_catches_a_typed_number_and_spares_glue_math_and_quotes():
    paper = {43.0}
    src = ("Some prose {glue:text}`x:.2f` and $a = 12$ and `code 7` and \"quoted 8\" and the "
           "paper's 43° in Figure 6(c), Table 1; but 0.615 m was typed.\n```{code-cell}\n"
           "glue('x', 0.615)\n```\n")
    assert typed_numbers("x.md", src, paper) == ["0.615"]
    assert typed_numbers("x.md", "they agree to 4 % here", {4.0}) == ["4"]


def test_no_number_is_typed_in_the_prose():
    paper = _paper_numbers()
    found = {}
    for f in sorted(BOOK.glob("*.md")):
        bad = typed_numbers(f.name, f.read_text(), paper)
        if bad:
            found[f.name] = bad
    assert not found, ("numbers typed in prose that are neither glued nor the paper's: "
                       f"{found}; glue them from the computation, or add a reason to ALLOWED")


def test_allow_list_is_short_and_used():
    assert len(ALLOWED) <= 5
    for (name, tok), why in (ALLOWED | SMALL_OK).items():
        assert why
        assert tok in prose((BOOK / name).read_text()), (name, tok)


# ------------------------------------------------------------ glued numbers against tables
def glued(chapter: str, monkeypatch) -> dict:
    """Run the chapter's first glue cell with a recording glue; return {name: value}."""
    import flexwing.present.book

    values: dict = {}
    monkeypatch.setattr(flexwing.present.book, "glue",
                        lambda name, v, *a, **kw: values.__setitem__(name, v))
    src = (BOOK / chapter).read_text()
    cell = next(m.group(1) for m in re.finditer(
        r"```\{code-cell\} ipython3\n:tags: \[(?:hide-input|remove-cell)\]\n(.*?)\n```", src,
        flags=re.S) if "glue(" in m.group(1))
    exec(compile(cell, chapter, "exec"), {"__name__": "chapter"})
    return values


def test_designs_prose_matches_table_1(monkeypatch):
    from flexwing.paper import designs
    from flexwing.present import figures

    g = glued("designs.md", monkeypatch)
    t = figures.design_table()
    fam = {f: figures.FAMILY_WORDS[f] for f in designs.FAMILIES}
    ratio = t["L_r/L or W_r/W"]
    tips = t[t["family"] == fam["flexible_tips"]]
    row = tips[ratio[tips.index] == f"{g['lam_min_span']:g}"]
    assert g["h_r_max"] == pytest.approx(float(row["h_r (mm)"].iloc[0]))
    assert g["h_r_max"] == pytest.approx(t["h_r (mm)"].max())  # the thickest region
    def contrast(w):  # the prose's closed form of I(thick edges) / I(thick middle)
        return (7 - 6 * w + 2 * w * w) / (1 + 2 * w * w)

    for w in designs.TABLE1_CHORDWISE_RATIOS:  # the printed form against Table 1's columns
        I_e = t[(t["family"] == fam["thick_edges"]) & (ratio == f"{w:g}")]
        I_m = t[(t["family"] == fam["thick_middle"]) & (ratio == f"{w:g}")]
        assert float(I_e["I/(ρLW⁴)"].iloc[0]) / float(I_m["I/(ρLW⁴)"].iloc[0]) == \
            pytest.approx(contrast(w), rel=2e-3)  # the table prints 3 digits
    assert g["I_range_built"] == pytest.approx(contrast(g["wr_built"]))
    assert g["I_limit"] == pytest.approx(7)
    ones = t[(ratio == "1") | (ratio == "—")]
    assert len(ones) == 5
    assert ones["Cy"].to_numpy() == pytest.approx([g["Cy_control"]] * 5)


def test_scaling_prose_matches_the_buckling_table(monkeypatch):
    from flexwing.paper import designs
    from flexwing.present import figures

    g = glued("scaling.md", monkeypatch)
    t = figures.buckling_table()
    assert g["Nb_max"] == pytest.approx(t["(F_c/F_e)^(1/4)"].max())
    base = t[t["family"] == designs.FAMILY_LABELS["flexible_base"]]
    folds = base["folds (N_b > N_c)"] == "yes"
    assert ((base["L_r/L"] < g["lam_fold_max"]) == folds).all()
    tips = t[t["family"] == designs.FAMILY_LABELS["flexible_tips"]]
    assert tips["threshold N_c"].to_numpy() == pytest.approx([g["Nc_tips"]] * len(tips))


def test_stiffness_prose_matches_the_parts_table(monkeypatch):
    import pandas as pd

    from flexwing.models import stiffness
    from flexwing.paper import designs

    g = glued("stiffness.md", monkeypatch)
    parts = pd.DataFrame(stiffness.part_table(
        [designs.FACTORIES[f](r) for f in designs.SPANWISE
         for r in designs.TABLE1_SPANWISE_RATIOS if r < 1]))
    assert parts["damping ratio"].to_numpy() == pytest.approx([g["zeta_d"]] * len(parts))
    row = parts[parts["design"] == designs.flexible_base(0.5).name].iloc[0]
    assert g["base05_f_alone"] == pytest.approx(row["f_hinge (Hz)"])
    assert g["base05_f_flight"] == pytest.approx(row["f_hinge (Hz), in flight"])
    assert g["base05_zeta"] == pytest.approx(row["damping ratio, in flight"])
    row = parts[parts["design"] == designs.flexible_base(0.75).name].iloc[0]
    assert g["base075_zeta"] == pytest.approx(row["damping ratio, in flight"])
