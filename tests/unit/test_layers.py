"""The package's layers: a module imports only its own layer and those below, no cycles.

0 frames, FE primitives, file I/O; 1 components (gears, bearings, shafts, housing, acoustics);
2 dynamics and the figures; 3 the case (the only layer reading config dicts). The imports are
read from the source (including those inside functions), so a test-time import cannot hide one.
"""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "src" / "axlewhine"
#: Top-level module or sub-package -> layer.
LAYERS = {"frames": 0, "fem": 0, "io": 0, "runlog": 0, "cache": 0,
          "gears": 1, "bearings": 1, "shafts": 1, "housing": 1, "acoustics": 1,
          "dynamics": 2, "plots": 2, "verify": 2,
          "case": 3}


def unit(path: Path) -> str:
    rel = path.relative_to(PACKAGE)
    return rel.parts[0].removesuffix(".py")


def imports(path: Path) -> set[str]:
    """Top-level units of ``axlewhine`` that ``path`` imports."""
    here = unit(path)
    depth = len(path.relative_to(PACKAGE).parts) - 1   # folders below the package
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0:
                names = [node.module or ""]
            elif node.level - 1 < depth:   # within the same sub-package
                names = [f"axlewhine.{here}"]
            else:
                base = node.module or ""
                names = [f"axlewhine.{base}"] if base else [f"axlewhine.{a.name}" for a in node.names]
        else:
            continue
        for name in names:
            parts = name.split(".")
            if parts[0] == "axlewhine" and len(parts) > 1:
                out.add(parts[1])
    return out - {here}


MODULES = sorted(p for p in PACKAGE.rglob("*.py") if p.name != "__init__.py" or p.parent != PACKAGE)


def test_every_unit_has_a_layer():
    assert {unit(p) for p in MODULES} <= set(LAYERS)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_a_module_imports_only_its_layer_and_below(path):
    mine = LAYERS[unit(path)]
    above = {u: LAYERS[u] for u in imports(path) if LAYERS[u] > mine}
    assert not above, f"{path.relative_to(PACKAGE)} (layer {mine}) imports {above}"


def test_no_cycle_between_units():
    graph = {}
    for path in MODULES:
        graph.setdefault(unit(path), set()).update(imports(path))
    state = {}

    def visit(node, trail):
        if state.get(node) == "open":
            raise AssertionError(f"import cycle: {' -> '.join([*trail, node])}")
        if state.get(node) == "done":
            return
        state[node] = "open"
        for nxt in sorted(graph.get(node, ())):
            visit(nxt, [*trail, node])
        state[node] = "done"

    for node in sorted(graph):
        visit(node, [])


def test_config_dicts_are_read_in_the_case_layer_only():
    """Below layer 3 nothing takes the merged config: no ``params["..."]``/``config["..."]``."""
    offenders = []
    for path in MODULES:
        if LAYERS[unit(path)] >= 3:
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if (isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name)
                    and node.value.id in ("params", "config")
                    and isinstance(node.slice, ast.Constant) and isinstance(node.slice.value, str)):
                offenders.append(f"{path.relative_to(PACKAGE)}:{node.lineno}")
    assert not offenders, offenders
