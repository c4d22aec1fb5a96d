"""Mesh convergence of the solid-sector compliance with a measured rate (issue 16: >= 3 levels).

A sector of five prism teeth through the same builder and influence coefficients as the hypoid
members (:mod:`axlewhine.gears.solid_sector`, :func:`axlewhine.gears.solid_compliance.
sector_load_cases`): the loaded flank is a radial plane of a pitch cylinder of radius 10 m (a
near-rectangular rack tooth, 6 mm active depth, half the 12 mm pitch thick, 4 mm face), so the
geometry is exact at every level (the gmsh sector's arcs about the axis are exact). Level r
refines every direction by r: r cells along the face, 2 r along the profile, 2 r
across a tooth and a space, r fillet and r rim layers; the two load patches (root and tip half
of the flank, full face) end on element faces at every level, so the load is the same.

Criteria (set before the first run): the work-conjugate compliance f^T K^-1 f of each patch, an
energy, rises with refinement (a displacement FE approaches it from below), and its observed
order from levels 1, 2, 3 lies in [1.0, 3.0]: smooth P2 would give h^4 in energy, but the
re-entrant corners where the fillets meet the root land and the patches' traction jumps limit
it to h^(2 lambda) .. h^2 (Williams' corner exponent lambda ~ 0.55 .. 1).
"""

import numpy as np
import pytest
from scipy.optimize import brentq

from axlewhine.fem.elasticity import solve_static
from axlewhine.gears.blank import Cone
from axlewhine.gears.flank_grid import FlankGrid
from axlewhine.gears.pinion_flank import E_Y
from axlewhine.gears.solid_compliance import sector_load_cases
from axlewhine.gears.solid_sector import SectorLayout, cone_points

E, NU = 2.06e11, 0.3
RADIUS, PITCH, DEPTH, FACE = 10.0, 12e-3, 6e-3, 4e-3
TEETH = int(round(2.0 * np.pi * RADIUS / PITCH))
# the axis 10 m off the origin along -x, tooth 0 (angle 0: +x) at the origin: the curved
# elements' inverse map (scikit-fem's Newton iteration to an absolute 1e-12) needs coordinates
# of the order of the sector, not of its 10 m radius
CONE = Cone(apex=np.array([-RADIUS, 0.0, 0.0]), axis=E_Y, angle=0.0, mean_cone_distance=0.0,
            apex_radius=RADIUS)


def prism_flank(stations: int, profile: int) -> FlankGrid:
    """Radial-plane loaded flank of tooth 0 (angle 0, the tooth at positive angles)."""
    length = np.linspace(-FACE / 2, FACE / 2, stations)
    height = np.linspace(-DEPTH / 2, DEPTH / 2, profile)
    cd, ht = np.meshgrid(length, height, indexing="ij")
    points = cone_points(CONE, cd, ht, np.zeros_like(cd))
    # out of the tooth: towards smaller angles (-e_theta)
    d = points - CONE.apex
    radial = d - (d @ E_Y)[..., None] * E_Y
    normals = -np.cross(E_Y, radial / np.linalg.norm(radial, axis=-1, keepdims=True))
    return FlankGrid(points=points, normals=normals, cone_distance=cd, height=ht,
                     params=np.stack([ht, cd], axis=-1), member="pinion", side="convex")


def level_compliance(r: int) -> np.ndarray:
    """Patch compliances of the centre tooth at refinement level r [m/N]."""
    layout = SectorLayout(across=2 * r, gap=2 * r, fillet=r, rim=r, rim_depth=6e-3,
                          root_depth=1.5e-3, thickness=0.5)
    case = sector_load_cases(prism_flank(r + 1, 2 * r + 1), CONE, TEETH, E_Y, layout, 2, 1, E, NU)
    f = case.loads[:, 2 * 2:3 * 2]                       # the centre tooth (offset 0)
    return np.diag(f.T @ solve_static(case.model.K, f, case.fixed))


def observed_order(c: np.ndarray) -> float:
    """p of C(h) = C0 + a h^p from levels h = 1, 1/2, 1/3."""
    ratio = (c[0] - c[1]) / (c[1] - c[2])
    return brentq(lambda p: (1 - 2.0**-p) / (2.0**-p - 3.0**-p) - ratio, 1e-6, 12.0)


@pytest.fixture(scope="module")
def levels():
    return np.array([level_compliance(r) for r in (1, 2, 3)])


def test_compliance_rises_with_refinement_at_the_expected_order(levels):
    assert np.all(np.diff(levels, axis=0) > 0.0)
    for patch in range(levels.shape[1]):
        p = observed_order(levels[:, patch])
        print(f"patch {patch}: C = {levels[:, patch]} m/N, observed order {p:.2f}")
        assert 1.0 <= p <= 3.0
