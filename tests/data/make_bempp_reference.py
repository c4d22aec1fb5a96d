"""Regenerate tests/data/bempp_reference.npz: bempp-cl's own dense Helmholtz operators on a
small sphere mesh, the independent reference of tests/unit/test_acoustics_assembly.py.

Stored rather than recomputed in the test because bempp-cl's numba kernels cannot be cached on
disk: every process pays ~90 s of JIT compilation for the four operators (more on a loaded
machine). Run: .venv/bin/python tests/data/make_bempp_reference.py
"""

from pathlib import Path

import bempp_cl
import bempp_cl.api as bempp
import numpy as np
from bempp_cl.api.operators.boundary import helmholtz

from axlewhine.acoustics.meshes import sphere_mesh

WAVENUMBER = 12.0  # rad/m


def main() -> None:
    """Assemble V, K, K', W with bempp-cl (numba backend) and write them with the mesh."""
    v, t = sphere_mesh(0.1, 0.045, centre=(0.01, 0.0, -0.02))
    grid = bempp.Grid(v.T.copy(), t.T.astype(np.uint32).copy())
    p1 = bempp.function_space(grid, "P", 1)
    assert np.array_equal(p1.local2global, t)  # P1 DOF i = vertex i
    ops = {name: bempp.as_matrix(op(p1, p1, p1, WAVENUMBER).weak_form()) for name, op in (
        ("single", helmholtz.single_layer), ("double", helmholtz.double_layer),
        ("adjoint_double", helmholtz.adjoint_double_layer), ("hypersingular", helmholtz.hypersingular))}
    np.savez_compressed(
        Path(__file__).with_name("bempp_reference.npz"), vertices=v, triangles=t, wavenumber=WAVENUMBER,
        edge_adjacency=grid.edge_adjacency, vertex_adjacency=grid.vertex_adjacency,
        version=np.array(bempp_cl.__version__ if hasattr(bempp_cl, "__version__") else "0.4.2"), **ops,
    )


if __name__ == "__main__":
    main()
