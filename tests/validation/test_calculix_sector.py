"""Solid-sector influence coefficients against an independent FE program: CalculiX (ccx) with
C3D10 elements on the same sector mesh (the gmsh mesh, curved quadratic tetrahedra, which C3D10
maps isoparametrically; gear of set A, coarse layout, teeth between its generated convex and
concave flanks, the rim and the web down to the back face), mounting clamped (its every node),
the cut faces tied cyclically (as in production: u = R u' between each node of the second cut
face and its first-face image, three *EQUATION lines per node, the dependent DOF first).

Five unit normal loads, each spread over one flank patch (the nodal forces of the project's
patch loads, applied as *CLOAD), at five flank points (three teeth, root to tip, toe to heel);
the work-conjugate displacement f_k . u at all five patches from ccx against the project's
assembly and its cyclic reduction (:func:`axlewhine.gears.solid_compliance.cyclic_map`). Reference: G. Dhondt,
CalculiX CrunchiX User's Manual, *STATIC step, C3D10. Tolerance: 2 % (the issue's criterion).
"""

import dataclasses
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.gears.gear_flank import gear_flank_grid
from axlewhine.gears.solid_compliance import MOUNT_NORMAL, sector_displacements, sector_load_cases
from axlewhine.gears.solid_sector import SectorLayout, mount_offset, tooth_boundaries

CCX = shutil.which("ccx")
pytestmark = pytest.mark.skipif(
    CCX is None, reason="CalculiX 'ccx' not on PATH (apt-get install calculix-ccx)")

E, NU = 2.06e11, 0.3
CFG = yaml.safe_load((Path(__file__).resolve().parents[2] / "config/config.yaml").read_text())
N_ARC, N_FACE = 3, 4
#: (sector tooth slot, profile patch, face patch) of the five load points
POINTS = [(2, 1, 1), (2, 0, 0), (2, 2, 3), (1, 1, 2), (3, 2, 1)]


def write_inp(path, case, columns):
    """Nodes, C3D10 elements, clamped mounting and one *STATIC step per load column."""
    mesh = case.mesh
    owner = np.full(case.model.n_dofs, -1)
    for p, dofs in enumerate(case.model.point_dofs):
        owner[dofs] = p
    lines = ["*NODE"]
    lines += [f"{i + 1}, {x:.12e}, {y:.12e}, {z:.12e}" for i, (x, y, z) in enumerate(mesh.points)]
    lines.append("*ELEMENT, TYPE=C3D10, ELSET=EALL")
    lines += [f"{e + 1}, " + ", ".join(str(n + 1) for n in nodes)
              for e, nodes in enumerate(mesh.tetra10)]
    fixed = np.unique(mesh.mount) + 1
    lines.append("*NSET, NSET=FIXED")
    lines += [", ".join(map(str, fixed[i:i + 12])) for i in range(0, fixed.size, 12)]
    lines += ["*NSET, NSET=NALL, GENERATE", f"1, {len(mesh.points)}, 1",
              "*MATERIAL, NAME=STEEL", "*ELASTIC", f"{E}, {NU}",
              "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL", "*BOUNDARY", "FIXED, 1, 3"]
    held = np.isin(mesh.cuts[:, 1], mesh.mount)
    if np.any(~held):
        lines.append("*EQUATION")
    for first, second in mesh.cuts[~held] + 1:
        for i in range(3):
            terms = [(second, i + 1, 1.0)] + [(first, j + 1, -case.turn[i, j]) for j in range(3)
                                               if abs(case.turn[i, j]) > 1e-14]
            # (ccx reads a real from at most 20 characters)
            lines += [str(len(terms)), ", ".join(f"{n}, {d}, {c:.12e}" for n, d, c in terms)]
    for j in columns:
        load = case.loads[:, j].copy()
        lines += ["*STEP", "*STATIC", "*CLOAD, OP=NEW"]
        # round-off entries (and any on the clamped DOFs, which carry no work) are left out
        load[case.fixed] = 0.0
        for d in np.flatnonzero(np.abs(load) > 1e-12 * np.abs(load).max()):
            lines.append(f"{owner[d] + 1}, {d % 3 + 1}, {load[d]:.12e}")
        lines += ["*NODE PRINT, NSET=NALL", "U", "*END STEP"]
    path.write_text("\n".join(lines) + "\n")


def read_displacements(text, n_points):
    """Nodal displacements of every step in the .dat file, (steps, n_points, 3)."""
    blocks = text.split("displacements (vx,vy,vz)")[1:]
    out = []
    for block in blocks:
        rows = re.findall(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$", block, re.M)
        u = np.zeros((n_points, 3))
        for r in rows[:n_points]:
            u[int(r[0]) - 1] = [float(v.replace("D", "E")) for v in r[1:]]
        out.append(u)
    return np.array(out)


@pytest.mark.slow
def test_sector_compliance_matches_calculix(tmp_path):
    blank = hypoid_blank(CFG["gear_sets"]["A"])
    mn = blank.mean_normal_module
    layout = SectorLayout(across=2, gap=2, fillet=1, rim=2, rim_depth=2.5 * mn,
                          root_depth=0.25 * mn, thickness=0.4, web=2, cyclic=True)
    grid = gear_flank_grid(blank, "convex", 7, 4)
    opposite = gear_flank_grid(blank, "concave", 7, 4)
    cone = blank.gear_cone()
    height = tooth_boundaries(grid, cone, blank.gear_teeth, layout, opposite)[0]
    layout = dataclasses.replace(layout, mount_normal=MOUNT_NORMAL[1], mount_offset=mount_offset(
        cone, grid.cone_distance[:, 0], height[:, 0] - layout.rim_depth, MOUNT_NORMAL[1],
        1.5 * mn))
    case = sector_load_cases(grid, cone, blank.gear_teeth, -blank.gear_axis, layout, N_ARC,
                             N_FACE, E, NU, opposite)
    n_p = N_ARC * N_FACE
    columns = [t * n_p + i * N_FACE + j for t, i, j in POINTS]
    write_inp(tmp_path / "sector.inp", case, columns)
    run = subprocess.run([CCX, "-i", "sector"], cwd=tmp_path, capture_output=True, text=True,
                         timeout=900, env={"OMP_NUM_THREADS": "2", "PATH": "/usr/bin:/bin"})
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    disp = read_displacements((tmp_path / "sector.dat").read_text(), len(case.mesh.points))
    assert disp.shape[0] == len(columns)
    u_ccx = np.zeros((case.model.n_dofs, len(columns)))
    for s in range(len(columns)):
        for c in range(3):
            u_ccx[case.model.point_dofs[:, c], s] = disp[s][:, c]
    f = case.loads[:, columns]
    c_ccx = f.T @ u_ccx
    c_own = f.T @ sector_displacements(dataclasses.replace(case, loads=f), True)
    print("diagonal compliance own [m/N]", np.diag(c_own))
    print("relative difference diagonal", np.diag(c_ccx) / np.diag(c_own) - 1.0)
    np.testing.assert_allclose(np.diag(c_ccx), np.diag(c_own), rtol=0.02)
    np.testing.assert_allclose(c_ccx, c_own, rtol=0.02, atol=0.02 * np.abs(np.diag(c_own)).max())
