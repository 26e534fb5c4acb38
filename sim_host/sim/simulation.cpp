// The simulation loop: one tick of radio, firmware, physics, cleaning,
// falls and schedules, the telemetry the simulator itself emits, and the
// observers. The robots' HAL is sim_robot.cpp, the world and its organisms
// world.cpp, the interval metrics interval_metrics.cpp, the configuration
// sim_config.cpp.
#include "sim/simulation.hpp"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <stdexcept>

#include "sim/dqn_host.hpp"

extern "C" {
#include "behaviours/action.h"
#include "swarmhh/proto/payload.h"
#include "swarmhh_telemetry_robot_led_t.h"
#include "swarmhh_telemetry_robot_pose_t.h"
}

namespace swarmhh::sim {
namespace {

// A period [s] as whole microseconds, at least one.
uint64_t period_us(float seconds) { return std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(static_cast<double>(seconds) * 1e6))); }

}  // namespace

Simulation::Simulation(const SimConfig &cfg)
    : cfg_(cfg),
      tick_us_(1000000ull / static_cast<uint64_t>(cfg.control_hz)),
      total_ticks_(0),
      interval_ticks_(0),
      pose_log_ticks_(0),
      layout_rng_(make_rng(cfg.seed, RngStream::kLayout)),
      obstacle_rng_(make_rng(cfg.seed, RngStream::kDynamicObstacles)),
      dirt_cone_(HAL_DIRT_CONE_HALF_ANGLE_RAD, cfg.geometry.dirt_radius_m)  // Fig. 3.5: four 90° cones
{
    const auto problems = sim_config_problems(cfg_);
    if (!problems.empty()) {
        std::string msg = "invalid configuration:";
        for (const auto &p : problems) msg += "\n  " + p;
        throw std::invalid_argument(msg);
    }
    total_ticks_ = static_cast<uint64_t>(std::llround(cfg_.seconds * 1e6 / static_cast<double>(tick_us_)));
    interval_ticks_ = std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(sim_interval_s(cfg_) * 1e6 / static_cast<double>(tick_us_))));
    pose_log_ticks_ = std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(cfg_.pose_log_period_s * 1e6 / static_cast<double>(tick_us_))));
    const bool outsider = cfg_.attacker.mode == "outsider";
    radio_ = RadioChannel(cfg_.radio, cfg_.robots + (outsider ? 1 : 0), cfg_.seed);
    if (outsider) {
        const Vec2 centre{0.5f * cfg_.scenario.width_m, 0.5f * cfg_.scenario.height_m};
        attacker_ = std::make_unique<OutsiderAttacker>(cfg_.attacker, cfg_.robots, centre, 0);
    }
    metrics_ = IntervalMetrics(cfg_.robots);
    if (cfg_.scenario.obstacle_period_s > 0.0f) next_obstacle_move_us_ = period_us(cfg_.scenario.obstacle_period_s);
    if (cfg_.scenario.random_sequence) next_episode_us_ = period_us(cfg_.scenario.episode_s);
    for (int i = 0; i < cfg_.robots; ++i) robots_.push_back(std::make_unique<SimRobot>(*this, i, cfg_.seed));

    const EnvType first = cfg_.scenario.random_sequence ? draw_episode_type(layout_rng_) : scenario_env_type(cfg_.scenario);
    build_world(first, true);

    // Firmware last: it reads its sensors at init.
    if (cfg_.controller != "none") {
        for (auto &r : robots_) {
            SimConfig one = cfg_;
            one.interval_s = sim_interval_s(cfg_);  // the run's T, whatever this robot runs
            one.controller = robot_controller(cfg_, r->index_);
            robot_config_t rc;
            std::string why;
            firmware_config(one, rc, why);  // validated above
            // The Q controllers' table (q, q:actions): the platform's memory (no heap in firmware).
            ctrl_storage_t storage{nullptr, 0, nullptr, 0, nullptr, 0};
            const size_t values = robot_ctrl_storage_values(&rc);
            if (values > 0) {
                r->table_values_.assign(values, 0.0f);
                r->table_counts_.assign(robot_ctrl_storage_counts(&rc), 0);
                storage = {r->table_values_.data(), r->table_values_.size(), r->table_counts_.data(),
                           r->table_counts_.size(), nullptr, 0};
            }
            // The DQN controllers' model buffers, and the robot's trainer (sim/dqn_host.hpp).
            const size_t model_words = robot_ctrl_storage_model_words(&rc);
            if (model_words > 0) {
                r->model_words_.assign(model_words, 0u);
                storage.model = r->model_words_.data();
                storage.model_words = r->model_words_.size();
                if (cfg_.dqn.enabled) {
                    const bool actions = rc.controller == ROBOT_CTRL_DQN_ACTIONS;
                    char text[CTRL_DQN_TEXT_MAX] = CTRL_DQN_ACTIONS_TARGET;
                    if (!actions && !ctrl_q_set_text(&rc.set, text, sizeof text))
                        throw std::invalid_argument("dqn: the set has no text");
                    const int outputs = actions ? static_cast<int>(ACTION_COUNT) : static_cast<int>(rc.set.count);
                    const uint64_t seed = make_rng(cfg_.seed, RngStream::kDqnTrainerBase,
                                                   static_cast<uint64_t>(r->index_)).next_u64();
                    r->trainer_ = std::make_unique<DqnHost>(
                        r->id(), static_cast<uint8_t>(actions ? NN_BLOB_TARGET_ACTIONS : NN_BLOB_TARGET_HEURISTICS),
                        text, outputs, seed, cfg_.dqn);
                }
            }
            if (!robot_init_with(&r->fw_, &r->hal_, &rc, &storage))
                throw std::invalid_argument("firmware refused the controller");
            r->has_fw_ = true;
        }
    }
}

