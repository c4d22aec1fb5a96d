#!/usr/bin/env bash
# Run the whole test suite (unit, validation, integration) in the project's environment, on two
# pytest-xdist workers (TEST_WORKERS=0 runs in one process); the tests of one file, and every
# test of the shared tiny run, stay on one worker, and the longest of those units start first, in
# the order tests/conftest.py gives (hence --no-loadscope-reorder); the 25 slowest are listed, so
# a CI log says where the time went. One BLAS thread per worker:
# the workflow's jobs get their rules' threads from Snakemake whatever is set here.
set -euo pipefail
cd "$(dirname "$0")"
[ -x .venv/bin/python ] || ./setup.sh
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
exec .venv/bin/python -m pytest -n "${TEST_WORKERS:-2}" --dist loadgroup --no-loadscope-reorder --durations=25 "$@"
