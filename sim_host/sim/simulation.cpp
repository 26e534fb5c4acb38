// The simulation loop and the simulated robot's HAL.
#include "sim/simulation.hpp"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <stdexcept>

extern "C" {
#include "swarmhh/proto/payload.h"
#include "swarmhh_telemetry_interval_reward_t.h"
#include "swarmhh_telemetry_robot_heuristic_t.h"
#include "swarmhh_telemetry_robot_led_t.h"
#include "swarmhh_telemetry_robot_pose_t.h"
}

namespace swarmhh::sim {
namespace {

float gauss(Rng &rng, float sigma) { return sigma * static_cast<float>(rng.normal()); }

// A period [s] as whole microseconds, at least one.
uint64_t period_us(float seconds) { return std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(static_cast<double>(seconds) * 1e6))); }

}  // namespace

const std::string &robot_controller(const SimConfig &c, int i)
{
    const size_t k = static_cast<size_t>(i);
    return k < c.robot_controllers.size() && !c.robot_controllers[k].empty() ? c.robot_controllers[k] : c.controller;
}

namespace {

bool set_implemented(const bhv_set_t &set, const std::string &who, std::string &why)
{
    for (uint8_t i = 0; i < set.count; ++i) {
        if (!bhv_implemented(set.ids[i])) {
            why = who + ": heuristic '" + bhv_name(set.ids[i]) + "' of the set is not implemented yet";
            return false;
        }
    }
    return true;
}

// mab[:OPT[:OPT...]]: each OPT is a selection (sr, gr, rw: §4.2.4), a
// decision (vote, maxsum, maxmin: §4.2.4, §4.4), a heuristic set (9, 8, 5
// or a comma list of names), gamma=G (Eq. 4.1's UCB weight γ, for
// sensitivity runs; Table 4.2: 0.9) or ucb=ran|all (where Eq. 4.2's M
// enters: the score of the heuristic that ran, or every heuristic's at
// selection; hh_bandit.h); each kind at most once. Defaults: rw, vote, 9,
// Table 4.2, ucb=ran.
bool mab_config(const std::string &ctl, robot_config_t &rc, std::string &why)
{
    rc.controller = ROBOT_CTRL_MAB;
    rc.set = bhv_set_table_7_1();
    rc.mab.decision.select = HH_SELECT_RW;
    rc.mab.decision.decide = HH_DECIDE_VOTE;
    bool have_select = false, have_decide = false, have_set = false, have_gamma = false, have_ucb = false;
    size_t at = 3;  // after "mab"
    while (at < ctl.size()) {
        const size_t from = at + 1;  // skip ':'
        size_t to = ctl.find(':', from);
        if (to == std::string::npos) to = ctl.size();
        const std::string opt = ctl.substr(from, to - from);
        at = to;
        const auto once = [&](bool &have, const char *kind) {
            if (have) { why = "mab: two " + std::string(kind) + "s given ('" + opt + "')"; return false; }
            have = true;
            return true;
        };
        if (opt == "sr" || opt == "gr" || opt == "rw") {
            if (!once(have_select, "selection method")) return false;
            rc.mab.decision.select = opt == "sr" ? HH_SELECT_SR : opt == "gr" ? HH_SELECT_GR : HH_SELECT_RW;
        } else if (opt == "vote" || opt == "maxsum" || opt == "maxmin") {
            if (!once(have_decide, "decision method")) return false;
            rc.mab.decision.decide = opt == "vote" ? HH_DECIDE_VOTE : opt == "maxsum" ? HH_DECIDE_MAXSUM : HH_DECIDE_MAXMIN;
        } else if (opt == "ucb=all" || opt == "ucb=ran") {
            if (!once(have_ucb, "ucb reading")) return false;
            rc.mab.bandit.ucb_every_arm = opt == "ucb=all";
        } else if (opt.rfind("gamma=", 0) == 0) {
            if (!once(have_gamma, "gamma")) return false;
            char *end = nullptr;
            const float g = std::strtof(opt.c_str() + 6, &end);
            if (end == opt.c_str() + 6 || *end != '\0' || !(g >= 0.0f && g <= 10.0f)) {
                why = "mab: '" + opt + "': gamma must be a number in [0, 10]";
                return false;
            }
            rc.mab.bandit.gamma = g;
        } else {
            if (!once(have_set, "heuristic set")) return false;
            if (opt.empty() || !bhv_set_parse(opt.c_str(), &rc.set)) {
                why = "mab: '" + opt + "' is not a selection (sr, gr, rw), a decision (vote, maxsum, maxmin), a "
                      "heuristic set (9, 8, 5 or a comma list of names), gamma=G or ucb=ran|all";
                return false;
            }
        }
    }
    if (rc.set.count > HH_BANDIT_ARMS_MAX) { why = "mab: a set of more than 16 heuristics"; return false; }
    return set_implemented(rc.set, "mab", why);
}

}  // namespace

