// The Box2D 2.4 backend of the physics seam. Top-down world (no gravity):
// walls are four static boxes (not a chain shape, which collides on one side
// only); robots are dynamic discs driven by traction-limited impulses
// towards the commanded twist, so they push each other plausibly and the
// solver, not the controller, resolves every contact; obstacles are static
// discs; the gripper is a weld joint between two robots.
#include <box2d/box2d.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "physics/box2d_world.hpp"

namespace swarmhh::sim {
namespace {

struct RobotDrive {
    b2Body *body = nullptr;
    float v_mps = 0.0f;
    float omega_radps = 0.0f;
    float max_force_n = 0.0f;
    float max_torque_nm = 0.0f;
    float traction = 1.0f;
};

class Box2dWorld final : public PhysicsWorld {
public:
    explicit Box2dWorld(const PhysicsParams &params) : world_(b2Vec2(0.0f, 0.0f)), params_(params)
    {
        world_.SetAllowSleeping(false);
        // Robots move at most V_max · dt = 8 mm per 60 Hz step, far less than
        // any body's size: no tunnelling, so continuous collision is off.
        world_.SetContinuousPhysics(false);
    }

    void set_arena(float width_m, float height_m) override
    {
        if (walls_ != nullptr) world_.DestroyBody(walls_);
        b2BodyDef def;
        walls_ = world_.CreateBody(&def);
        const float t = 0.5f;  // wall thickness, outside the arena
        add_box(walls_, width_m / 2, -t / 2, width_m / 2 + t, t / 2);
        add_box(walls_, width_m / 2, height_m + t / 2, width_m / 2 + t, t / 2);
        add_box(walls_, -t / 2, height_m / 2, t / 2, height_m / 2 + t);
        add_box(walls_, width_m + t / 2, height_m / 2, t / 2, height_m / 2 + t);
    }

    // All obstacles are fixtures of one static body: Box2D walks every body
    // in each step, and thousands of static bodies (the scaled benchmarks)
    // would cost more than the robots. Moving one replaces its fixture.
    BodyId add_obstacle(Vec2 centre, float radius_m) override
    {
        if (pillars_ == nullptr) {
            b2BodyDef def;
            pillars_ = world_.CreateBody(&def);
        }
        obstacles_.push_back({add_pillar(centre, radius_m), radius_m});
        return kObstacleBit | static_cast<BodyId>(obstacles_.size() - 1);
    }

    void move_obstacle(BodyId id, Vec2 centre) override
    {
        Pillar &p = obstacles_.at(id & ~kObstacleBit);
        pillars_->DestroyFixture(p.fixture);
        p.fixture = add_pillar(centre, p.radius_m);
    }

    BodyId add_robot(const RobotBodyDef &rd) override
    {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(rd.pose.p.x, rd.pose.p.y);
        def.angle = rd.pose.heading_rad;
        // Rolling resistance of the wheels and caster when not driven.
        def.linearDamping = 2.0f;
        def.angularDamping = 2.0f;
        b2Body *b = world_.CreateBody(&def);
        b2CircleShape circle;
        circle.m_radius = rd.radius_m;
        b2FixtureDef fd;
        fd.shape = &circle;
        fd.density = rd.mass_kg / (3.14159265f * rd.radius_m * rd.radius_m);
        fd.friction = 0.3f;
        fd.restitution = 0.0f;
        b->CreateFixture(&fd);
        const BodyId id = store(b);
        if (drives_.size() <= id) drives_.resize(id + 1);
        drives_[id] = RobotDrive{b, 0.0f, 0.0f, rd.max_traction_n, rd.max_traction_torque_nm};
        return id;
    }

    void remove_body(BodyId id) override
    {
        b2Body *b = body(id);
        for (b2JointEdge *je = b->GetJointList(); je != nullptr; je = je->next) {
            for (auto &j : joints_) {
                if (j == je->joint) j = nullptr;
            }
        }
        world_.DestroyBody(b);  // destroys its joints too
        bodies_[id] = nullptr;
        if (id < drives_.size()) drives_[id].body = nullptr;
    }

