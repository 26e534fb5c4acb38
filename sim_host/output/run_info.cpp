// The run's configuration and layout as JSON.
#include "output/run_info.hpp"

#include "behaviours/heuristic.h"

#ifndef SWARMHH_VERSION
#error "SWARMHH_VERSION must be defined by the build (PROJECT_VERSION)"
#endif

namespace swarmhh::sim::output {

const char *program_version() { return SWARMHH_VERSION; }

Json scenario_json(const Scenario &s)
{
    Json j;
    j["name"] = s.name;
    j["width_m"] = json_float(s.width_m);
    j["height_m"] = json_float(s.height_m);
    j["obstacles"] = s.obstacles;
    j["obstacle_radius_m"] = json_float(s.obstacle_radius_m);
    j["gaps"] = s.gaps;
    j["gap_width_m"] = json_float(s.gap_width_m);
    j["gap_orientation"] = to_string(s.gap_orientation);
    j["obstacle_period_s"] = json_float(s.obstacle_period_s);
    j["random_sequence"] = s.random_sequence;
    j["episode_s"] = json_float(s.episode_s);
    j["dirt"] = to_string(s.dirt);
    j["dirt_cell_m"] = json_float(s.dirt_cell_m);
    j["patches"] = s.patches;
    j["patch_radius_m"] = json_float(s.patch_radius_m);
    j["start_x_m"] = json_float(s.start_x_m);
    j["start_y_m"] = json_float(s.start_y_m);
    j["start_radius_m"] = json_float(s.start_radius_m);
    if (!s.physics.empty()) j["physics"] = s.physics;  // only when the file names one
    return j;
}

// The heuristics the controller runs or chooses among, by name, in its
// set's order (a report's usage rows: a heuristic never chosen is still
// one of them); ["action"] for q:actions, [] for none.
Json controller_heuristics_json(const SimConfig &c)
{
    Json names = Json::array();
    robot_config_t rc;
    std::string why;
    if (c.controller == "none" || !firmware_config(c, rc, why)) return names;
    switch (rc.controller) {
    case ROBOT_CTRL_FIXED: names.push_back(heuristic_label(static_cast<int>(rc.heuristic))); break;
    case ROBOT_CTRL_Q_ACTIONS:
    case ROBOT_CTRL_HOST_ACTIONS: names.push_back(heuristic_label(static_cast<int>(BHV_ACTION))); break;
    case ROBOT_CTRL_DQN_ACTIONS: names.push_back(heuristic_label(static_cast<int>(BHV_ACTION))); break;
    default:
        for (uint8_t k = 0; k < rc.set.count; ++k) names.push_back(heuristic_label(static_cast<int>(rc.set.ids[k])));
        break;
    }
    return names;
}

Json config_json(const SimConfig &c)
{
    Json j;
    j["scenario"] = scenario_json(c.scenario);
    j["robots"] = c.robots;
    j["controller"] = c.controller;
    j["heuristics"] = controller_heuristics_json(c);
    j["seed"] = c.seed;
    j["seconds"] = json_double(c.seconds);
    j["control_hz"] = c.control_hz;
    j["physics_substeps"] = c.physics_substeps;
    j["interval_s"] = json_double(sim_interval_s(c));
    j["pose_log_period_s"] = json_double(c.pose_log_period_s);
    j["collision_avoidance"] = c.collision_avoidance;
    j["gap_avoidance"] = c.gap_avoidance;
    j["physics"] = Json{{"backend", c.physics},
                        {"velocity_iterations", c.physics_params.velocity_iterations},
                        {"position_iterations", c.physics_params.position_iterations}};
    if (c.physics == "ode") {  // only then: Box2D runs' metrics.json stay as they were
        const PhysicsParams::Ode &o = c.physics_params.ode;
        j["physics"]["ode"] = Json{{"gravity_mps2", json_double(o.gravity_mps2)},
                                   {"erp", json_double(o.erp)},
                                   {"cfm", json_double(o.cfm)},
                                   {"contact_erp", json_double(o.contact_erp)},
                                   {"contact_cfm", json_double(o.contact_cfm)},
                                   {"mu_robot", json_double(o.mu_robot)},
                                   {"mu_ground", json_double(o.mu_ground)},
                                   {"stepper", o.quickstep_iterations > 0 ? "quickstep" : "step"},
                                   {"quickstep_iterations", o.quickstep_iterations},
                                   {"fall_depth_m", json_double(o.fall_depth_m)},
                                   {"body_height_m", json_float(c.body.height_m)},
                                   {"body_mass_kg", json_float(c.body.mass_kg)}};
    }
    j["noise"] = Json{{"enabled", c.noise.enabled},
                      {"ir_sigma", json_float(c.noise.ir_sigma)},
                      {"dirt_sigma", json_float(c.noise.dirt_sigma)},
                      {"gps_sigma_m", json_float(c.noise.gps_sigma_m)},
                      {"compass_sigma_rad", json_float(c.noise.compass_sigma_rad)},
                      {"gap_flip_prob", json_float(c.noise.gap_flip_prob)}};
    j["radio"] = Json{{"range_m", json_float(c.radio.range_m)},
                      {"latency_ms", c.radio.latency_ms},
                      {"loss_prob", json_float(c.radio.loss_prob)},
                      {"bandwidth_Bps", c.radio.bandwidth_Bps},
                      {"rx_queue_frames", c.radio.rx_queue_frames}};
    // Only with a key (never the key itself): unauthenticated runs' metrics.json stay as they were.
    if (!c.scenario.radio_key.empty()) j["radio"]["auth"] = "siphash-2-4, frame v2";
    if (!c.attacker.mode.empty())  // only with one: other runs' metrics.json stay as they were
        j["attacker"] = Json{{"mode", c.attacker.mode}, {"rate_hz", json_double(c.attacker.rate_hz)}};
    j["geometry"] = Json{{"radius_m", json_float(c.geometry.radius_m)},
                         {"ir_range_m", json_float(c.geometry.ir_range_m)},
                         {"gap_sensor_offset_m", json_float(c.geometry.gap_sensor_offset_m)},
                         {"dirt_radius_m", json_float(c.geometry.dirt_radius_m)},
                         {"gripper_reach_m", json_float(c.geometry.gripper_reach_m)},
                         {"gripper_align_rad", json_float(c.geometry.gripper_align_rad)}};
    j["body"] = Json{{"radius_m", json_float(c.body.radius_m)},
                     {"mass_kg", json_float(c.body.mass_kg)},
                     {"max_traction_n", json_float(c.body.max_traction_n)},
                     {"max_traction_torque_nm", json_float(c.body.max_traction_torque_nm)}};
    j["cleaning"] = Json{{"pass_fraction", json_float(c.cleaning.pass_fraction)},
                         {"v_max_mps", json_float(c.cleaning.v_max_mps)},
                         {"max_rate_m2ps", json_float(c.cleaning.max_rate_m2ps)},
                         {"head_width_m", json_float(c.cleaning.head_width_m())}};
    if (c.controller.rfind("dqn", 0) == 0) {  // only then: other runs' metrics.json stay as they were
        j["dqn"] = Json{{"train", c.dqn.enabled},
                        {"blob_steps", c.dqn.blob_period_steps},
                        {"reward_scale", json_float(c.dqn.reward_scale)},
                        {"per_channel", c.dqn.per_channel},
                        {"centre_outputs", c.dqn.centre_outputs},
                        {"initial", c.dqn.initial_model ? "network" : "random"},
                        {"stretch", c.dqn.stretch_per_iteration ? "each" : "once"}};
    }
    if (!c.failures.empty()) {
        Json fails = Json::array();
        for (const SimConfig::Failure &f : c.failures)
            fails.push_back(Json{{"robot", f.robot_id}, {"at_s", json_double(f.at_s)}});
        j["failures"] = fails;
    }
    if (!c.start_poses.empty()) {
        Json poses = Json::array();
        for (const Pose &p : c.start_poses)
            poses.push_back(Json{{"x_m", json_float(p.p.x)}, {"y_m", json_float(p.p.y)}, {"heading_rad", json_float(p.heading_rad)}});
        j["start_poses"] = poses;
    }
    return j;
}

Json layout_json(const Layout &l)
{
    Json gaps = Json::array();
    for (const GapStrip &g : l.gaps) gaps.push_back(Json{{"lo_m", json_float(g.lo)}, {"hi_m", json_float(g.hi)}});
    Json j;
    j["type"] = to_string(l.type);
    j["arena"] = Json{{"width_m", json_float(l.width_m)}, {"height_m", json_float(l.height_m)}};
    j["surfaces"] = l.surface_count();
    j["gap_orientation"] = to_string(l.gap_orientation);
    j["gaps"] = gaps;
    j["obstacles"] = l.obstacles.size();
    j["obstacle_radius_m"] = json_float(l.obstacle_radius_m);
    j["start"] = Json{{"x_m", json_float(l.start_centre.x)},
                      {"y_m", json_float(l.start_centre.y)},
                      {"radius_m", json_float(l.start_radius_m)}};
    return j;
}

}  // namespace swarmhh::sim::output
