// The physics seam: everything the simulator asks of a rigid-body engine.
// Box2D is the default backend (box2d_world.cpp, top-down, falls by the
// simulator's rule); ODE is the second (ode_world.cpp, 3-D with gravity,
// falls by height). No engine type crosses this header, and
// nothing here reaches the firmware or the HAL's calls (DESIGN.md invariant
// 8); the body's size is the robot's fact (swarmhh/hal/robot_facts.h).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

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
    // Only a 3-D backend (ODE) reads this: the body is a cylinder this tall,
    // its centre of mass half way up. Not in the thesis.
    float height_m = 0.2f;
};

// A surface of the facade: the rectangle [x0, x1] × [y0, y1] of the arena a
// robot can stand on (its top is the plane z = 0). Inside the arena, what
// no surface covers is a hole: a gap.
struct SurfaceRect {
    float x0 = 0.0f, y0 = 0.0f, x1 = 0.0f, y1 = 0.0f;
};

struct PhysicsParams {
    // Box2D's solver.
    int velocity_iterations = 6;
    int position_iterations = 2;
    // ODE's (ode_world.cpp says where each value comes from). Box2D ignores them.
    struct Ode {
        double gravity_mps2 = 9.81;
        double erp = 0.2;                 // world (and so the gripper joints') error reduction
        double cfm = 1e-5;                // world constraint force mixing
        double contact_erp = 0.2;
        double contact_cfm = 1e-4;        // contacts a little soft: 60 Hz with 5 kg bodies
        double mu_robot = 0.3;            // robot–robot, robot–pillar, robot–wall (as Box2D's fixtures)
        double mu_ground = 0.0;           // robot–surface: the wheel drive is the traction model
        int quickstep_iterations = 20;    // 0: dWorldStep (direct); > 0: dWorldQuickStep with that many
        double fall_depth_m = 0.3;        // fallen once the centre of mass is this far below the surface plane
    } ode;
    // The run's seed: a backend with its own random source (ODE's solver
    // reorders constraints with it) starts it from this.
    uint64_t seed = 1;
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

    // The facade's surfaces (call after set_arena). A top-down backend
    // without gravity (Box2D) keeps none: the simulator's rule decides falls.
    virtual void set_surfaces(const std::vector<SurfaceRect> & /*surfaces*/) {}
    // True if this backend decides falls itself (gravity): fallen(id) then
    // says whether a robot has dropped into a gap; else the simulator's rule
    // (centre over a gap and no organism member on a surface) does.
    virtual bool models_falls() const { return false; }
    virtual bool fallen(BodyId /*id*/) const { return false; }
    // The body's centre of mass above the surface plane [m] (< 0: below it,
    // in a gap); 0 for a top-down backend.
    virtual float height_m(BodyId /*id*/) const { return 0.0f; }
};

// The backends this build has: "box2d", "ode". Throws std::invalid_argument
// naming an unknown one.
std::unique_ptr<PhysicsWorld> make_physics_world(const std::string &backend,
                                                 const PhysicsParams &params);
// True for the names make_physics_world knows.
bool is_physics_backend(const std::string &backend);

}  // namespace swarmhh::sim
