// Tests of sim_host/output/metrics_writer.cpp: metrics.csv, team.csv and
// metrics.json against the simulation's own figures.
#include <nlohmann/json.hpp>

#include "output/format.hpp"
#include "output/metrics_writer.hpp"
#include "output/run_info.hpp"

#include "output_support.hpp"

using namespace out_test;
using swarmhh::sim::output::Json;
using swarmhh::sim::output::MetricsWriter;

namespace {

// Keeps the rows the simulation hands to observers.
struct RowRecorder : RunObserver {
    std::vector<IntervalRow> rows;
    void on_interval(const Simulation &, const IntervalRow &r) override { rows.push_back(r); }
};

}  // namespace

static void test_robot_rows_follow_the_intervals_and_add_up(void **)
{
    ScratchDir dir;
    SimConfig c = quiet_config("empty_small", 3, 100.0);  // intervals end at 40, 80 and (partial) 100 s
    Simulation sim(c);
    MetricsWriter w(dir.str());
    RowRecorder rec;
    sim.add_observer(&w);
    sim.add_observer(&rec);
    sim.run();

    const auto rows = read_csv(dir / "metrics.csv");
    assert_string_equal(split(read_file(dir / "metrics.csv"), '\n')[0].c_str(),
                        "interval,end_s,robot,cleaned_m2,cleaned_total_m2,cleaned_units,reward,heuristic,fallen,msgs_sent,msgs_dropped,"
                        "failed,partial");
    assert_int_equal(rows.size(), 1 + 3 * 3);
    const double end_s[] = {40.0, 80.0, 100.0};
    double total[3] = {0, 0, 0};
    for (size_t k = 1; k < rows.size(); ++k) {
        const auto &r = rows[k];
        assert_int_equal(r.size(), 13);
        const int interval = static_cast<int>((k - 1) / 3);
        const int robot = static_cast<int>((k - 1) % 3);
        assert_int_equal(std::atoi(r[0].c_str()), interval);
        assert_near(num(r[1]), end_s[interval], 1e-9);
        assert_int_equal(std::atoi(r[2].c_str()), robot + 1);  // id = index + 1
        total[robot] += num(r[3]);
        assert_near(num(r[4]), total[robot], 1e-6);             // cumulative
        assert_near(num(r[5]), num(r[3]) / 2.98, 1e-6);        // §4.5.2 unit area
        assert_near(num(r[3]), rec.rows[static_cast<size_t>(interval)].robots[static_cast<size_t>(robot)].cleaned_m2, 1e-6);
        if (interval < 2) assert_true(num(r[6]) > 0.0);         // the firmware's reward of a full interval
        assert_string_equal(r[7].c_str(), "exploring");
        assert_string_equal(r[8].c_str(), "0");
        assert_string_equal(r[9].c_str(), "0");
        assert_string_equal(r[10].c_str(), "0");
        assert_string_equal(r[11].c_str(), "0");                       // no robot failed
        assert_string_equal(r[12].c_str(), interval == 2 ? "1" : "0");  // 80..100 s is shorter than T
    }
    for (int i = 0; i < 3; ++i) {
        assert_true(total[i] > 0.5);  // every robot cleaned something
        assert_near(total[i], sim.robot(i).cleaned_m2(), 1e-5);
    }

    const auto team = read_csv(dir / "team.csv");
    assert_int_equal(team.size(), 1 + 3);
    assert_string_equal(team[0][2].c_str(), "team_cleaned_m2");
    double team_total = 0.0;
    for (size_t k = 1; k < team.size(); ++k) {
        double sum = 0.0;
        for (size_t j = 0; j < 3; ++j) sum += num(rows[1 + (k - 1) * 3 + j][3]);
        assert_near(num(team[k][2]), sum, 1e-5);
        team_total += num(team[k][2]);
        assert_near(num(team[k][3]), team_total, 1e-5);
        assert_near(num(team[k][4]), num(team[k][2]) / 2.98, 1e-6);
        double reward = 0.0;  // Eq. 3.4 for the team: the robots' own f summed
        for (size_t j = 0; j < 3; ++j) reward += num(rows[1 + (k - 1) * 3 + j][6]);
        assert_near(num(team[k][8]), reward, 1e-4);
        // A fixed heuristic makes no group decisions: none counted, no time.
        assert_string_equal(team[k][9].c_str(), "0");
        assert_true(team[k][10].empty());
        for (size_t col = 11; col <= 14; ++col) assert_string_equal(team[k][col].c_str(), "0");
        assert_true(team[k][15].empty());  // no apply time
        assert_string_equal(team[k][16].c_str(), "0");
        assert_string_equal(team[k][17].c_str(), "0");
        assert_string_equal(team[k][18].c_str(), k == 3 ? "1" : "0");  // the partial last interval
    }
    assert_string_equal(team[0][8].c_str(), "team_reward");
    assert_string_equal(team[0][9].c_str(), "decisions");
    assert_string_equal(team[0][10].c_str(), "consensus_s");
    assert_string_equal(split(read_file(dir / "team.csv"), '\n')[0].c_str(),
                        "interval,end_s,team_cleaned_m2,team_cleaned_total_m2,team_cleaned_units,falls_total,msgs_sent,"
                        "msgs_dropped,team_reward,decisions,consensus_s,agreed,forced,alone,fallbacks,apply_s,censored,"
                        "apply_censored,partial");
    assert_near(team_total, sim.team_cleaned_m2(), 1e-5);
}

