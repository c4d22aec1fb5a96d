"""Design studies: the study-file entries, the central-difference sensitivities against an
analytic derivative of the 14-DOF response, and Monte-Carlo percentiles against exact ones."""

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy import stats

from axlewhine.case import rotor as case_rotor
from axlewhine.case.design_study import (
    DesignError,
    check_design,
    parse_robustness,
    parse_sensitivity,
)
from axlewhine.case.loading import load_yaml
from axlewhine.case.monte_carlo import draw_offsets, offset_params, percentiles_with_error
from axlewhine.case.sensitivity import normalised_slope, parameter_sensitivity, sensitivity_table
from axlewhine.dynamics.forced import dynamic_stiffness, te_response

ROOT = Path(__file__).parents[2]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
SCHEMA = load_yaml(ROOT / "workflow" / "schemas" / "config.schema.yaml")
KEY = "system.pinion.support.lateral"


def table_params() -> dict:
    """Baseline parameters on the diagonal table supports, without support damping (so the
    damping matrix does not depend on the support stiffness)."""
    p = copy.deepcopy({k: v for k, v in CONFIG.items() if k != "run"})
    p["system"].update(support_model="table", support_damping_ratio=0.0, housing="rigid")
    p["propeller_shaft"]["coupled"] = False
    p["mesh"].update(model="pitch_cone", excitation="config")
    return p


def rotor_of(params):
    return case_rotor.rotor(params, case_rotor.case_mesh_table(params), {})[0]


def test_sensitivity_matches_the_analytic_derivative_of_the_dte():
    """d ln|DTE| / d ln k by central differences equals k Re(conj(d) d')/|d|^2 with
    d' = -h Z^-1 (dK/dk) Z^-1 f, the receptance's exact derivative, to 1e-4."""
    p = table_params()
    k0 = p["system"]["pinion"]["support"]["lateral"]
    base = rotor_of(p)
    doubled = copy.deepcopy(p)
    doubled["system"]["pinion"]["support"]["lateral"] = 2 * k0
    other = rotor_of(doubled)
    assert np.array_equal(other.C, base.C) and np.array_equal(other.M, base.M)
    dk = (other.K - base.K) / k0                      # exact: K is linear in the support

    def analytic(f_hz):
        omega = 2 * np.pi * f_hz
        z = dynamic_stiffness(base, np.array([omega]), np.array([base.spin_speed]))[0]
        x = np.linalg.solve(z, (base.k_mesh + 1j * omega * base.c_mesh) * 1e-6 * base.h)
        d, d_prime = base.h @ x, -base.h @ np.linalg.solve(z, dk @ x)
        return k0 * np.real(np.conj(d) * d_prime) / abs(d) ** 2

    # just below the mode where the DTE depends most on the support
    modes = np.sort(np.sqrt(np.abs(np.linalg.eigvals(np.linalg.solve(base.M, base.K)))))
    candidates = 0.97 * modes[modes > 1.0] / (2 * np.pi)
    f = np.array([max(candidates, key=lambda c: abs(analytic(c)))])
    exact = analytic(f[0])
    assert abs(exact) > 0.05   # the output does depend on the parameter

    def outputs(params):
        return {"dte": float(np.abs(te_response(rotor_of(params), f, 1e-6).dte[0]))}

    slopes = parameter_sensitivity(outputs, p, KEY, (1e-3, 2e-3), {"dte": "amplitude"})["dte"]
    for s in slopes:
        assert abs(s - exact) <= 1e-4 * abs(exact)


def test_a_level_slope_is_db_per_ten_percent():
    """L = 20 log10(x^2): 40 log10(1.1) = 1.656 dB per 10 % of x, at any step (exact in ln x)."""
    level = lambda x: 20 * np.log10(x**2)  # noqa: E731
    for h in (0.01, 0.2):
        s = normalised_slope(level(3 * (1 - h)), level(3 * (1 + h)), h, "level")
        assert s == pytest.approx(40 * np.log10(1.1), rel=1e-12)