bool firmware_config(const SimConfig &c, robot_config_t &rc, std::string &why)
{
    rc = robot_default_config();
    rc.collision_avoidance = c.collision_avoidance;
    rc.gap_avoidance = c.gap_avoidance;
    rc.control_period_ms = static_cast<uint32_t>(1000 / std::max(1, c.control_hz));
    // The firmware's reward interval T is the metrics interval, so each
    // row's reward is the firmware's own for that interval.
    rc.reward.interval_ms = static_cast<uint32_t>(std::llround(c.interval_s * 1000.0));
    const std::string &ctl = c.controller;
    if (ctl == "none") return true;
    if (ctl.rfind("fixed:", 0) == 0) {
        const std::string name = ctl.substr(6);
        rc.controller = ROBOT_CTRL_FIXED;
        rc.heuristic = bhv_from_name(name.c_str());
        if (rc.heuristic == BHV_COUNT) { why = "no heuristic named '" + name + "'"; return false; }
        if (!bhv_implemented(rc.heuristic)) { why = "heuristic '" + name + "' is not implemented yet"; return false; }
        return true;
    }
    if (ctl == "random" || ctl.rfind("random:", 0) == 0) {
        const std::string spec = ctl == "random" ? "9" : ctl.substr(7);
        rc.controller = ROBOT_CTRL_RANDOM;
        if (!bhv_set_parse(spec.c_str(), &rc.set)) {
            why = "'" + spec + "' is not a heuristic set (9, 8, 5 or a comma list of names)";
            return false;
        }
        return set_implemented(rc.set, "random", why);
    }
    if (ctl == "mab" || ctl.rfind("mab:", 0) == 0) return mab_config(ctl, rc, why);
    why = "'" + ctl + "' is not one of: fixed:NAME, random[:SET], mab[:OPTIONS], none";
    return false;
}

std::vector<std::string> sim_config_problems(const SimConfig &c)
{
    std::vector<std::string> p = scenario_problems(c.scenario);
    if (c.robots < 1 || c.robots > 100000) p.push_back("robots: must be in [1, 100000]");
    if (!(c.seconds > 0.0) || c.seconds > 1.0e8) p.push_back("seconds: must be in (0, 1e8]");
    if (c.control_hz < 1 || c.control_hz > 1000 || 1000000 % c.control_hz != 0)
        p.push_back("control_hz: must divide 1e6 and be in [1, 1000]");
    if (c.physics_substeps < 1 || c.physics_substeps > 100) p.push_back("physics_substeps: must be in [1, 100]");
    if (!(c.interval_s > 0.0)) p.push_back("interval_s: must be > 0");
    if (c.radio.loss_prob < 0.0f || c.radio.loss_prob > 1.0f) p.push_back("radio loss: must be in [0, 1]");
    if (c.radio.range_m < 0.0f) p.push_back("radio range: must be >= 0");
    if (c.radio.bandwidth_Bps == 0) p.push_back("radio bandwidth: must be > 0");
    for (const SimConfig::Failure &f : c.failures) {
        if (f.robot_id < 1 || f.robot_id > c.robots)
            p.push_back("failures: robot " + std::to_string(f.robot_id) + " is not one of 1.." + std::to_string(c.robots));
        if (!(f.at_s >= 0.0)) p.push_back("failures: a failure time must be >= 0 s");
    }
    if (!c.start_poses.empty() && static_cast<int>(c.start_poses.size()) != c.robots)
        p.push_back("start_poses: give one pose per robot");
    robot_config_t rc;
    std::string why;
    if (!firmware_config(c, rc, why)) p.push_back("controller: " + why);
    if (static_cast<int>(c.robot_controllers.size()) > c.robots) p.push_back("robot_controllers: more than one per robot");
    for (size_t i = 0; i < c.robot_controllers.size(); ++i) {
        if (c.robot_controllers[i].empty()) continue;
        SimConfig one = c;
        one.controller = c.robot_controllers[i];
        if (one.controller == "none" || !firmware_config(one, rc, why))
            p.push_back("robot_controllers[" + std::to_string(i) + "]: " + (one.controller == "none" ? "none is for the whole run" : why));
    }
    return p;
}

