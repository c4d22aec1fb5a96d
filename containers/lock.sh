#!/usr/bin/env bash
# Record the exact package versions of the tested environment (.venv) for the container builds.
set -euo pipefail
cd "$(dirname "$0")/.."
{
  echo "# Exact versions of every package the tests passed with (pip freeze of .venv, Python 3.11)."
  echo "# The container definitions install with these constraints. Regenerate: containers/lock.sh"
  .venv/bin/pip freeze --exclude-editable
} > containers/constraints.txt
