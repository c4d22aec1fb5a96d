"""Periodic mesh excitation: mesh stiffness k_m and unloaded TE eps0 over the mesh cycle.

Both are Fourier series in the mesh phase theta = N_p * (pinion roll angle), one period per
mesh cycle (convention Re(c e^{i n theta})). They come from config harmonics (pitch-cone model)
or from the condensed mesh table of the contact stage (one row per roll angle).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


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
    """

    pinion_teeth: int
    k_mean: float
    stiffness_harmonics: np.ndarray
    te_harmonics: np.ndarray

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


def harmonics_from_entries(entries: list[dict], n_orders: int | None = None) -> np.ndarray:
    """Complex coefficients from config entries ``{order, amplitude, phase}``.

    Parameters
    ----------
    entries : list of dict
        Harmonic order (>= 1), peak amplitude [m or -], phase [rad].
    n_orders : int, optional
        Length of the result (default the highest order).
    """
    top = max((int(e["order"]) for e in entries), default=0)
    out = np.zeros(max(top, n_orders or 0), complex)
    for e in entries:
        order = int(e["order"])
        if order < 1:
            raise ValueError(f"harmonic order = {order}: expected >= 1")
        out[order - 1] += e["amplitude"] * np.exp(1j * e["phase"])
    return out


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
