"""Unloaded-TCA mesh model: mesh point and line of action vs roll angle in both body frames.

One single-point row per pinion roll angle in the condensed mesh table the dynamics stage reads
(``MeshTable``; ``pair = -1``, the contacting tooth pair is in ``TcaResult.pair``). The
translational unloaded TE along L is ``eps0 = -lambda_g * dphi2`` with the gear arm
``lambda_g = L . (u x (R - G0))``: a lagging gear (dphi2 < 0, ease-off) means the pinion must
advance by eps0 > 0 along L before the flanks touch (delta_d = eps0 at zero force, eq 5.13).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from axlewhine.frames import to_body_frames
from axlewhine.gears.mesh_table import SINGLE_POINT, MeshTable, mesh_table_frame
from axlewhine.gears.tca import TcaResult

if TYPE_CHECKING:
    import pandas as pd


def mesh_cycle_roll_angles(pinion_teeth: int, n: int) -> np.ndarray:
    """n pinion roll angles over one mesh cycle centred on the mean point, endpoint excluded [rad]."""
    if n < 1:
        raise ValueError(f"roll angles per mesh cycle = {n}: expected >= 1")
    return (np.arange(n) / n - 0.5) * 2.0 * np.pi / pinion_teeth


def tca_mesh_table(result: TcaResult, pinion_centre_y: float, gear_centre_x: float,
                   offset: float) -> MeshTable:
    """Mesh table of an unloaded TCA (k_m and e_L NaN: no load).

    Parameters
    ----------
    result : TcaResult
        Unloaded TCA.
    pinion_centre_y : float
        Pinion body centre on its axis, ``layout.pinion_body_centre_y`` [m].
    gear_centre_x : float
        Gear body centre on its axis, ``layout.gear_body_centre_x`` [m].
    offset : float
        Hypoid offset E [m].
    """
    body = to_body_frames(result.contact_point, result.contact_normal, pinion_centre_y,
                          gear_centre_x, offset)
    n = len(result.roll_angle)
    return MeshTable(roll_angle=np.asarray(result.roll_angle, float),
                     pair=np.full(n, SINGLE_POINT), r_pinion=body.r_pinion,
                     l_pinion=body.l_pinion, r_gear=body.r_gear, l_gear=body.l_gear,
                     k_m=np.full(n, np.nan), eps0=-result.gear_arm * result.transmission_error,
                     e_L=np.full(n, np.nan))


def tca_mesh_frame(result: TcaResult, pinion_centre_y: float, gear_centre_x: float,
                   offset: float) -> pd.DataFrame:
    """The unloaded-TCA mesh table as a DataFrame (columns roll_angle, pair, Rp_x ... e_L)."""
    return mesh_table_frame(tca_mesh_table(result, pinion_centre_y, gear_centre_x, offset))
