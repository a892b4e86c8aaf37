"""The reader's tools: the interactive scorecard's rows, permalinks and typeset symbols; the
alternative text figures get from their captions; the PDF's text-layer comparison."""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "book" / "_ext"))


def test_symbols_are_typeset_and_code_names_are_not():
    from flexwing.present.scorecard import typeset_html

    out = typeset_html("density rho_s = 780 kg/m^3 at L_r/L, M_aero/M_inertia; criteria.MONOTONIC")
    assert r"\(\rho_s\)" in out and r"\(L_r/L\)" in out
    assert r"\(M_\text{aero}/M_\text{inertia}\)" in out and "m<sup>3</sup>" in out
    assert "criteria.MONOTONIC" in out  # a code name keeps its letters
    assert typeset_html("a mass m = 1.3 g") == "a mass m = 1.3 g"  # a lone letter stays text
    assert typeset_html("x < y & z") == "x &lt; y &amp; z"
    assert typeset_html("10^0.7 = 5.01 and kg m^2.") == \
        "10<sup>0.7</sup> = 5.01 and kg m<sup>2</sup>."  # a decimal power, a unit's


def test_claims_tables_typeset_the_quotes_symbols():
    from flexwing.present.scorecard import typeset_myst

    out = typeset_myst("an angle beta ~ 43 deg, rho_s = 780 kg/m^3 at L_r/L; `beta` stays code")
    assert r"$\beta$ ~ 43 deg" in out and r"$\rho_s$" in out and "$L_r/L$" in out
    assert "`beta` stays code" in out
    assert typeset_myst("a mass m = 1.3 g") == "a mass m = 1.3 g"  # a lone letter stays text


def test_every_registry_row_has_a_permalink_and_a_chapter():
    from flexwing.present import scorecard
    from flexwing.registry import claims

    score = claims.evaluate()
    df = scorecard.tool_frame(score)
    assert len(df) == len(score)
    for col in ("id", "claim", "chapter", "kind", "paper", "flexwing", "verdict"):
        assert col in df.columns
    anchors = [scorecard.claim_anchor(c) for c in score["id"]]
    assert len(set(anchors)) == len(anchors)
    for cell, anchor in zip(df["id"], anchors, strict=True):
        assert f'href="#{anchor}"' in cell
    titles = set(scorecard.chapter_titles().values())
    assert set(df["chapter"]) <= titles
    link = scorecard.claim_link("design.mass")
    assert 'href="scorecard.html#claim-design.mass"' in link and "<code>design.mass</code>" in link


def test_new_registry_columns_become_tool_columns():
    from flexwing.present import scorecard
    from flexwing.registry import claims

    score = claims.evaluate([claims.get("design.mass")]).assign(threshold_source="the paper")
    assert "threshold_source" in scorecard.tool_frame(score).columns


def test_alt_text_comes_from_the_caption_without_provenance():
    from a11y import MAX_ALT, alt_from_caption

    assert alt_from_caption("Range against L_r/L.\n Made by `flexwing.figures.x()`.") == \
        "Range against L_r/L."
    long = "The paper's figure, rebuilt: " + "a long description of the curves. " * 20
    alt = alt_from_caption(long)
    assert len(alt) <= MAX_ALT and alt.endswith(".")


def test_theme_controls_get_names_and_code_names_break_points():
    from a11y import break_code_names, name_nav_toggles

    nav = ('<ul><li class="toctree-l1 has-children"><a class="reference internal" href="api.html">'
           'API <code>reference</code></a><details><summary><span class="toctree-toggle" '
           'role="presentation"><i class="fa-solid fa-chevron-down"></i></span></summary><ul>'
           '</ul></details></li></ul>')
    assert '<summary aria-label="Sections of API reference">' in name_nav_toggles(nav)
    body = ('<span class="pre">flexwing.present.figures_added_mass.control()</span> '
            '<span class="pre">a.b</span>')
    out = break_code_names(body)
    assert "flexwing.<wbr>present.<wbr>figures_<wbr>added_<wbr>mass.<wbr>control()" in out
    assert '<span class="pre">a.b</span>' in out  # a short name stays whole


def test_every_figure_links_to_its_full_size_file():
    from a11y import enlarge_links

    body = ('<figure><img alt="Range" src="_images/a.png" /><figcaption>c</figcaption></figure>'
            '<a class="reference internal image-reference" href="_images/b.png"><img alt="b" '
            'src="_images/b.png" style="width: 50%" /></a><img alt="frame" src="data:image/png;x">')
    out = enlarge_links(body)
    assert ('<a class="flexwing-enlarge" href="_images/a.png" title="Enlarge: the full-size '
            'image"><img alt="Range" src="_images/a.png" /></a>') in out
    # an image that links already keeps its one link, which gets the cue
    assert out.count("<a ") == 2 and 'class="flexwing-enlarge reference internal' in out
    assert '<img alt="frame" src="data:image/png;x">' in out  # an animation's frame: no link
    assert enlarge_links(out) == out  # idempotent


