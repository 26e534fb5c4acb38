// Group decisions as the host sees them through every robot's telemetry
// (group_decision_t, group_lead_t, robot_heuristic_t; DESIGN.md invariant
// 8): how each decision came about, counted once at the robot that led it,
// and how long it took from the leader's request to the last robot that
// took it running the decided heuristic (radio latency, loss and locked
// heuristics included).
//
// What is counted, per decision led (a result of role LED, FORCED or ALONE
// with rounds ≥ 1 at the robot that proposed / requested):
//   agreed   LED: Eq. 4.6 met over ≥ 1 reply (voting), or Eq. 4.7 / 4.8
//            over ≥ 1 peer row (score exchange);
//   forced   FORCED: voting's max_rounds were all rejected, the candidate
//            was imposed;
//   alone    ALONE with rounds ≥ 1: it led and heard nobody.
// A follower that gave up on a silent leader (ALONE, rounds 0) led no
// decision: it is counted apart, as a fallback, in no share.
// consensus_s is the leader's own time from its first proposal / request to
// its result, over agreed decisions only.
//
// apply_s, per decision led (agreed, forced or alone: the time the swarm
// takes to switch, however it was decided): from the leader's first proposal / request
// (its result's time less its consensus time) to the tick at which the last
// of its takers runs the decided heuristic. Takers: the leader and every
// robot that reports adopting its FINAL (group_decision_t leader_id) with
// that heuristic. The robots in radio range of the leader at its result,
// alive and not failed, are waited for: each is done when it has taken and
// runs the heuristic, or when it reports any other result (a fallback, its
// own decision, another leader's FINAL). The decision's apply time is
// recorded in the interval in which every one is done, or in which a later
// decision starts (robots still waiting are then left out); one still open
// at the run's end is counted as apply-censored.
//
// censored: leads still open at the run's end (group_lead_t leading = 1
// without a later 0), one per decision the run's end cut short.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swarmhh::sim {

class DecisionTracker {
public:
    // Roles as group_decision_t's ROLE_* values.
    enum Role : int { kLed = 0, kAdopted = 1, kAlone = 2, kForced = 3 };

    DecisionTracker() = default;
    explicit DecisionTracker(int robots);

    // Robot index `robot` reported a result at now_ms [ms]. `leader` is the
    // index of the robot whose decision it is; in_range, for a result it
    // led, the robots that can hear it (by index).
    void on_result(int robot, int64_t now_ms, int heuristic, int role, int rounds, int32_t consensus_ms,
                   int leader, const std::vector<bool> &in_range);
    // Robot index `robot` began (true) or stopped leading.
    void on_lead(int robot, bool leading) { leading_[static_cast<size_t>(robot)] = leading; }
    // After every robot's firmware ran this tick: running[i] is the
    // heuristic robot i runs (its last robot_heuristic_t).
    void after_tick(int64_t now_ms, const std::vector<int> &running);

    struct Counts {
        int agreed = 0;
        int forced = 0;
        int alone = 0;
        int fallbacks = 0;
        std::vector<double> consensus_s;  // agreed
        std::vector<double> apply_s;      // every decision led, recorded when complete
    };
    // Since the last take, and cleared.
    Counts take();
    // At the run's end.
    int censored() const;
    int apply_censored() const { return static_cast<int>(records_.size()); }

private:
    enum class Wait : uint8_t { kNone, kWaiting, kTook };
    struct Record {
        int leader;
        int heuristic;
        int64_t start_ms;
        int64_t created_ms;
        int64_t last_apply_ms;
        std::vector<Wait> wait;  // per robot
    };
    void finalize_before(int64_t start_ms);
    bool complete(const Record &r) const;

    std::vector<bool> leading_;
    std::vector<Record> records_;
    Counts counts_;
};

}  // namespace swarmhh::sim
