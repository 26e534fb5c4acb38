// IR ring, gap sensors, dirt cameras and the neighbour index.
#include "sensors/sensing.hpp"

#include <algorithm>
#include <cmath>

namespace swarmhh::sim {

void DiscIndex::set_fixed(const std::vector<Disc> &fixed, float width_m, float height_m, float cell_m)
{
    cell_ = cell_m;
    nx_ = std::max(1, static_cast<int>(std::ceil(width_m / cell_m)));
    ny_ = std::max(1, static_cast<int>(std::ceil(height_m / cell_m)));
    bucket(fixed, fixed_);
    moving_.start.assign(fixed_.start.size(), 0);
    moving_.discs.clear();
}

void DiscIndex::set_moving(const std::vector<Disc> &moving) { bucket(moving, moving_); }

void DiscIndex::bucket(const std::vector<Disc> &in, Buckets &out)
{
    // A counting sort by cell, stable within a cell.
    const size_t cells = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);
    out.start.assign(cells + 1, 0);
    cell_of_.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
        const int x = clampi(static_cast<int>(in[i].c.x / cell_));
        const int y = clampy(static_cast<int>(in[i].c.y / cell_));
        cell_of_[i] = static_cast<uint32_t>(static_cast<size_t>(y) * static_cast<size_t>(nx_) + static_cast<size_t>(x));
        out.start[cell_of_[i] + 1]++;
    }
    for (size_t c = 0; c < cells; ++c) out.start[c + 1] += out.start[c];
    fill_.assign(out.start.begin(), out.start.end() - 1);
    out.discs.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) out.discs[fill_[cell_of_[i]]++] = in[i];
}

void ir_ring(const DiscIndex &index, const Layout &layout, int self, Pose pose,
             const RobotGeometry &g, float out[HAL_IR_COUNT])
{
    // Candidates once for all the rays: discs whose edge can be within range
    // of the body surface. Discs are indexed by centre, so reach covers the
    // largest radius (obstacles) too.
    Disc near[64];
    int n_near = 0;
    const float reach = g.radius_m + g.ir_range_m + std::max(layout.obstacle_radius_m, g.radius_m);
    index.for_each_near(pose.p, reach, [&](const Disc &d) {
        if (d.owner == self || n_near >= 64) return;
        const float lim = g.radius_m + g.ir_range_m + d.r;  // its surface within range of ours
        if (length_sq(d.c - pose.p) <= lim * lim) near[n_near++] = d;
    });
    const float wall_reach = g.radius_m + g.ir_range_m;
    const bool near_wall = pose.p.x < wall_reach || pose.p.y < wall_reach ||
                           pose.p.x > layout.width_m - wall_reach || pose.p.y > layout.height_m - wall_reach;
    if (n_near == 0 && !near_wall) {  // nothing within range of any ray
        for (unsigned i = 0; i < HAL_IR_COUNT; ++i) out[i] = 0.0f;
        return;
    }
    // The bearings, rotated by the heading once (hal.h: HAL_IR_SPACING_RAD
    // apart, 0 ahead).
    static const struct Ring {
        Vec2 d[HAL_IR_COUNT];
        Ring() { for (unsigned i = 0; i < HAL_IR_COUNT; ++i) d[i] = unit_from_angle(hal_ir_bearing_rad(i)); }
    } ring;
    const Vec2 h = unit_from_angle(pose.heading_rad);
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) {
        const Vec2 b = ring.d[i];
        const Vec2 dir{h.x * b.x - h.y * b.y, h.y * b.x + h.x * b.y};
        const Vec2 origin = pose.p + g.radius_m * dir;
        float t = near_wall ? ray_box_inside(origin, dir, layout.width_m, layout.height_m, g.ir_range_m) : g.ir_range_m;
        for (int k = 0; k < n_near; ++k) t = std::min(t, ray_circle(origin, dir, near[k].c, near[k].r, g.ir_range_m));
        out[i] = t >= g.ir_range_m ? 0.0f : 1.0f - t / g.ir_range_m;
    }
}

Vec2 gap_sensor_point(Pose pose, bool front, const RobotGeometry &g)
{
    const float off = front ? g.gap_sensor_offset_m : -g.gap_sensor_offset_m;
    return pose.p + off * unit_from_angle(pose.heading_rad);
}

void dirt_cameras(const DirtField &field, const ConePattern &cone, Pose pose, float out[HAL_DIRT_COUNT])
{
    const Vec2 f = unit_from_angle(pose.heading_rad);
    const Vec2 axes[HAL_DIRT_COUNT] = {f, {-f.y, f.x}, {-f.x, -f.y}, {f.y, -f.x}};  // front, left, back, right
    for (unsigned k = 0; k < HAL_DIRT_COUNT; ++k) out[k] = cone.mean(field, pose.p, axes[k]);
}

void add_unit_noise(float *v, int n, float sigma, Rng &rng)
{
    for (int i = 0; i < n; ++i) {
        v[i] = std::clamp(v[i] + sigma * static_cast<float>(rng.normal()), 0.0f, 1.0f);
    }
}

}  // namespace swarmhh::sim
