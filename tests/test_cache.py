"""The study cache cannot lie: a corrupt or truncated entry is recomputed,
two builds writing at once agree, and a change in any input opens a new entry."""

import multiprocessing as mp
import os
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from flexwing import studies
from flexwing.base import cache as study_cache

CALLS = []


@studies.paper.persistent
def square_study(x, paper_like="a"):
    """A cheap study that records each real computation."""
    CALLS.append(x)
    return pd.DataFrame({"x": [x], "x2": [x * x], "tag": [paper_like]})


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("FLEXWING_CACHE", str(tmp_path))
    square_study.cache_clear()
    CALLS.clear()
    return tmp_path


def entries(root):
    return sorted(Path(root).rglob("square_study-*.pkl"))


def test_an_entry_is_reused_across_processes_and_calls(cache):
    a = square_study(3.0)
    square_study.cache_clear()  # a new kernel: only the disk is left
    b = square_study(3.0)
    assert CALLS == [3.0] and a.equals(b) and len(entries(cache)) == 1


@pytest.mark.parametrize("damage", ["truncate", "garbage", "empty", "flip-a-byte"])
def test_a_damaged_entry_is_recomputed_not_loaded(cache, damage):
    square_study(4.0)
    (path,) = entries(cache)
    blob = path.read_bytes()
    if damage == "truncate":
        path.write_bytes(blob[: len(blob) // 2])
    elif damage == "garbage":
        path.write_bytes(b"not a pickle at all")
    elif damage == "empty":
        path.write_bytes(b"")
    else:
        path.write_bytes(blob[:-5] + bytes([blob[-5] ^ 0xFF]) + blob[-4:])
    square_study.cache_clear()
    got = square_study(4.0)
    assert got["x2"].iloc[0] == 16.0 and CALLS == [4.0, 4.0]
    square_study.cache_clear()
    square_study(4.0)  # the entry was rewritten whole
    assert CALLS == [4.0, 4.0]


def test_a_change_in_any_argument_is_a_new_entry(cache):
    square_study(2.0)
    square_study(2.0, "b")
    square_study(2.0, paper_like="b")
    assert CALLS == [2.0, 2.0, 2.0] and len(entries(cache)) == 3


def test_a_change_in_sources_data_or_environment_is_a_new_folder(tmp_path, monkeypatch):
    root = tmp_path / "repo"
    (root / "flexwing" / "studies").mkdir(parents=True)
    (root / "data").mkdir()
    (root / "flexwing" / "studies" / "m.py").write_text("x = 1\n")
    (root / "data" / "claims.toml").write_text("a = 1\n")
    h0 = study_cache._source_hash(root)
    (root / "data" / "claims.toml").write_text("a = 2\n")
    study_cache._hash_of_sources.cache_clear()
    h1 = study_cache._source_hash(root)
    (root / "flexwing" / "studies" / "m.py").write_text("x = 2\n")
    study_cache._hash_of_sources.cache_clear()
    h2 = study_cache._source_hash(root)
    monkeypatch.setenv("FLEXWING_COMPILED", "0")
    h3 = study_cache._source_hash(root)
    assert len({h0, h1, h2, h3}) == 4
    assert "numpy" in study_cache._environment_tag() and "scipy" in study_cache._environment_tag()


def test_callers_cannot_change_what_the_next_caller_gets(cache):
    df = square_study(5.0)
    df.loc[0, "x2"] = -1.0
    assert square_study(5.0)["x2"].iloc[0] == 25.0


@studies.paper.persistent
def slow_study(x):
    """A study slow enough (0.3 s) that two builds are inside it at the same time."""
    CALLS.append(x)
    time.sleep(0.3)
    return {"x": x, "x2": x * x}


def _writer(args):
    where, x, start = args
    os.environ["FLEXWING_CACHE"] = where
    slow_study.cache_clear()
    while time.time() < start:  # all builds start together
        time.sleep(0.001)
    return float(slow_study(x)["x2"]), len(CALLS)


def test_two_builds_writing_at_once_agree_and_compute_once(cache):
    ctx = mp.get_context("fork")
    start = time.time() + 0.5
    with ctx.Pool(3) as pool:
        out = pool.map(_writer, [(str(cache), 7.0, start)] * 3, chunksize=1)
    assert [v for v, _ in out] == [49.0] * 3
    assert sum(n for _, n in out) == 1  # the lock let one build compute, the others read it
    assert len(list(Path(cache).rglob("slow_study-*.pkl"))) == 1
    assert not list(Path(cache).rglob("*.tmp"))


def test_a_study_is_byte_identical_from_two_clean_builds(tmp_path):
    """The same study computed by two fresh processes with empty caches: identical bytes."""
    code = ("import sys; from flexwing.flight import sweeps; "
            "df = sweeps.sweep('thick_edges', [0.2, 0.5, 1.0], processes=1); "
            "sys.stdout.write(df.to_csv(index=False, float_format='%.17g'))")
    outs = []
    for i in range(2):
        env = dict(os.environ, FLEXWING_CACHE=str(tmp_path / f"c{i}"))
        outs.append(subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                                   check=True, timeout=300).stdout)
    assert outs[0] == outs[1] and len(outs[0]) > 100


def test_studies_key_on_the_papers_numbers_not_on_the_registrys_verdict_fields(tmp_path):
    """Below the registry a study reads only the paper's numbers from data/claims.toml: a new
    kind or threshold keeps the studies cached, a changed value does not; the registry's own
    entries key on the whole file, and the committed scorecard (an output) keys nothing."""
    root = tmp_path / "repo"
    for layer in study_cache.HASHED_LAYERS:
        (root / "flexwing" / layer).mkdir(parents=True)
    (root / "data").mkdir()
    toml = root / "data" / "claims.toml"

    def hashes():
        study_cache._hash_of_sources.cache_clear()
        return (study_cache._source_hash(root, "studies"),
                study_cache._source_hash(root, "registry"))

    toml.write_text('[[claim]]\nid = "a"\nvalue = 1.0\nnote = "x"\n')
    s0, r0 = hashes()
    toml.write_text('[[claim]]\nid = "a"\nvalue = 1.0\nnote = "y"\nkind = "model"\n')
    s1, r1 = hashes()
    assert s1 == s0 and r1 != r0
    toml.write_text('[[claim]]\nid = "a"\nvalue = 2.0\nnote = "y"\nkind = "model"\n')
    s2, _ = hashes()
    assert s2 != s1
    (root / "data" / "scorecard.csv").write_text("id\na\n")
    assert hashes()[1] == study_cache._source_hash(root, "registry") and hashes()[0] == s2
    (root / "flexwing" / "registry" / "r.py").write_text("x = 1\n")
    s3, r3 = hashes()
    assert s3 == s2 and r3 != r1
