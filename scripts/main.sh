#!/usr/bin/env bash
# The main job of the README: installs what is missing, builds, and runs a shipped case.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/app/mfp generate cases/generator/plate-with-holes.yaml -o out/plate-with-holes
