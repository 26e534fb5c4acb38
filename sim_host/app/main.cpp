// swarmhh-sim: run the simulator from the command line. Parses the flags,
// builds and validates the whole configuration before anything is written,
// then runs with the metrics writer, telemetry log, pictures and progress
// bar attached, and prints a one-line summary.
//
// Exit status: 0 done; 2 a wrong flag, value, scenario or configuration, or
// an --out that holds files (without --replace) or cannot be written
// (nothing written); 1 a failure while running or writing; 128 + the signal
// when SIGINT or SIGTERM stopped the run (nothing written). --out is one
// consistent set of files or untouched: output/run_folder.hpp.
#include <CLI/CLI.hpp>

#include <csignal>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "output/format.hpp"
#include "output/map_picture.hpp"
#include "output/metrics_writer.hpp"
#include "output/model_file.hpp"
#include "output/policy_file.hpp"
#include "output/progress_bar.hpp"
#include "output/replay_trace.hpp"
#include "output/run_folder.hpp"
#include "output/run_info.hpp"
#include "output/telemetry_log.hpp"
#include "sim/dqn_host.hpp"
#include "sim/simulation.hpp"
#include "trainer_state.hpp"

extern "C" {
#include "behaviours/heuristic.h"
#include "behaviours/heuristic_set.h"
}

