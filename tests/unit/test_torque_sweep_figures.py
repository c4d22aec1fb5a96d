"""Torque-sweep figures (scripts/torque_sweep_figures.py): files written, the CSVs hold the plotted
numbers, and a share the compliance model does not separate (NaN) is left out of the stack."""

import importlib.util
from pathlib import Path

import numpy as np
import pandas as pd

from axlewhine.gears.ltca import SPLIT_SHARES

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "torque_sweep_figures.py"


def _script():
    spec = importlib.util.spec_from_file_location("torque_sweep_figures", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def sweep(rim: bool) -> pd.DataFrame:
    t = np.array([50.0, 350.0, 2000.0])
    contact = np.array([0.6, 0.45, 0.3])
    rest = (1.0 - contact) / (6.0 if rim else 2.0)
    shares = {"contact": contact}
    for body in ("pinion", "gear"):
        shares[f"{body}_teeth"] = rest
        for region in ("rim", "web"):
            shares[f"{body}_{region}"] = rest if rim else np.full(3, np.nan)
    return pd.DataFrame({"torque_N_m": t, "mean_mesh_stiffness_N_per_m": [3e8, 5e8, 9e8],
                         "pairs_min": [1, 2, 3], "pairs_mean": [1.5, 2.5, 3.2], "pairs_max": [2, 3, 4],
                         **{f"split_{k}": v for k, v in shares.items()}})


def test_both_figures_from_the_sweep_table(tmp_path):
    script = _script()
    for rim in (True, False):
        csv = tmp_path / f"sweep_{rim}.csv"
        sweep(rim).to_csv(csv, index=False)
        out = {name: str(tmp_path / f"{name}_{rim}.png") for name in ("stiffness_torque", "compliance_split")}
        script.main(str(csv), out)
        for png in out.values():
            assert Path(png).exists() and Path(png).with_suffix(".pdf").exists()
        split = pd.read_csv(Path(out["compliance_split"]).with_suffix(".csv"))
        stacked = [c for c in split.columns if c.startswith("split_")]
        assert stacked == [f"split_{k}" for k in SPLIT_SHARES
                           if rim or not k.endswith(("_rim", "_web"))]
        np.testing.assert_allclose(split[stacked].sum(axis=1), 1.0, atol=1e-12)
        k = pd.read_csv(Path(out["stiffness_torque"]).with_suffix(".csv"))
        np.testing.assert_allclose(k["mean_mesh_stiffness_N_per_m"], [3e8, 5e8, 9e8])
