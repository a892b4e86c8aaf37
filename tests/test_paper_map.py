"""The paper-to-book map: every item it names exists in the book, and every caption opens with
the one numbering the map defines ("The paper's Fig. 3(d), rebuilt" or "Not in the paper")."""

import re
from pathlib import Path

import pytest

from flexwing.present import paper_map

BOOK = Path(__file__).resolve().parent.parent / "book"


def _sources() -> str:
    return "\n".join(p.read_text() for p in sorted(BOOK.glob("*.md")))


def captions() -> dict[str, str]:
    """label -> caption text, for every figure (YAML caption blocks) and every table made by
    ``md_table``/``claims_table``/a ``{table}`` directive in the chapters."""
    out = {}
    for src in (p.read_text() for p in sorted(BOOK.glob("*.md"))):
        for m in re.finditer(r"name: (fig-[a-z0-9-]+)\n\s+caption: \|\n((?:\s{6}.*\n)+)", src):
            out[m.group(1)] = " ".join(m.group(2).split())
        for m in re.finditer(r"(?:md_table|claims_table)\((?P<body>.*?)"
                             r"[\"'](?P<label>tbl-[a-z0-9-]+)[\"']\)", src, re.S):
            strings = re.findall(r"\"((?:[^\"\\]|\\.)*)\"", m.group("body"))
            out[m.group("label")] = "".join(strings)
        for m in re.finditer(r":::\{table\} (.*?)\\n:name: (tbl-[a-z0-9-]+)", src):
            out[m.group(2)] = m.group(1)
    return out


def test_the_map_covers_the_papers_main_figures_and_supplement():
    items = [e.item for e in paper_map.MAP]
    assert len(items) == len(set(items))
    for n in range(1, 7):
        assert any(i.startswith(f"Fig. {n}") for i in items), n
    for n in range(1, 7):
        assert any(i.startswith(f"Fig. S{n}") for i in items), n
    assert "Table 1" in items and "Table S1" in items
    counts = paper_map.counts()
    assert sum(counts.values()) == len(items)
    assert counts["not rebuilt"] >= 5  # photographs and PIV fields


def test_every_book_label_the_map_names_exists():
    src = _sources()
    labels = {b for e in paper_map.MAP for b in e.book}
    missing = [b for b in labels if f"name: {b}" not in src and f'"{b}"' not in src]
    assert not missing, missing


def test_every_figure_caption_opens_with_the_one_numbering():
    caps = captions()
    figs = {k: v for k, v in caps.items() if k.startswith("fig-")}
    assert len(figs) >= 24
    bad = {}
    for label, cap in figs.items():
        entries = [e for e in paper_map.entries_for(label) if e.status != "not rebuilt"]
        if entries:
            if not any(cap.startswith(paper_map.caption_prefix(e)) for e in entries) and not \
                    cap.startswith("The paper's " + entries[0].item.split("(")[0]):
                bad[label] = cap[:70]
        elif not cap.startswith("Not in the paper"):
            bad[label] = cap[:70]
    assert not bad, ("a figure caption opens with \"The paper's <item>, rebuilt/model side/"
                     "stand-in\" for an item of flexwing/present/paper_map.py, or with "
                     f"\"Not in the paper\": {bad}")


def test_tables_that_rebuild_a_paper_table_name_it():
    caps = captions()
    for e in paper_map.MAP:
        for label in e.book:
            if label.startswith("tbl-") and e.status != "not rebuilt":
                assert caps[label].startswith(paper_map.caption_prefix(e)), (label, caps[label])


def test_bad_entries_are_refused():
    with pytest.raises(ValueError, match="status"):
        paper_map.Entry("Fig. 9", "main text", "x", "guessed")
    with pytest.raises(ValueError, match="names no book figure"):
        paper_map.Entry("Fig. 9", "main text", "x", "rebuilt")


def test_the_table_links_every_book_item():
    md = paper_map.table_markdown()
    for e in paper_map.MAP:
        assert e.item in md
        for b in e.book:
            assert f"{{numref}}`{b}`" in md
