"""Snakemake's params check without importing pandas where no param can be a pandas object.

Snakemake 9 compares every job's params with those recorded for its outputs (rerun trigger
``params``). ``PersistenceBase._serialize_param`` picks its pandas-aware serialiser whenever
pandas is installed, and that serialiser imports pandas: about 0.3 s in every Snakemake process
that checks a job (each ``snakemake -n``, each run, each step of the design loop). A param can
be a pandas object only if pandas is already imported in that process, so :func:`lazy_pandas`
makes the choice on ``sys.modules`` instead. The serialised params are the same: the pandas
serialiser hands every value that is not a pandas object to the builtin one.
"""

from __future__ import annotations

import sys

#: The Snakemake 9 persistence attribute that chooses the serialiser (a property).
ATTRIBUTE = "_serialize_param"


def lazy_pandas(persistence_class=None) -> bool:
    """Make ``persistence_class`` (by default Snakemake's ``PersistenceBase``) serialise params
    with pandas only when pandas is imported.

    Returns
    -------
    bool
        Whether the class was changed now (False when it has no such property or serialisers,
        as a Snakemake that checks params differently would not, or when it was changed before).
    """
    if persistence_class is None:
        from snakemake.persistence import PersistenceBase as persistence_class
    original = persistence_class.__dict__.get(ATTRIBUTE)
    serialisers = all(hasattr(persistence_class, f"{ATTRIBUTE}_{k}") for k in ("pandas", "builtin"))
    if not isinstance(original, property) or not serialisers or getattr(original.fget, "lazy", False):
        return False

    def choose(self):
        return self._serialize_param_pandas if "pandas" in sys.modules else self._serialize_param_builtin

    choose.lazy = True
    choose.__doc__ = original.__doc__
    setattr(persistence_class, ATTRIBUTE, property(choose))
    return True
