"""Loading a campaign's finished, verified runs for analysis: per-interval
team performance (team.csv), per-robot heuristics (metrics.csv), consensus
times when a controller reports them, and the run's pictures.

Rows the simulator flags are read as it states them (README, "outputs"): a
row with partial = 1 (the last interval of a run whose length is not a
multiple of T, shorter than T) is left out of the per-interval series; a
robot row with failed = 1 (a --fail robot) or fallen = 1 (a robot lost into
a gap), or heuristic none, is not counted in heuristic usage: the robot runs
nothing. Runs written before those columns existed have neither and are
read as before. metrics.json's config.heuristics (the controller's set, in
its order) is each run's `heuristics`; None for runs written before it."""

from __future__ import annotations

import csv
import json
import math
import re
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import store

# Columns of team.csv that carry the time a collective decision took [s]
# (Table 7.3); none exists yet: the section appears once one does.
CONSENSUS_COLUMN = re.compile(r"^consensus(_time)?(_s)?$")
DECISION_COLUMNS = ("decisions", "agreed", "forced", "alone", "fallbacks", "apply_s")
SNAPSHOT_TIME = re.compile(r"^snapshot_(\d+)(?:\.(\d+))?s\.png$")


@dataclass
class RunData:
    run_id: str
    condition: str
    seed: int
    path: Path
    end_s: np.ndarray          # end of each interval [s]
    units: np.ndarray          # team area cleaned in each interval [unit area]
    cum_units: np.ndarray      # team area cleaned up to the end of each interval [unit area]
    falls: int
    usage: list                # per interval: Counter(heuristic -> robots)
    consensus: np.ndarray | None  # per interval [s] (NaN: no decision) or None
    snapshots: list            # [(t_s, Path)] sorted by time
    final_png: Path | None
    layout: dict = field(default_factory=dict)   # metrics.json "layout"
    dirt_initial_m2: float = math.nan
    # team.csv's group-decision columns, when it has them (the simulator's
    # sim/decision_tracker.hpp says what each counts): per interval arrays
    # "decisions", "agreed", "forced", "alone", "fallbacks" (counts) and
    # "apply_s" [s, NaN: none], and the run's "censored" and
    # "apply_censored" (its last row); None for older runs.
    decisions: dict | None = None
    heuristics: list | None = None  # metrics.json config.heuristics: the controller's set, in order

    @property
    def n_intervals(self) -> int:
        return len(self.units)


@dataclass
class CampaignData:
    out_dir: Path
    campaign: dict             # campaign.json
    plan: dict                 # plan.json
    conditions: list           # [{"id", "label", "factors", "variant"}] in design order
    runs: dict                 # condition id -> [RunData] sorted by seed
    scan: store.Scan
    simulators: list = field(default_factory=list)  # distinct simulator {path, version, sha256}

    def condition(self, cid):
        return next(c for c in self.conditions if c["id"] == cid)


def _float(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


def load_run(run_dir: Path, run_id: str, condition: str, seed: int) -> RunData:
    meta = json.loads((run_dir / "metrics.json").read_text(encoding="utf-8"))
    unit = float(meta.get("unit_area_m2") or 2.98)
    with open(run_dir / "team.csv", newline="", encoding="utf-8") as f:
        all_rows = list(csv.DictReader(f))
    rows = [r for r in all_rows if r.get("partial") != "1"]
    end_s = np.array([_float(r["end_s"]) for r in rows])
    units = np.array([_float(r["team_cleaned_units"]) for r in rows])
    cum = np.array([_float(r["team_cleaned_total_m2"]) for r in rows]) / unit
    last = all_rows[-1] if all_rows else {}  # the run's end: cumulative and end-of-run columns
    falls = int(_float(last["falls_total"])) if last.get("falls_total") else 0
    consensus = None
    if rows:
        col = next((c for c in rows[0] if CONSENSUS_COLUMN.match(c)), None)
        if col:
            consensus = np.array([_float(r[col]) for r in rows])
    decisions = None
    if rows and all(k in rows[0] for k in DECISION_COLUMNS):
        decisions = {k: np.array([_float(r[k]) for r in rows]) for k in DECISION_COLUMNS}
        decisions["censored"] = int(_float(last.get("censored")) or 0)
        decisions["apply_censored"] = int(_float(last.get("apply_censored")) or 0)
    usage = [Counter() for _ in rows]
    with open(run_dir / "metrics.csv", newline="", encoding="utf-8") as f:
        for r in csv.DictReader(f):
            if r.get("failed") == "1" or r.get("fallen") == "1" or r.get("partial") == "1" \
                    or r.get("heuristic") == "none":
                continue
            i = int(r["interval"])
            if 0 <= i < len(usage):
                usage[i][r["heuristic"]] += 1
    snaps = []
    for p in run_dir.iterdir():
        m = SNAPSHOT_TIME.match(p.name)
        if m:
            snaps.append((int(m.group(1)) + (float("0." + m.group(2)) if m.group(2) else 0.0), p))
    snaps.sort()
    final = run_dir / "final.png"
    return RunData(run_id=run_id, condition=condition, seed=seed, path=run_dir, end_s=end_s,
                   units=units, cum_units=cum, falls=falls, usage=usage, consensus=consensus,
                   snapshots=snaps, final_png=final if final.exists() else None,
                   layout=meta.get("layout") or {},
                   dirt_initial_m2=_float((meta.get("totals") or {}).get("dirt_initial_m2")),
                   decisions=decisions,
                   heuristics=(meta.get("config") or {}).get("heuristics"))


def load(out_dir) -> CampaignData:
    out_dir = Path(out_dir).resolve()
    cj, pj = out_dir / store.CAMPAIGN_JSON, out_dir / store.PLAN
    if not cj.exists() or not pj.exists():
        raise FileNotFoundError(f"{out_dir} is not a campaign folder (no {store.CAMPAIGN_JSON} / {store.PLAN}); "
                                f"run a campaign into it first")
    campaign = json.loads(cj.read_text(encoding="utf-8"))
    plan = json.loads(pj.read_text(encoding="utf-8"))

    class _R:  # the scan needs id, argv and config hash of each planned run
        def __init__(self, d):
            self.id, self.argv, self.config_hash = d["id"], d["argv"], d["config_hash"]
            self.condition, self.seed = d["condition"], d["seed"]

    planned = [_R(d) for d in plan["runs"]]
    sc = store.scan(out_dir, planned, store.Manifest(out_dir / store.MANIFEST))
    runs = {c["id"]: [] for c in campaign["conditions"]}
    sims = {}
    for r in planned:
        if r.id in sc.done:
            d = store.run_dir_of(out_dir, r.id)
            runs[r.condition].append(load_run(d, r.id, r.condition, r.seed))
            try:
                s = json.loads((d / store.RUN_JSON).read_text(encoding="utf-8"))["simulator"]
                sims[(s.get("version"), s.get("sha256"))] = s
            except (ValueError, KeyError, OSError):
                pass
    for v in runs.values():
        v.sort(key=lambda rd: rd.seed)
    return CampaignData(out_dir=out_dir, campaign=campaign, plan=plan,
                        conditions=campaign["conditions"], runs=runs, scan=sc,
                        simulators=list(sims.values()))


def matrix(runs, attr: str):
    """runs x intervals array of a per-interval attribute, NaN-padded."""
    if not runs:
        return np.zeros((0, 0))
    n = max(len(getattr(r, attr)) for r in runs)
    m = np.full((len(runs), n), np.nan)
    for i, r in enumerate(runs):
        v = getattr(r, attr)
        m[i, :len(v)] = v
    return m
