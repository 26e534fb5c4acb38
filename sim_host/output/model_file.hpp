// DQN model files on the host: one firmware model blob (firmware/nn/
// nn_blob.h, docs/dqn.md) per robot per file, "robot_<id>.nnmb", and beside
// it the trainer's state to continue training (tools/train/
// trainer_state.hpp), "robot_<id>.ddqn", in a policy folder (the same
// folder --save-policy writes Q policies to). Written atomically
// (output/atomic_file.hpp). A model is read back through the firmware's
// own validator, nn_blob_parse, against what the run's robot expects (its
// kind, target text, inputs and outputs), so a file the host accepts is one
// the robot accepts, with an error that names the file and the problem:
//   model runs/x/robot_3.nnmb: trained for 'exploring,circling', the run's
//   robots choose among 'bridging_h,raster_h,...'
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

extern "C" {
#include "nn_blob.h"
}

namespace swarmhh::sim::output {

std::string model_file_path(const std::string &dir, unsigned robot_id);
std::string trainer_file_path(const std::string &dir, unsigned robot_id);

// Write bytes to path atomically; std::runtime_error naming the file if it
// cannot be written.
void write_bytes_file(const std::string &path, const std::vector<std::uint8_t> &bytes);

// The file's bytes, or nullopt with `why` ("cannot read: ...").
std::optional<std::vector<std::uint8_t>> read_bytes_file(const std::string &path, std::string &why);

// A model blob read and checked against `expected`, or "model <path>: <problem>".
struct ModelRead {
    std::optional<std::vector<std::uint8_t>> blob;
    std::uint32_t sequence = 0;
    std::string error;
    explicit operator bool() const { return blob.has_value(); }
};
ModelRead read_model_file(const std::string &path, const nn_blob_identity_t &expected);

}  // namespace swarmhh::sim::output