// ---------------------------------------------------------------- SimRobot

SimRobot::SimRobot(Simulation &sim, int index, uint64_t seed)
    : sim_(sim),
      index_(index),
      sensor_rng_(make_rng(seed, RngStream::kSensorBase, static_cast<uint64_t>(index))),
      fw_rng_(make_rng(seed, RngStream::kFirmwareBase, static_cast<uint64_t>(index)))
{
    hal_ = hal_sim_bind(this);
}

Pose SimRobot::pose() const { return pose_; }

void SimRobot::hal_motor_set(float left_radps, float right_radps)
{
    const float lim = HAL_WHEEL_MAX_RADPS;  // hal.h: clamped to V_max / R
    left_ = std::isfinite(left_radps) ? std::clamp(left_radps, -lim, lim) : 0.0f;
    right_ = std::isfinite(right_radps) ? std::clamp(right_radps, -lim, lim) : 0.0f;
}

void SimRobot::hal_ir_read(float proximity[HAL_IR_COUNT])
{
    ir_ring(sim_.index_, sim_.layout_, index_, pose(), sim_.cfg_.geometry, proximity);
    if (sim_.cfg_.noise.enabled) add_unit_noise(proximity, HAL_IR_COUNT, sim_.cfg_.noise.ir_sigma, sensor_rng_);
}

bool SimRobot::hal_gap_read(hal_gap_sensor_t which)
{
    if (which >= HAL_GAP_COUNT) return false;
    bool gap = sim_.layout_.over_gap(gap_sensor_point(pose(), which == HAL_GAP_FRONT, sim_.cfg_.geometry));
    if (sim_.cfg_.noise.enabled && sim_.cfg_.noise.gap_flip_prob > 0.0f &&
        sensor_rng_.bernoulli(sim_.cfg_.noise.gap_flip_prob))
        gap = !gap;
    return gap;
}

void SimRobot::hal_dirt_read(float dirt[HAL_DIRT_COUNT])
{
    dirt_cameras(sim_.dirt_, sim_.dirt_cone_, pose(), dirt);
    if (sim_.cfg_.noise.enabled) add_unit_noise(dirt, HAL_DIRT_COUNT, sim_.cfg_.noise.dirt_sigma, sensor_rng_);
}

hal_status_t SimRobot::hal_gripper_connect()
{
    if (gripped_ >= 0) return HAL_ERR_BUSY;
    const int j = sim_.aligned_in_front(index_);
    if (j < 0) return HAL_ERR_NOT_ALIGNED;
    if (sim_.robot(j).gripped_ == index_) return HAL_ERR_BUSY;  // already joined, by its gripper
    joint_ = sim_.world_->weld(body_, sim_.robot(j).body_);
    gripped_ = j;
    return HAL_OK;
}

void SimRobot::hal_gripper_disconnect()
{
    if (gripped_ < 0) return;
    sim_.world_->unweld(joint_);
    gripped_ = -1;
    joint_ = kNoJoint;
}

hal_gripper_state_t SimRobot::hal_gripper_state()
{
    return gripped_ >= 0 ? HAL_GRIPPER_CONNECTED : HAL_GRIPPER_OPEN;
}

