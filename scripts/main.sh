#!/usr/bin/env bash
# The main job of the README: installs what is missing, builds, and runs the adaptive loop
# on the L-shaped benchmark, printing its convergence table.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/app/mfp adapt cases/benchmarks/lshape.yaml -o out/lshape --baseline
