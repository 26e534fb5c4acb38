"""Campaign files (TOML or JSON): loading, validation with errors that name
the file and the key, and expansion into conditions and runs.

A campaign is scenarios x controllers x the product of a parameter grid x
seeds. Every scenario, controller and flag passes through to swarmhh-sim
unchanged; the simulator itself is asked (a dry check) whether it accepts
each condition before anything runs. The format is documented in
tools/campaign/README.md.
"""

from __future__ import annotations

import difflib
import hashlib
import itertools
import json
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from . import simulator as simmod

TOP_KEYS = {
    "name": "campaign name: letters, digits, '_', '-', '.'",
    "description": "free text shown in the report",
    "simulator": "path to swarmhh-sim (relative to the campaign file)",
    "seconds": "simulated time of each run [s]",
    "seeds": "a count N (seeds 1..N) or a list of seeds: the repetitions",
    "scenarios": "list of presets, scenario files, or {name, scenario, flags} tables",
    "controllers": "list of controller strings or {name, controller, flags} tables",
    "grid": "table: simulator flag -> list of values; runs take their product",
    "flags": "table: simulator flag -> one value, given to every run",
    "record": "table: snapshots (list of times [s]), trajectories (bool)",
    "report": "table: baseline, comparisons, intervals, improvement, usage_bin, usage_from",
}
ENTRY_KEYS = {"scenario": ("name", "scenario", "flags"), "controller": ("name", "controller", "flags")}
RECORD_KEYS = ("snapshots", "trajectories")
REPORT_KEYS = ("baseline", "comparisons", "intervals", "improvement", "usage_bin", "usage_from")
COMPARISON_KEYS = ("name", "baseline")
IMPROVEMENT_KEYS = ("name", "learner", "reference")
# Flags the campaign sets itself, with where to say them instead.
RESERVED_FLAGS = {
    "out": "the runner chooses each run's folder",
    "seed": "use the top-level 'seeds'",
    "seconds": "use the top-level 'seconds'",
    "snapshot": "use record.snapshots",
    "trajectories": "use record.trajectories",
    "quiet": "the runner always passes it",
    "help": "not a run flag",
    "version": "not a run flag",
    "scenario": "use the top-level 'scenarios'",
    "controller": "use the top-level 'controllers'",
}
NAME_RE = re.compile(r"^[A-Za-z0-9_.-]+$")
DEFAULT_INTERVAL_S = 40.0  # Table 4.2: T = 40 s, the simulator's default --interval
# Iterations of Table 4.3.
THESIS_TABLE_ITERATIONS = (5, 10, 25, 50)


class CampaignError(Exception):
    """An invalid campaign file; .errors lists every problem found."""

    def __init__(self, errors):
        self.errors = list(errors)
        super().__init__("\n".join(self.errors))


def fmt_value(v) -> str:
    """A flag value as the command line and labels spell it."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9._=+-]", "-", text)


@dataclass(frozen=True)
class Entry:
    """One scenario or controller: its label in tables, the value given to
    --scenario/--controller, extra flags, and the file key it came from."""
    label: str
    value: str
    flags: tuple  # ((flag, value), ...)
    key: str
    file_sha256: str = ""  # a scenario file's checksum (config identity)


@dataclass(frozen=True)
class Condition:
    """One cell of the campaign's design: everything but the seed."""
    index: int
    id: str           # folder name
    label: str        # "empty · fixed:exploring · robots=5"
    factors: dict     # {"scenario": label, "controller": label, grid flag: value}
    keys: dict        # factor -> file key ("scenarios[1]", "grid.robots[0]")
    argv: tuple       # flags after the binary, without --seed/--seconds/--out
    identity: tuple   # argv with scenario files replaced by their checksums

    @property
    def variant(self) -> str:
        """Everything but the scenario: the 'strategy' column of Table 4.3."""
        parts = [str(self.factors["controller"])]
        parts += [f"{k}={fmt_value(v)}" for k, v in self.factors.items()
                  if k not in ("scenario", "controller")]
        return " ".join(parts)


@dataclass(frozen=True)
class Run:
    id: str           # "<condition id>/seed-0001"
    condition: Condition
    seed: int
    argv: tuple       # flags after the binary, without --out
    config_hash: str

    def to_json(self) -> dict:
        return {"id": self.id, "condition": self.condition.id, "seed": self.seed,
                "argv": list(self.argv), "config_hash": self.config_hash}


