#!/usr/bin/env bash
# Pictures of what each implemented heuristic does: 5 robots, two simulated
# minutes on the empty and gaps presets, trajectories drawn, into
# docs/heuristics/ with an index (issue 4's report). Needs the release build.
set -euo pipefail
cd "$(dirname "$0")/.."
sim=build/release/sim_host/swarmhh-sim
out=docs/heuristics
[ -x "$sim" ] || { echo "heuristic_pictures: build the release preset first ($sim missing)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
heuristics=(bridging_h sweeping exploring flocking circling raster_h raster_v neighbourhood bridging_v)
mkdir -p "$out"
{
  echo "# What each heuristic does"
  echo
  echo "Five robots, 120 simulated seconds, seed 1, trajectories drawn; made by \`tools/heuristic_pictures.sh\`."
  echo
  echo "| heuristic | empty | gaps |"
  echo "| --- | --- | --- |"
} > "$tmp/index.md"
for h in "${heuristics[@]}"; do
  row="| \`fixed:$h\` |"
  for p in empty gaps; do
    "$sim" --scenario "$p" --robots 5 --controller "fixed:$h" --seconds 120 --seed 1 \
      --trajectories --image-px 500 --quiet --out "$tmp/$h-$p" > /dev/null
    cp "$tmp/$h-$p/final.png" "$out/${h}_${p}.png"
    row="$row ![${h} on ${p}](${h}_${p}.png) |"
  done
  echo "$row" >> "$tmp/index.md"
done
mv "$tmp/index.md" "$out/README.md"
echo "heuristic_pictures: wrote $out/README.md and ${#heuristics[@]} x 2 pictures"
