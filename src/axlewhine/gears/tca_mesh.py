"""Unloaded-TCA mesh model: mesh point and line of action vs roll angle in both body frames.

One row per pinion roll angle in the table format the dynamics stage reads (see
``TABLE_COLUMNS``). The translational unloaded TE along L is ``eps0 = -lambda_g * dphi2`` with the
gear arm ``lambda_g = L . (u x (R - G0))``: a lagging gear (dphi2 < 0, ease-off) means the
pinion must advance by eps0 > 0 along L before the flanks touch (delta_d = eps0 at zero force).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from axlewhine.gears.frames import to_body_frames
from axlewhine.gears.tca import TcaResult

TABLE_COLUMNS = ["roll_angle", "pair", "Rp_x", "Rp_y", "Rp_z", "Lp_x", "Lp_y", "Lp_z",
                 "Rg_x", "Rg_y", "Rg_z", "Lg_x", "Lg_y", "Lg_z", "k_m", "eps0", "e_L"]


def tca_mesh_table(result: TcaResult, pinion_centre_y: float, gear_centre_x: float,
                   offset: float) -> pd.DataFrame:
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
    data = {"roll_angle": result.roll_angle, "pair": result.pair.astype(int)}
    for name, arr in (("Rp", body.r_pinion), ("Lp", body.l_pinion), ("Rg", body.r_gear),
                      ("Lg", body.l_gear)):
        for k, axis in enumerate("xyz"):
            data[f"{name}_{axis}"] = arr[:, k]
    data["k_m"] = np.full(n, np.nan)
    data["eps0"] = -result.gear_arm * result.transmission_error
    data["e_L"] = np.full(n, np.nan)
    return pd.DataFrame(data, columns=TABLE_COLUMNS)
