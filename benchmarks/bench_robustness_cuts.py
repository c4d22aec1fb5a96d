"""Cost of a robustness sample before and after the session-9 cuts (issue 21), and the check
that the cuts leave the samples' answers within the tolerance stated before measuring.

The cuts:

- the contact solve reads the compliance of a roll angle's cells column by column, each
  column evaluated on first use (``gears/ltca.py`` ComplianceColumns, ``gears/contact_solver.py``);
  before, the full (N, N) matrix of the ~800-1000 potential cells was assembled though only the
  ~70 loaded cells' columns are read;
- the unloaded TCA's contact refiner (``gears/tca.py`` _Refiner.step) stops its Newton steps at
  one gear rotation once no point moves by ``STEP_TOL``, and starts each stencil's pinion
  blank-point solve from the last stencil's params (before: always 6 steps, each solve from the
  centre point's params);
- each roll angle's contact solve starts from the cells the baseline loaded there (before: from
  the first cell to touch, whose lone force closed most cells, which then joined and left).

The ch8_robustness study's first case (production contact settings: solid tooth compliance,
41 x 17 LTCA grid, 21 roll angles, 5 per mounting iteration), at each ``--torques`` the exact
baseline, its mesh-load fit and the first ``--samples`` seeded draws, once with the code before
the cuts (``slow``, embedded here) and once after (``fast``), one process. With ``--housing``
(a housing results folder holding ``modal_inputs.npz`` and ``acoustics/<study>/band*.npz``, e.g.
the production ``results/housing/<hash>`` the job reads) each sample's overall L_WA.

Criterion, stated before measuring (commit 26ebf40): per sample |e_L| and |eps0| of orders 1-3
within 0.1 % of the slow path, identical counts of valid TCA separations, of LTCA potential cells
and of loaded cells at every roll angle, the overall L_WA within 0.01 dB. CPU seconds per process
are recorded (the machine is shared). Writes benchmarks/results/bench_robustness_cuts.json.
"""

import os
from pathlib import Path

import numpy as np
from bench_robustness_sample import case_params
from bench_robustness_tca import command_line, compare, run

from axlewhine.case import loaded_contact
from axlewhine.case import robustness as rb
from axlewhine.case.evaluate import ChainInputs
from axlewhine.case.monte_carlo import draw_offsets
from axlewhine.case.sensitivity import with_leaf
from axlewhine.gears import ltca, tca
from axlewhine.gears.flank_grid import newton_blank_points
from axlewhine.gears.hertz import halfspace_compliance
from axlewhine.gears.solid_compliance import SolidCompliance
from axlewhine.io import read_npz

FAST = (loaded_contact.RollAngleCompliance, tca._Refiner.step)


def slow_cell_compliance(cells, pinion, gear, contact_modulus):
    """ltca.cell_compliance as before the cut: the full matrix (the reference of the check)."""
    n = cells.separation.size
    c = np.zeros((n, n))
    for model in (pinion, gear):
        if isinstance(model, SolidCompliance):
            w = model.weights(cells.tooth, cells.positions)
            c += w @ model.far_field @ w.T
    for p in np.unique(cells.pair):
        idx = np.flatnonzero(cells.pair == p)
        xy = np.column_stack([cells.across[idx], cells.face[idx]])
        block = halfspace_compliance(xy, xy, cells.half_size, contact_modulus)
        for model, radius in ((pinion, cells.pinion_radius), (gear, cells.gear_radius)):
            if not isinstance(model, SolidCompliance):
                w = model.weights(radius[idx], cells.face[idx])
                block = block + w @ model.far_field @ w.T
        c[np.ix_(idx, idx)] += block
    return 0.5 * (c + c.T)


class SlowRollAngleCompliance(ltca.RollAngleCompliance):
    """ltca.RollAngleCompliance as before the cut: the full matrix per roll angle, kept."""

    def __call__(self, roll_angle):
        key = float(roll_angle)
        if key not in self.kept:
            self.kept[key] = slow_cell_compliance(self.cells_at(key), self.pinion, self.gear, self.contact_modulus)
        return self.kept[key]


