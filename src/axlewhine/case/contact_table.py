"""The condensed mesh table of a loaded contact solved in-process (the table rules loaded_tca and
mesh_condensation write through their cells NPZ), for the Monte-Carlo over assembly errors."""

from __future__ import annotations

import numpy as np

from axlewhine.gears.condensation import condense, condensed_mesh_table
from axlewhine.gears.mesh_table import MeshTable

from .system_contact import SystemContact


def contact_mesh_table(system: SystemContact, params: dict) -> MeshTable:
    """Single- and multi-point rows of every roll angle of ``system`` (eq 2.6-2.10, 5.1-5.5).

    Pair labels are tooth offsets from the first pair in reach, so that consecutive teeth differ
    by 1, as in rule mesh_condensation.

    Parameters
    ----------
    system : SystemContact
        The loaded contact on its mounting (:func:`axlewhine.case.system_contact.system_contact`).
    params : dict
        Case parameters (``layout`` body centres) [m].
    """
    pairs = np.asarray(system.case.tca.pairs)
    states = [condense(r.cells.positions, r.cells.normals, r.solution.forces, r.cells.separation,
                       r.cells.arms, pairs[r.cells.pair] - pairs.min(), r.solution.rotation,
                       float(r.cells.unloaded_te))
              for r in system.results]
    lay = params["layout"]
    return condensed_mesh_table(system.case.roll_angles, states, lay["pinion_body_centre_y"],
                                lay["gear_body_centre_x"], float(system.case.blank.offset))
