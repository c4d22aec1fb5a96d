"""Shared figure style and saving: PNG and PDF, with the plotted data beside them as CSV."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from .. import io  # noqa: E402

STYLE = {
    "figure.dpi": 150, "savefig.dpi": 200, "font.size": 9, "axes.grid": True,
    "grid.alpha": 0.3, "axes.spines.top": False, "axes.spines.right": False,
    "legend.frameon": False, "lines.linewidth": 1.2,
}


def figure(nrows: int = 1, ncols: int = 1, width: float = 6.5, height: float = 3.5, **kw):
    """A new figure in the house style (sizes in inches, for a journal column pair)."""
    with plt.rc_context(STYLE):
        return plt.subplots(nrows, ncols, figsize=(width, height), constrained_layout=True,
                            squeeze=False, **kw)


def save(fig, png_path: str | Path, data: pd.DataFrame) -> None:
    """Save ``fig`` as PNG and PDF (same stem) and ``data`` as CSV beside them, atomically."""
    png = Path(png_path)
    for path in (png, png.with_suffix(".pdf")):
        with io.atomic_path(path) as tmp:
            fig.savefig(tmp, format=path.suffix[1:])
        # the PDF keeps the PNG's constrained layout (the most expensive part of a draw; the
        # two renderers measure the same text to within a point fraction)
        fig.set_layout_engine("none")
    io.write_csv(png.with_suffix(".csv"), data)
    plt.close(fig)


def figure_paths(outputs) -> dict[str, str]:
    """Figure name -> PNG path from a figure rule's named outputs (PDF and CSV lists left out)."""
    return {k: v for k, v in outputs.items() if k not in ("pdf", "csv")}
