"""3-D flank grids as VTU (ParaView) quad surfaces, through meshio.

Points are written in the fixed frame with both bodies at rest (roll angle zero), so the pinion
and gear flanks of a pair open together in their assembled position.
"""

from __future__ import annotations

from pathlib import Path

import meshio
import numpy as np

from axlewhine import io
from axlewhine.gears.flank_grid import FlankGrid


def flank_mesh(grid: FlankGrid, fields: dict[str, np.ndarray] | None = None) -> meshio.Mesh:
    """Quad surface of a flank grid with normals, blank coordinates and extra point fields.

    Parameters
    ----------
    grid : FlankGrid
        Flank grid (n_l x n_h points).
    fields : dict of str to ndarray, optional
        Extra point fields of shape (n_l, n_h) or (n_l, n_h, 3) (e.g. separation [m]).
    """
    n_l, n_h = grid.cone_distance.shape
    idx = np.arange(n_l * n_h).reshape(n_l, n_h)
    quads = np.stack([idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]], -1).reshape(-1, 4)
    data = {"normal": grid.normals.reshape(-1, 3), "cone_distance": grid.cone_distance.ravel(),
            "height": grid.height.ravel()}
    for name, value in (fields or {}).items():
        value = np.asarray(value, float)
        if value.shape[:2] != (n_l, n_h):
            raise ValueError(f"field {name!r} has shape {value.shape}: expected ({n_l}, {n_h}, ...)")
        data[name] = value.reshape(n_l * n_h, -1).squeeze()
    return meshio.Mesh(grid.points.reshape(-1, 3), [("quad", quads)], point_data=data)


def write_flank_vtu(path: str | Path, grid: FlankGrid,
                    fields: dict[str, np.ndarray] | None = None) -> None:
    """Write a flank grid as a VTU file, atomically (see ``flank_mesh``)."""
    with io.atomic_path(path, ".vtu") as tmp:
        meshio.write(tmp, flank_mesh(grid, fields), file_format="vtu")


def write_point_vtu(path: str | Path, points: np.ndarray, fields: dict[str, np.ndarray]) -> None:
    """Write points (N, 3) [m] as VTU vertices with point fields of shape (N,), atomically."""
    cells = [("vertex", np.arange(len(points))[:, None])]
    with io.atomic_path(path, ".vtu") as tmp:
        meshio.write(tmp, meshio.Mesh(points, cells, point_data={
            k: np.asarray(v, float) for k, v in fields.items()}), file_format="vtu")