@dataclass
class ReportSpec:
    baseline: dict = field(default_factory=dict)
    comparisons: list = field(default_factory=list)  # [{name, baseline}]: one more tested table each
    intervals: list = field(default_factory=list)
    improvement: list = field(default_factory=list)  # [{name, learner, reference}]
    usage_bin: int = 0      # intervals per heat-map bin; 0: about ten bins
    usage_from: int = 1     # first iteration (1-based) counted in the usage table


@dataclass
class Campaign:
    path: Path
    name: str
    description: str
    simulator: Path
    seconds: float
    seeds: list
    scenarios: list
    controllers: list
    grid: dict
    flags: dict
    snapshots: list
    trajectories: bool
    report: ReportSpec
    source_text: str
    conditions: list = field(default_factory=list)
    runs: list = field(default_factory=list)
    sim_info: simmod.SimulatorInfo | None = None

    @property
    def interval_s(self) -> float:
        v = self.flags.get("interval", DEFAULT_INTERVAL_S)
        return float(v)

    def normalized(self) -> dict:
        """The campaign as plain JSON (saved beside the runs; the report reads it)."""
        def entry(e):
            return {"label": e.label, "value": e.value, "flags": dict(e.flags), "key": e.key}
        return {
            "name": self.name, "description": self.description, "file": str(self.path),
            "seconds": self.seconds, "seeds": self.seeds,
            "scenarios": [entry(e) for e in self.scenarios],
            "controllers": [entry(e) for e in self.controllers],
            "grid": self.grid, "flags": self.flags,
            "record": {"snapshots": self.snapshots, "trajectories": self.trajectories},
            "report": {"baseline": self.report.baseline, "comparisons": self.report.comparisons,
                       "intervals": self.report.intervals,
                       "improvement": self.report.improvement,
                       "usage_bin": self.report.usage_bin, "usage_from": self.report.usage_from},
            "interval_s": self.interval_s,
            "conditions": [{"id": c.id, "label": c.label, "factors": c.factors,
                            "variant": c.variant} for c in self.conditions],
        }


class _Errors:
    def __init__(self, path: Path):
        self.path = path
        self.items = []

    def add(self, key: str, msg: str):
        self.items.append(f"{self.path}: {key}: {msg}" if key else f"{self.path}: {msg}")

    def check(self):
        if self.items:
            raise CampaignError(self.items)


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _is_scalar(v) -> bool:
    return isinstance(v, (str, bool)) or _is_number(v)


def _suggest(word, choices) -> str:
    close = difflib.get_close_matches(word, list(choices), n=1)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _type_name(v) -> str:
    return {bool: "boolean", int: "integer", float: "number", str: "string",
            list: "list", dict: "table"}.get(type(v), type(v).__name__)


def read_file(path: Path) -> dict:
    text = path.read_text(encoding="utf-8")
    try:
        if path.suffix == ".json":
            data = json.loads(text)
        else:
            data = tomllib.loads(text)
    except (tomllib.TOMLDecodeError, json.JSONDecodeError) as e:
        raise CampaignError([f"{path}: not valid {'JSON' if path.suffix == '.json' else 'TOML'}: {e}"])
    if not isinstance(data, dict):
        raise CampaignError([f"{path}: the top level must be a table"])
    return data


def _check_flag_name(err, key, flag, sim_flags, where_set) -> bool:
    if flag in RESERVED_FLAGS:
        err.add(key, f"--{flag} is set by the campaign: {RESERVED_FLAGS[flag]}")
    elif flag not in sim_flags:
        err.add(key, f"swarmhh-sim has no flag --{flag}{_suggest(flag, sim_flags)}")
    elif flag in where_set:
        err.add(key, f"--{flag} is already set by {where_set[flag]}")
    else:
        return True
    return False


def _check_flag_value(err, key, flag, value, sim_flags) -> bool:
    if not _is_scalar(value):
        err.add(key, f"must be a string, number or boolean, not {_type_name(value)}")
    elif sim_flags[flag] and isinstance(value, bool):
        err.add(key, f"--{flag} takes a value, not true/false")
    elif not sim_flags[flag] and not isinstance(value, bool):
        err.add(key, f"--{flag} is a switch: write true or false")
    else:
        return True
    return False


def _check_flags(err, key, table, sim_flags, where_set):
    """A {flag: value} table: known, not reserved, not set twice, right kind."""
    out = []
    if not isinstance(table, dict):
        err.add(key, f"must be a table of flag = value, not {_type_name(table)}")
        return out
    for flag, value in table.items():
        k = f"{key}.{flag}"
        if (_check_flag_name(err, k, flag, sim_flags, where_set)
                and _check_flag_value(err, k, flag, value, sim_flags)):
            out.append((flag, value))
    return out


