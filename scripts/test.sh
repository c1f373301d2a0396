#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds, runs every test, then
# builds examples/ against the installed package and runs them (scripts/examples.sh; not for
# a sanitizer build, whose libraries need the sanitizers' link flags: MFP_SKIP_EXAMPLES=1).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh "$@"
ctest --test-dir "${MFP_BUILD_DIR:-build}" --output-on-failure -j"${MFP_JOBS:-2}"
if [ "${MFP_SKIP_EXAMPLES:-0}" != 1 ]; then bash scripts/examples.sh; fi