static void test_a_failed_robot_is_marked_and_runs_no_heuristic(void **)
{
    // Robot 2 fails at 50 s: from interval 1 (40..80 s) on its rows say
    // failed = 1 and heuristic none, though its last telemetry named
    // exploring; it stops cleaning and earns no reward afterwards.
    ScratchDir dir;
    SimConfig c = quiet_config("empty_small", 3, 120.0);
    c.failures.push_back({2, 50.0});
    Simulation sim(c);
    MetricsWriter w(dir.str());
    sim.add_observer(&w);
    sim.run();
    const auto rows = read_csv(dir / "metrics.csv");
    assert_int_equal(rows.size(), 1 + 3 * 3);
    for (size_t k = 1; k < rows.size(); ++k) {
        const int interval = static_cast<int>((k - 1) / 3), robot = static_cast<int>((k - 1) % 3) + 1;
        const bool failed = robot == 2 && interval >= 1;
        assert_string_equal(rows[k][11].c_str(), failed ? "1" : "0");
        assert_string_equal(rows[k][7].c_str(), failed ? "none" : "exploring");
        assert_string_equal(rows[k][12].c_str(), "0");  // 120 s is three whole intervals
        if (robot == 2 && interval == 2) {
            assert_near(num(rows[k][3]), 0.0, 1e-12);  // a failed robot cleans nothing
            assert_near(num(rows[k][6]), 0.0, 1e-12);  // and reports no reward
        }
    }
    const Json j = Json::parse(read_file(dir / "metrics.json"));
    assert_true(j["intervals"][2]["robots"][1]["failed"].get<bool>());
    assert_false(j["intervals"][0]["robots"][1]["failed"].get<bool>());
    assert_false(j["intervals"][2]["partial"].get<bool>());
}

static void test_a_shorter_interval_reports_the_firmware_reward_of_each(void **)
{
    // T is both the metrics interval and the firmware's reward interval, so
    // every full interval carries the reward the robot reported for it.
    ScratchDir dir;
    SimConfig c = quiet_config("empty_small", 2, 100.0);
    c.interval_s = 20.0;
    Simulation sim(c);
    MetricsWriter w(dir.str());
    sim.add_observer(&w);
    sim.run();
    const auto rows = read_csv(dir / "metrics.csv");
    assert_int_equal(rows.size(), 1 + 5 * 2);
    for (size_t k = 1; k < rows.size(); ++k) {
        assert_near(num(rows[k][1]), 20.0 * static_cast<double>((k + 1) / 2), 1e-9);
        if (num(rows[k][3]) > 0.05) assert_true(num(rows[k][6]) > 0.0);  // it cleaned, so it was rewarded
    }
}

