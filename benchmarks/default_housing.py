"""The default configuration's housing FE model, as the housing benchmarks build it (the
baseline parametric CAD meshed at its ``housing.mesh_size``), with INFO logging and
scikit-fem's assembly messages silenced."""

import logging
from pathlib import Path

import yaml

from axlewhine.case.housing import housing_geometry
from axlewhine.case.housing_fe import housing_fe_model
from axlewhine.housing.geometry import mesh_housing
from axlewhine.housing.modes import HousingModel

ROOT = Path(__file__).resolve().parents[1]


def default_housing_model() -> tuple[dict, HousingModel]:
    """config/config.yaml and its housing's FE model (mesh [m])."""
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s")
    logging.getLogger("skfem").setLevel(logging.WARNING)
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    return config, housing_fe_model(mesh_housing(housing_geometry(config), config["housing"]["mesh_size"]), config)
