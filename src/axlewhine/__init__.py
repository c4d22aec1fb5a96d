"""axlewhine: an open pipeline for the vibration and noise of hypoid-geared vehicle axles.

The package holds the physics only; the Snakemake workflow calls it through thin scripts.
All functions take and return SI units (m, kg, s, N, rad, Pa); frequencies are in Hz.
"""

__version__ = "0.1.0"