namespace {

using namespace swarmhh::sim;
namespace out = swarmhh::sim::output;

constexpr int kExitUsage = 2;
constexpr int kExitFailure = 1;
constexpr int kExitSignalBase = 128;  // the shell's convention: 128 + the signal

// Set by SIGINT / SIGTERM (async-signal-safe: the handler only stores); the
// run stops before its next tick and removes what it wrote.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

void catch_stop_signals()
{
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

struct Options {
    std::string load_policy;   // DIR[:ROBOTS]
    std::string save_policy;   // DIR
    std::string dqn_train = "on";
    std::string dqn_initial = "random";
    std::string dqn_centre = "on";
    std::string dqn_stretch = "each";
    std::string scenario = "empty";
    std::string radio_key;
    std::string attacker;
    std::string out_dir = "runs/latest";
    std::vector<double> snapshots_s;
    std::vector<std::string> failures;
    bool trajectories = false;
    bool quiet = false;
    bool replay_trace = false;
    bool replace = false;
    int image_px = out::map_default_style().longer_side_px;
    std::string dirt;
    float width_m = 0.0f, height_m = 0.0f;
    bool no_noise = false, no_gap_avoidance = false, no_collision_avoidance = false;
};

bool ends_with(const std::string &s, const std::string &suffix)
{
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A preset name, or a scenario file (anything that looks like a path).
Scenario load_scenario(const std::string &arg)
{
    const bool is_file = ends_with(arg, ".toml") || ends_with(arg, ".json") || arg.find('/') != std::string::npos ||
                         arg.find('.') != std::string::npos;
    return is_file ? scenario_from_file(arg) : scenario_preset(arg);
}

std::string join(const std::vector<std::string> &v)
{
    std::string s;
    for (const auto &x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}

// Validators whose messages say what is wanted (CLI11's own print the
// limits of a double).
const CLI::Validator kPositive(
    [](std::string &v) {
        const double x = std::strtod(v.c_str(), nullptr);
        return x > 0.0 && std::isfinite(x) ? std::string() : "must be a number > 0, not '" + v + "'";
    },
    "> 0");
const CLI::Validator kNonNegative(
    [](std::string &v) {
        const double x = std::strtod(v.c_str(), nullptr);
        return x >= 0.0 && std::isfinite(x) ? std::string() : "must be a number >= 0, not '" + v + "'";
    },
    ">= 0");
// CLI11 would wrap "-1" into a huge unsigned value.
const CLI::Validator kAtLeastOne(
    [](std::string &v) {
        char *end = nullptr;
        const long x = std::strtol(v.c_str(), &end, 10);
        return end != v.c_str() && *end == '\0' && x >= 1 ? std::string() : "must be a whole number >= 1, not '" + v + "'";
    },
    ">= 1");
const CLI::Validator kUnsigned(
    [](std::string &v) {
        return v.find('-') == std::string::npos ? std::string() : "must not be negative, not '" + v + "'";
    },
    "");

// "bridging_h, sweeping, ..." of the implemented heuristics, in id order.
std::string heuristic_names()
{
    std::string s;
    for (int i = 0; i < static_cast<int>(BHV_COUNT); ++i) {
        const char *name = bhv_name(static_cast<bhv_id_t>(i));
        if (name != nullptr && bhv_heuristic(static_cast<bhv_id_t>(i))) s += (s.empty() ? "" : ", ") + std::string(name);
    }
    return s;
}

std::string set_names(const bhv_set_t &set)
{
    std::string s;
    for (uint8_t i = 0; i < set.count; ++i) s += (s.empty() ? "" : ",") + std::string(bhv_name(set.ids[i]));
    return s;
}

// After "the obstacles do not fit": the smallest arena, a metre larger at a
// time on both sides, on which this run's layout (its seed, its robots)
// does fit, as flags to pass; "" if none within kFitSearchSteps_m metres.
constexpr int kFitSearchSteps_m = 20;
std::string fitting_size(const SimConfig &cfg)
{
    for (int grow = 1; grow <= kFitSearchSteps_m; ++grow) {
        SimConfig c = cfg;
        c.scenario.width_m = std::ceil(cfg.scenario.width_m) + static_cast<float>(grow);
        c.scenario.height_m = std::ceil(cfg.scenario.height_m) + static_cast<float>(grow);
        try {
            Simulation probe(c);
        } catch (const std::exception &) {
            continue;
        }
        char msg[128];
        std::snprintf(msg, sizeof msg, "; --width %g --height %g fits this run (its seed and robots)", static_cast<double>(c.scenario.width_m),
                      static_cast<double>(c.scenario.height_m));
        return msg;
    }
    return "";
}

int fail_usage(const std::string &msg)
{
    std::fprintf(stderr, "swarmhh-sim: %s\n", msg.c_str());
    return kExitUsage;
}

// What a DQN robot's model must be: its blob identity (nn_blob.h) with
// the target text in `text`.
nn_blob_identity_t dqn_identity(const robot_t *fw, std::string &text)
{
    const bool actions = fw->ctrl.kind == ROBOT_CTRL_DQN_ACTIONS;
    char buf[CTRL_DQN_TEXT_MAX] = CTRL_DQN_ACTIONS_TARGET;
    if (!actions) (void)ctrl_q_set_text(&fw->cfg.set, buf, sizeof buf);
    text = buf;
    return nn_blob_identity_t{ static_cast<uint8_t>(actions ? NN_BLOB_TARGET_ACTIONS : NN_BLOB_TARGET_HEURISTICS),
                               text.c_str(), static_cast<uint16_t>(Q_STATE_BITS),
                               static_cast<uint16_t>(actions ? static_cast<unsigned>(ACTION_COUNT) : fw->cfg.set.count) };
}

// A dqn robot's model file (robot_<id>.nnmb) and, when the run trains, its
// trainer's state (robot_<id>.ddqn), both required; "" when loaded.
std::string load_dqn_model(Simulation &sim, int id, const std::string &dir)
{
    SimRobot &r = sim.robot(id - 1);
    std::string text;
    const nn_blob_identity_t want = dqn_identity(r.firmware(), text);
    const std::string path = out::model_file_path(dir, static_cast<unsigned>(id));
    const out::ModelRead read = out::read_model_file(path, want);
    if (!read) return "--load-policy: " + read.error;
    if (DqnHost *h = r.trainer()) {
        const std::string tpath = out::trainer_file_path(dir, static_cast<unsigned>(id));
        std::string why;
        const auto bytes = out::read_bytes_file(tpath, why);
        if (!bytes) return "--load-policy: trainer state " + tpath + ": " + why + " (a run that trains needs it; --dqn-train off acts on the model alone)";
        uint32_t seq = 0;
        try {
            swarmhh::train::load_trainer_state(h->trainer(), *bytes, &seq);
        } catch (const std::invalid_argument &e) {
            return "--load-policy: trainer state " + tpath + ": " + e.what();
        }
        h->set_sequence(std::max(seq, read.sequence));  // the next blob is newer than the loaded one
    }
    const nn_blob_status_t st = sim.load_model(id - 1, *read.blob);
    if (st != NN_BLOB_OK)
        return "--load-policy: robot " + std::to_string(id) + " refused model " + path + ": " + nn_blob_status_str(st);
    return "";
}

// --load-policy DIR[:ROBOTS]: every listed robot (1-based ids; all when no
// list) must run q and its file must pass the firmware's loader under the
// run's identity; "" when all loaded, else why not (nothing loaded then
// matters: the run does not start).
std::string load_policies(Simulation &sim, const SimConfig &cfg, const std::string &arg)
{
    std::string dir = arg;
    std::vector<int> ids;
    const size_t colon = arg.rfind(':');
    if (colon != std::string::npos && colon + 1 < arg.size() &&
        arg.find_first_not_of("0123456789,-", colon + 1) == std::string::npos) {
        dir = arg.substr(0, colon);
        size_t at = colon + 1;
        while (at <= arg.size()) {
            const size_t comma = arg.find(',', at);
            const std::string item = arg.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
            const size_t dash = item.find('-');
            char *end = nullptr;
            const long lo = std::strtol(item.c_str(), &end, 10);
            long hi = lo;
            bool ok = !item.empty() && end != item.c_str();
            if (ok && dash != std::string::npos) {
                hi = std::strtol(item.c_str() + dash + 1, &end, 10);
                ok = dash > 0 && *end == '\0' && end != item.c_str() + dash + 1;
            } else {
                ok = ok && *end == '\0';
            }
            if (!ok || lo < 1 || hi < lo || hi > cfg.robots)
                return "--load-policy: '" + item + "' is not a robot id or range within 1.." + std::to_string(cfg.robots);
            for (long id = lo; id <= hi; ++id) ids.push_back(static_cast<int>(id));
            if (comma == std::string::npos) break;
            at = comma + 1;
        }
    } else {
        for (int id = 1; id <= cfg.robots; ++id) ids.push_back(id);
    }
    if (dir.empty()) return "--load-policy: no folder given";
    for (int id : ids) {
        const robot_t *fw = sim.robot(id - 1).firmware();
        if (fw != nullptr && (fw->ctrl.kind == ROBOT_CTRL_DQN || fw->ctrl.kind == ROBOT_CTRL_DQN_ACTIONS)) {
            if (const std::string why = load_dqn_model(sim, id, dir); !why.empty()) return why;
            continue;
        }
        if (fw == nullptr || fw->ctrl.kind != ROBOT_CTRL_Q)
            return "--load-policy: robot " + std::to_string(id) + " does not run the q or a dqn controller";
        char set_text[BHV_SET_MAX * 32];
        if (!ctrl_q_set_text(&fw->cfg.set, set_text, sizeof set_text)) return "--load-policy: the set has no policy text";
        out::PolicyExpectation want;
        want.encoding_id = Q_STATE_ENCODING_ID;
        want.state_bits = Q_STATE_BITS;
        want.heuristic_set = set_text;
        want.heuristics = fw->cfg.set.count;
        want.config = fw->cfg.q.table;
        const out::PolicyRead read = out::read_policy_file(out::policy_file_path(dir, static_cast<unsigned>(id)), want);
        if (!read) return read.error;
        if (sim.load_policy(id - 1, read.policy->blob) != HH_POLICY_OK)
            return "--load-policy: robot " + std::to_string(id) + " refused its policy";
    }
    return "";
}

int run(int argc, char **argv)
{
    SimConfig cfg;
    Options o;

    CLI::App app{"swarmhh-sim: simulate a swarm of facade-cleaning robots, each running the real firmware.\n"
                 "Writes metrics.csv, team.csv, metrics.json, telemetry.lcmlog, final.png (and snapshots) to --out.",
                 "swarmhh-sim"};
    app.option_defaults()->always_capture_default();
    app.set_version_flag("--version", out::program_version());
    app.get_formatter()->column_width(34);

    app.add_option("--scenario", o.scenario,
                   "Preset (" + join(scenario_preset_names()) + ") or a scenario file ending in .toml or .json");
    app.add_option("--robots", cfg.robots, "Number of robots")->check(kAtLeastOne);
    app.add_option("--controller", cfg.controller,
                   "fixed:NAME (one heuristic forever, e.g. fixed:exploring), random[:SET] (a random heuristic of "
                   "SET = 9, 8, 5 or a comma list of names every interval), mab[:OPT...] (bandit learner with a group "
                   "decision; OPT: sr|gr|rw selection, vote|maxsum|maxmin decision, a SET, gamma=G (Eq. 4.1's UCB "
                   "weight, a decimal in [0, 10]), ucb=ran|all (M in the score of the heuristic that ran, or "
                   "every heuristic's at selection), h0=X (every heuristic's initial score, a decimal in [0, 10]), "
                   "rounds=N (voting's cap on rounds before the candidate is forced, default 32), readings=v1|v2|v3 (the bandit's readings as one bundle: v1 those "
                   "of every run before v2 -- theta on h, M stored, equal initial scores, index ties, f/V_max, "
                   "ucb=ran; v2 -- theta on the previous score, random initial scores, random ties, f in percent, "
                   "ucb=all; v3 -- theta on h, equal initial scores, random ties, f in percent, ucb=all), share "
                   "(team reward averaging among robots on the same cooperative heuristic, section 5.5.3); "
                   "defaults rw, vote, 9, gamma 0.9, readings=v3 (ucb=all), no sharing; "
                   "e.g. mab:gr:maxsum:5), q[:OPT...] (tabular Q-learning over heuristics with teams and reward "
                   "sharing, one iteration per interval; OPT: a SET (default 8), advise (importance advising), alone "
                   "(no teams), alpha=A, gamma=G, epsilon=E (Table 5.2: 0.01, 0.7, 0.5), q0=X (initial Q, default "
                   "20), decay=mul|sub (the epsilon schedule's reading, default mul), hold=S (keep a bridging line "
                   "from assembly to its crossing as one learning step, at most S seconds, default 180; 0: only "
                   "the lock over a gap holds); e.g. q:advise), "
                   "q:actions[:OPT...] (the baseline of §5.1: tabular Q-learning over 14 action bins -- v in "
                   "{0, Vmax/2, Vmax, -Vmax/2} x omega in {0, +Omega_max, -Omega_max}, plus connect and release "
                   "standing still -- on the same state, 1 s iteration and reward as q, each robot alone, with gap "
                   "and collision avoidance on; OPT: alpha=A, gamma=G, epsilon=E, q0=X, decay=mul|sub as for q; "
                   "a SET, advise and alone are refused), "
                   "host[:SET] / host:actions (the heuristic of SET, default 8, or the action bin an agent outside "
                   "the robot chooses through the HAL, as the Python env does; here none does, so every robot keeps "
                   "choice 0; 1 s iterations reported as q telemetry), "
                   "dqn[:OPT...] (deep Q-learning over heuristics, chapter 6: q's state, reward, iteration, teams and "
                   "holds with an int8 network a per-robot in-process DDQN trainer sends, see --dqn-train; OPT: a SET, "
                   "alone, epsilon=E, decay=mul|sub, hold=S as for q; alpha, gamma, q0 and advise are the Q table's and "
                   "refused), dqn:actions[:OPT...] (the same over q:actions' 14 action bins; OPT: epsilon=E, "
                   "decay=mul|sub), "
                   "or none (no firmware); any of them may end in :reward=R, how the "
                   "firmware measures Eq. 3.4's distance L_t: odometry_gps (default: commanded wheel speeds, bounded "
                   "by GPS over 1 s), odometry, or gps (fix-to-fix GPS steps, the reading of earlier runs), e.g. "
                   "fixed:circling:reward=gps. Heuristic names: " + heuristic_names() +
                       ". Sets: 9 = Table 7.1 (" + set_names(bhv_set_table_7_1()) + "), 8 = Table 7.2 (" +
                       set_names(bhv_set_table_7_2()) + "), 5 = " + set_names(bhv_set_repository_5()));
    app.add_option("--seconds", cfg.seconds, "Simulated time to run [s]")->check(kPositive);
    app.add_option("--seed", cfg.seed, "Seed: a run is a pure function of its flags and seed")->check(kUnsigned);
    app.add_option("--out", o.out_dir,
                   "Output folder: created whole when the run is complete (with complete.json last); one that "
                   "holds files is refused unless --replace");
    app.add_flag("--replace", o.replace,
                 "Replace a non-empty --out whole (atomically, once the new run is complete)");
    app.add_option("--snapshot", o.snapshots_s,
                   "Picture times [s], comma separated, e.g. 200,600,1000: snapshot_<t>s.png, <t> in seven "
                   "digits (snapshot_0000600s.png; snapshot_0000012.500s.png for 12.5)")
        ->default_str("none")
        ->delimiter(',')
        ->check(kNonNegative);
    app.add_flag("--trajectories", o.trajectories, "Draw each robot's path in the pictures");
    app.add_option("--image-px", o.image_px, "Pictures: the arena's longer side [px]")->check(CLI::Range(64, 16384));
    app.add_flag("--no-noise", o.no_noise, "Exact sensors (no IR, dirt, GPS or compass noise)");
    app.add_flag("--no-gap-avoidance", o.no_gap_avoidance, "Turn off the firmware's gap avoidance (Alg. 5)");
    app.add_flag("--no-collision-avoidance", o.no_collision_avoidance,
                 "Turn off the firmware's collision avoidance (Alg. 4)");
    app.add_option("--fail", o.failures,
                   "Robot failures, ROBOT@SECONDS, comma separated (e.g. 3@1000): that robot (1-based) stops for "
                   "good at that time, its body left in place")
        ->default_str("none")
        ->delimiter(',');
    app.add_option("--radio-loss", cfg.radio.loss_prob, "Radio: probability a frame is lost, per receiver [0..1]")
        ->check(CLI::Range(0.0f, 1.0f));
    app.add_option("--radio-latency-ms", cfg.radio.latency_ms, "Radio: delivery latency [ms]")->check(kUnsigned);
    app.add_option("--radio-bandwidth", cfg.radio.bandwidth_Bps, "Radio: bandwidth per robot [bytes/s]")
        ->check(kUnsigned)
        ->check(kPositive);
    app.add_option("--radio-range", cfg.radio.range_m, "Radio: range [m]")->check(kNonNegative);
    app.add_option("--radio-key", o.radio_key,
                   "Radio: the swarm's key, 32 hex digits: every frame carries a SipHash-2-4 MAC and a fresh "
                   "counter, and robots drop forged and replayed ones (docs/security.md)")
        ->default_str("none, or the scenario file's radio_key");
    app.add_option("--attacker", o.attacker,
                   "An attacker on the radio: outsider[:RATE] sends RATE frames/s (default 10) without the key: "
                   "forged MAB FINALs (v1, and v2 under a guessed key) and replays of frames it overheard "
                   "(docs/security.md)")
        ->default_str("none");
    app.add_option("--physics", cfg.physics,
                   "Physics backend: box2d (top-down, falls by rule) or ode (3-D, gravity: falls by height); "
                   "docs/physics.md")
        ->default_str("box2d, or the scenario file's");
    app.add_option("--interval", cfg.interval_s,
                   "Metrics and reward interval T [s]: a learner's iteration (Table 4.2: 40 s; q and q:actions: "
                   "1 s, §5.5.1)")
        ->default_str("40, or 1 for q and q:actions")
        ->check(kPositive);
    app.add_option("--width", o.width_m, "Override the scenario's arena width [m]")
        ->default_str("scenario's")
        ->check(kPositive);
    app.add_option("--height", o.height_m, "Override the scenario's arena height [m]")
        ->default_str("scenario's")
        ->check(kPositive);
    app.add_option("--dirt", o.dirt, "Override the scenario's dirt: uniform or patchy")
        ->default_str("scenario's")
        ->check(CLI::IsMember({"uniform", "patchy"}));
    app.add_option("--load-policy", o.load_policy,
                   "Start the q robots from saved policies: DIR[:ROBOTS], DIR holding robot_<id>.qpol "
                   "(docs/policy_format.md), ROBOTS a comma list of ids or ranges (e.g. 1-5,8; default: every "
                   "robot); dqn robots from robot_<id>.nnmb (the model blob, docs/dqn.md) and, when they train, "
                   "robot_<id>.ddqn (the trainer's state); a missing, corrupt or mismatched file is refused and the "
                   "run does not start");
    app.add_option("--save-policy", o.save_policy,
                   "Save every q robot's policy at the end of the run: DIR/robot_<id>.qpol; every dqn robot's "
                   "model DIR/robot_<id>.nnmb and its trainer's state DIR/robot_<id>.ddqn; each written "
                   "atomically (DIR is created)");
    app.add_flag("--replay-trace", o.replay_trace,
                 "Also write replay.json (obstacles, dirt map every 10 s, gripper links) for swarmhh-view");
    app.add_option("--dqn-train", o.dqn_train,
                   "dqn, dqn:actions: train each robot's network in process (docs/dqn.md: one DDQN gradient step per "
                   "transition the robot reports, a new int8 blob every --dqn-blob-steps steps on its model channel); "
                   "off: no trainer, the robots act on a --load-policy model, or at random without one")
        ->check(CLI::IsMember({"on", "off"}));
    app.add_option("--dqn-blob-steps", cfg.dqn.blob_period_steps,
                   "dqn, dqn:actions: gradient steps between the blobs a trainer sends (K)")
        ->check(kAtLeastOne);
    app.add_option("--dqn-initial", o.dqn_initial,
                   "dqn, dqn:actions: random (default): uniformly random choices until the first trained blob "
                   "(400 transitions and K steps in: the thesis's window \"without any learning\"); network: each "
                   "trainer sends its untrained network at the start, so robots act on it from the first iteration "
                   "(Alg. 13, 14 line 3)")
        ->check(CLI::IsMember({"network", "random"}));
    app.add_option("--dqn-centre", o.dqn_centre,
                   "dqn, dqn:actions: on (default): blobs quantise the output layer centred on its mean over the "
                   "outputs (the same argmax, the int8 codes spent on the differences); off: uncentred")
        ->check(CLI::IsMember({"on", "off"}));
    app.add_option("--dqn-stretch", o.dqn_stretch,
                   "dqn, dqn:actions: each (default): a held stretch of n iterations is stored n times with n "
                   "gradient steps, as q applies its target once per iteration; once: stored once, one step")
        ->check(CLI::IsMember({"each", "once"}));
    app.add_flag("--quiet", o.quiet, "No progress bar (it is drawn only when stderr is a terminal)");
    app.footer("Exit status: 0 done, 2 bad flags or configuration, or an --out that holds files or cannot be written "
               "(nothing written), 1 failure while running, 128 + N stopped by signal N (SIGINT, SIGTERM: nothing "
               "written).\n"
               "Example: swarmhh-sim --scenario gaps --robots 5 --seconds 2000 --seed 1 --snapshot 600,1200 "
               "--out runs/gaps");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError &e) {
        const int code = app.exit(e);  // help and version: 0; errors are printed to stderr
        return code == 0 ? 0 : kExitUsage;
    }

    // Build the whole configuration and validate it before touching --out.
    try {
        cfg.scenario = load_scenario(o.scenario);
    } catch (const ScenarioError &e) {
        return fail_usage(e.what());
    }
    if (app.count("--physics") == 0 && !cfg.scenario.physics.empty()) cfg.physics = cfg.scenario.physics;
    if (app.count("--radio-key") > 0) cfg.scenario.radio_key = o.radio_key;
    {
        std::string why;
        if (!parse_attacker(o.attacker, cfg.attacker, why)) return fail_usage(why);
    }
    if (app.count("--width") > 0) cfg.scenario.width_m = o.width_m;
    if (app.count("--height") > 0) cfg.scenario.height_m = o.height_m;
    if (!o.dirt.empty()) cfg.scenario.dirt = o.dirt == "patchy" ? DirtPattern::kPatchy : DirtPattern::kUniform;
    cfg.noise.enabled = !o.no_noise;
    cfg.dqn.enabled = o.dqn_train == "on";
    cfg.dqn.initial_model = o.dqn_initial == "network";
    cfg.dqn.centre_outputs = o.dqn_centre == "on";
    cfg.dqn.stretch_per_iteration = o.dqn_stretch == "each";
    cfg.gap_avoidance = !o.no_gap_avoidance;
    cfg.collision_avoidance = !o.no_collision_avoidance;
    for (const std::string &f : o.failures) {
        const size_t at = f.find('@');
        char *end = nullptr;
        SimConfig::Failure fl;
        bool ok = at != std::string::npos && at > 0;
        if (ok) {
            const long id = std::strtol(f.c_str(), &end, 10);
            ok = end == f.c_str() + at && id >= 1 && id <= 1000000;
            fl.robot_id = static_cast<int>(id);
        }
        if (ok) {
            fl.at_s = std::strtod(f.c_str() + at + 1, &end);
            // A time after the run's end is allowed (the robot never fails):
            // campaign validation runs every condition for 0.05 s.
            ok = end != f.c_str() + at + 1 && *end == '\0' && std::isfinite(fl.at_s) && fl.at_s >= 0.0;
        }
        if (!ok) return fail_usage("--fail: '" + f + "' is not ROBOT@SECONDS with 1 <= ROBOT and 0 <= SECONDS");
        cfg.failures.push_back(fl);
    }
    for (double t : o.snapshots_s) {
        if (t > cfg.seconds) {
            char msg[160];
            std::snprintf(msg, sizeof msg, "--snapshot: %g s is after the end of the run (--seconds %g)", t, cfg.seconds);
            return fail_usage(msg);
        }
    }
    if (o.out_dir.empty()) return fail_usage("--out: must not be empty");
    if (const std::string why = out::run_folder_problem(o.out_dir, o.replace); !why.empty()) return fail_usage(why);

    std::unique_ptr<Simulation> sim;
    try {
        sim = std::make_unique<Simulation>(cfg);
    } catch (const ScenarioError &e) {
        if (std::string(e.what()).rfind("obstacles:", 0) == 0) return fail_usage(e.what() + fitting_size(cfg));
        return fail_usage(e.what());
    } catch (const std::invalid_argument &e) {
        return fail_usage(e.what());
    } catch (const std::exception &e) {  // e.g. out of memory for a huge dirt field
        std::fprintf(stderr, "swarmhh-sim: error: %s\n", e.what());
        return kExitFailure;
    }

    if (!o.load_policy.empty()) {
        if (const std::string why = load_policies(*sim, cfg, o.load_policy); !why.empty()) return fail_usage(why);
    }
    if (!o.save_policy.empty()) {
        std::error_code ec;
        if (std::filesystem::exists(o.save_policy, ec) && !std::filesystem::is_directory(o.save_policy, ec))
            return fail_usage("--save-policy: '" + o.save_policy + "' exists and is not a folder");
        bool any_q = false;
        for (int i = 0; i < sim->robot_count(); ++i) {
            const robot_t *fw = sim->robot(i).firmware();
            any_q = any_q || (fw != nullptr && (fw->ctrl.kind == ROBOT_CTRL_Q || fw->ctrl.kind == ROBOT_CTRL_DQN ||
                                                fw->ctrl.kind == ROBOT_CTRL_DQN_ACTIONS));
        }
        if (!any_q)
            return fail_usage("--save-policy: no robot runs the q or a dqn controller, so there is no policy to save");
    }

    // From here a stop signal ends the run at the next tick; the temporary
    // folder goes, and --out stays as it was.
    catch_stop_signals();
    std::unique_ptr<out::RunFolder> folder;
    try {
        folder = std::make_unique<out::RunFolder>(o.out_dir, o.replace);
    } catch (const out::RunFolderError &e) {
        return fail_usage(e.what());
    }
    try {
        bool complete = false;
        {
            out::MapStyle style = out::map_default_style();
            style.longer_side_px = o.image_px;
            style.trajectories = o.trajectories;
            out::MetricsWriter metrics(folder->temp_dir());
            out::TelemetryLog telemetry(folder->temp_dir());
            out::MapPictures pictures(folder->temp_dir(), style, o.snapshots_s);
            out::ProgressBar progress(stderr, out::progress_bar_wanted(o.quiet));
            sim->add_observer(&metrics);
            sim->add_observer(&telemetry);
            sim->add_observer(&pictures);
            sim->add_observer(&progress);
            std::unique_ptr<out::ReplayTrace> replay;
            if (o.replay_trace) {
                replay = std::make_unique<out::ReplayTrace>(folder->temp_dir(), out::ReplayTraceConfig{});
                sim->add_observer(replay.get());
            }
            complete = sim->run(&g_stop_signal);
        }  // the writers close (an uncommitted file is removed) before the folder moves
        if (!complete) {
            folder->discard();
            const int sig = static_cast<int>(g_stop_signal);
            std::fprintf(stderr, "\nswarmhh-sim: stopped by signal %d (%s) at t = %g s; nothing was written to %s\n",
                         sig, sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "?", sim->time_s(),
                         o.out_dir.c_str());
            return kExitSignalBase + sig;
        }
        folder->commit();
        if (!o.save_policy.empty()) {
            std::filesystem::create_directories(o.save_policy);
            for (int i = 0; i < sim->robot_count(); ++i) {
                const std::vector<uint8_t> blob = sim->policy(i);
                if (!blob.empty())
                    out::write_policy_file(out::policy_file_path(o.save_policy, sim->robot(i).id()), blob);
                // A dqn robot: the model it acts with, and its trainer's state to continue training.
                const std::vector<uint8_t> model = sim->model(i);
                if (!model.empty()) out::write_bytes_file(out::model_file_path(o.save_policy, sim->robot(i).id()), model);
                else if (const robot_t *fw = sim->robot(i).firmware();
                         fw != nullptr && (fw->ctrl.kind == ROBOT_CTRL_DQN || fw->ctrl.kind == ROBOT_CTRL_DQN_ACTIONS))
                    std::fprintf(stderr, "swarmhh-sim: --save-policy: robot %u was sent no model in the run: no %s\n",
                                 sim->robot(i).id(), out::model_file_path(o.save_policy, sim->robot(i).id()).c_str());
                if (const DqnHost *h = sim->robot(i).trainer())
                    out::write_bytes_file(out::trainer_file_path(o.save_policy, sim->robot(i).id()),
                                          swarmhh::train::save_trainer_state(h->trainer(), h->sequence()));
            }
        }

        const RadioStats &radio = sim->radio().stats();
        const double team = sim->team_cleaned_m2();
        std::printf("swarmhh-sim: %s, %d robots, %s, %g s, seed %llu: team cleaned %.1f m\xc2\xb2 (%.1f units), "
                    "falls %d, messages %llu sent / %llu dropped -> %s\n",
                    cfg.scenario.name.c_str(), cfg.robots, cfg.controller.c_str(), cfg.seconds,
                    static_cast<unsigned long long>(cfg.seed), team, team / out::kUnitArea_m2, sim->falls(),
                    static_cast<unsigned long long>(radio.sent), static_cast<unsigned long long>(radio.dropped_total()),
                    o.out_dir.c_str());
    } catch (const std::exception &e) {
        std::fprintf(stderr, "swarmhh-sim: error: %s\n", e.what());
        return kExitFailure;
    }
    return 0;
}

}  // namespace

int main(int argc, char **argv)
{
    const int status = run(argc, argv);
    out::release_picture_caches();
    return status;
}
