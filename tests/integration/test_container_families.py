"""Per-stage container families: every rule names a family whose packages cover its script.

The families are the optional-dependency groups of pyproject.toml (core = the base dependencies,
"fem" and "bem" add to it); each has an Apptainer definition and a Dockerfile in containers/, both
generated from its one entry in containers/families.toml (containers/render.py). A
rule's script, with every project module it reaches (imports inside functions included), may import
only the packages of its family, so a job runs inside its image with `--sdm apptainer`.
"""

import ast
import importlib.util
import re
import sys
import tomllib
from importlib.metadata import packages_distributions
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.version import Version

ROOT = Path(__file__).resolve().parents[2]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
#: Top-level module -> distributions providing it, read once (a scan of site-packages).
DISTRIBUTIONS = packages_distributions()
RULE = re.compile(r"^rule (\w+):\n(.*?)(?=^rule |\Z)", re.S | re.M)


def family_requirements() -> dict[str, list[Requirement]]:
    """Requirements of each family: the base dependencies plus the family's extra."""
    base = [Requirement(r) for r in PYPROJECT["project"]["dependencies"]]
    extras = PYPROJECT["project"]["optional-dependencies"]
    families = {"core": base}
    for name in ("fem", "bem"):
        families[name] = base + [Requirement(r) for r in extras[name]]
    return families


def import_names(requirements: list[Requirement]) -> set[str]:
    """Top-level module names the requirements' distributions provide."""
    wanted = {r.name.lower().replace("_", "-") for r in requirements}
    return {module for module, dists in DISTRIBUTIONS.items()
            if any(d.lower().replace("_", "-") in wanted for d in dists)}


def third_party_modules() -> set[str]:
    """Top-level modules of every distribution any family may bring in."""
    everything = [Requirement(r) for group in PYPROJECT["project"]["optional-dependencies"].values() for r in group]
    return import_names(everything + [Requirement(r) for r in PYPROJECT["project"]["dependencies"]])


def rules() -> list[tuple[str, str, str]]:
    """(rule, container family, script path) of every rule with a script."""
    found = []
    for smk in sorted((ROOT / "workflow/rules").glob("*.smk")):
        for name, body in RULE.findall(smk.read_text()):
            family = re.search(r'container:\s*\n\s*CONTAINERS\["(\w+)"\]', body)
            script = re.search(r'script:\s*\n\s*"([^"]+)"', body)
            assert family, f"rule {name} in {smk.name} names no CONTAINERS family"
            if script:
                found.append((name, family.group(1), str((smk.parent / script.group(1)).resolve())))
    return found


def module_file(module: str) -> Path | None:
    """Source file of a project module, or None for a package attribute / foreign module."""
    base = ROOT / "src" / Path(*module.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.exists():
            return candidate
    return None


def reached_imports(script: Path) -> set[str]:
    """Top-level names of every module imported by the script and the project modules it reaches."""
    seen, todo, names = set(), [script], set()
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        for node in ast.walk(ast.parse(path.read_text())):
            modules = []
            if isinstance(node, ast.Import):
                modules = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                modules = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            for module in modules:
                names.add(module.split(".")[0])
                found = module_file(module) if module.startswith("axlewhine") else None
                if found:
                    todo.append(found)
    return names


FAMILIES = family_requirements()
RENDER_SPEC = importlib.util.spec_from_file_location("render", ROOT / "containers/render.py")
RENDER = importlib.util.module_from_spec(RENDER_SPEC)
RENDER_SPEC.loader.exec_module(RENDER)


def test_definitions_and_dockerfiles_are_generated_from_the_one_package_list():
    for path, text in RENDER.rendered().items():
        assert path.read_text() == text, f"{path.name} is not what containers/render.py writes: run it"


def test_the_package_lists_name_the_pyproject_families_and_an_all_in_one_image():
    listed = RENDER.families()
    assert {name: spec["extras"] for name, spec in listed.items()} == {
        "core": [], "fem": ["fem"], "bem": ["bem"], "all": ["fem", "bem"]}
    assert listed["fem"]["debian"] == listed["bem"]["debian"] == listed["all"]["debian"]


def test_every_family_has_a_definition_and_a_dockerfile():
    """Each installs its family's dependencies as pyproject.toml states them, with the pins, then
    the project alone (before the source copy in the Dockerfile, so a source edit keeps that layer)."""
    for family in FAMILIES:
        extras = PYPROJECT["project"]["optional-dependencies"].get(family, [])
        wanted = [*PYPROJECT["project"]["dependencies"], *extras]
        definition = (ROOT / f"containers/{family}.def").read_text()
        dockerfile = (ROOT / f"containers/Dockerfile.{family}").read_text()
        for text in (definition, dockerfile):
            deps = next(line for line in text.splitlines() if "-c /opt/axlewhine/constraints.txt" in line)
            assert all(f'"{r}"' in deps for r in wanted), (family, deps)
            assert "pip install --no-cache-dir --no-deps /opt/axlewhine && pip check" in text
        assert dockerfile.index(deps) < dockerfile.index("COPY src ") < dockerfile.index("--no-deps")


def test_common_smk_names_every_family_image():
    text = (ROOT / "workflow/rules/common.smk").read_text()
    for family in FAMILIES:
        assert f'"{family}": os.path.join(WORKFLOW_DIR, "containers", "{family}.sif")' in text


@pytest.mark.parametrize("rule, family, script", rules(),
                         ids=lambda v: v if isinstance(v, str) and "/" not in v else "")
def test_rule_script_imports_only_its_family(rule, family, script):
    foreign = third_party_modules() - import_names(FAMILIES[family])
    used = reached_imports(Path(script)) & foreign
    assert not used, f"rule {rule} runs in the {family} image but its script reaches {sorted(used)}"


def test_constraints_pin_versions_inside_the_pyproject_ranges():
    pins = {}
    for line in (ROOT / "containers/constraints.txt").read_text().splitlines():
        if line and not line.startswith("#"):
            name, version = line.split("==")
            pins[name.lower().replace("_", "-")] = Version(version)
    for requirements in FAMILIES.values():
        for req in requirements:
            pinned = pins.get(req.name.lower().replace("_", "-"))
            assert pinned is not None, f"{req.name} is not pinned in containers/constraints.txt"
            assert req.specifier.contains(pinned), f"{req.name}=={pinned} is outside pyproject's {req.specifier}"


def test_the_checker_sees_a_lazy_import(tmp_path):
    """The import walk must find imports inside functions (the usual place for gmsh/bempp)."""
    script = tmp_path / "s.py"
    script.write_text("def f():\n    import bempp_cl.api as b\n    from axlewhine.housing import geometry\n")
    names = reached_imports(script)
    assert {"bempp_cl", "gmsh"} <= names
    assert sys.version_info[:2] == (3, 11)
