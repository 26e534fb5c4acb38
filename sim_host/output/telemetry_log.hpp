// The telemetry log: every telemetry message of a run (the simulator's pose
// and LED reports and the firmware's heuristic and reward reports) as an LCM
// log file that LCM's own tools read (lcm-logplayer, lcm-logplayer-gui).
//
// Timestamps are SIMULATED time in microseconds, epoch 0 = the start of the
// run. LCM 1.3.1's file:// provider (lcm_create("file://...?mode=w")) stamps
// each event with the wall clock (gettimeofday; checked: a log written
// through it carries the time of writing), which would make two identical
// runs write different logs. So the log is written with LCM's eventlog API
// (lcm_eventlog_write_event), whose events carry the timestamp we give
// them, and a run's log is a pure function of its inputs (DESIGN.md 4).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "output/atomic_file.hpp"
#include "sim/simulation.hpp"

extern "C" {
#include "swarmhh/proto/payload.h"
}

struct _lcm_eventlog_t;

namespace swarmhh::sim::output {

// The log's channel for a telemetry type: SWARMHH_POSE, SWARMHH_LED,
// SWARMHH_HEURISTIC, SWARMHH_REWARD, SWARMHH_DECISION, SWARMHH_LEAD,
// SWARMHH_Q, SWARMHH_MAB (a sharing MAB's updates), SWARMHH_DQN (a DQN robot's
// transitions); nullptr for a radio, host-to-robot or unknown type.
const char *telemetry_channel(uint8_t type_id);

class TelemetryLog final : public RunObserver {
public:
    // Writes dir/name (default telemetry.lcmlog); `dir` must exist by on_start.
    explicit TelemetryLog(std::string dir, std::string name = "telemetry.lcmlog");
    ~TelemetryLog() override;

    void on_start(const Simulation &sim) override;
    void on_telemetry(const Simulation &sim, int robot, uint8_t type_id, const uint8_t *payload, size_t len) override;
    void on_finish(const Simulation &sim) override;

    uint64_t events_written() const { return events_; }
    // Messages of a type with no channel (none today): counted, not logged.
    uint64_t events_skipped() const { return skipped_; }

private:
    void close();

    std::string dir_, name_;
    std::unique_ptr<AtomicPath> path_;
    _lcm_eventlog_t *log_ = nullptr;
    uint64_t events_ = 0;
    uint64_t skipped_ = 0;
};

}  // namespace swarmhh::sim::output
