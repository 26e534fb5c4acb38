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
    bool centre_outputs = true;        // the output layer quantised centred (tools/train/quantise.hpp)
    bool initial_model = false;        // the untrained network sent at the start (off: random until blob 1)
    bool stretch_per_iteration = true; // a held stretch of n: n experiences and steps (off: one)
};

}  // namespace swarmhh::sim
