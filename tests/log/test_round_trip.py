"""swarmhh-log against what the C side wrote: short simulator runs dumped
by swarmhh-log decodes message for message as the firmware's own C codec
decodes it (lcmlog_cdump), agrees with the run's metrics.csv, team.csv and
metrics.json, and its filters select exactly the rows they name."""

import csv
import fnmatch
import json
import re
import struct
import subprocess

import pytest

from conftest import (ROOT, SIM, c_rows, jsonl, lcm_type, ok, pose, swarmhh_log, write_log)

META = ("t_s", "channel", "type")  # what swarmhh-log adds before a message's fields
ID_FIELDS = ("robot_id", "leader_id")  # uint16 ids the C struct holds as int16


def f32(x):
    return struct.pack(">f", x)


def as_float32(x):
    """The float32 that x's text stands for, exactly (as the C side holds it)."""
    return struct.unpack(">f", f32(x))[0]


def rows(log, *flags):
    return jsonl(ok(swarmhh_log(log, *flags)))


def csv_rows(text):
    return list(csv.DictReader(text.splitlines()))


def run_log(run):
    return run / "telemetry.lcmlog"


# Each run, with a channel it must hold.
RUNS = [("mab_run", "SWARMHH_DECISION"), ("q_run", "SWARMHH_Q"), ("falls_run", "SWARMHH_POSE")]


@pytest.mark.parametrize("run, its_channel", RUNS, ids=[r for r, _ in RUNS])
def test_every_message_decodes_as_the_c_codec_decodes_it(request, run, its_channel):
    log = run_log(request.getfixturevalue(run))
    py, c = rows(log), c_rows(log)
    assert len(py) == len(c) > 0
    assert any(p["channel"] == its_channel for p in py)
    for p, q in zip(py, c):
        assert p["channel"] == q["channel"]
        assert [k for k in p if k not in META] == [k for k in q if k not in ("channel", "utime")]
        for k, v in q.items():
            if k in ("channel", "utime"):
                continue
            if isinstance(v, float):
                assert f32(p[k]) == f32(v), (k, p, q)  # the same float32, bit for bit
            elif k in ID_FIELDS:
                assert p[k] == v & 0xFFFF
            else:
                assert p[k] == v, (k, p, q)
        # Simulated time: the message's own clock, which the simulator also
        # stamps its events with.
        assert p["t_s"] == p["time_ms"] / 1000
        assert q["utime"] == p["time_ms"] * 1000


def test_t_s_is_written_as_exact_milliseconds(mab_run):
    for line in ok(swarmhh_log(run_log(mab_run))).splitlines():
        ms = json.loads(line)["time_ms"]
        assert line.startswith('{"t_s": %d.%03d, ' % divmod(ms, 1000))


def test_list_gives_each_channels_count_and_span_as_the_c_reader_finds_them(mab_run):
    c = c_rows(run_log(mab_run))
    want = {}
    for q in c:
        n, lo, hi = want.get(q["channel"], (0, q["time_ms"], q["time_ms"]))
        want[q["channel"]] = (n + 1, min(lo, q["time_ms"]), max(hi, q["time_ms"]))
    lines = ok(swarmhh_log(run_log(mab_run), "--list")).splitlines()
    assert lines[0].split() == ["channel", "type", "messages", "from_s", "to_s"]
    got = {}
    for line in lines[1:]:
        channel, type_name, n, lo, hi = line.split()
        assert type_name.startswith("swarmhh.telemetry.")
        got[channel] = (int(n), round(float(lo) * 1000), round(float(hi) * 1000))
    assert got == want
    # Every channel a MAB run writes (sim_host/output/telemetry_log.cpp; SWARMHH_Q is the q controller's).
    assert set(got) == {"SWARMHH_POSE", "SWARMHH_LED", "SWARMHH_HEURISTIC", "SWARMHH_REWARD",
                        "SWARMHH_DECISION", "SWARMHH_LEAD"}


def test_rewards_are_the_firmwares_in_metrics_csv(mab_run):
    metrics = list(csv.DictReader((mab_run / "metrics.csv").open()))
    rewards = {(r["robot_id"], r["interval"]): r for r in rows(run_log(mab_run), "--channel", "SWARMHH_REWARD")}
    assert len(rewards) == len(metrics) == 3 * 3
    for m in metrics:
        r = rewards[(int(m["robot"]), int(m["interval"]))]
        assert "%.7g" % as_float32(r["reward"]) == m["reward"]  # metrics.csv writes a float to 7 digits
        assert r["time_ms"] == round(float(m["end_s"]) * 1000)


def heuristic_names():
    """Table 7.1's names in index order, as swarmhh-sim --help lists set 9."""
    text = subprocess.run([str(SIM), "--help"], capture_output=True, text=True, check=True).stdout
    return re.search(r"9 = Table 7\.1 \(([a-z_,]+)\)", text).group(1).split(",")


