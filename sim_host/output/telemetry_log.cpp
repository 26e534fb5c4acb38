// telemetry.lcmlog through LCM's eventlog API, stamped with simulated time.
#include "output/telemetry_log.hpp"

#include <lcm/eventlog.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace swarmhh::sim::output {

const char *telemetry_channel(uint8_t type_id)
{
    switch (type_id) {
    case PROTO_TYPE_ROBOT_POSE: return "SWARMHH_POSE";
    case PROTO_TYPE_ROBOT_LED: return "SWARMHH_LED";
    case PROTO_TYPE_ROBOT_HEURISTIC: return "SWARMHH_HEURISTIC";
    case PROTO_TYPE_INTERVAL_REWARD: return "SWARMHH_REWARD";
    case PROTO_TYPE_GROUP_DECISION: return "SWARMHH_DECISION";
    case PROTO_TYPE_GROUP_LEAD: return "SWARMHH_LEAD";
    case PROTO_TYPE_Q_ITERATION: return "SWARMHH_Q";
    case PROTO_TYPE_MAB_UPDATE: return "SWARMHH_MAB";
    case PROTO_TYPE_DQN_TRANSITION: return "SWARMHH_DQN";  // what swarmhh-train reads
    default: return nullptr;
    }
}

TelemetryLog::TelemetryLog(std::string dir, std::string name) : dir_(std::move(dir)), name_(std::move(name)) {}

TelemetryLog::~TelemetryLog() { close(); }  // an unfinished log stays a .partial file and is removed

void TelemetryLog::close()
{
    if (log_ != nullptr) lcm_eventlog_destroy(log_);
    log_ = nullptr;
}

void TelemetryLog::on_start(const Simulation &)
{
    path_ = std::make_unique<AtomicPath>(dir_, name_);
    log_ = lcm_eventlog_create(path_->temp_path().c_str(), "w");
    if (log_ == nullptr)
        throw std::runtime_error("cannot write " + path_->temp_path() + ": " + std::strerror(errno));
}

void TelemetryLog::on_telemetry(const Simulation &sim, int, uint8_t type_id, const uint8_t *payload, size_t len)
{
    if (log_ == nullptr) return;  // before on_start or after on_finish
    const char *channel = telemetry_channel(type_id);
    if (channel == nullptr) {
        skipped_++;
        return;
    }
    lcm_eventlog_event_t ev{};
    ev.timestamp = static_cast<int64_t>(sim.now_us());  // simulated time, epoch 0 (see the header)
    ev.channellen = static_cast<int32_t>(std::strlen(channel));
    ev.datalen = static_cast<int32_t>(len);
    ev.channel = const_cast<char *>(channel);
    ev.data = const_cast<uint8_t *>(payload);
    if (lcm_eventlog_write_event(log_, &ev) != 0)
        throw std::runtime_error("cannot write " + path_->temp_path() + ": " + std::strerror(errno));
    events_++;
}

void TelemetryLog::on_finish(const Simulation &)
{
    if (log_ == nullptr) return;
    // lcm_eventlog_destroy closes the file without reporting errors: check first.
    const bool bad = std::fflush(log_->f) != 0 || std::ferror(log_->f) != 0;
    close();
    if (bad) throw std::runtime_error("cannot write " + path_->temp_path());
    path_->commit();
}

}  // namespace swarmhh::sim::output