Simulation::~Simulation() = default;

void Simulation::set_script(int robot, ScriptFn fn) { robots_.at(static_cast<size_t>(robot))->script_ = std::move(fn); }

bool Simulation::select_heuristic(int i, bhv_id_t id)
{
    SimRobot &r = *robots_.at(static_cast<size_t>(i));
    if (!r.alive_ || !r.has_fw_) return false;
    return robot_select_heuristic(&r.fw_, id);
}

std::vector<uint8_t> Simulation::policy(int i) const
{
    const SimRobot &r = *robots_.at(static_cast<size_t>(i));
    if (!r.has_fw_) return {};
    std::vector<uint8_t> blob(robot_policy_size(&r.fw_));
    size_t len = 0;
    if (blob.empty() || robot_policy_save(&r.fw_, blob.data(), blob.size(), &len) != HH_POLICY_OK) return {};
    blob.resize(len);
    return blob;
}

hh_policy_status_t Simulation::load_policy(int i, const std::vector<uint8_t> &blob)
{
    SimRobot &r = *robots_.at(static_cast<size_t>(i));
    if (!r.has_fw_) return HH_POLICY_ERR_ARG;
    return robot_policy_load(&r.fw_, blob.data(), blob.size());
}

std::vector<uint8_t> Simulation::model(int i) const
{
    const SimRobot &r = *robots_.at(static_cast<size_t>(i));
    if (!r.has_fw_) return {};
    const uint8_t *blob = nullptr;
    const size_t len = robot_model_blob(&r.fw_, &blob);
    return len > 0 ? std::vector<uint8_t>(blob, blob + len) : std::vector<uint8_t>{};
}

nn_blob_status_t Simulation::load_model(int i, const std::vector<uint8_t> &blob)
{
    SimRobot &r = *robots_.at(static_cast<size_t>(i));
    if (!r.has_fw_) return NN_BLOB_ERR_ARG;
    // nn_model_offer copies; the source need not be aligned, the copy is.
    return robot_model_load(&r.fw_, blob.data(), blob.size());
}

void Simulation::emit(int robot, uint8_t type_id, const uint8_t *payload, size_t len)
{
    if (!started_) {  // robot_init reports before any observer is attached: keep it for tick 0
        early_telemetry_.push_back({robot, type_id, std::vector<uint8_t>(payload, payload + len)});
        return;
    }
    for (RunObserver *o : observers_) o->on_telemetry(*this, robot, type_id, payload, len);
}

