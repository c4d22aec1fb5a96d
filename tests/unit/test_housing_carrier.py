"""The default differential carrier (housing/carrier.py): its groups, closed skin, cover,
mounting faces, the bowl still selectable, and the wall-resolution warning."""

import copy
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from axlewhine.case.checks import case_warnings
from axlewhine.case.housing import housing_geometry
from axlewhine.case.loading import load_yaml
from axlewhine.housing.carrier import CarrierGeometry
from axlewhine.housing.geometry import HousingGeometry, mesh_housing
from axlewhine.housing.skin import SkinMesh, boundary_triangles, edge_use_counts, orient_outward

CONFIG = load_yaml(Path(__file__).resolve().parents[2] / "config" / "config.yaml")
CARRIER = housing_geometry(CONFIG)


@pytest.fixture(scope="module")
def carrier():
    return mesh_housing(CARRIER, 0.035, elements_per_circle=6)


def test_default_is_the_carrier_on_its_tube_flange_faces():
    assert isinstance(CARRIER, CarrierGeometry) and CARRIER.mounting == "faces"
    c = CONFIG["housing"]["carrier"]
    assert CARRIER.tube_outer_radius == c["tube_flange_radius"]
    assert CARRIER.tube_length == c["tube_flange_thickness"]
    bowl = copy.deepcopy(CONFIG)
    bowl["housing"]["geometry"] = "bowl"
    assert type(housing_geometry(bowl)) is HousingGeometry


@pytest.mark.slow
def test_carrier_groups_and_closed_outward_skin(carrier):
    g = CARRIER
    for name in ("housing", "skin", "fixed", "seat_1", "seat_2", "seat_3", "seat_4", "pinion_nose"):
        assert carrier.groups[name].size > 0, name
    p = carrier.points
    tris = boundary_triangles(carrier.tetra10, carrier.groups["skin"])
    assert np.all(edge_use_counts(tris) == 2)
    skin = SkinMesh(p, orient_outward(p, tris))
    # the cover closes the bowl at the rear: the skin reaches its back face, and nothing of the
    # round bowl lies behind the cover flange's joint plane except flange and cover
    back = -(g.cover_plane_y + g.cover_flange_thickness + g.cover_depth)
    assert skin.points[:, 1].min() == pytest.approx(back, abs=1e-9)
    behind = p[carrier.groups["skin"]][:, 1] < -g.cover_plane_y - 1e-9
    x_lo, x_hi, h_out, _ = g.cover_outline
    q = p[carrier.groups["skin"]][behind]
    assert q[:, 0].min() >= x_lo - g.cover_flange_width - 1e-9
    assert np.abs(q[:, 2] - g.offset).max() <= h_out + g.cover_flange_width + 1e-9
    # fixed: the two tube-flange faces, discs of the flange radius at the tube ends
    fixed = p[carrier.groups["fixed"]]
    assert set(np.round(fixed[:, 0], 9)) == set(np.round(g.tube_end_x, 9))
    r = np.hypot(fixed[:, 1], fixed[:, 2] - g.offset)
    assert r.max() == pytest.approx(g.tube_outer_radius, rel=1e-9)
    assert r.min() < 0.2 * g.tube_outer_radius
    # the enclosed volume exceeds the metal (the cavity is inside) and is below the boxes of bowl,
    # cover and nose
    metal = sum_tet_volumes(carrier)
    r_out = g.bowl_inner_radius + g.wall_thickness
    box = (x_hi - x_lo) * 2 * r_out * (2 * r_out + g.nose_end_y)
    assert metal < skin.enclosed_volume < box


def sum_tet_volumes(mesh) -> float:
    v = mesh.points[mesh.tetra10[:, :4]]
    return float(np.abs(np.einsum("ij,ij->i", v[:, 1] - v[:, 0],
                                  np.cross(v[:, 2] - v[:, 0], v[:, 3] - v[:, 0]))).sum() / 6.0)


@pytest.mark.slow
def test_carrier_on_tube_stubs():
    tubes = copy.deepcopy(CONFIG)
    tubes["housing"]["mounting"] = "tubes"
    g = housing_geometry(tubes)
    assert g.tube_length == CONFIG["housing"]["tube_length"]
    mesh = mesh_housing(g, 0.045, elements_per_circle=5)
    fixed = mesh.points[mesh.groups["fixed"]]
    assert set(np.round(fixed[:, 0], 9)) == set(np.round(g.tube_end_x, 9))


def test_bad_carrier_names_key():
    with pytest.raises(ValueError, match="cover_plane_y"):
        replace(CARRIER, cover_plane_y=0.05).validate()
    with pytest.raises(ValueError, match="housing.mounting"):
        replace(CARRIER, mounting="bolts").validate()


def test_wall_warning_names_the_walls_and_sizes():
    fine = copy.deepcopy(CONFIG)
    fine["housing"]["mesh_size"] = 0.003
    assert not any("quadratic elements through" in w for w in case_warnings(fine, {"housing"}))
    coarse = copy.deepcopy(CONFIG)
    coarse["housing"]["mesh_size"] = 0.012
    msg = next(w for w in case_warnings(coarse, {"housing"}) if "quadratic elements" in w)
    assert "housing.carrier.cover_thickness = 0.006 m" in msg and "housing.mesh_size = 0.012 m" in msg
    assert "housing.end_wall_thickness" in msg and "mesh_size <= 0.003 m" in msg


def test_modal_density_counts_every_mode_below_the_top(tmp_path):
    import pandas as pd

    from axlewhine.plots.housing import modal_density

    f = np.array([120.0, 260.0, 499.0, 501.0, 1900.0, 3999.0, 4500.0])
    modal_density(f, 4000.0, 650.0, str(tmp_path / "d.png"))
    data = pd.read_csv(tmp_path / "d.csv")
    assert data["n_modes"].sum() == 6 and len(data) == 16
    assert data.loc[data["band_low_hz"] == 250.0, "n_modes"].item() == 2
    assert (tmp_path / "d.pdf").exists()
