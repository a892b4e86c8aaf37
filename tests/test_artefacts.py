"""No finding rests on a behaviour that only a variant shows.

The mechanics-consistent model (the coupled multibody one) is the book's physical baseline.
For each behaviour that one-way readings of the articulated model show (a folding hinge, a
hinge near divergence, a flexible base that flies farther than the control or bends up), this
test asks the consistent model whether it shows it too. Where it does not, every paragraph of
the front page's findings, of the chapters and of the registry's notes that states the
behaviour must say which model it belongs to (a named variant, the decoupled model, or the
paper's printed model), or deny it.
"""

import re
from pathlib import Path

import pytest

from flexwing import studies
from flexwing.paper import designs

BOOK = Path(__file__).resolve().parents[1] / "book"
CHAPTERS = ("intro", "spanwise", "scaling", "notes", "coupled", "stiffness", "tunnel")

#: What attributes a statement to a model other than the consistent baseline, or denies it.
ATTRIBUTION = re.compile(
    r"variant|hinge-on-axis|hinge on the spin axis|derived hinge|derived-terms|decoupled|"
    r"printed|paper's model|paper's own model|one-way|\bno(ne)?\b|\bnot\b|never|neither",
    re.IGNORECASE)


def _coupled_folds() -> bool:
    return any(studies.coupled.folded_count(f) > 0 for f in designs.SPANWISE)


def _coupled_base_beats_control() -> bool:
    return studies.coupled.max_range_ratio(("flexible_base",)) > 1.001


def _coupled_base_bends_up() -> bool:
    return studies.coupled.deflection_extreme("flexible_base", "max") > 0


def _coupled_flies_backwards() -> bool:
    """Does a wing of the coupled model land behind its release point (negative range)?"""
    return any((studies.coupled.sweep(f).query("status == 'ok'")["range"] < 0).any()
               for f in designs.SPANWISE)


#: behaviour -> (pattern that states it, does the consistent model show it?)
BEHAVIOURS = {
    "a hinge folds": (r"\bfold(s|ed|ing)?\b", _coupled_folds),
    "a hinge flaps near divergence": (r"near[- ]divergence", _coupled_folds),
    "a flexible base flies farther than the control": (
        r"base(?:[^.]|\.\d)*(farther than the control|times the control's range)",
        _coupled_base_beats_control),
    "a flexible base bends up": (r"base(?:[^.]|\.\d)*(points|bends?) \*?up\b|\bcup\b[^.]*base",
                                 _coupled_base_bends_up),
    "a wing flies backwards": (r"backwards?\b|negative range|behind (its|the|their) release",
                               _coupled_flies_backwards),
}


def _paragraphs(md: str):
    """Prose paragraphs of a MyST chapter (code cells and directive blocks left out)."""
    md = re.sub(r"```.*?```", "", md, flags=re.DOTALL)
    md = re.sub(r":::.*?:::", "", md, flags=re.DOTALL)
    md = re.sub(r"^#.*$", "", md, flags=re.MULTILINE)  # headings ask, they do not state
    return [p for p in re.split(r"\n\s*\n", md) if p.strip()]


def unattributed(paragraphs, shown: dict) -> list:
    """(behaviour, paragraph) pairs that state a behaviour the consistent model does not show
    without naming the model they belong to."""
    out = []
    for text in paragraphs:
        for name, (pattern, _) in BEHAVIOURS.items():
            if not shown[name] and re.search(pattern, text, re.IGNORECASE) \
                    and not ATTRIBUTION.search(text):
                out.append((name, text.strip()[:200]))
    return out


@pytest.fixture(scope="module")
def shown():
    return {name: bool(test()) for name, (_, test) in BEHAVIOURS.items()}


def test_the_consistent_model_is_asked(shown):
    """The behaviours this test guards are ones the consistent model indeed does not show
    (if it shows one, statements of it need no attribution and the guard is moot)."""
    assert not shown["a hinge folds"]
    assert not shown["a flexible base flies farther than the control"]
    assert not shown["a wing flies backwards"]


def test_the_paper_model_flies_backwards():
    """The behaviour the backwards guard is for: with its printed hinge terms the paper's
    model lands flexible-base wings behind their release point (the printed a . e_z does not
    turn with the wing), which the coupled model never does. If this stops being so the
    guard below is moot and can go."""
    df = studies.paper.spanwise_sweep("flexible_base")
    assert (df.query("status == 'ok'")["range"] < 0).any()


