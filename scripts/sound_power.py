"""Sound power spectra of one case by ISO 3745 (rule sound_power), with the intensity cross-check.

Reads the microphone pressures written by bem_radiation and writes L_W (dB) and L_WA (dB(A))
per analysis frequency, and, at the map frequencies, the ISO level beside the levels of the
surface-intensity power and of the far-field sphere integral.
"""

import logging

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.acoustics.sound_power import iso3745_sound_power_level, power_level_db, total_level_db

log = logging.getLogger("sound_power")


def main(radiation_path: str, spectrum_path: str, check_path: str, acoustics: dict) -> None:
    """Write the sound power spectrum (CSV) and the cross-check table (CSV) of one case.

    Parameters
    ----------
    radiation_path : str
        NPZ of bem_radiation (frequencies, microphone_pressure, map_frequencies, intensity_power,
        far_field_power).
    spectrum_path : str
        Output CSV: frequency_hz, lw_db, lwa_dba.
    check_path : str
        Output CSV: frequency_hz, lw_iso_db, lw_intensity_db, lw_far_field_db.
    acoustics : dict
        Config section ``acoustics`` (sphere_radius, pressure, temperature_c).
    """
    rad = io.read_npz(radiation_path)
    f, p = rad["frequencies"], rad["microphone_pressure"]
    args = (acoustics["sphere_radius"], acoustics["pressure"], acoustics["temperature_c"])
    lw = iso3745_sound_power_level(f, p, *args, a_weighted=False)
    lwa = iso3745_sound_power_level(f, p, *args, a_weighted=True)
    io.write_csv(spectrum_path, pd.DataFrame({"frequency_hz": f, "lw_db": lw, "lwa_dba": lwa}))
    index = [int(np.argmin(np.abs(f - fm))) for fm in rad["map_frequencies"]]
    check = pd.DataFrame(
        {
            "frequency_hz": rad["map_frequencies"],
            "lw_iso_db": lw[index],
            "lw_intensity_db": power_level_db(rad["intensity_power"]),
            "lw_far_field_db": power_level_db(rad["far_field_power"]),
        }
    )
    io.write_csv(check_path, check)
    log.info("overall L_WA over %d lines: %.1f dB(A)\n%s", f.size, total_level_db(lwa), check.to_string())


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.input.radiation, snakemake.output.spectrum, snakemake.output.check, snakemake.params.acoustics)  # noqa: F821
