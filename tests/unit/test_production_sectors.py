"""Every solid sector the production configuration builds meshes within the quality criteria.

The cases come from the case layer exactly as the workflow resolves ``config/config.yaml``
(:class:`~axlewhine.case.plan.Plan`, each case's ``loaded_tca`` stage parameters with its own
cutting method, the members of :func:`~axlewhine.gears.solid_compliance.hypoid_members` that
``hypoid_sectors`` meshes), deduplicated by the influence matrices' geometry digest
(:func:`~axlewhine.gears.solid_compliance.cache_key`). Criteria (the mesh's own, fixed before
the first mesh): every linear tetrahedron of the Kuhn split gamma >= ``MIN_GAMMA`` = 0.05, from
the vertex layout in numpy for all sectors (gmsh's gamma of a quadratic tetrahedron is that of
its vertices: checked equal on the curved mesh below); the full curved gmsh check (minSICN >
0, gamma >= 0.05) on the sector of the smallest linear gamma. The criterion trips: the
reproduction's failing sector (gear set A on the crossing pitch apexes, its pinion on the
ungraded 13 stations: gamma 0.046 between the last two) is below it.
"""

import functools
import json
from pathlib import Path

import numpy as np
import pytest

from axlewhine.case.loaded_contact import sector_layout, web_depths
from axlewhine.case.loading import load_yaml
from axlewhine.case.plan import Plan
from axlewhine.case.tooth_contact import tca_case
from axlewhine.gears.sector_gmsh import MIN_GAMMA, MIN_SICN, split_gamma
from axlewhine.gears.solid_compliance import cache_key, hypoid_members
from axlewhine.gears.solid_sector import REFINE, sector_grid, sector_mesh

ROOT = Path(__file__).resolve().parents[2]


@functools.cache
def production_cases():
    """(case name, loaded_tca stage parameters, its method) of every case of the configuration
    whose loaded contact is solid, one per distinct sector input."""
    schema = load_yaml(ROOT / "workflow/schemas/config.schema.yaml")
    plan = Plan.load(load_yaml(ROOT / "config/config.yaml"), ROOT / "config/studies", schema)
    out, seen = [], set()
    for study, cases in plan.cases.items():
        for name, case in cases.items():
            if "tooth_contact" not in case.params:
                continue
            params = case.stage("loaded_tca", case.method)
            lc = params["loaded_contact"]
            if lc["compliance"] != "solid":
                continue
            # (only what reaches the sectors: misalignment, ease-off, torque do not)
            tc = tca_case(params, case.method)
            inputs = repr((tc.blank, tc.side, tc.pairs, lc["solid"], lc["fe"]["clearance"],
                           lc["youngs_modulus"], lc["poisson_ratio"]))
            if inputs not in seen:
                seen.add(inputs)
                out.append((f"{study}/{name}", params, case.method))
    return out


def members(params: dict, method: str, refine: int = REFINE):
    """The case's two sector members (loaded grid, cone, teeth, spin, layout, opposite)."""
    lc = params["loaded_contact"]
    so = lc["solid"]
    tc = tca_case(params, method)
    return hypoid_members(tc.blank, tc.side, sector_layout(so, tc.blank, tc.pairs),
                          so["stations"], so["profile"],
                          lc["fe"]["clearance"] * tc.blank.mean_normal_module,
                          so["opposite_flank"], refine, web_depths(so, tc.blank))


@pytest.fixture(scope="module")
def sectors():
    """Every distinct production sector: digest -> (where, member inputs, linear gamma)."""
    out = {}
    for where, params, method in production_cases():
        lc = params["loaded_contact"]
        for body, m in zip(("pinion", "gear"), members(params, method)):
            key = cache_key(*m[:5], lc["solid"]["n_arc"], lc["solid"]["n_face"],
                            lc["youngs_modulus"], lc["poisson_ratio"], m[5])
            if key not in out:
                q, owner = split_gamma(sector_grid(*m[:5], m[5]))
                out[key] = (f"{where} {body}", m, q, owner)
    return out


def test_every_production_sector_has_no_sliver(sectors):
    # the workflow's 31 loaded-TCA jobs build 10 distinct sectors, the configuration's solid
    # cases 14 (both cutting methods of the sets): a lost case would show as fewer
    assert len(sectors) >= 14
    worst = {where: float(q.min()) for where, _, q, _ in sectors.values()}
    bad = {where: g for where, g in worst.items() if g < MIN_GAMMA}
    assert not bad, f"sliver sectors (linear gamma < {MIN_GAMMA}): {json.dumps(bad)}"


def test_worst_production_sector_meshes_in_gmsh(sectors):
    where, m, q, _ = min(sectors.values(), key=lambda s: s[2].min())
    mesh = sector_mesh(*m[:5], m[5])
    assert mesh.min_sicn > MIN_SICN, where
    assert mesh.min_quality >= MIN_GAMMA, where
    # gmsh's gamma of the curved tetrahedra is the vertex layout's
    assert mesh.min_quality == pytest.approx(q.min(), rel=1e-9), where


def test_ungraded_crossing_apex_pinion_trips_the_criterion():
    """The reproduction's failure: set A on the crossing pitch apexes, drive, pinion on the
    config's 13 stations alone (``refine`` 1): slivers between the last two stations; graded,
    the fine station halving that interval is added, every other station the config's."""
    where, params, method = next(c for c in production_cases()
                                 if c[1]["tooth_contact"]["pitch_apexes"] == "crossing"
                                 and c[1]["operating"]["direction"] == "drive")
    n = params["loaded_contact"]["solid"]["stations"]
    coarse = members(params, method, refine=1)[0]
    q, owner = split_gamma(sector_grid(*coarse[:5], coarse[5]))
    assert q.min() < MIN_GAMMA, where
    assert {owner[c][0] for c in np.flatnonzero(q < MIN_GAMMA)} == {n - 2}, where
    graded = members(params, method)[0][0].cone_distance[:, 0]
    assert graded.size == n + 1
    assert np.all(np.isin(coarse[0].cone_distance[:, 0], graded))
    assert np.array_equal(members(params, method)[0][0].points, members(params, method)[0][0].points)