def test_the_heuristic_at_each_interval_end_is_the_one_in_metrics_csv(mab_run):
    names = heuristic_names()
    changes = rows(run_log(mab_run), "--channel", "SWARMHH_HEURISTIC")
    metrics = list(csv.DictReader((mab_run / "metrics.csv").open()))
    assert {m["heuristic"] for m in metrics} != {metrics[0]["heuristic"]}  # the MAB switched: a real check
    for m in metrics:
        end_ms = round(float(m["end_s"]) * 1000)
        last = [h for h in changes if h["robot_id"] == int(m["robot"]) and h["time_ms"] <= end_ms][-1]
        assert names[last["heuristic"]] == m["heuristic"], (m, last)


def test_decisions_led_in_each_interval_are_team_csvs(mab_run):
    adopted = lcm_type("swarmhh.telemetry.group_decision_t").ROLE_ADOPTED
    led = lcm_type("swarmhh.telemetry.group_decision_t").ROLE_LED
    decisions = rows(run_log(mab_run), "--channel", "SWARMHH_DECISION")
    team = list(csv.DictReader((mab_run / "team.csv").open()))
    interval_ms = 4000  # the run's --interval
    assert sum(int(t["decisions"]) for t in team) > 0
    for t in team:
        end_ms = round(float(t["end_s"]) * 1000)
        mine = [d for d in decisions if end_ms - interval_ms < d["time_ms"] <= end_ms]
        assert sum(d["role"] != adopted for d in mine) == int(t["decisions"])
        agreed = [d["consensus_ms"] for d in mine if d["role"] == led]
        assert len(agreed) == int(t["agreed"])
        if agreed:
            assert float(t["consensus_s"]) == pytest.approx(sum(agreed) / len(agreed) / 1000, abs=1e-9)


def test_poses_follow_each_robot_from_its_start_until_it_falls(falls_run):
    meta = json.loads((falls_run / "metrics.json").read_text())
    period_ms = round(meta["config"]["pose_log_period_s"] * 1000)
    end_ms = round(meta["totals"]["seconds"] * 1000)
    falls = {f["robot"]: round(f["time_s"] * 1000) for f in meta["falls"]}
    assert len(falls) == 2  # the fixture's premise
    gaps = meta["layout"]["gaps"]
    start = meta["layout"]["start"]
    v_max_mps = float(re.search(r"#define HAL_V_MAX_MPS ([0-9.]+)f",
                                (ROOT / "hal/include/swarmhh/hal/robot_facts.h").read_text()).group(1))
    poses = rows(run_log(falls_run), "--channel", "SWARMHH_POSE")
    robots = sorted({p["robot_id"] for p in poses})
    assert robots == [r["robot"] for r in meta["totals"]["robots"]]
    for robot in robots:
        mine = [p for p in poses if p["robot_id"] == robot]
        last_ms = falls.get(robot, end_ms)
        assert [p["time_ms"] for p in mine] == list(range(0, last_ms + 1, period_ms))
        first = mine[0]
        assert (first["x_m"] - start["x_m"]) ** 2 + (first["y_m"] - start["y_m"]) ** 2 <= start["radius_m"] ** 2
        if robot in falls:
            # Its last pose is no farther from a gap than it can drive before it fell.
            reach_m = v_max_mps * (falls[robot] - mine[-1]["time_ms"]) / 1000
            x = mine[-1]["x_m"]
            assert any(g["lo_m"] - reach_m <= x <= g["hi_m"] + reach_m for g in gaps), (robot, x, reach_m)


def test_robot_filter_selects_exactly_that_robots_rows(mab_run):
    everything = rows(run_log(mab_run))
    want = [r for r in everything if r["robot_id"] in (2, 3)]
    assert 0 < len(want) < len(everything)
    assert rows(run_log(mab_run), "--robot", "2,3") == want
    assert rows(run_log(mab_run), "--robot", "3", "--robot", "2") == want


def test_channel_globs_select_exactly_the_matching_channels(mab_run):
    everything = rows(run_log(mab_run))
    got = rows(run_log(mab_run), "--channel", "SWARMHH_RE*", "--channel", "SWARMHH_LED")
    assert got == [r for r in everything if fnmatch.fnmatchcase(r["channel"], "SWARMHH_RE*")
                   or r["channel"] == "SWARMHH_LED"]
    assert {r["channel"] for r in got} == {"SWARMHH_REWARD", "SWARMHH_LED"}


def test_time_window_is_inclusive_in_simulated_seconds(mab_run):
    everything = rows(run_log(mab_run))
    got = rows(run_log(mab_run), "--from", "4", "--to", "8")
    assert got == [r for r in everything if 4000 <= r["time_ms"] <= 8000]
    assert {got[0]["time_ms"], got[-1]["time_ms"]} == {4000, 8000}  # both ends kept
    assert rows(run_log(mab_run), "--from", "4.6", "--to", "4.6") == [r for r in everything if r["time_ms"] == 4600]


