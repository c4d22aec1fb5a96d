"""Bad inputs stop the workflow before any job, naming the keys; legal inputs outside a model's
validity are warned of; results are never overwritten by a tiny run or a subset of studies.

Most bad inputs go through :meth:`Plan.load` after :func:`validate` of the config, exactly what
the DAG build runs (``Snakefile``, ``common.smk``); a handful go through ``snakemake -n`` in a
subprocess, which also shows that no results folder is created.
"""

import copy
import math
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml
from workflow_runs import run_test_config

from axlewhine.case.checks import PITCH_TOLERANCE, pinion_torque_bound
from axlewhine.case.loading import ConfigError, load_yaml, validate
from axlewhine.case.plan import Plan

ROOT = Path(__file__).resolve().parents[2]
BASE = load_yaml(ROOT / "config/config.yaml")
SCHEMA = load_yaml(ROOT / "workflow/schemas/config.schema.yaml")
NAN, INF = float("nan"), float("inf")


def harmonics(amplitude):
    return [{"order": 1, "amplitude": amplitude, "phase": 0.0}]


def load_plan(tmp_path, case=None, figures=("dynamics",), config=None, study_text=None):
    """Validate the config and build the plan of a one-study run (study ``s``)."""
    text = study_text or yaml.safe_dump({"description": "bad input", "figures": list(figures),
                                         "cases": {"c": case or {}}})
    (tmp_path / "s.yaml").write_text(text)
    merged = copy.deepcopy(BASE)
    for key, value in (config or {}).items():
        merged[key] = {**merged[key], **value} if isinstance(value, dict) else value
    merged["run"] = {"studies": ["s"], **(config or {}).get("run", {})}
    validate(merged, SCHEMA, "config")
    return Plan.load(merged, tmp_path, SCHEMA)


