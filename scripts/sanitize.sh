#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/):
# any sanitizer report aborts the test that caused it (-fno-sanitize-recover=all).
set -euo pipefail
cd "$(dirname "$0")/.."
MFP_BUILD_DIR=${MFP_BUILD_DIR:-build-asan} bash scripts/test.sh -DMFP_SANITIZE=ON -DMFP_BUILD_BENCH=OFF