hal_led_t SimRobot::hal_gripper_camera()
{
    const int j = sim_.aligned_in_front(index_);
    return j < 0 ? HAL_LED_OFF : sim_.robot(j).led_;
}

void SimRobot::hal_led_set(hal_led_t colour)
{
    // Other robots' gripper cameras see the colour at once; the telemetry
    // reports the colour each robot shows at the end of a tick
    // (Simulation::emit_led_changes), not the order of the firmware's writes.
    if (colour >= HAL_LED_COUNT) return;
    led_ = colour;
}

hal_status_t SimRobot::hal_radio_send(hal_radio_channel_t channel, const uint8_t *frame, size_t len)
{
    return sim_.radio_.send(index_, pose().p, channel, frame, len, sim_.now_us_);
}

size_t SimRobot::hal_radio_receive(hal_radio_channel_t channel, uint8_t *buf, size_t cap)
{
    return sim_.radio_.receive(index_, channel, buf, cap);
}

hal_position_t SimRobot::hal_gps_read()
{
    const Pose p = pose();
    hal_position_t out{p.p.x, p.p.y};
    if (sim_.cfg_.noise.enabled) {
        out.x_m += gauss(sensor_rng_, sim_.cfg_.noise.gps_sigma_m);
        out.y_m += gauss(sensor_rng_, sim_.cfg_.noise.gps_sigma_m);
    }
    return out;
}

float SimRobot::hal_compass_read()
{
    float h = pose().heading_rad;
    if (sim_.cfg_.noise.enabled) h = wrap_angle(h + gauss(sensor_rng_, sim_.cfg_.noise.compass_sigma_rad));
    return h;
}

uint32_t SimRobot::hal_clock_ms() { return static_cast<uint32_t>(sim_.now_us_ / 1000); }
uint32_t SimRobot::hal_random_u32() { return fw_rng_.next_u32(); }

void SimRobot::hal_telemetry(uint8_t type_id, const uint8_t *payload, size_t len)
{
    // Learn what the firmware says of itself; pass everything on.
    proto_msg_t m;
    if (type_id < PROTO_TYPE_COUNT &&
        proto_payload_decode(static_cast<proto_type_t>(type_id), payload, len, &m) == PROTO_FRAME_OK) {
        if (type_id == PROTO_TYPE_ROBOT_HEURISTIC) {
            mind_.heuristic = m.robot_heuristic.heuristic;
            mind_.locked = m.robot_heuristic.locked != 0;
        } else if (type_id == PROTO_TYPE_INTERVAL_REWARD) {
            mind_.last_interval = m.interval_reward.interval;
            mind_.last_reward = m.interval_reward.reward;
        } else if (type_id == PROTO_TYPE_GROUP_DECISION &&
                   m.group_decision.role == SWARMHH_TELEMETRY_GROUP_DECISION_T_ROLE_LED) {
            sim_.consensus_interval_s_.push_back(static_cast<double>(m.group_decision.consensus_ms) / 1000.0);
        }
    }
    sim_.emit(index_, type_id, payload, len);
}

// -------------------------------------------------------------- Simulation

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
    interval_ticks_ = std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(cfg_.interval_s * 1e6 / static_cast<double>(tick_us_))));
    pose_log_ticks_ = std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(cfg_.pose_log_period_s * 1e6 / static_cast<double>(tick_us_))));
    radio_ = RadioChannel(cfg_.radio, cfg_.robots, cfg_.seed);
    if (cfg_.scenario.obstacle_period_s > 0.0f) next_obstacle_move_us_ = period_us(cfg_.scenario.obstacle_period_s);
    if (cfg_.scenario.random_sequence) next_episode_us_ = period_us(cfg_.scenario.episode_s);
    for (int i = 0; i < cfg_.robots; ++i) robots_.push_back(std::make_unique<SimRobot>(*this, i, cfg_.seed));

    const EnvType first = cfg_.scenario.random_sequence ? draw_episode_type(layout_rng_) : scenario_env_type(cfg_.scenario);
    build_world(first, true);

    // Firmware last: it reads its sensors at init.
    if (cfg_.controller != "none") {
        for (auto &r : robots_) {
            SimConfig one = cfg_;
            one.controller = robot_controller(cfg_, r->index_);
            robot_config_t rc;
            std::string why;
            firmware_config(one, rc, why);  // validated above
            if (!robot_init(&r->fw_, &r->hal_, &rc)) throw std::invalid_argument("firmware refused the controller");
            r->has_fw_ = true;
        }
    }
}

