"""Curved-ring-on-seat compliance against an independent plane-stress finite-element model.

The flexible-ring model (axlewhine.bearings.flexible_ring) is checked against scikit-fem
(Gustafsson & McBain, J. Open Source Softw. 5(52) 2369, 2020): linear P1 plane-stress elasticity
of the pinion-head cup of Table 4.2 (raceway radius 45.18 mm, outside radius 55 mm, steel)
bonded into a cast-iron housing annulus (E = 1.1e11 Pa, nu = 0.28) whose outer edge, 8 cup radii
out, is clamped. Roller loads are applied as short radial line loads on the raceway; the ring
deflection is read at mid-thickness under every roller. Tolerance 30 %: the Winkler seat is local
while the housing continuum spreads the load, and the clamped outer edge stiffens the n = 1 shift.
"""

from pathlib import Path

import numpy as np
import pytest
import scipy.sparse.linalg as spla
import yaml
from skfem import Basis, BilinearForm, ElementTriP1, ElementVector, MeshTri, asm
from skfem.helpers import ddot, sym_grad, trace

from axlewhine.bearings.flexible_ring import ring_influence_matrix
from axlewhine.case.bearings import tapered_roller_bearing

CONFIG = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())
HEAD = tapered_roller_bearing(CONFIG["bearings"]["pinion_head"], 2.08e11, 0.3, 0.0, 1)
E, NU, EH, NUH = 2.08e11, 0.3, 1.1e11, 0.28
Z = HEAD.rollers
PER_PITCH, RING_LAYERS = 32, 8


def _plane_stress(e, nu):
    return e * nu / (1 - nu**2), e / (2 * (1 + nu))


def _fe_ring_deflection(load_sets):
    ri, ro = HEAD.cup_raceway_radius, 0.5 * HEAD.outer_raceway_diameter
    nt = Z * PER_PITCH
    r = np.concatenate([np.linspace(ri, ro, RING_LAYERS + 1),
                        ro * np.geomspace(1.0, 8.0, 33)[1:]])
    th = 2 * np.pi * np.arange(nt) / nt
    rr, tt = np.meshgrid(r, th, indexing="ij")
    node = np.arange(r.size * nt).reshape(r.size, nt)
    a, b = node[:-1], np.roll(node[:-1], -1, axis=1)
    c, d = node[1:], np.roll(node[1:], -1, axis=1)
    tri = np.concatenate([np.stack([a, b, d]).reshape(3, -1), np.stack([a, d, c]).reshape(3, -1)],
                         axis=1)
    in_ring = np.tile(np.repeat(np.arange(r.size - 1) < RING_LAYERS, nt), 2)
    mesh = MeshTri(np.vstack([(rr * np.cos(tt)).ravel(), (rr * np.sin(tt)).ravel()]), tri)
    basis = Basis(mesh, ElementVector(ElementTriP1()))
    lam_r, mu_r = _plane_stress(E, NU)
    lam_h, mu_h = _plane_stress(EH, NUH)
    nq = basis.X.shape[-1]
    lam = np.where(in_ring, lam_r, lam_h)[:, None] * np.ones((1, nq))
    mu = np.where(in_ring, mu_r, mu_h)[:, None] * np.ones((1, nq))

    @BilinearForm
    def elasticity(u, v, w):
        eps, eps_v = sym_grad(u), sym_grad(v)
        return 2 * w["mu"] * ddot(eps, eps_v) + w["lam"] * trace(eps) * trace(eps_v)

    k = asm(elasticity, basis, lam=lam, mu=mu).tocsc()
    dofs = basis.nodal_dofs
    fixed = np.concatenate([dofs[0, node[-1]], dofs[1, node[-1]]])
    free = np.setdiff1d(np.arange(k.shape[0]), fixed)
    lu = spla.splu(k[free][:, free].tocsc())
    out = []
    for loads in load_sets:
        f = np.zeros(k.shape[0])
        for j, q in enumerate(loads):           # each roller: a 3-node radial line load
            for dj, share in ((-1, 0.25), (0, 0.5), (1, 0.25)):
                n = node[0, (j * PER_PITCH + dj) % nt]
                f[dofs[0, n]] += q * share * np.cos(th[(j * PER_PITCH + dj) % nt])
                f[dofs[1, n]] += q * share * np.sin(th[(j * PER_PITCH + dj) % nt])
        u = np.zeros(k.shape[0])
        u[free] = lu.solve(f[free])
        mid = node[RING_LAYERS // 2, ::PER_PITCH]
        out.append(u[dofs[0, mid]] * np.cos(th[::PER_PITCH]) + u[dofs[1, mid]] * np.sin(th[::PER_PITCH]))
    return out


def test_ring_compliance_matches_plane_stress_fe():
    psi = 2 * np.pi * np.arange(Z) / Z
    single = np.eye(Z)[0]
    cases = {"single roller": single, "uniform": np.ones(Z),
             "cosine zone": np.maximum(np.cos(psi), 0.0)}
    fe = dict(zip(cases, _fe_ring_deflection(list(cases.values()))))
    h = HEAD.cup_thickness
    c = ring_influence_matrix(HEAD.cup_raceway_radius + 0.5 * h, Z, h, 1.0, E,
                              EH / (0.5 * HEAD.outer_raceway_diameter * (1 + NUH)))
    for name, loads in cases.items():
        ratio = (c @ loads)[0] / fe[name][0]
        assert ratio == pytest.approx(1.0, abs=0.3), name
    # the neighbours' share: the loaded roller's neighbour deflects by a third to a half as much
    assert 0.2 < (c @ single)[1] / (c @ single)[0] < 0.6
    assert 0.2 < fe["single roller"][1] / fe["single roller"][0] < 0.6