def slow_step(self, lh, params, delta, iterations: int = 6):
    """tca._Refiner.step as before the cut: always ``iterations`` steps, the stencil from the
    centre's params."""
    hl, hh = tca.REFINE_STEPS
    for it in range(iterations + 1):
        pts = lh[:, None, :] + self.offsets[None]
        guess = np.broadcast_to(params[:, None, :], pts.shape)
        prm = newton_blank_points(
            self.pgen.points, self.mesh.pcone, pts.reshape(-1, 2), guess.reshape(-1, 2), tol=1e-12
        ).reshape(pts.shape)
        p, n = self.pgen.surface(prm)
        s, lam, ok, _ = self.mesh.gap(p, n, self.phi[:, None], self.mesh.sense * delta[:, None], inside_only=False)
        a = np.where(ok, s / np.where(ok, lam, 1.0), np.nan)
        params = prm[:, 0]
        g, hess = tca.stencil_derivatives(a)
        moved, forgone = self.move(lh, g, hess)
        if it == iterations:
            break
        lh = moved
    tangents = np.stack([(p[:, 1] - p[:, 2]) / (2 * hl), (p[:, 3] - p[:, 4]) / (2 * hh)], -1)
    return lh, params, a[:, 0], hess, tangents, forgone


def use(path: str) -> None:
    """Switch to the ``slow`` or ``fast`` code."""
    loaded_contact.RollAngleCompliance, tca._Refiner.step = (
        (SlowRollAngleCompliance, slow_step) if path == "slow" else FAST
    )


def cell_counts(system) -> dict:
    """Potential and loaded contact cells of every roll angle of a sample's final contact."""
    return {
        "potential": [int(r.cells.separation.size) for r in system.results],
        "loaded": [int(r.solution.loaded.sum()) for r in system.results],
    }


def starts(path: str, start: rb.Start) -> tuple:
    """The baseline start of the samples: the slow path as before, no start of the contact solves."""
    return start if path == "fast" else start[:2]


def housing_inputs(folder: Path | None) -> ChainInputs | None:
    """The chain inputs of a housing results folder (its first study's bands), if given."""
    if folder is None:
        return None
    bands = sorted(folder.glob("acoustics/*/band*.npz"), key=lambda p: (p.parent.name, int(p.stem[4:])))
    study = bands[0].parent.name
    bands = [b for b in bands if b.parent.name == study]
    return ChainInputs(modal_inputs=read_npz(folder / "modal_inputs.npz"), bands=[read_npz(b) for b in bands])


#: the counts that must be equal: valid TCA separations, LTCA potential and loaded cells
EQUAL = ("valid_cells", "potential", "loaded")


def main(torques: list[float], samples: int, housing: str | None) -> dict:
    params, method, spec = case_params()
    cached = housing_inputs(Path(housing) if housing else None)
    keys = [t.key for t in spec.tolerances]
    offsets = draw_offsets(spec.tolerances, spec.samples, np.random.default_rng(spec.seed))[:samples]
    out, agree, cpu = {}, True, {"slow": [], "fast": []}
    for torque in torques:
        p = with_leaf(params, "operating.torque", torque)
        res = {path: run(path, p, method, keys, offsets, cached, use, starts, cell_counts) for path in ("slow", "fast")}
        diffs = [compare(s, f, EQUAL) for s, f in zip(res["slow"]["samples"], res["fast"]["samples"])]
        agree &= all(d["agree"] for d in diffs)
        for path in cpu:
            cpu[path] += [r["contact_cpu_s"] for r in res[path]["samples"]]
        out[f"{torque:g}"] = {**res, "differences": diffs}
    use("fast")
    per = {k: float(np.mean(v)) for k, v in cpu.items()}
    return {
        "case": "ch8_robustness first case, production contact settings"
        + (f", L_WA on the housing of {housing}" if housing else ""),
        "torques": torques,
        "samples_per_torque": samples,
        "contact_cpu_s_per_sample": per,
        "speedup": per["slow"] / per["fast"],
        "criterion": "|e_L|, |eps0| orders 1-3 within 0.1 %, valid TCA cells, potential and loaded LTCA "
        "cells equal at every roll angle, L_WA within 0.01 dB",
        "agree": bool(agree),
        "max_e_L_relative": max(d["e_L_relative"] for t in out.values() for d in t["differences"]),
        "max_eps0_relative": max(d["eps0_relative"] for t in out.values() for d in t["differences"]),
        "load_average_1min": os.getloadavg()[0],
        "by_torque": out,
    }


if __name__ == "__main__":
    command_line("bench_robustness_cuts", __doc__, main)
