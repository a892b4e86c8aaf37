"""The claims registry: every claim evaluates, verdicts are computed and can fail."""

import math
import tomllib

import pytest

from flexwing import claims


def test_every_claim_evaluates():
    df = claims.evaluate()
    errors = df[df["verdict"] == "error"]
    assert errors.empty, errors[["id", "note"]].to_string()
    assert len(df) >= 25


def test_no_verdict_is_typed_in_the_registry():
    with open(claims.DATA, "rb") as fh:
        raw = tomllib.load(fh)["claim"]
    for row in raw:
        assert "verdict" not in row and "factor" not in row, row["id"]
        assert row["quote"].strip() and row["section"].strip()


def test_verdict_rules():
    c = claims.Claim(id="x", section="s", quote="q", unit="1", value=2.0, printed="2.0")
    assert c.tolerance() == pytest.approx(0.05)
    assert claims.verdict(c, 2.04)[0] == "reproduced"
    v, f = claims.verdict(c, 3.0)
    assert v == "differs" and f == pytest.approx(1.5)
    assert claims.verdict(c, None)[0] == "needs data"
    assert claims.verdict(c, float("nan"))[0] == "error"
    up = claims.Claim(id="u", section="s", quote="q", unit="1", value=1.0, kind="upper")
    assert claims.verdict(up, 0.99)[0] == "reproduced"
    assert claims.verdict(up, 1.01)[0] == "differs"
    rng = claims.Claim(id="r", section="s", quote="q", unit="1", kind="range", low=1, high=2)
    assert claims.verdict(rng, 1.5)[0] == "reproduced"
    assert claims.verdict(rng, 2.5)[0] == "differs"
    inp = claims.Claim(id="i", section="s", quote="q", unit="1", value=3, role="input")
    assert claims.verdict(inp, 3.0)[0] == "input"
    assert claims.verdict(inp, 4.0)[0] == "differs"


def test_printed_precision_sets_tolerance():
    c = claims.Claim(id="x", section="s", quote="q", unit="1", value=4.73, printed="4.73")
    assert c.tolerance() == pytest.approx(0.005)
    c = claims.Claim(id="x", section="s", quote="q", unit="1", value=400, printed="400")
    assert c.tolerance() == pytest.approx(0.5)


def test_a_wrong_claim_is_flagged(tmp_path):
    p = tmp_path / "c.toml"
    p.write_text('[[claim]]\nid = "a"\nsection = "s"\nquote = "q"\nvalue = 5.0\nunit = "1"\n'
                 'compute = "1 + 1"\n')
    (row,) = claims.evaluate(claims.load(str(p))).to_dict("records")
    assert row["verdict"] == "differs" and row["factor"] == pytest.approx(0.4)


def test_registry_rejects_duplicates(tmp_path):
    p = tmp_path / "c.toml"
    block = '[[claim]]\nid = "a"\nsection = "s"\nquote = "q"\nvalue = 1\nunit = "1"\n'
    p.write_text(block + block)
    with pytest.raises(ValueError, match="twice"):
        claims.load(str(p))


def test_unknown_claim_id():
    with pytest.raises(ValueError, match="no claim"):
        claims.get("not.a.claim")


def test_known_discrepancies_are_detected():
    """The registry finds the printed slips this book documents (computed, not typed)."""
    df = claims.evaluate().set_index("id")
    assert df.loc["s_stiff.K_h", "factor"] == pytest.approx(27)
    assert df.loc["main.transition_formula", "factor"] == pytest.approx(math.pi)
    assert df.loc["s_span.base_M_aero", "verdict"] == "differs"
