#!/usr/bin/env bash
# The backends' agreement (docs/physics.md): every heuristic (fixed:NAME) on
# every preset, on Box2D and on ODE, SEEDS seeds of SECONDS each; prints a
# Markdown table of team area cleaned [m²] and falls per run, mean over the
# seeds, per backend, and writes every run under OUT.
#
#   tools/physics_agreement.sh build/release/sim_host/swarmhh-sim OUT [SECONDS [SEEDS [JOBS]]]
set -euo pipefail
sim=${1:?usage: physics_agreement.sh SWARMHH_SIM OUT [SECONDS [SEEDS [JOBS]]]}
out=${2:?usage: physics_agreement.sh SWARMHH_SIM OUT [SECONDS [SEEDS [JOBS]]]}
seconds=${3:-2000}
seeds=${4:-10}
jobs=${5:-1}
heuristics=(bridging_h sweeping exploring flocking circling raster_h raster_v neighbourhood bridging_v)
presets=(empty obstacles gaps gaps_obstacles dynamic_obstacles)
mkdir -p "$out"
for b in box2d ode; do
  for h in "${heuristics[@]}"; do
    for p in "${presets[@]}"; do
      for s in $(seq 1 "$seeds"); do
        d="$out/$b/$p/$h/seed-$s"
        [ -f "$d/complete.json" ] || echo "$sim --physics $b --scenario $p --controller fixed:$h --seconds $seconds --seed $s --quiet --replace --out $d"
      done
    done
  done
done | xargs -P "$jobs" -I{} sh -c '{} >/dev/null'
python3 - "$out" "$seeds" <<'PY'
import json, sys, pathlib, statistics as st
out, seeds = pathlib.Path(sys.argv[1]), int(sys.argv[2])
heuristics = "bridging_h sweeping exploring flocking circling raster_h raster_v neighbourhood bridging_v".split()
presets = "empty obstacles gaps gaps_obstacles dynamic_obstacles".split()
def totals(b, p, h):
    rows = [json.load(open(out / b / p / h / f"seed-{s}" / "metrics.json"))["totals"] for s in range(1, seeds + 1)]
    return st.mean(r["team_cleaned_m2"] for r in rows), st.mean(r["falls"] for r in rows)
print("| heuristic | preset | cleaned Box2D [m²] | cleaned ODE [m²] | ODE / Box2D | falls/run Box2D | falls/run ODE |")
print("| --- | --- | ---: | ---: | ---: | ---: | ---: |")
for h in heuristics:
    for p in presets:
        cb, fb = totals("box2d", p, h)
        co, fo = totals("ode", p, h)
        print(f"| {h} | {p} | {cb:.1f} | {co:.1f} | {co / cb:.2f} | {fb:.1f} | {fo:.1f} |")
PY
