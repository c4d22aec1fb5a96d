"""The plan of a run: its studies and cases, the housings they share and the BEM bands.

:meth:`Plan.load` reads the studies a config lists, merges and validates every case and runs
every cross-key check, including those between the cases of a study (the cases on one housing
share its BEM bands, so their spectrum lines must agree), so that any error stops the workflow
before its first job. The rules ask the plan for everything that depends on more than one key.
Inputs that are legal but outside a model's validity are warnings: logged once when the plan is
built (each distinct message once, naming its first case and how many more), and kept by
each case (:attr:`Case.warnings`) for its parameter record.
"""

from __future__ import annotations

import functools
import logging
from collections.abc import Mapping
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from axlewhine.acoustics.meshes import frequency_bands

from .case import Case
from .checks import case_warnings, check_case
from .design_study import check_design, parse_design
from .lines import case_lines, mesh_frequency
from .loading import ConfigError, Study, case_params, load_studies
from .operating_map import expand_study

#: BEM skin vertex count of the default housing at the reference element size, measured
#: (1305 vertices at 0.04 m); a band's count scales as (reference size / size)^2.
SKIN_VERTICES_AT_REFERENCE = 1305.0
REFERENCE_ELEMENT_SIZE = 0.04
#: Memory of a BEM band job beyond its dense matrices [MB] (Python, bempp-cl, numba).
BEM_BASE_MEMORY_MB = 1000.0
#: Dense complex (16-byte) n x n matrices of the estimated skin a band job is given memory for
#: (the assembly holds three operators, Burton-Miller's sum and its LU written over them). The
#: largest band of the full reproduction (ch3_integrated band 5) peaked at 3.5 GB
#: (/usr/bin/time, session 12) where four gave 7.7 GB, which kept every other job off the
#: run's 8 GB; three give 6.0 GB, still 1.7 times the measurement for a cluster's memory limit.
BEM_DENSE_MATRICES = 3

#: Peak memory of a housing's eigen-solution (rule housing_modes) against its mesh file: the
#: parametric carrier's 278,460 DOFs (mesh.npz of 2.96 MB as Snakemake's ``input.size_mb``
#: counts, in MiB) took 4540 MB on one thread (/usr/bin/time, session 12). A sparse factor of
#: a 3-D mesh grows as DOFs^(4/3).
HOUSING_FE_MEMORY_REFERENCE = (2.96, 4540.0)
#: Margin on the scaled peak, for a cluster's memory limit.
HOUSING_FE_MEMORY_MARGIN = 1.25


def housing_fe_memory_mb(mesh_mb: float) -> int:
    """Memory to give a housing eigen-solution job [MB] from the size of its mesh file [MB], at
    least 1000."""
    size, peak = HOUSING_FE_MEMORY_REFERENCE
    return max(1000, int(HOUSING_FE_MEMORY_MARGIN * peak * (mesh_mb / size) ** (4.0 / 3.0)))


#: Workflow parts that build the case's housing (its FE model, forced response or BEM skin).
HOUSING_PARTS = frozenset({"housing", "acoustics", "housing_fe", "operating_map"})
#: Figure families whose studies build the housing's modes and response basis (housing_modes).
MODAL_PARTS = frozenset({"housing", "acoustics", "operating_map"})

log = logging.getLogger(__name__)


def check_housing_geometry(case: Case) -> None:
    """Stop when the parametric housing's dimensions cannot form it (its seats outside the nose,
    an offset beyond the bowl: :meth:`HousingGeometry.validate`), before any job rather than in
    the first housing job. Imported here, so only a plan with such a case loads gmsh."""
    from .housing import housing_geometry

    try:
        housing_geometry(case.params).validate()
    except ValueError as err:
        raise ConfigError(f"{case.where}: {err}") from None


