// The ODE 0.16 backend of the physics seam (double precision, Debian's
// libode). What it models, and how it differs from the Box2D backend:
//
// - The facade's surfaces are static boxes whose tops are the plane z = 0;
//   a gap is no box at all. Walls are static boxes around the arena, the
//   pillars static cylinders standing on the surfaces.
// - A robot is one rigid body: an upright cylinder of the robot's radius and
//   RobotBodyDef::height_m, its mass uniform (so its centre of mass is half
//   way up). It stands on its flat base, a disc: the engine's collider is
//   not used for the base; each step the base gets a contact (normal up,
//   no friction) at each of kRimPoints points of its rim that is over a
//   surface and at or below the surface plane, and at each point where a
//   surface's edge crosses the rim, so its support is the part of the disc
//   over a surface, out to the edge exactly. It tips over an edge once its
//   centre of mass is past it, so a lone robot falls when its centre passes
//   a gap's edge, as the Box2D rule says, but by gravity. The collision
//   cylinder above the base (robots, pillars, walls, and the surfaces for a
//   robot tipping into a gap) starts kBaseClearance_m up, so a member of a
//   line held a millimetre low over a gap rides up onto the far surface
//   instead of catching on its side (measured with a plain cylinder: a line
//   of four stuck at a gap's far edge; with discrete feet instead of the
//   disc: a lone robot driving along an edge tipped in).
// - The wheels are driven as in Box2D (box2d_world.cpp): each step the body
//   gets the horizontal impulse and the yaw impulse that would bring it to
//   the commanded twist (v along the heading, no lateral slip, ω), each
//   limited by the traction the wheels have (RobotBodyDef: 10 N, 1.5 N·m),
//   then the same rolling resistance as Box2D's damping (2 /s). The wheels
//   have traction only while the base has a support contact this step,
//   times the simulator's set_traction share (0 while the centre is over a
//   gap, as for Box2D); no surface under the base, no drive and no rolling
//   resistance. Body–surface contacts have no friction of their own
//   (mu_ground = 0): the drive is the traction model, as in Box2D, where
//   there is no ground at all.
// - A fall is decided from height: fallen(id) once the centre of mass is
//   PhysicsParams::ode.fall_depth_m below the surface plane.
// - The gripper is an ODE fixed joint, created holding the pair's current
//   relative pose; it never breaks (no force limit): only unweld or a
//   removed body ends it. Welded bodies do not collide with each other.
// - Contacts: soft (contact ERP/CFM in PhysicsParams::ode), friction
//   mu_robot between robots and against walls and pillars (Box2D's fixture
//   friction), no restitution, at most kMaxContacts per pair.
// - Stepper: dWorldQuickStep with PhysicsParams::ode.quickstep_iterations
//   (20; 0 selects dWorldStep, the direct solver: the same statics table in
//   tests/sil/test_statics.cpp, 3–4× slower).
// - Determinism: single-threaded; the step is fixed (the simulator's 60 Hz);
//   ODE's random source (used by dWorldQuickStep to reorder constraints) is
//   seeded from the run's seed and saved and restored around each step, so
//   two worlds in one process do not share a sequence. No wall clock.
//   Collision pairs come from a hash space, whose order depends on cell
//   coordinates and insertion order, not on addresses.
#include "physics/ode_world.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace swarmhh::sim {
namespace {

// Geom categories: a robot's cylinder meets robots, walls, pillars and
// surfaces (its base's support is not a geom: base_contacts); static geoms
// never meet each other.
constexpr unsigned long kCatSurface = 1ul;
constexpr unsigned long kCatWall = 2ul;
constexpr unsigned long kCatPillar = 4ul;
constexpr unsigned long kCatRobot = 8ul;
constexpr int kMaxContacts = 8;
constexpr int kRimPoints = 12;
constexpr double kBaseClearance_m = 0.02;
constexpr double kBaseMaxDepth_m = 0.05;  // a rim point deeper under a surface than this is not standing on it

constexpr double kWallThickness_m = 0.5;   // outside the arena, as Box2D's walls
constexpr double kWallHeight_m = 4.0;      // centred on the surface plane: also bounds a falling robot
constexpr double kSurfaceThickness_m = 1.0;
constexpr double kPillarHeight_m = 1.0;
constexpr double kRollingDamping_per_s = 2.0;  // Box2D backend's linear and angular damping
constexpr double kContactSurfaceLayer_m = 0.001;
constexpr double kMaxCorrectingVel_mps = 1.0;  // contacts push out of overlap no faster than this

void init_ode_once()
{
    static std::once_flag once;
    std::call_once(once, [] { dInitODE2(0); });
    dAllocateODEDataForThread(dAllocateMaskAll);
}

struct Robot {
    dBodyID body = nullptr;
    dGeomID geom = nullptr;
    double radius_m = 0.0;
    double half_height_m = 0.0;
    double mass_kg = 0.0;
    double izz = 0.0;
    double v_mps = 0.0;
    double omega_radps = 0.0;
    double max_force_n = 0.0;
    double max_torque_nm = 0.0;
    double traction = 1.0;
    bool supported = false;  // the base had a support contact this step
};

class OdeWorld final : public PhysicsWorld {
public:
    explicit OdeWorld(const PhysicsParams &params) : params_(params)
    {
        init_ode_once();
        world_ = dWorldCreate();
        dWorldSetGravity(world_, 0.0, 0.0, -params_.ode.gravity_mps2);
        dWorldSetERP(world_, params_.ode.erp);
        dWorldSetCFM(world_, params_.ode.cfm);
        dWorldSetAutoDisableFlag(world_, 0);
        dWorldSetContactSurfaceLayer(world_, kContactSurfaceLayer_m);
        dWorldSetContactMaxCorrectingVel(world_, kMaxCorrectingVel_mps);
        if (params_.ode.quickstep_iterations > 0) dWorldSetQuickStepNumIterations(world_, params_.ode.quickstep_iterations);
        space_ = dHashSpaceCreate(nullptr);
        dHashSpaceSetLevels(space_, -1, 4);  // cells 0.5 m .. 16 m: a robot is 0.6 m
        contacts_ = dJointGroupCreate(0);
        // ODE's generator keeps 32 bits of state.
        rand_state_ = static_cast<unsigned long>((params_.seed ^ (params_.seed >> 32)) & 0xFFFFFFFFull);
    }

