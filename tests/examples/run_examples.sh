#!/usr/bin/env bash
# Runs every scenario file in examples/ for 120 simulated seconds with the
# MAB controller and checks each run finished whole (exit 0, complete.json).
#   tests/examples/run_examples.sh SWARMHH_SIM EXAMPLES_DIR
set -euo pipefail
sim=${1:?usage: run_examples.sh SWARMHH_SIM EXAMPLES_DIR}
dir=${2:?usage: run_examples.sh SWARMHH_SIM EXAMPLES_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
n=0
for f in "$dir"/*.toml; do
  name=$(basename "$f" .toml)
  if ! "$sim" --scenario "$f" --controller mab --seconds 120 --quiet --out "$work/$name" >"$work/$name.log" 2>&1; then
    echo "FAIL $f:"; cat "$work/$name.log"; exit 1
  fi
  [[ -f "$work/$name/complete.json" ]] || { echo "FAIL $f: no complete.json"; exit 1; }
  echo "ok   $f: $(tail -1 "$work/$name.log")"
  n=$((n + 1))
done
(( n > 0 )) || { echo "FAIL: no scenario file in $dir"; exit 1; }
echo "$n example(s) ran"