Simulation::~Simulation() = default;

void Simulation::set_script(int robot, ScriptFn fn) { robots_.at(static_cast<size_t>(robot))->script_ = std::move(fn); }

void Simulation::build_world(EnvType type, bool first)
{
    Scenario s = cfg_.scenario;
    if (s.random_sequence) {  // Environment II: the thesis's counts for the drawn type
        s.obstacles = (type == EnvType::kObstacles || type == EnvType::kGapsObstacles) ? (s.obstacles > 0 ? s.obstacles : 50) : 0;
        s.gaps = (type == EnvType::kGaps || type == EnvType::kGapsObstacles) ? (s.gaps > 0 ? s.gaps : 4) : 0;
    }
    layout_ = make_layout(s, type);
    const std::vector<Pose> starts = (first && !cfg_.start_poses.empty())
                                         ? cfg_.start_poses
                                         : place_robots(layout_, cfg_.robots, cfg_.body.radius_m, layout_rng_);
    if (first && !cfg_.start_poses.empty()) {
        for (const Pose &p : starts) {
            if (layout_.over_gap(p.p)) throw ScenarioError("start_poses: a start pose is over a gap or off the arena");
        }
    }
    std::vector<Vec2> robot_points;
    for (const Pose &p : starts) robot_points.push_back(p.p);
    const int n_obstacles = (type == EnvType::kObstacles || type == EnvType::kGapsObstacles) ? s.obstacles : 0;
    layout_.obstacles = place_obstacles(layout_, n_obstacles, cfg_.body.radius_m, robot_points, layout_rng_);
    dirt_ = DirtField(layout_, s.dirt_cell_m, s.dirt, s.patches, s.patch_radius_m, layout_rng_);

    world_ = make_physics_world(cfg_.physics, cfg_.physics_params);
    world_->set_arena(layout_.width_m, layout_.height_m);
    obstacle_bodies_.clear();
    for (const Vec2 &o : layout_.obstacles) obstacle_bodies_.push_back(world_->add_obstacle(o, layout_.obstacle_radius_m));
    for (size_t i = 0; i < robots_.size(); ++i) {
        SimRobot &r = *robots_[i];
        RobotBodyDef def = cfg_.body;
        def.pose = starts[i];
        r.body_ = world_->add_robot(def);
        r.gripped_ = -1;
        r.joint_ = kNoJoint;
        r.left_ = r.right_ = 0.0f;
        if (!first) {  // a new episode revives every robot on the new start area
            r.alive_ = true;
            r.fallen_ = false;
        }
        if (r.removed_) {  // ... but one a test took out stays out
            world_->remove_body(r.body_);
            r.alive_ = false;
        }
    }
    refresh_poses();
    rebuild_index();
}

void Simulation::refresh_poses()
{
    for (auto &r : robots_) {
        if (r->alive_) r->pose_ = world_->pose(r->body_);
    }
}

void Simulation::rebuild_index()
{
    std::vector<Disc> discs;
    discs.reserve(robots_.size() + layout_.obstacles.size());
    for (const Vec2 &o : layout_.obstacles) discs.push_back({o, layout_.obstacle_radius_m, -1});
    for (const auto &r : robots_) {
        if (r->alive_) discs.push_back({r->pose().p, cfg_.body.radius_m, r->index_});
    }
    const float reach = 2.0f * std::max(layout_.obstacle_radius_m, cfg_.body.radius_m) + cfg_.geometry.ir_range_m;
    index_.rebuild(discs, layout_.width_m, layout_.height_m, std::max(1.0f, reach));
}