static void test_json_names_every_heuristic_of_the_controllers_set(void **)
{
    // What a report needs for its usage rows: the whole set in its order,
    // chosen or not.
    const std::vector<std::pair<std::string, nlohmann::json>> cases = {
        {"mab:rw:vote:5", {"bridging_h", "sweeping", "exploring", "flocking", "circling"}},
        {"random:circling,exploring", {"circling", "exploring"}},
        {"fixed:raster_v", {"raster_v"}},
        {"q:actions", {"action"}},
        {"none", nlohmann::json::array()},
    };
    for (const auto &[controller, want] : cases) {
        SimConfig c = quiet_config("empty_small", 1, 1.0);
        c.controller = controller;
        const Json got = swarmhh::sim::output::config_json(c)["heuristics"];
        if (got.dump() != want.dump()) fail_msg("%s: %s", controller.c_str(), got.dump().c_str());
    }
}

static void test_json_holds_config_layout_rows_totals_and_version(void **)
{
    ScratchDir dir;
    SimConfig c = narrow_gaps_config(2, 50.0, 42);
    c.radio.loss_prob = 0.25f;
    Simulation sim(c);
    MetricsWriter w(dir.str());
    sim.add_observer(&w);
    sim.run();

    const auto j = nlohmann::json::parse(read_file(dir / "metrics.json"));
    assert_string_equal(j["program"]["version"].get<std::string>().c_str(), SWARMHH_VERSION);
    const auto &cfg = j["config"];
    assert_string_equal(cfg["scenario"]["name"].get<std::string>().c_str(), "gaps");
    assert_int_equal(cfg["scenario"]["gaps"].get<int>(), 4);
    assert_int_equal(cfg["robots"].get<int>(), 2);
    assert_int_equal(cfg["seed"].get<uint64_t>(), 42);
    assert_string_equal(cfg["controller"].get<std::string>().c_str(), "fixed:exploring");
    assert_near(cfg["seconds"].get<double>(), 50.0, 0.0);
    assert_false(cfg["noise"]["enabled"].get<bool>());
    assert_near(cfg["radio"]["loss_prob"].get<double>(), 0.25, 0.0);  // written as 0.25, not 0.2500000037
    assert_string_equal(cfg["physics"]["backend"].get<std::string>().c_str(), "box2d");
    assert_true(cfg["heuristics"] == nlohmann::json::array({"exploring"}));

    const auto &layout = j["layout"];
    assert_string_equal(layout["type"].get<std::string>().c_str(), "gaps");
    assert_int_equal(layout["surfaces"].get<int>(), 5);
    assert_int_equal(layout["gaps"].size(), 4);
    assert_int_equal(layout["obstacles"].get<int>(), 0);
    assert_near(layout["arena"]["width_m"].get<double>(), 8.0, 0.0);

    const auto &iv = j["intervals"];
    assert_int_equal(iv.size(), 2);  // 40 s and the partial 50 s
    assert_near(iv[1]["end_s"].get<double>(), 50.0, 1e-9);
    assert_int_equal(iv[1]["robots"].size(), 2);
    assert_int_equal(iv[1]["robots"][1]["robot"].get<int>(), 2);
    const double team = iv[0]["team"]["cleaned_m2"].get<double>() + iv[1]["team"]["cleaned_m2"].get<double>();
    assert_near(j["totals"]["team_cleaned_m2"].get<double>(), sim.team_cleaned_m2(), 1e-6);
    assert_near(team, sim.team_cleaned_m2(), 1e-5);
    assert_near(j["totals"]["team_cleaned_units"].get<double>(), sim.team_cleaned_m2() / 2.98, 1e-6);
    assert_int_equal(j["totals"]["falls"].get<int>(), sim.falls());
    assert_int_equal(j["falls"].size(), static_cast<size_t>(sim.falls()));
    for (int k = 0; k < static_cast<int>(RadioDrop::kCount); ++k)
        assert_true(j["radio_drops"].contains(radio_drop_name(static_cast<RadioDrop>(k))));
    assert_int_equal(j["radio_drops"].size(), static_cast<size_t>(RadioDrop::kCount));
}

