// The world side of the simulation: building an episode's layout, dirt and
// physics; the robots' poses and neighbour index; gripper alignment and the
// organisms joints make; robots falling into gaps or taken out; obstacles
// that move.
#include <algorithm>
#include <cmath>

#include "sim/simulation.hpp"

namespace swarmhh::sim {
namespace {

// The layout's surfaces as rectangles: the arena cut by the gap strips.
std::vector<SurfaceRect> surface_rects(const Layout &l)
{
    const bool vertical = l.gap_orientation == GapOrientation::kVertical;
    const float extent = vertical ? l.width_m : l.height_m;
    std::vector<SurfaceRect> out;
    float lo = 0.0f;
    auto add = [&](float a, float b) {
        if (b <= a) return;
        out.push_back(vertical ? SurfaceRect{a, 0.0f, b, l.height_m} : SurfaceRect{0.0f, a, l.width_m, b});
    };
    std::vector<GapStrip> gaps = l.gaps;
    std::sort(gaps.begin(), gaps.end(), [](const GapStrip &x, const GapStrip &y) { return x.lo < y.lo; });
    for (const GapStrip &g : gaps) {
        add(lo, g.lo);
        lo = std::max(lo, g.hi);
    }
    add(lo, extent);
    return out;
}

}  // namespace

void Simulation::build_world(EnvType type, bool first)
{
    Scenario s = cfg_.scenario;
    if (s.random_sequence) {  // Environment II: the thesis's counts for the drawn type
        s.obstacles = (type == EnvType::kObstacles || type == EnvType::kGapsObstacles) ? (s.obstacles > 0 ? s.obstacles : 50) : 0;
        s.gaps = (type == EnvType::kGaps || type == EnvType::kGapsObstacles) ? (s.gaps > 0 ? s.gaps : 4) : 0;
    }
    layout_ = make_layout(s, type);
    const std::vector<Pose> starts = (first && !cfg_.start_poses.empty())
                                         ? cfg_.start_poses
                                         : place_robots(layout_, cfg_.robots, cfg_.body.radius_m, layout_rng_);
    if (first && !cfg_.start_poses.empty()) {
        for (const Pose &p : starts) {
            if (layout_.over_gap(p.p)) throw ScenarioError("start_poses: a start pose is over a gap or off the arena");
        }
    }
    std::vector<Vec2> robot_points;
    for (const Pose &p : starts) robot_points.push_back(p.p);
    const int n_obstacles = (type == EnvType::kObstacles || type == EnvType::kGapsObstacles) ? s.obstacles : 0;
    layout_.obstacles = place_obstacles(layout_, n_obstacles, cfg_.body.radius_m, robot_points, layout_rng_);
    dirt_ = DirtField(layout_, s.dirt_cell_m, s.dirt, s.patches, s.patch_radius_m, layout_rng_);

    PhysicsParams params = cfg_.physics_params;
    params.seed = cfg_.seed;
    world_ = make_physics_world(cfg_.physics, params);
    world_->set_arena(layout_.width_m, layout_.height_m);
    world_->set_surfaces(surface_rects(layout_));
    obstacle_bodies_.clear();
    for (const Vec2 &o : layout_.obstacles) obstacle_bodies_.push_back(world_->add_obstacle(o, layout_.obstacle_radius_m));
    for (size_t i = 0; i < robots_.size(); ++i) {
        SimRobot &r = *robots_[i];
        RobotBodyDef def = cfg_.body;
        def.pose = starts[i];
        r.body_ = world_->add_robot(def);
        r.gripped_ = -1;
        r.joint_ = kNoJoint;
        r.left_ = r.right_ = 0.0f;
        if (!first) {  // a new episode revives every robot on the new start area
            r.alive_ = true;
            r.fallen_ = false;
        }
        if (r.removed_) {  // ... but one a test took out stays out
            world_->remove_body(r.body_);
            r.alive_ = false;
        }
    }
    refresh_poses();
    index_fixed_stale_ = true;
    rebuild_index();
}

void Simulation::refresh_poses()
{
    for (auto &r : robots_) {
        if (r->alive_) r->pose_ = world_->pose(r->body_);
    }
}

void Simulation::rebuild_index()
{
    if (index_fixed_stale_) {  // the pillars: once per layout and move
        std::vector<Disc> fixed;
        fixed.reserve(layout_.obstacles.size());
        for (const Vec2 &o : layout_.obstacles) fixed.push_back({o, layout_.obstacle_radius_m, -1});
        const float reach = 2.0f * std::max(layout_.obstacle_radius_m, cfg_.body.radius_m) + cfg_.geometry.ir_range_m;
        index_.set_fixed(fixed, layout_.width_m, layout_.height_m, std::max(1.0f, reach));
        index_fixed_stale_ = false;
    }
    index_moving_.clear();
    for (const auto &r : robots_) {
        if (r->alive_) index_moving_.push_back({r->pose().p, cfg_.body.radius_m, r->index_});
    }
    index_.set_moving(index_moving_);
}

int Simulation::aligned_in_front(int i) const
{
    const SimRobot &me = *robots_[static_cast<size_t>(i)];
    if (!me.alive_) return -1;
    const Pose p = me.pose();
    const float touch = 2.0f * cfg_.body.radius_m;
    const float reach = touch + cfg_.geometry.gripper_reach_m;
    int best = -1;
    float best_d = reach;
    index_.for_each_near(p.p, reach, [&](const Disc &d) {
        if (d.owner < 0 || d.owner == i) return;
        const Vec2 rel = d.c - p.p;
        const float dist = length(rel);
        if (dist > reach || dist < touch + HAL_GRIPPER_MIN_GAP_M) return;
        const float bearing = wrap_angle(std::atan2(rel.y, rel.x) - p.heading_rad);
        if (std::fabs(bearing) > cfg_.geometry.gripper_align_rad) return;
        if (dist < best_d || (dist == best_d && d.owner < best)) {
            best_d = dist;
            best = d.owner;
        }
    });
    return best;
}

std::vector<int> Simulation::organism_of(int i) const
{
    std::vector<int> out{i};
    for (size_t k = 0; k < out.size(); ++k) {
        const int a = out[k];
        for (const auto &r : robots_) {
            const int b = r->index_;
            const bool joined = (r->gripped_ == a) || (robots_[static_cast<size_t>(a)]->gripped_ == b);
            if (joined && std::find(out.begin(), out.end(), b) == out.end()) out.push_back(b);
        }
    }
    return out;
}

void Simulation::release_grips_on(SimRobot &r)
{
    for (auto &o : robots_) {
        if (o->gripped_ == r.index_) { o->gripped_ = -1; o->joint_ = kNoJoint; }
    }
    r.gripped_ = -1;
    r.joint_ = kNoJoint;
}

void Simulation::remove_robot(int i)
{
    SimRobot &r = *robots_.at(static_cast<size_t>(i));
    if (!r.alive_) return;
    release_grips_on(r);  // its body's joints go with it
    r.alive_ = false;
    r.removed_ = true;
    world_->remove_body(r.body_);
    rebuild_index();
}

void Simulation::check_falls()
{
    if (world_->models_falls()) {  // gravity decides (ODE): a body that dropped into a gap
        for (auto &r : robots_) {
            if (r->alive_ && world_->fallen(r->body_)) fall(*r);
        }
        return;
    }
    // The rule (Box2D, top-down): centre over a gap and no organism member on a surface.
    for (auto &r : robots_) {
        if (!r->alive_ || !layout_.over_gap(r->pose().p)) continue;
        bool held = false;
        if (r->gripped_ >= 0 || std::any_of(robots_.begin(), robots_.end(), [&](const auto &o) { return o->gripped_ == r->index_; })) {
            for (int k : organism_of(r->index_)) {
                const SimRobot &m = *robots_[static_cast<size_t>(k)];
                if (m.alive_ && !layout_.over_gap(m.pose().p)) { held = true; break; }
            }
        }
        if (held) continue;
        fall(*r);
    }
}

void Simulation::fall(SimRobot &r)
{
    // Out of the run. Partners' grippers let go of it.
    release_grips_on(r);
    r.alive_ = false;
    r.fallen_ = true;
    r.fell_at_s_ = time_s();
    world_->remove_body(r.body_);
    falls_++;
}

void Simulation::move_obstacles()
{
    std::vector<Vec2> keep;
    for (const auto &r : robots_) if (r->alive_) keep.push_back(r->pose().p);
    try {
        layout_.obstacles = place_obstacles(layout_, static_cast<int>(layout_.obstacles.size()), cfg_.body.radius_m, keep, obstacle_rng_);
    } catch (const ScenarioError &) {
        return;  // the robots block too much of the surface this time: keep the obstacles where they are
    }
    for (size_t k = 0; k < obstacle_bodies_.size(); ++k) world_->move_obstacle(obstacle_bodies_[k], layout_.obstacles[k]);
    index_fixed_stale_ = true;  // the neighbour index takes the new places at its next rebuild, as the robots' do
    dirt_.cover(layout_);  // the dirt under the new places is hidden, the old places' given back
}

}  // namespace swarmhh::sim
