#!/usr/bin/env bash
# Installs the build (build/, from scripts/build.sh) into a temporary prefix, builds
# examples/ against it with find_package(mfp) as another project would, and runs each
# example. Exit code 0 when every one builds and succeeds.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${MFP_BUILD_DIR:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S examples -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" -j"${MFP_JOBS:-2}" >/dev/null
for example in cloud solve adapt_steps; do
  echo "examples: $example"
  "$work/build/$example"
done
