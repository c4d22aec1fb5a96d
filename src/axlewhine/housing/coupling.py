"""Former gear-housing coupling; the coupling is now :mod:`axlewhine.dynamics.substructures`.

Only the import of ``scripts/housing_cb.py`` is served here (that script's owner moves it to
:mod:`axlewhine.fem.modal_damping`, then this module goes).
"""

from axlewhine.fem.modal_damping import modal_damping_matrix

__all__ = ["modal_damping_matrix"]