#: (case overrides, figure families, substrings the message must hold)
CASES = {
    # schema: types, ranges, enums, unknown keys
    "mass_negative": ({"system": {"pinion": {"mass": -1.0}}}, (), ["system.pinion.mass"]),
    "mass_string": ({"system": {"pinion": {"mass": "heavy"}}}, (), ["system.pinion.mass"]),
    "teeth_float": ({"gear_sets": {"A": {"pinion": {"teeth": 10.5}}}}, (),
                    ["gear_sets.A.pinion.teeth"]),
    "teeth_too_few": ({"gear_sets": {"A": {"pinion": {"teeth": 2}}}}, (),
                      ["gear_sets.A.pinion.teeth"]),
    "torque_zero": ({"operating": {"torque": 0.0}}, (), ["operating.torque"]),
    "speed_too_high": ({"operating": {"speed_rpm": 1.0e+6}}, (), ["operating.speed_rpm"]),
    "direction_enum": ({"operating": {"direction": "sideways"}}, (), ["operating.direction"]),
    "gear_set_enum": ({"gear_set": "C"}, (), ["gear_set"]),
    "mesh_model_enum": ({"mesh": {"model": "magic"}}, (), ["mesh.model"]),
    "support_model_enum": ({"system": {"support_model": "springs"}}, (),
                           ["system.support_model"]),
    "hand_enum": ({"gear_sets": {"A": {"gear": {"hand": "both"}}}}, (), ["gear_sets.A.gear.hand"]),
    "poisson_range": ({"housing": {"poisson_ratio": 0.7}}, (), ["housing.poisson_ratio"]),
    "clearance_range": ({"bearings": {"axial_clearance_mm": 5.0}}, (),
                        ["bearings.axial_clearance_mm"]),
    "harmonic_order": ({"mesh": {"te_harmonics": [{"order": 0, "amplitude": 1e-6,
                                                   "phase": 0.0}]}}, (),
                       ["mesh.te_harmonics.0.order"]),
    "harmonic_unknown_key": ({"mesh": {"te_harmonics": [{"order": 1, "amplitude": 1e-6,
                                                         "phase": 0.0, "gain": 1.0}]}}, (),
                             ["mesh.te_harmonics.0", "gain"]),
    "n_frequencies_string": ({"dynamics": {"n_frequencies": "many"}}, (),
                             ["dynamics.n_frequencies"]),
    "unknown_key": ({"system": {"pinion": {"masss": 1.0}}}, (), ["system.pinion.masss"]),
    "unknown_section": ({"gearbox": {"ratio": 3.0}}, (), ["gearbox"]),
    "mapping_expected": ({"system": {"pinion": 3.0}}, (), ["system.pinion", "mapping"]),
    # finite numbers
    "torque_nan": ({"operating": {"torque": NAN}}, (), ["operating.torque", "nan", "finite"]),
    "torque_inf": ({"operating": {"torque": INF}}, (), ["operating.torque", "inf", "finite"]),
    "te_amplitude_inf": ({"mesh": {"te_harmonics": harmonics(INF)}}, (),
                         ["mesh.te_harmonics.0.amplitude", "inf", "finite"]),
    "te_amplitude_nan": ({"mesh": {"te_harmonics": harmonics(NAN)}}, (),
                         ["mesh.te_harmonics.0.amplitude", "nan"]),
    "mass_nan": ({"system": {"gear": {"mass": NAN}}}, (), ["system.gear.mass", "nan"]),
    "offset_nan": ({"gear_sets": {"A": {"offset": NAN}}}, (), ["gear_sets.A.offset", "nan"]),
    "bearing_y_inf": ({"layout": {"pinion_bearing_y": [0.235, INF]}}, (),
                      ["layout.pinion_bearing_y.1", "inf"]),
    "map_frequency_nan": ({"acoustics": {"maps": {"frequencies_hz": [NAN]}}}, (),
                          ["acoustics.maps.frequencies_hz.0", "nan"]),
    "damping_minus_inf": ({"system": {"mesh_damping_ratio": -INF}}, (),
                          ["system.mesh_damping_ratio", "-inf"]),
    # cross-key rules of case/checks.py
    "flexible_on_table": ({"system": {"housing": "flexible"}}, (),
                          ["system.housing = 'flexible'", "system.support_model = 'table'"]),
    "multi_point_pitch_cone": ({"dynamics": {"nonlinear": {"mesh_points": "multi"}}}, (),
                               ["dynamics.nonlinear.mesh_points = 'multi'", "mesh.model"]),
    "settle_beyond_cycles": ({"dynamics": {"nonlinear": {"settle_cycles": 100}}}, (),
                             ["dynamics.nonlinear.settle_cycles = 100", "mesh_cycles"]),
    "frf_beyond_basis": ({"housing": {"frf_max_hz": 7000.0}}, ("housing",),
                         ["housing.frf_max_hz = 7000", "housing.response_cutoff_hz"]),
    "lines_beyond_basis": ({"acoustics": {"spectrum": {"orders": [4],
                                                       "band_hz": [20.0, 8000.0]}}},
                           ("acoustics",), ["acoustics.spectrum", "housing.response_cutoff_hz"]),
    "right_hand_pinion": ({"mesh": {"model": "unloaded_tca"},
                           "gear_sets": {"A": {"pinion": {"hand": "right"}}}}, (),
                          ["gear_sets.A.pinion.hand = 'right'"]),
    "map_not_a_line": ({"acoustics": {"maps": {"frequencies_hz": [1010.0]}}}, ("acoustics",),
                       ["acoustics.maps.frequencies_hz = 1010"]),
    "mesh_figures_without_ltca": ({}, ("mesh",), ["mesh figures", "mesh.model 'ltca'"]),
    "sweep_figures_without_ltca": ({}, ("torque_sweep",),
                                   ["torque-sweep figures", "mesh.model 'ltca'"]),
    # impossible inputs
    "pinion_teeth_doubled": ({"gear_sets": {"A": {"pinion": {"teeth": 20}}}}, (),
                             ["gear_sets.A.pinion.teeth = 20", "gear_sets.A.gear.teeth = 43",
                              "48.6 %"]),
    "pinion_teeth_plus_one": ({"gear_sets": {"A": {"pinion": {"teeth": 11}}}}, (),
                              ["gear_sets.A.pinion.teeth = 11"]),
    "gear_teeth_on_set_b": ({"gear_set": "B", "gear_sets": {"B": {"gear": {"teeth": 60}}}}, (),
                            ["gear_sets.B.gear.teeth = 60", "gear_sets.B.pinion.teeth = 14"]),
    "spiral_angle_off": ({"gear_sets": {"A": {"pinion": {"spiral_angle": 0.2}}}}, (),
                         ["gear_sets.A.pinion.spiral_angle = 0.2"]),
    "unused_gear_set": ({"gear_sets": {"B": {"pinion": {"teeth": 15}}}}, (),
                        ["gear_sets.B.pinion.teeth", "gear_set = 'A'"]),
    "unused_gear_set_a": ({"gear_set": "B", "gear_sets": {"A": {"offset": 0.02}}}, (),
                          ["gear_sets.A.offset", "gear_set = 'B'"]),
    "pinion_bearings_reversed": ({"layout": {"pinion_bearing_y": [0.335, 0.235]}}, (),
                                 ["layout.pinion_bearing_y = [0.335, 0.235]", "head"]),
    "pinion_bearings_ahead": ({"layout": {"pinion_bearing_y": [0.1, 0.335]}}, (),
                              ["layout.pinion_bearing_y", "layout.pinion_body_centre_y"]),
    "gear_bearings_reversed": ({"layout": {"gear_bearing_x": [0.125, -0.095]}}, (),
                               ["layout.gear_bearing_x = [0.125, -0.095]", "bearing 3"]),
    "gear_outside_bearings": ({"layout": {"gear_body_centre_x": 0.2}}, (),
                              ["layout.gear_bearing_x", "layout.gear_body_centre_x = 0.2"]),
}