    ~OdeWorld() override
    {
        dJointGroupDestroy(contacts_);
        dSpaceDestroy(space_);  // and every geom in it
        dWorldDestroy(world_);  // and every body and joint
    }

    OdeWorld(const OdeWorld &) = delete;
    OdeWorld &operator=(const OdeWorld &) = delete;

    void set_arena(float width_m, float height_m) override
    {
        for (dGeomID g : walls_) dGeomDestroy(g);
        walls_.clear();
        const double w = width_m, h = height_m, t = kWallThickness_m;
        add_static_box(walls_, kCatWall, w / 2, -t / 2, 0.0, w + 2 * t, t, kWallHeight_m);
        add_static_box(walls_, kCatWall, w / 2, h + t / 2, 0.0, w + 2 * t, t, kWallHeight_m);
        add_static_box(walls_, kCatWall, -t / 2, h / 2, 0.0, t, h + 2 * t, kWallHeight_m);
        add_static_box(walls_, kCatWall, w + t / 2, h / 2, 0.0, t, h + 2 * t, kWallHeight_m);
    }

    void set_surfaces(const std::vector<SurfaceRect> &surfaces) override
    {
        for (dGeomID g : surfaces_) dGeomDestroy(g);
        surfaces_.clear();
        surface_rects_ = surfaces;
        for (const SurfaceRect &s : surfaces) {
            const double lx = s.x1 - s.x0, ly = s.y1 - s.y0;
            if (!(lx > 0.0) || !(ly > 0.0)) continue;
            add_static_box(surfaces_, kCatSurface, (s.x0 + s.x1) / 2.0, (s.y0 + s.y1) / 2.0, -kSurfaceThickness_m / 2,
                           lx, ly, kSurfaceThickness_m);
        }
    }

    BodyId add_obstacle(Vec2 centre, float radius_m) override
    {
        dGeomID g = dCreateCylinder(space_, radius_m, kPillarHeight_m);
        dGeomSetPosition(g, centre.x, centre.y, kPillarHeight_m / 2);
        set_static_bits(g, kCatPillar);
        pillars_.push_back(g);
        return kObstacleBit | static_cast<BodyId>(pillars_.size() - 1);
    }

