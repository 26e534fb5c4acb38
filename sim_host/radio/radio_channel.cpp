// Radio channel: bandwidth buckets at the sender, latency and transmission
// time in flight, range and loss per receiver, bounded receive queues.
#include "radio/radio_channel.hpp"

#include <algorithm>
#include <cstring>

namespace swarmhh::sim {

const char *radio_drop_name(RadioDrop d)
{
    switch (d) {
    case RadioDrop::kLoss: return "loss";
    case RadioDrop::kRange: return "range";
    case RadioDrop::kBandwidth: return "bandwidth";
    case RadioDrop::kRxQueueFull: return "rx_queue_full";
    case RadioDrop::kRxTooLong: return "rx_too_long";
    case RadioDrop::kReceiverGone: return "receiver_gone";
    case RadioDrop::kInvalid: return "invalid";
    case RadioDrop::kCount: break;
    }
    return "?";
}

uint64_t RadioStats::dropped_total() const
{
    uint64_t n = 0;
    for (uint64_t d : dropped) n += d;
    return n;
}

RadioChannel::RadioChannel(const RadioParams &p, int robots, uint64_t seed)
    : p_(p),
      rng_(make_rng(seed, RngStream::kRadio)),
      rx_(static_cast<size_t>(robots)),
      tokens_(static_cast<size_t>(robots), static_cast<double>(p.bandwidth_Bps)),
      last_refill_us_(static_cast<size_t>(robots), 0),
      per_robot_(static_cast<size_t>(robots))
{
}

void RadioChannel::drop(int robot, RadioDrop why)
{
    total_.dropped[static_cast<size_t>(why)]++;
    per_robot_[static_cast<size_t>(robot)].dropped[static_cast<size_t>(why)]++;
}

hal_status_t RadioChannel::send(int sender, Vec2 pos, hal_radio_channel_t ch, const uint8_t *frame, size_t len,
                                uint64_t now_us)
{
    if (frame == nullptr || len == 0 || len > HAL_RADIO_FRAME_MAX || ch >= HAL_RADIO_CHANNEL_COUNT) {
        drop(sender, RadioDrop::kInvalid);
        return HAL_ERR_INVALID;
    }
    // Token bucket holding at most one second of traffic.
    const size_t s = static_cast<size_t>(sender);
    const double cap = static_cast<double>(p_.bandwidth_Bps);
    tokens_[s] = std::min(cap, tokens_[s] + static_cast<double>(now_us - last_refill_us_[s]) * 1e-6 * cap);
    last_refill_us_[s] = now_us;
    if (tokens_[s] < static_cast<double>(len)) {
        drop(sender, RadioDrop::kBandwidth);
        return HAL_ERR_FULL;
    }
    tokens_[s] -= static_cast<double>(len);

    Frame f;
    const uint64_t air_us = p_.bandwidth_Bps > 0 ? (static_cast<uint64_t>(len) * 1000000ull) / p_.bandwidth_Bps : 0;
    f.deliver_us = now_us + static_cast<uint64_t>(p_.latency_ms) * 1000ull + air_us;
    f.order = order_++;
    f.sender = sender;
    f.from = pos;
    f.ch = ch;
    f.len = static_cast<uint8_t>(len);
    std::memcpy(f.bytes.data(), frame, len);
    // Keep in_flight_ sorted; latency is the same for all, so this is
    // almost always an append.
    auto it = in_flight_.end();
    while (it != in_flight_.begin() && std::prev(it)->deliver_us > f.deliver_us) --it;
    in_flight_.insert(it, f);
    total_.sent++;
    per_robot_[s].sent++;
    return HAL_OK;
}

void RadioChannel::deliver(uint64_t now_us, const std::vector<Vec2> &pos, const std::vector<bool> &alive)
{
    const float range2 = p_.range_m * p_.range_m;
    while (!in_flight_.empty() && in_flight_.front().deliver_us <= now_us) {
        const Frame f = in_flight_.front();
        in_flight_.pop_front();
        for (size_t r = 0; r < rx_.size(); ++r) {
            if (static_cast<int>(r) == f.sender) continue;  // broadcast: not to itself
            const int ri = static_cast<int>(r);
            if (!alive[r]) { drop(ri, RadioDrop::kReceiverGone); continue; }
            if (length_sq(pos[r] - f.from) > range2) { drop(ri, RadioDrop::kRange); continue; }
            if (p_.loss_prob > 0.0f && rng_.bernoulli(p_.loss_prob)) { drop(ri, RadioDrop::kLoss); continue; }
            auto &q = rx_[r][f.ch];
            if (q.size() >= p_.rx_queue_frames) { drop(ri, RadioDrop::kRxQueueFull); continue; }
            q.push_back(f);
            total_.delivered++;
            per_robot_[r].delivered++;
        }
    }
}

size_t RadioChannel::receive(int robot, hal_radio_channel_t ch, uint8_t *buf, size_t cap)
{
    if (ch >= HAL_RADIO_CHANNEL_COUNT) return 0;
    auto &q = rx_[static_cast<size_t>(robot)][ch];
    while (!q.empty()) {
        const Frame f = q.front();
        q.pop_front();
        if (f.len > cap || buf == nullptr) {  // hal.h: dropped, never truncated
            drop(robot, RadioDrop::kRxTooLong);
            continue;
        }
        std::memcpy(buf, f.bytes.data(), f.len);
        return f.len;
    }
    return 0;
}

}  // namespace swarmhh::sim
