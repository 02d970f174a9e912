"""No module of heavylift.virtual_bus imports itself back, not even lazily.

Every import statement counts, at module level, inside functions and under
TYPE_CHECKING: a circle that only a deferred import keeps from failing is still one
design split over two files. The modules are read, not imported (no MuJoCo needed).
"""

from __future__ import annotations

import ast
from pathlib import Path

import heavylift.virtual_bus
from tests.import_graph import import_cycles

PACKAGE = "heavylift.virtual_bus"


def _modules() -> dict[str, Path]:
    modules = {}
    for root in map(Path, heavylift.virtual_bus.__path__):
        for path in root.rglob("*.py"):
            parts = list(path.relative_to(root).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            modules[".".join([PACKAGE, *parts])] = path
    return modules


def _imports(name: str, path: Path, modules: dict[str, Path]) -> set[str]:
    """The package's modules that `name` imports anywhere in its source."""
    found = set()
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names if alias.name in modules)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            for alias in node.names:
                if f"{module}.{alias.name}" in modules:
                    found.add(f"{module}.{alias.name}")  # a submodule
                elif module in modules:
                    found.add(module)
    found.discard(name)
    return found


def test_the_cycle_finder_finds_a_circle():
    assert import_cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert import_cycles({"a": {"b"}, "b": set()}) == []


def test_no_import_cycles_in_virtual_bus():
    modules = _modules()
    assert f"{PACKAGE}.medium" in modules and f"{PACKAGE}.rig.runner" in modules
    graph = {name: _imports(name, path, modules) for name, path in modules.items()}
    assert f"{PACKAGE}.confinement" in graph[f"{PACKAGE}.medium"]  # the walk sees imports
    assert import_cycles(graph) == []
