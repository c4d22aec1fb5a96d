"""The code digest of a script follows imports moved into functions (lazy imports of start-up
trimming), so a lazily imported module's edit still reruns the script's jobs."""

from pathlib import Path

from axlewhine.sources import PACKAGE_DIR, imported_modules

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
