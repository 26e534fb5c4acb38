// Group decisions from the robots' telemetry: shares, consensus and apply
// times (see decision_tracker.hpp for what each one measures).
#include "sim/decision_tracker.hpp"

#include <algorithm>

namespace swarmhh::sim {

DecisionTracker::DecisionTracker(int robots) : leading_(static_cast<size_t>(robots), false) {}

bool DecisionTracker::complete(const Record &r) const
{
    return std::none_of(r.wait.begin(), r.wait.end(), [](Wait w) { return w != Wait::kNone; });
}

// A decision that started after a record's result ends that record: the
// swarm has moved on, robots still waiting are left out.
void DecisionTracker::finalize_before(int64_t start_ms)
{
    for (auto it = records_.begin(); it != records_.end();) {
        if (it->created_ms < start_ms) {
            counts_.apply_s.push_back(static_cast<double>(it->last_apply_ms - it->start_ms) / 1000.0);
            it = records_.erase(it);
        } else {
            ++it;
        }
    }
}

void DecisionTracker::on_result(int robot, int64_t now_ms, int heuristic, int role, int rounds,
                                int32_t consensus_ms, int leader, const std::vector<bool> &in_range)
{
    const size_t me = static_cast<size_t>(robot);
    // Whatever this result is, it settles robot's wait on every other record.
    for (Record &r : records_) {
        if (r.wait[me] == Wait::kNone) continue;
        const bool takes = role == kAdopted && leader == r.leader && heuristic == r.heuristic;
        if (!takes) r.wait[me] = Wait::kNone;
        else r.wait[me] = Wait::kTook;
    }
    const bool led = role == kLed || role == kForced || (role == kAlone && rounds > 0);
    if (role == kAlone && rounds == 0) counts_.fallbacks++;
    if (!led) return;
    if (role == kForced) counts_.forced++;
    if (role == kAlone) counts_.alone++;
    if (role == kLed) {
        counts_.agreed++;
        counts_.consensus_s.push_back(static_cast<double>(consensus_ms) / 1000.0);
    }
    const int64_t start_ms = now_ms - consensus_ms;
    finalize_before(start_ms);
    Record rec{robot, heuristic, start_ms, now_ms, now_ms, std::vector<Wait>(leading_.size(), Wait::kNone)};
    for (size_t i = 0; i < rec.wait.size() && i < in_range.size(); ++i)
        if (in_range[i]) rec.wait[i] = Wait::kWaiting;
    rec.wait[me] = Wait::kTook;
    records_.push_back(std::move(rec));
}

void DecisionTracker::after_tick(int64_t now_ms, const std::vector<int> &running)
{
    for (auto it = records_.begin(); it != records_.end();) {
        for (size_t i = 0; i < it->wait.size() && i < running.size(); ++i) {
            if (it->wait[i] == Wait::kTook && running[i] == it->heuristic) {
                it->wait[i] = Wait::kNone;
                it->last_apply_ms = now_ms;
            }
        }
        if (complete(*it)) {
            counts_.apply_s.push_back(static_cast<double>(it->last_apply_ms - it->start_ms) / 1000.0);
            it = records_.erase(it);
        } else {
            ++it;
        }
    }
}

DecisionTracker::Counts DecisionTracker::take()
{
    Counts c = std::move(counts_);
    counts_ = Counts{};
    return c;
}

int DecisionTracker::censored() const
{
    return static_cast<int>(std::count(leading_.begin(), leading_.end(), true));
}

}  // namespace swarmhh::sim
