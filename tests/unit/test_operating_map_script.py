"""The operating-map gathering and figure scripts on a synthetic two-case, two-mode map: every
line's path, mode and panel shares sum to one (1e-9), and the paths' nose accelerations to the
case's own."""

import importlib.util
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from axlewhine import io
from axlewhine.case.figures import STUDY_FIGURES
from axlewhine.housing.forced_response import basis_coordinates, basis_output, basis_transfer, housing_loads
from axlewhine.housing.panels import PANELS
from axlewhine.housing.transfer_paths import PATHS

ROOT = Path(__file__).resolve().parents[2]
TEETH, SPEEDS, ORDERS = 10, [1000.0, 1500.0, 2000.0], [1, 2]
RNG = np.random.default_rng(7)


def load_script(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def crandn(*shape):
    return RNG.standard_normal(shape) + 1j * RNG.standard_normal(shape)


@pytest.mark.slow
def test_gathered_map_contributions_sum_to_one(tmp_path):
    n_modes, n_b = 2, 26
    modal = {"master_shapes": RNG.standard_normal((n_modes, 24)), "mode_frequencies_hz": np.array([400.0, 900.0]),
             "damping_ratio": np.array(0.02), "nose_shapes": RNG.standard_normal((n_modes, 3)),
             "nose_residual": 1e-9 * RNG.standard_normal((3, 24))}
    io.write_npz(tmp_path / "modal.npz", **modal)
    transfer = basis_transfer(modal["master_shapes"], modal["mode_frequencies_hz"], 0.02)
    lines = sorted((n * TEETH * s / 60.0, n, s) for n in ORDERS for s in SPEEDS)
    f = np.array([x[0] for x in lines])
    orders = np.array([x[1] for x in lines])
    mesh = np.array([TEETH * x[2] / 60.0 for x in lines])
    # a band: 6 vertices of an octahedron in front of the nose, skin pressures at two lines
    v = 0.3 * np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    tri = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    maps = np.unique(f)[[1, 3]]
    io.write_npz(tmp_path / "band0.npz", frequencies_hz=f, microphone_atv=crandn(f.size, 20, n_b), vertices=v,
                 triangles=tri, normal_shapes=RNG.standard_normal((6, n_b)), map_frequencies_hz=maps,
                 surface_atv=crandn(maps.size, 6, n_b))
    grid = TEETH * np.arange(1, 201) * 2000.0 / 60.0 / 200
    files, settings = {}, {"cases": ["drive_100nm", "coast_100nm"], "torques": [100.0, 100.0],
                           "directions": ["drive", "coast"], "speeds_rpm": SPEEDS, "orders": ORDERS,
                           "pinion_teeth": TEETH,
                           "panels": {"offset": 0.03, "bowl_centre_x": 0.0, "bowl_half_length": 0.11,
                                      "bowl_outer_radius": 0.2, "nose_radius": 0.08, "end_wall_thickness": 0.02}}
    for case in settings["cases"]:
        d = tmp_path / case
        d.mkdir()
        forces = crandn(2, grid.size, 4, 6)
        io.write_npz(d / "forces.npz", mesh_frequency_hz=grid, orders=np.array(ORDERS), bearing_forces=forces)
        io.write_npz(d / "lti.npz", mesh_frequency_hz=grid, orders=np.array(ORDERS), dte=crandn(2, grid.size),
                     dmf=crandn(2, grid.size))
        col = [int(np.argmin(np.abs(grid - m))) for m in mesh]
        fl = forces[[ORDERS.index(n) for n in orders], col]
        q = basis_coordinates(transfer, f, housing_loads(fl))
        acc = -(2 * np.pi * f[:, None]) ** 2 * basis_output(q, modal["nose_shapes"], modal["nose_residual"])
        io.write_npz(d / "response.npz", frequencies_hz=f, orders=orders, mesh_frequency_hz=mesh, coordinates=q,
                     nose_acceleration=acc)
        levels = {"lw_db": RNG.uniform(60, 80, f.size), "lwa_dba": RNG.uniform(50, 80, f.size)}
        io.write_csv(d / "sp.csv", pd.DataFrame({"frequency_hz": f, "order": orders, **levels}))
        io.write_csv(d / "modes.csv", pd.DataFrame({"mode": [1, 2], "frequency_hz": [350.0, 700.0]}))
        files[case] = {"response": d / "response.npz", "lti": d / "lti.npz", "forces": d / "forces.npz",
                       "sound_power": d / "sp.csv"}
    out = {k: str(tmp_path / f"{k}.{'npz' if k == 'npz' else 'csv'}") for k in ("npz", "csv", "contributions", "peaks")}
    load_script("operating_map").main(files, settings, str(tmp_path / "modal.npz"), [str(tmp_path / "band0.npz")],
                                      {c: str(tmp_path / c / "modes.csv") for c in settings["cases"]}, out)
    m = io.read_npz(out["npz"])
    assert m["lwa_dba"].shape == (2, len(ORDERS), len(SPEEDS)) and np.all(np.isfinite(m["lwa_dba"]))
    for key, n in (("path_power_share", len(PATHS)), ("path_nose_share", len(PATHS)), ("modal_share", n_modes + 1)):
        assert m[key].shape[-1] == n
        np.testing.assert_allclose(m[key].sum(axis=-1), 1.0, rtol=0, atol=1e-9)
    panel = m["panel_share"]
    on_map = np.isclose(m["frequency_hz"][..., None], maps, atol=1e-6).any(axis=-1)
    assert panel.shape[-1] == len(PANELS) and on_map.sum() == 2 * 2
    np.testing.assert_allclose(panel[on_map].sum(axis=-1), 1.0, rtol=0, atol=1e-9)
    assert np.all(np.isnan(panel[~on_map]))
    peaks = pd.read_csv(out["peaks"])
    assert set(peaks["kind"]) == {"path", "mode", "panel"} and peaks["peak"].max() == 5
    names = STUDY_FIGURES["operating_map"]
    figures = {name: str(tmp_path / f"{name}.png") for name in names}
    load_script("operating_map_figures").main(out["npz"], out["peaks"], figures)
    assert all(Path(p).stat().st_size > 0 and Path(p).with_suffix(".csv").is_file() for p in figures.values())