def _flag_argv(pairs) -> list:
    argv = []
    for flag, value in pairs:
        if isinstance(value, bool):
            if value:
                argv.append(f"--{flag}")
        else:
            argv += [f"--{flag}", fmt_value(value)]
    return argv


def _entries(err, data, what, sim_flags, base_dir):
    plural = what + "s"
    raw = data.get(plural)
    out = []
    if raw is None:
        err.add(plural, f"missing: {TOP_KEYS[plural]}")
        return out
    if not isinstance(raw, list):
        err.add(plural, f"must be a list, not {_type_name(raw)}")
        return out
    if not raw:
        err.add(plural, "is empty: give at least one")
        return out
    labels = {}
    for i, item in enumerate(raw):
        key = f"{plural}[{i}]"
        flags = ()
        if isinstance(item, str):
            name, value = None, item
        elif isinstance(item, dict):
            for k in item:
                if k not in ENTRY_KEYS[what]:
                    err.add(f"{key}.{k}", f"unknown key{_suggest(k, ENTRY_KEYS[what])}; "
                                          f"allowed: {', '.join(ENTRY_KEYS[what])}")
            name, value = item.get("name"), item.get(what)
            if not isinstance(value, str) or not value:
                err.add(f"{key}.{what}", f"missing or not a non-empty string")
                continue
            if name is not None and (not isinstance(name, str) or not name):
                err.add(f"{key}.name", "must be a non-empty string")
                continue
            flags = tuple(_check_flags(err, f"{key}.flags", item.get("flags", {}), sim_flags, {}))
        else:
            err.add(key, f"must be a string or a table, not {_type_name(item)}")
            continue
        if not value.strip():
            err.add(key, "is empty")
            continue
        file_sha = ""
        label = name
        if what == "scenario" and value.endswith((".toml", ".json")):
            p = Path(value)
            if not p.is_absolute():
                p = (base_dir / p).resolve()
            if not p.is_file():
                err.add(key, f"scenario file not found: {p}")
                continue
            file_sha = simmod.file_sha256(p)
            label = label or p.stem
            value = str(p)
        label = label or value
        if label in labels:
            err.add(key, f"label '{label}' is already used by {labels[label]}; give a 'name'")
            continue
        labels[label] = key
        out.append(Entry(label=label, value=value, flags=flags, key=key, file_sha256=file_sha))
    return out


def _selector(err, key, sel, factor_values):
    """A {factor: value} table naming conditions (report.baseline etc.)."""
    if not isinstance(sel, dict) or not sel:
        err.add(key, "must be a non-empty table of factor = value "
                     f"(factors: {', '.join(factor_values)})")
        return {}
    for f, v in sel.items():
        if f not in factor_values:
            err.add(f"{key}.{f}", f"unknown factor{_suggest(f, factor_values)}; "
                                  f"factors: {', '.join(factor_values)}")
        elif not any(v == x and type(v) is type(x) or (_is_number(v) and _is_number(x) and v == x)
                     for x in factor_values[f]):
            err.add(f"{key}.{f}", f"{fmt_value(v)!r} is not one of the campaign's values: "
                                  f"{', '.join(fmt_value(x) for x in factor_values[f])}")
    return dict(sel)


