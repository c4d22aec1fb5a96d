"""The condensed mesh table: mesh point, line of action, k_m, eps0, e_L per roll angle.

One row per pinion roll angle over one mesh cycle and per tooth pair (pair = -1 for the
single-point condensation of all pairs). Every mesh model (pitch cone, unloaded TCA, LTCA)
writes this table, and the dynamics stage reads only this table, so the mesh model is a case
choice.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Mapping

import numpy as np

from .. import io
from ..frames import BodyMesh, mesh_vector
from .excitation import MeshExcitation, MultiPointMesh, harmonics_from_samples

if TYPE_CHECKING:
    import pandas as pd

#: Pair index of single-point rows.
SINGLE_POINT = -1


@dataclass(frozen=True)
class MeshTable:
    """Columns of the condensed mesh table (n rows).

    Attributes
    ----------
    roll_angle : ndarray (n,)
        Pinion roll angle [rad], over one mesh cycle 2 pi / N_p, endpoint excluded.
    pair : ndarray (n,) int
        Tooth pair label, -1 for single-point rows; for the multi-point rows, labels of
        consecutive teeth differ by 1 (pair p at roll angle phi is where pair 0 is at
        phi + 2 pi p / N_p).
    r_pinion, l_pinion, r_gear, l_gear : ndarray (n, 3)
        Mesh point [m] and unit line of action in the pinion and gear frames.
    k_m : ndarray (n,)
        Mesh stiffness [N/m] (NaN where the model has none).
    eps0 : ndarray (n,)
        Unloaded translational TE along the line of action [m].
    e_L : ndarray (n,)
        Loaded translational TE [m] (NaN where the model has none).
    """

    roll_angle: np.ndarray
    pair: np.ndarray
    r_pinion: np.ndarray
    l_pinion: np.ndarray
    r_gear: np.ndarray
    l_gear: np.ndarray
    k_m: np.ndarray
    eps0: np.ndarray
    e_L: np.ndarray

    def rows(self, pair: int = SINGLE_POINT) -> "MeshTable":
        """The rows of one pair (default the single-point condensation), sorted by roll angle."""
        sel = np.flatnonzero(self.pair == pair)
        if sel.size == 0:
            raise ValueError(f"mesh table has no rows for pair {pair} (pairs: {np.unique(self.pair)})")
        sel = sel[np.argsort(self.roll_angle[sel])]
        return MeshTable(*(getattr(self, f)[sel] for f in self.__dataclass_fields__))


def pitch_cone_table(body: BodyMesh, excitation: MeshExcitation, mesh_force: float,
                     n_samples: int = 64) -> MeshTable:
    """Mesh table of the pitch-cone model: a fixed mesh point, k_m and eps0 from harmonics.

    Parameters
    ----------
    body : BodyMesh
        Mean mesh point and line of action in both body frames.
    excitation : MeshExcitation
        Mesh stiffness and TE harmonics (the pitch cone gives neither; they come from config).
    mesh_force : float
        Mean mesh force [N], for the loaded TE e_L = eps0 + F / k_m (eq 2.10).
    n_samples : int
        Roll angles per mesh cycle.
    """
    theta = 2 * np.pi * np.arange(n_samples) / n_samples
    k = excitation.stiffness(theta)
    eps0 = excitation.te(theta)
    fixed = [np.repeat(np.asarray(v, float)[None], n_samples, axis=0)
             for v in (body.r_pinion, body.l_pinion, body.r_gear, body.l_gear)]
    return MeshTable(theta / excitation.pinion_teeth, np.full(n_samples, SINGLE_POINT), *fixed,
                     k, eps0, eps0 + mesh_force / k)


def excitation_from_table(table: MeshTable, pinion_teeth: int,
                          n_harmonics: int) -> tuple[np.ndarray, np.ndarray, MeshExcitation]:
    """Mean mesh vectors and the periodic excitation of the single-point rows.

    Parameters
    ----------
    table : MeshTable
    pinion_teeth : int
        N_p: mesh cycles per pinion revolution.
    n_harmonics : int
        Mesh harmonics kept for k_m, eps0 and e_L.

    Returns
    -------
    h_pinion, h_gear : ndarray (6,)
        Mesh vectors at the mean mesh point and line of action [-, m].
    excitation : MeshExcitation
    """
    t = table.rows()
    phase = t.roll_angle * pinion_teeth
    spacing = np.diff(np.concatenate([phase, [phase[0] + 2 * np.pi]]))
    if not np.allclose(spacing, spacing[0], rtol=1e-6):
        raise ValueError("mesh table roll angles must be equally spaced over one mesh cycle "
                         f"of 2 pi / {pinion_teeth} rad")
    if np.isnan(t.k_m).any():
        raise ValueError("mesh table has no mesh stiffness (k_m is NaN): an unloaded model "
                         "needs the stiffness from config or the loaded contact stage")

    def mean_unit(v):
        m = v.mean(axis=0)
        return m / np.linalg.norm(m)

    h_p = mesh_vector(t.r_pinion.mean(axis=0), mean_unit(t.l_pinion))
    h_g = mesh_vector(t.r_gear.mean(axis=0), mean_unit(t.l_gear))
    k_mean, k_h = harmonics_from_samples(t.k_m, n_harmonics)
    _, e_h = harmonics_from_samples(t.eps0, n_harmonics)
    _, loaded_h = harmonics_from_samples(t.e_L, n_harmonics)
    return h_p, h_g, MeshExcitation(pinion_teeth, k_mean, k_h / k_mean, e_h, loaded_h)


def multi_point_mesh(table: MeshTable, pinion_teeth: int) -> MultiPointMesh:
    """The multi-point mesh of the per-pair rows: one tooth's engagement over psi = phi + 2 pi p / N_p.

    The pairs' rows tile the tooth coordinate psi with the roll-angle spacing of the
    single-point rows. A pair without a row at a roll angle (left out of the loaded TCA as out
    of reach: none of its cells could close, which the LTCA checks) and the pairs next to the
    labels present carry no load. Where a pair carries no load (k_m = 0) its eps0 and mesh
    vectors are those of the nearest loaded sample, so that a pair's force ramps in with its
    stiffness rather than with a jump of its reference (the separation of an unloaded pair's
    closest cell has no meaning for the spring).

    Parameters
    ----------
    table : MeshTable
        A table with multi-point rows (pair >= 0), e.g. of the loaded TCA.
    pinion_teeth : int
        N_p.

    Returns
    -------
    MultiPointMesh
    """
    present = np.unique(table.pair[table.pair != SINGLE_POINT])
    if present.size == 0:
        raise ValueError("mesh table has no multi-point rows (pair >= 0): the multi-point mesh "
                         "needs the loaded-TCA table")
    roll = table.rows().roll_angle
    pairs = np.arange(present.min() - 1, present.max() + 2)
    n = roll.size
    k = np.zeros((pairs.size, n))
    eps0 = np.zeros((pairs.size, n))
    h_p, h_g = np.zeros((pairs.size, n, 6)), np.zeros((pairs.size, n, 6))
    for j, p in enumerate(pairs):
        if p not in present:
            continue
        r = table.rows(int(p))
        at = np.argmin(np.abs(r.roll_angle[:, None] - roll[None]), axis=1)
        if not np.allclose(roll[at], r.roll_angle, rtol=0, atol=1e-9 * np.ptp(roll)):
            raise ValueError(f"mesh table pair {p}: roll angles off the single-point rows' grid")
        k[j, at], eps0[j, at] = r.k_m, r.eps0
        h_p[j, at], h_g[j, at] = mesh_vector(r.r_pinion, r.l_pinion), mesh_vector(r.r_gear, r.l_gear)
    psi = (roll[None] + 2.0 * np.pi * pairs[:, None] / pinion_teeth).ravel()
    step = np.diff(psi)
    if not np.allclose(step, step[0], rtol=1e-6):
        raise ValueError("mesh table roll angles do not tile one tooth's engagement: expected "
                         "equally spaced roll angles over one mesh cycle")
    k, eps0, h_p, h_g = k.ravel(), eps0.ravel(), h_p.reshape(-1, 6), h_g.reshape(-1, 6)
    if np.isnan(k).any() or not (k > 0.0).any():
        raise ValueError("mesh table: no tooth pair with a mesh stiffness > 0")
    idx = np.flatnonzero(k > 0.0)
    near = idx[np.argmin(np.abs(np.arange(psi.size)[:, None] - idx[None]), axis=1)]
    return MultiPointMesh(pinion_teeth, pairs, float(roll[0]), psi, h_p[near], h_g[near], k,
                          eps0[near])


#: Column prefixes of the body vectors in the mesh-table CSV.
VECTOR_COLUMNS = {"r_pinion": "Rp", "l_pinion": "Lp", "r_gear": "Rg", "l_gear": "Lg"}


def mesh_table_columns(table: MeshTable) -> dict[str, np.ndarray]:
    """The mesh table's columns by their documented names."""
    cols = {"roll_angle": table.roll_angle, "pair": table.pair}
    for field, prefix in VECTOR_COLUMNS.items():
        v = getattr(table, field)
        for i, axis in enumerate("xyz"):
            cols[f"{prefix}_{axis}"] = v[:, i]
    cols.update(k_m=table.k_m, eps0=table.eps0, e_L=table.e_L)
    return cols


