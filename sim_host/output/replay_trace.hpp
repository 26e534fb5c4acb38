// The replay trace (replay.json, only with --replay-trace): what a replay of
// the run needs beside telemetry.lcmlog and metrics.json, which hold neither
// the pillars' positions nor the dirt map nor the gripper links: the
// obstacles' centres whenever they move (and at the start), a downsampled
// dirt map every `dirt_period_s`, and every gripper link and robot state
// (running, fallen, failed) every `sample_period_s`. Read by swarmhh-view
// (tools/view). Written atomically at on_finish.
#pragma once

#include <string>
#include <vector>

#include "core/geom.hpp"
#include "output/format.hpp"
#include "sim/simulation.hpp"

namespace swarmhh::sim::output {

struct ReplayTraceConfig {
    double dirt_period_s = 10.0;    // a dirt frame every this [s] (and at the end)
    double sample_period_s = 1.0;   // links and states every this [s]: the pose log's period
    int dirt_px = 160;              // the dirt frames' longer side [cells]
};

class ReplayTrace final : public RunObserver {
public:
    ReplayTrace(std::string dir, ReplayTraceConfig cfg);

    void on_start(const Simulation &sim) override;
    void on_tick(const Simulation &sim) override;
    void on_finish(const Simulation &sim) override;

    // The dirt map now, block-averaged to at most cfg.dirt_px on its longer
    // side, one byte per cell (0 clean .. 255 untouched), rows from y = 0
    // up; base64 (tests).
    static Json dirt_frame(const Simulation &sim, int dirt_px);

private:
    void sample(const Simulation &sim);

    std::string dir_;
    ReplayTraceConfig cfg_;
    Json obstacles_ = Json::array();
    Json dirt_ = Json::array();
    Json samples_ = Json::array();
    std::vector<Vec2> last_obstacles_;
    uint64_t dirt_every_ = 1, sample_every_ = 1;
};

}  // namespace swarmhh::sim::output
