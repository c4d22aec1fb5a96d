"""The code digest of a script follows imports moved into functions (lazy imports of start-up
trimming), so a lazily imported module's edit still reruns the script's jobs; the import lines
it reads are every import statement of the source."""

import ast
from pathlib import Path

from axlewhine.sources import PACKAGE_DIR, import_statements, imported_modules

ROOT = Path(__file__).resolve().parents[2]


def test_function_level_imports_are_followed(tmp_path):
    script = tmp_path / "lazy.py"
    script.write_text("def main():\n    from axlewhine.dynamics.periodic import shoot\n    return shoot\n")
    files = {p.relative_to(PACKAGE_DIR).as_posix() for p in imported_modules(script)}
    assert {"dynamics/periodic.py", "dynamics/nonlinear.py", "gears/excitation.py"} <= files


def test_sound_power_digest_covers_the_lazily_imported_bem():
    """radiation imports the BEM inside band_transfer; the sound_power script's digest holds it."""
    files = {p.relative_to(PACKAGE_DIR).as_posix() for p in imported_modules(ROOT / "scripts/sound_power.py")}
    assert {"acoustics/bem.py", "acoustics/assembly.py", "acoustics/atv.py"} <= files


def import_nodes(statements) -> set[str]:
    return {ast.dump(n) for n in statements if isinstance(n, ast.Import | ast.ImportFrom)}


def test_the_import_lines_are_every_import_of_the_source():
    """Against each file's whole syntax tree (package, scripts, workflow tests' helpers): no
    import is missed; the extra ones are lines of strings that read like imports."""
    files = [*PACKAGE_DIR.rglob("*.py"), *(ROOT / "scripts").glob("*.py")]
    assert len(files) > 150
    for path in files:
        source = path.read_text()
        whole = import_nodes(ast.walk(ast.parse(source)))
        assert whole <= import_nodes(import_statements(source)), path
    planted = "def f():\n    try: import axlewhine.io\n    except ImportError: pass\n"
    assert import_nodes(ast.walk(ast.parse(planted))) - import_nodes(import_statements(planted))


def test_multiline_and_prose_lines():
    source = ('"""\nfrom the start, import what is needed\n"""\n'
              "from axlewhine.gears import (\n    ltca,  # the contact\n    mesh_table,\n)\n"
              "def g():\n    import axlewhine.io as io  # (lazy\n")
    names = {(type(n).__name__, getattr(n, "module", None), tuple(a.name for a in n.names))
             for n in import_statements(source)}
    assert names == {("ImportFrom", "axlewhine.gears", ("ltca", "mesh_table")),
                     ("Import", None, ("axlewhine.io",))}
