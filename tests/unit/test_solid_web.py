"""The solid sector's web/blank below the rim, its mounting surface and its cyclic cut faces.

Gear set A's gear on a coarse layout (the CalculiX test's): the back face (a plane normal to the
gear axis) and the pinion's core cylinder hold the clamped nodes and lie the stated web depth
below the rim at the shallowest station; with every node of the web clamped (the clamp moved
back to the rim's bottom) the compliance is today's rim-clamped sector's on the same stations
(limit, 1e-8 relative); the cyclic tie's map carries the rigid turn about the member axis (which
the ties admit) and not a translation across it (which they do not); the regions' strain
energies add up to the FE compliance, and the web holds a positive share; a mounting surface
above the rim's bottom is refused, naming the station.
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import yaml

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.fem.elasticity import solve_static
from axlewhine.gears import solid_compliance as sc
from axlewhine.gears.gear_flank import gear_flank_grid
from axlewhine.gears.pinion_flank import E_Y, pinion_flank_grid
from axlewhine.gears.solid_sector import (
    SectorLayout,
    mount_heights,
    mount_offset,
    sector_grid,
    tooth_boundaries,
)

CFG = yaml.safe_load((Path(__file__).resolve().parents[2] / "config/config.yaml").read_text())
BLANK = hypoid_blank(CFG["gear_sets"]["A"])
MN = BLANK.mean_normal_module
E, NU = 2.06e11, 0.3
N_ARC, N_FACE = 2, 3
WEB = 1.5 * MN


def gear_member(web: int = 2, cyclic: bool = False):
    """Grid, cone, teeth, spin, layout (web to the back face WEB below the rim), opposite."""
    grid = gear_flank_grid(BLANK, "convex", 7, 4)
    opposite = gear_flank_grid(BLANK, "concave", 7, 4)
    cone = BLANK.gear_cone()
    layout = SectorLayout(across=2, gap=2, fillet=1, rim=2, rim_depth=2.5 * MN,
                          root_depth=0.25 * MN, thickness=0.4, web=web, cyclic=cyclic)
    height = tooth_boundaries(grid, cone, BLANK.gear_teeth, layout, opposite)[0]
    offset = mount_offset(cone, grid.cone_distance[:, 0], height[:, 0] - layout.rim_depth,
                          sc.MOUNT_NORMAL[1], WEB)
    layout = dataclasses.replace(layout, mount_normal=sc.MOUNT_NORMAL[1], mount_offset=offset)
    return grid, cone, BLANK.gear_teeth, -BLANK.gear_axis, layout, opposite


@pytest.fixture(scope="module")
def gear_case():
    grid, cone, teeth, spin, layout, opposite = gear_member()
    return sc.sector_load_cases(grid, cone, teeth, spin, layout, N_ARC, N_FACE, E, NU, opposite)


def test_mounting_surfaces_lie_the_web_depth_below_the_rim():
    grid, cone, teeth, spin, layout, opposite = gear_member()
    source = sector_grid(grid, cone, teeth, spin, layout, opposite)
    x = source.points[:, source.mount] - cone.apex
    axial = x @ cone.axis
    assert np.ptp(axial) < 1e-9                     # the back face: a plane normal to the axis
    rim_bottom = source.root - layout.rim_depth
    depth = rim_bottom - mount_heights(cone, source.cone_distance, layout)
    assert depth.min() == pytest.approx(WEB, rel=1e-9)
    # the pinion's core cylinder
    pinion = pinion_flank_grid(BLANK, "concave", 7, 4)
    p_layout = SectorLayout(across=2, gap=2, fillet=1, rim=2, rim_depth=2.5 * MN,
                            root_depth=0.6 * MN, thickness=0.6, web=2)
    p_cone = BLANK.pinion_cone()
    h = tooth_boundaries(pinion, p_cone, BLANK.pinion_teeth, p_layout)[0]
    c = mount_offset(p_cone, pinion.cone_distance[:, 0], h[:, 0] - p_layout.rim_depth,
                     sc.MOUNT_NORMAL[0], 0.5 * MN)
    p_layout = dataclasses.replace(p_layout, mount_normal=sc.MOUNT_NORMAL[0], mount_offset=c)
    source = sector_grid(pinion, p_cone, BLANK.pinion_teeth, E_Y, p_layout)
    x = source.points[:, source.mount] - p_cone.apex
    radial = np.linalg.norm(x - (x @ p_cone.axis)[..., None] * p_cone.axis, axis=-1)
    np.testing.assert_allclose(radial, c, rtol=1e-9)


def test_web_clamped_whole_is_the_rim_clamped_sector(gear_case):
    """Limit: all web nodes clamped leaves today's sector, clamped at the rim's bottom."""
    grid, cone, teeth, spin, layout, opposite = gear_member()
    today = sc.sector_load_cases(grid, cone, teeth, spin, dataclasses.replace(layout, web=0),
                                 N_ARC, N_FACE, E, NU, opposite)
    web_nodes = np.unique(gear_case.mesh.tetra10[gear_case.mesh.region == 2])
    fixed = gear_case.model.point_dofs[web_nodes].ravel()
    c_web = gear_case.loads.T @ solve_static(gear_case.model.K, gear_case.loads, fixed)
    c_today = today.loads.T @ solve_static(today.model.K, today.loads, today.fixed)
    np.testing.assert_allclose(c_web, c_today, rtol=1e-8, atol=1e-8 * np.abs(c_today).max())
    # and the web adds compliance
    c_free = gear_case.loads.T @ solve_static(gear_case.model.K, gear_case.loads, gear_case.fixed)
    assert np.all(np.diag(c_free) > np.diag(c_today))


def test_cyclic_map_admits_the_turn_about_the_axis_only(gear_case):
    mesh, model = gear_case.mesh, gear_case.model
    cone = BLANK.gear_cone()
    T, _ = sc.cyclic_map(model, mesh.cuts, gear_case.turn, np.array([], int))
    assert mesh.cuts.shape[0] > 0
    x = mesh.points - cone.apex

    def residual(u_points):
        u = np.zeros(model.n_dofs)
        u[model.point_dofs.ravel()] = u_points.ravel()
        from scipy.sparse.linalg import lsqr
        q = lsqr(T, u, atol=1e-14, btol=1e-14, iter_lim=2000)[0]
        return np.linalg.norm(T @ q - u) / np.linalg.norm(u)

    assert residual(np.cross(cone.axis, x)) < 1e-8                 # rigid turn
    across = np.cross(cone.axis, [1.0, 0.0, 0.0])
    assert residual(np.tile(across / np.linalg.norm(across), (len(x), 1))) > 1e-2


def test_region_energies_add_up_with_a_web_share(gear_case):
    grid, cone, teeth, spin, layout, opposite = gear_member(cyclic=True)
    body = sc.solid_compliance(grid, cone, teeth, spin, layout, N_ARC, N_FACE, E, NU,
                               opposite=opposite)
    np.testing.assert_allclose(body.region_energy.sum(axis=0), body.fe, rtol=1e-7,
                               atol=1e-9 * np.abs(body.fe).max())
    n_p = N_ARC * N_FACE
    centre = slice(2 * n_p, 3 * n_p)
    shares = [np.trace(e[centre, centre]) / np.trace(body.fe[centre, centre])
              for e in body.region_energy]
    assert all(s > 0.0 for s in shares), shares
    # cyclic ties only constrain: the tied sector is stiffer than the free one, load by load
    free = sc.solid_compliance(grid, cone, teeth, spin, dataclasses.replace(layout, cyclic=False),
                               N_ARC, N_FACE, E, NU, opposite=opposite)
    assert np.linalg.eigvalsh(free.fe - body.fe).min() > -1e-9 * np.abs(free.fe).max()


def test_mounting_surface_above_the_rim_is_refused():
    grid, cone, teeth, spin, layout, opposite = gear_member()
    # the back face moved up by twice the web depth: above the rim's bottom at some station
    shifted = dataclasses.replace(layout, mount_offset=layout.mount_offset
                                  + 2.0 * WEB * np.sin(sc.MOUNT_NORMAL[1] - cone.angle))
    with pytest.raises(ValueError, match=r"flank grid station \d+ .*above the rim's bottom"):
        sector_grid(grid, cone, teeth, spin, shifted, opposite)
    with pytest.raises(ValueError, match="web = -1"):
        dataclasses.replace(layout, web=-1)
