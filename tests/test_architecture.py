"""Import direction and import circles over the whole tree (issue 21, items 3 and 4).

The layers, bottom to top::

    robot < perception < skills < tasks < assistant < bench

A module may import its own layer and the layers below it, never one above. Every import
statement counts, wherever it is: at module level, inside a function (a "lazy" import is still a
dependency, only a later one) and under ``if TYPE_CHECKING:`` (the names are still used). The
one sanctioned way for a lower layer to reach code declared above it is the package's entry
points in pyproject.toml, read through robot/plugins.py: ``robot_assistant.config`` (config
sections, assembled by robot/config.py) and ``robot_assistant.commands`` (the ``bench``
command, found by assistant/cli.py). Those are metadata lookups, not imports, so no import
is exempt here.

No circles: the graph of these imports between modules (same strictness, parent packages'
``__init__`` not added implicitly) has no strongly connected component of more than one module.
Both checks are also run on small synthetic trees, so they are seen to fail.
"""
from __future__ import annotations

import ast
import dataclasses
import importlib
import inspect
import tomllib
from dataclasses import dataclass
from pathlib import Path

import networkx as nx
import pytest
import yaml

from robot.config import DEFAULT_CONFIG, REPO_ROOT, config_class
from robot.errors import RobotAssistantError

LAYERS = ("robot", "perception", "skills", "tasks", "assistant", "bench")   # bottom first
RANK = {name: i for i, name in enumerate(LAYERS)}


@dataclass(frozen=True)
class Edge:
    """``source`` imports ``target`` (both dotted module names) at ``line`` of ``path``."""

    source: str
    target: str
    path: str
    line: int


def modules(root: Path) -> dict[str, Path]:
    """Every module of the layered packages under ``root``, by dotted name (a package is its ``__init__``)."""
    found: dict[str, Path] = {}
    for layer in LAYERS:
        for f in sorted((root / layer).rglob("*.py")):
            parts = list(f.relative_to(root).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            found[".".join(parts)] = f
    return found


def _known(name: str, mods: dict[str, Path]) -> str | None:
    """The nearest module of the tree ``name`` is or lies in (``robot.config.Config`` -> ``robot.config``)."""
    while name and name not in mods:
        name = name.rpartition(".")[0]
    return name or None


def imports(root: Path) -> list[Edge]:
    """Every import of one tree module by another, from every ``import`` / ``from`` statement anywhere."""
    mods = modules(root)
    edges: list[Edge] = []
    for name, path in mods.items():
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
        for node in ast.walk(tree):
            targets: list[str] = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = package[: len(package) - (node.level - 1)]
                    base = ".".join(up + ([base] if base else []))
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in mods else base for a in node.names]
            for t in targets:
                target = _known(t, mods)
                if target is not None and target != name:
                    edges.append(Edge(name, target, str(path.relative_to(root)), node.lineno))
    return edges


def upward(edges: list[Edge]) -> list[str]:
    """One line per import of a higher layer."""
    return [f"{e.path}:{e.line}: {e.source} ({e.source.split('.')[0]}) imports {e.target} "
            f"({e.target.split('.')[0]}), a layer above it" for e in edges
            if RANK[e.target.split(".")[0]] > RANK[e.source.split(".")[0]]]


def circles(edges: list[Edge]) -> list[str]:
    """One line per import circle (strongly connected component of more than one module): a cycle through it."""
    graph = nx.DiGraph()
    where = {}
    for e in edges:
        graph.add_edge(e.source, e.target)
        where.setdefault((e.source, e.target), f"{e.path}:{e.line}")
    out = []
    for component in nx.strongly_connected_components(graph):
        if len(component) > 1:
            cycle = nx.find_cycle(graph.subgraph(component))
            steps = " -> ".join(f"{a} ({where[a, b]})" for a, b in cycle)
            out.append(f"{len(component)} modules import each other ({', '.join(sorted(component))}); "
                       f"one circle: {steps} -> {cycle[0][0]}")
    return sorted(out)


