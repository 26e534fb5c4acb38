"""Collect a run's replay data (telemetry.lcmlog, metrics.json, replay.json)
and write it with the viewer's script and style into RUN_DIR/replay.html.

Exit status: 0 written; 2 not a finished run (no complete.json, metrics.json
or telemetry.lcmlog) or a log that does not read whole; 1 setup problems
(no lcm module, no generated types)."""
import argparse
import json
import os
import sys

from swarmhh_log import reader

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
TYPES_DIRS = [os.path.join(ROOT, "build", p, "python") for p in ("release", "host")]
LED_NAMES = ["off", "red", "green", "blue", "yellow", "white"]  # hal.h's hal_led_t order


def heuristic_names(ids):
    """{id: name} for the repository ids the log holds: the firmware's own names through the
    swarmhh package when it is importable, else H<id>."""
    try:
        from swarmhh import _core
        return {i: _core.heuristic_label(i) for i in ids}
    except ImportError:
        return {i: f"H{i}" for i in ids}


def collect(run_dir, types_dir):
    metrics = json.load(open(os.path.join(run_dir, "metrics.json")))
    cfg = metrics["config"]
    n = cfg["robots"]
    types = reader.load_types(types_dir)
    poses = [[] for _ in range(n)]
    leds = [[] for _ in range(n)]
    heur = [[] for _ in range(n)]
    rewards = [[] for _ in range(n)]
    decisions = []
    for m in reader.read(os.path.join(run_dir, "telemetry.lcmlog"), types):
        f = dict(m.fields)
        i = (m.robot_id or 0) - 1
        if not 0 <= i < n:
            continue
        t = m.time_ms / 1000.0
        if m.channel == "SWARMHH_POSE":
            poses[i].append([t, round(f["x_m"], 4), round(f["y_m"], 4), round(f["heading_rad"], 4)])
        elif m.channel == "SWARMHH_LED":
            leds[i].append([t, int(f["colour"])])
        elif m.channel == "SWARMHH_HEURISTIC":
            heur[i].append([t, int(f["heuristic"]), bool(f["locked"])])
        elif m.channel == "SWARMHH_REWARD":
            rewards[i].append([t, float(f["reward"])])
        elif m.channel == "SWARMHH_DECISION":
            decisions.append([t, i, int(f["heuristic"])])
    ids = sorted({h[1] for hs in heur for h in hs} | {d[2] for d in decisions})
    names = heuristic_names(ids)
    intervals = metrics.get("intervals", [])
    team = [[0.0, 0.0]] + [[iv["end_s"], iv["team"]["cleaned_total_m2"]] for iv in intervals]
    msgs = [[[iv["end_s"], r["msgs_sent"]] for iv in intervals for r in iv["robots"] if r["robot"] == k + 1]
            for k in range(n)]
    usage = [[iv["end_s"], [r["heuristic"] for r in iv["robots"]]] for iv in intervals]
    trace = None
    trace_path = os.path.join(run_dir, "replay.json")
    if os.path.isfile(trace_path):
        trace = json.load(open(trace_path))
    layout = metrics.get("layout") or {}
    return {
        "title": f"{cfg['scenario'].get('name', '?') if isinstance(cfg['scenario'], dict) else cfg['scenario']}"
                 f" | {cfg['controller']} | seed {cfg['seed']} | {n} robots",
        "seconds": cfg["seconds"], "robots": n,
        "arena": layout.get("arena", {"width_m": 20.0, "height_m": 20.0}),
        "gaps": [[g["lo_m"], g["hi_m"]] for g in layout.get("gaps", [])],
        "gap_orientation": layout.get("gap_orientation", "vertical"),
        "robot_radius_m": cfg.get("geometry", {}).get("radius_m", 0.3),
        "heuristics": {str(k): v for k, v in names.items()},
        "led_names": LED_NAMES,
        "poses": poses, "leds": leds, "heur": heur, "rewards": rewards, "decisions": decisions,
        "falls": metrics.get("falls", []), "team": team, "msgs": msgs, "usage": usage,
        "trace": trace,
    }


def render(data):
    js = open(os.path.join(HERE, "replay.js")).read()
    css = open(os.path.join(HERE, "replay.css")).read()
    blob = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>swarmhh replay: {data['title']}</title>
<style>{css}</style></head>
<body>
<h1 id="title"></h1>
<div id="top"><canvas id="map" width="640" height="640"></canvas>
<div id="side"><div id="legend"></div><div id="robot"></div></div></div>
<div id="controls"><button id="play">play</button>
<label>speed <select id="speed"><option>1</option><option>5</option><option selected>20</option>
<option>60</option><option>200</option></select> x</label>
<input id="scrub" type="range" min="0" max="1000" value="0"><span id="clock"></span></div>
<canvas id="cleaned" width="960" height="140"></canvas>
<canvas id="usage" width="960" height="140"></canvas>
<div id="note"></div>
<script id="replay-data" type="application/json">{blob}</script>
<script>{js}</script>
</body></html>
"""


def main(argv=None):
    p = argparse.ArgumentParser(prog="swarmhh-view", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", metavar="RUN_DIR", help="a finished swarmhh-sim --out folder")
    p.add_argument("--types", metavar="DIR", help="lcm-gen's Python types (default: build/release/python)")
    args = p.parse_args(argv)
    for f in ("complete.json", "metrics.json", "telemetry.lcmlog"):
        if not os.path.isfile(os.path.join(args.run_dir, f)):
            print(f"swarmhh-view: {args.run_dir}: no {f}: not a finished run", file=sys.stderr)
            return 2
    types_dir = args.types or next((d for d in TYPES_DIRS if os.path.isdir(os.path.join(d, reader.TYPES_PACKAGE))),
                                   TYPES_DIRS[0])
    try:
        data = collect(args.run_dir, types_dir)
    except reader.LogError as e:
        print(f"swarmhh-view: {e}", file=sys.stderr)
        return 2
    except reader.SetupError as e:
        print(f"swarmhh-view: {e}", file=sys.stderr)
        return 1
    out = os.path.join(args.run_dir, "replay.html")
    tmp = out + f".partial-{os.getpid()}"
    with open(tmp, "w") as fh:
        fh.write(render(data))
    os.replace(tmp, out)
    extra = "" if data["trace"] else " (no replay.json: no dirt map, pillars or gripper links; run with --replay-trace)"
    print(f"swarmhh-view: wrote {out}{extra}")
    return 0
