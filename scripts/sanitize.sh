#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/):
# any sanitizer report aborts the test that caused it (-fno-sanitize-recover=all).
set -euo pipefail
cd "$(dirname "$0")/.."
# MPI's and PETSc's one-time allocations are not mfp's leaks (scripts/lsan.supp).
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
MFP_SKIP_EXAMPLES=1 MFP_BUILD_DIR=${MFP_BUILD_DIR:-build-asan} bash scripts/test.sh -DMFP_SANITIZE=ON -DMFP_BUILD_BENCH=OFF
