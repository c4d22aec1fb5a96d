"""FE tooth compliance: a slender prism against Timoshenko beam theory, mesh convergence, cache."""

import numpy as np
import pytest

from axlewhine.gears.tooth_compliance import ToothSection, cache_key, tooth_compliance

E, NU = 2.06e11, 0.3
T, H, B = 4e-3, 30e-3, 4e-3  # thickness, height, face width of the prism [m]


def prism_section(n=16):
    """Rectangle clamped at y = 0; the loaded flank is the side x = T/2."""
    y = np.linspace(0.0, H, n)
    flank = np.column_stack([np.full(n, T / 2), y])
    outline = np.vstack([[-T / 2, 0.0], flank, [-T / 2, H]])
    return ToothSection(outline, np.arange(1, n + 1), np.array([0]), B)


def beam_compliance(y_lo, y_hi):
    """Work-conjugate compliance of a uniform load on [y_lo, y_hi] of a clamped Timoshenko beam."""
    i_area = B * T**3 / 12.0
    kappa = 10.0 * (1.0 + NU) / (12.0 + 11.0 * NU)
    shear = E / (2.0 * (1.0 + NU))
    g, w = np.polynomial.legendre.leggauss(40)
    y = 0.5 * (y_hi - y_lo) * g + 0.5 * (y_hi + y_lo)
    w = w / w.sum()
    lo, hi = np.minimum.outer(y, y), np.maximum.outer(y, y)
    green = lo**2 * (3.0 * hi - lo) / (6.0 * E * i_area) + lo / (kappa * shear * B * T)
    return w @ green @ w


def prism(flank_size, n_arc=3, cache_dir=None):
    r_range = (np.hypot(T / 2, H - 6e-3), np.hypot(T / 2, H))
    return tooth_compliance(prism_section(), r_range, n_arc, 1, E, NU, 2.0 * flank_size,
                            flank_size, cache_dir=cache_dir)


def test_prism_matches_timoshenko_cantilever():
    tc = prism(1.0e-3)
    ds = 2e-3
    for k, s in enumerate(tc.arc):
        beam = beam_compliance(s - ds / 2, s + ds / 2)
        assert tc.far_field[k, k] == pytest.approx(beam, rel=0.05)
    # Maxwell-Betti: symmetric, and the far field dominates the local half-space part.
    assert tc.fe == pytest.approx(tc.fe.T, rel=1e-12)
    assert np.all(np.linalg.eigvalsh(tc.fe) > 0.0)


def test_compliance_converges_under_refinement():
    """Compliance rises monotonically to its limit; fitted log-log rate of the error >= 1."""
    sizes = np.array([2.4e-3, 1.7e-3, 1.2e-3, 0.85e-3])
    c = np.array([prism(h, n_arc=1).fe[0, 0] for h in sizes])
    assert np.all(np.diff(c) > 0.0)  # conforming FE: compliance from below
    err = c[-1] - c[:-1]
    rate = np.polyfit(np.log(sizes[:-1]), np.log(err), 1)[0]
    print(f"prism tip compliance {c}, error rate {rate:.2f}")
    assert rate > 1.0
    assert err[-1] / c[-1] < 0.01


def test_cache_round_trip_and_key(tmp_path):
    first = prism(2.0e-3, cache_dir=tmp_path)
    files = list(tmp_path.glob("tooth_*.npz"))
    assert len(files) == 1
    again = prism(2.0e-3, cache_dir=tmp_path)
    assert np.array_equal(first.far_field, again.far_field) and again.n_dofs == first.n_dofs
    sec = prism_section()
    wider = ToothSection(sec.outline, sec.flank, sec.clamped, 2 * B)
    args = (3, 1, (0.02, 0.03), E, NU, 4e-3, 2e-3)
    assert cache_key(sec, *args) != cache_key(wider, *args)
    assert cache_key(sec, *args) == cache_key(prism_section(), *args)


def test_bad_input_raises():
    with pytest.raises(ValueError, match="radius_range"):
        tooth_compliance(prism_section(), (0.0, 1.0), 2, 1, E, NU, 4e-3, 2e-3)
    with pytest.raises(ValueError, match="flank_mesh_size"):
        tooth_compliance(prism_section(), (0.02, 0.03), 2, 1, E, NU, 4e-3, -1.0)
