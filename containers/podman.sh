#!/usr/bin/env bash
# podman with the project's one configuration (containers/podman/): runc, explicit default ulimits,
# one image store. Every build and run of the images goes through it: containers/podman.sh run ...
# AXLEWHINE_IMAGE_STORE=<folder> puts the store (and podman's run-time state) in that folder
# instead, e.g. an empty one to time a build as on a new machine without emptying the real store
# (benchmarks/bench_containers.py --cold); every call of one build or test run must see the same.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export CONTAINERS_CONF="$here/podman/containers.conf"
export CONTAINERS_STORAGE_CONF="$here/podman/storage.conf"
store=()
if [ -n "${AXLEWHINE_IMAGE_STORE:-}" ]; then
  store=(--root "$AXLEWHINE_IMAGE_STORE/storage" --runroot "$AXLEWHINE_IMAGE_STORE/run"
         --tmpdir "$AXLEWHINE_IMAGE_STORE/libpod")
fi
exec podman "${store[@]}" "$@"
