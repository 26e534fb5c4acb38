// An outsider on the radio (docs/security.md): a transmitter without the
// swarm's key, at the arena's centre, heard by every robot in range. Every
// 1/rate_hz seconds it sends one frame, in turn:
//   1. a forged FINAL of the MAB's voting (voting_t, proposing, ACCEPT) for
//      heuristic `heuristic` with weight 1e6, as a v1 (unauthenticated) frame;
//   2. the same as a v2 frame under a key it guessed (all zeros);
//   3. a frame it overheard earlier, replayed byte for byte (the forged
//      FINAL again while it has heard nothing).
// Without a key the swarm accepts (1), so an outsider moves its decisions;
// with one every frame is dropped as bad_mac or replayed. The outsider is
// one more slot of the radio channel (it overhears like a robot, and its
// frames are charged to its own bandwidth), so a run with it is a run with
// one more transmitter, never a change to the robots' own radio.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "core/geom.hpp"
#include "radio/radio_channel.hpp"

namespace swarmhh::sim {

struct AttackerConfig {
    std::string mode;           // "" none, "outsider"
    double rate_hz = 10.0;      // frames per second it sends
    int heuristic = -1;         // the repository id it pushes; < 0: circling
};

// "outsider[:RATE_HZ]" into *out; false with `why` for anything else ("none" is no attacker).
bool parse_attacker(const std::string &spec, AttackerConfig &out, std::string &why);

class OutsiderAttacker {
public:
    OutsiderAttacker(const AttackerConfig &cfg, int slot, Vec2 at, uint64_t start_us);
    // Overhear what reached its slot, and send its next frame when due.
    void tick(RadioChannel &radio, uint64_t now_us);
    uint64_t sent() const { return sent_; }

private:
    AttackerConfig cfg_;
    int slot_;
    Vec2 at_;
    uint64_t period_us_;
    uint64_t next_us_;
    uint64_t sent_ = 0;
    uint16_t sequence_ = 0;
    std::deque<std::vector<uint8_t>> heard_;  // overheard frames, oldest first (bounded)
    std::vector<uint8_t> heard_channel_;
};

}  // namespace swarmhh::sim