void Simulation::emit_pose_telemetry()
{
    for (const auto &r : robots_) {
        if (!r->alive_) continue;
        const Pose p = r->pose();
        swarmhh_telemetry_robot_pose_t m{};
        m.time_ms = static_cast<int64_t>(now_us_ / 1000);
        m.robot_id = static_cast<int16_t>(r->id());
        m.x_m = p.p.x;
        m.y_m = p.p.y;
        m.heading_rad = p.heading_rad;
        uint8_t buf[PROTO_PAYLOAD_MAX];
        size_t len = 0;
        if (proto_payload_encode(PROTO_TYPE_ROBOT_POSE, &m, buf, sizeof buf, &len) == PROTO_FRAME_OK)
            emit(-1, PROTO_TYPE_ROBOT_POSE, buf, len);
    }
}

void Simulation::emit_led_changes()
{
    for (const auto &r : robots_) {
        if (r->led_ == r->led_reported_) continue;
        r->led_reported_ = r->led_;
        swarmhh_telemetry_robot_led_t m{};
        m.time_ms = static_cast<int64_t>(now_us_ / 1000);
        m.robot_id = static_cast<int16_t>(r->id());
        m.colour = static_cast<int8_t>(r->led_);
        uint8_t buf[PROTO_PAYLOAD_MAX];
        size_t len = 0;
        if (proto_payload_encode(PROTO_TYPE_ROBOT_LED, &m, buf, sizeof buf, &len) == PROTO_FRAME_OK)
            emit(-1, PROTO_TYPE_ROBOT_LED, buf, len);
    }
}

void Simulation::close_interval()
{
    metrics_.close(time_s(), robots_, radio_, falls_);  // the firmware reports its reward at its next tick
}

void Simulation::report_interval()
{
    const IntervalRow &row = metrics_.take(robots_);
    for (RunObserver *o : observers_) o->on_interval(*this, row);
}

