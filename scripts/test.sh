#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds, runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh "$@"
ctest --test-dir "${MFP_BUILD_DIR:-build}" --output-on-failure -j"${MFP_JOBS:-2}"