def test_the_guard_can_fail(shown):
    """An unattributed sentence of the kind the front page once carried is caught."""
    old = ("By the paper's measure no wing is near inertial buckling; in flight, though, the "
           "hinge of a flexible base folds below L_r/L = 0.62.")
    assert unattributed([old.replace("no wing is near", "every wing is far from")], shown)
    assert unattributed(["The best base wing flies 1.38 times the control's range."], shown)
    assert unattributed(["At L_r/L = 0.25 the base wing flies backwards."], shown)


def test_front_page_findings_name_their_model(shown):
    from flexwing.present import findings
    from flexwing.registry import claims

    score = claims.evaluate()
    from flexwing.present.book import fold_summary

    folds = fold_summary()
    texts = [f.text for f in findings.findings(score, folds)]
    # and every chapter's finding box
    texts += [f.text for ch in CHAPTERS + ("tunnel", "added_mass")
              for f in findings.chapter_findings(score, ch, folds)]
    assert unattributed(texts, shown) == []


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_chapters_name_the_model_of_each_artefact(shown, chapter):
    text = (BOOK / f"{chapter}.md").read_text()
    assert unattributed(_paragraphs(text), shown) == []


def test_registry_notes_name_the_model(shown):
    from flexwing.registry import claims

    rows = claims.load()
    notes = [f"{c.quote} {c.note or ''}" for c in rows]
    assert unattributed(notes, shown) == []
    for c in rows:  # a row computed on a variant says so
        if re.search(r"['\"](derived|centre-of-mass)['\"]", c.compute or ""):
            assert re.search(r"variant", c.note or "", re.IGNORECASE), c.id


#: Registry rows whose verdict is read from the paper's model's spanwise sweeps (prefixes).
SWEEP_ROWS = ("span.", "flight.all_tumble", "flight.ranges_all", "flight.window",
              "flight.improvement", "flight.optimum")


def _without_backwards(monkeypatch):
    """The paper's model's sweeps with every design that lands behind its release point
    marked as not flying: what the verdicts would be without the printed model's backward
    flight, the behaviour the consistent model does not show."""
    real = studies.paper.spanwise_sweep

    def sweep(family, hinge_terms=studies.paper.articulated.PAPER_MODEL):
        df = real(family, hinge_terms).copy()
        back = (df["status"] == "ok") & (df["range"] < 0)
        df.loc[back, "status"] = "flies backwards (removed by tests/test_artefacts.py)"
        return df

    monkeypatch.setattr(studies.paper, "spanwise_sweep", sweep)


def backwards_dependent(monkeypatch) -> list:
    """Ids of the registry rows whose verdict moves when the printed model's backward
    flights are removed from its sweeps."""
    from flexwing.registry import claims

    rows = [c for c in claims.load() if c.id.startswith(SWEEP_ROWS) and c.role == "claim"]
    before = {}
    for c in rows:
        before[c.id] = claims.verdict(c, claims.compute(c), 1.0, claims.readings(c),
                                      claims.is_valid(c))[0]
    _without_backwards(monkeypatch)
    moved = []
    for c in rows:
        try:
            after = claims.verdict(c, claims.compute(c), 1.0, claims.readings(c),
                                   claims.is_valid(c))[0]
        except ValueError:  # nothing left to judge: the verdict stood on those designs alone
            after = "not computable"
        if after != before[c.id]:
            moved.append(c.id)
    return moved


#: What attributes a verdict to the printed model's backward flight.
BACKWARDS_NOTE = re.compile(r"\bbackwards?\b", re.IGNORECASE)


def test_verdicts_resting_on_backward_flight_say_so(shown, monkeypatch):
    """A verdict that only the printed model's backward flight makes (it moves when the
    designs that land behind their release point are taken out of the paper's model's
    sweeps) stands only as a property of the printed model: the row's note must say that it
    rests on the backward flight, so the scorecard cannot present it as a finding."""
    if shown["a wing flies backwards"]:
        pytest.skip("the consistent model flies backwards too: nothing to attribute")
    from flexwing.registry import claims

    moved = backwards_dependent(monkeypatch)
    bare = [cid for cid in moved if not BACKWARDS_NOTE.search(claims.get(cid).note or "")]
    assert bare == [], f"verdicts resting on the printed model's backward flight: {moved}"


def test_the_backwards_guard_can_fail(monkeypatch):
    """The guard sees a verdict that rests on a backward flight: with the sweeps' ranges
    made negative for every base design, the base rows move."""
    real = studies.paper.spanwise_sweep

    def flipped(family, hinge_terms=studies.paper.articulated.PAPER_MODEL):
        df = real(family, hinge_terms).copy()
        if family == "flexible_base":
            df.loc[df["ratio"] < 1, "range"] = -df.loc[df["ratio"] < 1, "range"].abs()
        return df

    monkeypatch.setattr(studies.paper, "spanwise_sweep", flipped)
    assert backwards_dependent(monkeypatch)
