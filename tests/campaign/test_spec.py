"""Campaign files: expansion, and errors that name the file and the key."""

import pytest

from conftest import ROOT, cli, write_campaign
from swarmhh_campaign import spec


def test_campaign_expands_scenarios_controllers_grid_and_seeds(tmp_path, sim):
    f = write_campaign(tmp_path / "c.toml", """
        name = "expand"
        seconds = 80
        seeds = [3, 9]
        scenarios = ["empty", { name = "wide", scenario = "empty", flags = { width = 12.0 } }]
        controllers = ["fixed:exploring", { name = "idle", controller = "none", flags = { no-noise = true } }]
        [grid]
        robots = [2, 3]
        radio-loss = [0, 0.2]
        [record]
        snapshots = [40]
        trajectories = true
    """)
    c = spec.load(f, simulator=sim, dry_check=True, jobs=2)
    assert len(c.conditions) == 2 * 2 * 2 * 2
    assert len(c.runs) == 16 * 2
    run = next(r for r in c.runs if r.id == "wide__idle__robots=3__radio-loss=0.2/seed-0009")
    assert list(run.argv) == ["--scenario", "empty", "--controller", "none", "--width", "12.0",
                              "--no-noise", "--robots", "3", "--radio-loss", "0.2", "--seconds", "80",
                              "--seed", "9", "--snapshot", "40", "--trajectories", "--quiet"]
    assert run.condition.factors == {"scenario": "wide", "controller": "idle", "robots": 3, "radio-loss": 0.2}
    assert len({r.config_hash for r in c.runs}) == len(c.runs)


def test_unknown_keys_wrong_types_and_empty_grids_are_all_named(tmp_path, sim):
    f = write_campaign(tmp_path / "bad.toml", """
        name = "bad"
        seconds = "long"
        seeds = 0
        scenarios = []
        controllers = ["fixed:exploring"]
        repeats = 3
        [grid]
        robots = []
        robotz = [2]
        seed = [1, 2]
        [record]
        snapshots = [-1]
    """)
    with pytest.raises(spec.CampaignError) as e:
        spec.load(f, simulator=sim, dry_check=False)
    text = "\n".join(e.value.errors)
    for needle in (f"{f}: repeats: unknown key", f"{f}: seconds: missing or not a positive number",
                   f"{f}: seeds: a count must be at least 1", f"{f}: scenarios: is empty",
                   f"{f}: grid.robots: is empty", "grid.robotz: swarmhh-sim has no flag --robotz (did you mean 'robots'?)",
                   "grid.seed: --seed is set by the campaign: use the top-level 'seeds'",
                   "record.snapshots: must be a list of non-negative times"):
        assert needle in text, f"missing {needle!r} in:\n{text}"


def test_flag_kinds_and_flags_set_twice_are_reported(tmp_path, sim):
    f = write_campaign(tmp_path / "bad2.json", """
        {"name": "bad2", "seconds": 80, "seeds": 2,
         "scenarios": ["empty", {"name": "crowd", "scenario": "empty", "flags": {"robots": 3}}],
         "controllers": ["fixed:exploring"],
         "flags": {"robots": 2, "no-noise": 1},
         "grid": {"robots": [2, 3], "radio-loss": [0.1, 0.1]},
         "report": {"baseline": {"controller": "mab"}, "intervals": [1, 5]}}
    """)
    with pytest.raises(spec.CampaignError) as e:
        spec.load(f, simulator=sim, dry_check=False)
    text = "\n".join(e.value.errors)
    assert "flags.no-noise: --no-noise is a switch: write true or false" in text
    assert "grid.robots: --robots is already set by flags.robots" in text
    assert "grid.radio-loss: repeated values: 0.1" in text
    assert "scenarios[1].flags.robots: --robots is already set by flags.robots" in text


def test_report_selectors_name_existing_conditions(tmp_path, sim):
    f = write_campaign(tmp_path / "bad3.toml", """
        name = "bad3"
        seconds = 80
        seeds = 2
        scenarios = ["empty"]
        controllers = ["fixed:exploring"]
        [report]
        baseline = { controller = "mab" }
        intervals = [1, 5]
        improvement = [{ learner = { robot = 3 }, reference = { controller = "none" } }]
    """)
    with pytest.raises(spec.CampaignError) as e:
        spec.load(f, simulator=sim, dry_check=False)
    text = "\n".join(e.value.errors)
    assert "report.baseline.controller: 'mab' is not one of the campaign's values: fixed:exploring" in text
    assert "report.intervals: [5] are after the last interval (2 intervals of 40 s in 80 s)" in text
    assert "report.improvement[0].learner.robot: unknown factor" in text


def test_controller_the_simulator_rejects_fails_validation_and_nothing_runs(tmp_path, sim):
    f = write_campaign(tmp_path / "future.toml", """
        name = "future"
        seconds = 40
        seeds = 2
        scenarios = ["empty", "gaps"]
        controllers = ["fixed:exploring", "bogus-learner"]
    """)
    out = tmp_path / "out"
    p = cli("run", f, "--out", out, "--simulator", sim, check=2)
    assert "nothing was run" in p.stderr
    assert f"{f.resolve()}: controllers[1]: swarmhh-sim refuses 2 condition(s)" in p.stderr
    assert "bogus-learner" in p.stderr
    assert not out.exists()
    assert cli("validate", f, "--simulator", sim).returncode == 2


def test_several_mistakes_are_all_reported_in_one_round_with_their_keys(tmp_path, sim):
    # Four mistakes of different stages (a key, the report, a scenario flag
    # and a controller the simulator refuses): one round names all four.
    f = write_campaign(tmp_path / "many.toml", """
        name = "many"
        seconds = 80
        seeds = 2
        repeats = 3
        scenarios = ["empty", { name = "crowd", scenario = "empty", flags = { robots = -3 } }]
        controllers = ["fixed:exploring", "fixed:explore"]
        [report]
        intervals = [1, 5]
    """)
    with pytest.raises(spec.CampaignError) as e:
        spec.load(f, simulator=sim, dry_check=True, jobs=2)
    text = "\n".join(e.value.errors)
    assert len(e.value.errors) == 4, text
    for needle in (f"{f}: repeats: unknown key",
                   f"{f}: report.intervals: [5] are after the last interval",
                   f"{f}: scenarios[1]: swarmhh-sim refuses 2 condition(s)",
                   "--robots: must be a whole number >= 1, not '-3'",
                   f"{f}: controllers[1]: swarmhh-sim refuses 1 condition(s)",
                   "did you mean 'exploring'?"):
        assert needle in text, f"missing {needle!r} in:\n{text}"
    assert "Run with --help" not in text


def test_shipped_campaigns_are_valid(sim):
    for name in ("smoke.toml", "baseline_single_heuristic.toml", "random_selection.toml"):
        c = spec.load(ROOT / "campaigns" / name, simulator=sim, dry_check=True, jobs=2)
        assert c.runs
    base = spec.load(ROOT / "campaigns" / "baseline_single_heuristic.toml", simulator=sim, dry_check=False)
    assert [e.label for e in base.scenarios] == ["empty", "obstacles", "gaps", "gaps_obstacles"]
    assert len(base.seeds) == 10 and base.seconds == 2000