    void set_drive(BodyId id, float v_mps, float omega_radps) override
    {
        RobotDrive &d = drives_.at(id);
        d.v_mps = v_mps;
        d.omega_radps = omega_radps;
    }

    void set_traction(BodyId id, float scale) override { drives_.at(id).traction = std::clamp(scale, 0.0f, 1.0f); }

    Pose pose(BodyId id) const override
    {
        const b2Body *b = bodies_.at(id);
        Pose p;
        p.p = {b->GetPosition().x, b->GetPosition().y};
        p.heading_rad = wrap_angle(b->GetAngle());
        return p;
    }

    JointId weld(BodyId a, BodyId b) override
    {
        b2WeldJointDef def;
        def.Initialize(body(a), body(b), body(a)->GetPosition());
        def.collideConnected = false;
        b2Joint *j = world_.CreateJoint(&def);
        joints_.push_back(j);
        return static_cast<JointId>(joints_.size() - 1);
    }

    void unweld(JointId id) override
    {
        b2Joint *&j = joints_.at(id);
        if (j != nullptr) {
            world_.DestroyJoint(j);
            j = nullptr;
        }
    }

    void step(float dt_s) override
    {
        for (RobotDrive &d : drives_) {
            if (d.body != nullptr) apply_traction(d, dt_s);
        }
        world_.Step(dt_s, params_.velocity_iterations, params_.position_iterations);
    }

    const char *name() const override { return "box2d"; }

private:
    // Drive the body towards (v forward, 0 lateral, ω) with an impulse no
    // larger than traction allows in this step.
    static void apply_traction(RobotDrive &d, float dt_s)
    {
        b2Body *b = d.body;
        const float m = b->GetMass();
        const b2Vec2 fwd = b->GetWorldVector(b2Vec2(1.0f, 0.0f));
        const b2Vec2 vel = b->GetLinearVelocity();
        const b2Vec2 want = d.v_mps * fwd;
        b2Vec2 impulse = m * (want - vel);
        const float max_j = d.traction * d.max_force_n * dt_s;
        const float len = impulse.Length();
        if (len > max_j) impulse *= max_j / len;
        b->ApplyLinearImpulseToCenter(impulse, true);

        const float inertia = b->GetInertia();
        float ang = inertia * (d.omega_radps - b->GetAngularVelocity());
        const float max_a = d.traction * d.max_torque_nm * dt_s;
        ang = std::clamp(ang, -max_a, max_a);
        b->ApplyAngularImpulse(ang, true);
    }

    b2Fixture *add_pillar(Vec2 centre, float radius_m)
    {
        b2CircleShape circle;
        circle.m_p.Set(centre.x, centre.y);
        circle.m_radius = radius_m;
        b2FixtureDef fd;
        fd.shape = &circle;
        fd.friction = 0.3f;
        return pillars_->CreateFixture(&fd);
    }

    static void add_box(b2Body *b, float cx, float cy, float hx, float hy)
    {
        b2PolygonShape box;
        box.SetAsBox(hx, hy, b2Vec2(cx, cy), 0.0f);
        b2FixtureDef fd;
        fd.shape = &box;
        fd.friction = 0.3f;
        b->CreateFixture(&fd);
    }

    BodyId store(b2Body *b)
    {
        bodies_.push_back(b);
        return static_cast<BodyId>(bodies_.size() - 1);
    }

    b2Body *body(BodyId id) const
    {
        b2Body *b = bodies_.at(id);
        if (b == nullptr) throw std::logic_error("physics: body was removed");
        return b;
    }

    b2World world_;
    PhysicsParams params_;
    struct Pillar {
        b2Fixture *fixture;
        float radius_m;
    };
    static constexpr BodyId kObstacleBit = 0x80000000u;  // obstacle ids are fixture indices
    b2Body *walls_ = nullptr;
    b2Body *pillars_ = nullptr;
    std::vector<Pillar> obstacles_;
    std::vector<b2Body *> bodies_;
    std::vector<RobotDrive> drives_;
    std::vector<b2Joint *> joints_;
};

}  // namespace

std::unique_ptr<PhysicsWorld> make_box2d_world(const PhysicsParams &params) { return std::make_unique<Box2dWorld>(params); }

}  // namespace swarmhh::sim