def load(path, simulator=None, dry_check=True, jobs=1) -> Campaign:
    """Read, validate and expand a campaign file; raise CampaignError.

    simulator overrides the file's 'simulator' key (and $SWARMHH_SIM, and
    the release build). With dry_check, each condition is given to the
    simulator for DRY_CHECK_SECONDS; anything it refuses is an error."""
    path = Path(path).resolve()
    err = _Errors(path)
    if not path.is_file():
        raise CampaignError([f"{path}: no such file"])
    if path.suffix not in (".toml", ".json"):
        raise CampaignError([f"{path}: a campaign file ends in .toml or .json"])
    data = read_file(path)
    base_dir = path.parent

    for k in data:
        if k not in TOP_KEYS:
            err.add(k, f"unknown key{_suggest(k, TOP_KEYS)}; allowed: {', '.join(TOP_KEYS)}")

    name = data.get("name")
    if not isinstance(name, str) or not NAME_RE.match(name or ""):
        err.add("name", "missing, or not made of letters, digits, '_', '-', '.'")
    description = data.get("description", "")
    if not isinstance(description, str):
        err.add("description", "must be a string")
        description = ""

    seconds = data.get("seconds")
    if not _is_number(seconds) or seconds <= 0:
        err.add("seconds", f"missing or not a positive number ({TOP_KEYS['seconds']})")
        seconds = None

    seeds_raw = data.get("seeds")
    seeds = []
    if isinstance(seeds_raw, int) and not isinstance(seeds_raw, bool):
        if seeds_raw < 1:
            err.add("seeds", "a count must be at least 1")
        else:
            seeds = list(range(1, seeds_raw + 1))
    elif isinstance(seeds_raw, list):
        if not seeds_raw:
            err.add("seeds", "is empty: give a count or at least one seed")
        for i, s in enumerate(seeds_raw):
            if not isinstance(s, int) or isinstance(s, bool) or s < 0 or s >= 2**32:
                err.add(f"seeds[{i}]", "must be an integer in [0, 2^32)")
        if all(isinstance(s, int) for s in seeds_raw):
            dup = sorted({s for s in seeds_raw if seeds_raw.count(s) > 1})
            if dup:
                err.add("seeds", f"repeated: {dup}")
            seeds = list(seeds_raw)
    else:
        err.add("seeds", f"missing or not a count or a list ({TOP_KEYS['seeds']})")

    # The simulator: flag > file key > $SWARMHH_SIM > release build.
    if simulator is not None:
        sim_path = Path(simulator)
    elif "simulator" in data:
        if not isinstance(data["simulator"], str):
            err.add("simulator", "must be a path string")
            sim_path = simmod.default_simulator()
        else:
            sim_path = Path(data["simulator"])
            if not sim_path.is_absolute():
                sim_path = base_dir / sim_path
    else:
        sim_path = simmod.default_simulator()
    try:
        info = simmod.probe(sim_path)
    except simmod.SimulatorError as e:
        err.add("simulator", str(e))
        err.check()
        raise  # unreachable
    sim_flags = info.flags

    scenarios = _entries(err, data, "scenario", sim_flags, base_dir)
    controllers = _entries(err, data, "controller", sim_flags, base_dir)

    flags = dict(_check_flags(err, "flags", data.get("flags", {}), sim_flags, {}))
    where = {f: f"flags.{f}" for f in flags}
    for e in scenarios + controllers:
        for f, _ in e.flags:
            if f in where and not where[f].startswith(e.key.split("[")[0]):
                err.add(f"{e.key}.flags.{f}", f"--{f} is already set by {where[f]}")
            where.setdefault(f, f"{e.key}.flags.{f}")

    grid = {}
    grid_raw = data.get("grid", {})
    if not isinstance(grid_raw, dict):
        err.add("grid", f"must be a table of flag = [values], not {_type_name(grid_raw)}")
        grid_raw = {}
    for flag, values in grid_raw.items():
        k = f"grid.{flag}"
        if not isinstance(values, list):
            err.add(k, f"must be a list of values, not {_type_name(values)}")
            continue
        if not values:
            err.add(k, "is empty: give at least one value")
            continue
        if not _check_flag_name(err, k, flag, sim_flags, where):
            continue
        checked = [v for i, v in enumerate(values)
                   if _check_flag_value(err, f"{k}[{i}]", flag, v, sim_flags)]
        if len(checked) != len(values):
            continue
        labels = [fmt_value(v) for v in checked]
        dup = sorted({x for x in labels if labels.count(x) > 1})
        if dup:
            err.add(k, f"repeated values: {', '.join(dup)}")
            continue
        grid[flag] = checked

    record = data.get("record", {})
    snapshots, trajectories = [], False
    if not isinstance(record, dict):
        err.add("record", f"must be a table, not {_type_name(record)}")
        record = {}
    for k in record:
        if k not in RECORD_KEYS:
            err.add(f"record.{k}", f"unknown key{_suggest(k, RECORD_KEYS)}; allowed: {', '.join(RECORD_KEYS)}")
    snaps = record.get("snapshots", [])
    if not isinstance(snaps, list) or not all(_is_number(t) and t >= 0 for t in snaps):
        err.add("record.snapshots", "must be a list of non-negative times [s]")
    else:
        snapshots = sorted(set(float(t) for t in snaps))
        if seconds is not None and any(t > seconds for t in snapshots):
            err.add("record.snapshots", f"times after the end of the run ({seconds} s): "
                                        f"{[t for t in snapshots if t > seconds]}")
    trajectories = record.get("trajectories", False)
    if not isinstance(trajectories, bool):
        err.add("record.trajectories", "must be true or false")
        trajectories = False

    # Every stage below runs on what the stages before it accepted, so one
    # round reports every problem of the file (err.check() once, at the end).

    # Conditions: scenarios x controllers x grid, in file order.
    grid_keys = list(grid)
    conditions = []
    seen_ids = {}
    for combo in itertools.product(scenarios, controllers, *[list(enumerate(grid[g])) for g in grid_keys]):
        sc, ct, gvals = combo[0], combo[1], combo[2:]
        factors = {"scenario": sc.label, "controller": ct.label}
        keys = {"scenario": sc.key, "controller": ct.key}
        for g, (i, v) in zip(grid_keys, gvals):
            factors[g] = v
            keys[g] = f"grid.{g}[{i}]"
        gpairs = [(g, v) for g, (_, v) in zip(grid_keys, gvals)]
        argv = ["--scenario", sc.value, "--controller", ct.value,
                *_flag_argv(sc.flags), *_flag_argv(ct.flags), *_flag_argv(flags.items()),
                *_flag_argv(gpairs)]
        identity = list(argv)
        if sc.file_sha256:
            identity[1] = f"file:sha256:{sc.file_sha256}"
        parts = [sc.label, ct.label] + [f"{g}={fmt_value(v)}" for g, v in gpairs]
        cid = "__".join(slug(p) for p in parts)
        label = " · ".join([sc.label, ct.label] + [f"{g}={fmt_value(v)}" for g, v in gpairs])
        if cid in seen_ids:
            err.add(keys["controller"], f"condition folder '{cid}' collides with {seen_ids[cid]}; "
                                        f"give the entries distinct names")
            continue
        seen_ids[cid] = label
        conditions.append(Condition(index=len(conditions), id=cid, label=label, factors=factors,
                                    keys=keys, argv=tuple(argv), identity=tuple(identity)))

    # Runs: conditions x seeds.
    rec_argv = []
    if snapshots:
        rec_argv += ["--snapshot", ",".join(fmt_value(int(t) if t.is_integer() else t) for t in snapshots)]
    if trajectories:
        rec_argv.append("--trajectories")
    runs = []
    for c in (conditions if seconds is not None else []):
        for s in seeds:
            argv = (*c.argv, "--seconds", fmt_value(seconds), "--seed", str(s), *rec_argv, "--quiet")
            ident = (*c.identity, "--seconds", fmt_value(seconds), "--seed", str(s), *rec_argv)
            h = hashlib.sha256(json.dumps(ident).encode()).hexdigest()[:16]
            runs.append(Run(id=f"{c.id}/seed-{s:04d}", condition=c, seed=s, argv=argv, config_hash=h))

    # The fewest intervals any condition has bounds the report's iterations.
    interval_s = max(float(v) for v in grid["interval"]) if "interval" in grid \
        else float(flags.get("interval", DEFAULT_INTERVAL_S))
    report = _report_spec(err, data.get("report", {}), scenarios, controllers, grid,
                          seconds, interval_s)
    if dry_check and conditions:
        _dry_check(err, conditions, seeds[0] if seeds else 1, info, jobs)
    err.check()

    camp = Campaign(path=path, name=name, description=description, simulator=info.path,
                    seconds=seconds, seeds=seeds, scenarios=scenarios, controllers=controllers,
                    grid=grid, flags=flags, snapshots=snapshots, trajectories=trajectories,
                    report=report, source_text=path.read_text(encoding="utf-8"),
                    conditions=conditions, runs=runs, sim_info=info)
    return camp


