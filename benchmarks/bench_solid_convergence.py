"""Mesh convergence of the solid-sector compliance (issue 16): gear set A, pinion and gear.

Levels r = 1, 2, 3 refine every cell count of the sector by r (stations 4 r + 1, profile rows 2
r + 1, 2 r cells across a tooth and a space, r fillet and rim layers), the load patches fixed
(2 x 2 per flank). Member ``gear_web``: the gear with the production web/blank (1.5 m_n below
the rim to the back face, clamped there; r web layers) and cyclic cut faces;
``gear_web_layers``: the same at level 2 with only the web refined (2 r layers). Measured: the mean
work-conjugate compliance of the centre tooth's patches (C_FE diagonal) per level, the observed
order p from the three levels (refinement ratios 2 and 3/2: (C1 - C2) / (C2 - C3) = (1 - 2^-p)
/ (2^-p - 3^-p), solved for p) and the extrapolated limit. Members from the command line
(default all); writes benchmarks/results/bench_solid_convergence_<member>.json.
"""

import dataclasses
import resource
import sys
import time
from pathlib import Path

import numpy as np
import yaml
from bench_record import write_result
from scipy.optimize import brentq

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.gears.gear_flank import gear_flank_grid
from axlewhine.gears.pinion_flank import E_Y, pinion_flank_grid
from axlewhine.gears.solid_compliance import MOUNT_NORMAL, solid_compliance
from axlewhine.gears.solid_sector import SectorLayout, mount_offset, tooth_boundaries

ROOT = Path(__file__).resolve().parents[1]
E, NU = 2.06e11, 0.3


def observed_order(c: np.ndarray) -> float:
    """Order p of C(h) = C0 + a h^p from levels h = 1, 1/2, 1/3; NaN outside the asymptotic
    range (increment ratio below its p -> 0 limit ln 2 / ln 1.5 = 1.71, or of mixed sign)."""
    ratio = (c[0] - c[1]) / (c[1] - c[2])
    if not ratio > np.log(2.0) / np.log(1.5):
        return float("nan")
    return brentq(lambda p: (1 - 2.0**-p) / (2.0**-p - 3.0**-p) - ratio, 1e-6, 12.0)


def with_web(layout: SectorLayout, grid, cone, teeth: int, layers: int, depth: float):
    """``layout`` with a web of ``layers`` to the back face ``depth`` [m] below the rim (at its
    shallowest station) and cyclic cut faces."""
    layout = dataclasses.replace(layout, web=layers, cyclic=True)
    height = tooth_boundaries(grid, cone, teeth, layout)[0]
    return dataclasses.replace(layout, mount_normal=MOUNT_NORMAL[1], mount_offset=mount_offset(
        cone, grid.cone_distance[:, 0], height[:, 0] - layout.rim_depth, MOUNT_NORMAL[1], depth))


def main(names: list[str]):
    cfg = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    blank = hypoid_blank(cfg["gear_sets"]["A"])
    mn = blank.mean_normal_module
    members = {
        "pinion": (lambda n_l, n_h: pinion_flank_grid(blank, "concave", n_l, n_h),
                   blank.pinion_cone(), blank.pinion_teeth, E_Y, 0.15 * blank.gear_addendum
                   + 0.25 * mn, 0.61),
        "gear": (lambda n_l, n_h: gear_flank_grid(blank, "convex", n_l, n_h), blank.gear_cone(),
                 blank.gear_teeth, -blank.gear_axis, 0.25 * mn, 0.39),
    }
    members["gear_web"] = members["gear_web_layers"] = members["gear"]
    result = {"note": "shared 2-core machine; patches 2 x 2 per flank"}
    for name in names:
        grid, cone, teeth, spin, root, thick = members[name]
        levels = []
        for r in (1, 2, 3):
            start = time.perf_counter()
            # (gear_web_layers: the level-2 sector, only its web refined, 2 r layers)
            rest = 2 if name == "gear_web_layers" else r
            layout = SectorLayout(across=2 * rest, gap=2 * rest, fillet=rest, rim=rest,
                                  rim_depth=2.5 * mn, root_depth=root, thickness=thick)
            flank = grid(4 * rest + 1, 2 * rest + 1)
            if name.startswith("gear_web"):
                layers = 2 * r if name == "gear_web_layers" else r
                layout = with_web(layout, flank, cone, teeth, layers, 1.5 * mn)
            c = solid_compliance(flank, cone, teeth, spin, layout, 2, 2, E, NU)
            centre = np.diag(c.fe)[2 * 4:3 * 4]
            levels.append({"level": r, "dofs": c.n_dofs, "mean_compliance_m_per_N":
                           float(centre.mean()), "s": time.perf_counter() - start,
                           "peak_rss_GB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6})
            print(name, levels[-1], flush=True)
        cs = np.array([lv["mean_compliance_m_per_N"] for lv in levels])
        p = observed_order(cs)
        limit = cs[2] + (cs[2] - cs[1]) / (1.5**p - 1.0)
        result[name] = {"levels": levels, "increment_ratio": (cs[0] - cs[1]) / (cs[1] - cs[2]),
                        "relative_increments": list(np.diff(cs) / cs[1:]),
                        "observed_order": p, "extrapolated_m_per_N": limit}
        write_result(f"bench_solid_convergence_{name}", result)


if __name__ == "__main__":
    main(sys.argv[1:] or ["pinion", "gear", "gear_web", "gear_web_layers"])