static void test_a_fallen_robot_runs_no_heuristic_from_the_interval_it_fell_in(void **)
{
    // Robot 1 (index 0) runs its firmware (fixed:exploring) with gap
    // avoidance off and drives into the first gap at about 1.1 s: its rows
    // say fallen = 1 and heuristic none from interval 0 on, though its last
    // telemetry named exploring. Robot 2 starts on the far side of the
    // first surface; whichever robot is not fallen runs exploring.
    ScratchDir dir;
    SimConfig c = narrow_gaps_config(2, 80.0);
    c.gap_avoidance = false;
    c.start_poses = {{{0.5f, 4.0f}, 0.0f}, {{0.5f, 2.0f}, 3.14159f}};
    Simulation sim(c);
    MetricsWriter w(dir.str());
    sim.add_observer(&w);
    sim.run();
    assert_true(sim.robot(0).fallen());
    const auto rows = read_csv(dir / "metrics.csv");
    assert_int_equal(rows.size(), 1 + 2 * 2);
    for (size_t k = 1; k < rows.size(); ++k) {
        const bool fallen = rows[k][8] == "1";
        if (rows[k][2] == "1") assert_true(fallen);
        assert_string_equal(rows[k][7].c_str(), fallen ? "none" : "exploring");
        assert_string_equal(rows[k][11].c_str(), "0");  // fallen, not failed
    }
    const Json j = Json::parse(read_file(dir / "metrics.json"));
    assert_string_equal(j["intervals"][0]["robots"][0]["heuristic"].get<std::string>().c_str(), "none");
    assert_true(j["intervals"][0]["robots"][0]["fallen"].get<bool>());
}

static void test_a_fall_is_recorded_with_robot_id_and_time(void **)
{
    ScratchDir dir;
    SimConfig c = narrow_gaps_config(2, 45.0);
    c.controller = "none";
    // Robot 1 (index 0) drives into the first gap (x in [1.064, 1.734]); robot 2 stands still.
    c.start_poses = {{{0.5f, 4.0f}, 0.0f}, {{0.5f, 2.0f}, 0.0f}};
    Simulation sim(c);
    sim.set_script(0, constant_wheels(kVmaxWheel, kVmaxWheel));
    MetricsWriter w(dir.str());
    sim.add_observer(&w);
    sim.run();
    assert_int_equal(sim.falls(), 1);

    const auto j = nlohmann::json::parse(read_file(dir / "metrics.json"));
    assert_int_equal(j["falls"].size(), 1);
    assert_int_equal(j["falls"][0]["robot"].get<int>(), 1);
    assert_near(j["falls"][0]["time_s"].get<double>(), sim.robot(0).fell_at_s(), 1e-6);
    assert_true(sim.robot(0).fell_at_s() > 0.5 && sim.robot(0).fell_at_s() < 3.0);
    assert_true(j["totals"]["robots"][0]["fallen"].get<bool>());
    assert_false(j["totals"]["robots"][1]["fallen"].get<bool>());

    const auto rows = read_csv(dir / "metrics.csv");
    assert_int_equal(rows.size(), 1 + 2 * 2);
    assert_string_equal(rows[1][8].c_str(), "1");  // robot 1 fallen at the end of interval 0
    assert_string_equal(rows[2][8].c_str(), "0");
    assert_string_equal(rows[1][7].c_str(), "none");  // no firmware: no heuristic
    const auto team = read_csv(dir / "team.csv");
    assert_string_equal(team[1][5].c_str(), "1");
    assert_string_equal(team[2][5].c_str(), "1");
}

