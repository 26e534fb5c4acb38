// Interval metrics: every interval T (Table 4.2), what each robot and the
// team cleaned by ground truth, the firmware's own reward for it, falls,
// group decisions and radio figures, as one IntervalRow for the writers.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "sim/decision_tracker.hpp"

namespace swarmhh::sim {

class RadioChannel;
class SimRobot;

// One interval's figures, ready for the metrics writers.
struct IntervalRow {
    int interval = 0;
    double end_s = 0.0;
    // The run's last interval, cut short because the run's length is not a
    // multiple of T: its figures cover less than T.
    bool partial = false;
    struct PerRobot {
        double cleaned_m2 = 0.0;      // ground truth, this interval
        double cleaned_total_m2 = 0.0;
        float reward = 0.0f;          // the firmware's own, this interval
        int heuristic = -1;           // what its telemetry says it runs; -1 (none) once failed
        bool fallen = false;
        bool failed = false;          // stopped by SimConfig::failures (--fail) by the interval's end
        uint64_t msgs_sent = 0;       // cumulative
        uint64_t msgs_dropped = 0;    // cumulative, at this robot as receiver or sender
    };
    std::vector<PerRobot> robots;
    double team_cleaned_m2 = 0.0;
    double team_cleaned_total_m2 = 0.0;
    int falls_total = 0;
    // Group decisions (MAB controller) that ended in this interval, counted
    // once at the robot that led each (decision_tracker.hpp): decisions =
    // agreed + forced + alone; fallbacks (followers that gave up) apart.
    // consensus_s: mean time from proposal to agreement over the agreed
    // ones [s] (Table 7.3); apply_s: mean time from the leader's request to
    // the last taker running the heuristic, over the decisions whose apply
    // completed in this interval [s]; NaN with none. censored and
    // apply_censored: decisions (leads) and applies still open at the run's
    // end, on the last row only.
    int decisions = 0;
    int agreed = 0;
    int forced = 0;
    int alone = 0;
    int fallbacks = 0;
    double consensus_s = std::numeric_limits<double>::quiet_NaN();
    int applies = 0;
    double apply_s = std::numeric_limits<double>::quiet_NaN();
    int censored = 0;
    int apply_censored = 0;
    uint64_t msgs_sent = 0;
    uint64_t msgs_dropped = 0;
};

// Collects one interval's figures while it runs, closes it into a row, and
// hands the row out once the firmware has reported its reward for it (at
// its next tick: the firmware closes its own interval T at the same time).
class IntervalMetrics {
public:
    IntervalMetrics() = default;
    explicit IntervalMetrics(int robots) : cleaned_m2_(static_cast<size_t>(robots), 0.0), decisions_(robots) {}

    // Ground truth: robot i cleaned m2 this tick.
    void add_cleaned(int robot, double m2) { cleaned_m2_[static_cast<size_t>(robot)] += m2; }
    // The group decisions seen through the robots' telemetry.
    DecisionTracker &decisions() { return decisions_; }
    // The run ends at the next close: count what is still open.
    void set_final() { final_ = true; }
    // The next close ends an interval shorter than T (the run's end).
    void set_partial() { partial_ = true; }

    // Close the interval that ends at end_s; the row waits for the rewards.
    void close(double end_s, const std::vector<std::unique_ptr<SimRobot>> &robots, const RadioChannel &radio,
               int falls_total);
    // A closed row is waiting for take().
    bool pending() const { return pending_; }
    // The closed row, each robot's reward the one its firmware reported for
    // that interval (0 if it reported none); no longer pending.
    const IntervalRow &take(const std::vector<std::unique_ptr<SimRobot>> &robots);

private:
    int interval_ = 0;
    bool pending_ = false;
    std::vector<double> cleaned_m2_;   // per robot, since the last close
    DecisionTracker decisions_;
    bool final_ = false;
    bool partial_ = false;
    IntervalRow row_;
};

}  // namespace swarmhh::sim
