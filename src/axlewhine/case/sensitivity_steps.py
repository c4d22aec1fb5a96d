"""The outputs of one step of a design-sensitivity study (rule design_sensitivity) on the
study's shared inputs, as a module-level function so that a process pool can map it over the
study's steps (forked workers read the inputs :func:`share` set before the fork).

A step that changes a contact parameter (a leaf the unloaded TCA, loaded TCA or mesh
condensation reads) solves its own loaded contact (:func:`axlewhine.case.robustness.own_contact`);
one that changes a housing parameter takes its reanalysed housing
(:func:`axlewhine.case.housing_reanalysis.reanalysed_inputs`); every step then runs the per-case
chain (:func:`axlewhine.case.evaluate.evaluate`).
"""

from __future__ import annotations

from .evaluate import ChainInputs, evaluate
from .housing_reanalysis import changed_morph, reanalysed_inputs
from .leaves import select
from .robustness import own_contact

#: The study's inputs (set by :func:`share` before a pool forks, read in the workers).
_SHARED: dict = {}


def share(params: dict, cached: ChainInputs, leaves: tuple[str, ...], housing_keys: tuple[str, ...],
          housings: dict, peaks, method: str, cache_dir: str) -> None:
    """Set the inputs every step reads: the baseline case ``params``, its cached chain inputs,
    the ``leaves`` its contact stages read, the housing morph keys and the reanalysed housings
    (NPZ arrays), the baseline's ``peaks`` (line indices of its largest L_WA lines), and the gear
    cutting ``method`` and tooth-compliance ``cache_dir`` of the steps' own contacts."""
    _SHARED.clear()
    _SHARED.update(params=params, cached=cached, leaves=leaves, contact=select(params, leaves),
                   housing_keys=housing_keys, housings=housings, peaks=peaks, method=method,
                   cache_dir=cache_dir)


def outputs(p: dict) -> dict[str, float]:
    """The outputs (:data:`axlewhine.case.design_outputs.OUTPUTS`) of the step's case ``p``."""
    sh = _SHARED
    inputs = sh["cached"]
    if select(p, sh["leaves"]) != sh["contact"]:
        inputs, _ = own_contact(p, sh["method"], sh["cache_dir"], p["operating"]["torque"],
                                sh["cached"])
    if (morph := changed_morph(sh["params"], p, sh["housing_keys"])) is not None:
        inputs = reanalysed_inputs(inputs, sh["housings"], *morph)
    return evaluate(p, inputs).outputs(sh["peaks"])
