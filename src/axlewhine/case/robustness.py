"""Monte-Carlo robustness of a case over assembly tolerances, through the system-deflection
contact: each sample adds its drawn offsets to the baseline (assembly errors
``tooth_contact.misalignment.*``, the preloads ``bearings.*axial_clearance_mm``, ...), solves its
loaded contact in full at the fixed point of its system mounting, condenses its mesh table and
runs the per-case chain (:func:`axlewhine.case.evaluate.evaluate`) to the overall L_WA. The
samples' mounting loop runs on the linearised mesh load (:mod:`axlewhine.case.linear_mounting`),
fitted once per torque at the baseline's fixed point.

All work after the draws runs on ``workers`` forked processes in three waves (the exact
baselines of every torque, their secant fits, the samples), so a run is identical for any
number of workers and the two cores stay busy. :func:`own_contact` also serves the contact
parameters of the sensitivity study.
"""

from __future__ import annotations

import multiprocessing
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from contextlib import nullcontext
from dataclasses import replace
from typing import NamedTuple

import numpy as np

from axlewhine.acoustics.sound_power import total_level_db
from axlewhine.bearings.system_mounting import MeshLoad
from axlewhine.gears.excitation import N_HARMONICS
from axlewhine.gears.ltca import loaded_points
from axlewhine.gears.mesh_table import excitation_from_table
from axlewhine.housing.forced_response import static_flexibility

from . import linear_mounting as lm
from .contact_table import contact_mesh_table
from .design_outputs import TE_KINDS, TE_ORDERS, te_output
from .design_study import Robustness
from .evaluate import ChainInputs, evaluate
from .monte_carlo import draw_offsets, offset_params, percentiles_with_error
from .sensitivity import with_leaf
from .system_contact import SystemContact, system_contact


def _seat(params: dict, cached: ChainInputs) -> np.ndarray | None:
    """Housing static flexibility at the sleeve DOFs (flexible housing, else None)."""
    if params["system"]["housing"] != "flexible":
        return None
    m = cached.modal_inputs
    return static_flexibility(m["master_shapes"], m["mode_frequencies_hz"], m["master_residual"])


def own_contact(
    params: dict, method: str, cache_dir: str, torque: float, cached: ChainInputs, start: np.ndarray | None = None
) -> tuple[ChainInputs, SystemContact]:
    """The chain inputs with the case's own loaded contact at ``torque`` [N m] (on
    ``tooth_contact.mounting``; the fixed point started from ``start`` [m, rad]) in place of the
    cached contact table, and that contact: for parameters the contact reads (assembly errors,
    ease-off, preload on the system mounting)."""
    system = system_contact(params, method, cache_dir, torque, _seat(params, cached), start)
    return replace(cached, contact=contact_mesh_table(system, params)), system


#: What the forked workers share (set before the pool forks, read in the job functions).
_SHARED: dict = {}


def outputs(system: SystemContact, params: dict, cached: ChainInputs) -> dict[str, float]:
    """Overall L_WA [dB(A)] (the chain's LTI, on ``dynamics.lti_excitation`` as every case) and
    |e_L| and |eps0| of orders 1..TE_ORDERS [m] of a sample's loaded contact."""
    inputs = replace(cached, contact=contact_mesh_table(system, params))
    teeth = params["gear_sets"][params["gear_set"]]["pinion"]["teeth"]
    ex = excitation_from_table(inputs.contact, teeth, N_HARMONICS)[2]
    te = dict(zip(TE_KINDS, (ex.loaded_te_harmonics, ex.te_harmonics)))
    return {
        "overall_lwa_dba": float(total_level_db(evaluate(params, inputs).lwa_dba)),
        **{te_output(k, n): float(abs(te[k][n - 1])) for k in TE_KINDS for n in range(1, TE_ORDERS + 1)},
    }


class Start(NamedTuple):
    """Where a sample's solves start: its baseline's (:func:`baseline`)."""

    #: Fixed-point deflection of the mounting loop, (4,) [m, rad] (the samples' loop starts
    #: there and their mesh-load fit is centred on it).
    deflection: np.ndarray
    #: The final unloaded TCA's ray hits (the samples' TCA starts from them).
    ray_hits: np.ndarray
    #: The loaded cell centres of every roll angle of the final contact, (M_i, 3) [m] (the
    #: samples' contact solves start from them).
    loaded: list[np.ndarray]


def baseline(params: dict, method: str, cache_dir: str, cached: ChainInputs) -> Start:
    """The exact baseline's loaded contact on its mounting at its torque, as the :class:`Start`
    of its samples."""
    torque = params["operating"]["torque"]
    system = system_contact(params, method, cache_dir, torque, _seat(params, cached))
    return Start(system.fixed_point.misalignment, system.case.tca.ray_hits, loaded_points(system.results))


def sample(
    params: dict,
    method: str,
    cache_dir: str,
    cached: ChainInputs,
    load_at: lm.LinearMeshLoad,
    start: Start,
) -> dict[str, float]:
    """Outputs of one sample at its torque, on its torque's mesh-load fit ``load_at``, started
    from its :func:`baseline` ``start`` (the loop from its deflection [m, rad], the TCA from its
    ray hits, the contact solves from its loaded cells)."""
    torque = params["operating"]["torque"]
    system = lm.sample_contact(params, method, cache_dir, torque, load_at, _seat(params, cached), *start)
    return outputs(system, params, cached)


