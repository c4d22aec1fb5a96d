"""verify: damaged results with an unchanged mtime are found, and removed with what was made
from them."""

import numpy as np
import pandas as pd
from test_runlog_failure import record

from axlewhine import io, verify


def test_damaged_results_are_listed_and_removed_with_their_downstream(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    record(tmp_path, "r/good.npz", "a")
    io.write_npz("r/good.npz", x=np.arange(100.0))
    record(tmp_path, "r/cut.npz", "lti")
    io.write_npz("r/cut.npz", x=np.arange(1000.0))
    data = (tmp_path / "r/cut.npz").read_bytes()
    (tmp_path / "r/cut.npz").write_bytes(data[: len(data) // 2])
    record(tmp_path, "r/table.csv", "table")
    io.write_csv("r/table.csv", pd.DataFrame({"x": np.arange(50.0)}))
    text = (tmp_path / "r/table.csv").read_text()
    (tmp_path / "r/table.csv").write_text(text[:-2])  # parses, but is cut short
    record(tmp_path, "r/summary.csv", "summary", inputs=["r/cut.npz", "r/good.npz"])
    (tmp_path / "r/summary.csv").write_text("x\n1\n")
    record(tmp_path, "r/figure.png", "figure", inputs=["r/good.npz"])

    assert verify.main([]) == 1
    out = capsys.readouterr().out
    assert "r/cut.npz: BadZipFile" in out and "(made by rule lti)" in out
    assert "r/table.csv: cut short: no final newline" in out
    assert "good.npz" not in out and (tmp_path / "r/cut.npz").exists()

    assert verify.main(["--remove"]) == 1
    for gone in ("cut.npz", "table.csv", "summary.csv"):
        assert not (tmp_path / "r" / gone).exists(), gone
    assert (tmp_path / "r/good.npz").exists() and (tmp_path / "r/figure.png").exists()
    assert verify.main([]) == 0