static void test_files_appear_only_when_the_run_finishes(void **)
{
    ScratchDir dir;
    {
        Simulation sim(quiet_config("empty_small", 2, 100.0));
        MetricsWriter w(dir.str());
        sim.add_observer(&w);
        run_until(sim, 45.0);  // one interval written to the temporary files
        assert_false(exists(dir / "metrics.csv"));
        assert_false(exists(dir / "team.csv"));
        assert_false(exists(dir / "metrics.json"));
        assert_true(exists(dir / ".metrics.csv.partial"));
        assert_true(read_file(dir / ".metrics.csv.partial").size() > 0);
        // The run is abandoned here (as by an exception): nothing is left behind.
    }
    assert_int_equal(list_dir(dir.str()).size(), 0);

    Simulation sim(quiet_config("empty_small", 2, 60.0));
    MetricsWriter w(dir.str());
    sim.add_observer(&w);
    sim.run();
    const std::vector<std::string> want = {"metrics.csv", "metrics.json", "team.csv"};
    assert_true(list_dir(dir.str()) == want);
}

static void test_same_inputs_give_identical_files_and_another_seed_differs(void **)
{
    ScratchDir a, b, other;
    auto run_into = [](const std::string &d, uint64_t seed) {
        SimConfig c = quiet_config("obstacles", 3, 80.0, seed);
        c.noise = SensorNoise{};  // the default, noisy sensors: their streams are seeded too
        Simulation sim(c);
        MetricsWriter w(d);
        sim.add_observer(&w);
        sim.run();
    };
    run_into(a.str(), 5);
    run_into(b.str(), 5);
    run_into(other.str(), 6);
    for (const char *f : {"metrics.csv", "team.csv", "metrics.json"})
        assert_true(read_file(a / f) == read_file(b / f));
    assert_true(read_file(a / "metrics.csv") != read_file(other / "metrics.csv"));
}


// A run's decision columns summed over its team.csv rows.
struct DecisionTotals {
    int decisions = 0, agreed = 0, forced = 0, alone = 0, fallbacks = 0, censored = 0, apply_censored = 0;
    double consensus_mean_s = 0.0;  // mean of the rows' means, rows with agreed decisions
    double apply_mean_s = 0.0;      // likewise for apply_s
    double apply_min_s = 1e9;
};

static DecisionTotals mab_run(const std::string &controller, int robots, double seconds, float loss,
                              uint32_t latency_ms, uint64_t seed)
{
    ScratchDir dir;
    SimConfig c = quiet_config("empty", robots, seconds);
    c.controller = controller;
    c.seed = seed;
    c.radio.loss_prob = loss;
    c.radio.latency_ms = latency_ms;
    Simulation sim(c);
    MetricsWriter w(dir.str());
    sim.add_observer(&w);
    sim.run();
    const auto team = read_csv(dir / "team.csv");
    DecisionTotals t;
    int nc = 0, na = 0;
    for (size_t k = 1; k < team.size(); ++k) {
        const auto &r = team[k];
        const int d = std::stoi(r[9]), a = std::stoi(r[11]), f = std::stoi(r[12]), al = std::stoi(r[13]);
        assert_int_equal(d, a + f + al);  // every decision led is one of the three
        assert_true(r[10].empty() == (a == 0));  // consensus_s over agreed ones only
        t.decisions += d;
        t.agreed += a;
        t.forced += f;
        t.alone += al;
        t.fallbacks += std::stoi(r[14]);
        if (a > 0) { t.consensus_mean_s += num(r[10]); nc++; }
        if (!r[15].empty()) {
            t.apply_mean_s += num(r[15]);
            t.apply_min_s = std::min(t.apply_min_s, num(r[15]));
            na++;
        }
        if (k + 1 < team.size()) {  // open decisions are counted on the last row only
            assert_string_equal(r[16].c_str(), "0");
            assert_string_equal(r[17].c_str(), "0");
        }
    }
    t.censored = std::stoi(team.back()[16]);
    t.apply_censored = std::stoi(team.back()[17]);
    if (nc > 0) t.consensus_mean_s /= nc;
    if (na > 0) t.apply_mean_s /= na;
    return t;
}

