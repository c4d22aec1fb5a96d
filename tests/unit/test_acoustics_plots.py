"""Acoustics figures: files written, and the CSV beside each holds the plotted numbers."""

import numpy as np
import pandas as pd

from axlewhine.acoustics.sphere_grid import sphere_grid
from axlewhine.plots.acoustics import sound_power_spectra, spl_maps


def test_spectra_and_maps_write_png_pdf_and_data(tmp_path):
    f = np.array([600.0, 620.0, 640.0])
    spectra = {
        c: pd.DataFrame({"frequency_hz": f, "order": 1, "lwa_dba": f / 10.0 + i})
        for i, c in enumerate(["baseline", "case1"])
    }
    sound_power_spectra(spectra, str(tmp_path / "sound_power.png"))
    data = pd.read_csv(tmp_path / "sound_power.csv")
    assert (tmp_path / "sound_power.pdf").exists() and len(data) == 6
    np.testing.assert_allclose(data[data["case"] == "case1"]["lwa_dba"], f / 10.0 + 1)
    grid = sphere_grid(1.0, 6, 12)
    z = grid.points[:, 2]
    maps = {
        c: {
            "frequencies_hz": np.array([660.0, 1020.0]),
            "grid_points": grid.points,
            "grid_shape": np.array([6, 12]),
            "grid_pressure": np.stack([(1.0 + z) * 0.1, (2.0 + z) * 0.1]).astype(complex),
        }
        for c in spectra
    }
    spl_maps(maps, str(tmp_path / "spl_maps.png"))
    table = pd.read_csv(tmp_path / "spl_maps.csv")
    assert len(table) == 2 * 2 * 72
    # the level is highest at the top (polar 0): |p| = 0.1 (1 + cos polar)
    top = table[(table["case"] == "baseline") & (table["frequency_hz"] == 660.0)].sort_values("polar_deg")
    assert top["spl_db"].iloc[0] > top["spl_db"].iloc[-1]
