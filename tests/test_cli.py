"""The command line: outputs, progress and clear errors."""

import pandas as pd

from flexwing import cli


def test_simulate_writes_csv_and_png(tmp_path, capsys):
    assert cli.main(["simulate", "thick_middle", "0.5", "--out", str(tmp_path)]) == 0
    df = pd.read_csv(tmp_path / "thick_middle_0.5.csv")
    assert {"t", "x", "z", "theta", "speed", "acceleration"} <= set(df.columns)
    assert (tmp_path / "thick_middle_0.5.png").stat().st_size > 1000
    assert "range" in capsys.readouterr().out


def test_sweep_writes_csv_with_progress(tmp_path, capsys):
    out = tmp_path / "s.csv"
    assert cli.main(["sweep", "thick_edges", "--n", "3", "--processes", "1",
                     "--out", str(out)]) == 0
    assert len(pd.read_csv(out)) == 3
    assert "3/3 designs" in capsys.readouterr().err


def test_bad_ratio_is_a_clear_error(capsys):
    assert cli.main(["simulate", "flexible_tips", "1.5"]) == 2
    err = capsys.readouterr().err
    assert "ratio" in err and "1.5" in err and "allowed range" in err


def test_claims_prints_the_scorecard(capsys):
    assert cli.main(["claims", "--verdict", "input"]) == 0
    out = capsys.readouterr().out
    assert "design.rho_s" in out and "reproduced:" in out


def test_live_slider_only_outside_the_book_build(monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    from flexwing.book import live_slider

    monkeypatch.setenv("FLEXWING_BOOK_BUILD", "1")
    assert live_slider() is None
    monkeypatch.delenv("FLEXWING_BOOK_BUILD")
    w = live_slider("flexible_tips")
    assert w is not None and w.widget.children[0].description == "L_r/L"
