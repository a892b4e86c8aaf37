"""The import graph of the flexwing package, read from its source with ``ast``, and its drawing.

Every ``import`` and ``from ... import`` of a flexwing module counts, at the top of a module and
inside functions alike (an import hidden in a function is still a dependency). An edge
``a -> b`` means module ``a`` imports module ``b``; ``from flexwing.x import y`` is an edge to
``flexwing.x.y`` when ``y`` is a module and to ``flexwing.x`` otherwise; importing a submodule
also runs its package's ``__init__``, which is not counted as a separate edge.

The layers are the package's folders, in the order data flows (``LAYERS``); the modules at the
package's top (the command line, the benchmark, the prefill driver) sit above them all. The
layer test (tests/test_layers.py) reads the graph from here; ``python tools/import_graph.py
OUT.svg`` draws it: one column per layer, upward edges in red (there should be none), and prints
the number of modules, edges, cycles and upward edges.

Usage: python tools/import_graph.py [OUT.svg|OUT.png]
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = "flexwing"
#: The layer folders, bottom first: a module may import from its own layer and those before it.
LAYERS = ("base", "paper", "derive", "models", "flight", "studies", "registry", "present")
TOP = "entry points"  # the modules at the package's top: __main__, cli, bench, prefill


def modules(root: Path = ROOT) -> dict[str, Path]:
    """{dotted module name: file} of every module of the package (packages by their
    ``__init__``)."""
    out = {}
    for path in sorted((root / PACKAGE).rglob("*.py")):
        parts = list(path.relative_to(root).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def layer(module: str) -> str:
    """The layer a module belongs to: its folder under flexwing/, or TOP."""
    parts = module.split(".")
    if len(parts) >= 2 and parts[1] in LAYERS:
        return parts[1]
    return TOP


def rank(module: str) -> int:
    """Position of the module's layer in the data flow (TOP above every layer)."""
    name = layer(module)
    return len(LAYERS) if name == TOP else LAYERS.index(name)


def _imported(node: ast.AST, module: str, is_package: bool, known) -> list[str]:
    """The flexwing modules an Import / ImportFrom node names."""
    if isinstance(node, ast.Import):
        names = [a.name for a in node.names]
    else:
        if node.level:
            base = module.split(".") if is_package else module.split(".")[:-1]
            base = base[:len(base) - (node.level - 1)]
            target = ".".join(base + ([node.module] if node.module else []))
        else:
            target = node.module or ""
        names = [f"{target}.{a.name}" if f"{target}.{a.name}" in known else target
                 for a in node.names]
    out = []
    for name in names:
        if name != PACKAGE and not name.startswith(PACKAGE + "."):
            continue
        while name and name not in known:  # flexwing.x.function -> flexwing.x
            name = name.rpartition(".")[0]
        if name:
            out.append(name)
    return out


def imports(root: Path = ROOT) -> dict[str, dict[str, list[int]]]:
    """{module: {imported module: [line numbers]}}, every import of the package's own modules
    (top level and inside functions), read with ``ast``; a module's import of itself or of a
    package it sits in is left out."""
    known = modules(root)
    graph: dict[str, dict[str, list[int]]] = {}
    for module, path in known.items():
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        edges: dict[str, list[int]] = {}
        for node in ast.walk(tree):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                for target in _imported(node, module, path.name == "__init__.py", known):
                    if target != module and not module.startswith(target + "."):
                        edges.setdefault(target, []).append(node.lineno)
        graph[module] = edges
    return graph


def cycles(graph) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan): each is a set of
    modules that import one another, directly or through others."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, {}):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(max(10000, sys.getrecursionlimit()))
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def upward(graph) -> list[tuple[str, str, list[int]]]:
    """Edges from a module to a module of a higher layer: (importer, imported, lines)."""
    return [(a, b, lines) for a, targets in sorted(graph.items())
            for b, lines in sorted(targets.items()) if rank(b) > rank(a)]


def draw(graph, out: Path) -> None:
    """One column per layer, bottom layer on the left; grey edges go to a lower layer or
    sideways within a layer, red ones (there should be none) to a higher layer."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyArrowPatch

    columns = list(LAYERS) + [TOP]
    members = {c: sorted(m for m in graph if layer(m) == c) for c in columns}
    pos = {}
    for i, c in enumerate(columns):
        for j, m in enumerate(members[c]):
            pos[m] = (i * 3.0, -j * 1.0)
    height = max(len(v) for v in members.values())
    fig, ax = plt.subplots(figsize=(3.1 * len(columns), 0.55 * height + 1.6))
    for a, targets in graph.items():
        for b in targets:
            up = rank(b) > rank(a)
            (x0, y0), (x1, y1) = pos[a], pos[b]
            rad = 0.35 if x0 == x1 else 0.08
            ax.add_patch(FancyArrowPatch((x0, y0), (x1, y1), arrowstyle="-|>", mutation_scale=7,
                                         connectionstyle=f"arc3,rad={rad}", lw=1.6 if up else 0.4,
                                         color="#d62728" if up else "#9e9e9e", alpha=1 if up else 0.5,
                                         shrinkA=6, shrinkB=6, zorder=3 if up else 1))
    for m, (x, y) in pos.items():
        label = m.removeprefix(PACKAGE + ".") if m != PACKAGE else PACKAGE
        ax.text(x, y, label, ha="center", va="center", fontsize=8, zorder=4,
                bbox={"boxstyle": "round,pad=0.25", "fc": "white", "ec": "#555555", "lw": 0.6})
    for i, c in enumerate(columns):
        ax.text(i * 3.0, 1.2, c, ha="center", va="bottom", fontsize=11, weight="bold")
    n_edges = sum(len(t) for t in graph.values())
    ax.set_title(f"flexwing imports: {len(graph)} modules, {n_edges} edges, "
                 f"{len(cycles(graph))} cycles, {len(upward(graph))} upward edges (red)",
                 fontsize=12, pad=22)
    ax.set_xlim(-1.8, 3.0 * (len(columns) - 1) + 1.8)
    ax.set_ylim(-height - 0.2, 2.0)
    ax.axis("off")
    fig.savefig(out, bbox_inches="tight")
    plt.close(fig)


def main(argv: list[str]) -> int:
    graph = imports()
    found, up = cycles(graph), upward(graph)
    n_edges = sum(len(t) for t in graph.values())
    print(f"{len(graph)} modules, {n_edges} edges, {len(found)} cycles, {len(up)} upward edges")
    for comp in found:
        print("cycle:", " <-> ".join(comp))
    for a, b, lines in up:
        print(f"upward: {a} (line {lines[0]}) imports {b}")
    if argv:
        draw(graph, Path(argv[0]))
        print(f"drawn: {argv[0]}")
    return 1 if found or up else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
