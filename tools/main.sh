#!/usr/bin/env bash
# The main job: install what is missing, build the optimised host tree and
# the Cortex-M4 images, boot the MAB and the Q smoke images under QEMU
# (mps2-an386) showing what the firmware reports over semihosting, then run
# a 600 s simulator demo (five robots with the MAB hyper-heuristic --
# Roulette Wheel selection, voting, the nine heuristics -- on the gaps
# preset) that writes metrics, a telemetry log and pictures into runs/demo,
# replacing an earlier demo whole.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/install_deps.sh

for p in release cortex-m4; do
  echo "=== configure and build: $p"
  cmake --preset "$p"
  cmake --build --preset "$p"
done

for image in build/cortex-m4/hal/board/mps2_an386/swarmhh_smoke{,_q}.elf; do
  echo "=== run: $image under qemu-system-arm -M mps2-an386"
  timeout 60 qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none -nic none \
    -semihosting-config enable=on,target=native -kernel "$image"
done

echo "=== run: a 600 s simulator demo into runs/demo"
build/release/sim_host/swarmhh-sim --scenario gaps --robots 5 --controller mab:rw:vote:9 \
  --seconds 600 --seed 1 --snapshot 120,300 --trajectories --replay-trace --replace --out runs/demo
tools/swarmhh-view runs/demo
ls -l runs/demo
