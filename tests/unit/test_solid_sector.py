"""Solid sector mesh of the generated flanks: conforming, complete and checked.

The mesh volume must equal the volume of the sector integrated independently in the blank
coordinates (dV = r dtheta dh dL with r = L sin(delta) + h cos(delta): the map (L, h) -> (axial,
radial) is a rotation) from the tooth boundaries and the rim: overlapping or missing tetrahedra
would show (tolerance 0.5 %, the chordal error of straight-sided tetrahedra on the curved faces is
~0.1 %). Bad geometry stops with the station named.
"""

from pathlib import Path

import numpy as np
import pytest
import yaml

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.gears.gear_flank import gear_flank_grid
from axlewhine.gears.pinion_flank import E_Y, pinion_flank_grid
from axlewhine.gears.solid_sector import (
    MIN_QUALITY,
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


def tet_volume(points, tets):
    x = points[tets[:, :4]]
    return np.einsum("ij,ij->i", np.cross(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]),
                     x[:, 3] - x[:, 0]) / 6.0


def integrated_volume(grid, cone, teeth, layout, other=None):
    """Sector volume by trapezoidal integration in (L, h, theta)."""
    h, loaded, opposite, _ = tooth_boundaries(grid, cone, teeth, layout, other)
    L = grid.cone_distance[:, 0]
    s, c = np.sin(cone.angle), np.cos(cone.angle)
    width = np.abs(opposite - loaded)                       # (n_l, rows)
    r = L[:, None] * s + h * c
    tooth = np.trapezoid(width * r, h, axis=1)              # per station
    h_in = h[:, 0] - layout.rim_depth
    rim_r = L * s * layout.rim_depth + c * (h[:, 0] ** 2 - h_in**2) / 2.0
    sector = layout.teeth * 2.0 * np.pi / teeth
    return np.trapezoid(layout.teeth * tooth + sector * rim_r, L)


@pytest.mark.parametrize("member", ["pinion", "gear"])
def test_sector_volume_quality_and_node_sets(member):
    grid, cone, teeth, spin, layout = members()[member]
    mesh = sector_mesh(grid, cone, teeth, spin, layout)
    vol = tet_volume(mesh.points, mesh.tetra10)
    assert np.all(vol > 0.0)
    assert mesh.min_quality >= MIN_QUALITY
    np.testing.assert_allclose(vol.sum(), integrated_volume(grid, cone, teeth, layout), rtol=5e-3)
    # tooth 0's loaded flank nodes are the generated flank grid points
    np.testing.assert_allclose(mesh.points[mesh.flank[0]], grid.points.reshape(-1, 3), atol=1e-12)
    assert sorted(mesh.flank) == [-2, -1, 0, 1, 2]
    # the mounting lies rim_depth below the root at every station (blank coordinates)
    _, h = cone.blank_coordinates(mesh.points[mesh.mount])
    h_root = tooth_boundaries(grid, cone, teeth, layout)[0][:, 0]
    expected = np.broadcast_to((h_root - layout.rim_depth)[:, None], (13, h.size // 13))
    np.testing.assert_allclose(h.reshape(13, -1), expected, atol=1e-9)


def test_pointed_tooth_is_refused():
    grid, cone, teeth, spin, layout = members()["pinion"]
    with pytest.raises(ValueError, match="pointed"):
        sector_mesh(grid, cone, teeth, spin, SectorLayout(rim_depth=0.01, root_depth=1.7e-3,
                                                          thickness=0.3))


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
    assert mesh.min_quality >= MIN_QUALITY
    vol = tet_volume(mesh.points, mesh.tetra10)
    assert np.all(vol > 0.0)
    np.testing.assert_allclose(vol.sum(), integrated_volume(grid, cone, teeth, layout, other),
                               rtol=5e-3)


def test_opposite_flank_on_other_blank_coordinates_is_refused():
    grid, other, cone, teeth, spin, layout = generated_members()["gear_A"]
    with pytest.raises(ValueError, match="blank coordinates"):
        tooth_boundaries(grid, cone, teeth, layout, gear_flank_grid(BLANK, "concave", 13, 7))
