"""The package's layers: data flows one way, folder by folder, and the study cache knows it.

The imports are read from the source with ``ast`` (tools/import_graph.py), those inside
functions included, so that an import cannot dodge the rule by hiding in a function body.
"""

import shutil
import sys
from pathlib import Path

import pytest

from flexwing.base import cache

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
import import_graph  # noqa: E402

GRAPH = import_graph.imports()


def _show(edges):
    return "\n".join(f"  {a} (line {lines[0]}) imports {b}" for a, b, lines in edges)


def test_every_folder_is_a_layer():
    folders = {p.name for p in (ROOT / "flexwing").iterdir()
               if p.is_dir() and (p / "__init__.py").exists()}
    assert folders == set(import_graph.LAYERS)


def test_no_module_imports_a_higher_layer():
    up = import_graph.upward(GRAPH)
    assert not up, "imports from a lower layer into a higher one:\n" + _show(up)


def test_no_study_or_registry_module_imports_the_presentation_layer():
    bad = [(a, b, lines) for a, targets in GRAPH.items() for b, lines in targets.items()
           if import_graph.layer(a) in ("studies", "registry")
           and import_graph.layer(b) in ("present", import_graph.TOP)]
    assert not bad, "the study cache's hash skips present/, so:\n" + _show(bad)


def test_base_imports_nothing_else_of_flexwing():
    bad = [(a, b, lines) for a, targets in GRAPH.items() for b, lines in targets.items()
           if import_graph.layer(a) == "base" and import_graph.layer(b) != "base"]
    assert not bad, _show(bad)


def test_no_import_cycles():
    found = import_graph.cycles(GRAPH)
    assert not found, "modules that import one another: " + "; ".join(
        " <-> ".join(c) for c in found)


def test_the_checks_see_an_upward_import_hidden_in_a_function(tmp_path):
    """The checks can fail: a copy of the package with a study importing a figure module
    inside a function, and a model importing a study at the top (which closes a cycle)."""
    shutil.copytree(ROOT / "flexwing", tmp_path / "flexwing",
                    ignore=shutil.ignore_patterns("__pycache__", "*.nbi", "*.nbc"))
    study = tmp_path / "flexwing" / "studies" / "tunnel.py"
    study.write_text(study.read_text(encoding="utf-8")
                     + "\n\ndef _peek():\n    from flexwing.present import figures\n\n"
                       "    return figures\n", encoding="utf-8")
    model = tmp_path / "flexwing" / "models" / "rigid.py"
    model.write_text("from flexwing.studies import paper as _p  # noqa\n"
                     + model.read_text(encoding="utf-8"), encoding="utf-8")
    graph = import_graph.imports(tmp_path)
    up = {(a, b) for a, b, _ in import_graph.upward(graph)}
    assert ("flexwing.studies.tunnel", "flexwing.present.figures") in up
    assert ("flexwing.models.rigid", "flexwing.studies.paper") in up
    assert any("flexwing.models.rigid" in c and "flexwing.studies.paper" in c
               for c in import_graph.cycles(graph))


def test_the_cache_hashes_exactly_the_layers_below_present():
    below = import_graph.LAYERS[:import_graph.LAYERS.index("present")]
    assert tuple(cache.HASHED_LAYERS) == tuple(below)


@pytest.mark.parametrize("folder, keys", [
    ("present", False), ("studies", True), ("registry", True), ("base", True), ("models", True),
])
def test_the_cache_hash_follows_the_folders(tmp_path, folder, keys):
    """Editing a module of a hashed layer changes the study cache's key; editing the
    presentation layer or an entry point does not (tested on a copy of the source)."""
    shutil.copytree(ROOT / "flexwing", tmp_path / "flexwing",
                    ignore=shutil.ignore_patterns("__pycache__", "*.nbi", "*.nbc"))
    shutil.copytree(ROOT / "data", tmp_path / "data")
    before = cache._hash_of_sources(str(tmp_path), "env")
    cache._hash_of_sources.cache_clear()
    new = tmp_path / "flexwing" / folder / "_added_for_the_test.py"
    new.write_text("X = 1\n", encoding="utf-8")
    after = cache._hash_of_sources(str(tmp_path), "env")
    cache._hash_of_sources.cache_clear()
    assert (before != after) is keys
    (tmp_path / "flexwing" / "cli.py").write_text("# an entry point edited\n", encoding="utf-8")
    assert cache._hash_of_sources(str(tmp_path), "env") == after
    cache._hash_of_sources.cache_clear()
