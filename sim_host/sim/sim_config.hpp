// Everything a run depends on: scenario, controller, seed and the models'
// parameters. A run is a pure function of this (DESIGN.md invariant 4).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "env/dirt_field.hpp"
#include "env/scenario.hpp"
#include "physics/physics_world.hpp"
#include "radio/radio_channel.hpp"
#include "sensors/sensing.hpp"
#include "sim/attacker.hpp"
#include "sim/dqn_training.hpp"

extern "C" {
#include "robot/robot.h"
}

namespace swarmhh::sim {

struct SimConfig {
    Scenario scenario;
    int robots = 5;
    // "fixed:NAME" runs heuristic NAME forever; "random[:SET]" picks one of
    // SET (9, 8, 5 or a comma list; default 9) at random every interval
    // (§4.5.3, no learning); "mab[:OPT...]" runs the MAB hyper-heuristic
    // (Ch. 4; OPTs as mab_config in simulation.cpp reads them); "none" runs
    // no firmware (robots stand still unless a test scripts them).
    std::string controller = "fixed:exploring";
    // Per-robot overrides of `controller` (tests of mixed groups): robot i
    // runs robot_controllers[i] when that is given and not empty.
    std::vector<std::string> robot_controllers;
    uint64_t seed = 1;
    double seconds = 2000.0;
    std::string physics = "box2d";
    PhysicsParams physics_params;
    int control_hz = 20;             // firmware ticks per second
    int physics_substeps = 3;        // physics steps per tick: 60 Hz
    double interval_s = 0.0;         // metrics and reward interval T; 0: the controller's (sim_interval_s)
    SensorNoise noise;
    RobotGeometry geometry;
    RobotBodyDef body;               // pose ignored
    RadioParams radio;
    CleaningParams cleaning;
    bool collision_avoidance = true; // firmware Alg. 4
    bool gap_avoidance = true;       // firmware Alg. 5
    // Start poses for the first episode instead of drawn ones (tests,
    // scripted demonstrations): one per robot, each on a surface.
    std::vector<Pose> start_poses;
    // Robots that fail mid-run (§4.5's robustness runs: 1 of 5 fails): at
    // at_s robot `robot_id` (1-based) stops for good. Its firmware no longer
    // runs, its motors stop, its radio falls silent (frames to it are
    // dropped as to a robot gone), its gripper opens and its LED goes dark;
    // its body stays where it is, an obstacle to the others, and it cleans
    // no more.
    struct Failure {
        int robot_id = 1;
        double at_s = 0.0;
    };
    std::vector<Failure> failures;
    // Pose telemetry sampling in the log [s].
    double pose_log_period_s = 1.0;
    // The DQN controllers' in-process trainers (dqn, dqn:actions): one per
    // such robot, fed by its transitions, sending it a blob every K steps.
    DqnTrainingConfig dqn;
    // An attacker on the radio (sim/attacker.hpp, docs/security.md); none by default.
    AttackerConfig attacker;
};

// The firmware configuration for c's controller; false with `why` if the
// controller string is not valid for this firmware.
bool firmware_config(const SimConfig &c, robot_config_t &rc, std::string &why);

// The run's interval T [s]: c.interval_s when it is set, else the
// controller's: 1 s for q and host (§5.5.1: "each time interval is 1
// second"), 40 s for every other (Table 4.2). One T for every robot of a run.
double sim_interval_s(const SimConfig &c);

// The controller robot i runs: its override, or c.controller.
const std::string &robot_controller(const SimConfig &c, int i);

// Problems with a configuration (beyond the scenario's own), empty if fine.
std::vector<std::string> sim_config_problems(const SimConfig &c);

}  // namespace swarmhh::sim
