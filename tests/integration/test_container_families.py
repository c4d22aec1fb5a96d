"""Per-stage container families: every rule names a family whose packages cover its script.

The families are the optional-dependency groups of pyproject.toml (core = the base dependencies,
"fem" and "bem" add to it); each has an Apptainer definition and a Dockerfile in containers/, both
generated from its one entry in containers/families.toml (containers/render.py). A
rule's script may import only the packages of its family, so a job runs inside its image with
`--sdm apptainer`. Checked twice: statically, the script with every project module it reaches by
absolute imports (those inside functions included, relative ones not followed), against the
families' direct requirements; and at run time, every job of the session's run of the test
configuration (its import audit, workflow_runs.audit_env): each third-party module the job
imported must come from a distribution its family's image installs (the requirements with theirs).
"""

import ast
import importlib.util
import json
import os
import re
import subprocess
import sys
import tomllib
from importlib.metadata import PackageNotFoundError, distribution, packages_distributions
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version
from workflow_runs import AUDIT, audit_env, audited_imports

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


def installed_closure(requirements: list[Requirement]) -> set[str]:
    """Canonical names of the distributions the requirements install with every distribution
    they require in turn (their markers evaluated here, with the extras asked for), as pip
    resolves them in an image: the requirements' names and those of the installed dependencies."""
    found, seen, todo = set(), set(), list(requirements)
    while todo:
        req = todo.pop()
        key = (canonicalize_name(req.name), frozenset(req.extras))
        if key in seen:
            continue
        seen.add(key)
        found.add(key[0])
        try:
            requires = distribution(req.name).requires or []
        except PackageNotFoundError:  # not installed here (a marker excluded it): nothing below it
            continue
        for line in requires:
            dep = Requirement(line)
            if dep.marker is None or any(dep.marker.evaluate({"extra": e}) for e in (req.extras or {""})):
                todo.append(dep)
    return found


def foreign_imports(modules: dict[str, set[str | None]], family: str) -> set[str]:
    """The modules (top-level name -> the modules that first imported it) from an installed
    distribution that the family's image does not install (never the project itself or the
    standard library) and that the job reached: imported by the project, its script, the
    standard library or a module it reached so. An optional import that a package of the image
    makes only where the module is installed (pandas importing pyarrow, which imports
    cloudpickle) is left out, as that package does without it in the image."""
    allowed = installed_closure(FAMILIES[family]) | {"axlewhine"}

    def installed(module):
        return module in DISTRIBUTIONS and bool({canonicalize_name(d) for d in DISTRIBUTIONS[module]} & allowed)

    foreign = {m for m in modules if m in DISTRIBUTIONS and not installed(m)}
    reached: set[str] = set()
    while True:
        more = {m for m in foreign - reached
                if any(i in reached or i not in foreign and not (installed(i) and i != "axlewhine")
                       for i in modules[m])}
        if not more:
            return reached
        reached |= more


def rules_run(wd: Path) -> set[str]:
    """Rules of the jobs of a finished run, from Snakemake's records of their outputs."""
    return {json.loads(p.read_text())["rule"] for p in (wd / ".snakemake/metadata").iterdir()}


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


def foreign_job_imports(wd: Path, audit: Path) -> dict[str, list[str]]:
    """Rule -> the modules its jobs in the finished run ``wd`` imported, as they ran (import audit
    folder ``audit``), that its family's image does not install; every script job of the run
    must have left a record (lazy imports that never ran are not counted; optional ones that did are)."""
    family_of = {rule: family for rule, family, _ in rules()}
    imported = audited_imports(audit)
    ran = rules_run(wd) & set(family_of)
    assert ran and ran <= set(imported), f"script rules of the run with no import record: {sorted(ran - set(imported))}"
    assert set(imported) <= ran, sorted(set(imported) - ran)
    wrong = {rule: sorted(foreign_imports(modules, family_of[rule])) for rule, modules in imported.items()}
    return {rule: modules for rule, modules in wrong.items() if modules}


def test_every_job_of_the_tiny_run_imports_only_its_family(tiny_run):
    """The session's run of the test configuration (test_chain_to_sound_power checks its own run,
    which adds the housing FE, the BEM and the sound power, the same way)."""
    assert not foreign_job_imports(tiny_run, tiny_run / AUDIT)


def test_the_import_audit_records_what_a_job_ran_and_the_check_flags_another_family(tmp_path):
    """A job-like process (``snakemake.rule`` in __main__) importing gmsh in a function it calls
    is recorded with gmsh, which a core job may not import and a fem job may; a function never
    called leaves its import out; an optional import by an allowed package is not the job's;
    a process that is no job writes nothing."""
    audit = tmp_path / "audit"
    job = ("import types\nsnakemake = types.SimpleNamespace(rule='probe')\n"
           "def used():\n    import gmsh\ndef unused():\n    import bempp_cl.api\nused()\n")
    env = {**os.environ, **audit_env(audit)}
    for code in (job, "import gmsh\n"):
        done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
    (modules,) = audited_imports(audit).values()
    assert list(audited_imports(audit)) == ["probe"] and len(list(audit.iterdir())) == 1
    assert modules["gmsh"] == {"__main__"} and "bempp_cl" not in modules
    assert foreign_imports(modules, "core") == {"gmsh"}
    assert foreign_imports(modules, "fem") == foreign_imports(modules, "bem") == set()
    assert foreign_imports({"gmsh": {"numpy"}}, "core") == set()  # numpy's (were it to import gmsh)
    assert foreign_imports({"gmsh": {"numpy", "axlewhine"}}, "core") == {"gmsh"}
    assert foreign_imports({"skfem": {"__main__"}, "gmsh": {"skfem"}}, "core") == {"skfem", "gmsh"}
    assert foreign_imports({"skfem": {"numpy"}, "gmsh": {"skfem"}}, "core") == set()
