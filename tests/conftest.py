"""Test distribution under pytest-xdist (``./test.sh`` runs two workers, ``--dist loadgroup``
``--no-loadscope-reorder``): the tests of one file stay on one worker, so a module fixture is
built once; every test of a worker's ``tiny_run`` copy (tests/integration/conftest.py) goes to
one worker, as those tests edit that copy in turn; a test of a fresh ``tiny_copy`` is a unit of
its own, free to run beside them. The longest units are handed out first (LONGEST, in the order of
their durations in CI), the rest in collection order, so no long test starts last."""

import pytest

#: Work units that take minutes, longest first: the container build and its runs, the whole
#: chain to sound power, the shared run of the test configuration and the tests reading it, the
#: robustness job, the kill-and-resume test, SLURM, the housing reanalysis against full eigen-solves,
#: the workflow as a module, the killed job.
LONGEST = (
    "tests/integration/test_containers.py",
    "tiny_run",
    "tests/integration/test_chain_to_sound_power.py",
    "tests/integration/test_robustness_job.py",
    "tests/integration/test_faults.py::test_killed_twice_then_resumed_redoes_no_finished_job",
    "tests/integration/test_slurm.py",
    "tests/unit/test_sensitivity_housing.py",
    "tests/integration/test_module.py",
    "tests/integration/test_workflow.py",
    "tests/integration/test_faults.py::test_second_instance_refuses_and_the_first_finishes",
)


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