int Simulation::aligned_in_front(int i) const
{
    const SimRobot &me = *robots_[static_cast<size_t>(i)];
    if (!me.alive_) return -1;
    const Pose p = me.pose();
    const float touch = 2.0f * cfg_.body.radius_m;
    const float reach = touch + cfg_.geometry.gripper_reach_m;
    int best = -1;
    float best_d = reach;
    index_.for_each_near(p.p, reach, [&](const Disc &d) {
        if (d.owner < 0 || d.owner == i) return;
        const Vec2 rel = d.c - p.p;
        const float dist = length(rel);
        if (dist > reach || dist < touch + HAL_GRIPPER_MIN_GAP_M) return;
        const float bearing = wrap_angle(std::atan2(rel.y, rel.x) - p.heading_rad);
        if (std::fabs(bearing) > cfg_.geometry.gripper_align_rad) return;
        if (dist < best_d || (dist == best_d && d.owner < best)) {
            best_d = dist;
            best = d.owner;
        }
    });
    return best;
}

std::vector<int> Simulation::organism_of(int i) const
{
    std::vector<int> out{i};
    for (size_t k = 0; k < out.size(); ++k) {
        const int a = out[k];
        for (const auto &r : robots_) {
            const int b = r->index_;
            const bool joined = (r->gripped_ == a) || (robots_[static_cast<size_t>(a)]->gripped_ == b);
            if (joined && std::find(out.begin(), out.end(), b) == out.end()) out.push_back(b);
        }
    }
    return out;
}

void Simulation::release_grips_on(SimRobot &r)
{
    for (auto &o : robots_) {
        if (o->gripped_ == r.index_) { o->gripped_ = -1; o->joint_ = kNoJoint; }
    }
    r.gripped_ = -1;
    r.joint_ = kNoJoint;
}

void Simulation::remove_robot(int i)
{
    SimRobot &r = *robots_.at(static_cast<size_t>(i));
    if (!r.alive_) return;
    release_grips_on(r);  // its body's joints go with it
    r.alive_ = false;
    r.removed_ = true;
    world_->remove_body(r.body_);
    rebuild_index();
}

bool Simulation::select_heuristic(int i, bhv_id_t id)
{
    SimRobot &r = *robots_.at(static_cast<size_t>(i));
    if (!r.alive_ || !r.has_fw_) return false;
    return robot_select_heuristic(&r.fw_, id);
}

void Simulation::check_falls()
{
    for (auto &r : robots_) {
        if (!r->alive_ || !layout_.over_gap(r->pose().p)) continue;
        bool held = false;
        if (r->gripped_ >= 0 || std::any_of(robots_.begin(), robots_.end(), [&](const auto &o) { return o->gripped_ == r->index_; })) {
            for (int k : organism_of(r->index_)) {
                const SimRobot &m = *robots_[static_cast<size_t>(k)];
                if (m.alive_ && !layout_.over_gap(m.pose().p)) { held = true; break; }
            }
        }
        if (held) continue;
        // Falls: out of the run. Partners' grippers let go of it.
        release_grips_on(*r);
        r->alive_ = false;
        r->fallen_ = true;
        r->fell_at_s_ = time_s();
        world_->remove_body(r->body_);
        falls_++;
    }
}

void Simulation::move_obstacles()
{
    std::vector<Vec2> keep;
    for (const auto &r : robots_) if (r->alive_) keep.push_back(r->pose().p);
    try {
        layout_.obstacles = place_obstacles(layout_, static_cast<int>(layout_.obstacles.size()), cfg_.body.radius_m, keep, obstacle_rng_);
    } catch (const ScenarioError &) {
        return;  // the robots block too much of the surface this time: keep the obstacles where they are
    }
    for (size_t k = 0; k < obstacle_bodies_.size(); ++k) world_->move_obstacle(obstacle_bodies_[k], layout_.obstacles[k]);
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
    row_ = IntervalRow{};
    row_.interval = interval_;
    row_.end_s = time_s();
    for (auto &r : robots_) {
        IntervalRow::PerRobot pr;
        pr.cleaned_m2 = r->cleaned_interval_m2_;
        pr.cleaned_total_m2 = r->cleaned_m2_;
        pr.heuristic = r->mind_.heuristic;
        pr.fallen = r->fallen_;
        const RadioStats &st = radio_.stats_of(r->index_);
        pr.msgs_sent = st.sent;
        pr.msgs_dropped = st.dropped_total();
        row_.team_cleaned_m2 += pr.cleaned_m2;
        row_.team_cleaned_total_m2 += pr.cleaned_total_m2;
        row_.robots.push_back(pr);
        r->cleaned_interval_m2_ = 0.0;
    }
    row_.falls_total = falls_;
    row_.decisions = static_cast<int>(consensus_interval_s_.size());
    if (!consensus_interval_s_.empty()) {
        double sum = 0.0;
        for (double t : consensus_interval_s_) sum += t;
        row_.consensus_s = sum / static_cast<double>(consensus_interval_s_.size());
    }
    consensus_interval_s_.clear();
    row_.msgs_sent = radio_.stats().sent;
    row_.msgs_dropped = radio_.stats().dropped_total();
    pending_row_ = true;  // the firmware reports its reward at its next tick
    interval_++;
}