def test_filters_combine(mab_run):
    got = rows(run_log(mab_run), "--channel", "SWARMHH_POSE", "--robot", "1", "--from", "2", "--to", "5.5")
    assert [(r["channel"], r["robot_id"], r["time_ms"]) for r in got] == \
        [("SWARMHH_POSE", 1, t) for t in (2000, 3000, 4000, 5000)]


def test_list_counts_only_the_selection(mab_run):
    lines = ok(swarmhh_log(run_log(mab_run), "--list", "--channel", "SWARMHH_POSE,SWARMHH_REWARD",
                           "--robot", "2", "--from", "4", "--to", "11")).splitlines()
    assert [line.split() for line in lines[1:]] == [
        ["SWARMHH_POSE", "swarmhh.telemetry.robot_pose_t", "8", "4.000", "11.000"],
        ["SWARMHH_REWARD", "swarmhh.telemetry.interval_reward_t", "2", "4.000", "8.000"]]


def test_times_come_from_each_message_not_from_the_event_timestamp(tmp_path):
    # As lcm-logger would record it: events stamped with the wall clock [us],
    # here even out of order, while each message says when it was made.
    wall_us = 1_766_000_000_000_000
    log = write_log(tmp_path / "wall.lcmlog", [(wall_us + 3, "SWARMHH_POSE", pose(1000, 1)),
                                                (wall_us + 1, "SWARMHH_POSE", pose(2000, 1)),
                                                (wall_us + 2, "SWARMHH_POSE", pose(3000, 1))])
    got = rows(log, "--from", "2", "--to", "3")
    assert [(r["t_s"], r["time_ms"]) for r in got] == [(2.0, 2000), (3.0, 3000)]
    assert ok(swarmhh_log(log, "--list")).splitlines()[1].split()[2:] == ["3", "1.000", "3.000"]


def test_csv_has_one_types_fields_as_columns(mab_run):
    text = ok(swarmhh_log(run_log(mab_run), "--channel", "SWARMHH_POSE", "--format", "csv"))
    assert text.splitlines()[0] == "t_s,channel,time_ms,robot_id,x_m,y_m,heading_rad"
    table = csv_rows(text)
    poses = rows(run_log(mab_run), "--channel", "SWARMHH_POSE")
    assert len(table) == len(poses) == 3 * 13
    for c, j in zip(table, poses):
        assert float(c["t_s"]) == j["t_s"] and int(c["time_ms"]) == j["time_ms"]
        assert int(c["robot_id"]) == j["robot_id"]
        for k in ("x_m", "y_m", "heading_rad"):
            assert f32(float(c[k])) == f32(j[k])
    # A boolean is 0 or 1, as in metrics.csv.
    heur = csv_rows(ok(swarmhh_log(run_log(mab_run), "--channel", "SWARMHH_HEURISTIC", "--format", "csv")))
    assert {h["locked"] for h in heur} <= {"0", "1"}


def test_csv_of_an_empty_selection_is_its_header_alone(mab_run):
    text = ok(swarmhh_log(run_log(mab_run), "--channel", "SWARMHH_REWARD", "--from", "100", "--format", "csv"))
    assert text == "t_s,channel,time_ms,robot_id,interval,reward,cleaned_m2\n"


def test_out_file_holds_what_standard_output_would(mab_run, tmp_path):
    out = tmp_path / "rows.jsonl"
    out.write_text("an earlier file\n")
    p = swarmhh_log(run_log(mab_run), "--robot", "1", "--out", out)
    assert p.returncode == 0 and p.stdout == ""
    assert out.read_text() == ok(swarmhh_log(run_log(mab_run), "--robot", "1"))
    assert sorted(f.name for f in tmp_path.iterdir()) == ["rows.jsonl"]  # no partial file left


def test_runs_with_the_projects_venv_python_as_well(mab_run):
    venv_python = ROOT / ".venv" / "bin" / "python3"
    assert venv_python.is_file(), "no .venv: run tools/install_deps.sh"
    assert ok(swarmhh_log(run_log(mab_run), "--list", python=venv_python)) == \
        ok(swarmhh_log(run_log(mab_run), "--list"))


def lcm_fields(path):
    """The field names of a .lcm file's struct, in order (constants left out)."""
    text = re.sub(r"//[^\n]*|/\*.*?\*/", "", path.read_text(), flags=re.S)
    body = re.search(r"struct\s+\w+\s*\{(.*)\}", text, flags=re.S).group(1)
    return re.findall(r"^\s*(?!const\b)\w+\s+(\w+)\s*(?:\[[^]]*\])?\s*;", body, flags=re.M)


@pytest.mark.parametrize("lcm", sorted((ROOT / "proto").glob("*/*.lcm")), ids=lambda p: p.stem)
def test_the_generated_types_are_the_proto_files(programs, lcm):
    cls = lcm_type(f"swarmhh.{lcm.parent.name}.{lcm.stem}")
    assert list(cls.__slots__) == lcm_fields(lcm)
