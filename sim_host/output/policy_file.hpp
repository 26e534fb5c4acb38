// Q-learning policy files on the host: one firmware policy blob
// (firmware/hh/hh_policy.h, docs/policy_format.md) per robot per file,
// "robot_<id>.qpol" in a policy folder. Written atomically
// (output/atomic_file.hpp); read back through the firmware's own loader,
// hh_policy_load, so a file the host accepts is one the robot accepts, with
// an error that names the file and the problem:
//   policy runs/x/robot_3.qpol: heuristic set 'exploring,circling' differs
//   from the run's 'exploring,circling,flocking'
// The file holds the blob's bytes and nothing else: the board image
// compiles the same bytes in (swarmhh-policy to-c).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

extern "C" {
#include "hh_policy.h"
}

namespace swarmhh::sim::output {

// The policy file of robot `robot_id`: "robot_<id>.qpol", and that name in
// folder `dir`.
std::string policy_file_name(unsigned robot_id);
std::string policy_file_path(const std::string &dir, unsigned robot_id);

// What a run expects of a policy: the identity its robots load under
// (hh_policy_identity_t) and the shape and configuration of their tables.
struct PolicyExpectation {
    std::string encoding_id;                       // e.g. "table5.1"
    unsigned state_bits = HH_QTABLE_STATE_BITS;    // 13, Table 5.1
    std::string heuristic_set;                     // canonical text, e.g. "exploring,circling"
    unsigned heuristics = 0;                       // k
    hh_qtable_config_t config = hh_qtable_default_config();
};

// A blob's header with its texts as strings (hh_policy_header_t).
struct PolicyHeader {
    unsigned version = 0;
    unsigned header_bytes = 0;
    unsigned state_bits = 0;
    unsigned value_type = 0;
    unsigned heuristics = 0;       // k
    unsigned decay = 0;            // hh_qtable_decay_t as stored
    float alpha = 0.0f;
    float gamma = 0.0f;
    float epsilon_decay = 0.0f;
    std::uint32_t epsilon_period = 0;
    float epsilon_min = 0.0f;
    float epsilon = 0.0f;
    std::uint32_t iterations = 0;
    std::string encoding_id;
    std::string heuristic_set;
    std::size_t total_bytes = 0;
};

PolicyHeader policy_header(const hh_policy_header_t &h);

// A policy read and accepted: its bytes, unchanged (what hh_policy_load
// takes), its header and its contents.
struct LoadedPolicy {
    std::vector<std::uint8_t> blob;
    PolicyHeader header;
    std::vector<float> q;              // Q(s, h) at s·k + h
    std::vector<std::uint16_t> visits; // N(s)
    // States with N(s) > 0.
    std::size_t states_visited() const;
};

// A policy, or why there is none.
struct PolicyRead {
    std::optional<LoadedPolicy> policy;
    std::string error;  // "policy <path>: <problem>"; empty when policy is set
    // The loader's verdict: HH_POLICY_OK with a policy, a rejection, or
    // nullopt when the file could not be read (or the expectation itself is
    // not a valid table).
    std::optional<hh_policy_status_t> status;
    explicit operator bool() const { return policy.has_value(); }
};

// The blob of table `t` under the expectation's texts and bit count
// (hh_policy_save). Throws std::invalid_argument with the status text if
// the save refuses.
std::vector<std::uint8_t> policy_blob(const hh_qtable_t &t, const PolicyExpectation &identity);

// Write `blob` to `path` atomically. Throws std::invalid_argument if the
// bytes are not a whole policy blob by their header (a caller bug), and
// std::runtime_error naming the file if it cannot be written.
void write_policy_file(const std::string &path, const std::vector<std::uint8_t> &blob);

// Read `path` and check it as a robot of a run with `expected` would: the
// firmware's loader, into a table with expected.heuristics heuristics and
// expected.config, under the expected identity.
PolicyRead read_policy_file(const std::string &path, const PolicyExpectation &expected);

// For tools: read `path` expecting what its own header says (its texts, k
// and learner parameters), so every other check still applies (length,
// CRC, values).
PolicyRead read_policy_file(const std::string &path);

}  // namespace swarmhh::sim::output
