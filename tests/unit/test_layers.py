"""The package's layers: a module imports only its own layer and those below, no cycles.

0 frames, FE primitives, file I/O, job logging and threads, the scheduler's wake-ups;
1 components (gears, bearings, shafts, housing, acoustics); 2 dynamics and the figures; 3 the case
(the only layer reading config dicts). The imports are read from the source (including those
inside functions), so a test-time import cannot hide one.
"""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "src" / "axlewhine"
#: Top-level module or sub-package -> layer.
LAYERS = {"frames": 0, "fem": 0, "io": 0, "runlog": 0, "jobthreads": 0, "cache": 0, "sources": 0,
          "scheduler_wakeups": 0, "param_serialization": 0,
          "gears": 1, "bearings": 1, "shafts": 1, "housing": 1, "acoustics": 1,
          "dynamics": 2, "plots": 2, "verify": 2, "findings": 2,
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


#: Parameter names of the merged configuration: no function below layer 3 takes one.
CONFIG_NAMES = ("params", "config", "cfg")
#: Parameter names a config section goes by (``gear_sets.<name>``, ``acoustics.spectrum``, ...).
SECTION_NAMES = ("gear_set", "spectrum", "acoustics", "section", "sections", "data", "entries",
                 "interpolation", "settings", "bearings", "layout", "shaft", "ease_off",
                 "misalignment")
#: Readers left below layer 3 (path:function -> why); each must still exist.
LEFT: dict[str, str] = {}


def _is_record(annotation) -> bool:
    """Whether an annotation is a string-keyed mapping of non-array values (or a sequence or
    optional of one): what a config section is, unlike a dict of arrays or tables."""
    if annotation is None:
        return False
    if isinstance(annotation, ast.BinOp):
        return _is_record(annotation.left) or _is_record(annotation.right)
    base = annotation.value if isinstance(annotation, ast.Subscript) else annotation
    name = base.attr if isinstance(base, ast.Attribute) else getattr(base, "id", "")
    if name in ("dict", "Dict", "Mapping", "MutableMapping"):
        if not isinstance(annotation, ast.Subscript):
            return True
        text = ast.unparse(annotation.slice)
        return not any(t in text for t in ("ndarray", "DataFrame"))
    if name in ("Sequence", "list", "tuple", "Iterable", "Optional") and isinstance(annotation,
                                                                                 ast.Subscript):
        items = annotation.slice.elts if isinstance(annotation.slice, ast.Tuple) else [
            annotation.slice]
        return any(_is_record(a) for a in items)
    return False


def _aliases(fn, name: str) -> set[str]:
    """``name`` and the names bound to it: ``x = name``, ``x = name or ...``, ``for x in name``,
    ``for i, x in enumerate(name)``."""
    out = {name}
    for _ in range(3):
        for node in ast.walk(fn):
            value, target = None, None
            if isinstance(node, ast.Assign) and len(node.targets) == 1:
                value, target = node.value, node.targets[0]
                if isinstance(value, ast.BoolOp):
                    value = next((v for v in value.values
                                  if isinstance(v, ast.Name) and v.id in out), None)
            elif isinstance(node, (ast.For, ast.comprehension)):
                value, target = node.iter, node.target
                if (isinstance(value, ast.Call) and getattr(value.func, "id", "") == "enumerate"
                        and isinstance(target, ast.Tuple)):
                    value, target = value.args[0], target.elts[-1]
            if isinstance(value, ast.Name) and value.id in out and isinstance(target, ast.Name):
                out.add(target.id)
    return out


def _reads_by_key(fn, names: set[str]) -> bool:
    """Whether ``fn`` reads one of ``names`` by key: ``x["k"]``, ``x[k]`` (a name ``k``, not an
    index or a slice), ``x.get``/``items``/``keys``/``values``, ``k in x``, ``**x``."""
    for node in ast.walk(fn):
        if (isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name)
                and node.value.id in names and (isinstance(node.slice, ast.Name) or (
                    isinstance(node.slice, ast.Constant) and isinstance(node.slice.value, str)))):
            return True
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                and node.value.id in names and node.attr in ("get", "items", "keys", "values")):
            return True
        if isinstance(node, ast.Compare) and any(
                isinstance(op, (ast.In, ast.NotIn)) and isinstance(c, ast.Name) and c.id in names
                for op, c in zip(node.ops, node.comparators)):
            return True
        if isinstance(node, ast.keyword) and node.arg is None and isinstance(
                node.value, ast.Name) and node.value.id in names:
            return True
    return False