def _report_spec(err, raw, scenarios, controllers, grid, seconds, interval_s) -> ReportSpec:
    spec = ReportSpec()
    if not isinstance(raw, dict):
        err.add("report", f"must be a table, not {_type_name(raw)}")
        return spec
    for k in raw:
        if k not in REPORT_KEYS:
            err.add(f"report.{k}", f"unknown key{_suggest(k, REPORT_KEYS)}; allowed: {', '.join(REPORT_KEYS)}")
    factor_values = {"scenario": [e.label for e in scenarios],
                     "controller": [e.label for e in controllers], **grid}
    n_intervals = int(math.floor(seconds / interval_s + 1e-9)) if seconds else 0
    if "baseline" in raw:
        spec.baseline = _selector(err, "report.baseline", raw["baseline"], factor_values)
    comps = raw.get("comparisons", [])
    if not isinstance(comps, list):
        err.add("report.comparisons", "must be a list of {name, baseline} tables")
        comps = []
    for i, item in enumerate(comps):
        k = f"report.comparisons[{i}]"
        if not isinstance(item, dict):
            err.add(k, "must be a table {name = \"...\", baseline = {...}}")
            continue
        for kk in item:
            if kk not in COMPARISON_KEYS:
                err.add(f"{k}.{kk}", f"unknown key{_suggest(kk, COMPARISON_KEYS)}")
        b = _selector(err, f"{k}.baseline", item.get("baseline"), factor_values)
        name = item.get("name") or ("against " + " ".join(fmt_value(v) for v in b.values()))
        spec.comparisons.append({"name": str(name), "baseline": b})
    if "intervals" in raw:
        iv = raw["intervals"]
        if (not isinstance(iv, list) or not iv
                or not all(isinstance(x, int) and not isinstance(x, bool) and x >= 1 for x in iv)):
            err.add("report.intervals", "must be a non-empty list of iteration numbers (1 = the first interval)")
        else:
            late = [x for x in iv if x > n_intervals] if seconds else []
            if late:
                err.add("report.intervals", f"{late} are after the last interval ({n_intervals} intervals "
                                            f"of {interval_s:g} s in {seconds:g} s)")
            spec.intervals = sorted(set(iv))
    else:
        spec.intervals = [t for t in THESIS_TABLE_ITERATIONS if t <= n_intervals]
        if n_intervals and n_intervals not in spec.intervals:
            spec.intervals.append(n_intervals)
    imp = raw.get("improvement", [])
    if not isinstance(imp, list):
        err.add("report.improvement", "must be a list of {learner, reference} tables")
        imp = []
    for i, item in enumerate(imp):
        k = f"report.improvement[{i}]"
        if not isinstance(item, dict):
            err.add(k, "must be a table {learner = {...}, reference = {...}}")
            continue
        for kk in item:
            if kk not in IMPROVEMENT_KEYS:
                err.add(f"{k}.{kk}", f"unknown key{_suggest(kk, IMPROVEMENT_KEYS)}")
        learner = _selector(err, f"{k}.learner", item.get("learner"), factor_values)
        reference = _selector(err, f"{k}.reference", item.get("reference"), factor_values)
        if learner and reference and set(learner) != set(reference):
            err.add(k, "learner and reference must name the same factors "
                       f"({sorted(learner)} vs {sorted(reference)})")
        name = item.get("name") or (" ".join(fmt_value(v) for v in learner.values()) + " vs "
                                    + " ".join(fmt_value(v) for v in reference.values()))
        spec.improvement.append({"name": str(name), "learner": learner, "reference": reference})
    for key, lo in (("usage_bin", 0), ("usage_from", 1)):
        if key in raw:
            v = raw[key]
            if not isinstance(v, int) or isinstance(v, bool) or v < lo:
                err.add(f"report.{key}", f"must be an integer >= {lo}")
            else:
                setattr(spec, key, v)
    return spec


