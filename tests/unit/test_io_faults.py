"""io: result files get the umask's mode, and an unreadable file raises an error naming it."""

import os
import stat

import numpy as np
import pandas as pd
import pytest

from axlewhine import io
from axlewhine.gears.mesh_table import read_mesh_table


@pytest.fixture
def umask():
    """Set the process umask for one test, restore it after."""
    saved = os.umask(0o022)
    os.umask(saved)
    yield os.umask
    os.umask(saved)


@pytest.mark.parametrize("mask, mode", [(0o022, 0o644), (0o002, 0o664)])
def test_atomic_writes_get_the_mode_open_would_give(tmp_path, umask, mask, mode):
    umask(mask)
    io.write_npz(tmp_path / "a.npz", x=np.arange(3))
    io.write_json(tmp_path / "a.json", {"x": 1})
    io.write_csv(tmp_path / "a.csv", pd.DataFrame({"x": [1.0]}))
    with open(tmp_path / "plain", "w"):
        pass
    assert stat.S_IMODE((tmp_path / "plain").stat().st_mode) == mode
    for name in ("a.npz", "a.json", "a.csv"):
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == mode, name


def truncate(path):
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def test_truncated_files_raise_naming_the_path(tmp_path):
    io.write_npz(tmp_path / "a.npz", x=np.random.default_rng(0).normal(size=2000))
    io.write_json(tmp_path / "a.json", {"x": list(range(50))})
    for name, read in (("a.npz", io.read_npz), ("a.json", io.read_json)):
        truncate(tmp_path / name)
        with pytest.raises(io.UnreadableFileError, match=f"{tmp_path / name} is unreadable") as err:
            read(tmp_path / name)
        assert err.value.corrupt and err.value.path == str(tmp_path / name)


def test_altered_npz_member_fails_its_crc(tmp_path):
    """A valid zip whose compressed bytes changed: the CRC check of read_npz catches it."""
    path = tmp_path / "a.npz"
    np.savez(path, x=np.zeros(4000))
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0xFF  # inside the stored array, not the zip directory
    path.write_bytes(bytes(data))
    with pytest.raises(io.UnreadableFileError, match="a.npz is unreadable .*(CRC|Bad)"):
        io.read_npz(path)


def test_csv_and_mesh_table_reads_name_the_path(tmp_path):
    (tmp_path / "empty.csv").write_text("")
    with pytest.raises(io.UnreadableFileError, match="empty.csv is unreadable .EmptyDataError"):
        io.read_csv(tmp_path / "empty.csv")
    (tmp_path / "table.csv").write_text("roll_angle,pair\n0.0,0\n")
    with pytest.raises(io.UnreadableFileError, match="table.csv is unreadable .*lacks columns"):
        read_mesh_table(tmp_path / "table.csv")


def test_a_missing_file_is_not_called_corrupt(tmp_path):
    with pytest.raises(io.UnreadableFileError, match="FileNotFoundError") as err:
        io.read_npz(tmp_path / "none.npz")
    assert not err.value.corrupt
