"""Benchmark: flank generation plus unloaded TCA over one mesh cycle (21 roll angles), gear set A:
eq 2.2's drive flank, and the Gleason layout's drive and coast flanks.

Writes benchmarks/results/bench_tca.json and prints it. Target: under 20 s on 2 cores.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import yaml
from bench_record import write_result

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.gears.gear_flank import gear_flank_grid
from axlewhine.gears.pinion_flank import EaseOff, pinion_flank_grid, pinion_side_to_gear
from axlewhine.gears.tca import unloaded_tca

ROOT = Path(__file__).resolve().parents[1]


#: (pitch-cone branch, loaded pinion flank) timed per cutting method: eq 2.2's drive flank, and
#: the Gleason layout's drive and coast flanks (``tooth_contact.pitch_apexes``).
RUNS = (("beyond", "concave"), ("crossing", "concave"), ("crossing", "convex"))


def main() -> dict:
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    out = {}
    for method in ("face_milled", "face_hobbed"):
        for apexes, side in RUNS:
            blank = hypoid_blank(cfg["gear_sets"]["A"], method=method, pitch_apexes=apexes)
            t0 = time.perf_counter()
            gear_flank_grid(blank, pinion_side_to_gear(side))
            pinion_flank_grid(blank, side)
            t1 = time.perf_counter()
            res = unloaded_tca(blank, side, np.linspace(-np.pi, np.pi, 21) / blank.pinion_teeth,
                               ease_off=EaseOff(lengthwise=0.05, profile=0.4))
            t2 = time.perf_counter()
            key = method if apexes == "beyond" else f"{method}_{apexes}_{side}"
            out[key] = {"flank_generation_s": t1 - t0, "unloaded_tca_21_rolls_s": t2 - t1,
                        "total_s": t2 - t0,
                        "te_peak_to_peak_rad": float(np.ptp(res.transmission_error))}
    write_result("bench_tca", out)
    return out


if __name__ == "__main__":
    main()