@pytest.mark.slow
def test_monte_carlo_percentiles_of_a_linear_function_within_their_reported_error():
    """y = 1 + 2 a - 3 b with a ~ N(0, 0.5), b ~ U(-0.2, 0.2): the P5/P50/P95 of 4000 seeded
    samples lie within 3 bootstrap standard errors of the exact percentiles (the exact
    distribution from the convolution, by numerical quadrature), and the error shrinks as
    1/sqrt(n) (within 25 %)."""
    tol = parse_robustness({
        "samples": 4000, "seed": 7, "torques": [320.0], "percentiles": [5, 50, 95],
        "bootstrap": 200,
        "tolerances": [{"key": "a", "distribution": "normal", "sigma": 0.5, "unit": "-"},
                       {"key": "b", "distribution": "uniform", "limits": [-0.2, 0.2],
                        "unit": "-"}]}, "test")
    rng = np.random.default_rng(tol.seed)
    x = draw_offsets(tol.tolerances, tol.samples, rng)
    y = np.array([1 + 2 * p["a"] - 3 * p["b"]
                  for p in (offset_params({"a": 0.0, "b": 0.0}, ["a", "b"], o) for o in x)])
    est, err = percentiles_with_error(y, tol.percentiles, tol.bootstrap, rng)
    grid = np.linspace(-6, 8, 7001)
    u = np.linspace(-0.6, 0.6, 601)                         # -3 b ~ U(-0.6, 0.6)
    cdf = stats.norm.cdf((grid[:, None] - 1 - u[None]) / 1.0).mean(axis=1)
    exact = np.interp(np.array(tol.percentiles) / 100, cdf, grid)
    assert np.all(np.abs(est - exact) <= 3 * err)
    _, err_small = percentiles_with_error(y[:1000], tol.percentiles, tol.bootstrap, rng)
    np.testing.assert_allclose(err_small / err, 2.0, rtol=0.25)
    again = draw_offsets(tol.tolerances, tol.samples, np.random.default_rng(tol.seed))
    assert np.array_equal(again, x)


SENS = {"parameters": ["bearings.axial_clearance_mm"], "steps": [0.05, 0.1],
        "tolerance": {"relative": 0.1, "absolute": 0.01}}


@pytest.mark.parametrize("entry, message", [
    ({**SENS, "steps": [0.05]}, "sensitivity.steps"),
    ({**SENS, "steps": [0.05, 0.05]}, "two different"),
    ({**SENS, "parameters": []}, "sensitivity.parameters"),
    ({**SENS, "tolerance": {"relative": -1, "absolute": 0}}, "sensitivity.tolerance.relative"),
])
def test_sensitivity_entry_errors_name_the_key(entry, message):
    with pytest.raises(DesignError, match=message):
        parse_sensitivity(entry, "study 'x'")


@pytest.mark.parametrize("key, message", [
    ("bearings.axial_clearance", "not a key"),
    ("bearings.model", "expected a numeric leaf"),
    ("bearings.pinion_head", "expected a numeric leaf"),
    ("tooth_contact.misalignment.offset", "= 0 at the baseline"),
    ("housing.bowl_inner_radius", "read by stage 'housing_mesh'"),
])
def test_sensitivity_keys_are_checked_against_the_case(key, message):
    design = {"sensitivity": parse_sensitivity({**SENS, "parameters": [key]}, "s")}
    with pytest.raises(DesignError, match=message):
        check_design(design, table_params(), SCHEMA, "study 's'")


@pytest.mark.parametrize("key", ["housing.wall_thickness", "housing.carrier.rib_height"])
def test_a_housing_morph_is_a_sensitivity_parameter_of_the_carrier(key):
    """The parametric carrier, relative steps and a rigid housing in the dynamics, else an
    error naming the key."""
    entry = {**SENS, "parameters": [key]}

    def check(params, entry):
        check_design({"sensitivity": parse_sensitivity(entry, "s")}, params, SCHEMA, "study 's'")

    check(table_params(), entry)
    bowl = table_params()
    bowl["housing"]["geometry"] = "bowl"
    with pytest.raises(DesignError, match=f"'{key}' with housing.source = 'parametric', "
                                          "housing.geometry = 'bowl': expected"):
        check(bowl, entry)
    flexible = table_params()
    flexible["system"]["housing"] = "flexible"
    with pytest.raises(DesignError, match="system.housing = 'flexible': expected a rigid housing"):
        check(flexible, entry)
    absolute = {**entry, "parameters": [{"key": key, "steps": [1e-4, 2e-4], "per": 1e-3,
                                         "unit": "m"}]}
    with pytest.raises(DesignError, match="expected relative steps"):
        check(table_params(), absolute)