def _baseline(params: dict) -> Start:
    """:func:`baseline` in a pool worker."""
    return baseline(params, _SHARED["method"], _SHARED["cache_dir"], _SHARED["cached"])


def _secant(job: tuple[dict, np.ndarray, str, str]) -> MeshLoad:
    """Reduced-contact mesh load of (params, total misalignment [m, rad], method, cache_dir)."""
    params, total, method, cache_dir = job
    return lm.reduced_mesh_load(params, method, cache_dir, params["operating"]["torque"], total)


def mesh_load_fits(
    at: list[dict], starts: list[Start], method: str, cache_dir: str, run: Callable = map
) -> list[lm.LinearMeshLoad]:
    """The secant fit of the loop's mesh load at each baseline (params at a torque, its
    :func:`baseline`), its 8 reduced contacts each mapped with ``run``."""
    centres = [lm.misalignment(p) + m[0] for p, m in zip(at, starts)]
    jobs = [(p, e, method, cache_dir) for p, c in zip(at, centres) for e in lm.secant_points(c)]
    loads = list(run(_secant, jobs))
    return [lm.fit(c, loads[8 * i : 8 * i + 8]) for i, c in enumerate(centres)]


def _sample(job: tuple[dict, lm.LinearMeshLoad, Start]) -> dict[str, float]:
    """:func:`sample` of (params, mesh-load fit, baseline start) in a pool worker."""
    return sample(job[0], _SHARED["method"], _SHARED["cache_dir"], _SHARED["cached"], *job[1:])


def monte_carlo(
    params: dict,
    spec: Robustness,
    method: str,
    cache_dir: str,
    cached: ChainInputs,
    progress: Callable[[str], None] | None = None,
    workers: int = 1,
) -> tuple[list[dict], list[dict], dict]:
    """Every sample at every torque, the percentiles with their bootstrap errors, and timings.

    Parameters
    ----------
    params : dict
        Merged case parameters (``mesh.model: ltca``: the samples' own contact tables).
    spec : Robustness
        The study's ``robustness`` entry.
    method : str
        Gear cutting method.
    cache_dir : str
        Tooth-compliance cache folder.
    cached : ChainInputs
        The housing's modal inputs and band ATVs (the contact table is the sample's).
    progress : callable, optional
        Called with a progress message every tenth sample.
    workers : int
        Processes the samples run on (the results do not depend on it).

    Returns
    -------
    samples : list of dict
        ``torque``, ``sample``, the drawn offsets by key, and the outputs.
    percentiles : list of dict
        ``torque``, ``output``, ``percentile``, ``value``, ``standard_error``.
    timing : dict
        ``seconds_per_sample``, ``elapsed_s``, and ``baseline_s`` and ``fit_s``, the wall
        seconds of the first two waves.
    """
    if params["mesh"]["model"] != "ltca":
        raise ValueError(
            f"mesh.model = {params['mesh']['model']!r}: the robustness study needs "
            "'ltca' (each sample's loaded contact gives its mesh table)"
        )
    if params["tooth_contact"]["mounting"] != "system":
        raise ValueError(
            f"tooth_contact.mounting = {params['tooth_contact']['mounting']!r}: the "
            "linearised mounting loop needs 'system'"
        )
    rng = np.random.default_rng(spec.seed)
    offsets = draw_offsets(spec.tolerances, spec.samples, rng)
    keys = [t.key for t in spec.tolerances]
    at = [with_leaf(params, "operating.torque", t) for t in spec.torques]
    _SHARED.update(method=method, cache_dir=cache_dir, cached=cached)
    pool = (
        nullcontext() if workers <= 1 else ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork"))
    )
    t0 = time.perf_counter()
    with pool:
        run = map if workers <= 1 else pool.map
        starts = list(run(_baseline, at))
        t_base = time.perf_counter() - t0
        fits = mesh_load_fits(at, starts, method, cache_dir, run)
        t_fit = time.perf_counter() - t0 - t_base
        jobs = [(offset_params(p, keys, o), f, m) for p, f, m in zip(at, fits, starts) for o in offsets]
        outs = []
        for out in run(_sample, jobs):
            outs.append(out)
            if progress is not None and len(outs) % 10 == 0:
                progress(f"{len(outs)}/{len(jobs)} samples ({time.perf_counter() - t0:.0f} s)")
    elapsed = time.perf_counter() - t0
    samples = [
        {
            "torque": job[0]["operating"]["torque"],
            "sample": i % spec.samples,
            **dict(zip(keys, offsets[i % spec.samples])),
            **out,
        }
        for i, (job, out) in enumerate(zip(jobs, outs))
    ]
    names = list(outs[0])
    rows = []
    for torque in spec.torques:
        mine = [s for s in samples if s["torque"] == torque]
        for name in names:
            est, err = percentiles_with_error(np.array([s[name] for s in mine]), spec.percentiles, spec.bootstrap, rng)
            rows += [
                {"torque": torque, "output": name, "percentile": q, "value": v, "standard_error": e}
                for q, v, e in zip(spec.percentiles, est, err)
            ]
    runs = len(spec.torques) * (spec.samples + 1)
    return (
        samples,
        rows,
        {
            "elapsed_s": elapsed,
            "seconds_per_sample": elapsed / runs,
            "baseline_s": t_base,
            "fit_s": t_fit,
            "workers": workers,
        },
    )
