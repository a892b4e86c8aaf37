"""The Derivations registry: every result is numbered somewhere, compared with a real claim,
typeset cleanly; the notebook exporter resolves the book's roles."""

import re
import sys
from pathlib import Path

import pytest

from flexwing.base import notation
from flexwing.registry import claims, derivations

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
sys.path.insert(0, str(ROOT / "tools"))


def _shown_on(chapter):
    """The derivations a chapter shows with ``derivation(...)``, evaluated."""
    from flexwing.derive import panes, scaling  # noqa: F401  (names the calls use)

    src = (BOOK / f"{chapter}.md").read_text()
    calls = re.findall(r"^derivation\((.+)\)\s*$", src, flags=re.M)
    return [eval(c, {"scaling": scaling, "panes": panes}) for c in calls]  # noqa: S307


def _chapters():
    return sorted({p.stem for p in BOOK.glob("*.md")})


def test_every_result_has_one_label_and_one_number():
    derivations.check_unique()
    shown = {}  # label -> chapters that number it
    for ch in _chapters():
        for d in _shown_on(ch):
            for _, lab in d.results():
                shown.setdefault(lab, []).append(ch)
    for r in derivations.RESULTS:
        assert shown.get(r.label) == [r.chapter], (r.label, shown.get(r.label))
    registered = set(derivations.labels())
    assert not set(shown) - registered, sorted(set(shown) - registered)  # numbered, unregistered
    text = "\n".join((BOOK / f"{ch}.md").read_text() for ch in _chapters())
    twice = [lab for lab in registered if f":label: eq-{lab}\n" in text]
    assert not twice, twice  # a second equation with a result's anchor would take its number


def test_a_missing_or_shared_label_fails():
    r = derivations.RESULTS[0]
    with pytest.raises(ValueError, match="names two results"):
        derivations.check_unique((r, derivations.Result(r.label, "x", "another", r.derivation)))
    with pytest.raises(ValueError, match="has no label"):
        derivations.check_unique((derivations.Result("", "x", "nameless", r.derivation),))


def test_each_result_is_a_numbered_step_of_its_derivation():
    for r in derivations.RESULTS:
        assert r.label in [lab for _, lab in r.derivation().results()], r.label
        lhs, rhs = r.derived()
        assert lhs is not None and rhs is not None


def test_every_shown_derivation_states_frame_assumptions_and_validity():
    for ch in _chapters():
        for d in _shown_on(ch):
            assert d.frame and d.assumptions and d.validity, (ch, d.title)


def test_hinge_on_axis_forms_say_so():
    from flexwing.derive import panes, scaling

    for fam in ("flexible_tips", "flexible_base"):
        d = scaling.derive_divergence_threshold(fam)
        assert "hinge on the spin axis" in d.title and "spin axis" in d.frame
        h = panes.hinge_derivation(fam)
        assert "a_x, a_z$ are the lab components" in h.frame
        assert any("spin axis" in a for a in h.assumptions)


def test_every_result_is_compared_with_a_registered_claim():
    for r in derivations.RESULTS:
        for c in r.claims:
            assert claims.get(c).id == c


def test_results_are_typeset_in_the_papers_notation():
    for r in derivations.RESULTS:
        tex = r.derived_latex() + " " + " ".join(r.printed_latex(p) for p, _ in r.comparisons)
        assert notation.ascii_words(tex) == [], (r.label, tex)


def test_labels_are_stable_anchors():
    for lab in derivations.labels():
        assert re.fullmatch(r"[a-z0-9-]+", lab), lab
    # the anchors of version 0.1.0 still name their results
    for lab in ("vg", "cy-derived", "moment-ratio-tips", "moment-ratio-base", "bending-flip",
                "buckling", "divergence-tips", "divergence-base", "tau-linear", "tau-angular",
                "transition", "hinge-stiffness", "hinge-i-x-tips", "hinge-m-centrif-base"):
        assert lab in derivations.labels(), lab


def test_the_derivation_markdown_numbers_each_result_once():
    from flexwing.derive import scaling
    from flexwing.present.book import derivation_markdown

    d = scaling.derive_moment_ratio("flexible_tips")
    md = derivation_markdown(d)
    for _, lab in d.results():
        assert md.count(f":label: eq-{lab}\n") == 1
        assert f"Result `{lab}`, Eq. {{eq}}`eq-{lab}`" in md
    assert "**Assumptions.**" in md and "**Frame and reference point.**" in md
    assert ":label:" not in derivation_markdown(d, book=False)


class _FakeBuild:
    """Just enough of BuildData for the rewriting rules."""

    glue = {"scaling": {"x": {"text/plain": "0.2734"}, "q": {"text/plain": "0.27 m"},
                        "eq-vg": {"text/latex": r"$\displaystyle V_g = 1$"}}}
    cites = {"Alben2008": ("Alben", "2008")}

    class config:
        numfig_format = {"figure": "Fig. %s", "table": "Table %s"}

    def number(self, doc, label, kind):
        if kind == "displaymath":
            return "7"
        return ("table", "3") if label.startswith("tbl") else ("figure", "12")

    def title(self, doc):
        return "Scaling laws"


def test_exporter_resolves_roles_and_directives():
    import export_notebooks as ex

    md = ("Value {glue:text}`x:.2f`, {glue:text}`q`, see {numref}`fig-a`, {numref}`tbl-b`, "
          "Eq. {eq}`eq-vg`, {cite}`Alben2008`, {cite:t}`Alben2008`, {doc}`scaling`.\n\n"
          "```{glue:math} eq-vg\n:label: eq-vg\n```\n\n"
          "```{admonition} Note\n:class: tip\nSee {eq}`eq-vg`.\n```\n")
    out = ex.rewrite_markdown(_FakeBuild(), "scaling", md)
    assert "Value 0.27, 0.27 m, see Fig. 12, Table 3, Eq. (7), (Alben, 2008), Alben (2008), " \
        "[Scaling laws](scaling.ipynb)." in out
    assert r"V_g = 1 \tag{7}" in out and "> **Note**" in out
    assert ex.leftover(out) == []


def test_exporter_refuses_what_it_cannot_resolve():
    import export_notebooks as ex

    with pytest.raises(ex.Unresolved, match="glue key"):
        ex.rewrite_markdown(_FakeBuild(), "scaling", "{glue:text}`nope`")
    assert ex.leftover("a {numref}`fig-x` b") == ["{numref}`fig-x`"]


def test_every_numbered_equation_of_a_chapter_shows_its_label():
    """A numbered equation written into a chapter (not made by ``derivation``) shows its
    stable label beside its number, as the derivations do: the line above its block reads
    "Result `label`, Eq. {eq}`eq-label`:", so that a reader can cite it by label."""
    import re
    from pathlib import Path

    book = Path(__file__).resolve().parents[1] / "book"
    bare = []
    for md in sorted(book.glob("*.md")):
        lines = md.read_text().splitlines()
        for i, line in enumerate(lines):
            m = re.match(r"^\s*:label: (eq-\S+)", line)
            if not m or not re.match(r"^\s*```\{(glue:)?math\}", lines[i - 1]):
                continue
            above = [x for x in lines[max(0, i - 4):i - 1] if x.strip()]
            lab = m.group(1).removeprefix("eq-")
            if not above or f"Result `{lab}`, Eq. {{eq}}`eq-{lab}`" not in above[-1]:
                bare.append(f"{md.name}: {m.group(1)}")
    assert bare == []
