// The host's part of chapter 6's deep Q-learning for one simulated robot:
// the Double-DQN trainer of tools/train (Eigen, Table 6.1) fed by the
// robot's dqn_transition_t telemetry, answering with a new int8 model blob
// every K gradient steps, cut into model_chunk_t messages for the robot's
// model channel (hal_ops_t.model_receive). The firmware never links the
// trainer: the simulator plays the host a real robot would report to.
//
// Values (DqnTrainingConfig below): K = 100 gradient steps between blobs
// (not in the thesis: the thesis's robots train on board and act with the
// network they train, so a blob a minute is a reading); the blob is Fig.
// 6.1's network quantised per output channel and calibrated on all 8192
// states (tools/train/quantise.hpp); rewards are multiplied by 0.01 before
// they are stored (not in the thesis: r_u in percent units is 0-50 per
// iteration, so γ = 0.99 puts Q near 10^3, where Adam's α = 0.001 moves a
// network's outputs too slowly; a constant scale leaves every argmax, the
// only thing the robot reads, at the fixed point; Adam's path to it is
// not scale-free). One transition is one stored experience and one
// gradient step (Alg. 14 lines 18-21); a held stretch of n iterations (one
// transition with its mean reward) is stored n times with n steps, at most
// kStretchCopiesMax, as the Q controller applies its target once per
// iteration of the stretch (stretch_per_iteration; off: once). The blob's
// output layer is centred (QuantOptions.centre_outputs) so that the int8
// grid resolves the differences between heuristics; with initial_model
// the untrained network is sent at the start (on_start).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ddqn.hpp"
#include "sim/dqn_training.hpp"

extern "C" {
#include "swarmhh/proto/payload.h"
}

namespace swarmhh::sim {



// A held stretch's copies at most (the Q controller's hold cap is 180 s).
inline constexpr int kStretchCopiesMax = 600;

// What a trainer has done, for tests and the console.
struct DqnHostCounters {
    uint64_t transitions = 0;     // dqn_transition_t messages taken
    uint64_t refused = 0;         // ... refused (another robot's, a choice outside the network)
    uint64_t steps = 0;           // gradient steps
    uint64_t blobs = 0;           // blobs sent
    uint64_t chunks = 0;          // model_chunk_t messages sent
};

class DqnHost {
public:
    // For robot `robot_id`: a network of `outputs` outputs (the set's size
    // or the action bins) under the blob target (kind, text) its firmware
    // expects; the trainer's seed (initial weights, mini-batches).
    DqnHost(uint16_t robot_id, uint8_t target_kind, std::string target, int outputs, uint64_t seed,
            const DqnTrainingConfig &cfg);

    // Alg. 14 lines 18-21 for one transition; appends the model-channel
    // messages of a new blob to `out` when one is due.
    void on_transition(const swarmhh_telemetry_dqn_transition_t &t, std::vector<std::vector<uint8_t>> &out);

    // At the run's start: the untrained network as blob 1, so the robot
    // acts on a network from its first iteration as Alg. 13 and 14 do
    // (lines 3, 6-8: initialise the network, then act ε-greedily on it);
    // false (nothing sent) with initial_model off or after a loaded model.
    bool on_start(std::vector<std::vector<uint8_t>> &out);

    // The current float network as the robot's blob (sequence `sequence`).
    std::vector<uint8_t> blob(uint32_t sequence) const;

    const train::DdqnTrainer &trainer() const { return trainer_; }
    train::DdqnTrainer &trainer() { return trainer_; }
    const DqnHostCounters &counters() const { return counters_; }
    uint32_t sequence() const { return sequence_; }
    // Continue numbering after a loaded model (a blob's sequence must grow).
    void set_sequence(uint32_t s) { sequence_ = s; }

private:
    void send_blob(std::vector<std::vector<uint8_t>> &out);

    uint16_t robot_id_;
    uint8_t target_kind_;
    std::string target_;
    DqnTrainingConfig cfg_;
    train::DdqnTrainer trainer_;
    uint32_t sequence_ = 0;
    DqnHostCounters counters_;
};

// A blob as the model-channel messages that carry it to robot `robot_id`
// (encoded model_chunk_t payloads, offset order). Throws
// std::invalid_argument for an empty blob or one over TOTAL_MAX.
std::vector<std::vector<uint8_t>> dqn_model_chunks(uint16_t robot_id, uint32_t sequence,
                                                   const std::vector<uint8_t> &blob);

// Table 5.1's packed state as the network's input vector (bit i → 0 or 1).
Eigen::VectorXf dqn_state_input(uint16_t state, int bits);

}  // namespace swarmhh::sim
