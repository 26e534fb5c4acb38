// metrics.csv, team.csv and metrics.json.
#include "output/metrics_writer.hpp"

#include "output/run_info.hpp"

namespace swarmhh::sim::output {

MetricsWriter::MetricsWriter(std::string dir) : dir_(std::move(dir)) {}

std::string MetricsWriter::robot_csv_header()
{
    return "interval,end_s,robot,cleaned_m2,cleaned_total_m2,cleaned_units,reward,heuristic,fallen,msgs_sent,msgs_dropped,"
           "failed,partial\n";
}

std::string MetricsWriter::team_csv_header()
{
    return "interval,end_s,team_cleaned_m2,team_cleaned_total_m2,team_cleaned_units,falls_total,msgs_sent,msgs_dropped,"
           "team_reward,decisions,consensus_s,agreed,forced,alone,fallbacks,apply_s,censored,apply_censored,partial\n";
}

std::string MetricsWriter::robot_csv_rows(const IntervalRow &row)
{
    std::string out;
    for (size_t i = 0; i < row.robots.size(); ++i) {
        const IntervalRow::PerRobot &r = row.robots[i];
        out += std::to_string(row.interval) + ',' + fmt_double(row.end_s) + ',' + std::to_string(i + 1) + ',' +
               fmt_double(r.cleaned_m2) + ',' + fmt_double(r.cleaned_total_m2) + ',' +
               fmt_double(r.cleaned_m2 / kUnitArea_m2) + ',' + fmt_float(r.reward) + ',' +
               heuristic_label(r.heuristic) + ',' + (r.fallen ? "1" : "0") + ',' + std::to_string(r.msgs_sent) +
               ',' + std::to_string(r.msgs_dropped) + ',' + (r.failed ? "1" : "0") + ',' + (row.partial ? "1" : "0") +
               '\n';
    }
    return out;
}

// Eq. 3.4 for the team: the sum of the robots' own f over the interval.
static float team_reward(const IntervalRow &row)
{
    float sum = 0.0f;
    for (const IntervalRow::PerRobot &r : row.robots) sum += r.reward;
    return sum;
}

std::string MetricsWriter::team_csv_row(const IntervalRow &row)
{
    return std::to_string(row.interval) + ',' + fmt_double(row.end_s) + ',' + fmt_double(row.team_cleaned_m2) + ',' +
           fmt_double(row.team_cleaned_total_m2) + ',' + fmt_double(row.team_cleaned_m2 / kUnitArea_m2) + ',' +
           std::to_string(row.falls_total) + ',' + std::to_string(row.msgs_sent) + ',' +
           std::to_string(row.msgs_dropped) + ',' + fmt_float(team_reward(row)) + ',' +
           std::to_string(row.decisions) + ',' + (row.agreed > 0 ? fmt_double(row.consensus_s) : std::string()) +
           ',' + std::to_string(row.agreed) + ',' + std::to_string(row.forced) + ',' + std::to_string(row.alone) +
           ',' + std::to_string(row.fallbacks) + ',' + (row.applies > 0 ? fmt_double(row.apply_s) : std::string()) +
           ',' + std::to_string(row.censored) + ',' + std::to_string(row.apply_censored) + ',' +
           (row.partial ? "1" : "0") + '\n';
}

void MetricsWriter::on_start(const Simulation &sim)
{
    robots_csv_ = std::make_unique<AtomicFile>(dir_, "metrics.csv");
    team_csv_ = std::make_unique<AtomicFile>(dir_, "team.csv");
    robots_csv_->write(robot_csv_header());
    team_csv_->write(team_csv_header());
    seen_fallen_.assign(static_cast<size_t>(sim.robot_count()), false);
    note_falls(sim);
}

void MetricsWriter::note_falls(const Simulation &sim)
{
    if (sim.episode() != episode_) {  // a new episode revives every robot on a new layout
        episode_ = sim.episode();
        Json l = layout_json(sim.layout());
        l["episode"] = episode_;
        l["start_s"] = json_double(sim.time_s());
        layouts_.push_back(std::move(l));
    }
    for (int i = 0; i < sim.robot_count(); ++i) {
        const bool fallen = sim.robot(i).fallen();
        if (fallen && !seen_fallen_[static_cast<size_t>(i)])
            falls_.push_back({sim.robot(i).id(), sim.robot(i).fell_at_s(), episode_});
        seen_fallen_[static_cast<size_t>(i)] = fallen;
    }
}

void MetricsWriter::on_tick(const Simulation &sim)
{
    // Falls are rare and every robot is checked: cheap next to one physics step.
    if (sim.falls() != static_cast<int>(falls_.size()) || sim.episode() != episode_) note_falls(sim);
}

void MetricsWriter::on_interval(const Simulation &, const IntervalRow &row)
{
    robots_csv_->write(robot_csv_rows(row));
    team_csv_->write(team_csv_row(row));
    // Flushed every interval: a run killed outright keeps its rows in the .partial
    // files of its hidden temporary folder (output/run_folder.hpp).
    robots_csv_->flush();
    team_csv_->flush();

    Json robots = Json::array();
    for (size_t i = 0; i < row.robots.size(); ++i) {
        const IntervalRow::PerRobot &r = row.robots[i];
        robots.push_back(Json{{"robot", i + 1},
                              {"cleaned_m2", json_double(r.cleaned_m2)},
                              {"cleaned_total_m2", json_double(r.cleaned_total_m2)},
                              {"cleaned_units", json_double(r.cleaned_m2 / kUnitArea_m2)},
                              {"reward", json_float(r.reward)},
                              {"heuristic", heuristic_label(r.heuristic)},
                              {"fallen", r.fallen},
                              {"failed", r.failed},
                              {"msgs_sent", r.msgs_sent},
                              {"msgs_dropped", r.msgs_dropped}});
    }
    intervals_.push_back(Json{{"interval", row.interval},
                              {"end_s", json_double(row.end_s)},
                              {"partial", row.partial},
                              {"team",
                               Json{{"cleaned_m2", json_double(row.team_cleaned_m2)},
                                    {"cleaned_total_m2", json_double(row.team_cleaned_total_m2)},
                                    {"cleaned_units", json_double(row.team_cleaned_m2 / kUnitArea_m2)},
                                    {"falls_total", row.falls_total},
                                    {"msgs_sent", row.msgs_sent},
                                    {"msgs_dropped", row.msgs_dropped},
                                    {"reward", json_float(team_reward(row))},
                                    {"decisions", row.decisions},
                                    {"consensus_s", row.agreed > 0 ? json_double(row.consensus_s) : Json()},
                                    {"agreed", row.agreed},
                                    {"forced", row.forced},
                                    {"alone", row.alone},
                                    {"fallbacks", row.fallbacks},
                                    {"apply_s", row.applies > 0 ? json_double(row.apply_s) : Json()},
                                    {"censored", row.censored},
                                    {"apply_censored", row.apply_censored}}},
                              {"robots", std::move(robots)}});
}

namespace {

// Refused frames by the codec's reason, under its short names ("bad_mac", ...).
Json radio_rx_json(const RadioRxMind &rx)
{
    static const char *const kNames[PROTO_FRAME_STATUS_COUNT] = {
        "ok",           "arg",         "no_space",     "oversized",  "truncated",
        "length_mismatch", "corrupted", "bad_channel", "unknown_type", "wrong_channel",
        "payload",      "field_range", "bad_version",  "bad_mac",    "replayed"};
    static_assert(PROTO_FRAME_STATUS_COUNT == 15, "a name for every proto_frame_status_t");
    Json by = Json::object();
    for (size_t s = 1; s < rx.by_status.size(); ++s) by[kNames[s]] = rx.by_status[s];
    return Json{{"rejected", rx.rejected}, {"by_status", std::move(by)}};
}

}  // namespace

void MetricsWriter::on_finish(const Simulation &sim)
{
    note_falls(sim);
    const RadioStats &radio = sim.radio().stats();

    Json per_robot = Json::array();
    RadioRxMind radio_rx;  // the robots' refusals, summed
    for (int i = 0; i < sim.robot_count(); ++i) {
        const SimRobot &r = sim.robot(i);
        Json jr{{"robot", r.id()},
                {"cleaned_m2", json_double(r.cleaned_m2())},
                {"cleaned_units", json_double(r.cleaned_m2() / kUnitArea_m2)},
                {"fallen", r.fallen()},
                {"msgs_sent", sim.radio().stats_of(i).sent},
                {"msgs_dropped", sim.radio().stats_of(i).dropped_total()}};
        if (r.fallen()) jr["fell_at_s"] = json_double(r.fell_at_s());
        const QMind &q = r.mind().q;
        if (q.iterations > 0) {  // a Q-learning robot: what its iterations add up to
            jr["q"] = Json{{"iterations", q.iterations},   {"team_updates", q.team_updates},
                           {"teammates", q.teammates},     {"asked", q.asked},
                           {"answers", q.answers},         {"advised", q.advised},
                           {"given", q.given},             {"locked", q.locked},
                           {"stretches", q.stretches},     {"capped", q.capped},
                           {"states", q.states},           {"states_alone", q.states_alone},
                           {"reward_mean", json_double(q.reward_sum / static_cast<double>(q.iterations))}};
        }
        const MabMind &b = r.mind().mab;
        if (b.updates > 0) {  // a sharing MAB robot (mab:...:share): how often its update was a team average
            const double n = static_cast<double>(b.updates);
            jr["mab"] = Json{{"updates", b.updates},
                             {"team_updates", b.team_updates},
                             {"teammates", b.teammates},
                             {"reward_mean", json_double(b.reward_sum / n)},
                             {"learnt_mean", json_double(b.learnt_sum / n)}};
        }
        const RadioRxMind &rx = r.mind().radio_rx;
        if (rx.rejected > 0) jr["radio_rx"] = radio_rx_json(rx);
        radio_rx.rejected += rx.rejected;
        for (size_t s = 0; s < rx.by_status.size(); ++s) radio_rx.by_status[s] += rx.by_status[s];
        per_robot.push_back(std::move(jr));
    }
    Json falls = Json::array();
    for (const Fall &f : falls_)
        falls.push_back(Json{{"robot", f.robot_id}, {"time_s", json_double(f.time_s)}, {"episode", f.episode}});
    Json drops;
    for (int k = 0; k < static_cast<int>(RadioDrop::kCount); ++k)
        drops[radio_drop_name(static_cast<RadioDrop>(k))] = radio.dropped[static_cast<size_t>(k)];

    Json j;
    j["program"] = Json{{"name", "swarmhh-sim"}, {"version", program_version()}};
    j["config"] = config_json(sim.config());
    j["layout"] = layouts_.empty() ? Json() : layouts_.front();
    if (sim.config().scenario.random_sequence) j["episodes"] = layouts_;
    j["unit_area_m2"] = json_double(kUnitArea_m2);
    j["intervals"] = std::move(intervals_);
    j["totals"] = Json{{"seconds", json_double(sim.time_s())},
                       {"ticks", sim.ticks()},
                       {"team_cleaned_m2", json_double(sim.team_cleaned_m2())},
                       {"team_cleaned_units", json_double(sim.team_cleaned_m2() / kUnitArea_m2)},
                       // Of the last episode's dirt field (Environment II draws a new one per episode).
                       {"dirt_initial_m2", json_double(sim.dirt().initial_m2())},
                       {"dirt_remaining_m2", json_double(sim.dirt().remaining_m2())},
                       {"falls", sim.falls()},
                       {"msgs_sent", radio.sent},
                       {"msgs_delivered", radio.delivered},
                       {"msgs_dropped", radio.dropped_total()},
                       {"robots", std::move(per_robot)}};
    j["falls"] = std::move(falls);
    j["radio_drops"] = std::move(drops);
    // Frames the robots' firmware refused (radio_rx_t telemetry): with a
    // radio key, or when any was refused; absent otherwise, so
    // unauthenticated clean runs' metrics.json stay as they were.
    if (!sim.config().scenario.radio_key.empty() || radio_rx.rejected > 0) j["radio_rx"] = radio_rx_json(radio_rx);

    write_file_atomic(dir_, "metrics.json", j.dump(2) + "\n");
    robots_csv_->commit();
    team_csv_->commit();
    intervals_ = Json::array();
}

}  // namespace swarmhh::sim::output
