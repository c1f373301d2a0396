#!/usr/bin/env bash
# Installs mfp's build dependencies from Debian's packages when any is missing (and what its
# tests use: pytest, VTK's Python reader, chromium and PIL for the report's browser test).
# Idempotent: a machine that has them all is left untouched (no network needed).
# `install-deps.sh fuzz` adds clang, libFuzzer and clang's OpenMP runtime (scripts/fuzz.sh);
# `install-deps.sh format` adds clang-format (scripts/check-source.sh); `install-deps.sh peers`
# adds FreeFEM and python3-yaml (bench/peers/freefem.sh; not needed by the build).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libspdlog-dev libfmt-dev
  libyaml-cpp-dev libmuparser-dev libnanoflann-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libceres-dev libsuitesparse-dev nlohmann-json3-dev zlib1g-dev libcgal-dev
  petsc-dev openmpi-bin
  python3-dev pybind11-dev python3-numpy python3-pytest python3-vtk9
  chromium python3-pil
)
for group in "$@"; do
  case "$group" in
    fuzz) packages+=(clang libclang-rt-14-dev libomp-dev) ;;
    format) packages+=(clang-format) ;;
    peers) packages+=(freefem++ python3-yaml) ;;
    *) echo "install-deps: unknown group '$group' (known: fuzz, format, peers)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
