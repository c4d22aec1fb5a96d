"""Periodic mesh excitation: mesh stiffness k_m and unloaded TE eps0 over the mesh cycle, and the
static loaded TE e_L that drives the linear (mean-stiffness) model.

All are Fourier series in the mesh phase theta = N_p * (pinion roll angle), one period per
mesh cycle (convention Re(c e^{i n theta})). They come from config harmonics (pitch-cone model)
or from the condensed mesh table of the contact stage (one row per roll angle).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Mesh harmonics carried from the mesh table into the dynamics (the case layer's rotor and the
#: robustness samples take this many orders of k_m and the TE).
N_HARMONICS = 8


@dataclass(frozen=True)
class MeshExcitation:
    """k_m(theta) = k_mean (1 + Re sum_n kappa_n e^{i n theta}), eps0 = Re sum_n E_n e^{i n theta}.

    Attributes
    ----------
    pinion_teeth : int
        Mesh cycles per pinion revolution N_p.
    k_mean : float
        Mean mesh stiffness [N/m].
    stiffness_harmonics : ndarray (nh,) complex
        Relative stiffness coefficients kappa_n of orders 1..nh [-].
    te_harmonics : ndarray (nh,) complex
        Translational TE coefficients E_n of orders 1..nh along the line of action [m].
    loaded_te_harmonics : ndarray (nh,) complex, optional
        Coefficients of the static loaded TE e_L = eps0 + F / k_m(theta) (eq 2.10) [m], where the
        mean mesh force is known (a mesh table). Linearising eq 5.13 with k_m(theta) about this
        static state, the fluctuation obeys the mean-stiffness model driven by e_L, not eps0:
        the exact time-varying response differs from it only by second-order ripple terms.
    """

    pinion_teeth: int
    k_mean: float
    stiffness_harmonics: np.ndarray
    te_harmonics: np.ndarray
    loaded_te_harmonics: np.ndarray | None = None

    def __post_init__(self):
        if self.pinion_teeth < 1:
            raise ValueError(f"pinion teeth = {self.pinion_teeth}: expected >= 1")
        if not self.k_mean > 0.0:
            raise ValueError(f"mean mesh stiffness = {self.k_mean} N/m: expected > 0")
        rel = np.abs(self.stiffness_harmonics).sum()
        if rel >= 1.0:
            raise ValueError(f"mesh stiffness harmonics sum to {rel:.3f} of the mean: the stiffness "
                             "would turn negative (expected < 1)")

    @property
    def orders(self) -> np.ndarray:
        """Harmonic orders 1..nh of the TE coefficients."""
        return np.arange(1, len(self.te_harmonics) + 1)

    def _series(self, coeffs: np.ndarray, theta: np.ndarray, derivative: bool = False) -> np.ndarray:
        n = np.arange(1, len(coeffs) + 1)
        phase = np.exp(1j * np.multiply.outer(np.asarray(theta, float), n))
        c = coeffs * (1j * n) if derivative else coeffs
        return np.real(phase @ c) if len(coeffs) else np.zeros_like(np.asarray(theta, float))

    def stiffness(self, theta: np.ndarray) -> np.ndarray:
        """k_m at mesh phase theta [rad] -> [N/m]."""
        return self.k_mean * (1.0 + self._series(self.stiffness_harmonics, theta))

    def te(self, theta: np.ndarray) -> np.ndarray:
        """eps0 at mesh phase theta [rad] -> [m]."""
        return self._series(self.te_harmonics, theta)

    def te_slope(self, theta: np.ndarray) -> np.ndarray:
        """d eps0 / d theta [m/rad]; multiply by the mesh circular frequency for eps0'."""
        return self._series(self.te_harmonics, theta, derivative=True)


def harmonics_from_samples(values: np.ndarray, n_orders: int) -> tuple[float, np.ndarray]:
    """Mean and complex harmonics 1..n_orders of samples equally spaced over one period.

    Parameters
    ----------
    values : ndarray (n,)
        Samples over one mesh cycle, endpoint excluded.
    n_orders : int
        Number of harmonics to keep (at most n // 2 - 1... checked).
    """
    values = np.asarray(values, float)
    if n_orders >= len(values) // 2:
        raise ValueError(f"{n_orders} harmonics requested from {len(values)} samples per cycle: "
                         f"expected fewer than {len(values) // 2}")
    spectrum = np.fft.rfft(values) / len(values)
    return float(spectrum[0].real), 2.0 * spectrum[1:n_orders + 1]


