#!/usr/bin/env bash
# The fresh-machine promise: clones this repository (its committed HEAD) into a clean
# folder and runs there, in order and exactly as written, the commands of the README's
# "Set-up: two commands" section (every line of its code blocks).
# Usage: bash scripts/readme-commands.sh [folder to clone into; default a new temporary one]
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-$(mktemp -d)/mfp}
git clone --quiet . "$target"
mapfile -t commands < <(awk '
  /^## / { in_setup = ($0 ~ /^## Set-up: two commands/) }
  in_setup && /^```/ { in_block = !in_block; next }
  in_setup && in_block && NF { print }
' README.md)
if [ ${#commands[@]} -ne 2 ]; then
  echo "readme-commands: expected the two set-up commands in README.md, found ${#commands[@]}" >&2
  exit 1
fi
cd "$target"
for c in "${commands[@]}"; do
  echo "readme-commands: in $target: $c"
  bash -c "$c"
done
echo "readme-commands: both README commands passed in a fresh clone ($target)"
