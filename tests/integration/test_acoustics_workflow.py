"""The acoustics rules: the BEM jobs are per housing, study and band (never per case), and the
cases of one housing must share their spectrum lines and maps (a clear stop otherwise)."""

import subprocess
import sys
from pathlib import Path

from workflow_runs import job_counts, private_copy

TARGET = "results/ch6_design/figures/sound_power.png"


def dry_run(snakefile: Path, workdir: Path) -> subprocess.CompletedProcess:
    """snakemake -n of the ch6 sound power figure."""
    return subprocess.run([sys.executable, "-m", "snakemake", "-s", str(snakefile), "-d", str(workdir), "-n", TARGET],
                          capture_output=True, text=True, cwd=workdir, timeout=600)


def test_one_bem_job_per_band_for_three_cases(tmp_path):
    proc = dry_run(private_copy(tmp_path), tmp_path)
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout + proc.stderr
    jobs = job_counts(out)
    # 600-1200 Hz lies below c / (6 x 0.04 m) = 1429 Hz: one band, one BEM job for the 3 cases
    assert jobs["acoustic_transfer"] == 1 and jobs["sound_power"] == 3 and jobs["acoustics_figures"] == 1


def test_cases_of_one_housing_with_different_lines_stop_naming_the_key(tmp_path):
    snakefile = private_copy(tmp_path)
    study = tmp_path / "config/studies/ch6_design.yaml"
    study.write_text(study.read_text().replace(
        "  case2:\n", "  case2:\n    acoustics: {spectrum: {band_hz: [600.0, 1180.0]}}\n"))
    proc = dry_run(snakefile, tmp_path)
    assert proc.returncode != 0
    assert "acoustics.spectrum lines differ" in proc.stdout + proc.stderr


def test_map_frequency_off_the_lines_stops_naming_the_key(tmp_path):
    snakefile = private_copy(tmp_path)
    study = tmp_path / "config/studies/ch6_design.yaml"
    study.write_text(study.read_text().replace("frequencies_hz: [660.0, 1020.0]", "frequencies_hz: [665.0]"))
    proc = dry_run(snakefile, tmp_path)
    assert proc.returncode != 0
    assert "acoustics.maps.frequencies_hz = 665.0: expected a line" in proc.stdout + proc.stderr
