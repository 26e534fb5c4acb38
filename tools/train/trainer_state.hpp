// A DDQN trainer's state as a file, to continue training where a run
// stopped (swarmhh-sim --save-policy / --load-policy for the dqn
// controllers, swarmhh-train --resume): both networks' float parameters,
// Adam's first and second moments and step count, the trainer's gradient
// step count and the sequence of the last blob sent. Not in it: the replay
// memory (a resumed trainer trains again once it has stored Table 6.1's
// 400 new transitions) and the mini-batch generator (seeded by the run).
//
// Format version 1, little-endian, f32 IEEE-754 binary32:
//   0   8  magic "SWHHDDQN"
//   8   2  version = 1
//   10  2  layers L (1 .. 8)
//   12  2·(L+1)  sizes n_0 .. n_L
//   ..  8  gradient steps, 8 Adam steps, 4 blob sequence
//   ..  per layer l (O = n_{l+1}, I = n_l), each matrix column-major:
//       online W (O·I), online b (O), target W, target b, Adam m_W, v_W, m_b, v_b
//   end−4  4  CRC-32/ISO-HDLC of every byte before it (hh_policy_crc32)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ddqn.hpp"

namespace swarmhh::train {

std::vector<uint8_t> save_trainer_state(const DdqnTrainer &t, uint32_t sequence);

// Restore `t` (whose shape is the run's) from `bytes`; the blob sequence
// into *sequence. Throws std::invalid_argument naming the problem (short,
// magic, version, shape differs from the run's "13-64-64-64-64-8", length,
// CRC, a parameter not finite); on a throw `t` is unchanged.
void load_trainer_state(DdqnTrainer &t, const std::vector<uint8_t> &bytes, uint32_t *sequence);

// The shape as text, "13-64-64-64-64-8".
std::string shape_text(const std::vector<int> &sizes);

} // namespace swarmhh::train