    void move_obstacle(BodyId id, Vec2 centre) override
    {
        dGeomSetPosition(pillars_.at(id & ~kObstacleBit), centre.x, centre.y, kPillarHeight_m / 2);
    }

    BodyId add_robot(const RobotBodyDef &rd) override
    {
        Robot r;
        r.body = dBodyCreate(world_);
        dMass m;
        dMassSetCylinderTotal(&m, rd.mass_kg, 3, rd.radius_m, rd.height_m);  // 3: axis along z
        dBodySetMass(r.body, &m);
        dBodySetPosition(r.body, rd.pose.p.x, rd.pose.p.y, rd.height_m / 2.0);
        dMatrix3 rot;
        dRFromAxisAndAngle(rot, 0.0, 0.0, 1.0, rd.pose.heading_rad);
        dBodySetRotation(r.body, rot);
        dBodySetAutoDisableFlag(r.body, 0);
        r.geom = dCreateCylinder(space_, rd.radius_m, rd.height_m - kBaseClearance_m);
        dGeomSetBody(r.geom, r.body);
        dGeomSetOffsetPosition(r.geom, 0.0, 0.0, kBaseClearance_m / 2.0);
        dGeomSetCategoryBits(r.geom, kCatRobot);
        dGeomSetCollideBits(r.geom, kCatSurface | kCatWall | kCatPillar | kCatRobot);
        r.radius_m = rd.radius_m;
        r.half_height_m = rd.height_m / 2.0;
        r.mass_kg = m.mass;
        r.izz = m.I[10];  // about the body's own axis, vertical while it stands
        r.max_force_n = rd.max_traction_n;
        r.max_torque_nm = rd.max_traction_torque_nm;
        r.supported = true;  // placed on a surface
        robots_.push_back(r);
        const BodyId id = static_cast<BodyId>(robots_.size() - 1);
        dGeomSetData(r.geom, reinterpret_cast<void *>(static_cast<uintptr_t>(id)));
        return id;
    }

    void remove_body(BodyId id) override
    {
        Robot &r = robot(id);
        while (dBodyGetNumJoints(r.body) > 0) {  // only grippers: contacts are gone after each step
            dJointID j = dBodyGetJoint(r.body, 0);
            for (dJointID &k : joints_) {
                if (k == j) k = nullptr;
            }
            dJointDestroy(j);
        }
        dGeomDestroy(r.geom);
        dBodyDestroy(r.body);
        r.body = nullptr;
        r.geom = nullptr;
    }

    void set_drive(BodyId id, float v_mps, float omega_radps) override
    {
        Robot &r = robots_.at(id);
        r.v_mps = v_mps;
        r.omega_radps = omega_radps;
    }

    void set_traction(BodyId id, float scale) override { robots_.at(id).traction = std::clamp(scale, 0.0f, 1.0f); }

    Pose pose(BodyId id) const override
    {
        const Robot &r = robots_.at(id);
        if (r.body == nullptr) throw std::logic_error("physics: body was removed");
        const dReal *p = dBodyGetPosition(r.body);
        const dReal *rot = dBodyGetRotation(r.body);
        Pose out;
        out.p = {static_cast<float>(p[0]), static_cast<float>(p[1])};
        // The heading is the body's forward axis projected on the surface plane.
        out.heading_rad = wrap_angle(static_cast<float>(std::atan2(rot[4], rot[0])));
        return out;
    }

    JointId weld(BodyId a, BodyId b) override
    {
        dJointID j = dJointCreateFixed(world_, nullptr);
        dJointAttach(j, robot(a).body, robot(b).body);
        dJointSetFixed(j);  // holds their present relative pose
        joints_.push_back(j);
        return static_cast<JointId>(joints_.size() - 1);
    }

    void unweld(JointId id) override
    {
        dJointID &j = joints_.at(id);
        if (j != nullptr) {
            dJointDestroy(j);
            j = nullptr;
        }
    }

