"""The CSV tables written from columns without pandas are byte for byte what pandas writes
(``to_csv(index=False, float_format="%.10g")``), and read back as the same numbers."""

import numpy as np
import pandas as pd
import pytest

from axlewhine import io
from axlewhine.gears.mesh_table import MeshTable, read_mesh_table, write_mesh_table

COLUMNS = {
    "f": np.array([1.0, 2.5e-7, np.nan, 3.0, -0.12345678901234, np.inf]),
    "i": np.arange(6), "b": np.array([True, False] * 3),
    "s": ["a", "b,c", 'd"e', "", "x", None], "mixed": [1.5, "t", None, np.nan, 2, True],
    "f32": np.arange(6, dtype=np.float32) / 3, "py": [0.1, 1, 2, 3, 4, 1e300],
}


def test_columns_are_written_as_pandas_writes_them(tmp_path):
    io.write_csv(tmp_path / "mine.csv", COLUMNS)
    pd.DataFrame(COLUMNS).to_csv(tmp_path / "pandas.csv", index=False, float_format=io.FLOAT_FORMAT)
    assert (tmp_path / "mine.csv").read_bytes() == (tmp_path / "pandas.csv").read_bytes()


def test_read_columns_gives_pandas_numbers(tmp_path):
    io.write_csv(tmp_path / "t.csv", COLUMNS)
    mine, theirs = io.read_columns(tmp_path / "t.csv"), pd.read_csv(tmp_path / "t.csv")
    for name in ("f", "i", "f32", "py"):
        np.testing.assert_array_equal(mine[name], theirs[name].to_numpy(float))
    assert list(mine["s"]) == ["a", "b,c", 'd"e', "", "x", ""]


def test_ragged_columns_and_files_are_refused(tmp_path):
    with pytest.raises(ValueError, match="different lengths"):
        io.write_csv(tmp_path / "r.csv", {"a": [1, 2], "b": [1]})
    (tmp_path / "bad.csv").write_text("a,b\n1,2\n3\n")
    with pytest.raises(io.UnreadableFileError, match="bad.csv"):
        io.read_columns(tmp_path / "bad.csv")


def test_mesh_table_round_trip_without_pandas(tmp_path):
    rng = np.random.default_rng(3)
    n = 7
    table = MeshTable(rng.uniform(0, 0.6, n), np.array([-1, 0, 1, 2, 0, 1, 2]),
                      *(rng.normal(size=(n, 3)) for _ in range(4)), k_m=rng.uniform(1e8, 1e9, n),
                      eps0=rng.normal(0, 1e-6, n), e_L=rng.normal(0, 1e-5, n))
    write_mesh_table(tmp_path / "m.csv", table)
    back = read_mesh_table(tmp_path / "m.csv")
    for field in ("roll_angle", "pair", "r_pinion", "l_gear", "k_m", "e_L"):
        np.testing.assert_allclose(getattr(back, field), getattr(table, field), rtol=1e-9)
    assert back.pair.dtype.kind == "i"
