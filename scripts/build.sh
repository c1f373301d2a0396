#!/usr/bin/env bash
# Installs what is missing, then configures and builds mfp (Release) in build/.
# Extra arguments go to CMake's configure step, e.g. -DMFP_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${MFP_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build_dir" -j"${MFP_JOBS:-2}"
