// A run's configuration: which controller each robot runs, the firmware
// configuration that follows from it, and every problem with a SimConfig.
// The controller grammar itself is the firmware's (robot/controller_spec.h).
#include "sim/sim_config.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

extern "C" {
#include "robot/controller_spec.h"
}

namespace swarmhh::sim {

const std::string &robot_controller(const SimConfig &c, int i)
{
    const size_t k = static_cast<size_t>(i);
    return k < c.robot_controllers.size() && !c.robot_controllers[k].empty() ? c.robot_controllers[k] : c.controller;
}

double sim_interval_s(const SimConfig &c)
{
    if (c.interval_s > 0.0) return c.interval_s;
    const std::string &spec = c.controller;
    const bool q = spec == "q" || spec.rfind("q:", 0) == 0 ||  // q:actions too: the same iteration
                   spec == "dqn" || spec.rfind("dqn:", 0) == 0;  // and the DQN controllers (§6.2 keeps §5.5.1's)
    const bool host = spec == "host" || spec.rfind("host:", 0) == 0;  // a host learner steps as q (controller/host.h)
    return q || host ? 1.0 : 40.0;  // §5.5.1; Table 4.2
}

bool firmware_config(const SimConfig &c, robot_config_t &rc, std::string &why)
{
    rc = robot_default_config();
    rc.collision_avoidance = c.collision_avoidance;
    rc.gap_avoidance = c.gap_avoidance;
    rc.control_period_ms = static_cast<uint32_t>(1000 / std::max(1, c.control_hz));
    // The firmware's reward interval T is the metrics interval, so each
    // row's reward is the firmware's own for that interval.
    rc.reward.interval_ms = static_cast<uint32_t>(std::llround(sim_interval_s(c) * 1000.0));
    // "none" leaves rc as it is: the caller runs no firmware.
    std::vector<char> message(c.controller.size() + CONTROLLER_SPEC_WHY_EXTRA);
    if (controller_spec_parse(c.controller.c_str(), &rc, message.data(), message.size()) == CONTROLLER_SPEC_INVALID) {
        why = message.data();
        return false;
    }
    return true;
}

std::vector<std::string> sim_config_problems(const SimConfig &c)
{
    std::vector<std::string> p = scenario_problems(c.scenario);
    if (c.robots < 1 || c.robots > 100000) p.push_back("robots: must be in [1, 100000]");
    if (!(c.seconds > 0.0) || c.seconds > 1.0e8) p.push_back("seconds: must be in (0, 1e8]");
    if (c.control_hz < 1 || c.control_hz > 1000 || 1000000 % c.control_hz != 0)
        p.push_back("control_hz: must divide 1e6 and be in [1, 1000]");
    if (!is_physics_backend(c.physics)) p.push_back("physics: unknown backend '" + c.physics + "' (have: box2d, ode)");
    if (c.physics_substeps < 1 || c.physics_substeps > 100) p.push_back("physics_substeps: must be in [1, 100]");
    if (!(c.interval_s >= 0.0)) p.push_back("interval_s: must be > 0 (or 0: the controller's)");
    if (c.radio.loss_prob < 0.0f || c.radio.loss_prob > 1.0f) p.push_back("radio loss: must be in [0, 1]");
    if (c.radio.range_m < 0.0f) p.push_back("radio range: must be >= 0");
    if (c.radio.bandwidth_Bps == 0) p.push_back("radio bandwidth: must be > 0");
    for (const SimConfig::Failure &f : c.failures) {
        if (c.robots >= 1 && (f.robot_id < 1 || f.robot_id > c.robots))
            p.push_back("failures: robot " + std::to_string(f.robot_id) + " is not one of 1.." + std::to_string(c.robots));
        if (!(f.at_s >= 0.0)) p.push_back("failures: a failure time must be >= 0 s");
    }
    if (!c.start_poses.empty() && static_cast<int>(c.start_poses.size()) != c.robots)
        p.push_back("start_poses: give one pose per robot");
    robot_config_t rc;
    std::string why;
    if (!firmware_config(c, rc, why)) p.push_back("controller: " + why);
    if (c.robots >= 1 && static_cast<int>(c.robot_controllers.size()) > c.robots) p.push_back("robot_controllers: more than one per robot");
    for (size_t i = 0; i < c.robot_controllers.size(); ++i) {
        if (c.robot_controllers[i].empty()) continue;
        SimConfig one = c;
        one.interval_s = sim_interval_s(c);
        one.controller = c.robot_controllers[i];
        const bool none = one.controller == "none";
        if (none || !firmware_config(one, rc, why))
            p.push_back("robot_controllers[" + std::to_string(i) + "]: " + (none ? "none is for the whole run" : why));
    }
    return p;
}

}  // namespace swarmhh::sim
