// The simulated robot's HAL: each hal_ops_t call answered from the world,
// the dirt field, the radio channel and the sensor models, with their noise.
#include "sim/sim_robot.hpp"

#include <algorithm>
#include <cmath>

#include "sim/dqn_host.hpp"
#include "sim/simulation.hpp"

extern "C" {
#include "swarmhh/proto/payload.h"
#include "swarmhh_telemetry_group_decision_t.h"
#include "swarmhh_telemetry_interval_reward_t.h"
#include "swarmhh_telemetry_robot_heuristic_t.h"
}

namespace swarmhh::sim {
namespace {

float gauss(Rng &rng, float sigma) { return sigma * static_cast<float>(rng.normal()); }

}  // namespace

SimRobot::SimRobot(Simulation &sim, int index, uint64_t seed)
    : sim_(sim),
      index_(index),
      sensor_rng_(make_rng(seed, RngStream::kSensorBase, static_cast<uint64_t>(index))),
      fw_rng_(make_rng(seed, RngStream::kFirmwareBase, static_cast<uint64_t>(index)))
{
    hal_ = hal_sim_bind(this);
}

SimRobot::~SimRobot() = default;

Pose SimRobot::pose() const { return pose_; }

void SimRobot::deliver_model_message(const uint8_t *bytes, size_t len)
{
    model_inbox_.emplace_back(bytes, bytes + len);
}

size_t SimRobot::hal_model_receive(uint8_t *buf, size_t cap)
{
    if (model_inbox_.empty()) return 0;
    const std::vector<uint8_t> m = std::move(model_inbox_.front());
    model_inbox_.pop_front();
    if (m.size() > cap || buf == nullptr) {
        model_dropped_++;  // hal.h: never truncated
        return 0;
    }
    std::copy(m.begin(), m.end(), buf);
    return m.size();
}

bool SimRobot::hal_radio_key(uint8_t key[HAL_RADIO_KEY_SIZE])
{
    const std::string &hex = sim_.cfg_.scenario.radio_key;
    return !hex.empty() && parse_radio_key(hex, key);  // validated with the configuration
}

void SimRobot::hal_motor_set(float left_radps, float right_radps)
{
    const float lim = HAL_WHEEL_MAX_RADPS;  // hal.h: clamped to V_max / R
    left_ = std::isfinite(left_radps) ? std::clamp(left_radps, -lim, lim) : 0.0f;
    right_ = std::isfinite(right_radps) ? std::clamp(right_radps, -lim, lim) : 0.0f;
}

void SimRobot::hal_ir_read(float proximity[HAL_IR_COUNT])
{
    StageScope stage(sim_.stages_, SimStage::kSensing);
    ir_ring(sim_.index_, sim_.layout_, index_, pose(), sim_.cfg_.geometry, proximity);
    if (sim_.cfg_.noise.enabled) add_unit_noise(proximity, HAL_IR_COUNT, sim_.cfg_.noise.ir_sigma, sensor_rng_);
}

bool SimRobot::hal_gap_read(hal_gap_sensor_t which)
{
    if (which >= HAL_GAP_COUNT) return false;
    StageScope stage(sim_.stages_, SimStage::kSensing);
    bool gap = sim_.layout_.over_gap(gap_sensor_point(pose(), which == HAL_GAP_FRONT, sim_.cfg_.geometry));
    if (sim_.cfg_.noise.enabled && sim_.cfg_.noise.gap_flip_prob > 0.0f &&
        sensor_rng_.bernoulli(sim_.cfg_.noise.gap_flip_prob))
        gap = !gap;
    return gap;
}

void SimRobot::hal_dirt_read(float dirt[HAL_DIRT_COUNT])
{
    StageScope stage(sim_.stages_, SimStage::kSensing);
    dirt_cameras(sim_.dirt_, sim_.dirt_cone_, pose(), dirt);
    if (sim_.cfg_.noise.enabled) add_unit_noise(dirt, HAL_DIRT_COUNT, sim_.cfg_.noise.dirt_sigma, sensor_rng_);
}

hal_status_t SimRobot::hal_gripper_connect()
{
    StageScope stage(sim_.stages_, SimStage::kPhysics);  // a joint in the world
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
    StageScope stage(sim_.stages_, SimStage::kSensing);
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
    StageScope stage(sim_.stages_, SimStage::kRadio);
    return sim_.radio_.send(index_, pose().p, channel, frame, len, sim_.now_us_);
}

size_t SimRobot::hal_radio_receive(hal_radio_channel_t channel, uint8_t *buf, size_t cap)
{
    StageScope stage(sim_.stages_, SimStage::kRadio);
    return sim_.radio_.receive(index_, channel, buf, cap);
}

hal_position_t SimRobot::hal_gps_read()
{
    StageScope stage(sim_.stages_, SimStage::kSensing);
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
    StageScope stage(sim_.stages_, SimStage::kSensing);
    float h = pose().heading_rad;
    if (sim_.cfg_.noise.enabled) h = wrap_angle(h + gauss(sensor_rng_, sim_.cfg_.noise.compass_sigma_rad));
    return h;
}

uint32_t SimRobot::hal_clock_ms() { return static_cast<uint32_t>(sim_.now_us_ / 1000); }
uint32_t SimRobot::hal_random_u32() { return fw_rng_.next_u32(); }

void SimRobot::hal_telemetry(uint8_t type_id, const uint8_t *payload, size_t len)
{
    // Learn what the firmware says of itself; pass everything on.
    StageScope stage(sim_.stages_, SimStage::kOutputs);
    proto_msg_t m;
    if (type_id < PROTO_TYPE_COUNT &&
        proto_payload_decode(static_cast<proto_type_t>(type_id), payload, len, &m) == PROTO_FRAME_OK) {
        if (type_id == PROTO_TYPE_ROBOT_HEURISTIC) {
            mind_.heuristic = m.robot_heuristic.heuristic;
            mind_.locked = m.robot_heuristic.locked != 0;
        } else if (type_id == PROTO_TYPE_INTERVAL_REWARD) {
            mind_.last_interval = m.interval_reward.interval;
            mind_.last_reward = m.interval_reward.reward;
        } else if (type_id == PROTO_TYPE_GROUP_DECISION) {
            const swarmhh_telemetry_group_decision_t &d = m.group_decision;
            // The robots that hear this robot now (for a decision it led).
            std::vector<bool> in_range(sim_.robots_.size(), false);
            const float range2 = sim_.cfg_.radio.range_m * sim_.cfg_.radio.range_m;
            for (size_t i = 0; i < sim_.robots_.size(); ++i) {
                const SimRobot &o = *sim_.robots_[i];
                if (!o.alive_ || o.failed_) continue;
                const Vec2 dp = o.pose().p - pose().p;
                in_range[i] = dp.x * dp.x + dp.y * dp.y <= range2;
            }
            const int leader = static_cast<int>(static_cast<uint16_t>(d.leader_id)) - 1;  // id → index
            sim_.metrics_.decisions().on_result(index_, d.time_ms, d.heuristic, d.role, d.rounds, d.consensus_ms,
                                                leader, in_range);
        } else if (type_id == PROTO_TYPE_RADIO_RX) {
            RadioRxMind &rx = mind_.radio_rx;  // cumulative counts: the last report holds them all
            rx.rejected = static_cast<uint64_t>(std::max<int32_t>(m.radio_rx.rejected, 0));
            for (size_t s = 0; s < rx.by_status.size(); ++s)
                rx.by_status[s] = static_cast<uint64_t>(std::max<int32_t>(m.radio_rx.by_status[s], 0));
        } else if (type_id == PROTO_TYPE_GROUP_LEAD) {
            sim_.metrics_.decisions().on_lead(index_, m.group_lead.leading != 0);
        } else if (type_id == PROTO_TYPE_MAB_UPDATE) {
            const swarmhh_telemetry_mab_update_t &u = m.mab_update;
            MabMind &b = mind_.mab;
            b.updates++;
            b.team_updates += u.team > 0 ? 1u : 0u;
            b.teammates += static_cast<uint64_t>(std::max<int8_t>(u.team, 0));
            b.reward_sum += static_cast<double>(u.reward_local);
            b.learnt_sum += static_cast<double>(u.reward);
        } else if (type_id == PROTO_TYPE_DQN_TRANSITION) {
            if (trainer_) {  // the host's answer: a blob every K steps, on the model channel
                std::vector<std::vector<uint8_t>> msgs;
                trainer_->on_transition(m.dqn_transition, msgs);
                for (auto &msg : msgs) model_inbox_.push_back(std::move(msg));
            }
        } else if (type_id == PROTO_TYPE_Q_ITERATION) {
            const swarmhh_telemetry_q_iteration_t &it = m.q_iteration;
            QMind &q = mind_.q;
            q.iterations++;
            q.team_updates += it.team > 0 ? 1u : 0u;
            q.teammates += static_cast<uint64_t>(std::max<int8_t>(it.team, 0));
            q.asked += it.asked != 0 ? 1u : 0u;
            q.answers += static_cast<uint64_t>(std::max<int8_t>(it.answers, 0));
            q.advised += it.advised != 0 ? 1u : 0u;
            q.given += static_cast<uint64_t>(std::max<int8_t>(it.given, 0));
            q.locked += it.locked != 0 ? 1u : 0u;
            q.stretches += it.stretch > 1 ? 1u : 0u;
            q.capped += it.capped != 0 ? 1u : 0u;
            q.reward_sum += static_cast<double>(it.reward_local);
            if (q.seen.empty()) q.seen.assign(SWARMHH_RADIO_Q_SCORE_T_STATE_COUNT, 0);
            const size_t s = static_cast<uint16_t>(it.next_state) % q.seen.size();
            if (q.seen[s] == 0) {
                q.seen[s] = 1;
                q.states++;
                q.states_alone += it.advised != 0 ? 0u : 1u;
            }
        }
    }
    sim_.emit(index_, type_id, payload, len);
}

}  // namespace swarmhh::sim
