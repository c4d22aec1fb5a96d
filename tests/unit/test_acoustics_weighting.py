"""A-weighting against the IEC 61672-1:2013 Table 3 values (0.1 dB, the table's resolution)."""

import numpy as np
import pytest

from axlewhine.acoustics.weighting import a_weighting_db

# IEC 61672-1:2013, Table 3, nominal frequency (Hz) -> A-weighting (dB)
IEC_TABLE = {10.0: -70.4, 100.0: -19.1, 1000.0: 0.0, 4000.0: 1.0, 10000.0: -2.5, 20000.0: -9.3}


@pytest.mark.parametrize("frequency, expected", sorted(IEC_TABLE.items()))
def test_a_weighting_matches_iec_table(frequency, expected):
    # the table lists the exact base-10 frequencies 10^(n/10) of the nominal ones
    exact = 10.0 ** (np.round(10.0 * np.log10(frequency)) / 10.0)
    assert a_weighting_db(exact) == pytest.approx(expected, abs=0.1)


def test_a_weighting_is_zero_at_1khz_and_peaks_near_2_5khz():
    assert abs(a_weighting_db(1000.0)) < 1e-3
    f = np.geomspace(1000.0, 5000.0, 2001)
    peak = f[np.argmax(a_weighting_db(f))]
    assert 2300.0 < peak < 2700.0


def test_a_weighting_rejects_non_positive_frequency():
    with pytest.raises(ValueError, match="frequency"):
        a_weighting_db(np.array([100.0, 0.0]))
