// The outsider on the radio (attacker.hpp says what it sends and why).
#include "sim/attacker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

extern "C" {
#include "behaviours/heuristic.h"
#include "swarmhh/proto/frame.h"
}

namespace swarmhh::sim {
namespace {

constexpr size_t kHeardMax = 64;           // overheard frames kept for replay
constexpr uint16_t kForgedSender = 4242;   // the id its forged frames claim
constexpr float kForgedWeight = 1e6f;      // "maximal" weight

}  // namespace

bool parse_attacker(const std::string &spec, AttackerConfig &out, std::string &why)
{
    AttackerConfig c;
    if (spec.empty() || spec == "none") {
        out = c;
        return true;
    }
    const size_t colon = spec.find(':');
    const std::string mode = spec.substr(0, colon);
    if (mode != "outsider") {
        why = "attacker: unknown mode '" + mode + "' (have: outsider)";
        return false;
    }
    c.mode = mode;
    if (colon != std::string::npos) {
        const std::string rate = spec.substr(colon + 1);
        char *end = nullptr;
        const double r = std::strtod(rate.c_str(), &end);
        if (rate.empty() || end != rate.c_str() + rate.size() || !(r > 0.0) || r > 1000.0) {
            why = "attacker: the rate must be a number of frames per second in (0, 1000], not '" + rate + "'";
            return false;
        }
        c.rate_hz = r;
    }
    out = c;
    return true;
}

OutsiderAttacker::OutsiderAttacker(const AttackerConfig &cfg, int slot, Vec2 at, uint64_t start_us)
    : cfg_(cfg),
      slot_(slot),
      at_(at),
      period_us_(std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(1e6 / cfg.rate_hz)))),
      next_us_(start_us)
{
}

void OutsiderAttacker::tick(RadioChannel &radio, uint64_t now_us)
{
    // Overhear: everything that reached its slot since the last tick.
    for (int ch = 0; ch < HAL_RADIO_CHANNEL_COUNT; ++ch) {
        uint8_t buf[HAL_RADIO_FRAME_MAX];
        size_t len;
        while ((len = radio.receive(slot_, static_cast<hal_radio_channel_t>(ch), buf, sizeof buf)) > 0) {
            heard_.emplace_back(buf, buf + len);
            heard_channel_.push_back(static_cast<uint8_t>(ch));
            if (heard_.size() > kHeardMax) {
                heard_.pop_front();
                heard_channel_.erase(heard_channel_.begin());
            }
        }
    }
    while (now_us >= next_us_) {
        next_us_ += period_us_;
        const int kind = static_cast<int>(sent_ % 3);
        uint8_t frame[PROTO_FRAME_MAX];
        size_t len = 0;
        hal_radio_channel_t ch = HAL_RADIO_HH;
        if (kind == 2 && !heard_.empty()) {
            const size_t pick = static_cast<size_t>(sent_ / 3) % heard_.size();
            len = heard_[pick].size();
            std::copy(heard_[pick].begin(), heard_[pick].end(), frame);
            ch = static_cast<hal_radio_channel_t>(heard_channel_[pick]);
        } else {
            const int h = cfg_.heuristic >= 0 ? cfg_.heuristic : static_cast<int>(BHV_CIRCLING);
            const swarmhh_radio_voting_t v = {
                static_cast<int16_t>(kForgedSender), 1, static_cast<int8_t>(h),
                SWARMHH_RADIO_VOTING_T_VERDICT_ACCEPT, kForgedWeight};
            const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_VOTING, kForgedSender, sequence_);
            const proto_frame_key_t guess{};  // all zeros: it does not know the key
            const proto_frame_status_t st =
                kind == 1 ? proto_frame_encode_auth(&hdr, sequence_, &guess, &v, frame, sizeof frame, &len)
                          : proto_frame_encode(&hdr, &v, frame, sizeof frame, &len);
            ++sequence_;
            if (st != PROTO_FRAME_OK) continue;
        }
        (void)radio.send(slot_, at_, ch, frame, len, now_us);
        ++sent_;
    }
}

}  // namespace swarmhh::sim
