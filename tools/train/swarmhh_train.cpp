// swarmhh-train: train DQN robots' networks offline from the transitions a
// run logged (telemetry.lcmlog's SWARMHH_DQN channel, dqn_transition_t,
// read from the file with LCM's eventlog API: no LCM network provider), one
// trainer per robot as the simulator's in-process trainers are
// (sim/dqn_host.hpp: Table 6.1's DDQN, rewards scaled by 0.01, one gradient
// step per transition stored, in the log's order), and write each robot's
// model (robot_<id>.nnmb, the int8 blob its firmware loads) and trainer
// state (robot_<id>.ddqn) to a folder that swarmhh-sim --load-policy reads.
// --resume DIR continues from saved trainer states.
#include <CLI/CLI.hpp>

#include <lcm/eventlog.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "output/model_file.hpp"
#include "sim/dqn_host.hpp"
#include "sim/sim_config.hpp"
#include "trainer_state.hpp"

extern "C" {
#include "swarmhh/proto/payload.h"
}

using namespace swarmhh;

namespace {

constexpr int kExitUsage = 2;
constexpr int kExitFailure = 1;

int usage(const std::string &msg)
{
    std::fprintf(stderr, "swarmhh-train: %s\n", msg.c_str());
    return kExitUsage;
}

}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"swarmhh-train: train DQN robots' networks offline from a run's logged transitions "
                 "(telemetry.lcmlog, channel SWARMHH_DQN) and write model files swarmhh-sim --load-policy reads."};
    std::string log_path, out_dir, controller = "dqn", resume;
    uint64_t seed = 1;
    int epochs = 1;
    std::vector<int> robots;
    app.add_option("--log", log_path, "The run's telemetry.lcmlog")->required();
    app.add_option("--out", out_dir, "Folder for robot_<id>.nnmb and robot_<id>.ddqn (created)")->required();
    app.add_option("--controller", controller,
                   "The robots' controller spec, as the run's: dqn[:SET...] or dqn:actions (fixes the network's "
                   "outputs and the blob's target)");
    app.add_option("--robot", robots, "Train only these robot ids (default: every robot in the log)");
    app.add_option("--seed", seed, "Trainers' seed (initial weights, mini-batches); robot i's is derived from it");
    app.add_option("--epochs", epochs, "Passes over each robot's transitions (each pass stores them again)")
        ->check(CLI::Range(1, 1000));
    app.add_option("--resume", resume, "Start from robot_<id>.ddqn in this folder (a --save-policy or --out folder)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError &e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : kExitUsage;
    }

    // The identity the robots' firmware expects, from the spec.
    sim::SimConfig sc;
    sc.controller = controller;
    robot_config_t rc;
    std::string why;
    if (!sim::firmware_config(sc, rc, why)) return usage("--controller: " + why);
    const bool actions = rc.controller == ROBOT_CTRL_DQN_ACTIONS;
    if (rc.controller != ROBOT_CTRL_DQN && !actions)
        return usage("--controller '" + controller + "' is not dqn or dqn:actions");
    char text[CTRL_DQN_TEXT_MAX] = CTRL_DQN_ACTIONS_TARGET;
    if (!actions) (void)ctrl_q_set_text(&rc.set, text, sizeof text);
    const int outputs = actions ? static_cast<int>(ACTION_COUNT) : static_cast<int>(rc.set.count);

    // Every robot's transitions, in the log's order.
    lcm_eventlog_t *log = lcm_eventlog_create(log_path.c_str(), "r");
    if (log == nullptr) return usage("--log " + log_path + ": cannot read: " + std::strerror(errno));
    std::map<uint16_t, std::vector<swarmhh_telemetry_dqn_transition_t>> by_robot;
    uint64_t refused = 0, events = 0;
    for (lcm_eventlog_event_t *ev = lcm_eventlog_read_next_event(log); ev != nullptr;
         ev = lcm_eventlog_read_next_event(log)) {
        events++;
        if (std::strcmp(ev->channel, "SWARMHH_DQN") == 0) {
            proto_msg_t m;
            if (proto_payload_decode(PROTO_TYPE_DQN_TRANSITION, static_cast<const uint8_t *>(ev->data),
                                     static_cast<size_t>(ev->datalen), &m) != PROTO_FRAME_OK) {
                refused++;
            } else {
                by_robot[static_cast<uint16_t>(m.dqn_transition.robot_id)].push_back(m.dqn_transition);
            }
        }
        lcm_eventlog_free_event(ev);
    }
    lcm_eventlog_destroy(log);
    if (events == 0) return usage("--log " + log_path + ": no LCM events (not an LCM log, or empty)");
    if (by_robot.empty())
        return usage("--log " + log_path + ": no SWARMHH_DQN transitions among its " + std::to_string(events) +
                     " events (a run of dqn or dqn:actions logs them)");
    for (int id : robots)
        if (by_robot.count(static_cast<uint16_t>(id)) == 0)
            return usage("--robot " + std::to_string(id) + ": the log has no transitions of that robot");
    for (const auto &[id, ts] : by_robot) {
        for (const auto &t : ts) {
            if ((t.actions != 0) != actions)
                return usage("robot " + std::to_string(id) + "'s transitions are over " +
                             (t.actions != 0 ? "actions" : "heuristics") + ", --controller " + controller + " is over " +
                             (actions ? "actions" : "heuristics"));
            if (t.choice >= outputs)
                return usage("robot " + std::to_string(id) + " ran choice " + std::to_string(t.choice) +
                             ", outside --controller " + controller + "'s " + std::to_string(outputs) + " outputs");
        }
    }

    try {
        std::filesystem::create_directories(out_dir);
        for (const auto &[id, ts] : by_robot) {
            if (!robots.empty() && std::find(robots.begin(), robots.end(), static_cast<int>(id)) == robots.end())
                continue;
            sim::DqnTrainingConfig cfg;
            cfg.blob_period_steps = UINT64_MAX;  // one blob, at the end
            sim::DqnHost host(id, static_cast<uint8_t>(actions ? NN_BLOB_TARGET_ACTIONS : NN_BLOB_TARGET_HEURISTICS),
                              text, outputs, seed * 1000003ull + id, cfg);
            if (!resume.empty()) {
                const std::string path = sim::output::trainer_file_path(resume, id);
                std::string err;
                const auto bytes = sim::output::read_bytes_file(path, err);
                if (!bytes) return usage("--resume: trainer state " + path + ": " + err);
                uint32_t seq = 0;
                try {
                    train::load_trainer_state(host.trainer(), *bytes, &seq);
                } catch (const std::invalid_argument &e) {
                    return usage("--resume: trainer state " + path + ": " + e.what());
                }
                host.set_sequence(seq);
            }
            std::vector<std::vector<uint8_t>> none;
            for (int e = 0; e < epochs; ++e)
                for (const auto &t : ts) host.on_transition(t, none);
            const uint32_t seq = host.sequence() + 1u;
            sim::output::write_bytes_file(sim::output::model_file_path(out_dir, id), host.blob(seq));
            sim::output::write_bytes_file(sim::output::trainer_file_path(out_dir, id),
                                          train::save_trainer_state(host.trainer(), seq));
            std::printf("robot %u: %zu transitions x %d, %llu gradient steps -> %s (sequence %u)\n", id, ts.size(),
                        epochs, static_cast<unsigned long long>(host.trainer().steps()),
                        sim::output::model_file_path(out_dir, id).c_str(), seq);
        }
    } catch (const std::exception &e) {
        std::fprintf(stderr, "swarmhh-train: error: %s\n", e.what());
        return kExitFailure;
    }
    if (refused > 0) std::printf("%llu malformed transitions skipped\n", static_cast<unsigned long long>(refused));
    return 0;
}
