// The simulated robot: one body in the world and the HAL its firmware runs
// on (software in the loop). Every hal_ops_t call of the firmware lands in
// a SimRobot method, which answers from the Simulation's world, dirt, radio
// and sensor models. The simulator learns the firmware's mind only from its
// telemetry (DESIGN.md invariant 8); firmware() is for tests.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "hal_sim.hpp"
#include "physics/physics_world.hpp"

extern "C" {
#include "robot/robot.h"
}

namespace swarmhh::sim {

class Simulation;
class DqnHost;

// What the robot's own telemetry says about its mind (DESIGN.md 8): the
// simulator shows nothing else of the firmware.
// What a Q-learning robot's iterations add up to (its q_iteration telemetry).
struct QMind {
    uint64_t iterations = 0;
    uint64_t team_updates = 0;       // iterations learnt from a team average (>= 1 teammate's share)
    uint64_t teammates = 0;          // sum over iterations of the teammates averaged
    uint64_t asked = 0;              // advice requests
    uint64_t answers = 0;            // advice answers received
    uint64_t advised = 0;            // choices made over advice
    uint64_t given = 0;              // advice answers given to others
    uint64_t locked = 0;             // iterations the running heuristic was kept (held: locked or engaged)
    uint64_t stretches = 0;          // held stretches ended (each learnt as one step)
    uint64_t capped = 0;             // ... of them ended by the hold's cap while still engaged
    std::vector<uint8_t> seen;       // per state: 0 never met, 1 met (as s')
    uint32_t states = 0;             // distinct states met
    uint32_t states_alone = 0;       // ... whose first choice was the robot's own (not advised)
    double reward_sum = 0.0;         // sum of r_u (percent units, controller/q.h)
};

// What a sharing MAB robot's mab_update_t telemetry adds up to (mab:...:share).
struct MabMind {
    uint64_t updates = 0;            // bandit updates
    uint64_t team_updates = 0;       // ... learnt from a team average (>= 1 teammate's share)
    uint64_t teammates = 0;          // sum over updates of the teammates averaged
    double reward_sum = 0.0;         // sum of the robot's own f (percent units, controller/mab.h)
    double learnt_sum = 0.0;         // sum of what Eq. 4.1 learnt from
};

// What the robot's radio_rx_t telemetry says it refused (cumulative, by
// proto_frame_status_t): forged, replayed and malformed frames.
struct RadioRxMind {
    uint64_t rejected = 0;
    std::array<uint64_t, PROTO_FRAME_STATUS_COUNT> by_status{};
};

struct RobotMind {
    int heuristic = -1;
    bool locked = false;
    int32_t last_interval = -1;
    float last_reward = 0.0f;        // Eq. 3.4 f of the last interval [m/s]
    QMind q;
    MabMind mab;
    RadioRxMind radio_rx;
};

// A test's stand-in for the firmware: called every tick with the robot's HAL.
using ScriptFn = std::function<void(const hal_t *hal, uint64_t tick)>;

class SimRobot final : public HalSimBackend {
public:
    SimRobot(Simulation &sim, int index, uint64_t seed);
    ~SimRobot() override;

    int index() const { return index_; }
    uint16_t id() const { return static_cast<uint16_t>(index_ + 1); }
    bool alive() const { return alive_; }
    bool failed() const { return failed_; }  // stopped by SimConfig::failures
    bool fallen() const { return fallen_; }
    bool removed() const { return removed_; }   // taken out by a test (Simulation::remove_robot)
    double fell_at_s() const { return fell_at_s_; }
    // Where the robot is; for a fallen robot, where it fell.
    Pose pose() const;
    hal_led_t led() const { return led_; }
    int gripping() const { return gripped_; }  // index of the robot our gripper holds, -1 none
    const RobotMind &mind() const { return mind_; }
    double cleaned_m2() const { return cleaned_m2_; }
    const robot_t *firmware() const { return has_fw_ ? &fw_ : nullptr; }
    float wheel_left_radps() const { return left_; }
    float wheel_right_radps() const { return right_; }

    // HalSimBackend: the firmware's view of the world.
    uint16_t hal_robot_id() override { return id(); }
    void hal_motor_set(float left_radps, float right_radps) override;
    void hal_ir_read(float proximity[HAL_IR_COUNT]) override;
    bool hal_gap_read(hal_gap_sensor_t which) override;
    void hal_dirt_read(float dirt[HAL_DIRT_COUNT]) override;
    hal_status_t hal_gripper_connect() override;
    void hal_gripper_disconnect() override;
    hal_gripper_state_t hal_gripper_state() override;
    hal_led_t hal_gripper_camera() override;
    void hal_led_set(hal_led_t colour) override;
    hal_status_t hal_radio_send(hal_radio_channel_t channel, const uint8_t *frame, size_t len) override;
    size_t hal_radio_receive(hal_radio_channel_t channel, uint8_t *buf, size_t cap) override;
    hal_position_t hal_gps_read() override;
    float hal_compass_read() override;
    uint32_t hal_clock_ms() override;
    uint32_t hal_random_u32() override;
    void hal_telemetry(uint8_t type_id, const uint8_t *payload, size_t len) override;
    int32_t hal_host_choice() override { return host_choice_; }

    // What a host agent chose for this robot (hal.h's host_choice, read by
    // the `host` controller): an index, or HAL_HOST_CHOICE_NONE.
    void set_host_choice(int32_t choice) { host_choice_ = choice; }

    size_t hal_model_receive(uint8_t *buf, size_t cap) override;
    // The scenario's radio_key (SimConfig.scenario), the same for every robot.
    bool hal_radio_key(uint8_t key[HAL_RADIO_KEY_SIZE]) override;

    // The model channel (hal_ops_t.model_receive): queue one message (a
    // model chunk's payload) for the firmware's next read. The in-process
    // trainer sends its blobs here; tests may send anything.
    void deliver_model_message(const uint8_t *bytes, size_t len);
    // This robot's in-process trainer (sim/dqn_host.hpp), null when the run
    // trains none.
    const class DqnHost *trainer() const { return trainer_.get(); }
    class DqnHost *trainer() { return trainer_.get(); }

private:
    friend class Simulation;
    Simulation &sim_;
    int index_;
    BodyId body_ = kNoBody;
    bool alive_ = true;
    bool failed_ = false;
    bool fallen_ = false;
    bool removed_ = false;
    double fell_at_s_ = 0.0;
    hal_t hal_{};
    robot_t fw_{};
    bool has_fw_ = false;
    std::vector<float> table_values_;     // the Q controllers' table (q, q:actions; robot_init_with's storage)
    std::vector<uint16_t> table_counts_;
    std::vector<uint32_t> model_words_;   // the DQN controllers' model buffers (robot_init_with's storage)
    std::deque<std::vector<uint8_t>> model_inbox_;  // model-channel messages not yet read
    uint64_t model_dropped_ = 0;          // ... popped but longer than the firmware's buffer
    std::unique_ptr<DqnHost> trainer_;
    ScriptFn script_;
    Rng sensor_rng_;
    Rng fw_rng_;
    hal_led_t led_ = HAL_LED_OFF;
    hal_led_t led_reported_ = HAL_LED_OFF;  // as last written to the telemetry
    int gripped_ = -1;
    JointId joint_ = kNoJoint;
    float left_ = 0.0f, right_ = 0.0f;
    Pose tick_start_;
    Pose pose_;           // after the last physics step (or where it fell)
    RobotMind mind_;
    double cleaned_m2_ = 0.0;
    int32_t host_choice_ = HAL_HOST_CHOICE_NONE;
};

}  // namespace swarmhh::sim
