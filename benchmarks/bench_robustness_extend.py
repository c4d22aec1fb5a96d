"""Cost of a robustness sample before and after the session-11 cuts (issue 22, item 4), and the
check that they leave the samples' answers bitwise unchanged.

The cuts:

- ``gears/ltca.py`` ``_extend`` (the separation continued off the gear flank for the edge cells'
  splines): the layer loop compiled (numba) instead of a whole-grid numpy sweep per layer;
- ``case/loaded_contact.py`` ``solid_teeth``: a case's solid sectors built once per process
  (before: per sample, four flank grids rebuilt, the sector cache files reread and the
  'pinion convex flank is not generated' warning logged each time).

The ch8_robustness study's first case (production contact settings), at each ``--torques`` the
exact baseline, its mesh-load fit and the first ``--samples`` seeded draws on both paths (the
``slow`` path: the old sweep, tests/unit/test_ltca_extend.py's reference, and hypoid_sectors per
call), one process, CPU seconds per sample (the machine is shared: wall times say little).

Criterion, stated before measuring (commit dec99f2): every sample's outputs (|e_L|, |eps0| of
orders 1-3, valid TCA separations, loaded cells, L_WA with ``--housing``) equal the slow path's
bitwise. Writes benchmarks/results/bench_robustness_extend.json.
"""

import os
import sys
from pathlib import Path

import numpy as np
from bench_robustness_sample import case_params
from bench_robustness_tca import command_line, housing_inputs, run

from axlewhine.case import loaded_contact
from axlewhine.case.monte_carlo import draw_offsets
from axlewhine.case.sensitivity import with_leaf
from axlewhine.gears import ltca

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "unit"))
from test_ltca_extend import reference_extend  # noqa: E402

FAST = (ltca._extend, loaded_contact.solid_teeth)


def use(path: str) -> None:
    """Select the ``slow`` (before) or ``fast`` (current) extension and sector builds."""
    if path == "slow":
        ltca._extend, loaded_contact.solid_teeth = reference_extend, loaded_contact.hypoid_sectors
    else:
        ltca._extend, loaded_contact.solid_teeth = FAST


def answers(sample: dict) -> dict:
    """A sample's outputs without its CPU times."""
    return {k: v for k, v in sample.items() if not k.endswith("_cpu_s")}


def main(torques: list[float], samples: int, housing: str | None) -> dict:
    params, method, spec = case_params()
    params, cached = housing_inputs(Path(housing) if housing else None, params)
    offsets = draw_offsets(spec.tolerances, spec.samples, np.random.default_rng(spec.seed))[:samples]
    keys = [t.key for t in spec.tolerances]
    out, equal = {}, True
    for torque in torques:
        at = with_leaf(params, "operating.torque", torque)
        res = {path: run(path, at, method, keys, offsets, cached, switch=use) for path in ("slow", "fast")}
        use("fast")
        same = all(answers(s) == answers(f) for s, f in zip(res["slow"]["samples"], res["fast"]["samples"]))
        equal &= same
        out[str(torque)] = {
            "cpu_s_per_sample": {p: float(np.mean([s["contact_cpu_s"] for s in r["samples"]])) for p, r in res.items()},
            "baseline_cpu_s": {p: r["baseline_cpu_s"] for p, r in res.items()},
            "fit_cpu_s": {p: r["fit_cpu_s"] for p, r in res.items()},
            "outputs_bitwise_equal": same,
        }
    return {
        "case": "ch8_robustness first case, production contact settings",
        "samples_per_torque": samples,
        "criterion": "every sample's outputs bitwise equal to the slow path's",
        "agree": bool(equal),
        "load_average_1min": os.getloadavg()[0],
        "by_torque": out,
    }


if __name__ == "__main__":
    command_line("bench_robustness_extend", __doc__, main)