    void step(float dt_s) override
    {
        const double dt = dt_s;
        dRandSetSeed(rand_state_);
        dSpaceCollide(space_, this, &OdeWorld::near_callback);
        for (Robot &r : robots_) {
            if (r.body == nullptr) continue;
            r.supported = base_contacts(r);
            apply_drive(r, dt);
        }
        if (params_.ode.quickstep_iterations > 0) dWorldQuickStep(world_, dt);
        else dWorldStep(world_, dt);
        dJointGroupEmpty(contacts_);
        rand_state_ = dRandGetSeed();
    }

    const char *name() const override { return "ode"; }

    bool models_falls() const override { return true; }

    bool fallen(BodyId id) const override
    {
        const Robot &r = robots_.at(id);
        return r.body != nullptr && dBodyGetPosition(r.body)[2] < -params_.ode.fall_depth_m;
    }

    float height_m(BodyId id) const override
    {
        const Robot &r = robots_.at(id);
        return r.body != nullptr ? static_cast<float>(dBodyGetPosition(r.body)[2]) : 0.0f;
    }

private:
    static void near_callback(void *data, dGeomID a, dGeomID b) { static_cast<OdeWorld *>(data)->collide_pair(a, b); }

    void collide_pair(dGeomID a, dGeomID b)
    {
        dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
        if (ba == nullptr && bb == nullptr) return;
        if (ba != nullptr && bb != nullptr && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;  // gripped
        dContact c[kMaxContacts];
        const int n = dCollide(a, b, kMaxContacts, &c[0].geom, sizeof(dContact));
        if (n <= 0) return;
        // A surface met by the cylinder (a robot tipping into a gap) is as
        // slippery as the base's support.
        const bool ground = ((dGeomGetCategoryBits(a) | dGeomGetCategoryBits(b)) & kCatSurface) != 0;
        for (int i = 0; i < n; ++i) {
            set_surface_params(c[i], ground ? params_.ode.mu_ground : params_.ode.mu_robot);
            dJointID j = dJointCreateContact(world_, contacts_, &c[i]);
            dJointAttach(j, ba, bb);
        }
    }

    void set_surface_params(dContact &c, double mu) const
    {
        c.surface.mode = dContactSoftERP | dContactSoftCFM;
        c.surface.mu = mu;
        if (mu > 0.0) c.surface.mode |= dContactApprox1;
        c.surface.soft_erp = params_.ode.contact_erp;
        c.surface.soft_cfm = params_.ode.contact_cfm;
        c.surface.bounce = 0.0;
    }

    bool on_surface(double x, double y) const
    {
        constexpr double eps = 1e-9;  // a point on an edge stands on it
        for (const SurfaceRect &s : surface_rects_) {
            if (x >= s.x0 - eps && x <= s.x1 + eps && y >= s.y0 - eps && y <= s.y1 + eps) return true;
        }
        return false;
    }

    // The base's support contacts (see the file's head); true if any.
    bool base_contacts(const Robot &r)
    {
        const dReal *p = dBodyGetPosition(r.body);
        const dReal *R = dBodyGetRotation(r.body);  // row-major 3×4
        const double bz = -r.half_height_m;
        // World coordinate `row` of the rim point at body angle th.
        auto rim = [&](int row, double th) {
            return p[row] + r.radius_m * (R[4 * row] * std::cos(th) + R[4 * row + 1] * std::sin(th)) + R[4 * row + 2] * bz;
        };
        double angles[kRimPoints + 64];
        int n = 0;
        for (int k = 0; k < kRimPoints; ++k) angles[n++] = 2.0 * M_PI * k / kRimPoints;
        // Where an edge line (world x = e, or y = e) crosses the rim:
        // A cos th + B sin th = C.
        auto crossings = [&](int row, double e) {
            const double A = r.radius_m * R[4 * row], B = r.radius_m * R[4 * row + 1];
            const double C = e - p[row] - R[4 * row + 2] * bz;
            const double AB = std::hypot(A, B);
            if (AB < 1e-12 || std::fabs(C) > AB || n + 2 > kRimPoints + 64) return;
            const double phi = std::atan2(B, A), d = std::acos(C / AB);
            angles[n++] = phi + d;
            angles[n++] = phi - d;
        };
        for (const SurfaceRect &s : surface_rects_) {
            if (p[0] + r.radius_m < s.x0 || p[0] - r.radius_m > s.x1 || p[1] + r.radius_m < s.y0 ||
                p[1] - r.radius_m > s.y1)
                continue;
            crossings(0, s.x0);
            crossings(0, s.x1);
            crossings(1, s.y0);
            crossings(1, s.y1);
        }
        bool any = false;
        for (int k = 0; k < n; ++k) {
            const double x = rim(0, angles[k]), y = rim(1, angles[k]), z = rim(2, angles[k]);
            if (z > 0.0 || z < -kBaseMaxDepth_m || !on_surface(x, y)) continue;
            dContact c{};
            c.geom.pos[0] = x;
            c.geom.pos[1] = y;
            c.geom.pos[2] = z;
            c.geom.normal[2] = 1.0;
            c.geom.depth = -z;
            c.geom.g1 = r.geom;
            set_surface_params(c, params_.ode.mu_ground);
            dJointID j = dJointCreateContact(world_, contacts_, &c);
            dJointAttach(j, r.body, nullptr);
            any = true;
        }
        return any;
    }

    // As Box2dWorld::apply_traction, in the surface plane, as a force over
    // this step; then the rolling resistance.
    static void apply_drive(Robot &r, double dt)
    {
        if (!r.supported) return;  // nothing under the wheels
        const dReal *vel = dBodyGetLinearVel(r.body);
        const dReal *w = dBodyGetAngularVel(r.body);
        const dReal *rot = dBodyGetRotation(r.body);
        double fx = rot[0], fy = rot[4];
        const double fl = std::hypot(fx, fy);
        if (fl < 1e-6) return;  // on its side
        fx /= fl;
        fy /= fl;
        const double m = r.mass_kg;
        double jx = m * (r.v_mps * fx - vel[0]), jy = m * (r.v_mps * fy - vel[1]);
        const double max_j = r.traction * r.max_force_n * dt;
        const double len = std::hypot(jx, jy);
        if (len > max_j) {
            jx *= max_j / len;
            jy *= max_j / len;
        }
        const double damp = 1.0 / (1.0 + dt * kRollingDamping_per_s);
        const double vx = (vel[0] + jx / m) * damp, vy = (vel[1] + jy / m) * damp;
        dBodyAddForce(r.body, m * (vx - vel[0]) / dt, m * (vy - vel[1]) / dt, 0.0);

        double ja = r.izz * (r.omega_radps - w[2]);
        const double max_a = r.traction * r.max_torque_nm * dt;
        ja = std::clamp(ja, -max_a, max_a);
        const double wz = (w[2] + ja / r.izz) * damp;
        dBodyAddTorque(r.body, 0.0, 0.0, r.izz * (wz - w[2]) / dt);
    }

    void add_static_box(std::vector<dGeomID> &into, unsigned long cat, double cx, double cy, double cz, double lx,
                        double ly, double lz)
    {
        dGeomID g = dCreateBox(space_, lx, ly, lz);
        dGeomSetPosition(g, cx, cy, cz);
        set_static_bits(g, cat);
        into.push_back(g);
    }

    static void set_static_bits(dGeomID g, unsigned long cat)
    {
        dGeomSetCategoryBits(g, cat);
        dGeomSetCollideBits(g, kCatRobot);  // never static against static
    }

    Robot &robot(BodyId id)
    {
        Robot &r = robots_.at(id);
        if (r.body == nullptr) throw std::logic_error("physics: body was removed");
        return r;
    }

    static constexpr BodyId kObstacleBit = 0x80000000u;  // as the Box2D backend's obstacle ids
    PhysicsParams params_;
    dWorldID world_ = nullptr;
    dSpaceID space_ = nullptr;
    dJointGroupID contacts_ = nullptr;
    unsigned long rand_state_ = 0;
    std::vector<dGeomID> walls_, surfaces_, pillars_;
    std::vector<SurfaceRect> surface_rects_;
    std::vector<Robot> robots_;
    std::vector<dJointID> joints_;
};

}  // namespace

std::unique_ptr<PhysicsWorld> make_ode_world(const PhysicsParams &params) { return std::make_unique<OdeWorld>(params); }

}  // namespace swarmhh::sim
