"""Parametric housing: physical groups, seat sizes, closed outward skins (FE and BEM)."""

import numpy as np
import pytest

from axlewhine.acoustics.meshes import element_size_for_frequency
from axlewhine.housing.geometry import HousingGeometry, mesh_housing
from axlewhine.housing.skin import (
    SkinMesh,
    boundary_triangles,
    edge_use_counts,
    mesh_skin,
    orient_outward,
    surface_interpolation,
)

GEOMETRY = HousingGeometry(
    offset=0.0318, bowl_inner_radius=0.20, bowl_length=0.22, bowl_centre_x=0.015,
    wall_thickness=0.009, nose_outer_radius=0.065, nose_length=0.20, tube_outer_radius=0.045,
    tube_length=0.15, pinion_bearing_y=(0.235, 0.335), pinion_seat_radius=(0.055, 0.040),
    pinion_seat_width=(0.022, 0.0182), gear_bearing_x=(-0.095, 0.125), gear_seat_radius=0.0725,
    gear_seat_width=0.0263)


@pytest.fixture(scope="module")
def housing():
    return mesh_housing(GEOMETRY, 0.03)


def test_groups_present(housing):
    for name in ("housing", "skin", "fixed", "seat_1", "seat_2", "seat_3", "seat_4",
                 "pinion_nose"):
        assert housing.groups[name].size > 0, name
    assert housing.groups["pinion_nose"].size == 1


def test_seat_nodes_on_bearing_outer_raceways(housing):
    """Every seat node lies on its bore: radius = outer-raceway radius (vertices) or on a chord
    spanning at most 1/10 of the circle (straight-sided edge nodes), within the seat width."""
    p = housing.points
    g = GEOMETRY

    def on_bore(radius, r):
        assert np.all(radius <= r * (1 + 1e-9)) and np.all(radius >= r * np.cos(np.pi / 10))
        assert np.isclose(radius, r, rtol=1e-9).mean() > 0.3  # the vertices
    for k, (y, r, w) in enumerate(zip(g.pinion_bearing_y, g.pinion_seat_radius,
                                      g.pinion_seat_width)):
        s = p[housing.groups[f"seat_{k + 1}"]]
        on_bore(np.hypot(s[:, 0], s[:, 2]), r)
        assert np.all(np.abs(s[:, 1] - y) <= 0.5 * w + 1e-9)
    for k, x in enumerate(g.gear_bearing_x):
        s = p[housing.groups[f"seat_{k + 3}"]]
        on_bore(np.hypot(s[:, 1], s[:, 2] - g.offset), g.gear_seat_radius)
        assert np.all(np.abs(s[:, 0] - x) <= 0.5 * g.gear_seat_width + 1e-9)
    fixed = p[housing.groups["fixed"]]
    assert set(np.round(fixed[:, 0], 9)) == set(np.round(g.tube_end_x, 9))
    nose = p[housing.groups["pinion_nose"][0]]
    assert np.linalg.norm(nose - g.nose_point) < 0.03


def test_fe_skin_closed_outward_and_encloses_housing(housing):
    tris = boundary_triangles(housing.tetra10, housing.groups["skin"])
    assert np.all(edge_use_counts(tris) == 2)
    skin = SkinMesh(housing.points, orient_outward(housing.points, tris))
    # the skin encloses the solid plus the cavity: more than the metal volume, less than the
    # bounding cylinders of bowl + nose + tubes
    g = GEOMETRY
    r_out = g.bowl_inner_radius + g.wall_thickness
    bowl = np.pi * r_out**2 * (g.bowl_length + 2 * g.wall_thickness)
    assert 0.9 * bowl < skin.enclosed_volume < 1.3 * bowl
    # outward: normals point away from the bowl axis on the bowl's cylinder
    c = skin.points[skin.triangles].mean(axis=1)
    radial = c - np.array([0.0, 0.0, g.offset]) * [0, 1, 1]
    radial[:, 0] = 0.0
    on_bowl = np.abs(np.linalg.norm(radial, axis=1) - r_out) < 1e-3
    assert on_bowl.sum() > 50
    assert np.all(np.einsum("ij,ij->i", skin.normals[on_bowl], radial[on_bowl]) > 0)


def test_bem_skin_closed_with_band_element_size():
    size = element_size_for_frequency(1000.0, 343.0, 6.0, max_size=0.1)
    assert size == pytest.approx(343.0 / 6000.0)
    skin = mesh_skin(GEOMETRY, size)
    assert np.all(edge_use_counts(skin.triangles) == 2)
    assert skin.enclosed_volume > 0
    edges = skin.points[skin.triangles[:, [1, 2, 0]]] - skin.points[skin.triangles]
    assert np.linalg.norm(edges, axis=2).max() < 1.5 * size
    # consistent orientation: each undirected edge used once in each direction
    directed = skin.triangles[:, [[0, 1], [1, 2], [2, 0]]].reshape(-1, 2)
    assert len({tuple(e) for e in directed}) == len(directed)
    # outward normals: the divergence theorem of x gives the volume, of a constant gives zero
    assert np.abs((skin.normals * skin.areas[:, None]).sum(axis=0)).max() < 1e-9


def test_orient_outward_repairs_flipped_triangles():
    """A tetrahedron's surface with random flips comes back outward."""
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    tris = np.array([[0, 1, 2], [0, 1, 3], [1, 2, 3], [0, 2, 3]])
    out = orient_outward(pts, tris)
    assert SkinMesh(pts, out).enclosed_volume == pytest.approx(1 / 6)
    with pytest.raises(ValueError, match="closed"):
        orient_outward(pts, tris[:3])


def test_surface_interpolation_reproduces_linear_field(housing):
    """Barycentric interpolation from the FE skin onto the BEM skin is exact for linear fields
    up to the chordal distance between the two discretizations."""
    tris = boundary_triangles(housing.tetra10, housing.groups["skin"])
    bem = mesh_skin(GEOMETRY, 0.05)
    P = surface_interpolation(housing.points, tris, bem.points)
    np.testing.assert_allclose(np.asarray(P.sum(axis=1)).ravel(), 1.0, atol=1e-12)
    field = housing.points @ np.array([1.0, -2.0, 0.5])
    exact = bem.points @ np.array([1.0, -2.0, 0.5])
    assert np.abs(P @ field - exact).max() < 3.0 * 0.03**2 / (8 * 0.045)


def test_bad_layout_names_key():
    from dataclasses import replace

    with pytest.raises(ValueError, match="pinion_bearing_y"):
        replace(GEOMETRY, pinion_bearing_y=(0.18, 0.335)).validate()
    with pytest.raises(ValueError, match="wall_thickness"):
        replace(GEOMETRY, wall_thickness=-0.001).validate()


def test_geometry_from_project_config_matches_test_geometry():
    from pathlib import Path

    import yaml

    from axlewhine.case.housing import housing_geometry

    root = Path(__file__).resolve().parents[2]
    config = yaml.safe_load((root / "config" / "config.yaml").read_text())
    g = housing_geometry(config)
    g.validate()
    assert g.pinion_seat_radius == pytest.approx((0.055, 0.040))
    assert g.gear_seat_radius == pytest.approx(0.0725)
    assert g.offset == pytest.approx(0.0318)
    assert g.bowl_inner_radius == GEOMETRY.bowl_inner_radius