def mesh_table_frame(table: MeshTable) -> pd.DataFrame:
    """The mesh table as a DataFrame with the documented column names."""
    import pandas as pd

    return pd.DataFrame(mesh_table_columns(table))


def mesh_table_from_frame(frame: pd.DataFrame | Mapping[str, np.ndarray]) -> MeshTable:
    """Mesh table from a DataFrame or its columns by name; a missing column is an error naming it."""
    need = ["roll_angle", "pair", "k_m", "eps0", "e_L"] + [
        f"{p}_{a}" for p in VECTOR_COLUMNS.values() for a in "xyz"]
    missing = [c for c in need if c not in frame]
    if missing:
        raise ValueError(f"mesh table lacks columns {missing}")
    col = {c: np.asarray(frame[c], dtype=float) for c in need}
    vec = {f: np.column_stack([col[f"{p}_{a}"] for a in "xyz"]) for f, p in VECTOR_COLUMNS.items()}
    return MeshTable(col["roll_angle"], col["pair"].astype(int), **vec, k_m=col["k_m"],
                     eps0=col["eps0"], e_L=col["e_L"])


def write_mesh_table(path: str | Path, table: MeshTable) -> None:
    """Write the condensed mesh table as CSV."""
    io.write_csv(path, mesh_table_columns(table))


def read_mesh_table(path: str | Path) -> MeshTable:
    """Read the condensed mesh table CSV; an unreadable one raises io.UnreadableFileError."""
    with io.reading(path):
        return mesh_table_from_frame(io.read_columns(path))
