#!/usr/bin/env bash
# Fingerprints of a fixed set of runs: every heuristic (fixed:NAME), the
# random and MAB controllers (every selection, decision and UCB reading),
# every preset, a robot failure, radio loss. Prints one line per output
# file: "<run> <file> <sha256>". A refactoring that claims to leave the
# runs unchanged must leave these lines unchanged:
#
#   tools/run_fingerprints.sh build/release/sim_host/swarmhh-sim > /tmp/now.txt
#   diff tests/golden/run_fingerprints.txt /tmp/now.txt
#
# ctest runs that comparison (runs_match_fingerprints, release preset). A
# change meant to alter runs rewrites the file with the first command and
# says so in its commit.
set -euo pipefail
sim=${1:?usage: run_fingerprints.sh SWARMHH_SIM}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

runs=(
  # name | flags
  "h0_gaps|--scenario gaps --controller fixed:bridging_h --seconds 600 --seed 1"
  "h1_gaps|--scenario gaps --controller fixed:sweeping --seconds 600 --seed 1"
  "h1_obstacles|--scenario obstacles --controller fixed:sweeping --seconds 600 --seed 2"
  "h2_obstacles|--scenario obstacles --controller fixed:exploring --seconds 600 --seed 1"
  "h3_empty|--scenario empty --controller fixed:flocking --seconds 600 --seed 1"
  "h4_obstacles|--scenario obstacles --controller fixed:circling --seconds 600 --seed 1"
  "h5_gaps|--scenario gaps --controller fixed:raster_h --seconds 600 --seed 1"
  "h6_gaps_obstacles|--scenario gaps_obstacles --controller fixed:raster_v --seconds 600 --seed 1"
  "h7_obstacles|--scenario obstacles --controller fixed:neighbourhood --seconds 600 --seed 1"
  "h8_gaps|--scenario gaps --controller fixed:bridging_v --seconds 600 --seed 1"
  "h8_gaps_s2|--scenario gaps --controller fixed:bridging_v --seconds 600 --seed 2"
  "random9_gaps_obstacles|--scenario gaps_obstacles --controller random:9 --seconds 600 --seed 3"
  "random_list_dynamic|--scenario dynamic_obstacles --controller random:exploring,circling,sweeping --seconds 700 --seed 3"
  "mab_default_gaps|--scenario gaps --controller mab --seconds 1200 --seed 4"
  "mab_gr_maxsum_obstacles|--scenario obstacles --controller mab:gr:maxsum:9 --seconds 1200 --seed 5"
  "mab_sr_maxmin_empty|--scenario empty --controller mab:sr:maxmin:9 --seconds 1200 --seed 6"
  "mab_ucb_all_random|--scenario random --controller mab:rw:vote:9:ucb=all:gamma=0.5 --seconds 1200 --seed 7"
  "mab_set5_fail_loss|--scenario gaps --controller mab:rw:maxsum:5 --seconds 600 --seed 8 --fail 2@300 --radio-loss 0.2"
  "mab_v2_obstacles|--scenario obstacles --controller mab:rw:vote:9:readings=v2 --seconds 600 --seed 10"
  "mab_10_robots|--scenario gaps_obstacles --robots 10 --controller mab:gr:vote:8 --seconds 500 --seed 9"
  "none_empty|--scenario empty --controller none --seconds 200 --seed 1"
)
for entry in "${runs[@]}"; do
  name=${entry%%|*}
  flags=${entry#*|}
  # shellcheck disable=SC2086
  "$sim" $flags --image-px 200 --snapshot 150 --trajectories --quiet --out "$work/$name" >/dev/null
  (cd "$work/$name" && for f in $(ls | sort); do
     printf '%s %s %s\n' "$name" "$f" "$(sha256sum "$f" | cut -d' ' -f1)"
   done)
done
