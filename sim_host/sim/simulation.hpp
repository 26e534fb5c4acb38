// The simulation: N robots, each running the real firmware through the
// simulated HAL (software in the loop), on a physics world, a dirt field,
// sensor and radio models, gripper joints and gaps to fall into.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "env/dirt_field.hpp"
#include "env/layout.hpp"
#include "hal_sim.hpp"
#include "physics/physics_world.hpp"
#include "radio/radio_channel.hpp"
#include "sensors/sensing.hpp"
#include "sim/sim_config.hpp"

extern "C" {
#include "robot/robot.h"
}

namespace swarmhh::sim {

class Simulation;

// What the robot's own telemetry says about its mind (DESIGN.md 8): the
// simulator shows nothing else of the firmware.
struct RobotMind {
    int heuristic = -1;
    bool locked = false;
    int32_t last_interval = -1;
    float last_reward = 0.0f;        // Eq. 3.4 f of the last interval [m/s]
};

// One interval's figures, ready for the metrics writers.
struct IntervalRow {
    int interval = 0;
    double end_s = 0.0;
    struct PerRobot {
        double cleaned_m2 = 0.0;      // ground truth, this interval
        double cleaned_total_m2 = 0.0;
        float reward = 0.0f;          // the firmware's own, this interval
        int heuristic = -1;
        bool fallen = false;
        uint64_t msgs_sent = 0;       // cumulative
        uint64_t msgs_dropped = 0;    // cumulative, at this robot as receiver or sender
    };
    std::vector<PerRobot> robots;
    double team_cleaned_m2 = 0.0;
    double team_cleaned_total_m2 = 0.0;
    int falls_total = 0;
    // Group decisions (MAB controller) that ended in this interval, counted
    // at the robot that led each (group_decision_t ROLE_LED), and their mean
    // time from proposal to agreement [s] (Table 7.3); NaN with none.
    int decisions = 0;
    double consensus_s = std::numeric_limits<double>::quiet_NaN();
    uint64_t msgs_sent = 0;
    uint64_t msgs_dropped = 0;
};

class RunObserver {
public:
    virtual ~RunObserver() = default;
    virtual void on_start(const Simulation &) {}
    virtual void on_tick(const Simulation &) {}
    virtual void on_interval(const Simulation &, const IntervalRow &) {}
    // Telemetry: from a robot's firmware (robot >= 0) or the simulator's own
    // ground truth (pose, LED), already LCM-encoded.
    virtual void on_telemetry(const Simulation &, int /*robot*/, uint8_t /*type_id*/, const uint8_t * /*payload*/, size_t /*len*/) {}
    virtual void on_finish(const Simulation &) {}
};

// A test's stand-in for the firmware: called every tick with the robot's HAL.
using ScriptFn = std::function<void(const hal_t *hal, uint64_t tick)>;

class SimRobot final : public HalSimBackend {
public:
    SimRobot(Simulation &sim, int index, uint64_t seed);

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
    double cleaned_interval_m2_ = 0.0;
};

class Simulation {
public:
    // Throws ScenarioError (bad scenario or layout) or std::invalid_argument
    // (bad configuration) before anything runs.
    explicit Simulation(const SimConfig &cfg);
    ~Simulation();
    Simulation(const Simulation &) = delete;
    Simulation &operator=(const Simulation &) = delete;

    void add_observer(RunObserver *o) { observers_.push_back(o); }
    // Replace robot i's firmware by a script (tests).
    void set_script(int robot, ScriptFn fn);
    // Take robot i out of the run, as if lifted off the facade: its body
    // and its partners' grips on it go; not a fall (tests).
    void remove_robot(int robot);
    // Switch robot i's firmware to heuristic `id` now, through the
    // firmware's own robot_select_heuristic (tests; a learning controller's
    // decision point does the same). False if it has no firmware, is out
    // of the run, or `id` is not implemented.
    bool select_heuristic(int robot, bhv_id_t id);

    // One control tick: firmware, physics, cleaning, falling, schedule.
    void tick();
    // Run to cfg.seconds (or until stop() is requested), then finish().
    void run();
    // Flush the last interval and tell the observers.
    void finish();

    const SimConfig &config() const { return cfg_; }
    uint64_t ticks() const { return tick_; }
    uint64_t total_ticks() const { return total_ticks_; }
    uint64_t now_us() const { return now_us_; }
    double time_s() const { return static_cast<double>(now_us_) * 1e-6; }
    const Layout &layout() const { return layout_; }
    const DirtField &dirt() const { return dirt_; }
    const RadioChannel &radio() const { return radio_; }
    int robot_count() const { return static_cast<int>(robots_.size()); }
    const SimRobot &robot(int i) const { return *robots_[static_cast<size_t>(i)]; }
    SimRobot &robot(int i) { return *robots_[static_cast<size_t>(i)]; }
    int falls() const { return falls_; }
    double team_cleaned_m2() const;
    int episode() const { return episode_; }
    // Robots joined to robot i by gripper joints, i included.
    std::vector<int> organism_of(int i) const;
    // Robots whose centre is within reach of robot i's gripper and aligned
    // in front of it; the nearest first.
    int aligned_in_front(int i) const;

private:
    friend class SimRobot;
    void build_world(EnvType type, bool first);
    void refresh_poses();
    void rebuild_index();
    void check_falls();
    void release_grips_on(SimRobot &r);
    void move_obstacles();
    void close_interval();
    void emit_pose_telemetry();
    void emit_led_changes();  // the LED colours that changed this tick, in robot order
    void emit(int robot, uint8_t type_id, const uint8_t *payload, size_t len);

    SimConfig cfg_;
    uint64_t tick_us_;
    uint64_t total_ticks_;
    uint64_t tick_ = 0;
    uint64_t now_us_ = 0;
    uint64_t interval_ticks_;
    uint64_t pose_log_ticks_;
    Rng layout_rng_;
    Rng obstacle_rng_;
    Layout layout_;
    DirtField dirt_;
    std::unique_ptr<PhysicsWorld> world_;
    std::vector<BodyId> obstacle_bodies_;
    std::vector<std::unique_ptr<SimRobot>> robots_;
    RadioChannel radio_;
    DiscIndex index_;
    ConePattern dirt_cone_;
    int falls_ = 0;
    int episode_ = 0;
    uint64_t next_obstacle_move_us_ = 0;  // 0: obstacles never move
    uint64_t next_episode_us_ = 0;        // 0: one environment for the run
    int interval_ = 0;
    bool pending_row_ = false;
    std::vector<double> consensus_interval_s_;  // led decisions ended since the last interval closed
    IntervalRow row_;
    std::vector<RunObserver *> observers_;
    // Telemetry emitted before the first tick (the firmware's robot_init
    // reports), delivered to the observers at tick 0 after on_start.
    struct EarlyTelemetry {
        int robot;
        uint8_t type_id;
        std::vector<uint8_t> bytes;
    };
    bool started_ = false;
    std::vector<EarlyTelemetry> early_telemetry_;
};

}  // namespace swarmhh::sim
