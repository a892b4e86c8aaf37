"""The command line: outputs with units and provenance, progress, and no traceback for any
documented command or user mistake."""

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from flexwing import __version__, cli

ROOT = Path(__file__).resolve().parent.parent


def run(args, cwd):
    """Run ``python -m flexwing ARGS`` as a user would; returns (exit status, stdout, stderr)."""
    env = dict(os.environ, MPLBACKEND="Agg")
    env.pop("FLEXWING_DEBUG", None)
    p = subprocess.run([sys.executable, "-m", "flexwing", *args], cwd=cwd, env=env,
                       capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def documented_commands():
    """Every ``flexwing ...`` line of the help's examples and of the README."""
    lines = [ln.strip() for ln in cli.EXAMPLES.splitlines() if ln.strip().startswith("flexwing ")]
    readme = (ROOT / "README.md").read_text()
    lines += [m.group(1) for m in re.finditer(r"^\.venv/bin/(flexwing [^#\n]*)", readme, re.M)]
    cmds = []
    for ln in lines:
        words = ln.split("  ")[0].split()[1:]  # drop the comment after two spaces
        if words not in cmds:
            cmds.append(words)
    return cmds


def in_process(argv, capsys, cwd, monkeypatch):
    """cli.main as the console script calls it; an exception escaping it would be a traceback."""
    monkeypatch.chdir(cwd)
    code = cli.main(argv)
    res = capsys.readouterr()
    return code, res.out, res.err


def test_every_documented_command_runs_without_a_traceback(tmp_path, capsys, monkeypatch):
    cmds = documented_commands()
    assert len(cmds) >= 6
    for words in cmds:
        if words[:1] == ["sweep"] and "--n" not in words:
            words = [*words, "--n", "4"]  # the README's 20-design sweep, shortened
        code, out, err = in_process(words, capsys, tmp_path, monkeypatch)
        assert "Traceback" not in out + err, (words, err)
        assert code == 0, (words, err)


def mistakes(tmp):
    (tmp / "afile").write_text("x")
    (tmp / "adir").mkdir()
    return [  # (argv, exit status, what the message must say)
        (["simulate", "flexible_tips", "1.5"], 2, "allowed range (0, 1]"),
        (["simulate", "wavy"], 2, "invalid choice: 'wavy'"),
        (["simulate", "control", "abc"], 2, "not a number"),
        (["simulate", "control", "nan"], 2, "allowed range"),
        (["simulate", "control", "0.5"], 2, "control wing"),
        (["simulate", "control", "--height", "-1"], 2, "--height"),
        (["simulate", "control", "--out", str(tmp / "afile")], 2, "is an existing file"),
        (["simulate", "control", "--out", str(tmp / "afile" / "sub")], 2, "cannot create"),
        (["simulate", "control", "--height", "1000", "--out", str(tmp)], 1,
         "had not fallen H = 1000 m by t_max"),
        (["sweep", "control"], 2, "invalid choice: 'control'"),
        (["sweep", "thick_edges", "--n", "0"], 2, "--n = '0'"),
        (["sweep", "thick_edges", "--lo", "2"], 2, "allowed range (0, 1]"),
        (["sweep", "thick_edges", "--processes", "zero"], 2, "--processes"),
        (["sweep", "thick_edges", "--out", str(tmp / "adir")], 2, "is a folder"),
        (["claims", "--verdict", "typo"], 2, "invalid choice: 'typo'"),
        (["claims", "--csv", str(tmp / "adir")], 2, "is a folder"),
        (["claims", "--csv", str(tmp / "afile" / "x.csv")], 2, "is an existing file"),
        ([], 2, "required"),
        (["fly"], 2, "invalid choice: 'fly'"),
    ]


def test_every_mistake_gets_one_clear_line_and_no_traceback(tmp_path, capsys, monkeypatch):
    for argv, status, says in mistakes(tmp_path):
        code, out, err = in_process(argv, capsys, tmp_path, monkeypatch)
        assert "Traceback" not in out + err, (argv, err)
        assert code == status, (argv, code, err)
        assert says in err, (argv, err)
        assert len(err.strip().splitlines()) <= 2, err  # the error and a pointer to --help


def test_mistakes_through_the_real_entry_point(tmp_path):
    """The same, through ``python -m flexwing`` as a separate process (two of them)."""
    for argv, status, says in [m for m in mistakes(tmp_path)
                               if m[0][:1] == ["claims"] or m[0][-1:] == ["0.3"]][:2]:
        code, out, err = run(argv, tmp_path)
        assert "Traceback" not in out + err and code == status and says in err, (argv, err)


def test_version_and_help(tmp_path):
    code, out, _ = run(["--version"], tmp_path)
    assert code == 0 and out.strip() == f"flexwing {__version__}"
    code, out, _ = run(["--help"], tmp_path)
    assert code == 0 and "examples:" in out and "flexwing simulate flexible_tips 0.5" in out
    assert "exit status" in out and "claims" in out


def test_simulate_writes_csv_json_and_an_annotated_png(tmp_path, capsys):
    assert cli.main(["simulate", "thick_middle", "0.5", "--out", str(tmp_path / "new")]) == 0
    out = tmp_path / "new"
    text = (out / "thick_middle_0.5.csv").read_text()
    assert text.startswith(f"# flexwing: {__version__}")
    assert "# units: t [s], x [m]" in text and "# design: thick_middle (W_r/W = 0.5)" in text
    df = pd.read_csv(out / "thick_middle_0.5.csv", comment="#")
    assert {"t", "x", "z", "theta", "speed", "acceleration"} <= set(df.columns)
    meta = json.loads((out / "thick_middle_0.5.json").read_text())
    assert meta["flexwing"] == __version__ and meta["ratio"] == 0.5
    assert meta["units"]["x"] == "m" and meta["paper_constants"]["planform"]["W"] == 0.042
    assert meta["range_m"] == pytest.approx(df["x"].iloc[-1])
    assert (out / "thick_middle_0.5.png").stat().st_size > 1000
    res = capsys.readouterr()
    assert "range" in res.out and "flying" in res.err


def test_the_png_is_annotated():
    from flexwing.flight import simulate, sweeps
    from flexwing.paper import designs

    wing = designs.flexible_tips(0.5)
    f = simulate.fly(wing)
    term = sweeps._terminal_columns(wing, {})
    fig = cli.annotated_figure(f, term)
    ax = fig.axes[0]
    assert "range" in ax.get_title() and f"{f.range:.3f}" in ax.get_title()
    texts = " ".join(t.get_text() for t in ax.texts)
    assert all(s in texts for s in ("β =", "V =", "Ω ="))
    labels = " ".join(ax.get_legend_handles_labels()[1])
    assert "landing" in labels and "H =" in labels


def test_sweep_writes_csv_with_units_and_progress(tmp_path, capsys):
    out = tmp_path / "made" / "s.csv"
    assert cli.main(["sweep", "thick_edges", "--n", "3", "--processes", "1",
                     "--out", str(out)]) == 0
    df = pd.read_csv(out, comment="#")
    assert len(df) == 3 and "terminal_status" in df
    assert "range [m]" in out.read_text() and "beta [deg]" in out.read_text()
    assert "3/3" in capsys.readouterr().err


def test_claims_prints_the_scorecard(capsys):
    assert cli.main(["claims", "--verdict", "input"]) == 0
    res = capsys.readouterr()
    assert "design.rho_s" in res.out and "reproduced:" in res.out
    assert "claims evaluated" in res.err


def test_live_slider_only_outside_the_book_build(monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    from flexwing.present.book import live_slider

    monkeypatch.setenv("FLEXWING_BOOK_BUILD", "1")
    assert live_slider() is None
    monkeypatch.delenv("FLEXWING_BOOK_BUILD")
    w = live_slider("flexible_tips")
    assert w is not None and w.widget.children[0].description == "L_r/L"
