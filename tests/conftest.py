"""Test distribution under pytest-xdist (``./test.sh`` runs two workers, ``--dist loadgroup``
``--no-loadscope-reorder``): the tests of one file stay on one worker, so a module fixture is
built once; every test of a worker's ``tiny_run`` copy (tests/integration/conftest.py) goes to
one worker, as those tests edit that copy in turn; a test of a fresh ``tiny_copy`` is a unit of
its own, free to run beside them. The longest units are handed out first (LONGEST, in the order of
their durations in CI), the rest in collection order, so no long test starts last. The
container images are built in the background from the session's start
(tests/integration/container_build.py), so their tests come after the first long units."""

import importlib.util
from pathlib import Path

import pytest

#: Work units that take minutes, longest first: the shared run of the test configuration and the
#: tests reading it, the whole chain to sound power, the robustness job, the kill-and-resume test,
#: SLURM, the container images' runs (their build started with the session), the housing
#: reanalysis against full eigen-solves, the workflow as a module, the killed job.
LONGEST = (
    "tiny_run",
    "tests/integration/test_chain_to_sound_power.py",
    "tests/integration/test_robustness_job.py",
    "tests/integration/test_faults.py::test_killed_twice_then_resumed_redoes_no_finished_job",
    "tests/integration/test_slurm.py",
    "tests/integration/test_containers.py",
    "tests/unit/test_sensitivity_housing.py",
    "tests/integration/test_module.py",
    "tests/integration/test_workflow.py",
    "tests/integration/test_faults.py::test_second_instance_refuses_and_the_first_finishes",
)
#: The session's background image build: (container_build module, its process).
BUILD = pytest.StashKey()


def group_of(item) -> str:
    """The xdist group of a test: its file, the shared tiny run, or the test alone."""
    fixtures = getattr(item, "fixturenames", ())
    if "tiny_run" in fixtures:
        return "tiny_run"
    if "tiny_copy" in fixtures:
        return item.nodeid.split("[")[0]
    return item.nodeid.split("::")[0]


def pytest_collection_modifyitems(config, items):
    groups = {item.nodeid: group_of(item) for item in items}
    for item in items:
        item.add_marker(pytest.mark.xdist_group(groups[item.nodeid]))
    rank = {group: i for i, group in enumerate(LONGEST)}
    items.sort(key=lambda item: rank.get(groups[item.nodeid], len(LONGEST)))  # stable: the rest keep their order


def _container_build():
    """tests/integration/container_build.py (not on the controller's path: it collects no test)."""
    path = Path(__file__).parent / "integration/container_build.py"
    spec = importlib.util.spec_from_file_location("container_build", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _selects(config, target: Path) -> bool:
    """Whether the session's arguments name ``target`` or a folder holding it, no test filtered out."""
    if config.option.keyword or config.option.markexpr or config.option.collectonly:
        return False
    paths = [(config.invocation_params.dir / arg.split("::")[0]).resolve() for arg in config.args]
    return any(path == target or path in target.parents for path in paths)


@pytest.hookimpl(trylast=True)
def pytest_configure(config):
    """The controller of an xdist session that will run the container tests starts their image
    build in the background, in the session's folder (the workers' base temporary folders' parent)."""
    if hasattr(config, "workerinput") or not config.getoption("numprocesses", None):
        return
    build = _container_build()
    if _selects(config, build.TESTS) and build.why_not() is None:
        config.stash[BUILD] = (build, build.start(config._tmp_path_factory.getbasetemp()))


def pytest_unconfigure(config):
    if BUILD in config.stash:
        build, process = config.stash[BUILD]
        build.stop(process)
