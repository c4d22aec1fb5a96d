"""The condensed mesh table: pitch-cone table, harmonics round trip, CSV round trip, TCA branch."""

from pathlib import Path

import numpy as np
import pytest

from axlewhine.case import rotor as case_rotor
from axlewhine.case.loading import load_yaml, merge
from axlewhine.frames import mesh_vector
from axlewhine.gears.excitation import MeshExcitation
from axlewhine.gears.mesh_table import excitation_from_table, pitch_cone_table, read_mesh_table, write_mesh_table

ROOT = Path(__file__).resolve().parents[2]
BASE = load_yaml(ROOT / "config/config.yaml")


def test_harmonics_survive_the_table_round_trip(tmp_path):
    _, body = case_rotor.pitch_cone(BASE)
    exc = MeshExcitation(10, 2e8, np.array([0.1 * np.exp(0.3j), 0.02]),
                         np.array([1e-6 * np.exp(-0.5j), 0.3e-6, 0.1e-6]))
    table = pitch_cone_table(body, exc, 1.1e4, n_samples=64)
    path = tmp_path / "t.csv"
    write_mesh_table(path, table)
    h_p, h_g, back = excitation_from_table(read_mesh_table(path), 10, 8)
    assert back.k_mean == pytest.approx(2e8, rel=1e-9)
    np.testing.assert_allclose(back.stiffness_harmonics[:2], exc.stiffness_harmonics, atol=1e-9)
    np.testing.assert_allclose(back.te_harmonics[:3], exc.te_harmonics, atol=1e-15)
    np.testing.assert_allclose(back.te_harmonics[3:], 0.0, atol=1e-15)
    np.testing.assert_allclose(h_p, mesh_vector(body.r_pinion, body.l_pinion), atol=1e-12)
    # loaded TE follows eq 2.10: k_m = F / (e_L - eps0)
    np.testing.assert_allclose(1.1e4 / (table.e_L - table.eps0), table.k_m, rtol=1e-12)


def test_unloaded_tca_model_takes_geometry_and_te_from_the_contact_table():
    params = merge(BASE, {"mesh": {"model": "unloaded_tca"}}, "test")
    _, body = case_rotor.pitch_cone(params)
    exc = MeshExcitation(10, 1.0, np.zeros(0), np.array([2e-6]))
    contact = pitch_cone_table(body, exc, 1.0, n_samples=21)
    contact = type(contact)(**{**contact.__dict__, "k_m": np.full(21, np.nan),
                               "e_L": np.full(21, np.nan)})
    table = case_rotor.case_mesh_table(params, contact)
    np.testing.assert_allclose(table.eps0, contact.eps0)
    assert np.mean(table.k_m) == pytest.approx(params["mesh"]["stiffness"], rel=1e-12)
    assert np.isfinite(table.e_L).all()
    with pytest.raises(ValueError, match="unloaded TCA mesh table"):
        case_rotor.case_mesh_table(params)


def test_table_without_stiffness_is_rejected():
    _, body = case_rotor.pitch_cone(BASE)
    exc = MeshExcitation(10, 1.0, np.zeros(0), np.array([2e-6]))
    t = pitch_cone_table(body, exc, 1.0, n_samples=21)
    t = type(t)(**{**t.__dict__, "k_m": np.full(21, np.nan)})
    with pytest.raises(ValueError, match="no mesh stiffness"):
        excitation_from_table(t, 10, 4)


def _ltca_like_table(k_mean, n=21):
    """A table with LTCA-like k_m(phi) and eps0(phi), on a moved mesh point."""
    _, body = case_rotor.pitch_cone(BASE)
    exc = MeshExcitation(10, k_mean, np.array([0.08 * np.exp(0.4j)]), np.array([1.5e-6, 0.4e-6]))
    t = pitch_cone_table(body, exc, 3e3, n_samples=n)
    moved = t.r_pinion + np.array([1e-3, 2e-3, -5e-4])
    return type(t)(t.roll_angle - np.pi / 10, t.pair, moved, t.l_pinion, t.r_gear, t.l_gear,
                   t.k_m, t.eps0, t.e_L)


@pytest.mark.parametrize("model", ["pitch_cone", "unloaded_tca"])
def test_excitation_from_ltca_replaces_the_configured_stiffness(model):
    """mesh.excitation = ltca: the pitch cone keeps its fixed mesh point and takes k_m and eps0
    of the LTCA at each torque; the unloaded TCA takes k_m."""
    params = merge(BASE, {"mesh": {"model": model, "excitation": "ltca"}}, "test")
    _, body = case_rotor.pitch_cone(params)
    contact = pitch_cone_table(body, MeshExcitation(10, 1.0, np.zeros(0), np.array([2e-6])), 1.0,
                               n_samples=21)
    contact = type(contact)(contact.roll_angle - np.pi / 10, *(getattr(contact, f) for f in
                            ("pair", "r_pinion", "l_pinion", "r_gear", "l_gear", "k_m", "eps0", "e_L")))
    tables = {k: case_rotor.case_mesh_table(params, contact, _ltca_like_table(k)) for k in (3e8, 7e8)}
    for k_mean, t in tables.items():
        ltca = _ltca_like_table(k_mean)
        np.testing.assert_allclose(t.k_m, ltca.k_m, rtol=1e-9)
        if model == "pitch_cone":
            np.testing.assert_allclose(t.eps0, ltca.eps0, rtol=0, atol=1e-18)
            np.testing.assert_allclose(t.r_pinion, np.tile(body.r_pinion, (21, 1)), atol=1e-15)
        else:
            np.testing.assert_allclose(t.eps0, contact.eps0, atol=1e-18)
    assert tables[7e8].k_m.mean() == pytest.approx(7e8 / 3e8 * tables[3e8].k_m.mean(), rel=1e-9)
    with pytest.raises(ValueError, match="loaded-TCA mesh table"):
        case_rotor.case_mesh_table(params, contact, None)