def config_readers(tree: ast.AST) -> list[tuple[int, str, str]]:
    """(line, function, parameter) of every function in ``tree`` that reads a config dict."""
    out = []
    for fn in ast.walk(tree):
        if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        for arg in fn.args.posonlyargs + fn.args.args + fn.args.kwonlyargs:
            record, unannotated = _is_record(arg.annotation), arg.annotation is None
            reads = _reads_by_key(fn, _aliases(fn, arg.arg))
            if ((arg.arg in CONFIG_NAMES and (record or (unannotated and reads)))
                    or (arg.arg in SECTION_NAMES and record and reads)):
                out.append((fn.lineno, fn.name, arg.arg))
    return out


#: Each config reader this rule moved out of layers 0-2, as it was.
OLD_READERS = {
    "from_gear_set": "def f(cls, gear_set: dict, method: str):\n    p = gear_set['pinion']",
    "bearing_from_mapping": "def f(data: Mapping[str, float], e: float):\n"
                            "    return int(data['rollers'])",
    "layouts_from_params": "def f(params: Mapping):\n    return _get(params, 'layout.x')",
    "_get": "def f(params: Mapping, path: str):\n    node = params\n"
            "    for key in path.split('.'):\n        node = node[key]",
    "_section_values": "def f(section: Mapping[str, float], i: int):\n"
                       "    return {k: float(section[k]) for k in KEYS}",
    "spectrum_lines": "def f(spectrum: dict, grid_hz: np.ndarray):\n"
                      "    return spectrum['band_hz']",
    "case_sound_power": "def f(bands: list[dict], acoustics: dict):\n"
                        "    return acoustics['sphere_radius']",
    "band_transfer": "def f(density: float, interpolation: dict | None = None):\n"
                     "    settings = interpolation or {'tolerance': 0.0}\n"
                     "    return settings['tolerance']",
}


@pytest.mark.parametrize("name", OLD_READERS)
def test_the_rule_catches_each_old_config_reader(name):
    assert config_readers(ast.parse(OLD_READERS[name]))


def test_the_rule_passes_dicts_of_data():
    """NPZ contents, tables and JSON summaries are data, not config sections."""
    code = ("def f(data: dict[str, np.ndarray], bands: list[dict], summary: dict):\n"
            "    return data['points'], bands[0]['grid'], summary['n_dofs']")
    assert not config_readers(ast.parse(code))


def test_config_dicts_are_read_in_the_case_layer_only():
    """Below layer 3 no function reads the merged config or one of its sections.

    Flagged: (1) any subscript ``params["..."]``/``config["..."]``, and a parameter named
    ``params``, ``config`` or ``cfg`` annotated as a mapping (the merged config, however it is
    read), or unannotated and read by key (an array of surface parameters is not); (2) a parameter
    named as a section goes (:data:`SECTION_NAMES`), annotated as a string-keyed mapping of
    non-array values (``dict``, ``Mapping[str, float]``, a sequence or optional of one; a
    ``dict[str, np.ndarray]`` of NPZ arrays is data), that the function reads by key
    (``x["k"]``, ``x[k]`` with a name ``k``, ``.get``/``.items``, ``k in x``, ``**x``), itself
    or through a name bound to it (``s = x or {...}``, ``for s in x``). Components take typed SI arguments; the
    case layer unpacks the config. :data:`OLD_READERS` holds each reader this rule moved out.
    """
    offenders, left = [], set()
    for path in MODULES:
        if LAYERS[unit(path)] >= 3:
            continue
        rel = path.relative_to(PACKAGE)
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if (isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name)
                    and node.value.id in ("params", "config")
                    and isinstance(node.slice, ast.Constant) and isinstance(node.slice.value, str)):
                offenders.append(f"{rel}:{node.lineno}")
        for line, fn, arg in config_readers(tree):
            if f"{rel}:{fn}" in LEFT:
                left.add(f"{rel}:{fn}")
            else:
                offenders.append(f"{rel}:{line} {fn}({arg})")
    assert not offenders, offenders
    assert left == set(LEFT), f"no longer config readers, take them off LEFT: {set(LEFT) - left}"