def test_no_module_imports_a_layer_above_it():
    bad = upward(imports(REPO_ROOT))
    assert not bad, ("imports against the layer order " + " < ".join(LAYERS) + " (move the code down, pass it in, "
                     "or declare it as an entry point in pyproject.toml):\n" + "\n".join(bad))


def test_no_import_circles():
    found = circles(imports(REPO_ROOT))
    assert not found, ("import circles (move what both need into a module below both, or name it as a Protocol):\n"
                       + "\n".join(found))


def test_every_layer_is_seen():
    """The walk finds the tree (an empty walk would pass the two tests above vacuously)."""
    pairs = {(e.source, e.target) for e in imports(REPO_ROOT)}
    assert {source.split(".")[0] for source, _ in pairs} == set(LAYERS)
    assert ("assistant.cli", "robot.plugins") in pairs                                  # module level
    assert ("assistant.dialog.manager", "assistant.dialog.conversation") in pairs       # inside a function


def _tree(root: Path, files: dict[str, str]) -> Path:
    for rel, text in files.items():
        p = root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text, encoding="utf-8")
    for layer in LAYERS:
        (root / layer).mkdir(exist_ok=True)
        (root / layer / "__init__.py").touch()
    return root


def test_the_checks_catch_a_lazy_upward_import_and_a_circle(tmp_path):
    root = _tree(tmp_path, {
        "robot/low.py": "def f():\n    from assistant.top import g\n",          # lazy, still upward
        "assistant/top.py": "def g() -> None:\n    pass\n",
        "perception/a.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from perception.b import B\n",
        "perception/b.py": "from . import a\n",                                  # relative: perception.a
    })
    edges = imports(root)
    assert upward(edges) == ["robot/low.py:2: robot.low (robot) imports assistant.top (assistant), a layer above it"]
    (circle,) = circles(edges)
    assert "perception.a, perception.b" in circle and "perception/b.py:1" in circle
    assert circles([e for e in edges if e.source != "perception.b"]) == []


def test_entry_points_name_modules_of_the_layers():
    """The sanctioned upward lookups (pyproject entry points) point into the layered packages, at a layer
    above robot for config sections (robot's own are in robot/config.py) and above assistant for commands."""
    project = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    groups = project["entry-points"]
    mods = modules(REPO_ROOT)
    for group, lowest in (("robot_assistant.config", "perception"), ("robot_assistant.commands", "bench")):
        assert groups[group], group
        for name, value in groups[group].items():
            module = value.split(":")[0]
            assert module in mods, f"{group}: {name} = {value} names no module of the tree"
            assert RANK[module.split(".")[0]] >= RANK[lowest], f"{group}: {name} = {value} is below {lowest}"


def test_config_sections_are_the_shipped_config_keys():
    """Every top-level key of config.yaml is a registered section (or robot's own), and no section is missing."""
    keys = set(yaml.safe_load(DEFAULT_CONFIG.read_text(encoding="utf-8")))
    fields = {f.name for f in dataclasses.fields(config_class())} - {"source"}
    assert keys == fields


@pytest.mark.parametrize("layer", LAYERS[1:])
def test_each_layer_declares_its_errors_on_the_common_base(layer):
    """Errors live next to the code raising them, and every one is a RobotAssistantError (the CLI's catch-all)."""
    found = [m for m in modules(REPO_ROOT) if m.split(".")[0] == layer and m.endswith(".errors")]
    if layer == "skills":                       # skills report failures as statuses (skills/base.py: Status)
        assert found == []
        return
    assert found, f"{layer} has no errors module"
    for name in found:
        classes = [c for _, c in inspect.getmembers(importlib.import_module(name), inspect.isclass)
                   if c.__module__ == name]
        assert classes and all(issubclass(c, RobotAssistantError) for c in classes), name