def test_the_pdf_check_finds_text_cut_at_a_margin():
    from make_pdf import lost_text

    html = ["Flight performance of the wings", "Run live (in JupyterLab), the cell below "
            "shows a slider that reruns one flight and redraws its trajectory"]
    whole = ["Flight performance of the wings\nRun live (in JupyterLab), the cell below\n"
             "shows a slider that re-\nruns one flight and redraws its trajectory"]
    assert lost_text(html, whole) == []
    cut = ["light performance of the wings\nn live (in JupyterLab), the cell below\n"
           "ows a slider that reruns one flight and redraws its trajectory"]
    lost = lost_text(html, cut)
    assert [r for r, _, _ in lost] == [" ".join(h.split())[:90] for h in html]
    # where the words stop following each other ("flight" is printed, later: "one flight")
    assert [w for _, _, w in lost] == ["performance", "run"]
    # math typeset between the words (the PDF's own reading order) is allowed
    assert lost_text(["the net stiffness is close to zero here"],
                     ["the net stiffness ˙2 K − Ix θ is close to zero here"]) == []


def test_the_pdf_check_reads_table_cells_word_by_word():
    from make_pdf import lost_words

    cells = ["the pressure force (rho U^2/2)(L_f^2/3) lacks the width", "model-parameter table"]
    # the text layer interleaves a row's cells and breaks a code name over lines
    layer = ["the pressure force (rho U^2/2)   differs\n(L_f^2/3) lacks the   model-\n"
             "width   parameter table"]
    assert lost_words(cells, layer) == []
    cut = ["the pressure orce (rho U^2/2)   differs\n(L_f^2/3) lacks the   model-\n"
           "width   arameter table"]
    assert [(r, w) for r, _, w in lost_words(cells, cut)] == [(cells[0], "force"),
                                                               (cells[1], "modelparameter")]


def test_the_pdf_check_finds_a_code_name_broken_over_a_cells_lines():
    """In reading order a narrow cell's lines come with the row's other cells between them;
    the pieces of a claim id count where they follow each other so, and a cut piece fails."""
    from make_pdf import lost_words

    cells = ["design.planform_mm", "geometry L x W = 12 x 4.2 mm"]
    layer = ["design. geometry L x W = 12 x 4.2 mm Wing designs erratum\n"
             "planform_ Main text, Experimental Design\nmm"]
    assert lost_words(cells, layer) == []
    cut = [layer[0].replace("planform_", "lanform_")]
    assert [w for _, _, w in lost_words(cells, cut)] == ["designplanformmm"]
    far = [layer[0].replace("\nmm", " " + "word " * 50 + "\nmm")]  # another row's "mm"
    assert [w for _, _, w in lost_words(cells[:1], far)] == ["designplanformmm"]


def test_the_pdf_text_is_read_in_reading_order():
    """Word boxes (x0, y0, x1, y1, text) become lines top to bottom, left to right: a
    superscript stays in its line (pdftotext's own order moved it, and the words after it,
    lines away), and a word ending in a hyphen is not joined to the next line's start."""
    from make_pdf import lost_text, reading_order

    words = [(10, 10, 40, 20, "where"), (45, 10, 70, 20, "I/(ρLW"), (71, 7, 75, 14, "4"),
             (76, 10, 80, 20, ")"), (85, 10, 120, 20, "differs,"), (10, 25, 50, 35, "model-"),
             (10, 40, 60, 50, "parameter"), (65, 40, 90, 50, "table")]
    text = reading_order(words[::-1])
    assert text == "where I/(ρLW 4 ) differs,\nmodel-\nparameter table"
    assert lost_text([") differs, model-parameter table"], [text]) == []
    # a signature printed apart from its parenthesis, its name whole in a code block before
    assert lost_text(["register(rhs, rows=None, jacobian=None)"],
                     ["def register(rhs): ...\nregister ( rhs, rows=None, jacobian=None )"]) == []


@pytest.mark.parametrize("text", ["Spanwise flexibility", "ﬂight", "Fig. 3(d)"])
def test_letters_fold_ligatures_case_and_punctuation(text):
    from make_pdf import letters

    assert letters(text) == letters(text.upper().replace("ﬂ", "fl")) and letters(text).isalnum()
