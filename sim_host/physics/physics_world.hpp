// The physics seam: everything the simulator asks of a rigid-body engine.
// Box2D is the default backend (box2d_world.cpp); a second one (ODE)
// implements the same interface. No engine type crosses this header, and
// nothing here reaches the firmware or the HAL's calls (DESIGN.md invariant
// 8); the body's size is the robot's fact (swarmhh/hal/robot_facts.h).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "core/geom.hpp"
#include "swarmhh/hal/robot_facts.h"

namespace swarmhh::sim {

using BodyId = uint32_t;
using JointId = uint32_t;
constexpr BodyId kNoBody = 0xFFFFFFFFu;
constexpr JointId kNoJoint = 0xFFFFFFFFu;

// A differential-drive robot body: a disc driven by wheel traction.
struct RobotBodyDef {
    Pose pose;
    float radius_m = HAL_BODY_RADIUS_M;  // Table 3.1: body radius
    float mass_kg = 5.0f;            // not in the thesis; a small facade robot
    // Traction: the largest force [N] and torque [N·m] the wheels can put on
    // the ground. A robot pushing another, or a wall, is limited by these, so
    // contact is resolved by the engine and never by teleporting.
    float max_traction_n = 10.0f;
    float max_traction_torque_nm = 1.5f;
};

struct PhysicsParams {
    int velocity_iterations = 6;
    int position_iterations = 2;
};

class PhysicsWorld {
public:
    virtual ~PhysicsWorld() = default;

    // The arena: the rectangle [0, width] × [0, height] bounded by walls.
    virtual void set_arena(float width_m, float height_m) = 0;
    // A fixed cylindrical obstacle (a pillar); it can be moved between steps.
    virtual BodyId add_obstacle(Vec2 centre, float radius_m) = 0;
    virtual void move_obstacle(BodyId id, Vec2 centre) = 0;

    virtual BodyId add_robot(const RobotBodyDef &def) = 0;
    // Take a body out of the world (a robot that fell); its joints go too.
    virtual void remove_body(BodyId id) = 0;

    // The body twist the robot's wheels try to achieve until the next call:
    // forward speed [m/s] along its heading (no lateral slip) and yaw rate.
    virtual void set_drive(BodyId id, float v_mps, float omega_radps) = 0;

    // Share [0, 1] of the robot's traction its wheels have: 0 while the
    // robot is over a gap (no surface under the wheels; a chain drags it).
    virtual void set_traction(BodyId id, float scale) = 0;

    virtual Pose pose(BodyId id) const = 0;

    // A rigid joint holding a and b in their current relative pose (the
    // gripper), and its removal.
    virtual JointId weld(BodyId a, BodyId b) = 0;
    virtual void unweld(JointId id) = 0;

    virtual void step(float dt_s) = 0;

    virtual const char *name() const = 0;
};

// The backends this build has: "box2d".
std::unique_ptr<PhysicsWorld> make_physics_world(const std::string &backend,
                                                 const PhysicsParams &params);

}  // namespace swarmhh::sim
