#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, AddressSanitizer + UndefinedBehaviorSanitizer) in
# build-fuzz/ and runs each for a bounded time on a copy of its seed corpus (fuzz/corpus/).
# Usage: bash scripts/fuzz.sh [seconds per target, default 60] [target ...]
# Any crash, sanitizer report, hang (20 s per input) or out-of-memory (2 GiB) fails the run;
# the input that caused it is left in build-fuzz/findings/. docs/reliability.md explains.
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${1:-60}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(case_reader generator); fi
bash scripts/install-deps.sh fuzz
dir=${MFP_FUZZ_DIR:-build-fuzz}
CXX=clang++ cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMFP_FUZZ=ON -DMFP_BUILD_TESTS=OFF \
  -DMFP_BUILD_BENCH=OFF >/dev/null
cmake --build "$dir" -j"${MFP_JOBS:-2}" --target $(printf '%s_fuzz ' "${targets[@]}")
mkdir -p "$dir/findings"
status=0
for t in "${targets[@]}"; do
  work=$(mktemp -d)
  cp fuzz/corpus/"$t"/* "$work"/
  log="$dir/findings/$t.log"
  set +e
  OMP_NUM_THREADS=1 "$dir/fuzz/${t}_fuzz" "$work" -max_total_time="$budget" -timeout=20 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$dir/findings/$t-" >"$log" 2>&1
  rc=$?
  set -e
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  corpus=$(ls "$work" | wc -l)
  if [ $rc -eq 0 ]; then
    echo "fuzz: $t: $runs executions in ${budget} s, corpus $corpus inputs, no finding"
  else
    echo "fuzz: $t: FINDING after $runs executions (exit $rc); log $log, input in $dir/findings/" >&2
    tail -40 "$log" >&2
    status=1
  fi
  rm -rf "$work"
done
exit $status
