// Interval metrics: closing an interval into its row, and the firmware's
// reward filled in once it has reported it.
#include "sim/interval_metrics.hpp"

#include "radio/radio_channel.hpp"
#include "sim/sim_robot.hpp"

namespace swarmhh::sim {

void IntervalMetrics::close(double end_s, const std::vector<std::unique_ptr<SimRobot>> &robots,
                            const RadioChannel &radio, int falls_total)
{
    row_ = IntervalRow{};
    row_.interval = interval_;
    row_.end_s = end_s;
    row_.partial = partial_;
    partial_ = false;
    for (const auto &r : robots) {
        IntervalRow::PerRobot pr;
        double &cleaned = cleaned_m2_[static_cast<size_t>(r->index())];
        pr.cleaned_m2 = cleaned;
        pr.cleaned_total_m2 = r->cleaned_m2();
        pr.failed = r->failed();
        pr.fallen = r->fallen();
        // A failed or fallen robot runs nothing: its last telemetry would
        // still name a heuristic. Like `failed`, from the interval it stopped in.
        pr.heuristic = pr.failed || pr.fallen ? -1 : r->mind().heuristic;
        const RadioStats &st = radio.stats_of(r->index());
        pr.msgs_sent = st.sent;
        pr.msgs_dropped = st.dropped_total();
        row_.team_cleaned_m2 += pr.cleaned_m2;
        row_.team_cleaned_total_m2 += pr.cleaned_total_m2;
        row_.robots.push_back(pr);
        cleaned = 0.0;
    }
    row_.falls_total = falls_total;
    const DecisionTracker::Counts c = decisions_.take();
    row_.agreed = c.agreed;
    row_.forced = c.forced;
    row_.alone = c.alone;
    row_.fallbacks = c.fallbacks;
    row_.decisions = c.agreed + c.forced + c.alone;
    const auto mean = [](const std::vector<double> &v) {
        double sum = 0.0;
        for (double t : v) sum += t;
        return v.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(v.size());
    };
    row_.consensus_s = mean(c.consensus_s);
    row_.applies = static_cast<int>(c.apply_s.size());
    row_.apply_s = mean(c.apply_s);
    row_.msgs_sent = radio.stats().sent;
    row_.msgs_dropped = radio.stats().dropped_total();
    pending_ = true;
    interval_++;
}

const IntervalRow &IntervalMetrics::take(const std::vector<std::unique_ptr<SimRobot>> &robots)
{
    for (size_t i = 0; i < robots.size(); ++i) {
        const RobotMind &m = robots[i]->mind();
        row_.robots[i].reward = m.last_interval == row_.interval ? m.last_reward : 0.0f;
    }
    if (final_) {  // the run's last row: what its end cut short
        row_.censored = decisions_.censored();
        row_.apply_censored = decisions_.apply_censored();
    }
    pending_ = false;
    return row_;
}

}  // namespace swarmhh::sim
