"""Mesh-formulation figures of one study (ch2): DMF per mesh model, multi-harmonic DMF,
multi-point stiffness and per-pair DMF."""

import logging

import pandas as pd

from axlewhine import io, runlog
from axlewhine.gears.mesh_table import read_mesh_table
from axlewhine.plots import mesh as plots
from axlewhine.plots.style import figure_paths

log = logging.getLogger("mesh_figures")
#: Rated pinion torque of gear set A [N m]: cases below it are "light", above "heavy".
RATED_TORQUE = 320.0


def main(cases: dict[str, dict], lti: list[str], tables: list[str], nonlinear: list[str],
         pinion_teeth: int, out: dict[str, str]) -> None:
    """``cases`` maps case -> {model, points, torque}; the path lists follow its order."""
    names = list(cases)
    load = {c: "light" if v["torque"] < RATED_TORQUE else "heavy" for c, v in cases.items()}
    single = [c for c in names if cases[c]["points"] == "single"]
    multi = {load[c]: i for i, c in enumerate(names) if cases[c]["points"] == "multi"}
    frames = {c: pd.read_csv(p) for c, p in zip(names, lti)}
    plots.dmf_mesh_models(frames, {c: (cases[c]["model"], load[c]) for c in single},
                          out["dmf_mesh_models"])
    plots.multi_harmonic_dmf(frames, {c: f"{cases[c]['model']}, {cases[c]['torque']:g} N m"
                                      for c in single if cases[c]["model"] == "ltca"},
                             out["multi_harmonic_dmf"])
    plots.multi_point({lv: read_mesh_table(tables[i]) for lv, i in sorted(multi.items(), reverse=True)},
                      {lv: io.read_npz(nonlinear[i]) for lv, i in multi.items()}, pinion_teeth,
                      out["multi_point"])
    log.info("mesh figures for cases %s", names)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.cases, sm.input.lti, sm.input.tables, sm.input.nonlinear,
         sm.params.pinion_teeth, figure_paths(sm.output))
