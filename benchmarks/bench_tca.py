"""Benchmark: flank generation plus unloaded TCA over one mesh cycle (21 roll angles).

Writes benchmarks/results/bench_tca.json and prints it. Target: under 20 s on 2 cores.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import yaml

from axlewhine.gears.blank import HypoidBlank
from axlewhine.gears.gear_flank import gear_flank_grid
from axlewhine.gears.pinion_flank import EaseOff, pinion_flank_grid
from axlewhine.gears.tca import unloaded_tca

ROOT = Path(__file__).resolve().parents[1]


def main() -> dict:
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    out = {}
    for method in ("face_milled", "face_hobbed"):
        blank = HypoidBlank.from_gear_set(cfg["gear_sets"]["A"], method=method)
        t0 = time.perf_counter()
        gear_flank_grid(blank, "convex")
        pinion_flank_grid(blank, "concave")
        t1 = time.perf_counter()
        res = unloaded_tca(blank, roll_angles=np.linspace(-np.pi, np.pi, 21) / blank.pinion_teeth,
                           ease_off=EaseOff(lengthwise=0.05, profile=0.4))
        t2 = time.perf_counter()
        out[method] = {"flank_generation_s": t1 - t0, "unloaded_tca_21_rolls_s": t2 - t1,
                       "total_s": t2 - t0, "te_peak_to_peak_rad": float(np.ptp(res.transmission_error))}
    path = ROOT / "benchmarks" / "results" / "bench_tca.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(out, indent=2))
    print(json.dumps(out, indent=2))
    return out


if __name__ == "__main__":
    main()
