// Post-training quantisation of the trainer's float network to the
// firmware's int8 model blob (firmware/nn/nn_blob.h), and the bit-exact
// integer reference of the firmware's arithmetic (firmware/nn/nn_dense.h),
// written here independently of the firmware's C: the firmware's outputs
// must equal reference_forward's bit for bit (tests/unit/tools/train).
//
// Calibration (what fixes each scale):
//  - input: the caller's s_x; for chapter 5's 13 state bits in {0, 1}
//    (Table 5.1), s_x = 1/127, so bit 1 is code 127 (no input error);
//  - weights: symmetric, s_w = max |w| / 127 per output row (per-channel)
//    or over the layer (per-layer); codes round to nearest, in −127 .. 127;
//  - activations: s_l = max over the calibration inputs of layer l's float
//    output (after ReLU for hidden layers, |Q| for the output, or |Q − its
//    mean over the outputs| with centre_outputs) / 127: "max"
//    calibration, so no calibration input saturates. The default
//    calibration set is every input of n_0 bits (all 2^13 = 8192 states of
//    Table 5.1: the whole domain, so no state the robot meets saturates);
//  - biases: q_b = round(b / (s_x,l · s_w)), clamped to ±2^30;
//  - requantisation: M, n with M · 2^−n ≈ s_x,l · s_w / s_l, M in
//    [2^30, 2^31) (31 significant bits), n in 1 .. 62.
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <string>
#include <vector>

#include "mlp.hpp"

namespace swarmhh::train {

struct QuantLayer {
    int n_in = 0;
    int n_out = 0;
    std::vector<int8_t> weights;     // n_out × n_in, row-major, unpadded
    std::vector<int32_t> bias;       // n_out
    std::vector<int32_t> multiplier; // n_out (per channel) or 1
    std::vector<uint8_t> shift;      // the same count
    bool relu = false;
};

struct QuantNet {
    std::vector<QuantLayer> layers;
    bool per_channel = true;
    float input_scale = 1.0f / 127.0f;
    float output_scale = 1.0f;
};

struct QuantOptions {
    bool per_channel = true;
    float input_scale = 1.0f / 127.0f; // s_x: the real value of input code 1
    // Quantise the output layer centred: its weights and bias minus their
    // mean over the outputs, so the int8 outputs are Q(s, h) − mean_h Q(s, h)
    // (every argmax as the float network's, and Eq. 5.8's max − min too).
    // A Q-network's outputs share most of their value in a state (with
    // γ = 0.99 the value of going on), so uncentred "max" calibration
    // spends the 127 codes on that shared part and rounds the differences
    // that choose a heuristic to ties. The DQN trainers' blobs are centred
    // (sim/dqn_host.hpp); the default, uncentred, is what the board's check
    // model was generated with.
    bool centre_outputs = false;
};

// M and n with M · 2^−n the closest such value to `real` (> 0): M in
// [2^30, 2^31) where n allows, n clamped to 1 .. 62.
struct Multiplier {
    int32_t m;
    uint8_t n;
};
Multiplier quantise_multiplier(double real);

// Every n-bit input vector (n ≤ 20) as columns of 0 / 1, bit 0 first: the
// default calibration set.
Eigen::MatrixXf all_binary_inputs(int n);

// The int8 network of `net`, calibrated on the columns of `calibration`.
QuantNet quantise(const Mlp<float> &net, const Eigen::MatrixXf &calibration, const QuantOptions &opt = {});

// The int8 input codes of real inputs x: round(x / s_x), clamped to int8.
std::vector<int8_t> quantise_input(const QuantNet &q, const Eigen::VectorXf &x);

// The firmware's arithmetic, independently: int64 products and an exact
// floor division for the rounding (not an arithmetic shift).
int8_t reference_requantize(int32_t acc, int32_t m, uint8_t n, bool relu);
std::vector<int8_t> reference_forward(const QuantNet &q, const std::vector<int8_t> &in);

// The blob of nn_blob.h version 1, from its table.
struct BlobMeta {
    uint8_t target_kind = 1; // 1 heuristics, 2 action bins
    std::string target;      // the heuristic set's canonical text or the bins' name
    uint32_t sequence = 1;
};
std::vector<uint8_t> write_blob(const QuantNet &q, const BlobMeta &meta);

// Over the columns of x: the share whose argmax (lowest index among equals)
// is the same for the float network and its int8 version.
double argmax_agreement(const Mlp<float> &net, const QuantNet &q, const Eigen::MatrixXf &x);

} // namespace swarmhh::train
