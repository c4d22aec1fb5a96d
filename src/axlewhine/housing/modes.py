"""Housing FE model with rigid bearing couplings: assembly, normal modes, Craig-Bampton, the
response basis (modes to a cut-off plus residual flexibility) on the FE skin, output operators
(nodal displacements, skin normal displacement) and VTU export for ParaView.

Reduced coordinates q (see :mod:`axlewhine.housing.rigid_coupling`): the free FE DOFs outside
the seats, then 6 DOF (u_x, u_y, u_z, theta_x, theta_y, theta_z, fixed frame) per bearing-sleeve
centre, bearings 1-4 in order. The fixed interface (tube ends) is removed.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import meshio
import numpy as np
import scipy.sparse as sp

from axlewhine import io
from axlewhine.fem.craig_bampton import CraigBamptonModel, craig_bampton
from axlewhine.fem.eigen import Modes, modes_to_cutoff, spd_solver
from axlewhine.fem.elasticity import assemble_elasticity
from axlewhine.fem.tet_mesh import TetMesh
from axlewhine.housing.forced_response import ModalTransfer, modal_transfer
from axlewhine.housing.geometry import SEAT_NAMES
from axlewhine.housing.rigid_coupling import RigidCouplings, rigid_couplings
from axlewhine.housing.skin import boundary_triangles, fe_skin, surface_interpolation

#: Names of the 6 DOF of a sleeve centre (fixed frame).
DOF_NAMES = ("ux", "uy", "uz", "rx", "ry", "rz")
#: Labels of the 24 master DOFs, bearings 1-4 in order, in the order of the reduced coordinates.
MASTER_LABELS = tuple(f"bearing_{j + 1}_{d}" for j in range(len(SEAT_NAMES)) for d in DOF_NAMES)


@dataclass(frozen=True, eq=False)
class HousingModel:
    """Constrained, coupled housing FE model.

    Attributes
    ----------
    mesh : TetMesh
        The quadratic tetrahedral mesh with its groups [m].
    point_dofs : ndarray of int, shape (n_points, 3)
        Full FE DOFs of each mesh point.
    couplings : RigidCouplings
        Transformation u_full = T q (fixed interface removed, seats tied to the sleeve centres).
    K, M : scipy.sparse.csr_matrix
        Reduced stiffness (N/m, N m/rad) and mass (kg, kg m^2) in the coordinates q.
    """

    mesh: TetMesh
    point_dofs: np.ndarray
    couplings: RigidCouplings
    K: sp.csr_matrix
    M: sp.csr_matrix

    @property
    def master_dofs(self) -> np.ndarray:
        """Reduced-coordinate indices of the 6 DOF of each bearing-sleeve centre, (4, 6)."""
        return self.couplings.master_dofs

    def point_operator(self, points: np.ndarray) -> sp.csr_matrix:
        """Sparse map from q to the (x, y, z) displacements of mesh points, (3 n, n_q), rows
        ordered point by point."""
        return self.couplings.T[self.point_dofs[np.asarray(points)].ravel()]

    def point_displacements(self, q: np.ndarray) -> np.ndarray:
        """Displacements [m] of all mesh points for reduced coordinates q, shape (n_points, 3)
        (or (n_points, 3, k) for q of shape (n_q, k))."""
        u = self.couplings.T @ q
        return u[self.point_dofs]


def housing_model(
    mesh: TetMesh,
    youngs_modulus: float,
    poisson_ratio: float,
    density: float,
    sleeve_centres: np.ndarray,
) -> HousingModel:
    """Assemble the housing, fix its tube ends and tie each seat to its sleeve centre.

    Parameters
    ----------
    mesh : TetMesh
        Housing mesh with groups ``fixed`` and ``seat_1`` ... ``seat_4``.
    youngs_modulus : float
        Young's modulus [Pa].
    poisson_ratio : float
        Poisson ratio (-).
    density : float
        Density [kg/m^3].
    sleeve_centres : ndarray, shape (4, 3)
        Bearing-sleeve centres of bearings 1-4 [m].

    Returns
    -------
    HousingModel
    """
    for name in ("fixed",) + SEAT_NAMES:
        if name not in mesh.groups:
            raise ValueError(f"mesh.groups: expected a group {name!r}, got {sorted(mesh.groups)}")
    fe = assemble_elasticity(mesh.points, mesh.tetra10, youngs_modulus, poisson_ratio, density)
    fixed = fe.point_dofs[mesh.groups["fixed"]].ravel()
    rc = rigid_couplings(mesh.points, fe.point_dofs, [mesh.groups[s] for s in SEAT_NAMES],
                         sleeve_centres, fixed)
    return HousingModel(mesh=mesh, point_dofs=fe.point_dofs, couplings=rc, K=rc.reduce(fe.K),
                        M=rc.reduce(fe.M))


def housing_modes(model: HousingModel, cutoff_hz: float, solve=None) -> Modes:
    """Normal modes of the coupled housing (sleeve centres free) up to ``cutoff_hz`` [Hz], by
    the shift-invert Lanczos on ``solve`` (K^-1 [m/N], factorized here if None): the housing is
    held at its mounting, so K itself is positive definite and the shift is 0."""
    return modes_to_cutoff(model.K, model.M, cutoff_hz=cutoff_hz, shift_hz=0.0,
                           solve=solve or spd_solver(model.K))


def housing_craig_bampton(model: HousingModel, cutoff_hz: float) -> CraigBamptonModel:
    """Craig-Bampton model with the 4 x 6 sleeve-centre DOFs as boundary, fixed-interface modes
    to ``cutoff_hz`` [Hz]; reduced coordinates [bearing 1 (6), ..., bearing 4 (6), modes]."""
    return craig_bampton(model.M, model.K, model.master_dofs.ravel(), cutoff_hz=cutoff_hz)


@dataclass(frozen=True, eq=False)
class ResponseBasis:
    """Basis of the harmonic response to loads at the 24 sleeve DOFs.

    u(omega) = Phi q(omega) + R F(omega): the first ``n_modes`` mass-normalized modes (their
    modal coordinates q) and the residual flexibility R of the omitted modes for unit loads at
    the sleeve DOFs (static correction, coordinates the loads F themselves).

    Attributes
    ----------
    modes : Modes
        Mass-normalized modes to the response cut-off (shapes in the reduced coordinates).
    transfer : ModalTransfer
        The modes at the sleeve DOFs, the damping ratios and ``residual`` R, (n_q, 24)
        (m/N, rad/N; m/[N m], rad/[N m]).
    """

    modes: Modes
    transfer: ModalTransfer

    @property
    def n_modes(self) -> int:
        """Number of modes in the basis."""
        return int(self.modes.frequencies_hz.size)

    def scalars(self) -> dict[str, np.ndarray]:
        """``n_modes``, ``mode_frequencies_hz`` [Hz] and ``damping_ratio`` (-) as NPZ arrays."""
        return {"n_modes": np.array(self.n_modes),
                "mode_frequencies_hz": self.modes.frequencies_hz,
                "damping_ratio": np.array(float(self.transfer.damping_ratio[0]))}

    @property
    def vectors(self) -> np.ndarray:
        """The basis in the reduced coordinates q, (n_q, n_modes + 24): modes [kg^-1/2], then
        residual shapes [m/N, m/(N m)]."""
        return np.hstack([self.modes.shapes, self.transfer.residual])

    def at(self, operator: sp.spmatrix) -> np.ndarray:
        """A linear output of every basis vector, shape (n_out, n_modes + 24): modes, then
        residual shapes; ``operator`` maps the reduced coordinates to the outputs (n_out, n_q)."""
        return np.hstack([operator @ self.modes.shapes, operator @ self.transfer.residual])


def response_basis(model: HousingModel, cutoff_hz: float, damping_ratio: float) -> ResponseBasis:
    """Modes of the coupled housing to ``cutoff_hz`` plus the residual flexibility of the rest.

    Parameters
    ----------
    model : HousingModel
    cutoff_hz : float
        Highest mode kept [Hz]; above the highest excitation frequency with margin, the residual
        flexibility corrects the omitted modes' quasi-static share.
    damping_ratio : float
        Modal damping ratio of every mode (-), >= 0.

    Returns
    -------
    ResponseBasis
    """
    solve = spd_solver(model.K)  # one factorization for the modes and the residual shapes
    modes = housing_modes(model, cutoff_hz, solve)
    transfer = modal_transfer(modes, model.master_dofs.ravel(), damping_ratio, K=model.K,
                              solve=solve)
    return ResponseBasis(modes=modes, transfer=transfer)


def skin_basis_arrays(model: HousingModel, basis: ResponseBasis) -> dict[str, np.ndarray]:
    """The response basis of ``model`` on its FE outer skin (the BEM's input), as NPZ arrays:
    ``points`` (n_s, 3) [m] skin corner nodes; ``triangles`` (n_t, 3) closed, outward;
    ``shapes`` (n_b, n_s, 3) displacement per unit basis coordinate [m per modal coordinate
    (kg^-1/2), m/N or m/[N m] for the residual shapes]; and :meth:`ResponseBasis.scalars`.
    """
    nodes, skin = fe_skin(model.mesh.points, model.mesh.tetra10, model.mesh.groups["skin"])
    shapes = basis.at(model.point_operator(nodes))             # (3 n_s, n_b), point by point
    return {"points": skin.points, "triangles": skin.triangles,
            "shapes": shapes.reshape(len(nodes), 3, -1).transpose(2, 0, 1), **basis.scalars()}


def write_reduced_basis(path: str | Path, basis: ResponseBasis) -> None:
    """Write :attr:`ResponseBasis.vectors` (the reduced coordinates of the mesh's
    :func:`housing_model`) as an uncompressed float64 ``.npy``, atomically: ~310 MB on the
    carrier, read memory-mapped by :func:`read_reduced_basis`."""
    with io.atomic_path(path, suffix=".npy") as tmp:
        np.save(tmp, basis.vectors)


def read_reduced_basis(path: str | Path) -> np.ndarray:
    """The basis of :func:`write_reduced_basis`, memory-mapped read-only, (n_q, n_b)."""
    with io.reading(path):
        return np.load(path, mmap_mode="r")


def modal_input_arrays(model: HousingModel, basis: ResponseBasis) -> dict[str, np.ndarray]:
    """What a forced-response job of ``model`` needs without the FE model, as NPZ arrays:
    ``master_shapes`` (n_modes, 24) modes at the sleeve DOFs [kg^-1/2, rad kg^-1/2];
    ``master_residual`` (24, 24) residual flexibility there; ``nose_shapes`` (n_modes, 3) modes
    at the pinion nose [kg^-1/2]; ``nose_residual`` (3, 24) residual flexibility at the nose
    [m/N, m/[N m]]; ``nose_point`` (3,) [m]; ``master_labels`` (24,); and
    :meth:`ResponseBasis.scalars`.
    """
    nose = model.point_operator(model.mesh.groups["pinion_nose"][:1])
    masters = model.master_dofs.ravel()
    return {"master_shapes": basis.transfer.input_shapes.T,
            "master_residual": basis.transfer.residual[masters],
            "nose_shapes": (nose @ basis.modes.shapes).T,
            "nose_residual": nose @ basis.transfer.residual,
            "nose_point": model.mesh.points[model.mesh.groups["pinion_nose"][0]],
            "master_labels": np.array(MASTER_LABELS), **basis.scalars()}


def skin_normal_operator(model: HousingModel, target_points: np.ndarray,
                         target_normals: np.ndarray) -> sp.csr_matrix:
    """Sparse map from q to the normal displacement at points on the outer skin.

    The FE skin displacement is interpolated linearly (corner nodes of the FE skin triangles)
    to each target point and dotted with the target's outward normal; use the BEM vertices with
    vertex normals for P1 data, or triangle centroids with triangle normals for DP0.

    Parameters
    ----------
    model : HousingModel
    target_points : ndarray, shape (n, 3)
        Points on the skin [m].
    target_normals : ndarray, shape (n, 3)
        Unit outward normals there.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (n, n_q)
        Normal displacement [m] per unit q.
    """
    skin = model.mesh.groups["skin"]
    tris = boundary_triangles(model.mesh.tetra10, skin)
    P = surface_interpolation(model.mesh.points, tris, target_points)
    normals = np.asarray(target_normals, dtype=float)
    T = model.couplings.T
    return sum(sp.diags(normals[:, c]) @ P @ T[model.point_dofs[:, c]] for c in range(3)).tocsr()


def write_vtu(path: str | Path, mesh: TetMesh, point_fields: dict[str, np.ndarray]) -> None:
    """Write the housing mesh with point fields (e.g. mode shapes, operating deflection shapes
    as real and imaginary parts) to a VTU file for ParaView, atomically.

    Parameters
    ----------
    path : str or Path
        Output ``.vtu`` file.
    mesh : TetMesh
        Mesh [m].
    point_fields : dict of str to ndarray, each (n_points,) or (n_points, 3)
        Real fields at the mesh points.
    """
    path = Path(path)
    tmp = path.with_name(path.stem + ".tmp.vtu")
    out = meshio.Mesh(mesh.points, [("tetra10", mesh.tetra10)],
                      point_data={k: np.asarray(v, dtype=float) for k, v in point_fields.items()})
    out.write(tmp)
    tmp.replace(path)