void Simulation::tick()
{
    stages_.begin_tick(tick_);  // outputs first
    if (tick_ == 0) {
        for (RunObserver *o : observers_) o->on_start(*this);
        started_ = true;
        for (auto &r : robots_) {  // the DQN trainers' untrained networks (sim/dqn_host.hpp)
            if (!r->trainer_) continue;
            std::vector<std::vector<uint8_t>> msgs;
            if (r->trainer_->on_start(msgs))
                for (auto &msg : msgs) r->model_inbox_.push_back(std::move(msg));
        }
        for (const EarlyTelemetry &e : early_telemetry_) emit(e.robot, e.type_id, e.bytes.data(), e.bytes.size());
        early_telemetry_.clear();
        emit_pose_telemetry();
    }
    // 1. Radio frames due now reach the receive queues.
    stages_.enter(SimStage::kRadio);
    std::vector<Vec2> pos(robots_.size());
    std::vector<bool> alive(robots_.size());
    for (size_t i = 0; i < robots_.size(); ++i) {
        alive[i] = robots_[i]->alive_ && !robots_[i]->failed_;  // a failed robot hears nothing
        if (alive[i]) pos[i] = robots_[i]->pose().p;
    }
    if (attacker_) {  // it overhears from where it stands, then sends
        pos.push_back(Vec2{0.5f * cfg_.scenario.width_m, 0.5f * cfg_.scenario.height_m});
        alive.push_back(true);
    }
    radio_.deliver(now_us_, pos, alive);
    if (attacker_) attacker_->tick(radio_, now_us_);

    // 2. Every robot's firmware (or script) runs one tick, in id order.
    stages_.enter(SimStage::kFirmware);
    for (const SimConfig::Failure &f : cfg_.failures) {
        SimRobot &r = *robots_[static_cast<size_t>(f.robot_id - 1)];
        if (!r.failed_ && static_cast<double>(now_us_) >= f.at_s * 1e6) {
            r.failed_ = true;
            r.left_ = r.right_ = 0.0f;
            // Power lost: its gripper lets go and its LED goes dark (a
            // green LED would still invite docking); robots holding it
            // let go when its beacons stop.
            if (r.gripped_ >= 0) r.hal_gripper_disconnect();
            r.hal_led_set(HAL_LED_OFF);
        }
    }
    stages_.enter(SimStage::kSensing);
    rebuild_index();  // the IR ring's and the gripper camera's neighbours
    stages_.enter(SimStage::kFirmware);
    for (auto &r : robots_) {
        if (!r->alive_ || r->failed_) continue;
        r->tick_start_ = r->pose();
        if (r->script_) r->script_(&r->hal_, tick_);
        else if (r->has_fw_) robot_step(&r->fw_);
    }
    stages_.enter(SimStage::kOutputs);
    emit_led_changes();
    {  // what each robot runs now, for the decisions' apply times
        std::vector<int> running(robots_.size());
        for (size_t i = 0; i < robots_.size(); ++i) running[i] = robots_[i]->mind().heuristic;
        metrics_.decisions().after_tick(static_cast<int64_t>(now_us_ / 1000), running);
    }
    if (metrics_.pending()) report_interval();  // the firmware has now reported the closed interval

    // 3. Physics: wheels to body twist (inverse of Eq. 3.1, 3.2), 60 Hz.
    stages_.enter(SimStage::kPhysics);
    const float dt = static_cast<float>(tick_us_) * 1e-6f / static_cast<float>(cfg_.physics_substeps);
    for (auto &r : robots_) {
        if (!r->alive_) continue;
        const float v = HAL_WHEEL_RADIUS_M * (r->left_ + r->right_) / 2.0f;
        const float w = HAL_WHEEL_RADIUS_M * (r->right_ - r->left_) / HAL_WHEEL_BASE_M;
        world_->set_drive(r->body_, v, w);
        world_->set_traction(r->body_, layout_.over_gap(r->pose().p) ? 0.0f : 1.0f);
    }
    for (int k = 0; k < cfg_.physics_substeps; ++k) world_->step(dt);
    refresh_poses();
    now_us_ += tick_us_;
    tick_++;

    // 4. Cleaning along each robot's path this tick, then falling.
    stages_.enter(SimStage::kCleaning);
    const float tick_s = static_cast<float>(tick_us_) * 1e-6f;
    for (auto &r : robots_) {
        if (!r->alive_ || r->failed_) continue;
        const double got = dirt_.clean_segment(r->tick_start_, r->pose().p, tick_s, cfg_.cleaning);
        r->cleaned_m2_ += got;
        metrics_.add_cleaned(r->index_, got);
    }
    stages_.enter(SimStage::kPhysics);
    check_falls();

    // 5. Schedules: dynamic obstacles, episodes, intervals, pose log.
    if (next_obstacle_move_us_ > 0 && now_us_ >= next_obstacle_move_us_) {
        move_obstacles();
        next_obstacle_move_us_ += period_us(cfg_.scenario.obstacle_period_s);
    }
    if (next_episode_us_ > 0 && now_us_ >= next_episode_us_ && tick_ < total_ticks_) {
        episode_++;
        build_world(draw_episode_type(layout_rng_), false);
        next_episode_us_ += period_us(cfg_.scenario.episode_s);
    }
    stages_.enter(SimStage::kOutputs);
    if (tick_ % interval_ticks_ == 0) close_interval();
    if (tick_ % pose_log_ticks_ == 0) emit_pose_telemetry();
    for (RunObserver *o : observers_) o->on_tick(*this);
    stages_.end_tick();
}

bool Simulation::run(const volatile std::sig_atomic_t *stop)
{
    while (tick_ < total_ticks_) {
        if (stop != nullptr && *stop != 0) return false;
        tick();
    }
    finish();
    return true;
}

void Simulation::finish()
{
    metrics_.set_final();  // the last row counts what the run's end left open
    if (tick_ % interval_ticks_ != 0) {  // a partial last interval
        metrics_.set_partial();
        close_interval();
    }
    if (metrics_.pending()) {
        // Let the firmware report the interval just closed (no physics).
        for (auto &r : robots_) {
            if (r->alive_ && !r->failed_ && r->has_fw_ && !r->script_) robot_step(&r->fw_);
        }
        emit_led_changes();
        report_interval();
    }
    for (RunObserver *o : observers_) o->on_finish(*this);
}

double Simulation::team_cleaned_m2() const
{
    double s = 0.0;
    for (const auto &r : robots_) s += r->cleaned_m2_;
    return s;
}

}  // namespace swarmhh::sim
