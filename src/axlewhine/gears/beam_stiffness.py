"""Mesh stiffness estimate by beam scaling (eq 2.11-2.14).

Each tooth is a cantilever of width c (face width), height d (tooth thickness at the root) and
load distance a (from the root to the load); two teeth in series give the mesh stiffness. The
estimate scales a known mesh stiffness of one gear set (from LTCA) to another set by the ratio
of their beam factors B, with an optional load correction.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ToothBeam:
    """Cantilever dimensions of one tooth.

    Attributes
    ----------
    width : float
        c, the face width [m].
    height : float
        d, the tooth thickness at the root, in the bending direction [m].
    load_arm : float
        a, the distance from the root to the load [m].
    """

    width: float
    height: float
    load_arm: float

    def __post_init__(self):
        for name in ("width", "height", "load_arm"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"tooth beam {name} = {getattr(self, name)} m: expected > 0")

    @property
    def factor(self) -> float:
        """c d^3 / a^3 [m]."""
        return self.width * self.height ** 3 / self.load_arm ** 3


def tooth_stiffness(youngs_modulus: float, tooth: ToothBeam) -> float:
    """Cantilever tooth stiffness k = E c d^3 / (4 a^3) (eq 2.11) [N/m].

    Parameters
    ----------
    youngs_modulus : float
        E [Pa].
    tooth : ToothBeam
    """
    return youngs_modulus * tooth.factor / 4.0


def beam_factor(pinion: ToothBeam, gear: ToothBeam) -> float:
    """B of eq 2.12: the series combination of the two teeth's c d^3 / a^3 [m]."""
    p, g = pinion.factor, gear.factor
    return p * g / (p + g)


def mesh_stiffness(youngs_modulus: float, pinion: ToothBeam, gear: ToothBeam) -> float:
    """Two teeth in series, k_m = (E / 4) B (eq 2.12) [N/m]."""
    return youngs_modulus / 4.0 * beam_factor(pinion, gear)


def scaled_mesh_stiffness(known_stiffness: float, known_factor: float, target_factor: float,
                          load_correction: float = 1.0) -> float:
    """Mesh stiffness of set 2 from the known stiffness of set 1 (eq 2.13, 2.14) [N/m].

    Parameters
    ----------
    known_stiffness : float
        k_s1, the LTCA mesh stiffness of set 1 at the torque of interest [N/m].
    known_factor, target_factor : float
        Beam factors B_s1 and B_s2 [m].
    load_correction : float
        K_m1 / K'_m1: one known stiffness of set 2 over the set-1 LTCA stiffness at the same
        torque T1 (eq 2.14); 1 for eq 2.13 [-].
    """
    for name, value in (("known_stiffness", known_stiffness), ("known_factor", known_factor),
                        ("target_factor", target_factor), ("load_correction", load_correction)):
        if not value > 0.0:
            raise ValueError(f"{name} = {value}: expected > 0")
    return load_correction * known_stiffness * target_factor / known_factor
