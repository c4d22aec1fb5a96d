"""Sensitivities to the contact parameters: absolute steps for zero baselines (central
differences exact on a quadratic), the study-file entry and its checks (a contact parameter
passes on the loaded-TCA mesh, with the schema's unit; a housing parameter still stops)."""

import copy
import math
from pathlib import Path

import pytest
import yaml

from axlewhine.case.design_study import DesignError, check_design, parse_sensitivity
from axlewhine.case.loading import load_yaml
from axlewhine.case.sensitivity import sensitivity_table

ROOT = Path(__file__).parents[2]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
SCHEMA = load_yaml(ROOT / "workflow" / "schemas" / "config.schema.yaml")
KEY = "tooth_contact.misalignment.offset"
ENTRY = {"key": KEY, "steps": [2.5e-6, 6.25e-6], "per": 1.0e-5, "unit": "m"}
SENS = {"parameters": ["system.gear.mass", ENTRY], "steps": [0.02, 0.05],
        "tolerance": {"relative": 0.1, "absolute": 0.02}}


def ltca_params() -> dict:
    p = copy.deepcopy({k: v for k, v in CONFIG.items() if k != "run"})
    p["mesh"]["model"] = "ltca"
    p["system"]["support_model"] = "shaft_bearing"
    return p


def test_absolute_steps_give_the_exact_slope_of_a_quadratic():
    """L = 3 + 2e5 x + 4e9 x^2 [dB] and y = exp(4e4 x) about x = 0: the central differences are
    exact, 2 dB per 10 um and d ln y = 0.4 per 10 um, at both steps; the relative parameter
    beside them keeps its dB per 10 % (L = 20 log10 m^2: 40 log10 1.1)."""
    def outputs(p):
        x, m = p["tooth_contact"]["misalignment"]["offset"], p["system"]["gear"]["mass"]
        return {"level": 3 + 2e5 * x + 4e9 * x**2 + 20 * math.log10(m**2),
                "amplitude": math.exp(4e4 * x)}

    spec = parse_sensitivity(SENS, "s")
    rows = sensitivity_table(outputs, ltca_params(), spec.parameters, spec.steps,
                             {"level": "level", "amplitude": "amplitude"}, 0.1, 0.02,
                             absolute_steps=spec.absolute)
    got = {(r["parameter"], r["output"]): r for r in rows}
    for output, exact in (("level", 2.0), ("amplitude", 0.4)):
        r = got[(KEY, output)]
        assert r["slope_step1"] == pytest.approx(exact, rel=1e-9)
        assert r["slope_step2"] == pytest.approx(exact, rel=1e-9)
        assert r["per"] == "1e-05 m" and r["steps_agree"]
    mass = got[("system.gear.mass", "level")]
    assert mass["slope"] == pytest.approx(40 * math.log10(1.1), rel=1e-9)
    assert mass["per"] == "+10 %"


@pytest.mark.parametrize("entry, message", [
    ({k: v for k, v in ENTRY.items() if k != "per"}, r"sensitivity.parameters.0': unknown"),
    ({**ENTRY, "steps": [1e-6, 1e-6]}, "parameters.0.steps"),
    ({**ENTRY, "per": -1.0}, "parameters.0.per"),
])
def test_an_absolute_entry_names_its_key(entry, message):
    with pytest.raises(DesignError, match=message):
        parse_sensitivity({**SENS, "parameters": [entry]}, "study 's'")


def test_contact_parameters_pass_on_the_ltca_mesh_and_housing_ones_stop():
    params = ltca_params()
    check_design({"sensitivity": parse_sensitivity(SENS, "s")}, params, SCHEMA, "study 's'")
    relative = {**SENS, "parameters": ["tooth_contact.ease_off.lengthwise"]}
    check_design({"sensitivity": parse_sensitivity(relative, "s")}, params, SCHEMA, "study 's'")
    in_mm = {**SENS, "parameters": [{**ENTRY, "unit": "mm"}]}
    with pytest.raises(DesignError, match="unit = 'mm': expected the key's unit 'm'"):
        check_design({"sensitivity": parse_sensitivity(in_mm, "s")}, params, SCHEMA, "study 's'")
    housing = {**SENS, "parameters": ["housing.bowl_inner_radius"]}  # not a morph
    with pytest.raises(DesignError, match="read by stage 'housing_mesh'"):
        check_design({"sensitivity": parse_sensitivity(housing, "s")}, params, SCHEMA, "study 's'")
