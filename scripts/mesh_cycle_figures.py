"""TE and mesh stiffness over one mesh cycle for the cases of one study."""

import logging

from axlewhine import runlog
from axlewhine.gears.mesh_table import read_mesh_table
from axlewhine.plots.mesh_cycle import mesh_cycle
from axlewhine.plots.style import figure_paths

log = logging.getLogger("mesh_cycle_figures")


def main(cases: list[str], tables: list[str], pinion_teeth: int, out: dict[str, str]) -> None:
    """Draw ``mesh_cycle`` from each case's mesh table (paths in the order of ``cases``)."""
    mesh_cycle({c: read_mesh_table(p) for c, p in zip(cases, tables)}, pinion_teeth,
               out["mesh_cycle"])
    log.info("mesh-cycle figure for cases %s", cases)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.cases, sm.input.tables, sm.params.pinion_teeth, figure_paths(sm.output))
