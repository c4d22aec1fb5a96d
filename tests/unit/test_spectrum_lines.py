"""Spectrum lines: which TE order at which mesh frequency feeds the sound-power spectrum."""

import numpy as np
import pytest

from axlewhine.acoustics.lines import spectrum_lines

GRID = np.linspace(0.0, 2000.0, 2001)[1:]  # 1 Hz LTI grid, as the baseline config


def test_sweep_of_the_first_order_is_the_band_grid():
    lines = spectrum_lines(GRID, 500.0, orders=[1], band_hz=[0.0, 2000.0], step_hz=20.0, at_operating_speed=False)
    assert lines.frequency_hz.size == 100
    np.testing.assert_allclose(lines.frequency_hz, np.arange(1, 101) * 20.0)
    np.testing.assert_allclose(GRID[lines.mesh_index], lines.frequency_hz)


def test_second_order_sweep_reads_half_the_mesh_frequency():
    lines = spectrum_lines(GRID, 500.0, orders=[2], band_hz=[600.0, 1200.0], step_hz=20.0, at_operating_speed=False)
    np.testing.assert_allclose(lines.mesh_frequency_hz, lines.frequency_hz / 2)
    assert lines.frequency_hz[0] == 600.0 and lines.frequency_hz[-1] == 1200.0


def test_operating_point_keeps_the_harmonics_in_the_band():
    """3000 rpm and 10 pinion teeth: 500 Hz mesh; orders 2-8 in 1-4 kHz give 1000, ..., 4000 Hz."""
    lines = spectrum_lines(
        GRID, 500.0, orders=list(range(1, 9)), band_hz=[1000.0, 4000.0], step_hz=20.0, at_operating_speed=True
    )
    np.testing.assert_array_equal(lines.orders, np.arange(2, 9))
    np.testing.assert_allclose(lines.frequency_hz, 500.0 * np.arange(2, 9))
    assert np.all(lines.mesh_index == 499)


def test_line_off_the_lti_grid_is_refused_with_the_key():
    with pytest.raises(ValueError, match="acoustics.spectrum: order 3 at 20 Hz.*not on the LTI grid"):
        spectrum_lines(GRID, 500.0, orders=[3], band_hz=[20.0, 100.0], step_hz=20.0, at_operating_speed=False)


def test_band_beyond_the_grid_is_refused():
    with pytest.raises(ValueError, match="not on the LTI grid"):
        spectrum_lines(GRID, 500.0, orders=[1], band_hz=[1000.0, 3000.0], step_hz=100.0, at_operating_speed=False)


def test_empty_band_is_refused():
    with pytest.raises(ValueError, match="no line"):
        spectrum_lines(GRID, 500.0, orders=[1], band_hz=[1000.0, 2000.0], step_hz=20.0, at_operating_speed=True)