@pytest.mark.parametrize("case,figures,keys", CASES.values(), ids=CASES.keys())
def test_a_bad_case_stops_the_plan_naming_the_keys(tmp_path, case, figures, keys):
    with pytest.raises(ConfigError) as err:
        load_plan(tmp_path, case, figures or ("dynamics",))
    for key in keys:
        assert key in str(err.value)
    assert "study 's', case 'c'" in str(err.value) or "study 's'" in str(err.value)


#: Baseline (config-file) overrides: (overrides, substrings)
CONFIGS = {
    "baseline_nan": ({"operating": {"torque": NAN}}, ["config", "operating.torque", "nan"]),
    "unknown_study": ({"run": {"studies": ["no_such_study"]}}, ["run.studies",
                                                                "no_such_study"]),
    "study_name_pattern": ({"run": {"studies": ["Bad-Name"]}}, ["run.studies.0"]),
    "results_folder_up": ({"run": {"results": ".."}}, ["run.results"]),
    "results_folder_space": ({"run": {"results": "my results"}}, ["run.results"]),
}


#: Study files: (text, substrings)
STUDIES = {
    "duplicate_case": ("description: d\ncases:\n  a: {}\n  b: {}\n  a: {}\n",
                       ["s.yaml", "duplicate key 'a'", "line 5", "line 3"]),
    "duplicate_key_in_case": ("cases:\n  a:\n    operating: {torque: 1.0, torque: 2.0}\n",
                              ["duplicate key 'torque'", "line 3"]),
    "duplicate_section": ("common:\n  gear_set: A\ncommon:\n  gear_set: B\ncases:\n  a: {}\n",
                          ["duplicate key 'common'", "line 3"]),
    "bad_figure_family": ("figures: [dynamics, colours]\ncases:\n  a: {}\n",
                          ["figures", "colours"]),
    "empty_figures": ("figures: []\ncases:\n  a: {}\n", ["figures"]),
    "unknown_top_level": ("description: d\nsetup: {}\ncases:\n  a: {}\n",
                          ["unknown top-level keys", "setup"]),
    "no_cases": ("description: d\n", ["cases"]),
    "bad_case_name": ("cases:\n  Case-1: {}\n", ["case name 'Case-1'"]),
    "not_a_mapping": ("- a\n- b\n", ["expected a mapping"]),
    "common_unknown_key": ("common:\n  operting: {torque: 1.0}\ncases:\n  a: {}\n",
                           ["operting"]),
}


