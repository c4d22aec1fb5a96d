"""The propeller-shaft joint stiffness as a design-study parameter where the shaft is coupled:
the coupling (the rotor's stages) reads it, the shaft's cached Craig-Bampton job reads it only
for its own Campbell diagram, so a sensitivity may step it; the shaft's model keys stay refused."""

import copy
from pathlib import Path

import pytest
import yaml

from axlewhine.case.design_study import DesignError, cached_reader, check_design, parse_sensitivity
from axlewhine.case.loading import load_yaml
from axlewhine.case.stages import OWN_OUTPUT_LEAVES, stage_leaves

ROOT = Path(__file__).parents[2]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
SCHEMA = load_yaml(ROOT / "workflow" / "schemas" / "config.schema.yaml")
JOINT = "propeller_shaft.coupling_stiffness"


def params(coupled: bool) -> dict:
    p = copy.deepcopy({k: v for k, v in CONFIG.items() if k != "run"})
    p["propeller_shaft"]["coupled"] = coupled
    return p


def check(p: dict, key: str) -> None:
    entry = {"parameters": [key], "steps": [0.05, 0.1], "tolerance": {"relative": 0.1, "absolute": 0.01}}
    check_design({"sensitivity": parse_sensitivity(entry, "s")}, p, SCHEMA, "study 's'")


def test_the_joint_is_the_couplings_and_a_sensitivity_parameter_where_the_shaft_is_coupled():
    coupled = params(True)
    assert JOINT in stage_leaves("dynamics_lti", coupled) and JOINT not in stage_leaves("dynamics_lti", params(False))
    # the shaft job still reads it (its Campbell diagram), for its own outputs only
    assert JOINT in stage_leaves("shaft_cb", coupled) and JOINT in OWN_OUTPUT_LEAVES["shaft_cb"]
    assert cached_reader(coupled, JOINT) is None
    check(coupled, JOINT)
    # the shaft's model keys are the cached job's: refused, naming the stage
    assert cached_reader(coupled, "propeller_shaft.cutoff_hz") == "shaft_cb"
    with pytest.raises(DesignError, match="'propeller_shaft.cutoff_hz' is read by stage 'shaft_cb'"):
        check(coupled, "propeller_shaft.cutoff_hz")
