"""Housing modes against an independent FE program: CalculiX (ccx, Debian package calculix-ccx)
on the same gmsh mesh (10-node tetrahedra C3D10, same material, fixed interface fixed): the
round-one bowl and nose on its tube ends, and the default differential carrier of
config/config.yaml on its tube-flange faces.

Reference: G. Dhondt, CalculiX CrunchiX User's Manual (version 2.x), *FREQUENCY step; element
C3D10. Tolerance: first 10 natural frequencies within 1 % (bowl, issue 13) and 0.5 % (carrier,
issue 19).
"""

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from axlewhine.case.housing import housing_geometry
from axlewhine.case.loading import load_yaml
from axlewhine.fem.eigen import modes_to_cutoff
from axlewhine.fem.elasticity import assemble_elasticity, eliminate_dofs
from axlewhine.housing.geometry import HousingGeometry, mesh_housing

CCX = shutil.which("ccx")
pytestmark = pytest.mark.skipif(
    CCX is None, reason="CalculiX 'ccx' not on PATH (apt-get install calculix-ccx)")

E, NU, RHO = 1.1e11, 0.28, 7200.0
N_MODES = 10

GEOMETRY = HousingGeometry(
    offset=0.0318, bowl_inner_radius=0.20, bowl_length=0.22, bowl_centre_x=0.015,
    wall_thickness=0.009, nose_outer_radius=0.065, nose_length=0.20, tube_outer_radius=0.045,
    tube_length=0.15, pinion_bearing_y=(0.235, 0.335), pinion_seat_radius=(0.055, 0.040),
    pinion_seat_width=(0.022, 0.0182), gear_bearing_x=(-0.095, 0.125), gear_seat_radius=0.0725,
    gear_seat_width=0.0263)


def write_inp(path, mesh):
    """CalculiX input: nodes, C3D10 elements (node order = VTK order), fixed set, *FREQUENCY."""
    lines = ["*NODE"]
    lines += [f"{i + 1}, {x:.12e}, {y:.12e}, {z:.12e}" for i, (x, y, z) in enumerate(mesh.points)]
    lines.append("*ELEMENT, TYPE=C3D10, ELSET=EALL")
    lines += [f"{e + 1}, " + ", ".join(str(n + 1) for n in nodes)
              for e, nodes in enumerate(mesh.tetra10)]
    fixed = mesh.groups["fixed"] + 1
    lines.append("*NSET, NSET=FIXED")
    lines += [", ".join(map(str, fixed[i:i + 12])) for i in range(0, fixed.size, 12)]
    lines += ["*MATERIAL, NAME=IRON", "*ELASTIC", f"{E}, {NU}", "*DENSITY", f"{RHO}",
              "*SOLID SECTION, ELSET=EALL, MATERIAL=IRON", "*STEP", "*FREQUENCY",
              f"{N_MODES}", "*BOUNDARY", "FIXED, 1, 3", "*END STEP"]
    path.write_text("\n".join(lines) + "\n")


def read_frequencies(dat_text):
    """Cycles/time column of the eigenvalue table in the .dat file."""
    block = dat_text.split("E I G E N V A L U E   O U T P U T")[1]
    rows = re.findall(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$", block, re.M)
    return np.array([float(r[3]) for r in rows[:N_MODES]])


def modes_both(tmp_path, mesh):
    """First N_MODES frequencies [Hz] of the mesh by CalculiX and by the project's FE."""
    write_inp(tmp_path / "housing.inp", mesh)
    run = subprocess.run([CCX, "-i", "housing"], cwd=tmp_path, capture_output=True, text=True,
                         timeout=600, env={"OMP_NUM_THREADS": "2", "PATH": "/usr/bin:/bin"})
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    f_ccx = read_frequencies((tmp_path / "housing.dat").read_text())
    assert f_ccx.size == N_MODES

    model = assemble_elasticity(mesh.points, mesh.tetra10, E, NU, RHO)
    fixed = model.point_dofs[mesh.groups["fixed"]].ravel()
    (K, M), _ = eliminate_dofs((model.K, model.M), fixed)
    return modes_to_cutoff(K, M, n_modes=N_MODES).frequencies_hz, f_ccx


@pytest.mark.slow
def test_first_ten_housing_modes_match_calculix(tmp_path):
    f, f_ccx = modes_both(tmp_path, mesh_housing(GEOMETRY, 0.04, elements_per_circle=8))
    # acceptance 1 %; measured agreement is 3e-5 (ccx integrates the C3D10 mass with 4 points)
    np.testing.assert_allclose(f, f_ccx, rtol=1e-3)


@pytest.mark.slow
def test_first_ten_carrier_modes_match_calculix(tmp_path):
    """The default carrier (config/config.yaml) at a coarse 0.04 m mesh: same modes within 0.5 %."""
    g = housing_geometry(load_yaml(Path(__file__).resolve().parents[2] / "config" / "config.yaml"))
    f, f_ccx = modes_both(tmp_path, mesh_housing(g, 0.04, elements_per_circle=8))
    np.testing.assert_allclose(f, f_ccx, rtol=5e-3)
    print("carrier first 10 [Hz]:", f.round(2), "ccx:", f_ccx.round(2),
          "max rel diff:", np.abs(f / f_ccx - 1).max())
