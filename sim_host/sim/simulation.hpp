// The simulation: N robots, each running the real firmware through the
// simulated HAL (software in the loop, sim_robot.hpp), on a physics world, a
// dirt field, sensor and radio models, gripper joints and gaps to fall into;
// interval metrics (interval_metrics.hpp) for the observers.
#pragma once

#include <csignal>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "env/dirt_field.hpp"
#include "env/layout.hpp"
#include "physics/physics_world.hpp"
#include "radio/radio_channel.hpp"
#include "sensors/sensing.hpp"
#include "sim/attacker.hpp"
#include "sim/interval_metrics.hpp"
#include "sim/sim_config.hpp"
#include "sim/sim_robot.hpp"
#include "sim/stage_timer.hpp"

extern "C" {
#include "robot/robot.h"
}

namespace swarmhh::sim {

class Simulation;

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
    // Robot i's learning controller's policy (robot_policy_save): its blob,
    // empty when the controller keeps none (not q) or the robot has no firmware.
    std::vector<uint8_t> policy(int i) const;
    // Load a policy blob into robot i's controller before the run
    // (robot_policy_load); HH_POLICY_ERR_ARG when it keeps none.
    hh_policy_status_t load_policy(int i, const std::vector<uint8_t> &blob);
    // A DQN robot's acting model blob (robot_model_blob), empty when it has
    // none or runs another controller; and a blob loaded as its acting
    // model before the run (robot_model_load: the holder's checks).
    std::vector<uint8_t> model(int i) const;
    nn_blob_status_t load_model(int i, const std::vector<uint8_t> &blob);

    // One control tick: firmware, physics, cleaning, falling, schedule.
    void tick();
    // Run to cfg.seconds, then finish(); true. With `stop`, it is read
    // before each tick: once it is non-zero (a signal handler's flag) the
    // run stops there without finish() and returns false.
    bool run(const volatile std::sig_atomic_t *stop = nullptr);
    // Flush the last interval and tell the observers.
    void finish();
    // The profiling hook (sim/stage_timer.hpp): time one tick in `every`
    // stage by stage with `clock` (null: off, the default). Only the bench
    // sets it; what it measures never reaches the run.
    void set_stage_clock(StageClock clock, uint32_t every) { stages_.configure(clock, every); }
    const StageTimer &stage_timer() const { return stages_; }

    const SimConfig &config() const { return cfg_; }
    uint64_t ticks() const { return tick_; }
    uint64_t total_ticks() const { return total_ticks_; }
    uint64_t now_us() const { return now_us_; }
    double time_s() const { return static_cast<double>(now_us_) * 1e-6; }
    const Layout &layout() const { return layout_; }
    const DirtField &dirt() const { return dirt_; }
    const RadioChannel &radio() const { return radio_; }
    // The attacker, if the run has one (frames it sent: sent()).
    const OutsiderAttacker *attacker() const { return attacker_.get(); }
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
    // world.cpp: the world, the robots' bodies, organisms and falls.
    void build_world(EnvType type, bool first);
    void refresh_poses();
    void rebuild_index();
    void check_falls();
    void fall(SimRobot &r);
    void release_grips_on(SimRobot &r);
    void move_obstacles();
    // The interval metrics: close the interval now; hand its row (rewards
    // filled) to the observers once the firmware has reported.
    void close_interval();
    void report_interval();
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
    std::unique_ptr<OutsiderAttacker> attacker_;  // cfg_.attacker, the radio slot after the robots
    DiscIndex index_;
    bool index_fixed_stale_ = true;    // the pillars moved or a world was built since the index took them
    std::vector<Disc> index_moving_;   // rebuild_index()'s robots, kept to spare allocations
    ConePattern dirt_cone_;
    int falls_ = 0;
    int episode_ = 0;
    uint64_t next_obstacle_move_us_ = 0;  // 0: obstacles never move
    uint64_t next_episode_us_ = 0;        // 0: one environment for the run
    IntervalMetrics metrics_;
    std::vector<RunObserver *> observers_;
    StageTimer stages_;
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
