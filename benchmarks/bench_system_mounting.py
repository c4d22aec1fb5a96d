"""Benchmark of the mounting fixed point (issue 17).

Targets: the fixed point in <= 6 loaded contacts, and the whole system-mounted contact (loop and
final contact) in <= 3x one rigid-mount loaded contact at 21 roll angles (its unloaded TCA
included: the loop solves that too at each position). Gear set A at the rated 320 N m on the
baseline shafts and bearings (rigid housing), production settings; the tooth compliance is
built first into a temporary cache so neither timing holds the FE. Writes
benchmarks/results/bench_system_mounting.json.
"""

import copy
import tempfile
from pathlib import Path

from bench_record import timed, write_result

from axlewhine.case.loaded_contact import ltca_case
from axlewhine.case.loading import load_yaml
from axlewhine.case.system_contact import system_contact

ROOT = Path(__file__).resolve().parents[1]
TORQUE = 320.0


def main() -> dict:
    params = load_yaml(ROOT / "config/config.yaml")
    with tempfile.TemporaryDirectory() as cache:
        ltca_case(params, "face_milled", cache)            # tooth-compliance FE into the cache
        rigid = copy.deepcopy(params)
        rigid["tooth_contact"]["mounting"] = "rigid"
        _, t_rigid = timed(lambda: system_contact(rigid, "face_milled", cache, TORQUE))
        system = copy.deepcopy(params)
        system["tooth_contact"]["mounting"] = "system"
        res, t_system = timed(lambda: system_contact(system, "face_milled", cache, TORQUE))
    fp = res.fixed_point
    return {
        "geometry": "gear set A, 320 N m, baseline shafts and bearings, rigid housing",
        "one_loaded_contact_21_roll_angles_s": t_rigid,
        "system_contact_s": {"value": t_system, "ratio": t_system / t_rigid, "target_ratio": 3.0},
        "fixed_point_loaded_contacts": {"value": fp.iterations, "target": 6,
                                        "roll_angles_each": params["tooth_contact"]["system"][
                                            "iteration_roll_angles"]},
        "misalignment_residual_m": [h["misalignment_residual_m"] for h in fp.history],
        "force_residual": [h["force_residual"] for h in fp.history],
        "equilibrium_residual_relative": fp.deflection.equilibrium_residual,
    }


if __name__ == "__main__":
    write_result("bench_system_mounting", main())
