#!/usr/bin/env bash
# The test command: install what is missing, build the host, release and
# cortex-m4 presets, and run every test (unit tests under ASan + UBSan and
# optimised, the frame-decoder and policy-loader fuzzers, the Cortex-M4 image
# under QEMU).
set -euo pipefail
cd "$(dirname "$0")/.."

tools/install_deps.sh

presets=(host release cortex-m4)
for p in "${presets[@]}"; do
  echo "=== configure and build: $p"
  cmake --preset "$p"
  cmake --build --preset "$p"
done

log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
for p in "${presets[@]}"; do
  echo "=== test: $p"
  ctest --preset "$p" -j 2 2>&1 | tee -a "$log" || status=1
done

# One closing line over all three ctest runs.
passed=0 failed=0
while read -r _ _ _ f _ _ _ _ total; do
  failed=$((failed + f))
  passed=$((passed + total - f))
done < <(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log")
echo "=== all presets"
echo "${passed} passed, ${failed} failed"
[ "$status" -eq 0 ] && [ "$failed" -eq 0 ]
