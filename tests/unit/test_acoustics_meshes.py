"""Closed-surface checks, gmsh sphere meshes and the frequency-adaptive element size."""

import numpy as np
import pytest

from axlewhine.acoustics.meshes import (
    check_closed_surface,
    element_size_for_frequency,
    frequency_bands,
    remesh_surface,
    sphere_mesh,
)

TETRA_V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
TETRA_T = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def test_tetrahedron_volume_and_orientation_errors():
    assert check_closed_surface(TETRA_V, TETRA_T) == pytest.approx(1.0 / 6.0)
    with pytest.raises(ValueError, match="inward"):
        check_closed_surface(TETRA_V, TETRA_T[:, ::-1])
    with pytest.raises(ValueError, match="not closed"):
        check_closed_surface(TETRA_V, TETRA_T[:3])
    flipped = TETRA_T.copy()
    flipped[0] = flipped[0, ::-1]
    with pytest.raises(ValueError, match="orientation"):
        check_closed_surface(TETRA_V, flipped)
    with pytest.raises(ValueError, match="not used"):
        check_closed_surface(np.vstack([TETRA_V, [5.0, 5.0, 5.0]]), TETRA_T)


def test_sphere_mesh_volume_converges_as_h_squared():
    sizes = np.array([0.4, 0.2, 0.1])
    errors = []
    for h in sizes:
        v, t = sphere_mesh(1.0, h)
        np.testing.assert_allclose(np.linalg.norm(v, axis=1), 1.0, rtol=1e-9)
        errors.append(1.0 - check_closed_surface(v, t) / (4.0 * np.pi / 3.0))
    slope = np.polyfit(np.log(sizes), np.log(errors), 1)[0]
    assert 1.7 < slope < 2.3


def test_remeshed_surface_is_closed_and_keeps_the_volume():
    v, t = sphere_mesh(1.0, 0.1)
    v2, t2 = remesh_surface(v, t, 0.3)
    assert len(v2) < len(v) / 4
    assert check_closed_surface(v2, t2) == pytest.approx(check_closed_surface(v, t), rel=0.05)


def test_element_size_rule_and_bands():
    assert element_size_for_frequency(1000.0, 343.0, 6.0, 1.0) == pytest.approx(343.0 / 6000.0)
    assert element_size_for_frequency(10.0, 343.0, 6.0, 0.05) == 0.05
    with pytest.raises(ValueError, match="elements_per_wavelength"):
        element_size_for_frequency(1000.0, 343.0, 4.0, 1.0)
    f = np.arange(20.0, 2001.0, 20.0)
    bands = frequency_bands(f, 343.0, 6.0, 0.08, 1.25)
    covered = np.sort(np.concatenate([idx for _, idx in bands]))
    np.testing.assert_array_equal(covered, np.arange(f.size))
    f_cap = 343.0 / (6.0 * 0.08)
    assert bands[0][0] == 0.08 and f[bands[0][1]].max() <= f_cap
    for size, idx in bands:
        needed = np.array([element_size_for_frequency(x, 343.0, 6.0, 0.08) for x in f[idx]])
        # every frequency resolved; no band spans more than the ratio above the cap
        assert np.all(size <= needed * (1 + 1e-12))
        if size < 0.08:
            assert f[idx].max() / f[idx].min() < 1.25
    assert [b[0] for b in bands] == sorted((b[0] for b in bands), reverse=True)
    with pytest.raises(ValueError, match="ratio"):
        frequency_bands(f, 343.0, 6.0, 0.08, 1.0)