@pytest.mark.parametrize("given,keys", [
    *(({"config": config}, keys) for config, keys in CONFIGS.values()),
    *(({"study_text": text}, keys) for text, keys in STUDIES.values())],
    ids=[*CONFIGS, *STUDIES])
def test_a_bad_config_or_study_file_stops_the_plan_naming_the_key(tmp_path, given, keys):
    with pytest.raises(ConfigError) as err:
        load_plan(tmp_path, **given)
    for key in keys:
        assert key in str(err.value)


def test_the_published_gear_sets_pass_the_pitch_check(tmp_path):
    for gear_set in ("A", "B"):
        assert load_plan(tmp_path, {"gear_set": gear_set}).case("s", "c")
    assert PITCH_TOLERANCE == 0.05


def snakemake_dry(tmp_path, *configs, study_dir=None):
    """``snakemake -n`` with config files (dicts written as YAML, or texts) in a fresh folder."""
    wd = tmp_path / "wd"
    files = []
    for i, cfg in enumerate(configs):
        path = tmp_path / f"c{i}.yaml"
        path.write_text(cfg if isinstance(cfg, str) else yaml.safe_dump(cfg))
        files.append(str(path))
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"),
                           "-d", str(wd), "-n", "--configfile", *files], capture_output=True,
                          text=True, cwd=ROOT, timeout=300, check=False)
    return proc, wd


@pytest.mark.parametrize("configs,keys", [
    (({"operating": {"torque": NAN}},), ["operating.torque", "finite"]),
    (("run:\n  studies: [ch6_pinion_inertia]\nrun:\n  studies: [ch3_integrated]\n",),
     ["duplicate key 'run'", "line 3"]),
    (({"run": {"studies": ["ch6_pinion_inertia"]}},
      {"gear_sets": {"A": {"pinion": {"teeth": 20}}}}), ["gear_sets.A.pinion.teeth = 20"]),
    (({"run": {"studies": ["no_such_study"]}},), ["unknown study 'no_such_study'"]),
], ids=["nan", "duplicate_key", "teeth", "unknown_study"])
def test_snakemake_stops_before_any_job(tmp_path, configs, keys):
    proc, wd = snakemake_dry(tmp_path, *configs)
    assert proc.returncode != 0
    for key in keys:
        assert key in proc.stdout + proc.stderr
    assert not [p for p in wd.glob("*") if p.name != ".snakemake"], "a results folder was made"


def test_an_unused_gear_set_override_in_a_study_stops_snakemake(tmp_path):
    studies = tmp_path / "studies"
    studies.mkdir()
    (studies / "mine.yaml").write_text("cases:\n  a:\n    gear_sets: {B: {offset: 0.01}}\n")
    proc, wd = snakemake_dry(tmp_path, {"run": {"studies": ["mine"], "study_dir": str(studies)}})
    assert proc.returncode != 0
    assert "gear_sets.B.offset" in proc.stdout + proc.stderr
    assert not (wd / "results").exists()


def test_warnings_are_logged_once_and_kept_by_the_case(tmp_path, caplog):
    case = {"operating": {"torque": 2500.0}, "housing": {"mesh_size": 0.05}}
    plan = load_plan(tmp_path, case, ("housing",))
    warnings = plan.case("s", "c").warnings
    assert len(warnings) == 2 and plan.warnings == [("study 's', case 'c'", w) for w in warnings]
    assert "operating.torque = 2500" in warnings[1] and "1912 N m" in warnings[1]
    assert "housing.mesh_size = 0.05" in warnings[0] and "0.003 m" in warnings[0]
    logged = [r.getMessage() for r in caplog.records if r.levelname == "WARNING"]
    assert len(logged) == 2 and all("study 's', case 'c'" in m for m in logged)


