"""Each stage's declared leaves are exactly the leaves its script reads.

A rule hands its script only the declared leaves (``Case.stage``), so a read of an undeclared key
fails at once; this test runs the scripts of the lumped stages on real cases with a recording
dict and checks the other direction: every declared leaf is read (an over-declared leaf would
rerun a job on an edit that cannot change it). The expensive stages (loaded TCA, housing FE,
BEM) are held to their declarations by the pruning alone.
"""

import copy
import importlib.util
from pathlib import Path

import pytest

from axlewhine.case.leaves import RecordingDict, covers
from axlewhine.case.loading import load_yaml
from axlewhine.case.plan import Plan
from axlewhine.case.stages import stage_leaves

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = load_yaml(ROOT / "workflow/schemas/config.schema.yaml")
STUDIES = ["ch2_tooth_contact", "ch5_supports", "ch6_gyroscopic"]


def script(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.main


@pytest.fixture(scope="module")
def plan():
    config = load_yaml(ROOT / "config/config.yaml")
    config["run"] = {"studies": STUDIES}
    # a short nonlinear run: what is read does not depend on how long it runs
    config["dynamics"]["n_frequencies"] = 50
    config["dynamics"]["nonlinear"].update(mesh_cycles=4, settle_cycles=2, steps_per_cycle=32)
    return Plan.load(config, ROOT / "config/studies", SCHEMA)


def recorded(case, stage, run):
    """Run ``run(params)`` on the stage's parameters; the leaves it read."""
    params = RecordingDict(case.stage(stage))
    run(params)
    return params.record


def assert_exact(case, stage, read):
    declared = stage_leaves(stage, case.params)
    assert all(covers(declared, leaf) for leaf in read), (stage, read)
    unread = [p for p in declared if not any(covers([p], leaf) for leaf in read)]
    assert not unread, f"{stage} declares leaves it never reads: {unread}"


# (ch5's flexible_supports now runs on the Craig-Bampton housing, which this chain does not build)
@pytest.mark.parametrize("study,name", [
    ("ch5_supports", "rigid_supports"),
    ("ch6_gyroscopic", "gyro_and_shaft"), ("ch2_tooth_contact", "a_gleason_coast"),
])
def test_lumped_chain_reads_exactly_its_declared_leaves(plan, tmp_path, study, name):
    case = plan.case(study, name)
    p = lambda f: str(tmp_path / f)  # noqa: E731
    contact = {}
    if case.needs_tca:
        read = recorded(case, "tooth_surfaces", lambda q: script("tooth_surfaces")(
            q, case.method, p("pinion.vtu"), p("gear.vtu"), p("grid.csv"), p("flanks.png")))
        assert_exact(case, "tooth_surfaces", read)
        read = recorded(case, "unloaded_tca", lambda q: script("unloaded_tca")(
            q, case.method, p("tca.csv"), p("path.csv"), p("pattern.vtu"), p("pattern.png"),
            p("te.png")))
        assert_exact(case, "unloaded_tca", read)
        contact = {"contact_path": p("tca.csv")}
    read = recorded(case, "mesh_model", lambda q: script("mesh_model")(
        q, p("mesh.csv"), p("mesh.json"), **contact))
    assert_exact(case, "mesh_model", read)
    read = recorded(case, "shaft_bearing", lambda q: script("shaft_bearing")(
        q, p("mesh.json"), p("sb.npz"), p("sb.json")))
    assert_exact(case, "shaft_bearing", read)
    if name == "rigid_supports":
        read = recorded(case, "bearing_stiffness", lambda q: script("bearing_stiffness")(
            q, p("mesh.json"), p("steps.csv"), p("stiffness.csv")))
        assert_exact(case, "bearing_stiffness", read)
    subs = {}
    if "shaft_bearing" in case.substructures:
        subs["shaft_bearing"] = p("sb.npz")
    if "shaft_cb" in case.substructures:
        read = recorded(case, "shaft_cb", lambda q: script("shaft_cb")(
            q["propeller_shaft"], q["propeller_shaft"]["campbell_speeds_rpm"], p("cb.npz"),
            p("campbell.csv"), p("shaft.json")))
        assert_exact(case, "shaft_cb", read)
        subs["shaft_cb"] = p("cb.npz")
    for stage, outputs in (("dynamics_modes", ("modes.csv",)),
                           ("dynamics_lti", ("lti.npz", "lti.csv")),
                           ("dynamics_nonlinear", ("nl.npz", "nl.csv"))):
        read = recorded(case, stage, lambda q: script(stage)(
            q, p("mesh.csv"), *map(p, outputs), copy.copy(subs)))
        assert_exact(case, stage, read)


def test_loaded_contact_inputs_read_exactly_their_declared_leaves(plan, monkeypatch):
    """The loaded TCA's inputs (its tooth-compliance FE, solid or virtual spur, stubbed: only
    what is read counts, and the unloaded TCA run once for both stages); the scripts add the
    torque (``loaded_tca``) or the sweep's torques (``ltca_torque_sweep``); ``loaded_tca`` runs
    on the case's mounting
    (rigid here: :func:`axlewhine.case.system_contact.system_contact` reads only its key)."""
    import axlewhine.case.loaded_contact as loaded_contact

    monkeypatch.setattr(loaded_contact, "tooth_compliance", lambda *args, **kwargs: None)
    monkeypatch.setattr(loaded_contact, "solid_teeth", lambda *args, **kwargs: (None, None))
    case = plan.case("ch2_tooth_contact", "a_face_milled")
    params = RecordingDict(case.stage("loaded_tca"))
    inputs = loaded_contact.ltca_case(params, case.method, "unused")
    inputs.cells_at(inputs.roll_angles[0])   # the cells read their settings when solved
    assert_exact(case, "loaded_tca", params.record | {"operating.torque", "tooth_contact.mounting"})
    assert_exact(case, "ltca_torque_sweep", params.record | {"loaded_contact.sweep_torques"})


def test_housing_builders_read_exactly_the_housing_leaves(plan, monkeypatch):
    """The housing CAD and FE model (its assembly stubbed) read the geometry and material
    leaves the per-housing stages declare, and nothing else."""
    import axlewhine.case.housing as housing
    import axlewhine.case.housing_fe as housing_fe

    monkeypatch.setattr(housing_fe, "housing_model", lambda *args, **kwargs: None)
    case = plan.case("ch5_supports", "rigid_supports")
    params = RecordingDict(case.stage("housing_mesh"))
    housing.housing_source(params)
    assert_exact(case, "housing_mesh", params.record | {"housing.mesh_size"})
    params = RecordingDict(case.stage("housing_cb"))
    housing_fe.housing_fe_model(None, params)
    assert_exact(case, "housing_cb", params.record | {"housing.cutoff_hz",
                                                      "housing.modal_damping_ratio"})
