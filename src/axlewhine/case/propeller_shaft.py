"""The propeller shaft's tube sections from ``propeller_shaft.sections`` (SI units)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import fields

from axlewhine.shafts.propeller import TubeSection

#: Keys of one entry of ``propeller_shaft.sections``: the fields of :class:`TubeSection`.
SECTION_KEYS = tuple(f.name for f in fields(TubeSection))


def tube_sections(sections: Sequence[Mapping[str, float]]) -> tuple[TubeSection, ...]:
    """Tube sections from the config's list, in order from the universal joint.

    Parameters
    ----------
    sections : sequence of mapping
        Each with ``length`` [m], ``outer_radius`` [m], ``wall_thickness`` [m], ``density``
        [kg/m^3], ``youngs_modulus`` [Pa], ``poisson_ratio`` [-].

    Returns
    -------
    tuple of TubeSection
    """
    out = []
    for i, section in enumerate(sections):
        missing = [k for k in SECTION_KEYS if k not in section]
        if missing:
            raise ValueError(f"propeller shaft section {i} lacks {missing} (needs {SECTION_KEYS})")
        out.append(TubeSection(**{k: float(section[k]) for k in SECTION_KEYS}))
    return tuple(out)