def test_a_housing_seat_outside_the_nose_stops_the_plan_where_the_housing_is_built(tmp_path):
    inside_bowl = {"layout": {"pinion_bearing_y": [0.21, 0.26]}}
    with pytest.raises(ConfigError, match=r"case 'c': layout.pinion_bearing_y: expected seats in "
                                          r"order inside the nose \(0.2066 m"):
        load_plan(tmp_path, inside_bowl, ("housing",))
    assert load_plan(tmp_path, inside_bowl).cases["s"]["c"]   # no housing built: no check


def test_a_warning_of_many_cases_is_logged_once(tmp_path, caplog):
    coarse = {"housing": {"mesh_size": 0.05}}
    text = yaml.safe_dump({"description": "three cases", "figures": ["housing"],
                           "cases": {"a": coarse, "b": coarse, "c": coarse}})
    plan = load_plan(tmp_path, study_text=text)
    assert len(plan.warnings) == 3
    logged = [r.getMessage() for r in caplog.records if r.levelname == "WARNING"]
    assert len(logged) == 1 and "case 'a' (and 2 more cases)" in logged[0]


def test_a_coarse_mesh_warns_only_where_the_housing_fe_runs(tmp_path):
    assert load_plan(tmp_path, {"housing": {"mesh_size": 0.05}}).warnings == []
    flexible = {"housing": {"mesh_size": 0.05},
                "system": {"support_model": "shaft_bearing", "housing": "flexible"}}
    assert "housing.mesh_size" in load_plan(tmp_path, flexible).warnings[0][1]


def test_the_torque_bound_of_the_published_sets(tmp_path):
    bounds = {gs: pinion_torque_bound(BASE["gear_sets"][gs]) for gs in ("A", "B")}
    assert math.isclose(bounds["A"], 1912.3, rel_tol=1e-4)
    assert math.isclose(bounds["B"], 1379.8, rel_tol=1e-4)
    # every published study runs below it: no warning on a valid baseline
    assert load_plan(tmp_path, {"operating": {"torque": 1000.0}}).warnings == []


def test_the_record_keeps_a_case_s_warnings(tmp_path):
    sys.path.insert(0, str(ROOT / "scripts"))
    import case_params

    case_params.main({"a": 1}, str(tmp_path / "p.json"), ["w1"])
    case_params.main({"a": 1}, str(tmp_path / "q.json"))
    assert load_yaml(tmp_path / "p.json") == {"a": 1, "warnings": ["w1"]}
    assert load_yaml(tmp_path / "q.json") == {"a": 1}


@pytest.mark.slow
def test_a_subset_of_studies_keeps_the_other_studies_summary_rows(tiny_copy):
    """A full-reproduction-like run (one study: the session's finished test run), then a user's
    own study alone: the whole summary holds both studies' rows, the first's unchanged, and its
    per-study file untouched."""
    (tiny_copy / "config/studies/my_study.yaml").write_text(
        "description: mine\ncases:\n  stiff: {system: {pinion: {support: {bending: 3.1e+8}}}}\n")
    results = tiny_copy / "results_test"
    first = pd.read_csv(results / "summary.csv")
    assert list(first["study"].unique()) == ["ch6_pinion_inertia"]
    study_file = results / "ch6_pinion_inertia/summary.csv"
    mtime = study_file.stat().st_mtime_ns
    mine = tiny_copy / "studies.yaml"
    mine.write_text(yaml.safe_dump({"run": {"studies": ["my_study"]}}))
    run_test_config(tiny_copy, "--cores", "2", configs=[mine])
    both = pd.read_csv(results / "summary.csv")
    assert list(both["study"].unique()) == ["ch6_pinion_inertia", "my_study"]
    kept = both[both["study"] == "ch6_pinion_inertia"].dropna(axis=1, how="all")
    pd.testing.assert_frame_equal(kept.reset_index(drop=True), first[kept.columns])
    assert study_file.stat().st_mtime_ns == mtime
    assert not (tiny_copy / "results").exists()
