#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/):
# any sanitizer report aborts the test that caused it (-fno-sanitize-recover=all). Leaks are
# checked at exit in every process that did not start PETSc (solver/src/petsc_solver.cpp).
set -euo pipefail
cd "$(dirname "$0")/.."
MFP_SKIP_EXAMPLES=1 MFP_BUILD_DIR=${MFP_BUILD_DIR:-build-asan} bash scripts/test.sh -DMFP_SANITIZE=ON -DMFP_BUILD_BENCH=OFF
