"""Figures of the housing forced response: the pinion-nose accelerance FRF of a housing, its
modal density against the mesh harmonics, and the nose acceleration of each case at its
spectrum lines.

Each function draws one figure and saves PNG, PDF and CSV (the plotted data).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .style import figure, save

AXES = ("x", "y", "z")


def _mark_modes(ax, mode_frequencies_hz: np.ndarray, top_hz: float) -> None:
    """Housing natural frequencies as ticks along the bottom of an axis."""
    f = mode_frequencies_hz[mode_frequencies_hz <= top_hz]
    ax.plot(f, np.zeros_like(f), "|", color="0.3", ms=9, mew=1.0,
            transform=ax.get_xaxis_transform(), clip_on=False, label="housing modes")


def _mark_harmonics(ax, mesh_hz: float, top_hz: float) -> None:
    """Mesh harmonics n f_m as dashed lines, labelled n x at the top."""
    for n in range(1, int(top_hz // mesh_hz) + 1):
        ax.axvline(n * mesh_hz, color="C7", ls="--", lw=0.7)
        ax.text(n * mesh_hz, 1.0, f"{n}x", transform=ax.get_xaxis_transform(), ha="center",
                va="bottom", fontsize=7, color="C7")


def nose_frf(frequencies_hz: np.ndarray, accelerance: np.ndarray, input_labels: list[str],
             mode_frequencies_hz: np.ndarray, mesh_frequency_hz: float, path: str) -> None:
    """Pinion-nose accelerance per unit force at each bearing seat, one panel per force
    direction (fixed frame), with the mesh harmonics and the housing modes marked.

    Parameters
    ----------
    frequencies_hz : ndarray, shape (n_f,)
        Frequencies [Hz].
    accelerance : ndarray, shape (n_f, 3, 12)
        Nose acceleration (x, y, z) per unit force, inputs bearing 1-4 x (x, y, z) (m/s^2/N).
    input_labels : list of str
        The 12 input names (``bearing_<k>_u<d>``).
    mode_frequencies_hz : ndarray
        Housing natural frequencies [Hz].
    mesh_frequency_hz : float
        Mesh frequency at the operating speed [Hz].
    path : str
        PNG path.
    """
    magnitude = np.linalg.norm(accelerance, axis=1)        # |a| over the nose directions
    top = float(frequencies_hz[-1])
    fig, axes = figure(3, 1, width=6.5, height=7.0, sharex=True)
    for d, ax in enumerate(axes[:, 0]):
        for k in range(4):
            ax.semilogy(frequencies_hz, magnitude[:, 3 * k + d], color=f"C{k}",
                        label=f"bearing {k + 1}")
        _mark_harmonics(ax, mesh_frequency_hz, top)
        _mark_modes(ax, mode_frequencies_hz, top)
        ax.set_ylabel(f"|a_nose| / F_{AXES[d]} [m/s$^2$/N]")
        ax.set_ylim(bottom=1e-4 * magnitude.max())   # decades below the peaks: the quasi-static rise
    axes[0, 0].legend(ncol=5, loc="lower right", fontsize=7)
    axes[-1, 0].set_xlabel("frequency [Hz]")
    axes[-1, 0].set_xlim(0.0, top)
    fig.suptitle(f"Pinion-nose accelerance per unit seat force ({mesh_frequency_hz:g} Hz mesh "
                 "harmonics dashed, housing modes as ticks)", fontsize=8)
    data = pd.DataFrame({"frequency_hz": frequencies_hz,
                         **{f"{label}_m_s2_per_N": magnitude[:, j]
                            for j, label in enumerate(input_labels)}})
    save(fig, path, data)


def modal_density(mode_frequencies_hz: np.ndarray, top_hz: float, mesh_frequency_hz: float,
                  path: str, band_hz: float = 250.0) -> None:
    """Housing modes per ``band_hz`` band up to ``top_hz`` [Hz], with the mesh harmonics of the
    study's operating point (``mesh_frequency_hz`` [Hz]) marked: where the harmonics meet
    clustered modes.

    Parameters
    ----------
    mode_frequencies_hz : ndarray
        Natural frequencies of the housing [Hz].
    top_hz, mesh_frequency_hz, band_hz : float
        Top of the band [Hz], mesh frequency [Hz], histogram band width [Hz].
    path : str
        PNG path (PDF and CSV beside it).
    """
    edges = np.arange(0.0, top_hz + 0.5 * band_hz, band_hz)
    counts, _ = np.histogram(mode_frequencies_hz, bins=edges)
    fig, axes = figure(width=6.5, height=3.0)
    ax = axes[0, 0]
    ax.bar(edges[:-1], counts, width=band_hz, align="edge", color="0.55", edgecolor="k", lw=0.4)
    _mark_harmonics(ax, mesh_frequency_hz, top_hz)
    _mark_modes(ax, mode_frequencies_hz, top_hz)
    ax.set_xlim(0.0, top_hz)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(f"housing modes per {band_hz:g} Hz")
    per_khz = np.histogram(mode_frequencies_hz, bins=np.arange(0.0, top_hz + 500.0, 1000.0))[0]
    ax.set_title("Housing modal density; per kHz: " + ", ".join(str(int(n)) for n in per_khz),
                 fontsize=9, pad=12)
    save(fig, path, pd.DataFrame({"band_low_hz": edges[:-1], "band_high_hz": edges[1:],
                                  "n_modes": counts}))


def nose_acceleration(responses: dict[str, dict[str, np.ndarray]],
                      mode_frequencies_hz: np.ndarray, path: str) -> None:
    """Pinion-nose acceleration of every case at its spectrum lines.

    Parameters
    ----------
    responses : dict of str to dict
        Per case: ``frequencies_hz``, ``orders``, ``mesh_frequency_hz`` (n_l,) and
        ``nose_acceleration`` (n_l, 3) complex [m/s^2], as in ``response.npz``.
    mode_frequencies_hz : ndarray
        Housing natural frequencies [Hz].
    path : str
        PNG path.
    """
    fig, axes = figure(width=6.5, height=3.4)
    ax = axes[0, 0]
    rows, top = [], 0.0
    for i, (case, r) in enumerate(responses.items()):
        f = np.asarray(r["frequencies_hz"])
        a = np.abs(np.asarray(r["nose_acceleration"]))
        total = np.linalg.norm(a, axis=1)
        sparse = f.size < 30                      # harmonics at one speed, not a sweep
        ax.semilogy(f, total, "o" if sparse else "-", ms=5, color=f"C{i}", label=case)
        if sparse:
            for fj, tj, n in zip(f, total, r["orders"]):
                ax.annotate(f"{n}", (fj, tj), textcoords="offset points", xytext=(0, 4),
                            ha="center", fontsize=7, color=f"C{i}")
        top = max(top, float(f.max()))
        rows.append(pd.DataFrame({"case": case, "frequency_hz": f, "order": r["orders"],
                                  "mesh_frequency_hz": r["mesh_frequency_hz"],
                                  **{f"a_{AXES[d]}_m_s2": a[:, d] for d in range(3)},
                                  "a_m_s2": total}))
    _mark_modes(ax, np.asarray(mode_frequencies_hz), 1.05 * top)
    ax.set_xlim(0.0, 1.05 * top)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("|a_nose| [m/s$^2$]")
    ax.set_title("Pinion-nose acceleration at the spectrum lines (labels: TE order; ticks: "
                 "housing modes)", fontsize=9)
    ax.legend(ncol=3, fontsize=7)
    save(fig, path, pd.concat(rows))