def _dry_check(err, conditions, seed, sim_info, jobs: int):
    """Ask the simulator about every condition; group refusals by message and
    name the file key they share: the first key of theirs whose conditions
    all hold it and are all refused (a condition refused for another reason
    first, e.g. a bad scenario flag beside a bad controller, does not hide
    the key); else every key of the first such condition."""
    tails = [[*c.argv, "--seed", str(seed)] for c in conditions]
    refused = simmod.dry_check(sim_info.path, tails, jobs)
    refused_ids = {conditions[r.index].id for r in refused}
    by_msg = {}
    for r in refused:
        by_msg.setdefault(r.message, []).append(conditions[r.index])
    for msg, conds in by_msg.items():
        failing = {c.id for c in conds}
        key = ""
        for factor in conds[0].keys:
            k = conds[0].keys[factor]
            having = {c.id for c in conditions if c.keys.get(factor) == k}
            if failing <= having <= refused_ids:
                key = k
                break
        if not key:
            key = " x ".join(conds[0].keys.values())
        shown = ", ".join(c.label for c in conds[:3])
        more = f" and {len(conds) - 3} more" if len(conds) > 3 else ""
        what = f"swarmhh-sim refuses {len(conds)} condition(s) ({shown}{more})"
        msg_one = " ".join(msg.split())
        err.add(key, f"{what}: {msg_one}")