def test_robustness_entry_and_unit_are_checked():
    entry = {"samples": 100, "seed": 1, "torques": [320.0], "percentiles": [5, 50, 95],
             "bootstrap": 200, "tolerances": [
                 {"key": "bearings.axial_clearance_mm", "distribution": "normal", "sigma": 0.01,
                  "unit": "m"}]}
    design = {"robustness": parse_robustness(entry, "s")}
    with pytest.raises(DesignError, match="expected 'ltca' and 'system'"):
        check_design(design, table_params(), SCHEMA, "study 's'")
    on_system = table_params()
    on_system["mesh"]["model"] = "ltca"
    on_system["tooth_contact"]["mounting"] = "system"
    with pytest.raises(DesignError, match="expected the key's unit 'mm'"):
        check_design(design, on_system, SCHEMA, "study 's'")
    on_system["tooth_contact"]["roll_angles"] = 17
    with pytest.raises(DesignError, match="roll_angles = 17: expected at least 18"):
        check_design(design, on_system, SCHEMA, "study 's'")
    bad = copy.deepcopy(entry)
    bad["tolerances"][0].update(distribution="uniform")
    with pytest.raises(DesignError, match="limits"):
        parse_robustness(bad, "s")
    with pytest.raises(DesignError, match="robustness.samples"):
        parse_robustness({**entry, "samples": 3}, "s")


def test_the_design_studies_of_the_run_load_and_check(tmp_path):
    """The ch8 studies parse, check against their first case, and a misspelt key stops the plan."""
    from axlewhine.case.plan import Plan

    config = {**CONFIG, "run": {**CONFIG["run"], "studies": ["ch8_sensitivity", "ch8_robustness"]}}
    plan = Plan.load(config, ROOT / "config" / "studies", SCHEMA)
    assert len(plan.studies["ch8_sensitivity"].design["sensitivity"].parameters) >= 15
    assert plan.studies["ch8_robustness"].design["robustness"].samples >= 100
    text = (ROOT / "config" / "studies" / "ch8_sensitivity.yaml").read_text()
    (tmp_path / "ch8_sensitivity.yaml").write_text(
        text.replace("system.gear.mass", "system.gear.mas"))
    config["run"]["studies"] = ["ch8_sensitivity"]
    with pytest.raises(DesignError, match="'system.gear.mas': not a key"):
        Plan.load(config, tmp_path, SCHEMA)


def test_sensitivity_table_is_the_same_for_any_mapper_of_its_steps():
    """sensitivity_table maps its outputs over every step of the study in one call (a process
    pool's map in the job): a mapper that evaluates the sets in reverse and returns them in
    order gives the rows of the serial map, relative and absolute steps alike; the mapper sees
    2 sets per step and parameter."""
    params = {"a": {"x": 2.0, "y": 0.0}}

    def outputs(p):
        x, y = p["a"]["x"], p["a"]["y"]
        return {"level": 10.0 * np.log10(x**3 * (1.0 + y) ** 2), "amp": x**0.5 * np.exp(y)}

    seen = []

    def reverse_map(f, sets):
        seen.append(len(sets))
        return reversed([f(s) for s in reversed(sets)])

    kinds = {"level": "level", "amp": "amplitude"}
    args = (outputs, params, ("a.x", "a.y"), (0.01, 0.02), kinds, 1e-2, 1e-3)
    absolute = {"a.y": {"steps": [0.01, 0.02], "per": 0.1, "unit": "-"}}
    serial = sensitivity_table(*args, absolute_steps=absolute)
    assert sensitivity_table(*args, absolute_steps=absolute, run=reverse_map) == serial
    assert seen == [8]
    by = {(r["parameter"], r["output"]): r for r in serial}
    # d ln(x^0.5) / d ln x = 0.5; dL/d ln x = 30 / ln 10 dB, per +10 %: x ln 1.1
    assert by["a.x", "amp"]["slope"] == pytest.approx(0.5, rel=1e-12)
    assert by["a.x", "level"]["slope"] == pytest.approx(30.0 / np.log(10.0) * np.log(1.1), rel=1e-12)
    # d ln(e^y) / dy = 1 per unit: 0.1 per 0.1
    assert by["a.y", "amp"]["slope"] == pytest.approx(0.1, rel=1e-9)
