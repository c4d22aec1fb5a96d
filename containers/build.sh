#!/usr/bin/env bash
# Build the images with podman and no container registry: a Debian bookworm base (debootstrap,
# imported unless already present), a Python 3.11 base standing in for python:3.11-slim
# (Dockerfile.python), then the family images from their Dockerfiles (default: core fem bem all),
# each on the dependency stage (--target deps, tagged <image>-deps) of the family named in ON: the
# Dockerfiles stand alone (BASE python:3.11-slim), but stacked here the images share the core's
# dependency layers and pip installs only what a family adds; a family's dependency stage holds
# no project source, so an edit of the source rebuilds only the last layers of each image.
# The build machine's CA certificates reach pip during the build only: a read-only mount over the
# base's CA bundle in each family build, so no layer holds them. Every call uses containers/podman.sh.
# Prints one line per image: "built <image> <seconds> s <size> MB".
# Usage (as root, from anywhere): containers/build.sh [family ...]
set -euo pipefail
cd "$(dirname "$0")/.."
podman=containers/podman.sh
DEBIAN_IMAGE=localhost/axlewhine-debian:bookworm
PYTHON_IMAGE=localhost/axlewhine-python:3.11
MIRROR=${DEBIAN_MIRROR:-http://deb.debian.org/debian}
CA=${BUILD_CA_BUNDLE:-/etc/ssl/certs/ca-certificates.crt}
declare -A ON=([core]=python [fem]=core [bem]=core [all]=fem)
requested=("$@")
[ ${#requested[@]} -gt 0 ] || requested=(core fem bem all)
families=()
with_bases() {  # family: append it after the images it is built on
  [ "$1" = python ] && return
  [ -n "${ON[$1]:-}" ] || { echo "build.sh: no family '$1' (core, fem, bem, all)" >&2; exit 2; }
  with_bases "${ON[$1]}"
  [[ " ${families[*]} " == *" $1 "* ]] || families+=("$1")
}
for family in "${requested[@]}"; do with_bases "$family"; done
image_of() { echo "localhost/axlewhine-$1"; }
deps_of() { if [ "$1" = python ]; then echo "$PYTHON_IMAGE"; else echo "$(image_of "$1")-deps"; fi; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

report() {  # image, start time [s]
  local size
  size=$($podman image inspect --format '{{.Size}}' "$1")
  echo "built $1 $(($(date +%s) - $2)) s $((size / 1000000)) MB"
}

start=$(date +%s)
if ! $podman image exists "$DEBIAN_IMAGE"; then
  debootstrap --variant=minbase bookworm "$work/rootfs" "$MIRROR" >"$work/debootstrap.log" \
    || { tail -20 "$work/debootstrap.log" >&2; exit 1; }
  rm -rf "$work"/rootfs/var/cache/apt/archives/*.deb "$work"/rootfs/var/lib/apt/lists/*
  tar -C "$work/rootfs" -c . | $podman import --change 'CMD ["/bin/bash"]' - "$DEBIAN_IMAGE" >/dev/null
  rm -rf "$work/rootfs"
fi
report "$DEBIAN_IMAGE" "$start"

build() {  # image, podman build options (the Dockerfile's -f among them)...
  local image=$1
  shift
  $podman build --quiet --pull=never --network=host --layers -t "$image" "$@" . >/dev/null
}

start=$(date +%s)
build "$PYTHON_IMAGE" -f containers/Dockerfile.python --build-arg "DEBIAN=$DEBIAN_IMAGE"
report "$PYTHON_IMAGE" "$start"
for family in "${families[@]}"; do
  start=$(date +%s)
  options=(-f "containers/Dockerfile.$family" --build-arg "BASE=$(deps_of "${ON[$family]}")"
           -v "$CA:/etc/ssl/certs/ca-certificates.crt:ro")
  build "$(deps_of "$family")" "${options[@]}" --target deps
  build "$(image_of "$family")" "${options[@]}"
  report "$(image_of "$family")" "$start"
done
