// The radio channel model (§3.2.3, Table 3.1): broadcast frames on two
// logical channels, limited by range, with configurable latency, loss
// probability and per-robot bandwidth, and bounded receive queues. Every
// frame that does not arrive is counted under its cause.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "core/geom.hpp"
#include "core/rng.hpp"
#include "swarmhh/hal/hal.h"

namespace swarmhh::sim {

struct RadioParams {
    float range_m = HAL_RADIO_RANGE_M;  // Table 3.1
    uint32_t latency_ms = 5;         // air time + stack, fixed part
    float loss_prob = 0.0f;          // per frame and receiver
    uint32_t bandwidth_Bps = 31250;  // per robot: 250 kbit/s, an 802.15.4-class radio
    uint32_t rx_queue_frames = 32;   // per robot and channel
};

enum class RadioDrop : int {
    kLoss = 0,        // lost on the air (loss_prob)
    kRange,           // receiver farther than range_m
    kBandwidth,       // sender exceeded its bandwidth
    kRxQueueFull,     // receiver's queue full
    kRxTooLong,       // receiver's buffer smaller than the frame
    kReceiverGone,    // receiver fell before delivery
    kInvalid,         // bad length or channel at send
    kCount
};
const char *radio_drop_name(RadioDrop d);

struct RadioStats {
    uint64_t sent = 0;        // frames accepted for transmission
    uint64_t delivered = 0;   // (frame, receiver) pairs delivered
    std::array<uint64_t, static_cast<size_t>(RadioDrop::kCount)> dropped{};
    uint64_t dropped_total() const;
};

class RadioChannel {
public:
    RadioChannel() = default;
    RadioChannel(const RadioParams &p, int robots, uint64_t seed);

    // The robot's HAL send: broadcast from `sender` at `pos`.
    hal_status_t send(int sender, Vec2 pos, hal_radio_channel_t ch, const uint8_t *frame, size_t len,
                      uint64_t now_us);
    // Move frames whose delivery time has come into receive queues.
    // `alive[i]` and `pos[i]` describe receiver i now.
    void deliver(uint64_t now_us, const std::vector<Vec2> &pos, const std::vector<bool> &alive);
    // The robot's HAL receive.
    size_t receive(int robot, hal_radio_channel_t ch, uint8_t *buf, size_t cap);

    const RadioStats &stats() const { return total_; }
    const RadioStats &stats_of(int robot) const { return per_robot_[static_cast<size_t>(robot)]; }
    const RadioParams &params() const { return p_; }

private:
    struct Frame {
        uint64_t deliver_us;
        uint64_t order;      // send order: ties resolved deterministically
        int sender;
        Vec2 from;
        hal_radio_channel_t ch;
        uint8_t len;
        std::array<uint8_t, HAL_RADIO_FRAME_MAX> bytes;
    };
    void drop(int robot, RadioDrop why);

    RadioParams p_;
    Rng rng_;
    std::deque<Frame> in_flight_;  // sorted by (deliver_us, order)
    std::vector<std::array<std::deque<Frame>, HAL_RADIO_CHANNEL_COUNT>> rx_;
    std::vector<double> tokens_;    // bandwidth bucket [bytes]
    std::vector<uint64_t> last_refill_us_;
    uint64_t order_ = 0;
    RadioStats total_;
    std::vector<RadioStats> per_robot_;  // sent by, and dropped at, each robot
};

}  // namespace swarmhh::sim
