"""Solid sector mesh of the generated flanks (gmsh, curved quadratic tetrahedra): conforming,
complete and checked.

The mesh volume (of the curved elements, integrated by quadrature) must equal the volume of the
sector integrated independently in the blank coordinates (dV = r dtheta dh dL with r = L
sin(delta) + h cos(delta): the map (L, h) -> (axial, radial) is a rotation) from the tooth
boundaries and the rim, the teeth's and the rim's each (the regions): overlapping or missing
tetrahedra would show (tolerance 0.5 %, the trapezoidal integration's own error is ~0.1 %). The
flank's mid-side nodes lie on the generated flank: against a four times finer generated grid,
their angular distance from it is at most a fifth of the straight mid-edge points' (criterion
fixed before the first run: a cubic spline's error is O(h^4), the chord's O(h^2)). Bad geometry
stops with the station named.
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.spatial import cKDTree
from skfem import Basis, ElementTetP2, Functional, asm

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.fem.elasticity import skfem_mesh
from axlewhine.gears.gear_flank import gear_flank_grid
from axlewhine.gears.pinion_flank import E_Y, pinion_flank_grid
from axlewhine.gears.sector_gmsh import MIN_GAMMA, MIN_SICN
from axlewhine.gears.solid_sector import (
    SectorLayout,
    cone_angle,
    sector_mesh,
    tooth_boundaries,
)

CFG = yaml.safe_load((Path(__file__).resolve().parents[2] / "config/config.yaml").read_text())
BLANK = hypoid_blank(CFG["gear_sets"]["A"])
MN = BLANK.mean_normal_module


def members():
    return {
        "pinion": (pinion_flank_grid(BLANK, "concave", 13, 6), BLANK.pinion_cone(), 10, E_Y,
                   SectorLayout(rim_depth=2.5 * MN, root_depth=0.15 * BLANK.gear_addendum + 0.25 * MN,
                                thickness=0.61)),
        "gear": (gear_flank_grid(BLANK, "convex", 13, 6), BLANK.gear_cone(), 43,
                 -BLANK.gear_axis, SectorLayout(rim_depth=2.5 * MN, root_depth=0.25 * MN,
                                                thickness=0.39)),
    }


def linear_volume(points, tets):
    x = points[tets[:, :4]]
    return np.einsum("ij,ij->i", np.cross(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]),
                     x[:, 3] - x[:, 0]) / 6.0


def curved_volume(points, tets) -> float:
    """Volume of curved quadratic tetrahedra (the isoparametric map's Jacobian integrated)."""
    basis = Basis(skfem_mesh(points, tets), ElementTetP2(), intorder=4)
    return asm(Functional(lambda w: 1.0 + 0.0 * w.x[0]), basis)


def integrated_volume(grid, cone, teeth, layout, other=None):
    """Teeth's and rim's volume by trapezoidal integration in (L, h, theta)."""
    h, loaded, opposite, _ = tooth_boundaries(grid, cone, teeth, layout, other)
    L = grid.cone_distance[:, 0]
    s, c = np.sin(cone.angle), np.cos(cone.angle)
    width = np.abs(opposite - loaded)                       # (n_l, rows)
    r = L[:, None] * s + h * c
    tooth = np.trapezoid(width * r, h, axis=1)              # per station
    h_in = h[:, 0] - layout.rim_depth
    rim_r = L * s * layout.rim_depth + c * (h[:, 0] ** 2 - h_in**2) / 2.0
    sector = layout.teeth * 2.0 * np.pi / teeth
    return np.trapezoid(layout.teeth * tooth, L), np.trapezoid(sector * rim_r, L)


def assert_volumes(mesh, grid, cone, teeth, layout, other=None):
    """Every tetrahedron positive; the teeth's (region 1) and the rim's (region 0) curved volume
    against the integrated ones."""
    assert np.all(linear_volume(mesh.points, mesh.tetra10) > 0.0)
    expected = integrated_volume(grid, cone, teeth, layout, other)
    for region, vol in zip((1, 0), expected):
        part = mesh.tetra10[mesh.region == region]
        np.testing.assert_allclose(curved_volume(mesh.points, part), vol, rtol=5e-3)


def vertices(mesh, nodes):
    """The nodes among them that are tetrahedron vertices."""
    return np.intersect1d(nodes, mesh.tetra10[:, :4])


@pytest.mark.parametrize("member", ["pinion", "gear"])
def test_sector_volume_quality_and_node_sets(member):
    grid, cone, teeth, spin, layout = members()[member]
    mesh = sector_mesh(grid, cone, teeth, spin, layout)
    assert mesh.min_sicn > MIN_SICN
    assert mesh.min_quality >= MIN_GAMMA
    assert_volumes(mesh, grid, cone, teeth, layout)
    # tooth 0's loaded flank vertices are the generated flank grid points
    flank = mesh.points[vertices(mesh, mesh.flank[0])]
    assert flank.shape == (grid.points.size // 3, 3)
    assert cKDTree(flank).query(grid.points.reshape(-1, 3))[0].max() < 1e-12
    assert sorted(mesh.flank) == [-2, -1, 0, 1, 2]
    # the mounting lies rim_depth below the root (blank coordinates): its vertices at every
    # station, its mid-side nodes between them (the root's spline against its chord: < 1 um)
    L, h = cone.blank_coordinates(mesh.points[mesh.mount])
    h_root = tooth_boundaries(grid, cone, teeth, layout)[0][:, 0]
    expected = np.interp(L, grid.cone_distance[:, 0], h_root - layout.rim_depth)
    at_vertex = np.isin(mesh.mount, mesh.tetra10[:, :4])
    np.testing.assert_allclose(h[at_vertex], expected[at_vertex], atol=1e-9)
    np.testing.assert_allclose(h, expected, atol=1e-6)


def test_flank_mid_side_nodes_lie_on_the_generated_flank():
    grid, cone, teeth, spin, layout = members()["gear"]
    mesh = sector_mesh(grid, cone, teeth, spin, layout)
    fine = gear_flank_grid(BLANK, "convex", 49, 21)
    on_flank = np.isin(mesh.tetra10[:, 4:], mesh.flank[0])
    ends = np.array([[0, 1], [1, 2], [0, 2], [0, 3], [1, 3], [2, 3]])
    e, m = np.nonzero(on_flank)
    mid = mesh.tetra10[e, 4 + m]
    straight = 0.5 * (mesh.points[mesh.tetra10[e, ends[m, 0]]]
                      + mesh.points[mesh.tetra10[e, ends[m, 1]]])

    def off_flank(points):
        """Angle of points from the fine generated flank at their blank coordinates [rad]."""
        L, h = cone.blank_coordinates(points)
        theta = cone_angle(cone, fine.points)
        rows = np.array([[np.interp(hh, fine.height[i], theta[i]) for hh in h]
                         for i in range(fine.points.shape[0])])
        at = np.array([np.interp(L[j], fine.cone_distance[:, 0], rows[:, j])
                       for j in range(L.size)])
        turn = np.unwrap(np.column_stack([at, cone_angle(cone, points[:, None, :])[:, 0]]),
                         axis=1)
        return np.abs(turn[:, 1] - turn[:, 0])

    curved, chord = off_flank(mesh.points[mid]), off_flank(straight)
    print(f"flank mid-side nodes off the flank: {curved.max():.3g} rad, chords "
          f"{chord.max():.3g} rad")
    assert curved.max() <= 0.2 * chord.max()


def test_pointed_tooth_is_refused():
    grid, cone, teeth, spin, layout = members()["pinion"]
    with pytest.raises(ValueError, match="pointed"):
        sector_mesh(grid, cone, teeth, spin, SectorLayout(rim_depth=0.01, root_depth=1.7e-3,
                                                          thickness=0.3))


def test_sliver_cells_are_refused_naming_the_station():
    """One rim layer a tooth pitch deep: needle cells under the narrow tooth spaces."""
    grid, cone, teeth, spin, layout = members()["gear"]
    with pytest.raises(ValueError, match=r"sliver tetrahedra .* between stations \d+ and \d+ "
                                         r"\(cone distance .*\), rim/blank"):
        sector_mesh(grid, cone, teeth, spin, dataclasses.replace(layout, rim=1, rim_depth=0.03))


def test_overlapping_roots_are_refused():
    grid, cone, teeth, spin, layout = members()["gear"]
    with pytest.raises(ValueError, match="overlap at the root"):
        sector_mesh(grid, cone, teeth, spin, SectorLayout(rim_depth=0.01, root_depth=8e-3,
                                                          thickness=0.8))


def generated_members():
    """(loaded grid, other generated flank, cone, teeth, spin, layout): gear set A's gear (convex
    loaded, concave other) and gear set B's pinion (concave loaded, convex other; set A's has no
    conjugate convex flank with the eq 2.2 apexes)."""
    blank_b = hypoid_blank(CFG["gear_sets"]["B"])
    mn_b = blank_b.mean_normal_module
    return {
        "gear_A": (gear_flank_grid(BLANK, "convex", 13, 6), gear_flank_grid(BLANK, "concave", 13, 6),
                   BLANK.gear_cone(), 43, -BLANK.gear_axis,
                   SectorLayout(rim_depth=2.5 * MN, root_depth=0.25 * MN, thickness=0.39)),
        "pinion_B": (pinion_flank_grid(blank_b, "concave", 13, 6),
                     pinion_flank_grid(blank_b, "convex", 13, 6), blank_b.pinion_cone(),
                     blank_b.pinion_teeth, E_Y,
                     SectorLayout(rim_depth=2.5 * mn_b, thickness=0.6,
                                  root_depth=0.15 * blank_b.gear_addendum + 0.25 * mn_b)),
    }


@pytest.mark.parametrize("member", ["gear_A", "pinion_B"])
def test_generated_opposite_flank(member):
    """The other flank is the generated one turned rigidly about the axis to the thickness on
    the pitch cone at the mean cone distance; the mesh fills the tooth it bounds."""
    grid, other, cone, teeth, spin, layout = generated_members()[member]
    h, loaded, opposite, sigma = tooth_boundaries(grid, cone, teeth, layout, other)
    turn = opposite[:, layout.fillet:] - cone_angle(cone, other.points)
    assert np.ptp(turn) < 1e-12                                   # one rigid turn [rad]
    pitch_angle = [np.interp(0.0, hh, tt) for hh, tt in zip(h[:, layout.fillet:],
                                                              opposite[:, layout.fillet:]
                                                              - loaded[:, layout.fillet:])]
    mean = np.interp(cone.mean_cone_distance, grid.cone_distance[:, 0], pitch_angle)
    assert sigma * mean == pytest.approx(layout.thickness * 2.0 * np.pi / teeth, rel=1e-9)
    # not the mirror image: the generated thickness changes differently along the face
    mirrored = tooth_boundaries(grid, cone, teeth, layout)[2]
    assert np.max(np.abs(opposite - mirrored)) > 1e-3 * 2.0 * np.pi / teeth
    mesh = sector_mesh(grid, cone, teeth, spin, layout, other)
    assert mesh.min_sicn > MIN_SICN
    assert mesh.min_quality >= MIN_GAMMA
    assert_volumes(mesh, grid, cone, teeth, layout, other)


def test_opposite_flank_on_other_blank_coordinates_is_refused():
    grid, other, cone, teeth, spin, layout = generated_members()["gear_A"]
    with pytest.raises(ValueError, match="blank coordinates"):
        tooth_boundaries(grid, cone, teeth, layout, gear_flank_grid(BLANK, "concave", 13, 7))
