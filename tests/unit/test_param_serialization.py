"""Snakemake's params serialiser chosen on whether pandas is imported: the same serialised params
as Snakemake's own choice, and no pandas import where none was (a fresh interpreter)."""

import subprocess
import sys

from axlewhine.param_serialization import ATTRIBUTE, lazy_pandas


class Persistence:
    """The part of Snakemake's PersistenceBase the choice uses."""

    def _serialize_param_builtin(self, value):
        return repr(value)

    def _serialize_param_pandas(self, value):
        return "pandas:" + repr(value)

    @property
    def _serialize_param(self):
        return self._serialize_param_pandas


def test_lazy_pandas_replaces_the_property_once():
    class Mine(Persistence):
        pass

    class Other:
        pass

    Mine._serialize_param = Persistence.__dict__[ATTRIBUTE]
    assert lazy_pandas(Mine) is True
    assert lazy_pandas(Mine) is False  # changed before
    assert lazy_pandas(Other) is False  # no such property: left alone
    import pandas  # noqa: F401  (imported: pandas objects may be params)

    assert Mine()._serialize_param(1) == "pandas:1"


def test_snakemake_params_serialise_as_before_without_importing_pandas():
    code = """
import sys
from snakemake.persistence import PersistenceBase
concrete = type("Concrete", (PersistenceBase,), dict.fromkeys(PersistenceBase.__abstractmethods__, None))
own = object.__new__(concrete)
params = [{"a": [1, 2.5, "x"]}, "text", 3, None, (1, 2)]
builtin = [own._serialize_param_builtin(p) for p in params]
from axlewhine.param_serialization import lazy_pandas
assert lazy_pandas()
print([own._serialize_param(p) for p in params] == builtin, "pandas" in sys.modules)
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["True", "False"]
