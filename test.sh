#!/usr/bin/env bash
# Run the whole test suite (unit, validation, integration) in the project's environment.
set -euo pipefail
cd "$(dirname "$0")"
[ -x .venv/bin/python ] || ./setup.sh
exec .venv/bin/python -m pytest "$@"
