"""Results are identical run to run: the dynamics scripts on the same inputs give the same bytes."""

import importlib.util
from pathlib import Path

import numpy as np

from axlewhine import io
from axlewhine.case.loading import load_yaml, merge

ROOT = Path(__file__).resolve().parents[2]


def script(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_dynamics_stage_is_bit_for_bit_reproducible(tmp_path):
    params = merge(load_yaml(ROOT / "config/config.yaml"),
                   load_yaml(ROOT / "config/test/config.yaml"), "test config")
    params.pop("run")
    mesh, lti, nl = script("mesh_model"), script("dynamics_lti"), script("dynamics_nonlinear")
    outputs = []
    for run in ("a", "b"):
        d = tmp_path / run
        mesh.main(params, d / "mesh.csv", d / "mesh.json")
        lti.main(params, d / "mesh.csv", d / "lti.npz", d / "lti.csv")
        nl.main(params, d / "mesh.csv", d / "nl.npz", d / "nl.csv")
        outputs.append(d)
    a, b = outputs
    for name in ("mesh.csv", "mesh.json", "lti.csv", "nl.csv"):
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    for name in ("lti.npz", "nl.npz"):
        xa, xb = io.read_npz(a / name), io.read_npz(b / name)
        for key in xa:
            if key != "wall_time":
                np.testing.assert_array_equal(xa[key], xb[key], err_msg=f"{name}:{key}")