@dataclass(frozen=True)
class SpringState:
    """Mesh springs at one mesh phase: one row per spring (tooth pair, or the single point).

    Attributes
    ----------
    h_pinion, h_gear : ndarray (P, 6)
        Mesh vectors of each spring in the pinion and gear frames [-, m].
    k : ndarray (P,)
        Spring stiffness [N/m] (zero for a pair out of contact).
    eps0 : ndarray (P,)
        Unloaded TE of each spring along its line of action [m].
    eps0_slope : ndarray (P,)
        d eps0 / d theta per radian of mesh phase [m/rad].
    """

    h_pinion: np.ndarray
    h_gear: np.ndarray
    k: np.ndarray
    eps0: np.ndarray
    eps0_slope: np.ndarray


@dataclass(frozen=True)
class SinglePointMesh:
    """Single-point mesh: one spring at the mean mesh point, k_m and eps0 from ``excitation``.

    Attributes
    ----------
    h_pinion, h_gear : ndarray (6,)
        Mean mesh vectors in the pinion and gear frames [-, m].
    excitation : MeshExcitation
    """

    h_pinion: np.ndarray
    h_gear: np.ndarray
    excitation: MeshExcitation

    @property
    def pinion_teeth(self) -> int:
        """Mesh cycles per pinion revolution."""
        return self.excitation.pinion_teeth

    def at(self, theta: float) -> SpringState:
        """The spring at mesh phase theta [rad]."""
        e = self.excitation
        return SpringState(np.asarray(self.h_pinion, float)[None], np.asarray(self.h_gear, float)[None],
                           np.atleast_1d(e.stiffness(theta)), np.atleast_1d(e.te(theta)),
                           np.atleast_1d(e.te_slope(theta)))


@dataclass(frozen=True)
class MultiPointMesh:
    """Multi-point mesh (eq 5.1-5.5): one spring per tooth pair, from one tooth's engagement.

    Pair p at pinion roll angle phi is the tooth that pair 0 is at phi + 2 pi p / N_p, so every
    spring reads the same curves of the tooth coordinate psi = phi + 2 pi p / N_p, linearly
    interpolated (zero stiffness outside the sampled engagement). The mesh phase theta (modulo
    2 pi: after one mesh cycle spring p stands for the next tooth) maps to
    phi = ``start`` + theta / N_p, as the single-point harmonics do (sample 0 at theta = 0).

    Attributes
    ----------
    pinion_teeth : int
        N_p.
    pairs : ndarray (P,) int
        Tooth-pair labels (consecutive teeth differ by 1).
    start : float
        Pinion roll angle at mesh phase 0 [rad].
    psi : ndarray (n,)
        Increasing tooth coordinate of the samples [rad].
    h_pinion, h_gear : ndarray (n, 6)
        Mesh vectors of the tooth pair [-, m].
    k : ndarray (n,)
        Pair stiffness [N/m].
    eps0 : ndarray (n,)
        Pair unloaded TE along its line of action [m].
    """

    pinion_teeth: int
    pairs: np.ndarray
    start: float
    psi: np.ndarray
    h_pinion: np.ndarray
    h_gear: np.ndarray
    k: np.ndarray
    eps0: np.ndarray

    def __post_init__(self):
        if np.any(np.diff(self.psi) <= 0.0):
            raise ValueError("multi-point mesh: tooth coordinate psi must increase")
        if np.any(self.k < 0.0):
            raise ValueError(f"multi-point mesh: pair stiffness min = {self.k.min()} N/m, expected >= 0")

    def at(self, theta: float) -> SpringState:
        """The pair springs at mesh phase theta [rad]."""
        phase = float(np.mod(theta, 2.0 * np.pi))      # springs are labelled within one mesh cycle
        psi = self.start + (phase + 2.0 * np.pi * np.asarray(self.pairs)) / self.pinion_teeth
        i = np.clip(np.searchsorted(self.psi, psi) - 1, 0, len(self.psi) - 2)
        w = (psi - self.psi[i]) / (self.psi[i + 1] - self.psi[i])
        inside = (w >= 0.0) & (w <= 1.0)
        w = np.clip(w, 0.0, 1.0)[:, None]

        def lerp(v):
            v = np.asarray(v, float).reshape(len(self.psi), -1)
            return (1.0 - w) * v[i] + w * v[i + 1]

        slope = (self.eps0[i + 1] - self.eps0[i]) / (self.psi[i + 1] - self.psi[i]) / self.pinion_teeth
        return SpringState(lerp(self.h_pinion), lerp(self.h_gear), np.where(inside, lerp(self.k)[:, 0], 0.0),
                           lerp(self.eps0)[:, 0], np.where(inside, slope, 0.0))