void Simulation::tick()
{
    if (tick_ == 0) {
        for (RunObserver *o : observers_) o->on_start(*this);
        started_ = true;
        for (const EarlyTelemetry &e : early_telemetry_) emit(e.robot, e.type_id, e.bytes.data(), e.bytes.size());
        early_telemetry_.clear();
        emit_pose_telemetry();
    }
    // 1. Radio frames due now reach the receive queues.
    std::vector<Vec2> pos(robots_.size());
    std::vector<bool> alive(robots_.size());
    for (size_t i = 0; i < robots_.size(); ++i) {
        alive[i] = robots_[i]->alive_ && !robots_[i]->failed_;  // a failed robot hears nothing
        if (alive[i]) pos[i] = robots_[i]->pose().p;
    }
    radio_.deliver(now_us_, pos, alive);

    // 2. Every robot's firmware (or script) runs one tick, in id order.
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
    rebuild_index();
    for (auto &r : robots_) {
        if (!r->alive_ || r->failed_) continue;
        r->tick_start_ = r->pose();
        if (r->script_) r->script_(&r->hal_, tick_);
        else if (r->has_fw_) robot_step(&r->fw_);
    }
    emit_led_changes();
    if (pending_row_) {  // the firmware has now reported the closed interval
        for (size_t i = 0; i < robots_.size(); ++i) {
            const RobotMind &m = robots_[i]->mind_;
            row_.robots[i].reward = m.last_interval == row_.interval ? m.last_reward : 0.0f;
        }
        for (RunObserver *o : observers_) o->on_interval(*this, row_);
        pending_row_ = false;
    }

    // 3. Physics: wheels to body twist (inverse of Eq. 3.1, 3.2), 60 Hz.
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
    const float tick_s = static_cast<float>(tick_us_) * 1e-6f;
    for (auto &r : robots_) {
        if (!r->alive_ || r->failed_) continue;
        const double got = dirt_.clean_segment(r->tick_start_, r->pose().p, tick_s, cfg_.cleaning);
        r->cleaned_m2_ += got;
        r->cleaned_interval_m2_ += got;
    }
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
    if (tick_ % interval_ticks_ == 0) close_interval();
    if (tick_ % pose_log_ticks_ == 0) emit_pose_telemetry();
    for (RunObserver *o : observers_) o->on_tick(*this);
}

void Simulation::run()
{
    while (tick_ < total_ticks_) tick();
    finish();
}

void Simulation::finish()
{
    if (tick_ % interval_ticks_ != 0) close_interval();  // a partial last interval
    if (pending_row_) {
        // Let the firmware report the interval just closed (no physics).
        for (auto &r : robots_) {
            if (r->alive_ && r->has_fw_ && !r->script_) robot_step(&r->fw_);
        }
        emit_led_changes();
        for (size_t i = 0; i < robots_.size(); ++i) {
            const RobotMind &m = robots_[i]->mind_;
            row_.robots[i].reward = m.last_interval == row_.interval ? m.last_reward : 0.0f;
        }
        for (RunObserver *o : observers_) o->on_interval(*this, row_);
        pending_row_ = false;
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