static void test_voting_decisions_split_into_agreed_forced_and_alone(void **)
{
    // A cap of one round forces every rejected proposal: forced decisions
    // appear and are not counted as agreed; the default cap forces fewer.
    const DecisionTotals one = mab_run("mab:rw:vote:9:rounds=1", 10, 400.0, 0.0f, 5u, 3u);
    assert_true(one.decisions >= 8);
    assert_true(one.forced > 0);
    assert_true(one.forced > one.agreed);  // with 9 heuristics under RW draws, one round rarely agrees
    const DecisionTotals deflt = mab_run("mab:rw:vote:9", 10, 400.0, 0.0f, 5u, 3u);
    assert_true(deflt.forced < one.forced);
    assert_true(deflt.agreed > one.agreed);
    // Score exchange has no rounds to cap: all agreed with ten robots.
    const DecisionTotals ms = mab_run("mab:rw:maxsum:9", 10, 400.0, 0.0f, 5u, 3u);
    assert_int_equal(ms.forced, 0);
    assert_int_equal(ms.alone, 0);
    assert_int_equal(ms.agreed, ms.decisions);
    assert_int_equal(ms.censored, 0);
}

static void test_apply_time_grows_with_radio_latency_and_loss_not_consensus(void **)
{
    // MAX-SUM's consensus time is its reply window (256 ms, 300 ms at 50 ms
    // ticks) whatever the radio does; the time until the last taker runs
    // the result is not: the FINAL's latency and lost FINALs add to it.
    const DecisionTotals base = mab_run("mab:rw:maxsum:9", 10, 400.0, 0.0f, 5u, 4u);
    const DecisionTotals slow = mab_run("mab:rw:maxsum:9", 10, 400.0, 0.0f, 150u, 4u);
    const DecisionTotals lossy = mab_run("mab:rw:maxsum:9", 10, 400.0, 0.4f, 5u, 4u);
    assert_near(base.consensus_mean_s, 0.300, 1e-9);
    assert_near(slow.consensus_mean_s, 0.300, 1e-9);
    assert_true(base.apply_min_s >= 0.300);  // at least the window
    assert_true(base.apply_mean_s < slow.apply_mean_s);
    assert_true(slow.apply_mean_s >= base.apply_mean_s + 0.100);  // 150 ms more air time, in 50 ms ticks
    assert_true(lossy.apply_min_s >= 0.300);
    assert_true(lossy.apply_mean_s > base.apply_mean_s);
    assert_true(lossy.fallbacks > 0);  // followers that missed every FINAL gave up
}

static void test_a_decision_open_at_the_end_is_counted_censored(void **)
{
    // With no cap to speak of, ten robots drawing among nine heuristics
    // rarely meet Eq. 4.6; a run of 60 s ends while one robot still leads.
    const DecisionTotals t = mab_run("mab:rw:vote:9:rounds=65535", 10, 60.0, 0.0f, 5u, 5u);
    assert_int_equal(t.forced, 0);
    assert_int_equal(t.decisions, 0);
    assert_int_equal(t.censored, 1);  // one leader per connected swarm, not ten
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_robot_rows_follow_the_intervals_and_add_up),
        cmocka_unit_test(test_voting_decisions_split_into_agreed_forced_and_alone),
        cmocka_unit_test(test_apply_time_grows_with_radio_latency_and_loss_not_consensus),
        cmocka_unit_test(test_a_decision_open_at_the_end_is_counted_censored),
        cmocka_unit_test(test_a_shorter_interval_reports_the_firmware_reward_of_each),
        cmocka_unit_test(test_a_failed_robot_is_marked_and_runs_no_heuristic),
        cmocka_unit_test(test_json_names_every_heuristic_of_the_controllers_set),
        cmocka_unit_test(test_json_holds_config_layout_rows_totals_and_version),
        cmocka_unit_test(test_a_fallen_robot_runs_no_heuristic_from_the_interval_it_fell_in),
        cmocka_unit_test(test_a_fall_is_recorded_with_robot_id_and_time),
        cmocka_unit_test(test_files_appear_only_when_the_run_finishes),
        cmocka_unit_test(test_same_inputs_give_identical_files_and_another_seed_differs),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
