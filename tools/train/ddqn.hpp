// The host side of chapter 6's Double DQN (Alg. 13 over actions, Alg. 14
// over heuristics): one trainer per robot (decentralised: it learns only
// from the transitions it is given), an online network θ and a target
// network θ', Adam, the replay memory, and Table 6.1's parameters.
//
// Readings of the thesis:
//  - The target (Eq. 6.3, 6.4; Alg. 14 line 20) is van Hasselt's Double
//    DQN: the online network selects, the target network evaluates,
//      y = r + γ · Q(s', argmax_h Q(s', h; θ); θ').
//    Eq. 6.3 as printed writes an outer max and S_t inside Q, which would
//    make the target not depend on s'; Alg. 14 line 20 and [134] read as
//    above, and that is what this does. The task never terminates (a
//    robot runs until the experiment stops), so no transition is terminal.
//  - The loss (Eq. 6.5, 6.6) is the mean over the mini-batch of
//    (y − Q(s, h; θ))², y held fixed, only the taken h's output trained.
//  - One gradient step per call (Alg. 14 line 21), from a mini-batch of
//    32 (Table 6.1) once at least 400 transitions are stored (Table 6.1's
//    "minimum experience to start training").
//  - The target network's period is not in the thesis: θ' ← θ every
//    target_period = 100 gradient steps (a hard copy), and at the start.
//  - ε-greedy selection (Table 6.1: ε 0.5, decay 0.2 per 200 iterations)
//    is the robot's, not the trainer's: the robot acts with the int8
//    network it was sent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "adam.hpp"
#include "mlp.hpp"
#include "replay.hpp"
#include "rng.hpp"

namespace swarmhh::train {

struct DdqnConfig {
    std::vector<int> sizes{ 13, 64, 64, 64, 64, 8 }; // Fig. 6.1
    AdamConfig adam{};                               // Table 6.1
    float gamma = 0.99f;                             // Table 6.1: discount factor
    std::size_t batch = 32;                          // Table 6.1
    std::size_t replay_capacity = 15000;             // Table 6.1: maximum stored experience
    std::size_t min_replay = 400;                    // Table 6.1: minimum experience to start training
    uint64_t target_period = 100;                    // not in the thesis: θ' ← θ every this many steps
    uint64_t seed = 1;                               // initial weights and mini-batches
};

DdqnConfig ddqn_default_config();

// Eq. 6.4's targets for a batch: q_online_next and q_target_next are the
// online and target networks' outputs at s' (outputs × B), r the rewards.
Eigen::VectorXf ddqn_targets(const Eigen::MatrixXf &q_online_next, const Eigen::MatrixXf &q_target_next,
                             const Eigen::VectorXf &r, float gamma);

class DdqnTrainer {
public:
    explicit DdqnTrainer(const DdqnConfig &cfg);

    // Alg. 14 line 18: store a transition (state vectors of n_0).
    void observe(const Eigen::VectorXf &s, int action, float reward, const Eigen::VectorXf &s_next);

    // Lines 19–21: one mini-batch gradient step; false (nothing changed)
    // while fewer than min_replay transitions are stored.
    bool train_step();

    const Mlp<float> &online() const { return online_; }
    const Mlp<float> &target() const { return target_; }
    const Replay &replay() const { return replay_; }
    const DdqnConfig &config() const { return cfg_; }
    uint64_t steps() const { return steps_; }
    float last_loss() const { return last_loss_; }

    // Multiply-adds of one train_step's matrix products (for the benchmark).
    double flops_per_step() const;

    // What continuing a run needs (trainer_state.hpp writes and reads it):
    // both networks, Adam's moments and step count, and the step count.
    // The replay memory and the mini-batch generator are not part of it.
    Mlp<float> &online_mut() { return online_; }
    Mlp<float> &target_mut() { return target_; }
    Adam<float> &adam() { return adam_; }
    const Adam<float> &adam() const { return adam_; }
    void set_steps(uint64_t s) { steps_ = s; }

private:
    DdqnConfig cfg_;
    Rng rng_;
    Mlp<float> online_;
    Mlp<float> target_;
    Adam<float> adam_;
    Replay replay_;
    uint64_t steps_ = 0;
    float last_loss_ = 0.0f;
};

} // namespace swarmhh::train
