// lcmlog_cdump LOG: the C side of the swarmhh-log round trip (tests/log).
// Reads a telemetry log with LCM's C eventlog reader (Debian's liblcm),
// decodes every payload with the codec the firmware and simulator use
// (proto_payload_decode over the lcm-gen C types) as the type its channel
// names (telemetry_channel, sim_host/output/telemetry_log.cpp), and prints
// one JSON object a line: "channel", "utime" (the event's timestamp [us])
// and the fields as the C struct holds them -- ids as the raw int16, floats
// as "%.9g", which reads back as the same float32. Exit 1 on a channel or
// payload it cannot decode.
#include <lcm/eventlog.h>

#include <cinttypes>
#include <cstdio>
#include <string>

#include "output/telemetry_log.hpp"

extern "C" {
#include "swarmhh/proto/payload.h"
}

namespace {

using swarmhh::sim::output::telemetry_channel;

void print_pose(const proto_msg_t &msg)
{
    const auto &m = msg.robot_pose;
    std::printf("\"time_ms\": %" PRId64 ", \"robot_id\": %d, \"x_m\": %.9g, \"y_m\": %.9g, \"heading_rad\": %.9g",
                m.time_ms, m.robot_id, static_cast<double>(m.x_m), static_cast<double>(m.y_m),
                static_cast<double>(m.heading_rad));
}

void print_led(const proto_msg_t &msg)
{
    const auto &m = msg.robot_led;
    std::printf("\"time_ms\": %" PRId64 ", \"robot_id\": %d, \"colour\": %d", m.time_ms, m.robot_id, m.colour);
}

void print_heuristic(const proto_msg_t &msg)
{
    const auto &m = msg.robot_heuristic;
    std::printf("\"time_ms\": %" PRId64 ", \"robot_id\": %d, \"heuristic\": %d, \"locked\": %s", m.time_ms,
                m.robot_id, m.heuristic, m.locked ? "true" : "false");
}

void print_reward(const proto_msg_t &msg)
{
    const auto &m = msg.interval_reward;
    std::printf("\"time_ms\": %" PRId64 ", \"robot_id\": %d, \"interval\": %" PRId32 ", \"reward\": %.9g, "
                "\"cleaned_m2\": %.9g",
                m.time_ms, m.robot_id, m.interval, static_cast<double>(m.reward), static_cast<double>(m.cleaned_m2));
}

void print_decision(const proto_msg_t &msg)
{
    const auto &m = msg.group_decision;
    std::printf("\"time_ms\": %" PRId64 ", \"robot_id\": %d, \"heuristic\": %d, \"method\": %d, \"role\": %d, "
                "\"rounds\": %d, \"consensus_ms\": %" PRId32 ", \"leader_id\": %d",
                m.time_ms, m.robot_id, m.heuristic, m.method, m.role, m.rounds, m.consensus_ms, m.leader_id);
}

void print_lead(const proto_msg_t &msg)
{
    const auto &m = msg.group_lead;
    std::printf("\"time_ms\": %" PRId64 ", \"robot_id\": %d, \"method\": %d, \"leading\": %d", m.time_ms,
                m.robot_id, m.method, m.leading);
}

void print_q_iteration(const proto_msg_t &msg)
{
    const auto &m = msg.q_iteration;
    std::printf("\"time_ms\": %" PRId64 ", \"robot_id\": %d, \"iteration\": %" PRId32 ", \"state\": %d, "
                "\"next_state\": %d, \"heuristic\": %d, \"chosen\": %d, \"actions\": %d, \"reward_local\": %.9g, "
                "\"reward\": %.9g, "
                "\"team\": %d, \"members\": %d, \"asked\": %d, \"answers\": %d, \"advised\": %d, \"given\": %d, "
                "\"locked\": %d, \"stretch\": %d, \"capped\": %d, \"epsilon\": %.9g",
                m.time_ms, m.robot_id, m.iteration, m.state, m.next_state, m.heuristic, m.chosen, m.actions,
                static_cast<double>(m.reward_local), static_cast<double>(m.reward), m.team, m.members, m.asked,
                m.answers, m.advised, m.given, m.locked, m.stretch, m.capped, static_cast<double>(m.epsilon));
}

void print_mab_update(const proto_msg_t &msg)
{
    const auto &m = msg.mab_update;
    std::printf("\"time_ms\": %" PRId64 ", \"robot_id\": %d, \"interval\": %" PRId32 ", \"heuristic\": %d, "
                "\"reward_local\": %.9g, \"reward\": %.9g, \"team\": %d, \"members\": %d",
                m.time_ms, m.robot_id, m.interval, m.heuristic, static_cast<double>(m.reward_local),
                static_cast<double>(m.reward), m.team, m.members);
}

void print_dqn_transition(const proto_msg_t &msg)
{
    const auto &m = msg.dqn_transition;
    std::printf("\"time_ms\": %" PRId64 ", \"robot_id\": %d, \"iteration\": %" PRId32 ", \"state\": %d, "
                "\"choice\": %d, \"actions\": %d, \"reward\": %.9g, \"next_state\": %d, \"stretch\": %d, "
                "\"model_sequence\": %" PRId32,
                m.time_ms, m.robot_id, m.iteration, m.state, m.choice, m.actions, static_cast<double>(m.reward),
                m.next_state, m.stretch, m.model_sequence);
}

// Every telemetry type with a channel: its printer.
struct Printer {
    proto_type_t type;
    void (*print)(const proto_msg_t &);
};
constexpr Printer kPrinters[] = {
    {PROTO_TYPE_ROBOT_POSE, print_pose},           {PROTO_TYPE_ROBOT_LED, print_led},
    {PROTO_TYPE_ROBOT_HEURISTIC, print_heuristic}, {PROTO_TYPE_INTERVAL_REWARD, print_reward},
    {PROTO_TYPE_GROUP_DECISION, print_decision},   {PROTO_TYPE_GROUP_LEAD, print_lead},
    {PROTO_TYPE_Q_ITERATION, print_q_iteration},   {PROTO_TYPE_MAB_UPDATE, print_mab_update},
    {PROTO_TYPE_DQN_TRANSITION, print_dqn_transition},
};

const Printer *printer_of_channel(const std::string &channel)
{
    for (const Printer &p : kPrinters) {
        const char *c = telemetry_channel(static_cast<uint8_t>(p.type));
        if (c != nullptr && channel == c) return &p;
    }
    return nullptr;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: lcmlog_cdump LOG\n");
        return 1;
    }
    // Every type that has a channel must have a printer, or the round trip
    // would quietly leave it out.
    for (unsigned t = 0; t < PROTO_TYPE_COUNT; ++t) {
        const char *c = telemetry_channel(static_cast<uint8_t>(t));
        if (c != nullptr && printer_of_channel(c) == nullptr) {
            std::fprintf(stderr, "lcmlog_cdump: no printer for channel %s\n", c);
            return 1;
        }
    }
    lcm_eventlog_t *log = lcm_eventlog_create(argv[1], "r");
    if (log == nullptr) {
        std::fprintf(stderr, "lcmlog_cdump: cannot open %s\n", argv[1]);
        return 1;
    }
    int status = 0;
    while (lcm_eventlog_event_t *ev = lcm_eventlog_read_next_event(log)) {
        const std::string channel(ev->channel, static_cast<size_t>(ev->channellen));
        const Printer *p = printer_of_channel(channel);
        proto_msg_t msg;
        if (p == nullptr || proto_payload_decode(p->type, static_cast<const uint8_t *>(ev->data),
                                                 static_cast<size_t>(ev->datalen), &msg) != PROTO_FRAME_OK) {
            std::fprintf(stderr, "lcmlog_cdump: event %" PRId64 " on %s does not decode\n", ev->eventnum,
                         channel.c_str());
            status = 1;
            lcm_eventlog_free_event(ev);
            break;
        }
        std::printf("{\"channel\": \"%s\", \"utime\": %" PRId64 ", ", channel.c_str(), ev->timestamp);
        p->print(msg);
        std::printf("}\n");
        lcm_eventlog_free_event(ev);
    }
    lcm_eventlog_destroy(log);
    return status;
}
