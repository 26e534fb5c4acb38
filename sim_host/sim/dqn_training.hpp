// The configuration of the simulator's in-process DQN trainers
// (sim/dqn_host.hpp: what each value is and where it comes from), apart
// from the trainer so that SimConfig does not pull in Eigen.
#pragma once

#include <cstdint>

namespace swarmhh::sim {

struct DqnTrainingConfig {
    bool enabled = true;               // train in process (off: robots act randomly, never sent a model)
    uint64_t blob_period_steps = 100;  // K: a new blob every K gradient steps (not in the thesis)
    float reward_scale = 0.01f;        // stored r = r_percent · this (not in the thesis, above)
    bool per_channel = true;           // quantisation per output channel (docs/dqn.md)
};

}  // namespace swarmhh::sim