@dataclass(frozen=True, eq=False)
class Plan:
    """The studies and cases of one run.

    Attributes
    ----------
    studies : dict
        Study name -> :class:`~axlewhine.case.loading.Study`.
    cases : dict
        Study name -> case name -> :class:`~axlewhine.case.case.Case`.
    """

    studies: dict[str, Study]
    cases: dict[str, dict[str, Case]]

    @classmethod
    def load(cls, config: Mapping, study_dir: str | Path, schema: Mapping) -> Plan:
        """Every study of ``config['run']['studies']``, merged, validated and checked."""
        studies = load_studies(config, study_dir)
        cases = {}
        for name, study in studies.items():
            if study.map is not None:
                studies[name] = study = expand_study(study, config)
            cases[name] = {}
            for c in study.cases:
                case = Case(name, c, case_params(config, study, c, schema))
                parts = set(study.figures) | ({"tca"} if case.needs_tca else set())
                parts |= {"housing_fe"} if "housing_cb" in case.substructures else set()
                check_case(case.params, case.where, parts)
                if parts & HOUSING_PARTS and case.params["housing"]["source"] == "parametric":
                    check_housing_geometry(case)
                cases[name][c] = replace(
                    case, warnings=case_warnings(case.params, parts))
            if study.design:
                studies[name] = study = replace(
                    study, design=parse_design(study.design, f"study '{name}'"))
                check_design(study.design, next(iter(cases[name].values())).params, schema,
                             f"study '{name}'")
        plan = cls(studies, cases)
        for message, wheres in plan.grouped_warnings().items():
            others = f" (and {len(wheres) - 1} more cases)" if len(wheres) > 1 else ""
            log.warning("%s%s: %s", wheres[0], others, message)
        for study in plan.acoustic_studies():
            for housing in plan.study_housings(study):
                plan.acoustic_bands(study, housing)
        for study, st in studies.items():
            for family in {"mesh", "torque_sweep"} & set(st.figures):
                plan.torque_sweep_case(study, family)
        return plan

    @property
    def warnings(self) -> list[tuple[str, str]]:
        """Every case's warnings as (case in messages, warning), in study and case order."""
        return [(case.where, w) for cases in self.cases.values() for case in cases.values()
                for w in case.warnings]

    def grouped_warnings(self) -> dict[str, list[str]]:
        """Each distinct warning -> the cases it holds for, so a baseline warning is logged once
        for the run rather than once per case."""
        out: dict[str, list[str]] = {}
        for where, message in self.warnings:
            out.setdefault(message, []).append(where)
        return out

    def case(self, study: str, name: str) -> Case:
        """One case; an unknown one is an error naming the study's cases."""
        cases = self.cases[study]
        if name not in cases:
            raise ConfigError(f"study '{study}': unknown case '{name}' "
                              f"(expected one of {sorted(cases)})")
        return cases[name]

    def first(self, study: str) -> Case:
        """The study's first case (whose housing the study's housing figures show)."""
        return next(iter(self.cases[study].values()))

    @functools.cached_property
    def housings(self) -> dict[str, Case]:
        """Housing key -> the first case on that housing (its parameters are the housing's)."""
        out: dict[str, Case] = {}
        for cases in self.cases.values():
            for case in cases.values():
                out.setdefault(case.housing_key, case)
        return out

    def convergence_housing(self, config: Mapping) -> str | None:
        """Key of the baseline config's housing (the default carrier), whose modal convergence
        the report shows, when a study builds its FE modes and it is the parametric housing (a
        user's own is checked by its user, at the sizes of their choice); None otherwise."""
        base = Case("baseline", "baseline", {k: v for k, v in config.items() if k != "run"})
        built = {h for s, st in self.studies.items() if set(st.figures) & MODAL_PARTS
                 for h in self.study_housings(s)}
        if base.housing_key in built and base.params["housing"]["source"] == "parametric":
            return base.housing_key
        return None

    def study_housings(self, study: str) -> list[str]:
        """Keys of the housings the study's cases run on."""
        return list(dict.fromkeys(c.housing_key for c in self.cases[study].values()))

    def acoustic_studies(self) -> list[str]:
        """Studies whose figures include the acoustics family (or an operating map's)."""
        return [s for s, study in self.studies.items()
                if {"acoustics", "operating_map"} & set(study.figures)]

    def study_acoustics(self, study: str, housing: str) -> Case:
        """The study's first case on ``housing`` (its acoustics are the band jobs')."""
        return next(c for c in self.cases[study].values() if c.housing_key == housing)

    def mesh_frequency_hz(self, study: str) -> float:
        """Mesh frequency of the study's first case [Hz]."""
        return mesh_frequency(self.first(study).params)

    @functools.cache
    def acoustic_bands(self, study: str, housing: str) -> tuple[dict, ...]:
        """BEM bands of a housing in a study: element size, line and map frequencies of each,
        and the study's lowest line (which sizes the ISO 3745 sphere of every band alike).

        Every case of the study on this housing must have the same spectrum lines, maps and BEM
        settings (the ATVs are shared); the map frequencies must be lines.
        """
        cases = [c for c in self.cases[study].values() if c.housing_key == housing]
        if not cases:
            raise ConfigError(f"study '{study}': no case uses housing {housing}")
        first = cases[0]
        f = case_lines(first.params).frequency_hz
        ac = first.params["acoustics"]
        for c in cases[1:]:
            other = case_lines(c.params).frequency_hz
            if other.shape != f.shape or not np.allclose(other, f, rtol=0.0, atol=1e-6):
                raise ConfigError(
                    f"study '{study}': cases '{first.name}' and '{c.name}' share housing "
                    f"{housing} but their acoustics.spectrum lines differ ({f.size} vs "
                    f"{other.size} lines); the cases of one housing must have the same lines")
            for key in ("maps", "bem", "sound_speed", "elements_per_wavelength"):
                if c.params["acoustics"][key] != ac[key]:
                    raise ConfigError(
                        f"study '{study}': cases '{first.name}' and '{c.name}' share housing "
                        f"{housing} but their acoustics.{key} differ; expected the same values")
        maps = []
        for fm in ac["maps"]["frequencies_hz"]:
            hit = np.flatnonzero(np.isclose(f, fm, rtol=0.0, atol=1e-6))
            if hit.size == 0:
                raise ConfigError(
                    f"study '{study}': acoustics.maps.frequencies_hz = {fm}: expected a line of "
                    f"the spectrum ({f.min():g}-{f.max():g} Hz, {f.size} lines)")
            maps.append(float(f[hit[0]]))
        bands = frequency_bands(f, ac["sound_speed"], ac["elements_per_wavelength"],
                                ac["bem"]["max_element_size"], ac["bem"]["band_ratio"])
        return tuple(
            {"element_size": float(size),
             "frequencies_hz": [float(x) for x in f[index]],
             "lowest_line_hz": float(f.min()),
             "map_frequencies_hz": [m for m in maps
                                    if np.any(np.isclose(f[index], m, rtol=0.0, atol=1e-6))]}
            for size, index in bands)

    def band_memory_mb(self, study: str, housing: str, band: int) -> int:
        """Memory of a BEM band job [MB]: its dense complex matrices of the skin's vertices."""
        size = self.acoustic_bands(study, housing)[band]["element_size"]
        n_vertices = SKIN_VERTICES_AT_REFERENCE * (REFERENCE_ELEMENT_SIZE / size) ** 2
        return int(BEM_BASE_MEMORY_MB + BEM_DENSE_MATRICES * 16 * n_vertices**2 / 1e6)

    def pinion_teeth(self, study: str) -> int:
        """Pinion teeth of the study's first case."""
        p = self.first(study).params
        return p["gear_sets"][p["gear_set"]]["pinion"]["teeth"]

    def clearances_mm(self, study: str) -> list[float]:
        """Bearing axial clearance of each case [mm] (the ch4 preload figures' abscissa)."""
        return [c.params["bearings"]["axial_clearance_mm"] for c in self.cases[study].values()]

    def mesh_cases(self, study: str) -> dict[str, dict]:
        """Mesh model, mesh points and torque [N m] of each case (the ch2 mesh figures)."""
        return {name: {"model": c.params["mesh"]["model"],
                       "points": c.params["dynamics"]["nonlinear"]["mesh_points"],
                       "torque": c.params["operating"]["torque"]}
                for name, c in self.cases[study].items()}

    def torque_sweep_case(self, study: str, family: str = "torque_sweep") -> Case:
        """The study's first loaded-TCA case, whose k_m(T) sweep the torque-sweep figures show
        (the ``family`` asking for it, for the message when there is none)."""
        for case in self.cases[study].values():
            if case.params["mesh"]["model"] == "ltca":
                return case
        raise ConfigError(f"study '{study}': the {family.replace('_', '-')} figures need a case "
                          "with mesh.model 'ltca'")
